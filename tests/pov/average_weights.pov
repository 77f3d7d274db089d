// average_weights.pov: `average` maps whose entries leave out the weight (POV-Ray reads it
// with Allow_Float: an entry that does not start with a number has weight 1), for pigments,
// normals and textures.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> angle 45 }
light_source { <-4, 6, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <-1.7, 1, 0>, 0.8
	pigment { average pigment_map {
		[function { abs(x) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
		[2 gradient y color_map { [0 rgb <0, 0, 1>] [1 rgb <0, 1, 0>] }]
		[bozo scale 0.3]
	} }
}
sphere { <0, 1, 0>, 0.8 pigment { rgb <1, 0.8, 0.5> }
	normal { average normal_map {
		[gradient x, -5.0 scallop_wave scale 0.5]
		[gradient y, -5.0 scallop_wave scale 0.5]
		[0.5 bumps 1 scale 0.1]
	} }
}
sphere { <1.7, 1, 0>, 0.8
	texture { average texture_map {
		[pigment { rgb <1, 0, 0> } finish { phong 1 }]
		[3 pigment { granite scale 0.5 } ]
	} }
}
