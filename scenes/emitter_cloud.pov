// emitter_cloud.pov: an evening cloud over the sea, built from density emitters.
//
// Media features: a density made of 11 spherical emitters (each strength*(1 - r^2)^2
// inside its radius, summed) multiplied by turbulent bozo noise (plus an offset) and
// clamped to [0, 1]: an arithmetic density tree. nimbus reads it in its own syntax
// (emitter { points {...} } under multiply, add and clamp, inside #ifdef (nimbus_version));
// POV-Ray, in the #else branch, gets exactly the same density as a function {} built by
// textures/nimbus_media.inc's Nb_Point_Emitters with the same pattern through
// function { pattern {} }, so both renderers draw the same cloud. Henyey-Greenstein
// scattering lit by a low parallel sun from behind (a bright rim), skylight as a little
// emission, reflected in the sea. Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "nimbus_media.inc"

camera {
	location <0, 2, -20>
	look_at <0, 5.5, 0>
	angle 60
}

// The evening sun, low behind the cloud and to the left.
light_source {
	<-100, 30, 120>
	color rgb <2.4, 1.5, 0.8>
	parallel
	point_at <0, 0, 0>
}

sky_sphere {
	pigment {
		gradient y
		color_map {
			[0.00 rgb <1.0, 0.55, 0.25>]
			[0.12 rgb <0.55, 0.45, 0.55>]
			[0.50 rgb <0.12, 0.18, 0.45>]
		}
	}
}

// The sea: dark water with long, low swells that reflect the sky and the cloud.
plane {
	y, 0
	pigment { color rgb <0.02, 0.05, 0.08> }
	normal { bumps 0.15 scale <6, 1, 1> }
	finish { diffuse 0.3 reflection 0.35 ambient 0 }
}

// The emitters: a heap of puffs, a broad base and a few towers rising from its middle.
#declare N_Puffs = 11;
#declare Puffs = array[N_Puffs] {
	<-6.5, 5.0, 6.5>, <-3.8, 4.6, 5.0>, <-1.0, 4.8, 7.0>, <2.0, 4.5, 5.5>, <5.0, 4.9, 6.8>,
	<7.2, 5.2, 5.6>, <-3.0, 6.8, 6.5>, <0.4, 7.4, 5.8>, <3.4, 6.9, 6.4>, <-0.8, 9.2, 6.2>,
	<1.6, 8.8, 6.6>
}
#declare Puff_Radius = 2.7;
#declare Puff_Strength = 0.8;

// Cloud media: HG scattering, absorption, emission for the sky's light.
#declare Cloud = media {
	Nb_Cloud_Media(1.2, 0.65, rgb <0.12, 0.09, 0.12>, 4)
	density {
#ifdef (nimbus_version)
		clamp {
			multiply {
				emitter {
					points {
						#for (I, 0, N_Puffs - 1)
							#if (I > 0) , #end Puffs[I]
						#end
						radius Puff_Radius strength Puff_Strength
					}
				}
				add { pattern { bozo scale 0.9 turbulence 0.6 octaves 4 } 0.2 }
			}, 0, 1
		}
#else
		#local Emitters = Nb_Point_Emitters(Puffs, Puff_Radius, Puff_Strength)
		#local Noise = function { pattern { bozo scale 0.9 turbulence 0.6 octaves 4 } }
		function { min(1, max(0, Emitters(x, y, z) * (Noise(x, y, z) + 0.2))) }
#end
		color_map { [0 rgb 0] [0.1 rgb 0] [0.4 rgb 1] [1 rgb 1] }
	}
}

// The container: a box around every emitter's sphere, in world space (the density is in
// world units, so the container is not scaled).
box {
	<-9.3, 1.8, 2.2>, <10, 12, 9.8>
	pigment { rgbt 1 }
	hollow
	interior { media { Cloud } }
}
