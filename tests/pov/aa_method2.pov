// Anti-aliasing method 2 (recursive, +AM2) without jitter: each pixel's four corners are
// traced and the pixel is subdivided, up to +R4 levels, where any two corners differ by
// 0.05 or more. Nearly horizontal and vertical edges, transparency and a mirror.
// povray-options: +A0.05 +AM2 +R4 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
camera { location <0, 2, -6> look_at <0, 0.5, 0> angle 45 }
light_source { <3, 8, -6> color White }
light_source { <-6, 3, -2> color rgb 0.4 }
background { rgb <0.05, 0.05, 0.1> }
plane { y, 0 pigment { rgb 0.7 } finish { reflection 0.2 } }
box { <-2.5, 0, 1>, <2.5, 0.05, 1.05> rotate z*2 pigment { Orange } }
box { <-0.02, 0, -1>, <0.02, 3, -0.96> rotate z*-3 pigment { Green } }
sphere { <1.3, 0.8, 0>, 0.8 pigment { rgbf <0.9, 0.9, 1, 0.8> } finish { phong 1 } }
sphere { <-1.4, 0.7, 0.3>, 0.7 pigment { Black } finish { reflection 0.8 } }
cone { <0, 0, 2>, 0.6, <0, 1.8, 2>, 0 pigment { Magenta } }
