// vdb_plume.pov: a plume of smoke rising from a vent in a yard, read from an OpenVDB file.
//
// Media features: density_file vdb (scenes/data/plume.vdb, the float grid "density" of a
// smoke simulation made by scenes/data/tools/simulate_smoke.py: 64x96x64 voxels, sparse,
// its own transform standing the plume on y = 0, 2 units tall, centred on x = z = 0) with
// trilinear interpolation; absorption with isotropic scattering (Nb_Smoke_Media of
// textures/nimbus_media.inc) in a hollow, transparent box that holds the grid's world
// bounds, scaled 3x with it; a parallel sun whose shadow rays run through the smoke.
// Method 3, no jitter. POV-Ray reads no OpenVDB files: it renders a stand-in plume
// (Nb_Plume_Density), so its image is not a comparison for this scene.
// povray-compare: no (POV-Ray reads no OpenVDB files: its image shows a stand-in plume)
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "nimbus_media.inc"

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
#ifdef (nimbus_version)
				density_file vdb "data/plume.vdb" grid "density" interpolate 1
#else
				Nb_Plume_Density(0.15, 0.45, 0, 0.3)
				scale <1, 2, 1>
#end
			}
		}
	}
	scale Plume_Scale
}
