// blender_smoke.pov: one frame of a Blender Mantaflow fire-and-smoke cache
// (blender_smoke.vdb, made by bake_blender_smoke.py; see README) rendered from the grids
// Blender wrote, for tests/test_blender_vdb.sh. MODE (--declare MODE=n):
//   0  smoke: absorption and scattering from "density"
//   1  coloured smoke and fire: absorption from "density", scattering per channel from
//      "color_r", "color_g", "color_b" (Blender's colour times density), emission from
//      "flame" through a heat colour map
//   2  the container alone (no media): the empty image
//   3  as 0, through the df3 file and include file `nimbus convert` writes (DF3_FILE,
//      DF3_INC)
//   4  as 0 without `grid`: the default grid
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "nimbus_media.inc"
#ifndef (MODE) #declare MODE = 0; #end
camera { location <0, 1.4, -6> look_at <0, 1.4, 0> angle 40 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.02, 0.02, 0.03> }
#declare File = "blender_smoke.vdb";
#if (MODE = 3)
#include DF3_INC
#end
box {
	// the grids' index box (21 x 21 x 32 voxels of 3/32) in the cache's own units: voxel
	// (i, j, k) at (i, j, k) * 3/32, Blender's z up
	<-0.05, -0.05, -0.05>, <1.93, 1.93, 2.96>
	pigment { rgbt 1 }
	hollow
	interior {
#switch (MODE)
#case (0)
		media { absorption 6 scattering { 1, 4 } density { density_file vdb File grid "density" } }
#break
#case (1)
		media { absorption 6 density { density_file vdb File grid "density" } }
		media { scattering { 1, <4, 0, 0> } density { density_file vdb File grid "color_r" } }
		media { scattering { 1, <0, 4, 0> } density { density_file vdb File grid "color_g" } }
		media { scattering { 1, <0, 0, 4> } density { density_file vdb File grid "color_b" } }
		media { emission 3 density { density_file vdb File grid "flame" color_map { Nb_Fire_Map } } }
#break
#case (3)
		media {
			absorption 6 * Nb_Volume_Range.v scattering { 1, 4 * Nb_Volume_Range.v }
			density { density_file df3 DF3_FILE interpolate 1 transform Nb_Volume_Transform }
		}
#break
#case (4)
		media { absorption 6 scattering { 1, 4 } density { density_file vdb File } }
#break
#end
	}
	// Blender's z up to POV-Ray's y up: swapping y and z also turns Blender's right-handed
	// frame into POV-Ray's left-handed one, so nothing is mirrored; centred on x = z = 0
	matrix <1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0>
	translate <-0.9375, 0, -0.9375>
}
