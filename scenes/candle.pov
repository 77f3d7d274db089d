// candle.pov: a lit candle on a wooden table in a dark room.
//
// Media features: the Candle preset of textures/fire.inc (over nimbus_media.inc): emission
// with absorption in a hollow, transparent box; the density is a function (a teardrop
// whose tip is torn by rising noise, swaying and flickering over the clock: render
// +KFI0 +KFF24 for an animation) through a colour map of heat (white-yellow core, orange,
// red rim); a faint spherical glow around it. The flame's light is a point light with fade
// and media_interaction off (it lights the table, not the flame). Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "fire.inc"

camera {
	location <0, 3.4, -9>
	look_at <0, 1.7, 0>
	angle 36
}

#declare Flame_Pos = <0, 2.5, 0>;

// The flame's light, just above the wick; fade makes it a small, warm pool of light.
light_source {
	Flame_Pos + <0, 0.15, 0>
	color rgb <1.0, 0.62, 0.28> * 3
	fade_distance 2
	fade_power 2
	media_interaction off
}
// A faint cool fill from the window behind the camera.
light_source { <-8, 10, -12> color rgb <0.05, 0.06, 0.09> }

// The dark wall and the table top.
plane { -z, -9 pigment { color rgb <0.3, 0.24, 0.2> } finish { diffuse 0.8 ambient 0 } }
box {
	<-6, -1, -4>, <6, 0, 5>
	pigment {
		wood
		turbulence 0.05
		color_map {
			[0.0 rgb <0.42, 0.22, 0.10>]
			[0.6 rgb <0.30, 0.14, 0.06>]
			[1.0 rgb <0.18, 0.08, 0.03>]
		}
		scale 0.25
		rotate <0, 80, 5>
	}
	finish { diffuse 0.8 specular 0.3 roughness 0.02 ambient 0 }
}

// A small brass holder, the candle and its wick.
union {
	cylinder { <0, 0, 0>, <0, 0.12, 0>, 0.9 }
	torus { 0.85, 0.07 translate <0, 0.12, 0> }
	pigment { color rgb <0.8, 0.55, 0.2> }
	finish { diffuse 0.4 specular 0.6 roughness 0.01 metallic reflection 0.15 ambient 0 }
}
difference {
	cylinder { <0, 0.1, 0>, <0, 2.0, 0>, 0.45 }
	sphere { <0, 2.42, 0>, 0.45 }
	pigment { color rgb <0.92, 0.86, 0.74> }
	// A little emission for the glow of light inside the wax.
	finish { diffuse 0.9 emission <0.09, 0.05, 0.02> ambient 0 }
}
cylinder {
	<0, 1.9, 0>, <0, 2.22, 0>, 0.025
	pigment { color rgb 0.02 }
	finish { diffuse 0.5 ambient 0 }
}

// The flame: the unit preset, half a unit tall, on the wick (it sways over the clock).
#declare Candle_Scale = 0.5;
object { Candle() scale Candle_Scale translate Flame_Pos + <0, -0.28, 0> }

// A faint glow around the flame: emission only, fading with the square of the spherical
// falloff.
sphere {
	0, 1
	pigment { rgbt 1 }
	hollow
	interior {
		media {
			emission rgb <1, 0.55, 0.2> * 0.35
			density { spherical poly_wave 2 }
		}
	}
	scale 0.9
	translate Flame_Pos + <0, 0.05, 0>
}
