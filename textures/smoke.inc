// smoke.inc: smoke, steam, fog and haze presets (plume, wisps, steam, fog bank, haze) that
// render the same in POV-Ray 3.7 and in nimbus.
//
//   #include "smoke.inc"
//   object { Plume() scale 4 translate <0, 6, 0> }
//
// Built on nimbus_media.inc, the low-level base (Nb_Smoke_Media: absorption with isotropic
// scattering), which this file includes; clouds.inc and fire.inc do the same. Only what
// both renderers reproduce pixel for pixel: method 3 without jitter, scattering types 1-5,
// absorption, emission, function densities clamped to [0, 1] (POV-Ray wraps values
// above 1).
//
// Every preset Name has the same interface:
//   Name_Param        global parameters with defaults given here (#ifndef), so a scene or
//                     a tool may #declare them before the #include, or again before a call;
//                     the macros read their values when called.
//   Name_Density()    the body of a density {} block in the container's unit coordinates.
//   Name_Media()      the body of a complete media {} block, its density included.
//   Name()            the complete object: the hollow container of unit size with
//                     pigment { rgbt 1 } and interior { media { Name_Media() } }.
// Coefficients are per unit of the container. A scene that scales the object by s sets
// Name_Scale = s as well, and the coefficients are divided by it, so the medium keeps its
// look at any size. Scattering media are lit by light sources that cast shadows (a
// parallel sun); shadowless lights do not light media. `clock` makes the smoke rise.
//
// Default study parameters, for a sheet that varies two parameters of a preset
// (a list of values, or from:to:count):
// study: Plume  Plume_Wind=0,0.5,1  Plume_Turbulence=0.1:0.9:3
// study: Wisps  Wisps_Curl=0.2,0.6,1  Wisps_Width=0.05:0.25:3
// study: Steam  Steam_Fade=0.15,0.3,0.6  Steam_Turbulence=0.2:1:3
// study: Fog_Bank  Fog_Bank_Height=0.3,0.6,0.9  Fog_Bank_Lumps=0:1:3
// study: Haze  Haze_Amount=0.5,1.5,4  Haze_Height=0.1:0.5:3

#ifndef (Smoke_Inc_Temp)
#declare Smoke_Inc_Temp = version;
#version 3.7;

#include "nimbus_media.inc"

// ---- Plume: a column of smoke that widens, thins and drifts as it rises ----
// Container: box { <-1, 0, -1>, <2, 3, 1> }; the source (radius Plume_Radius) at the
// origin, the smoke rising 3 units and drifting to +x with the wind.
//   Plume_Wind        0-1      drift at the top (1: 1.5 units to +x)
//   Plume_Turbulence  0-1      how much the column breaks into distinct puffs and billows
//                              (0: a smooth column)
//   Plume_Radius      0.05-0.4 radius at the source (container units)
//   Plume_Opacity     2-20     extinction per container unit (absorption + scattering);
//                              10 shades the puffs' far side (self-shadowing)
//   Plume_Albedo      0-1      share of the extinction that scatters (0: black soot,
//                              1: white)
//   Plume_Seed        0-100    moves the noise: another plume
//   Plume_Samples     4-12     method 3 samples (cost grows with their square in light)
//   Plume_Scale       > 0      the scale the scene gives the object (world units)
#ifndef (Plume_Wind) #declare Plume_Wind = 0.5; #end
#ifndef (Plume_Turbulence) #declare Plume_Turbulence = 0.5; #end
#ifndef (Plume_Radius) #declare Plume_Radius = 0.15; #end
#ifndef (Plume_Opacity) #declare Plume_Opacity = 10; #end
#ifndef (Plume_Albedo) #declare Plume_Albedo = 0.35; #end
#ifndef (Plume_Seed) #declare Plume_Seed = 0; #end
#ifndef (Plume_Samples) #declare Plume_Samples = 7; #end
#ifndef (Plume_Scale) #declare Plume_Scale = 1; #end

