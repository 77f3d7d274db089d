// fireball.pov: a fireball rising over a burnt field at dusk.
//
// Media features: the Fireball preset of textures/fire.inc (over nimbus_media.inc): two
// media in one hollow sphere, a glowing core of emission with absorption (a function of
// billowing noise on a spherical falloff, through a colour map of heat) wrapped in a shell
// of soot (absorption, its own function density) that darkens its edge. Its light on the
// ground is a point light with media_interaction off. Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "fire.inc"

camera { location <0, 1.5, -14> look_at <0, 3.2, 0> angle 50 }

light_source {
	<0, 4, 0>
	color rgb <1, 0.5, 0.15> * 2
	fade_distance 5
	fade_power 2
	media_interaction off
}
light_source { <40, 30, 60> color rgb <0.08, 0.07, 0.09> }

sky_sphere {
	pigment {
		gradient y
		color_map { [0 rgb <0.35, 0.2, 0.15>] [0.15 rgb <0.1, 0.08, 0.12>] [0.5 rgb <0.02, 0.02, 0.05>] }
	}
}

plane {
	y, 0
	pigment {
		granite
		color_map { [0 rgb <0.12, 0.1, 0.08>] [1 rgb <0.04, 0.035, 0.03>] }
		scale 3
	}
	finish { diffuse 0.8 ambient 0 }
}
// Charred stumps.
#declare R = seed(3);
#for (I, 0, 11)
	cylinder {
		<0, 0, 0>, <0, 0.4 + 0.8 * rand(R), 0>, 0.12 + 0.08 * rand(R)
		translate <-10 + 20 * rand(R), 0, -4 + 12 * rand(R)>
		pigment { color rgb 0.03 }
		finish { diffuse 0.7 ambient 0 }
	}
#end

// The ball, 5 units across.
#declare Fireball_Scale = 2.5;
object { Fireball() scale Fireball_Scale translate <0, 4, 2> }
