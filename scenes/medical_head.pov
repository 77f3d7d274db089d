// medical_head.pov: a CT scan of a head rendered three ways side by side, after the head
// figures of the early volume rendering papers (Levoy 1988, Drebin, Carpenter and
// Hanrahan 1988): left, emission with absorption through colour maps of Hounsfield units
// (soft tissue a faint haze, the ventricles blue, the lesions orange, the skull a
// translucent white shell); middle, Levoy's isosurface of bone; right, Levoy's region
// boundaries (a translucent skin over the skull), both shaded by the data's gradient.
//
// Media features: density_file nifti (scenes/data/phantom_head.nii.gz, a 3-D Shepp-Logan
// head phantom in CT-like Hounsfield units, 128^3 int16 voxels of 1.5 mm, made by
// scenes/data/tools/make_phantom.py; placed by the file's affine, in millimetres, the
// head's centre at the origin) with trilinear interpolation (interpolate 1) and a Gaussian
// filter of one voxel; transfers: colour maps on HU values, levoy_isosurface,
// levoy_boundary and gradient_shade; emission and absorption as two media in one interior
// (Nb_Glow_Media of textures/nimbus_media.inc; the emission shaded, the absorption not),
// in hollow, transparent ellipsoids that hold the head and lie inside the scan's voxel
// centres (+-95.25 mm). Each container and its density are turned from the scan's RAS
// axes (x right, y anterior, z superior) to the scene's (y up, the face towards the
// camera, not mirrored) and scaled from millimetres to scene units (0.01). Method 3, 16 intervals of 10 samples, aa_level 1, no jitter. POV-Ray
// reads no NIfTI files: it renders stand-in ellipsoids, so its image is not a comparison
// for this scene. A real scan to try in place of the phantom: Debian's mricron-data ships
// the Colin27 MRI head, /usr/share/mricron/templates/ch2.nii.gz (MRI intensities, not HU:
// the maps need other values).
// povray-compare: no (POV-Ray reads no NIfTI files: its image shows stand-ins)
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "nimbus_media.inc"

// The camera keeps the image's aspect (the three heads want a wide image, e.g. 960x400).
camera { location <0, 1.1, -7.5> look_at <0, 0.05, 0> right x * image_width / image_height angle 48 }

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
// The container: an ellipsoid about 4 mm outside the scalp (half-axes 70, 94, 82 mm),
// inside the voxel centres (+-95.25 mm), so every sample lies in the data and the
// container's surface lies in air: no wall where the volume's outside (0 HU) would begin.
#declare Scan_Shape = sphere { 0, 1 scale <74, 95, 86> }
#declare Scan_File = "data/phantom_head.nii.gz"

// One container, transparent, holding the media the caller gives.
#macro Head(Media, X)
	object {
		Scan_Shape
		pigment { rgbt 1 }
		hollow
		interior { Media }
		transform { Scan_To_Scene }
		translate <X, 0, 0>
	}
#end

// The volume, the same for every density: trilinear, and smoothed by a Gaussian of one
// voxel when read (shared by all six densities: read once). Without the filter the
// shaded surfaces show wood-grain rings: the voxelised ellipsoids' terraces, which finer
// samples and tricubic interpolation do not remove.
#macro Scan()
	density_file nifti Scan_File interpolate 1 filter gaussian 1
#end

// The media: Nb_Glow_Media (textures/nimbus_media.inc) with only its emission or only its
// absorption, and the sampling of every medium here: one ray crosses at most 190 mm (127
// voxels); 16 intervals of 10 samples give 16 x (6 nodes + 6 midpoints + 1) = 208 samples
// (aa_level 1: no refinement), 0.9 mm apart on the longest chord, for shells 3-4 voxels
// thick. No jitter: the same image every run.
#macro Emission(E)
	Nb_Glow_Media(E, 0, 16, 10)
	aa_level 1
	jitter 0
#end
#macro Absorption(A)
	Nb_Glow_Media(0, A, 16, 10)
	aa_level 1
	jitter 0
#end

// Gradient shading of the two surface renders, like Levoy's: a light a little above and
// left of the viewer (the gradient, and so these directions, are in scene space).
#macro Shade()
	gradient_shade {
		light_direction <-2, 3, -7.5>
		view_direction <0, 1.1, -7.5>
		ambient 0.15
		diffuse 0.75
		specular 0.3
		phong_size 20
	}
#end

// Levoy's opacities are per voxel sample; as a medium's coefficient, per scene unit, an
// opacity alpha over one voxel (1.5 mm = 0.015 units) is about alpha / 0.015.
#declare Per_Voxel = 1 / 0.015;

