#!/bin/sh
# test_convert.sh: `nimbus convert` (TAP). tests/mkconvert.py (Debian's /usr/bin/python3 with
# pyopenvdb, nibabel, numpy) writes the inputs and reads back what nimbus wrote:
#  - a VDB blob with a rotated, anisotropic, offset transform, converted to a 32-bit df3 with
#    its .inc: POV-Ray renders the df3 placed by Nb_Volume_Transform, nimbus renders the VDB,
#    the images must agree to PSNR >= 40 dB (they are identical: inf); nimbus's df3 branch
#    agrees too; the df3 moved by two voxels (a voxel gives 38 dB) must not (PSNR < 40 dB);
#  - a NIfTI file with a flipped, oblique affine, to df3 with --range, against the same
#    file converted to VDB (nimbus's scene language takes NIfTI through the VDB; the VDB's
#    values at the NIfTI's world positions are checked with nibabel), and the shipped
#    phantom head (HU, --range -1000:1000);
#  - round trips vdb -> nii -> vdb, vdb -> raw -> vdb -> raw, --resample of a linear field
#    (exact under trilinear interpolation), --range and the default range as printed;
#  - errors: a missing grid (exit 1, the grids listed, nothing written), a truncated file,
#    an unknown extension and a raw input without --raw-size (exit 2).
# Skips what needs POV-Ray or the Python modules when they are missing.
: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${top_builddir:=$(pwd)}"
: "${NIMBUS:=$top_builddir/nimbus}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
out=$top_builddir/tests/out/convert
rm -rf "$out"
mkdir -p "$out" || exit 1
case $NIMBUS in /*) ;; *) NIMBUS=$(pwd)/$NIMBUS ;; esac
cd "$out" || exit 1
. "$top_srcdir/tests/cli_lib.sh"
PY=/usr/bin/python3
MK="$top_srcdir/tests/mkconvert.py"
if ! [ -x "$PY" ] || ! "$PY" -c 'import pyopenvdb, nibabel, numpy' 2>/dev/null; then
	echo "1..0 # SKIP no /usr/bin/python3 with pyopenvdb and nibabel"
	exit 0
fi
if ! "$PY" "$MK" make . > make.log 2>&1; then
	echo "Bail out! tests/mkconvert.py make failed: $(tail -1 make.log)"
	exit 1
fi

# psnr A B: the PSNR of two images in dB (inf for identical ones).
psnr() { "$NIMBUS" compare "$1" "$2" 2>/dev/null | sed -n 's/^PSNR \([^ ]*\) dB.*/\1/p'; }
at_least() { awk -v p="$1" -v t="$2" 'BEGIN { exit !(p == "inf" || p + 0 >= t + 0) }'; }
below() { awk -v p="$1" -v t="$2" 'BEGIN { exit !(p != "inf" && p != "" && p + 0 < t + 0) }'; }
nb_render() { # SCENE PNG [options]
	s=$1 o=$2
	shift 2
	"$NIMBUS" render "$s" -o "$o" -W 160 -H 120 --quiet "$@" > "$o.log" 2>&1
}
pov_render() { # SCENE PNG
	"$POVRAY" -D "+I$1" "+O$2" +W160 +H120 +FN8 +WT1 -GA > "$2.log" 2>&1 && [ -s "$2" ]
}

# scene NAME INC DF3 SOURCE SCALE: a box from Nb_Volume_Min to Nb_Volume_Max holding an
# emitting, absorbing medium; nimbus reads SOURCE (a density) unless DF3 is declared, POV-Ray
# reads the df3 file placed by Nb_Volume_Transform, its values mapped back by Nb_Volume_Range;
# both densities times SCALE. SHIFT (declared) moves the df3 by that many voxels along x.
scene() {
	cat > "$1.pov" <<EOF
#version 3.7;
global_settings { assumed_gamma 1 }
#include "$2"
#declare C = (Nb_Volume_Min + Nb_Volume_Max) / 2;
#declare S = vlength(Nb_Volume_Max - Nb_Volume_Min);
#ifndef (SHIFT) #declare SHIFT = 0; #end
camera { location C + <0.35, 0.5, -1.5> * S look_at C angle 36 }
background { rgb 0 }
#macro Df3()
  density_file df3 "$3" interpolate 1
  color_map { [0 rgb Nb_Volume_Range.u * $5] [1 rgb Nb_Volume_Range.v * $5] }
  translate <SHIFT / NX, 0, 0>
  transform Nb_Volume_Transform
#end
box { Nb_Volume_Min, Nb_Volume_Max hollow pigment { rgbt 1 }
  interior { media { emission <1, 0.8, 0.5> * 8 / S absorption <0.5, 0.8, 1> * 3 / S
    method 3 intervals 1 samples 60
    density {
#ifdef (nimbus_version)
  #ifdef (DF3) Df3() #else multiply { $4, $5 } #end
#else
  Df3()
#end
    } } } }
EOF
}
df3_nx() { od -An -tu1 -j0 -N2 "$1" | awk '{ print $1 * 256 + $2 }'; }

