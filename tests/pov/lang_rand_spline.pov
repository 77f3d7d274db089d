// lang_rand_spline.pov: seed()/rand() streams through rand.inc, a cubic spline through
// spline { } and S(t), arrays.inc's Sort_Array and math.inc, placing spheres whose
// positions and colours come only from the scene language.
#version 3.7;
#include "colors.inc"
#include "math.inc"
#include "rand.inc"
#include "arrays.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -9> look_at <0, 0.6, 0> angle 45 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <6, 4, -6> rgb 0.4 }
plane { y, -1 pigment { rgb <0.7, 0.7, 0.75> } }

#declare Path = spline {
	cubic_spline
	-1, <-5, 0, 2>
	0, <-4, 0, 0>
	1, <-2, 1.5, -1>
	2, <0, 0.5, 1>
	3, <2, 2, 0>
	4, <4, 0.3, -1>
	5, <5, 0, 1>
}
#declare R = seed(7031);
#declare Sizes = array[12]
#for (I, 0, 11)
	#declare Sizes[I] = RRand(0.15, 0.4, R);
#end
Sort_Array(Sizes)
#for (I, 0, 11)
	#local T = I * 4 / 11;
	#local C = <SRand(R) * 0.5 + 0.5, rand(R), clip(VDot5D(<1,0,0,0,0>, <T/4,0,0,0,0>), 0, 1)>;
	sphere { Path(T), Sizes[I] pigment { rgb C } finish { specular 0.3 } }
#end
// the same path, sampled as a natural and a linear spline
#for (T, 0, 4, 0.25)
	sphere { Path(T, natural_spline) + <0, -0.8, 0.8>, 0.08 pigment { Red } }
	sphere { Path(T, linear_spline) + <0, -0.8, 1.6>, 0.08 pigment { Blue } }
#end
#declare G = seed(99);
#for (I, 1, 25)
	sphere { <Rand_Normal(0, 1.5, G), -0.9, 3 + Rand_Gauss(0, 0.5, G)>, 0.1
		 pigment { rgb VRand(G) } }
#end
