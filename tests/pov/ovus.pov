// ovus.pov: POV-Ray 3.7's ovus with a larger bottom, a larger top, the template's 1, 0.65, transformed, in CSG, with sturm, and one whose top radius is too big (a sphere, with POV-Ray's warning).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 3, -5> color rgb 0.3 }
background { rgb <0.2, 0.25, 0.35> }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.4 } }
ovus { 1, 0.65 pigment { rgb <1, 0.8, 0.5> } finish { phong 0.7 } translate <-2.5, 0, 0> }
ovus { 0.5, 0.8 pigment { rgb <0.5, 0.8, 1> } finish { phong 0.7 } translate <0, -0.5, 0> }
ovus { 0.8, 0.3 sturm pigment { rgb <0.6, 1, 0.5> } rotate <0, 0, -40> scale <1, 1.3, 1> translate <2.4, 0, 0> }
difference {
	ovus { 0.6, 0.4 }
	box { <-1, 0.2, -1>, <0, 2, 0> }
	pigment { rgb <1, 0.5, 0.5> } rotate 30*y translate <-1.3, -0.4, -2.2> }
intersection {
	ovus { 0.5, 0.45 inverse translate <0.2, 0, -0.6> }
	sphere { <0, 0.3, 0>, 0.8 }
	pigment { rgb <0.9, 0.9, 0.4> } translate <1.3, -0.2, -2.2> }
ovus { 0.3, 0.7 pigment { rgb <0.8, 0.5, 1> } translate <0, 1.6, 1.5> }
