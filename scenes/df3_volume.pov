// df3_volume.pov: a volume rendering of a "CT scan" of a fossil ammonite, shown on a
// light table.
//
// Media features: density_file df3 (scenes/ammonite.df3, 80x80x32 8-bit voxels made by
// scenes/mkdf3.c) with tricubic interpolation (interpolate 2) through a colour map that
// works as a CT transfer function: the chamber filling glows faint blue, the septa amber
// and the dense shell white. Emission with absorption (textures/nimbus_media.inc,
// Nb_Glow_Media) in a hollow, transparent box that holds the df3's unit cube, scaled and
// tilted towards the viewer; several intervals so the thin walls are not missed. Method 3,
// no jitter. POV-Ray needs scenes/ on its library path to find the df3 (+L).
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "nimbus_media.inc"

camera {
	location <0, 6.5, -10>
	look_at <0, 2.1, 0>
	angle 44
}

light_source { <-6, 12, -8> color rgb 0.5 media_interaction off }

sky_sphere {
	pigment {
		gradient y
		color_map { [0 rgb <0.004, 0.006, 0.012>] [1 rgb <0.015, 0.02, 0.04>] }
	}
}

// The light table: a dark glass top over a faint grid.
box {
	<-6, -0.2, -4>, <6, 0, 4>
	pigment {
		gradient x
		color_map { [0 rgb 0.35] [0.04 rgb 0.35] [0.04 rgb 0.03] [1 rgb 0.03] }
	}
	finish { diffuse 0.8 specular 0.3 roughness 0.01 ambient 0 }
}
box {
	<-6, -0.2, -4>, <6, 0.001, 4>
	pigment {
		gradient z
		color_map { [0 rgb 0.35 transmit 0] [0.04 rgb 0.35 transmit 0] [0.04 rgbt 1] [1 rgbt 1] }
	}
	finish { diffuse 0.8 ambient 0 }
}

// The scan: the df3's unit cube, centred, 5.6 units wide and 2.24 thick (the grid's
// 80:80:32 proportions), standing tilted above the table.
box {
	0, 1
	pigment { rgbt 1 }
	hollow
	interior {
		media {
			Nb_Glow_Media(1.2, 0.5, 4, 8)
			density {
				density_file df3 "ammonite.df3"
				interpolate 2
				color_map {
					[0.00 rgb 0]
					[0.12 rgb 0]
					[0.18 rgb <0.01, 0.025, 0.08>]
					[0.30 rgb <0.02, 0.05, 0.15>]
					[0.55 rgb <0.9, 0.45, 0.1>]
					[0.85 rgb <1, 0.85, 0.6>]
					[1.00 rgb <1, 1, 0.95>]
				}
			}
		}
	}
	translate -0.5
	scale <5.6, 5.6, 2.24>
	rotate <30, 0, 0>
	rotate <0, -10, 0>
	translate <0, 2.75, 0>
}
