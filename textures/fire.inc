// fire.inc: fire presets (candle, camp fire, torch, fireball) that render the same in
// POV-Ray 3.7 and in nimbus.
//
//   #include "fire.inc"
//   object { Candle() scale 0.5 translate <0, 2.2, 0> }
//
// Built on nimbus_media.inc, the low-level base (Nb_Fire_Media: emission with absorption;
// Nb_Smoke_Media), which this file includes; clouds.inc and smoke.inc do the same. Only
// what both renderers reproduce pixel for pixel: method 3 without jitter, emission,
// absorption, function densities clamped to [0, 1] through a colour map (the density map
// gives the flame its colours).
//
// Every preset Name has the same interface:
//   Name_Param        global parameters with defaults given here (#ifndef), so a scene or
//                     a tool may #declare them before the #include, or again before a call;
//                     the macros read their values when called.
//   Name_Density()    the body of a density {} block in the container's unit coordinates:
//                     the flame's heat (0 to 1) through its colour map.
//   Name_Media()      the body of a complete media {} block, its density included.
//   Name()            the complete object: the hollow container of unit size with
//                     pigment { rgbt 1 } and interior { media { Name_Media() } } (the torch
//                     and the fireball add a second medium for their smoke).
// Emission and absorption are per unit of the container. A scene that scales the object by
// s sets Name_Scale = s as well, and the coefficients are divided by it, so the flame keeps
// its brightness at any size. Flames are self-lit: light sources do not change them (a
// scene lights its surroundings with a point light with media_interaction off).
// `clock` moves the flames (the tongues rise, the candle sways); clock = 0 is a still frame.
//
// Default study parameters, for a sheet that varies two parameters of a preset
// (a list of values, or from:to:count):
// study: Candle  Candle_Flicker=0,0.5,1  Candle_Height=0.6:1:3
// study: Campfire  Campfire_Height=0.8,1.3,1.8  Campfire_Turbulence=0.2:1:3
// study: Torch  Torch_Wind=0,0.5,1  Torch_Flicker=0.2:1:3
// study: Fireball  Fireball_Turbulence=0.2,0.6,1  Fireball_Smoke=0:1:3

#ifndef (Fire_Inc_Temp)
#declare Fire_Inc_Temp = version;
#version 3.7;

#include "nimbus_media.inc"

// The colour of heat, 0 (clear) to 1 (the white-yellow core), through deep red, orange and
// yellow: the density map of every flame here.
#declare Fire_Heat_Map = color_map {
	[0.00 rgb 0]
	[0.10 rgb <0.18, 0.015, 0>]
	[0.30 rgb <0.75, 0.12, 0.01>]
	[0.50 rgb <1, 0.38, 0.04>]
	[0.72 rgb <1, 0.68, 0.2>]
	[0.90 rgb <1, 0.9, 0.55>]
	[1.00 rgb <1, 0.97, 0.85>]
}

// ---- Candle: a small, still flame that sways and flickers over the clock ----
// Container: box { <-0.3, 0, -0.3>, <0.3, 1.25, 0.3> }; the wick's top at the origin, the
// flame a teardrop about Candle_Height tall and a fifth as wide.
//   Candle_Flicker  0-1     sway, change of height and torn tip (0: a perfectly still flame)
//   Candle_Height   0.5-1   flame height (container units)
//   Candle_Glow     5-40    emission per container unit
//   Candle_Samples  4-12    method 3 samples
//   Candle_Scale    > 0     the scale the scene gives the object (world units)
#ifndef (Candle_Flicker) #declare Candle_Flicker = 0.5; #end
#ifndef (Candle_Height) #declare Candle_Height = 0.9; #end
#ifndef (Candle_Glow) #declare Candle_Glow = 18; #end
#ifndef (Candle_Samples) #declare Candle_Samples = 8; #end
#ifndef (Candle_Scale) #declare Candle_Scale = 1; #end

