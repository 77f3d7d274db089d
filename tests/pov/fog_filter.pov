// fog_filter: fog colours with filter (the far colour is tinted by the fog colour) and with
// transmit (the fog never hides more than 1 - transmit), one each and one with both.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1, 0> angle 60 }
background { rgb <0.2, 0.2, 0.3> }
light_source { <-10, 20, -15> rgb 1 }
fog { distance 14 color rgbf <0.2, 0.5, 1, 0.6> }
fog { distance 40 colour rgbt <1, 0.6, 0.2, 0.5> }
fog { distance 80 color rgbft <0.5, 1, 0.5, 0.3, 0.3> }
plane { y, 0 pigment { checker rgb <1, 1, 1>, rgb <0.8, 0.2, 0.2> } }
sphere { <-2, 1, 0>, 1 pigment { rgb <1, 1, 1> } }
sphere { <2, 1, 5>, 1 pigment { rgb <0.2, 1, 0.2> } }
box { <-8, 0, 30>, <8, 8, 31> pigment { rgb <1, 0.8, 0.2> } }
