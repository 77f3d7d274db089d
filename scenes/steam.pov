// steam.pov: steam rising from a mug of tea on a window sill, against a dark room.
//
// Media features: the Steam preset of textures/smoke.inc: Henyey-Greenstein scattering
// (type 5, eccentricity 0.5, white) with a little emission in a hollow box, lit from
// behind by the window's sun (the forward lobe makes it glow); the density is a function:
// a swirling column that fades exponentially with height, clamped to [0, 1]. Method 3,
// no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "smoke.inc"

camera { location <0, 1.1, -3> look_at <0, 0.75, 0> angle 38 }

light_source { <-3, 6, 10> color rgb <2.2, 2.1, 1.9> parallel point_at <0, 0, 0> }
light_source { <2, 3, -5> color rgb <0.12, 0.12, 0.14> }

background { color rgb <0.02, 0.02, 0.025> }
plane { y, 0 pigment { color rgb <0.75, 0.72, 0.66> } finish { diffuse 0.7 ambient 0 } }

// The mug.
difference {
	cylinder { <0, 0, 0>, <0, 0.5, 0>, 0.25 }
	cylinder { <0, 0.05, 0>, <0, 0.6, 0>, 0.22 }
	pigment { color rgb <0.7, 0.15, 0.1> }
	finish { diffuse 0.7 specular 0.4 roughness 0.01 ambient 0 }
}
torus { 0.12, 0.03 rotate <90, 0, 0> translate <0.3, 0.28, 0> pigment { color rgb <0.7, 0.15, 0.1> } finish { diffuse 0.7 ambient 0 } }
cylinder { <0, 0.4, 0>, <0, 0.42, 0>, 0.22 pigment { color rgb <0.35, 0.18, 0.06> } finish { diffuse 0.5 specular 0.5 ambient 0 } }

#declare Steam_Scale = 0.75;
object { Steam() scale Steam_Scale translate <0, 0.42, 0> }
