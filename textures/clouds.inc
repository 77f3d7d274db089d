// clouds.inc: cloud presets (cumulus, stratocumulus, stratus, cirrus, cumulonimbus) that
// render the same in POV-Ray 3.7 and in nimbus.
//
//   #include "clouds.inc"
//   object { Cumulus() scale 5 translate <0, 6, 10> }
//
// Built on nimbus_media.inc, the low-level base (Nb_Cloud_Media: Henyey-Greenstein
// scattering, a little absorption, emission for the skylight), which this file includes;
// fire.inc and smoke.inc do the same. Only what both renderers reproduce pixel for pixel:
// method 3 without jitter, scattering type 5, absorption, emission, function densities
// clamped to [0, 1] (POV-Ray wraps values above 1).
//
// Every preset Name has the same interface:
//   Name_Param        global parameters with defaults given here (#ifndef), so a scene or
//                     a tool may #declare them before the #include, or again before a call;
//                     the macros read their values when called.
//   Name_Density()    the body of a density {} block in the container's unit coordinates.
//   Name_Media()      the body of a complete media {} block, its density included.
//   Name()            the complete object: the hollow container of unit size with
//                     pigment { rgbt 1 } and interior { media { Name_Media() } }.
// Coefficients (Name_Scatter) are per unit of the container. A scene that scales the
// object by s sets Name_Scale = s as well (a world length per container unit), and the
// coefficients are divided by it, so the cloud keeps its look at any size.
// Clouds need a parallel light_source (the sun) that casts shadows: the shadow rays run
// through the media (self-shadowing: bright sunlit tops, darker bases). Shadowless lights
// do not light media. Emission (Name_Sky) stands in for the skylight that fills a real
// cloud's shade, since media have no multiple scattering.
//
// Default study parameters, for a sheet that varies two parameters of a preset
// (a list of values, or from:to:count):
// study: Cumulus  Cumulus_Coverage=0.3,0.5,0.7  Cumulus_Billow=0.2:0.8:3
// study: Stratocumulus  Stratocumulus_Coverage=0.4,0.6,0.8  Stratocumulus_Cell=0.15:0.35:3
// study: Stratus  Stratus_Scatter=4,8,16  Stratus_Variation=0:0.8:3
// study: Cirrus  Cirrus_Coverage=0.3,0.5,0.7  Cirrus_Curl=0:1:3
// study: Cumulonimbus  Cumulonimbus_Anvil=0.2,0.6,1  Cumulonimbus_Billow=0.2:0.8:3

#ifndef (Clouds_Inc_Temp)
#declare Clouds_Inc_Temp = version;
#version 3.7;

#include "nimbus_media.inc"

// Billow noise: |snoise| at two octaves, in [0, 1.5]. Rounded bulges with sharp creases
// between them, the cauliflower of a cumulus's edge.
#declare Cloud_Billow_Noise = function (X, Y, Z) {
	abs(f_snoise3d(X, Y, Z)) + 0.5 * abs(f_snoise3d(2.1 * X + 5.2, 2.1 * Y, 2.1 * Z))
}

// ---- Cumulus: a fair-weather heap cloud ----
// Container: sphere { 0, 1 }. A dome with a flat base at y = Cumulus_Base, billowing at its
// edge, fully dense inside: the sun lights its top and its self-shadow darkens the base.
// The container is cut at the base and 1 above it, and the medium has two intervals, so
// the sunlit inside does not shine through the base.
//   Cumulus_Coverage  0.2-0.9   size of the heap (0.5: radius 0.5 of the container)
//   Cumulus_Billow    0-1       height of the cauliflower bulges (0: a smooth dome)
//   Cumulus_Base      -0.6-0    height of the flat base (container units)
//   Cumulus_Scatter   2-20      scattering per container unit (optical depth of the core)
//   Cumulus_Ecc       0.5-0.85  HG eccentricity (forward scattering: the silver lining)
//   Cumulus_Sky       rgb       skylight in the shade, as emission per unit scattering
//   Cumulus_Seed      0-100     moves the noise: another cloud of the same kind
//   Cumulus_Samples   2-6       method 3 samples in each of the two intervals (cost grows
//                               with the square of their total)
//   Cumulus_Scale     > 0       the scale the scene gives the object (world units)
#ifndef (Cumulus_Coverage) #declare Cumulus_Coverage = 0.5; #end
#ifndef (Cumulus_Billow) #declare Cumulus_Billow = 0.6; #end
#ifndef (Cumulus_Base) #declare Cumulus_Base = -0.35; #end
#ifndef (Cumulus_Scatter) #declare Cumulus_Scatter = 12; #end
#ifndef (Cumulus_Ecc) #declare Cumulus_Ecc = 0.7; #end
#ifndef (Cumulus_Sky) #declare Cumulus_Sky = rgb <0.07, 0.085, 0.12>; #end
#ifndef (Cumulus_Seed) #declare Cumulus_Seed = 0; #end
#ifndef (Cumulus_Samples) #declare Cumulus_Samples = 3; #end
#ifndef (Cumulus_Scale) #declare Cumulus_Scale = 1; #end

