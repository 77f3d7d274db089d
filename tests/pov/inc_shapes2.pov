// shapes2.inc: its polyhedra (intersections of planes) and its triangle shapes (Pyramid, Square_X/Y/Z unions of triangles) now parse and render
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
#include "shapes2.inc"
camera { location <0, 5, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <25, 10, -5> color rgb 0.4 }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
object { Pyramid pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.5 } scale 0.9 rotate 25*y translate <-3.2, 0.01, 0> }
object { Octahedron pigment { color rgb <0.3, 0.5, 1> } scale 0.9 rotate 30*y translate <-0.8, 0.9, 0> }
object { Icosahedron pigment { color rgb <0.4, 0.9, 0.4> } scale 0.9 translate <1.4, 0.9, 0> }
object { Square_Y pigment { checker color rgb 1 color rgb <0.9, 0.2, 0.2> scale 0.5 } scale 0.8 translate <3.5, 0.02, -1.5> }
object { Square_Z pigment { color rgb <0.9, 0.9, 0.2> } scale 0.7 rotate 20*y translate <3.4, 0.8, 1.5> }
object { Square_X pigment { color rgb <0.8, 0.3, 0.9> } scale 0.6 translate <-1.5, 0.7, -2.5> }
