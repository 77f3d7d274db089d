// fog_bank.pov: a bank of fog lying over a lake at dawn, hills and trees standing out of it.
//
// Media features: the Fog_Bank preset of textures/smoke.inc: Mie hazy scattering (type 2)
// with a little absorption and skylight emission in a wide, low hollow box, lit by a low
// parallel sun; the density is a function: dense up to a billowing top that fades into
// clear air, clamped to [0, 1]. Unlike ground_fog.pov (scene-level media) the fog is
// contained and ends in a soft edge. Method 3, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "smoke.inc"

camera { location <0, 5, -30> look_at <0, 2, 10> angle 55 }

light_source { <-200, 60, -20> color rgb <1.5, 1.3, 1.05> parallel point_at <0, 0, 0> }
light_source { <0, 300, -100> color rgb <0.12, 0.14, 0.2> shadowless }

sky_sphere {
	pigment {
		gradient y
		color_map { [0 rgb <1, 0.75, 0.55>] [0.1 rgb <0.6, 0.62, 0.75>] [0.5 rgb <0.25, 0.38, 0.7>] }
	}
}

// The lake and the hills beyond.
plane { y, 0 pigment { color rgb <0.05, 0.08, 0.1> } finish { diffuse 0.4 reflection 0.3 ambient 0 } }
union {
	sphere { 0, 1 scale <40, 9, 20> translate <-35, -2, 70> }
	sphere { 0, 1 scale <35, 12, 20> translate <30, -3, 80> }
	pigment { color rgb <0.14, 0.2, 0.1> }
	finish { diffuse 0.7 ambient 0 }
}
// Trees on a spit of land.
#declare R = seed(9);
#for (I, 0, 14)
	union {
		cylinder { <0, 0, 0>, <0, 1, 0>, 0.12 }
		cone { <0, 0.8, 0>, 0.9, <0, 4 + 2 * rand(R), 0>, 0 }
		translate <-20 + 3 * I + rand(R), 0, 15 + 6 * rand(R)>
		pigment { color rgb <0.04, 0.1, 0.05> }
		finish { diffuse 0.7 ambient 0 }
	}
#end

// The bank: 120 units across, dense to about 2 units (flattened: its coefficients follow
// the mean of the two scales).
#declare Fog_Bank_Scale = 30;
object { Fog_Bank() scale <60, 15, 60> translate <0, 0, 30> }