// The heap: blobs (Nb_Falloff2, the emitter falloff) for the main dome and its turrets,
// in units of the heap's size, their base on y = 0.
#declare Cumulus_Lobes = array[6] {
	<0, 0.05, 0, 0.62>, <-0.42, 0, 0.1, 0.42>, <0.45, -0.02, -0.05, 0.45>,
	<0.12, 0.38, -0.05, 0.4>, <-0.2, 0.3, 0.1, 0.36>, <0.3, 0.22, 0.2, 0.34>
}

#macro Cumulus_Density()
	#local K = 0.45 + 0.75 * Cumulus_Coverage;
	#local B = 1.2 * Cumulus_Billow;
	#local Y0 = Cumulus_Base;
	#local S = 6;
	#local O = Cumulus_Seed * 1.7;
	#local Heap = function { 0
		#for (I, 0, 5)
			#local L = Cumulus_Lobes[I];
			#local Cx = L.x; #local Cy = L.y; #local Cz = L.z; #local R2 = L.t * L.t;
			+ Nb_Falloff2((pow(x / K - Cx, 2) + pow((y - Y0) / K - Cy, 2) +
			               pow(z / K - Cz, 2)) / R2)
		#end
	}
	// The bulges grow with height above the base; the base stays flat and smooth. They
	// fade away from the heap, so no stray cloudlets float about it.
	function {
		min(1, max(0, (Heap(x, y, z) - 0.25
		               + B * min(1, 2 * (y - Y0)) * 0.8 * min(1, 3 * Heap(x, y, z))
		                 * (Cloud_Billow_Noise(S * x + O, S * y, S * z) - 0.35)) / 0.08))
		* min(1, max(0, (y - Y0) / 0.03))
	}
#end

#macro Cumulus_Media()
	// Two intervals, so the sunlit inside does not shine through the flat base (method 3
	// attenuates between intervals, not within one); the first starts at the base (the
	// container is cut there).
	method 3
	intervals 2
	samples Cumulus_Samples
	scattering { 5, rgb Cumulus_Scatter / Cumulus_Scale eccentricity Cumulus_Ecc }
	absorption rgb 0.05 * Cumulus_Scatter / Cumulus_Scale
	emission Cumulus_Sky * Cumulus_Scatter / Cumulus_Scale
	density { Cumulus_Density() }
#end

#macro Cumulus()
	// The unit sphere cut at the flat base, so method 3's first interval starts there, and
	// above the highest turret, so no samples are spent on the empty top.
	intersection {
		sphere { 0, 1 }
		plane { -y, -Cumulus_Base }
		plane { y, Cumulus_Base + 1 }
		pigment { rgbt 1 } hollow interior { media { Cumulus_Media() } }
	}
#end

// ---- Stratocumulus: a lumpy sheet of cloudlets ----
// Container: box { <-1, 0, -1>, <1, 0.1, 1> }, a sheet seen from below or above; scale it
// wide (a sheet 2 km thick is about 40 km across in these units). Cloudlets with flat
// bases at y = 0.02 and rounded tops up to y = 0.09, with gaps of clear sky between them.
//   Stratocumulus_Coverage  0.2-1     share of the sheet covered by cloudlets
//   Stratocumulus_Cell      0.08-0.5  cloudlet size (container units)
//   Stratocumulus_Scatter   20-100    scattering per container unit (with 3 intervals)
//   Stratocumulus_Ecc, _Sky, _Seed, _Samples, _Scale  as for Cumulus
#ifndef (Stratocumulus_Coverage) #declare Stratocumulus_Coverage = 0.6; #end
#ifndef (Stratocumulus_Cell) #declare Stratocumulus_Cell = 0.25; #end
#ifndef (Stratocumulus_Scatter) #declare Stratocumulus_Scatter = 60; #end
#ifndef (Stratocumulus_Ecc) #declare Stratocumulus_Ecc = 0.65; #end
#ifndef (Stratocumulus_Sky) #declare Stratocumulus_Sky = rgb <0.05, 0.055, 0.07>; #end
#ifndef (Stratocumulus_Seed) #declare Stratocumulus_Seed = 0; #end
#ifndef (Stratocumulus_Samples) #declare Stratocumulus_Samples = 4; #end
#ifndef (Stratocumulus_Scale) #declare Stratocumulus_Scale = 1; #end

