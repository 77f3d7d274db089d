// stratus.pov: a low, grey overcast of stratus over a grey sea and a jetty.
//
// Media features: the Stratus preset of textures/clouds.inc: a wide hollow box of
// Henyey-Greenstein scattering (type 5), thick enough that little of the parallel sun gets
// through, so skylight emission makes it an even grey; the density is a function (a flat
// layer with soft faces and a gently undulating base, clamped to [0, 1]). The sea below is
// lit by the dim light that passes. Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "clouds.inc"

camera { location <0, 2, -10> look_at <0, 5, 30> angle 62 }

light_source { <-30, 100, 40> color rgb <0.6, 0.6, 0.58> parallel point_at <0, 0, 0> }
// The overcast's light on the ground.
light_source { <0, 100, -30> color rgb <0.35, 0.36, 0.38> shadowless }

background { color rgb <0.55, 0.58, 0.62> }

// The sea.
plane {
	y, 0
	pigment { color rgb <0.12, 0.14, 0.15> }
	normal { bumps 0.05 scale <4, 1, 1> }
	finish { diffuse 0.5 reflection 0.08 ambient 0 }
}

// A jetty running out to sea.
union {
	box { <-0.8, 0.6, -8>, <0.8, 0.8, 20> }
	#for (I, 0, 9)
		cylinder { <-0.7, -1, -6 + 3 * I>, <-0.7, 0.6, -6 + 3 * I>, 0.12 }
		cylinder { <0.7, -1, -6 + 3 * I>, <0.7, 0.6, -6 + 3 * I>, 0.12 }
	#end
	pigment { color rgb <0.25, 0.2, 0.15> }
	finish { diffuse 0.7 ambient 0 }
}

// The layer, 200 units across, its base 8 units up.
#declare Stratus_Scale = 100;
object { Stratus() scale Stratus_Scale translate <0, 6, 80> }