// 1. Emission with absorption: colour maps on HU are the transfer functions. Air and
// noise below -400 HU are clear; the scalp (20 HU) and brain (35 HU) a faint warm haze
// (0.05 per unit, about 0.07 over the brain); the ventricles' fluid (8 HU) blue; the
// lesions (65 HU) orange and bright; bone (1000 HU) a white that saturates only where a
// ray runs along the skull (emission 1.8, absorption 2.5 per unit: about 0.1 at the front).
#declare Glow = interior {
	media {
		Emission(1)
		density {
#ifdef (nimbus_version)
			Scan()
			color_map {
				[-1000 rgb 0]
				[-400 rgb 0]
				[0 rgb <0.02, 0.03, 0.06>]
				[8 rgb <0.05, 0.12, 0.3>]
				[20 rgb <0.12, 0.06, 0.04>]
				[35 rgb <0.05, 0.035, 0.025>]
				[48 rgb <0.06, 0.04, 0.03>]
				[62 rgb <1.2, 0.45, 0.12>]
				[75 rgb <0.3, 0.12, 0.05>]
				[200 rgb <0.1, 0.09, 0.08>]
				[1000 rgb <1.6, 1.55, 1.45>]
			}
#else
			spherical
			color_map { [0 rgb 0] [0.05 rgb 0.8] [0.08 rgb 0.05] [1 rgb 0.08] }
			scale <69, 92, 81>
#end
		}
	}
	media {
		Absorption(1)
		density {
#ifdef (nimbus_version)
			Scan()
			color_map { [-1000 rgb 0] [-400 rgb 0] [0 rgb 0.1] [75 rgb 0.2] [200 rgb 0.4] [1000 rgb 2.5] }
#else
			spherical
			color_map { [0 rgb 0] [0.05 rgb 1] [0.08 rgb 0.1] [1 rgb 0.1] }
			scale <69, 92, 81>
#end
		}
	}
}

// 2. Levoy's isosurface of bone at 400 HU, two voxels wide: the emission shaded, the
// absorption (twice Per_Voxel: an optical depth of 2 across the shell at normal incidence,
// more where it is crossed obliquely and where the skull's inner surface follows) not, so
// the shell is opaque and shows its shading (one medium with both would saturate to a
// flat emission / absorption).
#declare Bone = interior {
	media {
		Emission(Per_Voxel)
		density {
#ifdef (nimbus_version)
			Scan()
			levoy_isosurface { value 400 width 2 opacity 1 color rgb <1, 0.95, 0.85> }
			Shade()
#else
			spherical
			color_map { [0 rgb 0] [0.05 rgb 2] [0.08 rgb 0] [1 rgb 0] }
			scale <69, 92, 81>
#end
		}
	}
	media {
		Absorption(2 * Per_Voxel)
		density {
#ifdef (nimbus_version)
			Scan()
			levoy_isosurface { value 400 width 2 opacity 1 }
#else
			spherical
			color_map { [0 rgb 0] [0.05 rgb 2] [0.08 rgb 0] [1 rgb 0] }
			scale <69, 92, 81>
#end
		}
	}
}

// 3. Levoy's region boundaries: air (-1000 HU), soft tissue (30 HU) and bone (1000 HU).
// Opacity is g a(v), g the HU step per voxel (about 500 at the skin), so the entries'
// opacities are per HU: crossing a boundary from f_k to f_k+1 gives an optical depth of
// (f_k+1 - f_k) (a_k + a_k+1) / 2 along its normal with the medium's Per_Voxel: the skin
// 1030 x 0.00025 / 2 = 0.13 (translucent), each of the skull's surfaces
// 970 x (0.00025 + 0.005) / 2 = 2.5 (opaque).
#declare Regions = interior {
	media {
		Emission(Per_Voxel)
		density {
#ifdef (nimbus_version)
			Scan()
			levoy_boundary {
				[-1000 opacity 0 color rgb 0]
				[30 opacity 0.00025 color rgb <1, 0.62, 0.48>]
				[1000 opacity 0.005 color rgb <1, 0.97, 0.9>]
			}
			Shade()
#else
			spherical
			color_map { [0 rgb 0] [0.05 rgb 2] [0.08 rgb 0.2] [1 rgb 0.2] }
			scale <72, 95, 84>
#end
		}
	}
	media {
		Absorption(Per_Voxel)
		density {
#ifdef (nimbus_version)
			Scan()
			levoy_boundary { [-1000 opacity 0] [30 opacity 0.00025] [1000 opacity 0.005] }
#else
			spherical
			color_map { [0 rgb 0] [0.05 rgb 2] [0.08 rgb 0.2] [1 rgb 0.2] }
			scale <72, 95, 84>
#end
		}
	}
}

Head(Glow, -2.3)
Head(Bone, 0)
Head(Regions, 2.3)
