#!/bin/sh
# test_function_pov.sh: values of user functions and of functions.inc's internal functions,
# printed with #debug by POV-Ray 3.7 and by nimbus from the same scene, must agree to 1e-9
# (relative to the value when it exceeds 1; pigment functions to 1e-6, because POV-Ray keeps
# colours in single precision). One TAP line per printed value; every test is
# skipped when POV-Ray is not installed.
#
# Environment (set by `make check`): top_builddir, POVRAY, NIMBUS.

here=$(cd "$(dirname "$0")" && pwd)
: "${top_builddir:=$(pwd)}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
: "${NIMBUS:=$top_builddir/nimbus}"
out="$top_builddir/tests/out/function"
mkdir -p "$out"
scene="$out/function_values.pov"

cat > "$scene" <<'EOF'
#version 3.7;
#include "functions.inc"
#include "math.inc"
#include "transforms.inc"
global_settings { assumed_gamma 1 }
#macro V(Name, Val) #debug concat("V ", Name, " ", str(Val, 0, 15), "\n") #end
#declare Pts = array[3] { <0.31, 0.47, 0.73>, <-1.2, 0.35, 0.9>, <0.8, -0.6, -0.4> };
// user functions: operators, precedence, built-ins, loops, calls
#declare F_ops = function { 1 + x*2 - y/3 < z | x & (y - 1) }
#declare F_arith = function { -x*x + y*(z - 2)/(x + 3) - 4 + -(-y) }
#declare F_math = function { sin(x)*cos(y) + tan(z/2) + exp(x) - ln(abs(y) + 1) + log(abs(z) + 2) + sqrt(x*x + 1) + pow(abs(y), 1.7) + atan2(x, z) + asin(z/2) + acos(x/2) + atan(y) + sinh(x) + cosh(y) + tanh(z) + asinh(x) + acosh(abs(y) + 1) + atanh(z/2) + degrees(x) + radians(y) }
#declare F_round = function { floor(x*3) + ceil(y*3)*10 + int(z*3)*100 + mod(x*7, 2)*1000 + abs(y) }
#declare F_sel = function { select(x, 1, 2, 3) + select(y, 10, 20) + min(x, y, z) * 100 + max(x, y) * 1000 }
#declare F_cmp = function { (x < y) + (x <= y)*2 + (x = y)*4 + (x != y)*8 + (x >= y)*16 + (x > y)*32 }
#declare F_sum = function { sum(i, 1, 5, pow(x, i) / i) + prod(k, 1, 3, y + k) }
#declare F_par = function(a, b, c, d) { a*b - c/d }
#declare F_call = function { F_par(x, y, z, 2) + F_arith(y, z, x) * F_par(1, x, y, 3) }
#declare F_pat = function { pattern { bozo scale 0.5 } }
#declare F_pat2 = function { F_pat(x, y, z) * 2 + f_granite(x, y, z) }
#declare F_pig = function { pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } }
#declare F_pigc = function { F_pig(x, y, z).red + F_pig(x, y, z).blue * 2 + F_pig(x, y, z).gray * 4 }
#declare Spl = spline { cubic_spline -1, <0, 0, 1> 0, <1, 1, 0> 1, <2, 4, 2> 2, <3, 9, 1> }
#declare F_spl = function { spline { Spl } }
#declare F_splc = function { F_spl(x).y + F_spl(y).z * 2 + F_spl(z * 3).x * 4 }
#declare F_lin = function { spline { linear_spline 0, <1, 2> 1, <3, 5> 2, <0, 0> } }
#for (I, 0, 2)
	#local P = Pts[I];
	#local S = concat("p", str(I, 0, 0));
	V(concat("ops ", S), F_ops(P.x, P.y, P.z))
	V(concat("arith ", S), F_arith(P.x, P.y, P.z))
	V(concat("math ", S), F_math(P.x, P.y, P.z))
	V(concat("round ", S), F_round(P.x, P.y, P.z))
	V(concat("sel ", S), F_sel(P.x, P.y, P.z))
	V(concat("cmp ", S), F_cmp(P.x, P.y, P.z))
	V(concat("sum ", S), F_sum(P.x, P.y, P.z))
	V(concat("call ", S), F_call(P.x, P.y, P.z))
	V(concat("pattern ", S), F_pat(P.x, P.y, P.z))
	V(concat("pattern2 ", S), F_pat2(P.x, P.y, P.z))
	V(concat("pigment ", S), F_pigc(P.x, P.y, P.z))
	// (eval_pigment and vtransform run #local in a macro: called outside V's arguments)
	#local C = eval_pigment(pigment { bozo }, P);
	V(concat("eval_pigment ", S), C.green)
	#local T = vtransform(P, transform { rotate <10, 20, 30> scale 2 });
	V(concat("vtransform ", S), T.x + T.y * 2 + T.z * 4)
	V(concat("spline_fn ", S), F_splc(P.x, P.y, P.z))
	#local SV = F_spl(P.x * 2);
	V(concat("spline_sdl ", S), SV.x + SV.y * 2 + SV.z * 4)
	#local SL = F_lin(P.y + 1);
	V(concat("spline_linear ", S), SL.u + SL.v * 2)
	V(concat("noise3d ", S), f_noise3d(P.x*3, P.y*3, P.z*3))
	V(concat("snoise3d ", S), f_snoise3d(P.x*3, P.y*3, P.z*3))
	V(concat("noise_gen1 ", S), f_noise_generator(P.x*3, P.y*3, P.z*3, 1))
	V(concat("noise_gen2 ", S), f_noise_generator(P.x*3, P.y*3, P.z*3, 2))
	V(concat("noise_gen3 ", S), f_noise_generator(P.x*3, P.y*3, P.z*3, 3))
	V(concat("ridged_mf ", S), f_ridged_mf(P.x*2, P.y*2, P.z*2, 0.7, 2.1, 5, 1, 2, 2))
	V(concat("hetero_mf ", S), f_hetero_mf(P.x*2, P.y*2, P.z*2, 0.5, 2, 6.5, 0.9, 1, 2))
	V(concat("ridge ", S), f_ridge(P.x*2, P.y*2, P.z*2, 2, 5.5, 0.6, 0.3, 0.5, 3))
	V(concat("algbr_cyl1 ", S), f_algbr_cyl1(P.x, P.y, P.z, 1, 0.6, 1, 0.5, 20))
	V(concat("algbr_cyl2 ", S), f_algbr_cyl2(P.x, P.y, P.z, 1, 0.6, 0, 0.5, 20))
	V(concat("algbr_cyl3 ", S), f_algbr_cyl3(P.x, P.y, P.z, 1, 0.6, 1, 0.5, 0))
	V(concat("algbr_cyl4 ", S), f_algbr_cyl4(P.x, P.y, P.z, 1, 0.6, 1, 0.5, 20))
	V(concat("bicorn ", S), f_bicorn(P.x, P.y, P.z, 1, 0.6))
	V(concat("bifolia ", S), f_bifolia(P.x, P.y, P.z, 1, 0.6))
	V(concat("blob ", S), f_blob(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3, 0.4))
	V(concat("blob2 ", S), f_blob2(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3))
	V(concat("boy_surface ", S), f_boy_surface(P.x, P.y, P.z, 0.1, 0.6))
	V(concat("comma ", S), f_comma(P.x, P.y, P.z, 1))
	V(concat("cross_ellipsoids ", S), f_cross_ellipsoids(P.x, P.y, P.z, 0.3, 0.6, 0.8, 1.3))
	V(concat("crossed_trough ", S), f_crossed_trough(P.x, P.y, P.z, 1))
	V(concat("cubic_saddle ", S), f_cubic_saddle(P.x, P.y, P.z, 1))
	V(concat("cushion ", S), f_cushion(P.x, P.y, P.z, 1))
	V(concat("devils_curve ", S), f_devils_curve(P.x, P.y, P.z, 1))
	V(concat("devils_curve_2d ", S), f_devils_curve_2d(P.x, P.y, P.z, 1, 0.6, 0.8, 1, 0.4, 30))
	V(concat("dupin_cyclid ", S), f_dupin_cyclid(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3, 0.4, 0.9))
	V(concat("ellipsoid ", S), f_ellipsoid(P.x, P.y, P.z, 1, 0.6, 0.8))
	V(concat("enneper ", S), f_enneper(P.x, P.y, P.z, 1))
	V(concat("flange_cover ", S), f_flange_cover(P.x, P.y, P.z, 0.3, 0.6, 0.8, 1.3))
	V(concat("folium_surface ", S), f_folium_surface(P.x, P.y, P.z, 1, 0.6, 0.8))
	V(concat("folium_surface_2d ", S), f_folium_surface_2d(P.x, P.y, P.z, 1, 0.6, 0.8, 1, 0.4, 0))
	V(concat("glob ", S), f_glob(P.x, P.y, P.z, 1))
	V(concat("heart ", S), f_heart(P.x, P.y, P.z, 1))
	V(concat("helical_torus ", S), f_helical_torus(P.x, P.y, P.z, 1, 3, 2, 0.1, 0.2, 0.3, 1, 2, 0.5, 1))
	V(concat("helix1 ", S), f_helix1(P.x, P.y, P.z, 2, 3, 0.2, 0.8, 1.2, 0.5, 30))
	V(concat("helix1_circle ", S), f_helix1(P.x, P.y, P.z, 2, 3, 0.2, 0.8, 1.2, 1, 0))
	V(concat("helix2 ", S), f_helix2(P.x, P.y, P.z, 0, 3, 0.2, 0.8, 0, 0.5, 0))
	V(concat("hex_x ", S), f_hex_x(P.x*3, P.y*3, P.z, 1))
	V(concat("hex_y ", S), f_hex_y(P.x*3, P.y*3, P.z, 1))
	V(concat("hunt_surface ", S), f_hunt_surface(P.x, P.y, P.z, 0.01))
	V(concat("hyperbolic_torus ", S), f_hyperbolic_torus(P.x, P.y, P.z, 1, 0.6, 0.8))
	V(concat("isect_ellipsoids ", S), f_isect_ellipsoids(P.x, P.y, P.z, 0.3, 0.6, 0.8, 1.3))
	V(concat("kampyle_of_eudoxus ", S), f_kampyle_of_eudoxus(P.x, P.y, P.z, 1, 0.6, 0.8))
	V(concat("kampyle_of_eudoxus_2d ", S), f_kampyle_of_eudoxus_2d(P.x, P.y, P.z, 1, 0.6, 0.8, 1, 0.4, 20))
	V(concat("klein_bottle ", S), f_klein_bottle(P.x, P.y, P.z, 1))
	V(concat("kummer_surface_v1 ", S), f_kummer_surface_v1(P.x, P.y, P.z, 1))
	V(concat("kummer_surface_v2 ", S), f_kummer_surface_v2(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3))
	V(concat("lemniscate_of_gerono ", S), f_lemniscate_of_gerono(P.x, P.y, P.z, 1))
	V(concat("lemniscate_of_gerono_2d ", S), f_lemniscate_of_gerono_2d(P.x, P.y, P.z, 1, 0.6, 0.8, 1, 0.4, 20))
	V(concat("mesh1 ", S), f_mesh1(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3, 0.4))
	V(concat("mitre ", S), f_mitre(P.x, P.y, P.z, 1))
	V(concat("nodal_cubic ", S), f_nodal_cubic(P.x, P.y, P.z, 1))
	V(concat("odd ", S), f_odd(P.x, P.y, P.z, 1))
	V(concat("ovals_of_cassini ", S), f_ovals_of_cassini(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3))
	V(concat("paraboloid ", S), f_paraboloid(P.x, P.y, P.z, 1))
	V(concat("parabolic_torus ", S), f_parabolic_torus(P.x, P.y, P.z, 1, 0.6, 0.8))
	V(concat("ph ", S), f_ph(P.x, P.y, P.z))
	V(concat("pillow ", S), f_pillow(P.x, P.y, P.z, 1))
	V(concat("piriform ", S), f_piriform(P.x, P.y, P.z, 1))
	V(concat("piriform_2d ", S), f_piriform_2d(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3, 1, 0.4, 20))
	V(concat("poly4 ", S), f_poly4(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3, 0.4))
	V(concat("polytubes ", S), f_polytubes(P.x, P.y, P.z, 4, 0.6, 0.8, 1.3, 0.4, 0.9))
	V(concat("quantum ", S), f_quantum(P.x, P.y, P.z, 1))
	V(concat("quartic_paraboloid ", S), f_quartic_paraboloid(P.x, P.y, P.z, 1))
	V(concat("quartic_saddle ", S), f_quartic_saddle(P.x, P.y, P.z, 1))
	V(concat("quartic_cylinder ", S), f_quartic_cylinder(P.x, P.y, P.z, 1, 0.6, 0.8))
	V(concat("r ", S), f_r(P.x, P.y, P.z))
	V(concat("rounded_box ", S), f_rounded_box(P.x, P.y, P.z, 0.1, 0.6, 0.8, 0.3))
	V(concat("sphere ", S), f_sphere(P.x, P.y, P.z, 0.6))
	V(concat("spikes ", S), f_spikes(P.x, P.y, P.z, 0.3, 0.6, 0.8, 1.3, 0.4))
	V(concat("spikes_2d ", S), f_spikes_2d(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3))
	V(concat("spiral ", S), f_spiral(P.x, P.y, P.z, 0.3, 0.1, 1.5, 0, 0, 1))
	V(concat("spiral_sq ", S), f_spiral(P.x, P.y, P.z, 0.3, 0.1, 1.5, 0, 0, 0.5))
	V(concat("steiners_roman ", S), f_steiners_roman(P.x, P.y, P.z, 1))
	V(concat("strophoid ", S), f_strophoid(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3))
	V(concat("strophoid_2d ", S), f_strophoid_2d(P.x, P.y, P.z, 1, 0.6, 0.8, 1.3, 1, 0.4, 20))
	V(concat("superellipsoid ", S), f_superellipsoid(P.x, P.y, P.z, 0.6, 0.8))
	V(concat("th ", S), f_th(P.x, P.y, P.z))
	V(concat("torus ", S), f_torus(P.x, P.y, P.z, 0.8, 0.3))
	V(concat("torus2 ", S), f_torus2(P.x, P.y, P.z, 1, 0.6, 0.8))
	V(concat("torus_gumdrop ", S), f_torus_gumdrop(P.x, P.y, P.z, 1))
	V(concat("umbrella ", S), f_umbrella(P.x, P.y, P.z, 1))
	V(concat("witch_of_agnesi ", S), f_witch_of_agnesi(P.x, P.y, P.z, 1, 0.6))
	V(concat("witch_of_agnesi_2d ", S), f_witch_of_agnesi_2d(P.x, P.y, P.z, 1, 0.6, 0.8, 1, 0.4, 20))
	V(concat("math_inc ", S), sgn(P.x) + even(I) * 10 + clip(P.y, 0, 0.4) * 100 + adj_range2(P.z, 0, 1, 2, 3) + f_sqr(P.x))
	V(concat("f_patterns ", S), f_agate(P.x, P.y, P.z) + f_marble(P.x, P.y, P.z) * 2 + f_wood(P.x, P.y, P.z) * 4 + f_onion(P.x, P.y, P.z) * 8 + f_dents(P.x, P.y, P.z) * 16)
