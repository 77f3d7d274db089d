// cumulus.pov: a summer cumulus over a meadow.
//
// Media features: the Cumulus preset of textures/clouds.inc (over nimbus_media.inc):
// contained media in a hollow, transparent sphere; Henyey-Greenstein scattering (type 5,
// eccentricity 0.7) with a little absorption and emission for the skylight, lit by a
// parallel sun whose shadow rays run through the cloud (self-shadowing: bright sunlit
// tops, a grey flat base) and cast the cloud's shadow on the ground; the density is a
// function: blobs for the dome and its turrets with billow noise on their edge,
// clamped to [0, 1]. Method 3, no jitter. Sky: a sky_sphere gradient.
#version 3.7;
global_settings { assumed_gamma 1.0 }

// This scene's values; a study (nimbus study --vary) or --declare may set them instead.
#ifndef (Cumulus_Billow) #declare Cumulus_Billow = 0.8; #end
#ifndef (Cumulus_Coverage) #declare Cumulus_Coverage = 0.65; #end
#include "clouds.inc"

camera {
	location <0, 1.6, -16>
	look_at <0, 7, 0>
	angle 58
}

// The sun, high on the left and a little behind the viewer.
light_source {
	<-60, 70, -25>
	color rgb <2.2, 2.05, 1.85>
	parallel
	point_at <0, 0, 0>
}
// Sky fill for the ground only: shadowless lights never light media.
light_source { <0, 100, -50> color rgb <0.25, 0.3, 0.4> shadowless }

sky_sphere {
	pigment {
		gradient y
		color_map {
			[0.00 rgb <0.75, 0.85, 0.95>]
			[0.25 rgb <0.35, 0.55, 0.90>]
			[1.00 rgb <0.12, 0.28, 0.70>]
		}
	}
}

// The meadow.
plane {
	y, 0
	pigment {
		bozo
		color_map { [0 rgb <0.18, 0.32, 0.08>] [1 rgb <0.35, 0.45, 0.12>] }
		scale <6, 1, 2>
	}
	finish { diffuse 0.5 ambient 0 }
}

// The cloud: the unit preset scaled 11 times (its coefficients follow Cumulus_Scale).
#declare Cumulus_Scale = 15;
object { Cumulus() scale Cumulus_Scale translate <-1, 13, 22> }

// Low hills on the horizon.
#declare Hill = sphere { 0, 1 scale <30, 4, 12> }
union {
	object { Hill translate <-45, -1.5, 90> }
	object { Hill scale <0.8, 1.3, 1> translate <5, -2.5, 110> }
	object { Hill translate <55, -1, 95> }
	pigment { color rgb <0.22, 0.33, 0.16> }
	finish { diffuse 0.5 ambient 0 }
}
