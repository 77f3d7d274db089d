// poly_quartic.pov: Quartic and higher-order shapes from shapesq.inc (POV-Ray's own definitions), clipped
// and bounded as scenes use them, and a poly of order 2 (a sphere).
#version 3.7;
#include "shapes.inc"
#include "shapesq.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0, 0> angle 50 }
light_source { <-10, 20, -15> color rgb 1 }
light_source { <10, 5, -10> color rgb 0.4 }
background { rgb <0.1, 0.12, 0.2> }
plane { y, -2 pigment { checker rgb 0.8 rgb 0.3 } }
#declare Clip = box { -1.2, 1.2 }
object { Torus_40_12 sturm scale 0.04 rotate -60*x translate <-2.6, 1.4, 0> pigment { rgb <1, 0.4, 0.2> } }
object { Piriform sturm clipped_by { box { <-0.1, -1, -1>, <1.1, 1, 1> } } bounded_by { clipped_by }
	scale 1.4 rotate 90*z translate <0, 0.2, 0> pigment { rgb <0.3, 0.8, 0.3> } }
object { Lemniscate sturm clipped_by { box { -1.1, 1.1 } } bounded_by { clipped_by }
	scale 1.2 rotate 20*y translate <2.6, 1.4, 0> pigment { rgb <0.3, 0.5, 1> } }
object { Glob_5 sturm clipped_by { Clip } bounded_by { clipped_by }
	scale 0.7 rotate -30*z translate <-2.4, -0.9, -1> pigment { rgb <1, 1, 0.3> } }
object { Steiner_Surface sturm clipped_by { sphere { 0, 1.3 } } bounded_by { clipped_by }
	scale 1.2 rotate <20, 30, 0> translate <2.4, -0.6, -1> pigment { rgb <0.9, 0.3, 0.9> } }
object { Helix scale 0.6 rotate -70*x translate <-0.3, -1.9, -2.5> pigment { rgb <0.3, 0.9, 0.9> } }
object { Quartic_Paraboloid clipped_by { Clip } bounded_by { clipped_by }
	scale 0.5 translate <1, -1.4, -3> pigment { rgb <1, 0.7, 0.7> } }
poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -0.25> translate <-1, -1.4, -3.5> pigment { rgb 0.9 } }
