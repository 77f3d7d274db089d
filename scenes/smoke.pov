// smoke.pov: smoke rising from the chimney of a small brick works, drifting off in the
// wind.
//
// Media features: absorption and isotropic scattering (textures/nimbus_media.inc,
// Nb_Smoke_Media) in a hollow, transparent box; the density (Nb_Plume_Density) is a POV-Ray
// function: a column widening and thinning upward, bent by the wind, modulated by granite
// and torn by a turbulence warp, clamped to [0, 1]. The sun's shadow rays run through the
// smoke (its sunlit side is brighter) and it casts a faint shadow. Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "nimbus_media.inc"

camera {
	location <-5, 2.5, -27>
	look_at <5.5, 8, 0>
	angle 52
}

light_source { <80, 70, -40> color rgb <1.3, 1.25, 1.15> parallel point_at <0, 0, 0> }
light_source { <-50, 80, -60> color rgb <0.15, 0.18, 0.24> shadowless }

sky_sphere {
	pigment {
		gradient y
		color_map {
			[0.0 rgb <0.85, 0.82, 0.78>]
			[0.3 rgb <0.45, 0.58, 0.8>]
			[1.0 rgb <0.2, 0.35, 0.7>]
		}
	}
}

plane {
	y, 0
	pigment { color rgb <0.25, 0.3, 0.15> }
	normal { bumps 0.3 scale 0.5 }
	finish { diffuse 0.7 ambient 0 }
}

// The chimney: brick, with a darker rim.
cylinder {
	<0, 0, 0>, <0, 6, 0>, 0.7
	pigment {
		brick color rgb 0.55, color rgb <0.5, 0.17, 0.1>
		brick_size <0.5, 0.17, 0.25>
		mortar 0.03
	}
	finish { diffuse 0.8 ambient 0 }
}
difference {
	cylinder { <0, 5.9, 0>, <0, 6.3, 0>, 0.85 }
	cylinder { <0, 5.8, 0>, <0, 6.4, 0>, 0.55 }
	pigment { color rgb 0.12 }
	finish { diffuse 0.8 ambient 0 }
}

// The smoke: a unit-space box stretched to 12 units high.
box {
	<-1, 0, -1.4>, <6, 1, 1.4>
	pigment { rgbt 1 }
	hollow
	interior {
		media {
			Nb_Smoke_Media(0.5, 0.9, 6)
			density { Nb_Plume_Density(0.2, 1.3, 4.5, 0.3) }
		}
	}
	scale <2.2, 11, 2.2>
	translate <0, 6.2, 0>
}

// The works the chimney belongs to, and low hills on the horizon.
union {
	box { <-6, 0, -1.5>, <0.2, 2.6, 3> }
	box { <-6.2, 2.6, -1.7>, <0.4, 2.8, 3.2> pigment { color rgb 0.15 } }
	pigment {
		brick color rgb 0.55, color rgb <0.45, 0.16, 0.1>
		brick_size <0.5, 0.17, 0.25>
		mortar 0.03
	}
	finish { diffuse 0.8 ambient 0 }
}
#declare Hill = sphere { 0, 1 scale <40, 5, 14> }
union {
	object { Hill translate <-60, -2, 120> }
	object { Hill scale <0.8, 1.2, 1> translate <10, -2.5, 140> }
	object { Hill translate <70, -1.5, 125> }
	pigment { color rgb <0.2, 0.27, 0.15> }
	finish { diffuse 0.6 ambient 0 }
}
