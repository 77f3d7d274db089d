// pigment_pattern and image_pattern as patterns: in a pigment (with turbulence and a
// colour map), a normal, a texture_map and a media density; image_pattern of the include
// path's test.png, once and repeated.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 8, -6> color rgb 1 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, 0
	pigment { pigment_pattern { checker rgb <1, 0.2, 0.2>, rgb <0.1, 0.1, 0.9> scale 0.7 }
		turbulence 0.2 color_map { [0 rgb <0, 0.3, 0>] [0.4 rgb 1] [1 rgb <1, 0.8, 0>] } }
}
sphere { <-2.2, 1, 0>, 1
	pigment { rgb <0.9, 0.7, 0.5> }
	normal { pigment_pattern { bozo color_map { [0 rgb 0] [1 rgb 1] } scale 0.25 } 0.8 }
	finish { phong 0.5 }
}
sphere { <0, 1, 0.5>, 1
	texture { pigment_pattern { gradient x color_map { [0 rgb 0] [1 rgb <1, 1, 1>] } scale 0.5 }
		texture_map { [0.3 pigment { rgb <0.8, 0.1, 0.1> }] [0.7 pigment { rgb <0.9, 0.9, 0.2> } finish { phong 1 }] } }
}
box { <1.3, 0, -1>, <3.3, 2, -0.99>
	pigment { image_pattern { png "test.png" interpolate 2 once } color_map { [0 rgb <0, 0, 0.4>] [1 rgb <1, 0.6, 0.2>] }
		scale 2 translate <1.3, 0, 0> }
	finish { ambient 0.3 }
}
sphere { <2.3, 1, 1.5>, 0.8
	pigment { image_pattern { png "test.png" map_type 1 } frequency 2 color_map { [0 rgb 0] [1 rgb <0.3, 1, 0.3>] } }
}
box { <-1, 2.2, -1.5>, <1, 3, -1> hollow
	pigment { rgbt 1 }
	interior { media { emission 0.8 density { pigment_pattern { gradient y color_map { [0 rgb 0] [1 rgb 1] } scale 0.4 }
		color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.2>] } } } }
}