#macro Stratocumulus_Density()
	#local F = 1 / Stratocumulus_Cell;
	#local O = Stratocumulus_Seed * 1.7;
	// Cloudlet height: noise at the cell's size plus a finer billow, thresholded by the
	// coverage, gives the top of the cloud above its flat base.
	#local Lump = function {
		f_noise3d(F * x + O, 0.2 * F * y, F * z) + 0.25 * Cloud_Billow_Noise(3 * F * x, 3 * F * y, 3 * F * z)
		- 0.95 + 0.75 * Stratocumulus_Coverage
	}
	function {
		min(1, max(0, (0.02 + 0.12 * Lump(x, y, z) - y) / 0.006))
		* min(1, max(0, (y - 0.02) / 0.004))
	}
#end

#macro Stratocumulus_Media()
	// Three intervals, so the sunlit tops behind a cloudlet's base do not shine through
	// it (method 3 attenuates between intervals, not within one).
	method 3
	intervals 3
	samples Stratocumulus_Samples
	scattering { 5, rgb Stratocumulus_Scatter / Stratocumulus_Scale eccentricity Stratocumulus_Ecc }
	absorption rgb 0.05 * Stratocumulus_Scatter / Stratocumulus_Scale
	emission Stratocumulus_Sky * Stratocumulus_Scatter / Stratocumulus_Scale
	density { Stratocumulus_Density() }
#end

#macro Stratocumulus()
	box {
		<-1, 0, -1>, <1, 0.1, 1>
		pigment { rgbt 1 } hollow interior { media { Stratocumulus_Media() } }
	}
#end

// ---- Stratus: a flat grey layer ----
// Container: box { <-1, 0, -1>, <1, 0.1, 1> }, scaled wide like Stratocumulus. A uniform
// layer between y = 0.02 and 0.08 with soft faces, its base gently undulating; thick
// enough that little sunlight gets through, so it looks grey from below.
//   Stratus_Scatter    2-30   scattering per container unit (/ the layer's 0.06 thickness)
//   Stratus_Variation  0-1    how much the thickness varies (0: perfectly even)
//   Stratus_Ecc, _Sky, _Seed, _Samples, _Scale  as for Cumulus
#ifndef (Stratus_Scatter) #declare Stratus_Scatter = 8; #end
#ifndef (Stratus_Variation) #declare Stratus_Variation = 0.4; #end
#ifndef (Stratus_Ecc) #declare Stratus_Ecc = 0.6; #end
#ifndef (Stratus_Sky) #declare Stratus_Sky = rgb <0.12, 0.125, 0.13>; #end
#ifndef (Stratus_Seed) #declare Stratus_Seed = 0; #end
#ifndef (Stratus_Samples) #declare Stratus_Samples = 5; #end
#ifndef (Stratus_Scale) #declare Stratus_Scale = 1; #end

#macro Stratus_Density()
	#local V = Stratus_Variation;
	#local O = Stratus_Seed * 1.7;
	#local Wave = function { f_noise3d(2 * x + O, 0, 2 * z) + 0.5 * f_noise3d(7 * x, 0.5, 7 * z) }
	function {
		min(1, max(0, (y - 0.02 - 0.03 * V * Wave(x, y, z)) / 0.01))
		* min(1, max(0, (0.085 - y) / 0.02)) * (1 - 0.6 * V * f_noise3d(4 * x, 3 * y, 4 * z + O))
	}
#end

#macro Stratus_Media()
	Nb_Cloud_Media(Stratus_Scatter / Stratus_Scale, Stratus_Ecc, Stratus_Sky, Stratus_Samples)
	density { Stratus_Density() }
#end

#macro Stratus()
	box {
		<-1, 0, -1>, <1, 0.1, 1>
		pigment { rgbt 1 } hollow interior { media { Stratus_Media() } }
	}
#end

