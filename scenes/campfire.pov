// campfire.pov: a camp fire on a star of logs in a ring of stones, at night.
//
// Media features: the Campfire preset of textures/fire.inc (over nimbus_media.inc):
// emission with absorption in a hollow, transparent box; the density is a function (a
// cone of heat whose height is torn into tongues by noise stretched upward and moved
// sideways by a second noise, rising over the clock) through a colour map of heat; a
// dimmer outer medium for the glow. The fire's light is a faded point light with
// media_interaction off. Method 3, no jitter. A line of trees closes the view.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "fire.inc"

camera {
	location <0, 2.6, -8>
	look_at <0, 1.1, 0>
	angle 45
}

// The fire's light, low in the flames; fade keeps it a pool of light on the ground.
light_source {
	<0, 1.2, 0>
	color rgb <1.0, 0.5, 0.18> * 1.5
	fade_distance 1.6
	fade_power 2
	media_interaction off
}
// Moonlight.
light_source { <-30, 40, 20> color rgb <0.025, 0.03, 0.05> }

background { color rgb <0.001, 0.0015, 0.005> }

// Bare ground.
plane {
	y, 0
	pigment {
		granite
		color_map { [0 rgb <0.16, 0.13, 0.1>] [1 rgb <0.07, 0.06, 0.045>] }
		scale 2
	}
	normal { granite 0.2 scale 0.5 }
	finish { diffuse 0.8 ambient 0 }
}

// A ring of stones.
#declare R = seed(7);
#for (I, 0, 13)
	sphere {
		0, 1
		scale <0.32 + 0.1 * rand(R), 0.22 + 0.06 * rand(R), 0.28 + 0.08 * rand(R)>
		rotate <0, 360 * rand(R), 0>
		translate <1.6, 0.05, 0>
		rotate <0, I * 360 / 14, 0>
		pigment {
			granite
			color_map { [0 rgb 0.45] [1 rgb 0.2] }
			scale 0.3
		}
		normal { bumps 0.3 scale 0.1 }
		finish { diffuse 0.8 specular 0.1 ambient 0 }
	}
#end

// Logs, charred at their ends.
#declare Log = cylinder {
	<0, 0, -0.9>, <0, 0, 0.9>, 0.15
	pigment {
		gradient z
		color_map {
			[0.0 rgb 0.02]
			[0.2 rgb <0.2, 0.12, 0.06>]
			[0.8 rgb <0.2, 0.12, 0.06>]
			[1.0 rgb 0.02]
		}
		scale 1.8
		translate <0, 0, -0.9>
	}
	normal { bumps 0.6 scale <0.04, 0.04, 0.3> }
	finish { diffuse 0.8 ambient 0 }
}
// Five logs laid in a star, their charred inner ends raised on one another, low enough
// that the flames rise clear above them.
#for (I, 0, 4)
	object { Log rotate <12, 0, 0> translate <0, 0.17, 0.92> rotate <0, I * 72 + 18, 0> }
#end

// The flames: the unit preset scaled by 1.6, its foot among the logs.
#declare Campfire_Scale = 1.6;
object { Campfire() scale Campfire_Scale translate <0, 0.12, 0> }
// The glow about it.
sphere {
	0, 1
	pigment { rgbt 1 }
	hollow
	interior {
		media {
			emission rgb <1, 0.4, 0.1> * 0.08
			density { spherical poly_wave 2 }
		}
	}
	scale <2.2, 2.6, 2.2>
	translate <0, 1, 0>
}

// A dark line of trees against the night sky.
#declare R2 = seed(31);
#for (I, 0, 34)
	#local H = 4 + 4 * rand(R2);
	union {
		cone { <0, 0, 0>, 0.25 * H, <0, H, 0>, 0 }
		cylinder { <0, -0.5, 0>, <0, 0.2 * H, 0>, 0.3 }
		translate <-60 + 120 * I / 34 + 3 * rand(R2), 0, 50 + 15 * rand(R2)>
		pigment { color rgb <0.02, 0.03, 0.02> }
		finish { diffuse 0.6 ambient 0 }
	}
#end