#macro Plume_Density()
	#local R0 = Plume_Radius;
	#local U = Plume_Turbulence;
	#local Wd = 1.5 * Plume_Wind / 9;
	#local O = Plume_Seed * 1.7;
	#local T = clock;
	// The points are moved by noise growing with height (billows), then measured from
	// the bent axis; the density falls as the column widens (the smoke spreads out).
	#local Dx = function { 0.35 * U * y * f_snoise3d(1.5 * x + O, 1.5 * y - T, 1.5 * z) }
	#local Dz = function { 0.35 * U * y * f_snoise3d(1.5 * x + 5, 1.5 * y - T, 1.5 * z + O) }
	#local Rad = function { R0 + 0.28 * y }
	#local Dist = function {
		sqrt(pow(x + Dx(x, y, z) - Wd * y * y, 2) + pow(z + Dz(x, y, z), 2))
		/ Rad(x, y, z)
	}
	// Puffs: the smoke leaves the fire in gusts, so a noise moving up with the smoke
	// splits the column into billows with clear gaps between them, more so with more
	// turbulence; the puffs grow as the column widens.
	#local Puff = function {
		f_noise3d(3.5 * (x + Dx(x, y, z)) / (1 + 0.6 * y) + O, 3 * y / (1 + 0.6 * y) - 2 * T,
		          3.5 * (z + Dz(x, y, z)) / (1 + 0.6 * y))
		+ 0.3 * f_noise3d(7 * x + O, 7 * y - 3 * T, 7 * z + 3)
	}
	function {
		min(1, max(0, 5 * ((1 - Dist(x, y, z)) * 0.8 + U * (1.5 * Puff(x, y, z) - 1.05))))
		* min(1, max(0, 1.6 * R0 / Rad(x, y, z) * min(1, (3 - y) / 0.5)))
	}
#end

#macro Plume_Media()
	Nb_Smoke_Media(Plume_Opacity * (1 - Plume_Albedo) / Plume_Scale,
	               Plume_Opacity * Plume_Albedo / Plume_Scale, Plume_Samples)
	density { Plume_Density() }
#end

#macro Plume()
	box {
		<-1, 0, -1>, <2, 3, 1>
		pigment { rgbt 1 } hollow interior { media { Plume_Media() } }
	}
#end

// ---- Wisps: thin curling strands, as from an incense stick or a snuffed candle ----
// Container: box { <-0.5, 0, -0.5>, <0.5, 2, 0.5> }; the source at the origin. A laminar
// thread that rises, starts to curl and breaks into thin sheets and strands.
//   Wisps_Curl     0-1.2     how much the strands wander and curl
//   Wisps_Width    0.03-0.3  thickness of the strands (share of the noise's range)
//   Wisps_Opacity  5-60      extinction per container unit
//   Wisps_Seed, _Samples, _Scale  as for Plume
#ifndef (Wisps_Curl) #declare Wisps_Curl = 0.6; #end
#ifndef (Wisps_Width) #declare Wisps_Width = 0.12; #end
#ifndef (Wisps_Opacity) #declare Wisps_Opacity = 25; #end
#ifndef (Wisps_Seed) #declare Wisps_Seed = 0; #end
#ifndef (Wisps_Samples) #declare Wisps_Samples = 10; #end
#ifndef (Wisps_Scale) #declare Wisps_Scale = 1; #end

#macro Wisps_Density()
	#local C = Wisps_Curl;
	#local Wd = Wisps_Width;
	#local O = Wisps_Seed * 1.7;
	#local T = clock;
	// Curl: the points swirl about a noise that grows with height.
	#local Dx = function { 0.3 * C * y * f_snoise3d(2 * x + O, 1.2 * y - T, 2 * z) }
	#local Dz = function { 0.3 * C * y * f_snoise3d(2 * x + 4, 1.2 * y - T, 2 * z + O) }
	#local Env = function { max(0, 1 - sqrt(pow(x + Dx(x, y, z), 2) + pow(z + Dz(x, y, z), 2))
	                                   / (0.015 + 0.2 * y)) }
	// Strands: where a noise crosses its middle, thin sheets Wd wide.
	#local Strand = function {
		max(0, 1 - abs(f_snoise3d(4 * (x + Dx(x, y, z)) + O, 2 * y - 2 * T, 4 * (z + Dz(x, y, z))))
		           / max(Wd, 1 - 2 * y))
	}
	function { min(1, max(0, Env(x, y, z) * Strand(x, y, z) * min(1, (2 - y) / 0.8))) }
#end

