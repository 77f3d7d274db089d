// quadrics from shapes_old.inc, clipped and bounded; material {} and a declared material
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes_old.inc"
camera { location <0, 6, -14> look_at <0, 0.5, 0> angle 55 }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <25, 10, -5> color rgb 0.3 }
plane { y, -1.5 pigment { color rgb <0.8, 0.8, 0.7> } }
#declare Red = material { texture { pigment { color rgb <1, 0.2, 0.1> } finish { phong 0.5 } } }
object { Ellipsoid scale <1.2, 0.8, 1> material { Red } translate <-4, 0, 2> }
object { Cylinder_Y scale 0.6 clipped_by { plane { y, 1 } plane { -y, 1 } }
  material { texture { pigment { color rgb <0.2, 0.8, 0.3> } } } translate <-1.5, 0, 2> }
object { Cone_Y scale <0.5, 1, 0.5> clipped_by { box { <-2, -1.2, -2>, <2, 1.2, 2> } }
  pigment { color rgb <0.2, 0.4, 1> } translate <1.5, 0, 2> }
object { Hyperboloid_Y scale 0.5 clipped_by { sphere { 0, 1.3 } }
  pigment { color rgb <1, 0.8, 0.1> } translate <4.2, 0, 2> }
object { Hyperboloid scale 0.6 rotate 90*z clipped_by { box { -1.2, 1.2 } } bounded_by { box { -1, 1 } }
  pigment { color rgb <0.3, 0.9, 0.9> } translate <0, 0, -2> }
sphere { 0, 1 clipped_by { plane { z, 0.3 inverse } } pigment { color rgb <1, 0.5, 0.2> } rotate -40*y translate <3.3, 0, -2> }
// bounded_by that cuts: the bound's box is smaller than the sphere
sphere { 0, 1 bounded_by { box { -0.6, 0.6 } } pigment { color rgb 1 } translate <0, 2.5, 4> }
union { sphere { 0, 0.7 } sphere { x, 0.7 } bounded_by { sphere { 0.5*x, 0.8 } } pigment { color rgb <0.6, 0.6, 1> } translate <-5, 2.5, 5> }
quadric { <1, 1, 0>, <0, 0, 0>, <0, 0, 0>, -0.25 clipped_by { box { -1, 1 } } pigment { color rgb <0.5, 1, 0.5> } rotate <30, 0, 40> translate <4.5, 2.5, 5> }
