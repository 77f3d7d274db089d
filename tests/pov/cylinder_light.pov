// cylinder_light.pov: cylinder lights (parallel beams with radius, falloff and tightness in
// world units), a parallel spotlight (its cone never dims it: POV-Ray's rays all run along
// the axis), a shadowless cylinder (shadowless turns it into a parallel fill light), and a
// cylinder area light.
// Features: cylinder, point_at, radius/falloff/tightness, parallel, shadowless, area_light.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 5, -8>
  look_at <0, 0.5, 0>
  angle 55
}

background { color Black }

light_source {
  <0, 8, -1> color rgb <1, 0.9, 0.7>
  cylinder point_at <0.5, 0, 0.5> radius 1.2 falloff 2.2 tightness 2
}
light_source {
  <-4, 6, 2> color rgb <0.3, 0.5, 1>
  cylinder point_at <-3, 0, 0> radius 0.5 falloff 0.9
  area_light <0.6, 0, 0>, <0, 0, 0.6>, 3, 3
}
light_source {
  <3, 5, -3> color rgb <0.6, 0.3, 0.3>
  spotlight parallel point_at <2, 0, 0> radius 10 falloff 15
}
light_source {
  <2, 6, 3> color rgb <0.1, 0.25, 0.1>
  cylinder point_at <2.5, 0, 3> radius 1 falloff 2 shadowless
}

#declare Matte = finish { ambient 0 diffuse 0.85 }

plane { y, 0 pigment { color White } finish { Matte } }
sphere { <0.3, 0.8, 0.3>, 0.8 pigment { color rgb <1, 0.4, 0.3> } finish { Matte phong 0.5 } }
box { <-3.4, 0, -0.4>, <-2.6, 1.4, 0.4> pigment { color White } finish { Matte } }
cone { <2.2, 0, 1.5>, 0.6, <2.2, 1.5, 1.5>, 0 pigment { color rgb <0.7, 0.8, 1> } finish { Matte } }
