// medical_head.pov: a CT scan of a head rendered three ways side by side, after the head
// and kidney figures of the early volume rendering papers (Levoy 1988, Drebin, Carpenter
// and Hanrahan 1988): left, emission with absorption through a colour map of Hounsfield
// units (soft tissue faint and warm, bone bright); middle, Levoy's isosurface of bone;
// right, Levoy's region boundaries (air/skin and tissue/bone surfaces), both shaded by
// the data's gradient.
//
// Media features: density_file nifti (scenes/data/phantom_head.nii.gz, a 3-D Shepp-Logan
// head phantom in CT-like Hounsfield units, 128^3 int16 voxels of 1.5 mm, made by
// scenes/data/tools/make_phantom.py; placed by the file's affine, in millimetres, the
// head's centre at the origin) with trilinear interpolation (interpolate 1); transfers: a
// colour map on HU values, levoy_isosurface, levoy_boundary and gradient_shade; emission
// with absorption (Nb_Glow_Media of textures/nimbus_media.inc) in hollow, transparent
// boxes that hold the scan's world bounds (+-96 mm). Each box and its density are turned
// from the scan's RAS axes (x right, y anterior, z superior) to the scene's (y up, the
// face towards the camera, not mirrored) and scaled from millimetres to scene units
// (0.01). Method 3, no jitter. POV-Ray reads no NIfTI files: it renders stand-in
// ellipsoids, so its image is not a comparison for this scene. A real scan to try in
// place of the phantom: Debian's mricron-data ships the Colin27 MRI head,
// /usr/share/mricron/templates/ch2.nii.gz (MRI intensities, not HU: the maps need other
// values).
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "nimbus_media.inc"

// The camera keeps the image's aspect (the three heads want a wide image, e.g. 960x400).
camera { location <0, 1.1, -7.5> look_at <0, 0.05, 0> right x * image_width / image_height angle 46 }

light_source { <-6, 8, -10> color rgb 0.6 media_interaction off }

background { color rgb <0.01, 0.012, 0.02> }

// A dark table under the three heads.
plane {
	y, -1.05
	pigment { color rgb 0.04 }
	finish { diffuse 0.6 specular 0.2 roughness 0.02 reflection 0.05 ambient 0 }
}

// Scan space (RAS millimetres) to scene space: z (superior) up, y (anterior) towards the
// camera at -z, x mirrored so the patient's right is on the viewer's left as when facing
// a person; 1 scene unit = 100 mm; turned 35 degrees to show the side of the head.
#declare Scan_To_Scene = transform {
	rotate -90 * x
	scale <-1, 1, 1>
	scale 0.01
	rotate 35 * y
}
// The scan's world bounds (voxel centres at +-95.25 mm, their cells to +-96 mm).
#declare Scan_Box = box { <-96.5, -96.5, -96.5>, <96.5, 96.5, 96.5> }
#declare Scan_File = "data/phantom_head.nii.gz"

// One container: the scan box, transparent, its media given by the caller.
#macro Head(Media, X)
	object {
		Scan_Box
		pigment { rgbt 1 }
		hollow
		interior { media { Media } }
		transform { Scan_To_Scene }
		translate <X, 0, 0>
	}
#end

// Gradient shading shared by the two surface renders: light from the upper left front,
// seen from the camera (directions in scene space).
#ifdef (nimbus_version)
#declare Shade = gradient_shade {
	light_direction <-0.5, 0.7, -0.5>
	view_direction <0, -0.1, -1>
	ambient 0.15
	diffuse 0.75
	specular 0.35
	phong_size 20
}
#end

// 1. Emission with absorption: the colour map on HU is the transfer function. Air and
// noise below -300 HU are clear, the scalp and brain (0-40 HU) a faint warm haze, the
// lesions (65 HU) glow orange through it, bone (1000 HU) is bright.
#declare Glow = media {
	Nb_Glow_Media(1.5, 0.8, 12, 16)
	density {
#ifdef (nimbus_version)
		density_file nifti Scan_File interpolate 1
		color_map {
			[-1000 rgb 0]
			[-300 rgb 0]
			[0 rgb <0.012, 0.006, 0.004>]
			[35 rgb <0.02, 0.01, 0.007>]
			[50 rgb <0.05, 0.03, 0.015>]
			[65 rgb <0.35, 0.12, 0.04>]
			[90 rgb <0.05, 0.03, 0.02>]
			[300 rgb <0.4, 0.38, 0.35>]
			[1000 rgb <5, 4.8, 4.5>]
		}
#else
		spherical
		color_map { [0 rgb 0] [0.05 rgb 0.8] [0.08 rgb 0.05] [1 rgb 0.08] }
		scale <69, 92, 81>
#end
	}
}

// 2. Levoy's isosurface of bone: opacity 0.95 where the scan is 400 HU, falling off over
// about two voxels of the local gradient, shaded.
#declare Bone = media {
	Nb_Glow_Media(1, 1, 4, 8)
	density {
#ifdef (nimbus_version)
		density_file nifti Scan_File interpolate 1
		levoy_isosurface { value 400 width 2 opacity 0.95 color rgb <1, 0.95, 0.85> }
		gradient_shade { Shade }
#else
		spherical
		color_map { [0 rgb 0] [0.05 rgb 2] [0.08 rgb 0] [1 rgb 0] }
		scale <69, 92, 81>
#end
	}
}

// 3. Levoy's region boundaries: air (-1000 HU), soft tissue (30 HU) and bone (1000 HU);
// the surfaces between them get their two regions' opacities and colours, weighted by the
// gradient: a translucent skin over an opaque skull.
#declare Regions = media {
	Nb_Glow_Media(1, 1, 4, 8)
	density {
#ifdef (nimbus_version)
		density_file nifti Scan_File interpolate 1
		levoy_boundary {
			[-1000 opacity 0 color rgb 0]
			[30 opacity 0.25 color rgb <1, 0.72, 0.6>]
			[1000 opacity 0.95 color rgb <1, 0.97, 0.9>]
		}
		gradient_shade { Shade }
#else
		spherical
		color_map { [0 rgb 0] [0.05 rgb 2] [0.08 rgb 0.2] [1 rgb 0.2] }
		scale <72, 95, 84>
#end
	}
}

Head(Glow, -2.3)
Head(Bone, 0)
Head(Regions, 2.3)
