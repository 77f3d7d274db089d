// projected_through.pov: lights that reach the scene only through an object: a disc makes a
// round pool of light, a moved ellipsoid a soft oval, and an area light through a thin box
// a square with soft edges. Objects between the projector and the light cast no shadow.
// Features: projected_through (declared object, inline object with modifiers, moved with
// the light), on point and area lights.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 5, -8>
  look_at <0, 0.5, 0>
  angle 55
}

background { color Black }

#declare Hole = disc { <0, 3, 0>, y, 1.2 }

light_source { <0, 8, 0> color rgb <1, 0.9, 0.8> projected_through { Hole } }
light_source {
  <-3, 6, -3> color rgb 0.25
  projected_through { sphere { 0, 2 scale <2, 1, 1> } translate <-1, 2.5, 0> }
  translate <1, 0, 0>
}
light_source {
  <3, 6, -3> color rgb <0.2, 0.3, 0.6>
  area_light <1, 0, 0>, <0, 0, 1>, 3, 3
  projected_through { box { <-1, 2, -1>, <1, 2.1, 1> } }
}

#declare Matte = finish { ambient 0 diffuse 0.85 }

plane { y, 0 pigment { color White } finish { Matte } }
sphere { <0.3, 0.8, 0.3>, 0.8 pigment { color rgb <1, 0.4, 0.3> } finish { Matte phong 0.5 } }
box { <-3.4, 0, -0.4>, <-2.6, 1.4, 0.4> pigment { color White } finish { ambient 0 } }
sphere { <0, 5.5, 0>, 0.3 pigment { color Black } }
