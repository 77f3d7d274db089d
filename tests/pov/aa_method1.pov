// Anti-aliasing method 1 (non-recursive, +AM1) without jitter: every pixel whose colour
// differs from its left or upper neighbour by 0.1 or more (in Antialias_Gamma 2.5 space)
// is supersampled on a 3x3 grid. Thin and slanted edges, a highlight and a shadow edge.
// povray-options: +A0.1 +AM1 +R3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
camera { location <0, 1.5, -5> look_at <0, 0.3, 0> angle 50 }
light_source { <-4, 6, -5> color White }
background { rgb <0.1, 0.15, 0.3> }
plane { y, -1 pigment { rgb <0.8, 0.8, 0.7> } }
sphere { <-1.2, 0, 0>, 1 pigment { Red } finish { phong 0.8 phong_size 60 } }
box { <0.3, -1, -0.5>, <1.8, 0.8, 1> rotate y*30 pigment { rgb <0.1, 0.6, 0.9> } }
#for (I, 0, 6)
  cylinder { <-2.8 + I*0.9, -1, 2.5>, <-2.2 + I*0.9, 2.5, 3>, 0.04 pigment { Yellow } }
#end
torus { 0.6, 0.08 rotate x*70 translate <1.5, 1.5, -0.5> pigment { White } }
