// height_field from a POT file (a GIF twice as wide: high bytes left, low bytes right, read
// as 16-bit heights) and from a GIF (palette index times 256), both read by src/io/gif.c.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.8, -4.6> look_at <0, 0.2, 0> angle 50 }
light_source { <-4, 9, -6> rgb 1 }
light_source { <6, 5, -2> rgb 0.35 shadowless }
plane { y, -0.01 pigment { checker rgb 0.8 rgb 0.55 scale 0.5 } }
height_field { pot "hf_pot.pot" smooth
	translate <-0.5, 0, -0.5> scale <2.2, 1, 2.2> rotate 20*y translate <-1.2, 0, 0>
	pigment { rgb <0.9, 0.7, 0.4> } finish { phong 0.4 } }
height_field { "hf_gif.gif" water_level 0.25
	translate <-0.5, 0, -0.5> scale <2, 0.9, 2> rotate -15*y translate <1.2, 0, 0>
	pigment { rgb <0.5, 0.7, 0.9> } }
