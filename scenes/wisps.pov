// wisps.pov: thin, curling strands of smoke rising from an incense stick in a dark room.
//
// Media features: the Wisps preset of textures/smoke.inc: Henyey-Greenstein scattering
// (type 5, eccentricity 0.4, a little blue) with a little absorption in a hollow box, lit
// from behind and to the side by a spotlight whose light runs through the strands; the
// density is a function: thin sheets where a curled noise crosses its middle, inside an
// envelope widening with height, clamped to [0, 1]. Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "smoke.inc"

camera { location <0, 1.4, -4> look_at <0, 1.4, 0> angle 40 }

// A shaft of light from a window at the back right.
light_source {
	<4, 5, 3>
	color rgb <2.2, 2.1, 1.9>
	spotlight
	point_at <0, 1.2, 0>
	radius 12 falloff 20
}
light_source { <-3, 4, -6> color rgb <0.04, 0.04, 0.05> }

background { color rgb <0.01, 0.01, 0.012> }
plane { -z, -3 pigment { color rgb 0.15 } finish { diffuse 0.7 ambient 0 } }
plane { y, 0 pigment { color rgb <0.2, 0.12, 0.07> } finish { diffuse 0.7 ambient 0 } }

// The holder and the stick, its glowing tip at y = 0.5.
box { <-0.6, 0, -0.08>, <0.3, 0.05, 0.08> pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.7 ambient 0 } }
cylinder { <-0.25, 0.05, 0>, <0, 0.5, 0>, 0.012 pigment { color rgb <0.35, 0.15, 0.1> } finish { diffuse 0.7 ambient 0 } }
sphere { <0, 0.5, 0>, 0.015 pigment { color rgb 0 } finish { emission <1, 0.3, 0.05> ambient 0 } }

#declare Wisps_Scale = 1.1;
object { Wisps() scale Wisps_Scale translate <0, 0.5, 0> }