# ---- (a) a VDB blob against POV-Ray ----
run convert blob.vdb blob.df3 --bits 32
check "vdb -> 32-bit df3 and its .inc" '[ "$rc" -eq 0 ] && [ -s blob.df3 ] && grep -q "Nb_Volume_Transform = transform" blob.inc'
range=$("$PY" "$MK" range blob.vdb)
lo=${range% *} hi=${range#* }
check "the default range printed is the data's minimum to maximum ($lo:$hi)" \
	"grep -q 'range $lo:$hi (the data' out && grep -q 'Nb_Volume_Range = <$lo' blob.inc"
check "the df3 holds the voxels, padded by one background voxel ($("$PY" "$MK" df3 blob.df3 blob.vdb "$lo" "$hi" 32))" \
	'"$PY" "$MK" df3 blob.df3 blob.vdb "$lo" "$hi" 32 >/dev/null'
scene blob blob.inc blob.df3 'density_file vdb "blob.vdb" interpolate 1' 1
sed -i "s/^#ifndef (SHIFT)/#declare NX = $(df3_nx blob.df3);\n&/" blob.pov
nb_render blob.pov blob_nb.png
nb_render blob.pov blob_nbdf3.png --declare DF3=1
nb_render blob.pov blob_shift.png --declare DF3=1 --declare SHIFT=2
p=$(psnr blob_nbdf3.png blob_nb.png)
check "nimbus from the df3 and the .inc against nimbus from the VDB: PSNR $p dB (>= 40)" 'at_least "$p" 40'
p=$(psnr blob_shift.png blob_nb.png)
check "the df3 moved by two voxels differs: PSNR $p dB (< 40)" 'below "$p" 40'
if [ -n "$POVRAY" ] && pov_render blob.pov blob_pov.png; then
	p=$(psnr blob_pov.png blob_nb.png)
	echo "# POV-Ray from blob.df3 against nimbus from blob.vdb: PSNR $p dB"
	check "POV-Ray from the df3 against nimbus from the VDB: PSNR $p dB (>= 40)" 'at_least "$p" 40'
else
	skip "POV-Ray from the df3 against nimbus from the VDB" "povray is missing or failed"
fi

# ---- (b) NIfTI: an oblique, flipped affine, and the phantom head ----
run convert oblique.nii.gz oblique.df3 --range 0:200
check "nii -> df3 with --range 0:200 (printed)" '[ "$rc" -eq 0 ] && grep -q "range 0:200;" out && grep -q "Nb_Volume_Range = <0, 200>" oblique.inc'
run convert oblique.nii.gz oblique.vdb
check "nii -> vdb keeps the values at the same world positions ($("$PY" "$MK" same oblique.nii.gz oblique.vdb 1e-5))" \
	'[ "$rc" -eq 0 ] && "$PY" "$MK" same oblique.nii.gz oblique.vdb 1e-5 >/dev/null'
scene oblique oblique.inc oblique.df3 'density_file vdb "oblique.vdb" interpolate 1' '1 / 200'
sed -i "s/^#ifndef (SHIFT)/#declare NX = $(df3_nx oblique.df3);\n&/" oblique.pov
nb_render oblique.pov oblique_nb.png
nb_render oblique.pov oblique_nbdf3.png --declare DF3=1
p=$(psnr oblique_nbdf3.png oblique_nb.png)
check "nimbus from the NIfTI's df3 against nimbus from its VDB: PSNR $p dB (>= 40)" 'at_least "$p" 40'
if [ -n "$POVRAY" ] && pov_render oblique.pov oblique_pov.png; then
	p=$(psnr oblique_pov.png oblique_nb.png)
	echo "# POV-Ray from oblique.df3 against nimbus: PSNR $p dB"
	check "POV-Ray from the NIfTI's df3 against nimbus: PSNR $p dB (>= 40)" 'at_least "$p" 40'
else
	skip "POV-Ray from the NIfTI's df3 against nimbus" "povray is missing or failed"
fi
head=$top_srcdir/scenes/data/phantom_head.nii.gz
if [ -s "$head" ] && [ -n "$POVRAY" ]; then
	"$NIMBUS" convert "$head" head.df3 --range -1000:1000 > head.log 2>&1 &&
		"$NIMBUS" convert "$head" head.vdb >> head.log 2>&1
	# HU above -1000, clamped to the range as df3 clamps, scaled: 0 at -1000 HU, 0.25 at
	# 1000 HU (the df3's 0 and 1)
	scene head head.inc head.df3 \
		'clamp { add { density_file vdb "head.vdb" interpolate 1, 1000 }, 0, 2000 }' '1 / 8000'
	sed -i "s/^#ifndef (SHIFT)/#declare NX = $(df3_nx head.df3);\n&/; s/\\[0 rgb Nb_Volume_Range.u \\* 1 \\/ 8000\\]/[0 rgb 0]/; s/\\[1 rgb Nb_Volume_Range.v \\* 1 \\/ 8000\\]/[1 rgb 0.25]/" head.pov
	nb_render head.pov head_nb.png
	if pov_render head.pov head_pov.png; then
		p=$(psnr head_pov.png head_nb.png)
		echo "# POV-Ray from head.df3 (16-bit, -1000:1000 HU) against nimbus: PSNR $p dB"
		check "the phantom head: POV-Ray from the df3 against nimbus: PSNR $p dB (>= 40)" 'at_least "$p" 40'
	else
		skip "the phantom head against POV-Ray" "povray failed"
	fi
else
	skip "the phantom head against POV-Ray" "no phantom_head.nii.gz or no povray"
fi

# ---- (c) round trips, --resample, --range ----
run convert blob.vdb rt.nii
run convert rt.nii rt.vdb
check "vdb -> nii -> vdb: the same values at the same places ($("$PY" "$MK" same blob.vdb rt.vdb 0))" \
	'"$PY" "$MK" same blob.vdb rt.vdb 0 >/dev/null && "$PY" "$MK" same rt.vdb blob.vdb 0 >/dev/null'
run convert blob.vdb rt.vdb --grid heat
check "vdb -> vdb keeps the grid's name and values" \
	'"$PY" "$MK" same rt.vdb:heat blob.vdb:heat 0 >/dev/null && ! "$PY" "$MK" same rt.vdb:heat blob.vdb:density 0.1 >/dev/null'
run convert blob.vdb rt.raw
size=$(sed -n 's/.*: \([0-9]*\) x \([0-9]*\) x \([0-9]*\) voxels.*/\1,\2,\3/p' out)
run convert rt.raw rt2.vdb --raw-size "$size"
run convert rt2.vdb rt2.raw
check "vdb -> raw float32 -> vdb -> raw gives the same bytes ($size voxels)" \
	'cmp -s rt.raw rt2.raw && [ "$(wc -c < rt.raw)" -eq $((4 * $(echo "$size" | tr , "*"))) ]'
run convert blob.vdb rt8.raw --raw-type uint8
run convert rt8.raw rt8.vdb --raw-size "$size" --raw-type uint8
run convert rt8.vdb rt8b.raw --raw-type uint8
check "uint8 raw round trip gives the same bytes" 'cmp -s rt8.raw rt8b.raw'
run convert linear.vdb lin.nii --resample 21,17,13
check "--resample 21,17,13 of a linear field is exact ($("$PY" "$MK" linear lin.nii 21 17 13))" \
	'[ "$rc" -eq 0 ] && "$PY" "$MK" linear lin.nii 21 17 13 >/dev/null'
run convert linear.vdb lin.vdb --resample 4,3,7 --interpolate 2
check "--resample 4,3,7 tricubic of a linear field is exact ($("$PY" "$MK" linear lin.vdb 4 3 7))" \
	'[ "$rc" -eq 0 ] && "$PY" "$MK" linear lin.vdb 4 3 7 >/dev/null'
run convert linear.vdb lin.df3 --resample 21,17,13
check "a df3 resampled at half steps is padded by two: $(head -c 6 lin.df3 | od -An -tu1 | tr -s ' ')" \
	'[ "$(head -c 6 lin.df3 | od -An -tu1 | tr -s " ")" = " 0 25 0 21 0 17" ]'
run convert blob.vdb r.df3 --bits 8 --range 0.2:0.6
check "--range 0.2:0.6 is honoured and printed ($("$PY" "$MK" df3 r.df3 blob.vdb 0.2 0.6 8))" \
	'grep -q "8-bit, range 0.2:0.6;" out && grep -q "Nb_Volume_Range = <0.2, 0.6>" r.inc && "$PY" "$MK" df3 r.df3 blob.vdb 0.2 0.6 8 >/dev/null'

# ---- (d) errors ----
expect_fail 1 "has no grid 'smoke' (its grids: 'density', 'heat')" "a missing grid lists the grids" \
	convert blob.vdb none.df3 --grid smoke
check "a failed conversion leaves no output and no .inc" '! [ -e none.df3 ] && ! [ -e none.inc ] && [ -z "$(ls -a | grep "none\.")" ]'
head -c 3000 blob.vdb > trunc.vdb
expect_fail 1 "trunc.vdb" "a truncated VDB file is refused" convert trunc.vdb trunc.df3
expect_fail 2 "is not a .vdb, .nii, .nii.gz, .raw or .df3 file" "an unknown extension" \
	convert blob.vdb blob.xyz
expect_fail 2 "needs --raw-size" "a raw input without --raw-size" convert rt.raw x.df3
echo "1..$n"
[ "$failed" -eq 0 ]
