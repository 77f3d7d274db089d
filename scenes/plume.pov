// plume.pov: a plume of smoke from a bonfire on a hillside, drifting off in the wind.
//
// Media features: the Plume preset of textures/smoke.inc (over nimbus_media.inc):
// absorption with isotropic scattering (type 1) in a hollow, transparent box, lit by a
// parallel sun whose shadow rays run through the smoke; the density is a function: a
// column widening, thinning and bent downwind as it rises, its points moved by noise that
// grows with height and broken into puffs by a noise rising with the smoke, dense enough
// to shade its own far side, clamped to [0, 1]. Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "smoke.inc"

camera { location <-2, 1.6, -16> look_at <2.5, 5, 0> angle 55 }

light_source { <-60, 50, -40> color rgb <1.4, 1.35, 1.25> parallel point_at <0, 0, 0> }
light_source { <0, 80, -60> color rgb <0.15, 0.18, 0.24> shadowless }

sky_sphere {
	pigment {
		gradient y
		color_map { [0 rgb <0.8, 0.82, 0.85>] [0.3 rgb <0.45, 0.58, 0.8>] [1 rgb <0.2, 0.35, 0.7>] }
	}
}

plane {
	y, 0
	pigment { bozo color_map { [0 rgb <0.25, 0.3, 0.12>] [1 rgb <0.35, 0.33, 0.15>] } scale 3 }
	finish { diffuse 0.7 ambient 0 }
}
// The bonfire's heap of brush.
sphere { 0, 1 scale <1, 0.45, 1> pigment { color rgb <0.12, 0.08, 0.05> } finish { diffuse 0.7 ambient 0 } }
// A fence running across the field.
#for (I, 0, 12)
	cylinder { <-12 + 2 * I, 0, 6>, <-12 + 2 * I, 1.1, 6>, 0.06 pigment { color rgb <0.3, 0.22, 0.14> } }
#end
box { <-12, 0.8, 5.97>, <12, 0.9, 6.03> pigment { color rgb <0.3, 0.22, 0.14> } }

// The smoke: 3.5 units per container unit, about 10 high.
#declare Plume_Scale = 3.5;
object { Plume() scale Plume_Scale translate <0, 0.3, 0> }
