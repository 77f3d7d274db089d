// cirrus.pov: cirrus streaks high over rolling country.
//
// Media features: the Cirrus preset of textures/clouds.inc: a wide, thin hollow box of
// Henyey-Greenstein scattering (type 5, eccentricity 0.4 for ice) lit by a parallel sun;
// the density is a function of bozo noise stretched along the wind and frayed by a
// turbulence warp, times a larger patch of noise, clamped to [0, 1]; thin enough to see
// the blue sky through it. Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "clouds.inc"

camera { location <0, 2, -10> look_at <0, 14, 30> angle 70 }

light_source { <60, 80, -20> color rgb <2.1, 2.05, 1.95> parallel point_at <0, 0, 0> }
light_source { <0, 100, -50> color rgb <0.25, 0.3, 0.4> shadowless }

sky_sphere {
	pigment {
		gradient y
		color_map { [0 rgb <0.65, 0.78, 0.95>] [0.3 rgb <0.25, 0.45, 0.85>] [1 rgb <0.08, 0.2, 0.6>] }
	}
}

// Rolling ground: low, wide hills of grass fading into the distance.
#declare Hill = sphere { 0, 1 scale <45, 5, 20> }
union {
	object { Hill translate <-70, -2, 150> }
	object { Hill scale <0.8, 1.4, 1> translate <-5, -3, 175> }
	object { Hill translate <60, -1.5, 160> }
	object { Hill scale <0.6, 0.7, 0.8> translate <25, -1.5, 110> }
	pigment { bozo color_map { [0 rgb <0.2, 0.3, 0.12>] [1 rgb <0.3, 0.36, 0.16>] } scale 8 }
	finish { diffuse 0.6 ambient 0 }
}
plane {
	y, 0
	pigment { bozo color_map { [0 rgb <0.22, 0.3, 0.12>] [1 rgb <0.32, 0.36, 0.16>] } scale <12, 1, 4> }
	finish { diffuse 0.6 ambient 0 }
}

// The cirrus sheet, 240 units across, 30 up.
#declare Cirrus_Scale = 120;
#declare Cirrus_Angle = 15;
object { Cirrus() scale Cirrus_Scale translate <0, 28, 90> }
