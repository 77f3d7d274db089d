// stratocumulus.pov: a sheet of stratocumulus over farmland, seen from the ground.
//
// Media features: the Stratocumulus preset of textures/clouds.inc: a wide, thin hollow box
// of Henyey-Greenstein scattering (type 5) with a little absorption and skylight
// emission, lit by a parallel sun through the sheet (self-shadowing makes the cloudlets'
// bases grey, the gaps show blue sky); the density is a function of noise at the
// cloudlets' size plus billows, cut flat at the base and clamped to [0, 1]. Method 3,
// no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

// This scene's values; a study (nimbus study --vary) or --declare may set them instead.
#ifndef (Stratocumulus_Cell) #declare Stratocumulus_Cell = 0.14; #end
#ifndef (Stratocumulus_Coverage) #declare Stratocumulus_Coverage = 0.68; #end
#include "clouds.inc"

camera { location <0, 1.5, -10> look_at <0, 9, 30> angle 70 }

light_source { <-40, 100, 40> color rgb <1.1, 1.05, 1> parallel point_at <0, 0, 0> }
light_source { <0, 100, -50> color rgb <0.25, 0.3, 0.4> shadowless }

sky_sphere {
	pigment {
		gradient y
		color_map { [0 rgb <0.72, 0.8, 0.9>] [0.3 rgb <0.38, 0.55, 0.85>] [1 rgb <0.15, 0.3, 0.7>] }
	}
}

// Fields in strips.
plane {
	y, 0
	pigment {
		gradient x
		color_map { [0 rgb <0.3, 0.36, 0.12>] [0.5 rgb <0.3, 0.36, 0.12>] [0.5 rgb <0.42, 0.38, 0.16>] [1 rgb <0.42, 0.38, 0.16>] }
		scale 12 rotate <0, 20, 0>
	}
	finish { diffuse 0.6 ambient 0 }
}

// The sheet, 150 units across, its base 10 units up.
#declare Stratocumulus_Scale = 75;
object { Stratocumulus() scale Stratocumulus_Scale translate <0, 8.5, 60> }
