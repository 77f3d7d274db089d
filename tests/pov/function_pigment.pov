// function_pigment: pigment { function { } } with user expressions, functions.inc's
// f_* functions (noise, multifractals, pattern functions) and the value rules (> 1 wraps).
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -5.5> look_at <0, 0.4, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, -4> color rgb 0.4 shadowless }
#declare Ring = function(a, b) { abs(sin(a * 6) * cos(b * 6)) }
#declare Marb = function { pattern { marble turbulence 0.6 scale 0.7 } }
#declare Pig = function { pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } }
#declare Fbm = function { f_ridged_mf(x * 2, y * 2, z * 2, 0.8, 2.2, 5, 1, 2, 2) * 0.5 }
plane { y, 0
	pigment { function { select(mod(floor(x) + floor(z), 2), 0.3, 0.8, 0.3) + Ring(x, z) * 0.2 }
		color_map { [0 rgb <0.1, 0.15, 0.3>] [1 rgb <0.9, 0.85, 0.7>] } }
}
sphere { <-1.7, 0.8, 0>, 0.8
	pigment { function { f_noise3d(x * 4, y * 4, z * 4) }
		color_map { [0 rgb <0.8, 0.2, 0.1>] [0.5 rgb <1, 0.9, 0.3>] [1 rgb <0.2, 0.1, 0.5>] } }
}
sphere { <0, 0.8, 0.3>, 0.8
	pigment { function { Fbm(x, y, z) } color_map { [0 rgb 0.05] [1 rgb <0.4, 1, 0.5>] } }
}
sphere { <1.7, 0.8, 0>, 0.8
	pigment { function { f_granite(x * 0.5, y * 0.5, z * 0.5) + f_sphere(x, y, z, 0.5) * 0.3 }
		color_map { [0 rgb <0.2, 0.3, 0.9>] [1 rgb <1, 1, 1>] } }
}
box { <-2.6, 0, -1.6>, <2.6, 0.25, -1.3>
	// values above 1 wrap (1.25 -> 0.25), as POV-Ray's function patterns do
	pigment { function { x * 0.6 + 1.6 } color_map { [0 rgb <1, 0.2, 0.2>] [1 rgb <0.2, 1, 0.2>] } }
}
sphere { <0.9, 0.35, -0.8>, 0.35
	pigment { function { Marb(x, y, z) * 0.7 + Pig(x, y * 2, z).blue * 0.3 }
		color_map { [0 rgb <0.3, 0.1, 0>] [1 rgb <1, 0.8, 0.5>] } }
}