// ---- Cirrus: thin, wispy streaks of ice high up ----
// Container: box { <-1, 0, -1>, <1, 0.05, 1> }, scaled wide and set high. Long streaks
// along x (the wind), frayed and hooked by a turbulence warp, thin enough to see the sky
// through; ice scatters less forward than water (a lower eccentricity).
//   Cirrus_Coverage  0.1-0.9  share of the sky streaked
//   Cirrus_Curl      0-1.5    turbulence of the streaks (0: straight combed lines)
//   Cirrus_Scatter   5-60     scattering per container unit
//   Cirrus_Angle     degrees  direction of the streaks about y
//   Cirrus_Ecc, _Sky, _Seed, _Samples, _Scale  as for Cumulus
#ifndef (Cirrus_Coverage) #declare Cirrus_Coverage = 0.5; #end
#ifndef (Cirrus_Curl) #declare Cirrus_Curl = 0.5; #end
#ifndef (Cirrus_Scatter) #declare Cirrus_Scatter = 25; #end
#ifndef (Cirrus_Angle) #declare Cirrus_Angle = 0; #end
#ifndef (Cirrus_Ecc) #declare Cirrus_Ecc = 0.4; #end
#ifndef (Cirrus_Sky) #declare Cirrus_Sky = rgb <0.2, 0.24, 0.32>; #end
#ifndef (Cirrus_Seed) #declare Cirrus_Seed = 0; #end
#ifndef (Cirrus_Samples) #declare Cirrus_Samples = 4; #end
#ifndef (Cirrus_Scale) #declare Cirrus_Scale = 1; #end

#macro Cirrus_Density()
	#local O = Cirrus_Seed * 1.7;
	#local C = Cirrus_Curl;
	#local Ca = cos(radians(Cirrus_Angle));
	#local Sa = sin(radians(Cirrus_Angle));
	// Wind coordinates: u along the streaks, v across them.
	#local U = function { x * Ca + z * Sa }
	#local V0 = function { z * Ca - x * Sa }
	// The streaks bend where a slow noise pushes them sideways: crossing the sheet they
	// curve into hooks (the mares' tails' commas) and fan out.
	#local V = function {
		V0(x, y, z) + 0.45 * C * f_snoise3d(1.1 * U(x, y, z) + O, 0, 1.3 * V0(x, y, z))
		+ 0.1 * C * f_snoise3d(4 * U(x, y, z), 0, 4 * V0(x, y, z) + O)
	}
	// A streak: noise stretched 22 times along the wind; its fibres: much finer noise
	// across the wind, stretched further along it.
	#local Streak = function { f_noise3d(0.9 * U(x, y, z) + O, 0, 20 * V(x, y, z)) }
	// Tails: the streaks break into pieces of finite length, each thinning downwind.
	#local Tail = function { f_noise3d(2.2 * U(x, y, z) + O, 0, 5 * V(x, y, z)) }
	#local Fibre = function { f_noise3d(2.5 * U(x, y, z), 8 * y, 70 * V(x, y, z) + O) }
	#local Patch = function { f_noise3d(1.5 * x + O, 0, 1.5 * z) }
	function {
		min(1, max(0, (Streak(x, y, z) + 0.8 * Patch(x, y, z) - 1.3 + Cirrus_Coverage) * 4))
		* min(1, max(0, 3 * Fibre(x, y, z) - 1)) * min(1, max(0, 4 * (Tail(x, y, z) - 0.42)))
		* min(1, max(0, 1 - abs(y - 0.025) / 0.025))
	}
#end

#macro Cirrus_Media()
	Nb_Cloud_Media(Cirrus_Scatter / Cirrus_Scale, Cirrus_Ecc, Cirrus_Sky, Cirrus_Samples)
	density { Cirrus_Density() }
#end

#macro Cirrus()
	box {
		<-1, 0, -1>, <1, 0.05, 1>
		pigment { rgbt 1 } hollow interior { media { Cirrus_Media() } }
	}
#end

