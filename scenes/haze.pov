// haze.pov: a summer landscape of ranges of hills fading into a blue-white haze.
//
// Media features: the Haze preset of textures/smoke.inc: absorption, Mie hazy scattering
// (type 2) and emission (the skylight scattered toward the eye) in a hollow box that holds
// the landscape; the density falls exponentially with height (a function clamped to
// [0, 1]), so far hills fade into a pale veil while near ones keep their colours. Method 3,
// no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "smoke.inc"

camera { location <0, 6, -40> look_at <0, 5, 0> angle 55 }

light_source { <-300, 400, -200> color rgb <1.5, 1.45, 1.35> parallel point_at <0, 0, 0> }
light_source { <0, 300, -100> color rgb <0.15, 0.18, 0.25> shadowless }

sky_sphere {
	pigment {
		gradient y
		color_map { [0 rgb <0.75, 0.8, 0.88>] [0.2 rgb <0.4, 0.55, 0.85>] [1 rgb <0.15, 0.3, 0.7>] }
	}
}

plane { y, 0 pigment { color rgb <0.2, 0.3, 0.1> } finish { diffuse 0.7 ambient 0 } }
// Ranges of hills, one behind the other.
#declare R = seed(21);
#for (J, 0, 4)
	#for (I, 0, 6)
		sphere {
			0, 1
			scale <20 + 10 * rand(R), 6 + 5 * rand(R) + 3 * J, 15>
			translate <-90 + 30 * I + 15 * rand(R), -2, 20 + 60 * J>
			pigment { color rgb <0.15, 0.25, 0.08> }
			finish { diffuse 0.7 ambient 0 }
		}
	#end
#end

// The haze: 600 units across (the container's half-width is Haze_Scale).
#declare Haze_Scale = 300;
object { Haze() scale Haze_Scale translate <0, -1, 250> }
