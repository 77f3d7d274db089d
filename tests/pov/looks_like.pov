// looks_like.pov: light sources that look like something: a glowing bulb (looks_like moves
// the object to the light and gives it no shadow, so the light shines out through it), the
// same light declared once and used twice, one inside a union moved with it, and a
// spotlight whose housing moves with its rotate.
// Features: looks_like (placement at the light, no_shadow, light transforms, #declare'd
// lights, lights in CSG).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 4, -9>
  look_at <0, 1.2, 0>
  angle 55
}

background { color rgb <0.02, 0.02, 0.05> }

#declare Bulb = sphere { 0, 0.25 pigment { color rgb <1, 0.9, 0.6> } finish { ambient 1 diffuse 0 } }

light_source { <-2.5, 2.5, 0> color rgb <1, 0.85, 0.6> looks_like { Bulb } }

#declare Lamp = light_source {
  <0, 0, 0> color rgb <0.35, 0.5, 0.8>
  looks_like { sphere { 0, 0.2 pigment { color rgb <0.6, 0.8, 1> } finish { ambient 1 } } }
}
light_source { Lamp translate <2.5, 2.2, 1> }
light_source { Lamp translate <0.5, 3.5, 2.5> }

union {
  cylinder { <0, 0, 0>, <0, 1.2, 0>, 0.05 pigment { color White } }
  light_source { <0, 1.4, 0> color rgb <0.4, 0.25, 0.2>
    looks_like { box { -0.15, 0.15 pigment { color Red } finish { ambient 0.8 } } } }
  translate <1, 0, -2>
}

light_source {
  <0, 4, 0> color rgb 0.5
  spotlight point_at <0, 0, 0> radius 20 falloff 30
  looks_like { cone { <0, 0, 0>, 0.3, <0, 0.4, 0>, 0.1 open pigment { color Gray50 } finish { ambient 0.3 } } }
  rotate -25*z
}

#declare Matte = finish { ambient 0.02 diffuse 0.8 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.6 } finish { Matte } }
sphere { <0, 0.8, 0.5>, 0.8 pigment { color rgb <0.9, 0.5, 0.4> } finish { Matte phong 0.4 } }
box { <-1.8, 0, -0.3>, <-1.2, 1.6, 0.3> pigment { color White } finish { Matte } }