#macro Candle_Density()
	#local F = Candle_Flicker;
	#local T = clock;
	#local H = Candle_Height * (1 + 0.12 * F * sin(2 * pi * 2.1 * T + 0.5));
	#local Sway = 0.05 * F * sin(2 * pi * 1.3 * T + 1);
	#local W = 0.13 * Candle_Height;
	#local C = 0.3 * H;
	// Distance from the teardrop's centre in units of its size: short below the centre,
	// long above, the tip torn by rising noise.
	#local D = function {
		sqrt((pow(x - Sway * y * y / (H * H), 2) + z * z) / (W * W)
		     + pow((y - C) / select(y - C, 0.3 * H, 0.7 * H), 2))
		+ 1.5 * F * max(0, y / H - 0.45) * (f_noise3d(9 * x, 5 * y - 9 * T, 9 * z) - 0.5)
	}
	function { min(1, max(0, (1 - D(x, y, z)) * 1.6 * (1 - 0.3 * y / H) * min(1, 0.35 + 4 * y / H))) }
	color_map { Fire_Heat_Map }
#end

#macro Candle_Media()
	Nb_Fire_Media(Candle_Glow / Candle_Scale, 2 / Candle_Scale, Candle_Samples)
	density { Candle_Density() }
#end

#macro Candle()
	box {
		<-0.3, 0, -0.3>, <0.3, 1.25, 0.3>
		pigment { rgbt 1 } hollow interior { media { Candle_Media() } }
	}
#end

// ---- Campfire: tongues of flame rising from a bed of embers ----
// Container: box { <-1, 0, -1>, <1, 2, 1> }; the fire's foot a disc of radius about 0.5 on
// y = 0, six tongues rising from it, the tallest to about Campfire_Height. Each tongue is
// white-yellow at its foot, where they crowd together, and orange to red toward its tip;
// a rising noise tears the tips and changes their heights, a second one makes them lick
// sideways (more with height).
//   Campfire_Height      0.6-1.9  height of the tallest tongue (container units)
//   Campfire_Turbulence  0-1      how torn and licking the tongues are (0: six smooth
//                                 teardrops)
//   Campfire_Glow        2-12     emission per container unit
//   Campfire_Seed        0-100    moves the noise: another fire
//   Campfire_Samples, _Scale  as for Candle
#ifndef (Campfire_Height) #declare Campfire_Height = 1.3; #end
#ifndef (Campfire_Turbulence) #declare Campfire_Turbulence = 0.6; #end
#ifndef (Campfire_Glow) #declare Campfire_Glow = 5; #end
#ifndef (Campfire_Seed) #declare Campfire_Seed = 0; #end
#ifndef (Campfire_Samples) #declare Campfire_Samples = 8; #end
#ifndef (Campfire_Scale) #declare Campfire_Scale = 1; #end

// The tongues: <x, z, height as a share of Campfire_Height, radius at the foot>.
#declare Campfire_Tongues = array[6] {
	<0, 0, 1, 0.2>, <0.22, 0.08, 0.72, 0.15>, <-0.2, 0.12, 0.8, 0.15>,
	<0.06, -0.22, 0.62, 0.14>, <-0.14, -0.16, 0.55, 0.13>, <0.16, 0.26, 0.5, 0.12>
}

