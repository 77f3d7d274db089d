// vdb_plume.pov (bench): the set-up of scenes/vdb_plume.pov - a plume of smoke from
// scenes/data/plume.vdb (float grid "density") in a yard, trilinear, Nb_Smoke_Media, a
// parallel sun - for bench/volume.sh, which renders it three ways at the same size:
//   nimbus, from the VDB file (the default);
//   nimbus and POV-Ray, with Use_Df3 declared, from the same voxels as a 16-bit df3 file
//   (bench/volume.sh writes it and plume_df3.inc, which names the file and places it on
//   the grid's voxels: Plume_Df3, Plume_Df3_Scale, Plume_Df3_Translate).
// Plume_Vdb may be declared to name the VDB file (default ../scenes/data/plume.vdb).
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "nimbus_media.inc"

#ifdef (Use_Df3)
#include "plume_df3.inc"
#end
#ifndef (Plume_Vdb)
#declare Plume_Vdb = "../scenes/data/plume.vdb";
#end

camera { location <-1.5, 3.2, -12> look_at <0, 2.9, 0> angle 42 }

light_source { <-50, 60, -35> color rgb <1.4, 1.35, 1.25> parallel point_at <0, 0, 0> }
light_source { <20, 80, -60> color rgb <0.14, 0.17, 0.22> shadowless }

sky_sphere {
	pigment {
		gradient y
		color_map { [0 rgb <0.75, 0.78, 0.82>] [0.35 rgb <0.4, 0.52, 0.75>] [1 rgb <0.18, 0.3, 0.62>] }
	}
}

// Paving slabs.
plane {
	y, 0
	pigment {
		checker color rgb <0.42, 0.4, 0.37> color rgb <0.36, 0.35, 0.33>
		scale 1.5
	}
	finish { diffuse 0.75 ambient 0 }
}
// The vent the smoke comes from: a low iron ring around the simulation's source disc
// (radius 4 voxels = 0.25 units after the 3x scale).
difference {
	cylinder { <0, 0, 0>, <0, 0.12, 0>, 0.45 }
	cylinder { <0, 0.02, 0>, <0, 0.2, 0>, 0.33 }
	pigment { color rgb <0.08, 0.07, 0.065> }
	finish { diffuse 0.6 specular 0.2 ambient 0 }
}
// A wall behind, to catch the plume's shadow.
box {
	<-12, 0, 5>, <12, 7, 5.5>
	pigment { color rgb <0.62, 0.55, 0.47> }
	finish { diffuse 0.8 ambient 0 }
}

// The smoke: the grid spans x, z in [-2/3, 2/3] and y in [0, 2] in its own units; the box
// holds that with a margin, and both are scaled together (Plume_Scale units per file
// unit), so the coefficients are divided by the scale to keep the look when it changes.
#declare Plume_Scale = 3;
box {
	<-0.7, 0, -0.7>, <0.7, 2.02, 0.7>
	pigment { rgbt 1 }
	hollow
	interior {
		media {
			Nb_Smoke_Media(6 / Plume_Scale, 8 / Plume_Scale, 8)
			density {
#ifdef (Use_Df3)
				density_file df3 Plume_Df3 interpolate 1
				scale Plume_Df3_Scale
				translate Plume_Df3_Translate
#else
#ifdef (nimbus_version)
				density_file vdb Plume_Vdb grid "density" interpolate 1
#else
#error "POV-Ray reads no OpenVDB files: declare Use_Df3 (bench/volume.sh does)"
#end
#end
			}
		}
	}
	scale Plume_Scale
}
