// torch.pov: a burning torch in an iron bracket on a castle wall at night.
//
// Media features: the Torch preset of textures/fire.inc (over nimbus_media.inc): two media
// in one hollow box, a flame of emission with absorption (a function of heat bent by the
// wind and torn by rising noise, through a colour map of heat) and a column of soot above
// it (absorption with no scattering, its own function density). The flame's light is a
// point light with fade and media_interaction off, lighting the wall. Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "fire.inc"

camera { location <-1.2, 1.6, -5.5> look_at <0, 1.7, 0> angle 45 }

light_source {
	<0.1, 2.3, -0.5>
	color rgb <1, 0.55, 0.2> * 2
	fade_distance 1.5
	fade_power 2
	media_interaction off
}
light_source { <-20, 30, -30> color rgb <0.02, 0.025, 0.04> }

background { color rgb <0.002, 0.003, 0.008> }

// The wall: stone blocks.
plane {
	-z, -0.6
	pigment {
		brick color rgb 0.12, color rgb <0.45, 0.42, 0.38>
		brick_size <0.8, 0.4, 0.5>
		mortar 0.04
	}
	normal { granite 0.3 scale 0.2 }
	finish { diffuse 0.8 ambient 0 }
}
plane { y, 0 pigment { color rgb <0.2, 0.18, 0.16> } finish { diffuse 0.8 ambient 0 } }

// The stick, its burning head of wrapped rags, and the bracket.
union {
	cylinder { <0, 0.8, 0>, <0, 2.0, 0>, 0.05 pigment { color rgb <0.3, 0.17, 0.08> } }
	cone { <0, 1.95, 0>, 0.07, <0, 2.15, 0>, 0.1 pigment { color rgb <0.06, 0.04, 0.03> } }
	difference {
		torus { 0.08, 0.015 translate <0, 1.5, 0> }
		plane { z, 0 }
	}
	box { <-0.02, 1.48, 0>, <0.02, 1.52, 0.6> }
	pigment { color rgb 0.08 }
	finish { diffuse 0.6 specular 0.2 ambient 0 }
	rotate <-10, 0, 0>
	translate <0, 0, -0.25>
}

// The flame, 0.7 units tall, on the head.
#declare Torch_Scale = 0.7;
object { Torch() scale Torch_Scale translate <0, 2.1, -0.6> }
