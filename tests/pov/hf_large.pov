// A 2048 by 2048 height field from a function, smooth, seen at a grazing angle: the block
// grid and the grid walk carry a large field (also the benchmark of bench/bench.sh).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.9, -3.2> look_at <0, 0.25, 0> angle 60 }
light_source { <-6, 7, -3> rgb 1 }
light_source { <5, 4, -5> rgb 0.3 shadowless }
background { rgb <0.55, 0.7, 0.9> }
#declare F = function { 0.35 + 0.2 * sin(x * 17) * cos(y * 13) + 0.12 * sin((x + 2 * y) * 61) * cos(x * 47) + 0.04 * sin(x * 311) * sin(y * 277) }
height_field { function 2048, 2048 { F(x, y, z) } smooth water_level 0.2
	translate <-0.5, 0, -0.5> scale <6, 1, 6>
	pigment { gradient y color_map { [0.2 rgb <0.2, 0.4, 0.8>] [0.21 rgb <0.3, 0.6, 0.3>] [0.6 rgb <0.6, 0.5, 0.35>] [0.7 rgb 1] } }
	finish { phong 0.2 } }