#macro Campfire_Density()
	#local H = Campfire_Height;
	#local U = Campfire_Turbulence;
	#local T = clock;
	#local O = Campfire_Seed * 1.7;
	// Licking: the points are moved sideways by noise rising with the clock, more with
	// height.
	#local Dx = function { 0.4 * U * y * f_snoise3d(2.5 * x + O, 2.5 * y - 3 * T, 2.5 * z) }
	#local Dz = function { 0.4 * U * y * f_snoise3d(2.5 * x + 7, 2.5 * y - 3 * T, 2.5 * z + O) }
	// Tearing: each tongue's height varies with a rising noise, so tips break off.
	#local Tear = function {
		1 - 0.4 * U + 0.8 * U * f_noise3d(5 * x + O, 1.6 * y - 4 * T, 5 * z)
	}
	// One tongue at distance Cf_R from its axis, Cf_Q up it (0 at the foot, 1 at the
	// tip), Cf_W its radius at the foot. (Parameter names a scene will not have declared:
	// POV-Ray refuses a parameter named like an existing identifier.)
	#local Flame = function (Cf_R, Cf_Q, Cf_W) {
		max(0, 1 - Cf_R / (Cf_W * sqrt(max(0.01, 1 - Cf_Q)))) * max(0, 1 - Cf_Q)
	}
	function {
		min(1, max(0, 1.5 * (0
		#for (I, 0, 5)
			#local L = Campfire_Tongues[I];
			#local Cx = L.x; #local Cz = L.y; #local Hh = L.z * H; #local Wd = L.t;
			+ Flame(sqrt(pow(x + Dx(x, y, z) - Cx, 2) + pow(z + Dz(x, y, z) - Cz, 2)),
			        y / (Hh * Tear(x, y, z)), Wd)
		#end
		)))
	}
	color_map { Fire_Heat_Map }
#end

#macro Campfire_Media()
	Nb_Fire_Media(Campfire_Glow / Campfire_Scale, 0.5 / Campfire_Scale, Campfire_Samples)
	density { Campfire_Density() }
#end

#macro Campfire()
	box {
		<-1, 0, -1>, <1, 2, 1>
		pigment { rgbt 1 } hollow interior { media { Campfire_Media() } }
	}
#end

// ---- Torch: the flame of a burning torch, leaning in the wind, with sooty smoke ----
// Container: box { <-0.5, 0, -0.5>, <1, 1.6, 0.5> }; the torch's burning head (radius
// about 0.15) at the origin, the flame rising from it and bent to +x by the wind. The
// scene puts the stick below the origin. A second medium (Torch_Smoke_Media, absorption)
// adds the soot above the flame.
//   Torch_Wind     0-1     lean of the flame to +x (1: about 45 degrees at the tip)
//   Torch_Flicker  0-1     how torn and ragged the flame is
//   Torch_Height   0.6-1.3 flame height (container units)
//   Torch_Glow     3-20    emission per container unit
//   Torch_Soot     0-10    absorption of the smoke per container unit
//   Torch_Samples, _Scale  as for Candle
#ifndef (Torch_Wind) #declare Torch_Wind = 0.4; #end
#ifndef (Torch_Flicker) #declare Torch_Flicker = 0.6; #end
#ifndef (Torch_Height) #declare Torch_Height = 1; #end
#ifndef (Torch_Glow) #declare Torch_Glow = 7; #end
#ifndef (Torch_Soot) #declare Torch_Soot = 3; #end
#ifndef (Torch_Samples) #declare Torch_Samples = 8; #end
#ifndef (Torch_Scale) #declare Torch_Scale = 1; #end

// The flame's axis at height y: bent downwind with the square of the height.
#macro Torch_Axis()
	function { 0.55 * Torch_Wind * y * y }
#end

#macro Torch_Density()
	#local H = Torch_Height;
	#local F = Torch_Flicker;
	#local T = clock;
	#local Ax = Torch_Axis()
	#local Tear = function { f_noise3d(7 * x, 3 * y - 6 * T, 7 * z) - 0.45 }
	function {
		min(1, max(0, 1.7 * (max(0, 1 - sqrt(pow(x - Ax(x, y, z), 2) + z * z)
		                            / (0.2 * (1.1 - 0.7 * min(1, y / H))))
		                     * max(0, 1 - 0.8 * y / H) * (1 + 2.5 * F * Tear(x, y, z)))))
	}
	color_map { Fire_Heat_Map }
#end

