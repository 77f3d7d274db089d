// povray-options: +UA
// An emitting, absorbing medium with no background, written with alpha: where the glow's
// grey exceeds the transmittance's alpha, POV-Ray raises alpha before dividing the colour.
// A scattering smoke beside it (no emission) keeps its plain alpha.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-5> look_at 0 }
light_source { <3,4,-5> rgb 1 }
sphere { 0, 1 pigment { rgbt 1 } hollow translate -x*1.1
  interior { media { emission <1,0.5,0.1>*2 absorption <0.2,0.5,1> density { spherical } } } }
sphere { 0, 1 pigment { rgbt 1 } hollow translate x*1.1
  interior { media { scattering { 1, <0.6,0.6,0.7> } density { spherical } } } }