#macro Wisps_Media()
	method 3
	intervals 1
	samples Wisps_Samples
	// Fine smoke scatters forward and a little blue (small particles).
	scattering { 5, rgb <0.85, 0.9, 1> * Wisps_Opacity / Wisps_Scale eccentricity 0.4 }
	absorption rgb 0.15 * Wisps_Opacity / Wisps_Scale
	density { Wisps_Density() }
#end

#macro Wisps()
	box {
		<-0.5, 0, -0.5>, <0.5, 2, 0.5>
		pigment { rgbt 1 } hollow interior { media { Wisps_Media() } }
	}
#end

// ---- Steam: white vapour rising from hot water and fading fast ----
// Container: box { <-0.5, 0, -0.5>, <0.5, 1.5, 0.5> }; the source a disc of radius 0.28
// on y = 0 (a cup, a pot), the steam forming just above it in thin curling wisps that
// widen, swirl and evaporate: e-folding height Steam_Fade, gone at 4 Steam_Fade.
//   Steam_Fade        0.1-0.4   height over which the steam has mostly gone (e-folding
//                               length, container units)
//   Steam_Turbulence  0-1       swirling, and how thin the wisps are (0: an even veil)
//   Steam_Opacity     0.5-10    scattering per container unit (white: no absorption)
//   Steam_Seed, _Samples, _Scale  as for Plume
#ifndef (Steam_Fade) #declare Steam_Fade = 0.3; #end
#ifndef (Steam_Turbulence) #declare Steam_Turbulence = 0.6; #end
#ifndef (Steam_Opacity) #declare Steam_Opacity = 1.5; #end
#ifndef (Steam_Seed) #declare Steam_Seed = 0; #end
#ifndef (Steam_Samples) #declare Steam_Samples = 6; #end
#ifndef (Steam_Scale) #declare Steam_Scale = 1; #end

#macro Steam_Density()
	#local U = Steam_Turbulence;
	#local Fd = Steam_Fade;
	#local O = Steam_Seed * 1.7;
	#local T = clock;
	// Curling: the points swirl about a noise that grows with height.
	#local Dx = function { 0.5 * U * y * f_snoise3d(3 * x + O, 2 * y - 2 * T, 3 * z) }
	#local Dz = function { 0.5 * U * y * f_snoise3d(3 * x + 4, 2 * y - 2 * T, 3 * z + O) }
	// Wisps: thin curved sheets where a noise crosses its middle, thinner with more
	// turbulence; at 0 the vapour is an even veil.
	#local Wisp = function {
		max(0, 1 - abs(f_snoise3d(5 * (x + Dx(x, y, z)) + O, 2.5 * y - 2.5 * T, 5 * (z + Dz(x, y, z))))
		           / (0.08 + 0.8 * (1 - U)))
	}
	// Over the source, widening a little; forming just above the water, gone within a
	// Steam_Fade, gone at 4 Steam_Fade.
	function {
		min(1, max(0, (1 - sqrt(pow(x + Dx(x, y, z), 2) + pow(z + Dz(x, y, z), 2))
		                   / (0.28 + 0.25 * y))
		              * Wisp(x, y, z) * exp(-y / Fd) * max(0, 1 - y / (4 * Fd)) * min(1, y / 0.04) * 1.5))
	}
#end

#macro Steam_Media()
	method 3
	intervals 1
	samples Steam_Samples
	// Water droplets: white, forward scattering (bright against the light).
	scattering { 5, rgb Steam_Opacity / Steam_Scale eccentricity 0.5 }
	emission rgb 0.05 * Steam_Opacity / Steam_Scale
	density { Steam_Density() }
#end

#macro Steam()
	box {
		<-0.5, 0, -0.5>, <0.5, 1.5, 0.5>
		pigment { rgbt 1 } hollow interior { media { Steam_Media() } }
	}
#end

