// area_light_q4.pov: area_light.pov at +Q4, where POV-Ray shadows area lights as point
// lights from their centres (hard shadows; at +Q5 and above the grid is sampled). POV-Ray's
// own +Q4 and +Q5 renders of this scene differ by 35.7 dB.
// povray-options: +Q4
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 4.5, -8>
  look_at <0, 0.8, 0>
  angle 52
}

background { color Black }

light_source {
  <-4, 6, -3> color rgb <1, 0.55, 0.4>
  area_light <2.5, 0, 0>, <0, 0, 2.5>, 5, 5
}
light_source {
  <3.5, 5, -2> color rgb <0.35, 0.55, 1>
  area_light <3, 0, 0>, <0, 1, 0>, 9, 3
  adaptive 0
}
light_source {
  <0.5, 8, 3> color rgb 0.45
  area_light <2, 0, 0>, <0, 0, 2>, 7, 7
  adaptive 1 circular
}
light_source {
  <-1, 3, -6> color rgb <0.3, 0.8, 0.35>
  area_light <1.5, 0, 0>, <0, 1.5, 0>, 5, 5
  adaptive 2 orient
}

#declare Matte = finish { ambient 0.02 diffuse 0.8 }

plane { y, 0 pigment { color White } finish { Matte } }
sphere { <-0.8, 0.9, 0.4>, 0.9 pigment { color rgb <1, 0.85, 0.7> } finish { Matte phong 0.3 } }
cylinder { <1.4, 0, 0.9>, <1.4, 2.2, 0.9>, 0.3 pigment { color White } finish { Matte } }
box { <0.2, 0, -1.6>, <1.0, 0.6, -0.8> rotate 25*y pigment { color rgb <0.9, 0.9, 0.6> } finish { Matte } }