// ---- Cumulonimbus: a thunderstorm tower with an anvil ----
// Container: box { <-1, 0, -1>, <1, 1, 1> }. A tower with cauliflower turrets rising from
// a flat dark base at y = 0.08; from y = 0.45 it widens ever faster, like a trumpet's bell,
// into the anvil, flat on top at y = 0.92 (an overshooting dome above the core), blown
// downwind (+x) and frayed at its edge. Two intervals of Cumulonimbus_Samples each.
//   Cumulonimbus_Anvil    0-1     anvil spread (0: none, 1: across the container)
//   Cumulonimbus_Billow   0-1     size of the cauliflower turrets on the tower
//   Cumulonimbus_Width    0.15-0.4  radius of the tower (container units)
//   Cumulonimbus_Scatter  5-40    scattering per container unit
//   Cumulonimbus_Samples  2-6     method 3 samples in each of the two intervals
//   Cumulonimbus_Ecc, _Sky, _Seed, _Scale  as for Cumulus
#ifndef (Cumulonimbus_Anvil) #declare Cumulonimbus_Anvil = 0.8; #end
#ifndef (Cumulonimbus_Billow) #declare Cumulonimbus_Billow = 0.6; #end
#ifndef (Cumulonimbus_Width) #declare Cumulonimbus_Width = 0.32; #end
#ifndef (Cumulonimbus_Scatter) #declare Cumulonimbus_Scatter = 15; #end
#ifndef (Cumulonimbus_Ecc) #declare Cumulonimbus_Ecc = 0.7; #end
#ifndef (Cumulonimbus_Sky) #declare Cumulonimbus_Sky = rgb <0.09, 0.1, 0.13>; #end
#ifndef (Cumulonimbus_Seed) #declare Cumulonimbus_Seed = 0; #end
#ifndef (Cumulonimbus_Samples) #declare Cumulonimbus_Samples = 3; #end
#ifndef (Cumulonimbus_Scale) #declare Cumulonimbus_Scale = 1; #end

#macro Cumulonimbus_Density()
	#local W = Cumulonimbus_Width;
	#local B = Cumulonimbus_Billow;
	#local Ra = W + 0.7 * Cumulonimbus_Anvil;
	#local O = Cumulonimbus_Seed * 1.7;
	#local S = 5;
	// How far up the tower has flared into the anvil: 0 below y = 0.45, 1 at y = 0.9,
	// rising ever faster, so the column widens smoothly, like a trumpet's bell, into the
	// anvil, and the anvil's underside slopes down to the tower.
	#local Flare = function { pow(min(1, max(0, (y - 0.45) / 0.45)), 2.5) }
	// The profile: the column narrowing a little with height, then the bell; the anvil
	// is blown downwind (+x) and drawn out along the wind (narrower across it, in z).
	#local Rad = function { W * (1.15 - 0.2 * y) + (Ra - W) * Flare(x, y, z) }
	#local Ax = function { x - 0.6 * (Ra - W) * Flare(x, y, z) }
	#local Ar = function { sqrt(pow(Ax(x, y, z), 2) + pow(z * (1 + 0.3 * Flare(x, y, z)), 2)) }
	// Cauliflower turrets on the tower, growing with height and fading out on the anvil,
	// which is smoother and frayed at its edge.
	#local Turret = function {
		B * (1 - 0.8 * Flare(x, y, z)) * min(1, 3 * y)
		* (Cloud_Billow_Noise(S * x + O, S * y, S * z) - 0.45)
	}
	#local Fray = function { 0.2 * Flare(x, y, z) * f_snoise3d(4 * x + O, 6 * y, 4 * z) }
	function {
		min(1, max(0, (Rad(x, y, z) * (1 + Turret(x, y, z) + Fray(x, y, z)) - Ar(x, y, z)) / 0.025))
		// The flat top of the anvil at y = 0.92, an overshooting dome above the core.
		* min(1, max(0, (0.92 + 0.06 * max(0, 1 - pow(Ar(x, y, z) / (0.8 * W), 2))
		                 + 0.015 * f_snoise3d(9 * x, 3 * y, 9 * z) - y) / 0.02))
		// The flat dark base at y = 0.08.
		* min(1, max(0, (y - 0.08) / 0.015))
	}
#end

#macro Cumulonimbus_Media()
	// Two intervals, so the sunlit side does not shine through the shaded one and the
	// base (method 3 attenuates between intervals, not within one).
	method 3
	intervals 2
	samples Cumulonimbus_Samples
	scattering { 5, rgb Cumulonimbus_Scatter / Cumulonimbus_Scale eccentricity Cumulonimbus_Ecc }
	absorption rgb 0.05 * Cumulonimbus_Scatter / Cumulonimbus_Scale
	emission Cumulonimbus_Sky * Cumulonimbus_Scatter / Cumulonimbus_Scale
	density { Cumulonimbus_Density() }
#end

#macro Cumulonimbus()
	box {
		<-1, 0, -1>, <1, 1, 1>
		pigment { rgbt 1 } hollow interior { media { Cumulonimbus_Media() } }
	}
#end

#version Clouds_Inc_Temp;
#end
