// quick_color.pov: at +Q5 and below POV-Ray draws a pigment's quick_color in its place,
// in pigment_map entries and on the sky too (at +Q6 and up the scene is unchanged).
// povray-options: +Q5
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.6, 0> }
light_source { <-5, 6, -5> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb 1] [1 rgb <0.2, 0.3, 0.8>] }
	quick_color rgb <0.5, 0.6, 0.9> } }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 quick_color rgb <0.3, 0.5, 0.3> } }
sphere { <-1.2, 1, 0>, 0.9 pigment { granite quick_color rgb <1, 0, 0> } }
sphere { <1.2, 1, 0>, 0.9 pigment { gradient x pigment_map {
	[0 rgb <0, 0, 1>]
	[1 checker rgb 1 rgb 0 scale 0.2 quick_color rgb <1, 1, 0>] } } }
