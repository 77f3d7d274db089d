// Transfer functions through parser, density and integrator (owner: transfer): bozo's
// coloured default map, a colour map with a step (equal values), a density_map with a
// nested density entry evaluated at the parent's warped point, two densities multiplied
// per channel, and a block list of densities. POV-Ray and nimbus agree exactly (inf dB).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
background { rgb 0 }
#declare Clear = pigment { rgbt 1 };
box { -1, 1 pigment { Clear } hollow
  interior { media { emission 0.6 density { bozo scale 0.5 } } }
  translate <-2.5, 1.5, 0> }
box { -1, 1 pigment { Clear } hollow
  interior { media { emission 0.8 density { gradient x translate -1 scale 2
    color_map { [0 rgb <1, 0, 0>] [0.5 rgb <1, 0.5, 0>] [0.5 rgb <0, 0, 1>] [1 rgb <0, 1, 0>] } } } }
  translate <0, 1.5, 0> }
box { -1, 1 pigment { Clear } hollow
  interior { media { emission 0.8 density { gradient y translate -1 scale 2 rotate 20*z
    density_map { [0 rgb <0.2, 0, 0.5>]
                  [1 gradient x color_map { [0 rgb 0] [1 rgb <1, 1, 0.5>] }] } } } }
  translate <2.5, 1.5, 0> }
box { -1, 1 pigment { Clear } hollow
  interior { media { emission 0.9 absorption 0.5
    density { spherical } density { rgb <1, 0.6, 0.3> } } }
  translate <-1.25, -1.5, 0> }
box { -1, 1 pigment { Clear } hollow
  interior { media { emission 0.9
    density { checker density { rgb <1, 0.5, 0.2> } density { rgb <0.2, 0.4, 1> }
              scale 0.5 rotate <30, 40, 0> } } }
  translate <1.25, -1.5, 0> }
