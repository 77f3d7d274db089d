// fog_alpha: fog with alpha output (+UA). The fog multiplies a ray's transmittance by the
// greyscale of its attenuation (filter and transmit of the fog colour included), the
// background is fogged as if at 2e10, and below the solid (not hollow) plane, seen through
// its transmitting checks, there is no fog: its transmittance stays the background's.
// povray-options: +UA
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1, 0> angle 60 }
background { rgbt <0.1, 0.2, 0.5, 0.5> }
light_source { <-10, 20, -15> rgb 1 }
fog { distance 18 color rgbft <0.8, 0.8, 0.9, 0.3, 0.2> }
plane { y, 0 pigment { checker rgbt <1, 1, 1, 0.5>, rgb <0.2, 0.6, 0.2> } }
sphere { <-2, 1, 0>, 1 pigment { rgbf <1, 0.3, 0.2, 0.5> } finish { phong 0.5 } }
sphere { <2, 1, 4>, 1 pigment { rgbt <0.3, 0.3, 1, 0.6> } hollow }
