// skies_inc: skies.inc's declared sky_spheres S_Cloud1..5 (a sky_sphere value kind). Each
// sky_sphere statement replaces the one before, so the image shows the last: S_Cloud1 with
// a pigment layer appended and a rotation, which POV-Ray applies to every layer, the one
// written after it too. Every S_CloudN alone, in this camera, measured inf dB against povray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "skies.inc"

camera { location 0 look_at <0, 0.35, 1> angle 100 }
light_source { <10, 20, -10> rgb 1 }
sphere { <0, -1.2, 4>, 1 pigment { rgb 0.8 } finish { reflection 0.4 } }

#declare Sky3 = sky_sphere { S_Cloud3 }
sky_sphere { S_Cloud2 }
sky_sphere { Sky3 }
sky_sphere { S_Cloud4 }
sky_sphere { S_Cloud5 }
sky_sphere {
	S_Cloud1
	rotate 10 * z
	pigment { gradient x color_map { [0.0 rgbt <0, 0, 0, 1>] [0.9 rgbt <0, 0, 0, 1>]
					 [0.9 rgbt <1, 0.6, 0.2, 0.3>] [1.0 rgbt <1, 0.6, 0.2, 0.3>] }
		  scale 0.5 }
}
