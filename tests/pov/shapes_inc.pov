// shapes.inc macros built from the primitives and CSG: Round_Box, Wire_Box, Connect_Spheres, Spheroid, Wedge, Round_Cylinder, Round_Cone, Round_Cone2
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
camera { location <0, 5, -12> look_at <0, 0.5, 0> angle 50 }
light_source { <-20, 30, -25> color rgb 1 }
plane { y, -1 pigment { color rgb 0.8 } }
object { Round_Box(<-1,-1,-1>, <1,1,1>, 0.25, 0) pigment { color rgb <1,0.3,0.2> } translate <-4,0,0> }
object { Wire_Box(<-1,-1,-1>, <1,1,1>, 0.1, 0) pigment { color rgb <0.2,0.8,0.3> } translate <-1.3,0,0> }
object { Connect_Spheres(<0,0,0>, 0.4, <1.5,1,0>, 0.2) pigment { color rgb <0.3,0.9,0.9> } translate <1.5,0,3> }
object { Spheroid(<0,0,0>, <1,0.5,0.8>) pigment { color rgb <1,0.8,0.1> } translate <4,0,0> }
intersection { sphere { 0, 1 } object { Wedge(120) } pigment { color rgb <0.9,0.3,0.9> } translate <-2,0,3> }
object { Round_Cylinder(<0,-1,0>, <0,1,0>, 0.7, 0.2, 1) pigment { color rgb <0.3,0.9,0.9> } translate <1,0,3> }
object { Round_Cone(<0,-1,0>, 0.8, <0,1,0>, 0.3, 0.1, 0) pigment { color rgb <1,0.6,0.3> } translate <4,0,3> }
object { Round_Cone2(<0,-1,0>, 0.6, <0,1,0>, 0.3, 0) pigment { color rgb <0.6,0.6,1> } translate <-5,0,3> }