#macro Torch_Media()
	Nb_Fire_Media(Torch_Glow / Torch_Scale, 1 / Torch_Scale, Torch_Samples)
	density { Torch_Density() }
#end

// The soot: a thin dark column above the flame's tip, along the same bent axis.
#macro Torch_Smoke_Media()
	#local H = Torch_Height;
	#local Ax = Torch_Axis()
	Nb_Smoke_Media(Torch_Soot / Torch_Scale, 0, 4)
	density {
		function {
			min(1, max(0, (1 - sqrt(pow(x - Ax(x, y, z), 2) + z * z) / (0.1 + 0.15 * y))
			              * min(1, max(0, (y - 0.7 * H) / 0.3)) * (1.6 - y)
			              * f_noise3d(6 * x, 4 * y - 5 * clock, 6 * z) * 1.5))
		}
	}
#end

#macro Torch()
	box {
		<-0.5, 0, -0.5>, <1, 1.6, 0.5>
		pigment { rgbt 1 } hollow
		interior { media { Torch_Media() } media { Torch_Smoke_Media() } }
	}
#end

// ---- Fireball: a turbulent ball of burning gas with dark smoky edges ----
// Container: sphere { 0, 1 }. A glowing core of radius about 0.6, torn by turbulence,
// wrapped in a shell of soot (Fireball_Smoke_Media, absorption) that darkens its edge.
//   Fireball_Turbulence  0-1    how torn the ball is (0: a smooth glowing sphere)
//   Fireball_Smoke       0-1    amount of soot at the edge
//   Fireball_Glow        2-15   emission per container unit
//   Fireball_Seed        0-100  moves the noise: another ball
//   Fireball_Samples, _Scale  as for Candle
#ifndef (Fireball_Turbulence) #declare Fireball_Turbulence = 0.6; #end
#ifndef (Fireball_Smoke) #declare Fireball_Smoke = 0.5; #end
#ifndef (Fireball_Glow) #declare Fireball_Glow = 6; #end
#ifndef (Fireball_Seed) #declare Fireball_Seed = 0; #end
#ifndef (Fireball_Samples) #declare Fireball_Samples = 10; #end
#ifndef (Fireball_Scale) #declare Fireball_Scale = 1; #end

// Billowing noise of the ball, shared by the fire and the soot (about 0 to 1.5).
#macro Fireball_Noise()
	#local O = Fireball_Seed * 1.7 + clock;
	function {
		abs(f_snoise3d(3 * x + O, 3 * y - clock, 3 * z))
		+ 0.5 * abs(f_snoise3d(7 * x, 7 * y - 2 * clock, 7 * z + O))
	}
#end

#macro Fireball_Density()
	#local U = Fireball_Turbulence;
	#local N = Fireball_Noise()
	function {
		min(1, max(0, 1.5 * (0.7 - sqrt(x * x + y * y + z * z) + U * 0.45 * (N(x, y, z) - 0.4))))
	}
	color_map { Fire_Heat_Map }
#end

#macro Fireball_Media()
	Nb_Fire_Media(Fireball_Glow / Fireball_Scale, 0.5 / Fireball_Scale, Fireball_Samples)
	density { Fireball_Density() }
#end

// The soot: a shell from r = 0.5 to 0.95, thickest where the noise is.
#macro Fireball_Smoke_Media()
	#local U = Fireball_Turbulence;
	#local N = Fireball_Noise()
	Nb_Smoke_Media(8 * Fireball_Smoke / Fireball_Scale, 0, Fireball_Samples)
	density {
		function {
			min(1, max(0, (1 - abs(sqrt(x * x + y * y + z * z) - 0.78) / 0.2)
			              * (0.3 + (0.5 + U) * N(x, y, z))))
		}
	}
#end

#macro Fireball()
	sphere {
		0, 1
		pigment { rgbt 1 } hollow
		interior { media { Fireball_Media() } media { Fireball_Smoke_Media() } }
	}
#end

#version Fire_Inc_Temp;
#end
