// height_field from four kinds of PNG: 16-bit grey, 8-bit grey, a palette picture (its
// indices times 256) with water_level, and 8-bit RGB (red the high byte, green the low).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.2, -5.5> look_at <0, 0.2, 0> angle 50 }
light_source { <-4, 9, -6> rgb 1 }
light_source { <6, 5, -2> rgb 0.35 shadowless }
plane { y, -0.01 pigment { checker rgb 0.8 rgb 0.55 scale 0.5 } }
height_field { png "hf_grey16.png"
	translate <-0.5, 0, -0.5> scale <2, 1.2, 2> rotate 15*y translate <-1.2, 0, 1.1>
	pigment { gradient y color_map { [0 rgb <0.2, 0.5, 0.2>] [1 rgb <0.9, 0.8, 0.6>] } scale 1.2 }
	finish { phong 0.3 } }
height_field { "hf_grey8.png"
	translate <-0.5, 0, -0.5> scale <2, 0.8, 1.6> translate <1.2, 0, 1.1>
	pigment { rgb <0.7, 0.6, 0.9> } }
height_field { png "hf_palette.png" water_level 0.3
	translate <-0.5, 0, -0.5> scale <2, 0.9, 2> rotate -20*y translate <-1.2, 0, -1.2>
	pigment { rgb <0.9, 0.5, 0.3> } finish { specular 0.4 } }
height_field { png "hf_rgb8.png"
	translate <-0.5, 0, -0.5> rotate 180*y scale <1.8, 1, 1.8> translate <1.2, 0, -1.1>
	pigment { rgb <0.4, 0.7, 0.9> } }
