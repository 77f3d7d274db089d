// no_image, no_reflection and double_illuminate near a mirror and a light: the red
// sphere is seen only in the mirror (and casts its shadow), the green one only directly,
// the blue disc is lit from behind, its twin on the right is not.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 60 }
light_source { <3, 6, 4> color rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
plane { y, 0 pigment { checker rgb 0.8, rgb 0.4 } finish { diffuse 0.8 ambient 0.1 } }
box { <-3, 0, 2>, <3, 3, 2.2> pigment { rgb 0.2 } finish { reflection 0.8 ambient 0 diffuse 0.2 } }
sphere { <-1.5, 0.8, 0>, 0.8 pigment { rgb <1, 0.2, 0.2> } no_image }
sphere { <0.3, 0.6, -1>, 0.6 pigment { rgb <0.2, 1, 0.2> } finish { phong 0.5 } no_reflection }
disc { <1.6, 1.2, 0>, <0, 0, 1>, 0.5 pigment { rgb <0.3, 0.5, 1> } double_illuminate }
disc { <2.8, 1.2, 0>, <0, 0, 1>, 0.3 pigment { rgb <0.3, 0.5, 1> } }
union {
	sphere { <-0.6, 0.3, -2>, 0.3 }
	sphere { <-0.1, 0.3, -2.2>, 0.25 no_reflection 0 }
	pigment { rgb <1, 1, 0.3> } no_reflection
}
