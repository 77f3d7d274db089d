// ground_fog.pov: morning fog lying in a valley between wooded hills.
//
// Media features: atmospheric (scene-level) media with Mie hazy scattering (type 2) and a
// little absorption, whose density falls with height (textures/nimbus_media.inc,
// Nb_Ground_Fog_Density: a function of y clamped to [0, 1]). Everything sits inside a large
// hollow sphere that is also the sky (an emitting gradient): without it, rays that meet
// nothing would run 2e10 units through the fog and come out black. The low sun lights the
// fog from ahead (the hazy lobe makes the backlit fog glow); hills and trees shadow it.
// Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "nimbus_media.inc"

camera {
	location <0, 8, -32>
	look_at <0, 2, 10>
	angle 55
}

// The morning sun, low behind the viewer on the left.
light_source { <-300, 220, -100> color rgb <1.5, 1.35, 1.1> }
light_source { <0, 300, -100> color rgb <0.12, 0.14, 0.2> shadowless }

// The fog.
media {
	method 3
	intervals 1
	samples 8
	scattering { 2, rgb 0.6 }
	absorption rgb 0.02
	// The skylight the fog scatters into the shade.
	emission rgb <0.1, 0.11, 0.13>
	density { Nb_Ground_Fog_Density(3.5) }
}

// The sky, a hollow emitting sphere enclosing the scene (and holding the fog).
sphere {
	0, 600
	hollow
	pigment {
		gradient y
		color_map {
			[0.00 rgb <0.9, 0.8, 0.65>]
			[0.08 rgb <0.55, 0.65, 0.85>]
			[0.40 rgb <0.25, 0.4, 0.75>]
		}
		scale 600
	}
	finish { emission 1 diffuse 0 ambient 0 }
}

// The valley floor and the hills on either side.
#declare Land = union {
	plane { y, 0 }
	sphere { 0, 1 scale <28, 7, 40> translate <-30, -1, 15> }
	sphere { 0, 1 scale <30, 9, 35> translate <34, -2, 30> }
	sphere { 0, 1 scale <40, 12, 20> translate <-5, -3, 90> }
	sphere { 0, 1 scale <18, 5, 14> translate <16, -1.5, -4> }
}
object {
	Land
	pigment {
		bozo
		color_map { [0 rgb <0.16, 0.26, 0.08>] [1 rgb <0.28, 0.34, 0.12>] }
		scale 4
	}
	normal { bumps 0.2 scale 0.4 }
	finish { diffuse 0.8 ambient 0 }
}

// Conifers scattered on the hills, set on the ground with trace().
#declare Tree = union {
	cylinder { <0, -0.5, 0>, <0, 0.8, 0>, 0.12 pigment { color rgb <0.2, 0.12, 0.06> } }
	cone { <0, 0.6, 0>, 0.9, <0, 3.4, 0>, 0 pigment { color rgb <0.05, 0.14, 0.06> } }
	finish { diffuse 0.7 ambient 0 }
}
#declare R = seed(11);
#for (I, 0, 59)
	#local P = <-45 + 90 * rand(R), 50, -10 + 60 * rand(R)>;
	#local N = <0, 0, 0>;
	#local H = trace(Land, P, -y, N);
	// Keep the valley floor clear for the fog.
	#if (N.y > 0 & H.y > 1.2)
		object { Tree scale 0.8 + 0.6 * rand(R) translate H }
	#end
#end