#end
EOF

if [ -z "$POVRAY" ] || ! command -v "$POVRAY" >/dev/null 2>&1; then
	echo "1..0 # SKIP povray is not installed"
	exit 0
fi

cd "$out" || exit 1
"$POVRAY" -D +I"$scene" +O"$out/pov.png" +W8 +H6 +GA -GR -GS 2>&1 | grep '^V ' > "$out/pov.txt"
"$NIMBUS" -q -o "$out/nimbus.png" -W 8 -H 6 "$scene" 2>&1 | grep '^V ' > "$out/nimbus.txt"
n=$(wc -l < "$out/pov.txt")
if [ "$n" -eq 0 ]; then
	echo "1..1"
	echo "not ok 1 - povray printed no values"
	exit 1
fi
# Both lists in the order printed; a value nimbus did not print fails its line.
awk -v n="$n" '
	NR == FNR { name[FNR] = $2 " " $3; want[FNR] = $4; next }
	{ key = $2 " " $3; got[key] = $4; have[key] = 1 }
	END {
		print "1.." n
		bad = 0
		for (i = 1; i <= n; i++) {
			k = name[i]
			if (!(k in have)) { printf "not ok %d - %s (nimbus printed nothing)\n", i, k; bad++; continue }
			d = got[k] - want[i]; if (d < 0) d = -d
			m = want[i] < 0 ? -want[i] : want[i]; if (m < 1) m = 1
			# POV-Ray keeps colours in single precision: pigment values agree to 1e-6
			tol = k ~ /pigment/ ? 1e-6 : 1e-9
			if (d <= tol * m) printf "ok %d - %s = %s\n", i, k, want[i]
			else { printf "not ok %d - %s: nimbus %s, povray %s\n", i, k, got[k], want[i]; bad++ }
		}
		exit bad ? 1 : 0
	}' "$out/pov.txt" "$out/nimbus.txt"