// ---- Fog_Bank: a low, dense layer of fog lying on the ground ----
// Container: box { <-1, 0, -1>, <1, 0.25, 1> }; scale it wide (its bottom on the ground).
// Dense up to Fog_Bank_Height of the container's height, with a billowing top that fades
// into clear air; a little skylight (emission) fills it.
//   Fog_Bank_Height   0.2-1    top of the dense layer (share of the container's height)
//   Fog_Bank_Lumps    0-1      billows on its top (0: a flat top)
//   Fog_Bank_Scatter  5-80     scattering per container unit
//   Fog_Bank_Sky      rgb      skylight scattered in the fog, as emission per unit scattering
//   Fog_Bank_Seed, _Samples, _Scale  as for Plume
#ifndef (Fog_Bank_Height) #declare Fog_Bank_Height = 0.6; #end
#ifndef (Fog_Bank_Lumps) #declare Fog_Bank_Lumps = 0.5; #end
#ifndef (Fog_Bank_Scatter) #declare Fog_Bank_Scatter = 2.5; #end
#ifndef (Fog_Bank_Sky) #declare Fog_Bank_Sky = rgb <0.12, 0.125, 0.135>; #end
#ifndef (Fog_Bank_Seed) #declare Fog_Bank_Seed = 0; #end
#ifndef (Fog_Bank_Samples) #declare Fog_Bank_Samples = 5; #end
#ifndef (Fog_Bank_Scale) #declare Fog_Bank_Scale = 1; #end

#macro Fog_Bank_Density()
	#local Top = 0.25 * Fog_Bank_Height;
	#local L = Fog_Bank_Lumps;
	#local O = Fog_Bank_Seed * 1.7;
	#local T = clock;
	#local Lump = function {
		f_noise3d(4 * x + O + 0.2 * T, 8 * y, 4 * z) + 0.5 * f_noise3d(12 * x, 20 * y, 12 * z + O)
	}
	function {
		min(1, max(0, (Top * (1 + L * (Lump(x, y, z) - 0.75)) - y) / (0.1 * Top) + 0.2))
		* min(1, max(0, (1 - abs(x)) / 0.15)) * min(1, max(0, (1 - abs(z)) / 0.15))
	}
#end

#macro Fog_Bank_Media()
	method 3
	intervals 1
	samples Fog_Bank_Samples
	scattering { 2, rgb Fog_Bank_Scatter / Fog_Bank_Scale }
	absorption rgb 0.02 * Fog_Bank_Scatter / Fog_Bank_Scale
	emission Fog_Bank_Sky * Fog_Bank_Scatter / Fog_Bank_Scale
	density { Fog_Bank_Density() }
#end

#macro Fog_Bank()
	box {
		<-1, 0, -1>, <1, 0.25, 1>
		pigment { rgbt 1 } hollow interior { media { Fog_Bank_Media() } }
	}
#end

// ---- Haze: a thin veil of the atmosphere that whitens the distance ----
// Container: box { <-1, 0, -1>, <1, 1, 1> }; scale it to hold the whole landscape (its
// bottom at or below the ground; Haze_Scale is then large, say 500). The density falls
// exponentially with height; every ray through it gains the haze's colour (skylight
// scattered toward the eye, as emission) and loses what is behind, so far things fade
// into a pale veil while near ones keep their colours.
//   Haze_Amount   0.2-6    extinction across the container (optical depth along its width)
//   Haze_Height   0.05-1   scale height (share of the container's height)
//   Haze_Colour   rgb      the veil's colour (what an infinitely deep haze looks like)
//   Haze_Samples, _Scale  as for Plume
#ifndef (Haze_Amount) #declare Haze_Amount = 1.5; #end
#ifndef (Haze_Height) #declare Haze_Height = 0.3; #end
#ifndef (Haze_Colour) #declare Haze_Colour = rgb <0.72, 0.78, 0.86>; #end
#ifndef (Haze_Samples) #declare Haze_Samples = 4; #end
#ifndef (Haze_Scale) #declare Haze_Scale = 1; #end

#macro Haze_Density()
	#local Hh = Haze_Height;
	function { min(1, max(0, exp(-max(0, y) / Hh))) }
#end

#macro Haze_Media()
	#local S = Haze_Amount / 2 / Haze_Scale;
	method 3
	intervals 1
	samples Haze_Samples
	// Mostly the veil's own light (emission, where the sky's light is scattered in);
	// a little Mie scattering brightens it toward the sun.
	absorption rgb 0.8 * S
	scattering { 2, rgb 0.2 * S }
	emission Haze_Colour * S
	density { Haze_Density() }
#end

#macro Haze()
	box {
		<-1, 0, -1>, <1, 1, 1>
		pigment { rgbt 1 } hollow interior { media { Haze_Media() } }
	}
#end

#version Smoke_Inc_Temp;
#end
