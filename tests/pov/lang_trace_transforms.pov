// lang_trace_transforms.pov: trace() and its normal, inside(), min_extent/max_extent and
// transforms.inc's Center_Trans, Align_Trans, Reorient_Trans and Point_At_Trans, with
// strings.inc building a #debug line; everything placed here is computed by the parser.
#version 3.7;
#include "colors.inc"
#include "transforms.inc"
#include "strings.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -10> look_at <0, 0.5, 0> angle 40 }
light_source { <-5, 10, -6> rgb 1 }
plane { y, -1.5 pigment { rgb 0.8 } }

#declare Blob = union {
	sphere { <0, 0, 0>, 1.2 scale <1.5, 1, 1> rotate 20 * z }
	box { <-0.5, -1.4, -0.5>, <0.5, 0.6, 2> rotate 30 * y }
}
object { Blob pigment { rgb <0.9, 0.8, 0.5> } }
#declare N = <0, 0, 0>;
#for (I, -4, 4)
	#for (J, -2, 2)
		#local From = <I * 0.4, 5, J * 0.5 - 0.3>;
		#local Hit = trace(Blob, From, -y, N);
		#if (vlength(N) > 0)
			cylinder { Hit, Hit + 0.5 * N, 0.03 pigment { rgb <0.2, 0.4, 1> } }
		#end
	#end
#end
#declare Lo = min_extent(Blob);
#declare Hi = max_extent(Blob);
box { Lo, Hi pigment { rgbt <1, 0.2, 0.2, 0.85> } }
#declare Cone1 = cone { <0, 0, 0>, 0.3, <0, 1, 0>, 0 }
object { Cone1 Center_Trans(Cone1, x + z) Reorient_Trans(y, <1, 1, 0>) translate <-3.2, 0, -1>
	 pigment { Green } }
object { Cone1 Align_Trans(Cone1, -y, <2.8, -1.5, 0>) pigment { Orange } }
object { Cone1 Point_At_Trans(<1, 0, -1>) translate <3.3, 0.8, -1.5> pigment { Cyan } }
#for (I, 0, 6)
	#local P = <-3 + I, -1.2, -2.5>;
	sphere { P, 0.15 pigment { rgb (inside(Blob, P + <0, 1.5, 2.5>) ? <1, 0, 0> : <0, 0, 0.6>) } }
#end
#debug concat("extent ", VStr(Lo), " ", VStr(Hi), "\n")
