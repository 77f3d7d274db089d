// Emitting media whose density is mandel with exponent 6 and no map (POV-Ray gives mandel's own map only for exponent 2: this is the grey ramp), beside a julia exponent 4 density with a colour map and exterior type 6.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 angle 60 }
background { rgb 0 }
box { <-2.3, -1.6, -0.5>, <-0.1, 1.6, 0.5> hollow
  pigment { rgbt 1 }
  interior { media { emission 1 density { mandel 33 exponent 6 scale 1.2 } } } }
box { <0.1, -1.6, -0.5>, <2.3, 1.6, 0.5> hollow
  pigment { rgbt 1 }
  interior { media { emission 1.5 density { julia <-0.2, 0.7>, 25 exponent 4 exterior 6, 0.3
    color_map { [0 rgb 0] [0.5 rgb <0.2, 0.5, 1>] [1 rgb <1, 0.7, 0.3>] } scale 1.1 translate 1.2*x } } } }
