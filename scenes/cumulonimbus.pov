// cumulonimbus.pov: a thunderstorm cloud towering over the plains, its anvil spreading.
//
// Media features: the Cumulonimbus preset of textures/clouds.inc: Henyey-Greenstein
// scattering (type 5) in a hollow box, lit by a parallel afternoon sun whose shadow rays
// run through the tower (its sunlit side bright, its base and the anvil's underside dark),
// and casting a shadow on the plain; the density is a function: a solid of revolution
// whose column, with cauliflower turrets, widens smoothly into a flat, frayed anvil blown
// downwind, clamped to [0, 1]. Method 3 in two intervals, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "clouds.inc"

camera { location <0, 1.5, -50> look_at <0, 22, 0> angle 62 }

light_source { <-80, 60, -40> color rgb <2.1, 1.95, 1.75> parallel point_at <0, 0, 0> }
light_source { <0, 100, -50> color rgb <0.22, 0.26, 0.35> shadowless }

sky_sphere {
	pigment {
		gradient y
		color_map { [0 rgb <0.7, 0.78, 0.88>] [0.3 rgb <0.35, 0.5, 0.8>] [1 rgb <0.12, 0.25, 0.6>] }
	}
}

// The plain, with a dusty road.
plane {
	y, 0
	pigment {
		bozo
		color_map { [0 rgb <0.4, 0.35, 0.18>] [1 rgb <0.3, 0.32, 0.14>] }
		scale <20, 1, 5>
	}
	finish { diffuse 0.6 ambient 0 }
}
box { <-1.5, 0, -60>, <1.5, 0.01, 200> pigment { color rgb <0.45, 0.4, 0.32> } finish { diffuse 0.6 ambient 0 } }

// The storm: 100 units across and 50 high.
#declare Cumulonimbus_Scale = 50;
object { Cumulonimbus() scale Cumulonimbus_Scale translate <0, 0, 60> }
