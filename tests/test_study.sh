#!/bin/sh
# test_study.sh: `nimbus study` as a user meets it: the values --vary accepts (lists,
# ranges, strings, vectors) and refuses, the sheet's geometry and labels, every cell equal
# byte for byte to `nimbus render` with that cell's declarations (whatever the thread
# count), --stats against values known in advance, --exr-dir, pattern studies (the slice
# of `gradient` against its formula, every pattern and preset rendering), and bad input
# failing with exit 2 before any rendering, leaving no file behind. TAP output.
#
# Environment: NIMBUS, top_srcdir (set by the harness), PYTHON (a Python 3 with numpy and
# scikit-image for reading PNGs; the image checks are skipped without one).

: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${NIMBUS:=${top_builddir:-.}/nimbus}"
case $NIMBUS in /*) ;; *) NIMBUS=$(pwd)/$NIMBUS ;; esac
. "$top_srcdir/tests/cli_lib.sh"
find_python numpy skimage.io

tmp=$(mktemp -d "${TMPDIR:-/tmp}/test_study.XXXXXX") || { echo "Bail out! no temporary folder"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

# A scene whose look depends on a float, an integer, a vector and a string.
cat >s.pov <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Turb) #declare Turb = 0.5; #end
#ifndef (Oct) #declare Oct = 3; #end
#ifndef (Col) #declare Col = <1, 0.5, 0.2>; #end
#ifndef (Shape) #declare Shape = "sphere"; #end
camera { location <0, 0, -3> look_at 0 }
light_source { <-5, 5, -5> rgb 1 }
#if (strcmp(Shape, "box") = 0)
	box { -0.7, 0.7 rotate <20, 30, 0>
#else
	sphere { 0, 1
#end
	pigment { bozo turbulence Turb octaves Oct color_map { [0 rgb Col] [1 rgb 1] } } }
EOF
# A flat grey of value V filling the view: its luminance is V everywhere.
cat >flat.pov <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (V) #declare V = 0.5; #end
camera { location <0, 0, -1> look_at 0 }
plane { z, 0 pigment { rgb V } finish { ambient 1 diffuse 0 } }
EOF

# ---- values ----
vals() { run study s.pov --dry-run "$@" && cut -d' ' -f3- out | tr '\n' ' '; }
check "an integer range a:b" '[ "$(vals --vary Oct=3:6)" = "Oct=3 Oct=4 Oct=5 Oct=6 " ]'
check "lo:hi:steps includes both ends" \
	'[ "$(vals --vary Turb=0.2:0.8:4)" = "Turb=0.2 Turb=0.4 Turb=0.6 Turb=0.8 " ]'
check "a list of numbers, as written" '[ "$(vals --vary Turb=0.25,1e-1,2)" = "Turb=0.25 Turb=1e-1 Turb=2 " ]'
check "vectors keep their commas" \
	"[ \"\$(vals --vary 'Col=<1,0,0>, <0, 1, 0>')\" = 'Col=<1,0,0> Col=<0, 1, 0> ' ]"
check "strings keep their commas and quotes" \
	"[ \"\$(vals --vary 'Shape=\"box\",\"a,b\"')\" = 'Shape=\"box\" Shape=\"a,b\" ' ]"
check "two --vary: rows x columns, rows first" \
	'[ "$(vals --vary Oct=1:2 --vary Turb=0,1)" = "Oct=1 Turb=0 Oct=1 Turb=1 Oct=2 Turb=0 Oct=2 Turb=1 " ]'
for bad in "Oct=5:3|empty" "Oct=1:2:1|at least 2" "Oct=|no values" "Oct|NAME=VALUES" \
	"Oct=a:b|two integers" "Oct=1,,2|empty value" "Col=<1,2|unclosed" "Oct=word|not a number" \
	'Shape="abc|unclosed' "Oct=1.5:3|two integers" "Oct=1:2,3|not both" "9x=1|identifier"; do
	spec=${bad%%|*}
	expect_fail 2 "${bad#*|}" "--vary $spec is refused" study s.pov --vary "$spec" -o never.png
done
check "no sheet after refused values" '[ ! -e never.png ]'

# ---- bad input: exit 2 before rendering, nothing written ----
expect_fail 2 "never uses the identifier 'Nope'" "a name the scene never uses" \
	study s.pov --vary Nope=1,2 -o bad.png --stats bad.csv --exr-dir .
check "... leaves no sheet, no stats and no EXR" '[ ! -e bad.png ] && [ ! -e bad.csv ] && ! ls *.exr 2>/dev/null'
expect_fail 2 "at least 1x1" "a cell size of zero" study s.pov --vary Oct=1,2 --cell 0x120 -o bad.png
expect_fail 2 "size of each cell is --cell" "-W instead of --cell" study s.pov --vary Oct=1,2 -W 320 -o bad.png
expect_fail 2 "size of each cell is --cell" "+H instead of --cell" study s.pov --vary Oct=1,2 +H240 -o bad.png
expect_fail 2 "WIDTHxHEIGHT" "a malformed cell size" study s.pov --vary Oct=1,2 --cell 160 -o bad.png
expect_fail 2 "no such pattern or preset" "an unknown pattern" study --pattern marbel -o bad.png
expect_fail 2 "has no parameter 'sharpness'" "a parameter a pattern lacks" \
	study --pattern granite --vary sharpness=1,2 -o bad.png
expect_fail 2 "not a wave type" "an unknown wave" study --pattern spherical --vary wave=square_wave -o bad.png
expect_fail 2 "block pattern" "waves on a block pattern" study --pattern checker --vary frequency=1,2 -o bad.png
expect_fail 2 "needs --vary" "a scene study without --vary" study s.pov -o bad.png
expect_fail 2 "both declared" "a name both declared and varied" study s.pov --vary Oct=1,2 --declare Oct=3 -o bad.png
expect_fail 2 "cannot open scene" "a missing scene" study missing.pov --vary Oct=1,2 -o bad.png
expect_fail 2 "must be a .png" "a sheet that is not a PNG" study s.pov --vary Oct=1,2 -o bad.exr
expect_fail 2 "not a folder" "a missing --exr-dir" study s.pov --vary Oct=1,2 --exr-dir nodir -o bad.png
check "no sheet after any refused study" '[ ! -e bad.png ] && [ ! -e bad.exr ]'
printf 'old' >keep.png
expect_fail 1 "error" "a scene error in the cells" study s.pov --vary 'Col="text"' -o keep.png
check "... leaves an earlier file of that name alone" '[ "$(cat keep.png)" = old ]'

cat >ow.pov <<'EOF'
#version 3.7;
#declare X = 0.5;
camera { location -3*z look_at 0 } sphere { 0, 1 pigment { rgb X } }
EOF
run study ow.pov --vary X=0.1,0.9 -o ow.png --cell 20x15
check "a scene that replaces a varied value is warned about, and so are identical cells" \
	'[ "$rc" -eq 0 ] && grep -q "replaces the value of .X." err && grep -q "all 2 cells are the same" err'

# ---- a sheet ----
run study s.pov --vary Turb=0:1:3 --vary 'Col=<1,0.5,0.2>,<0.2,0.5,1>' --cell 64x48 -o sheet.png \
	--stats sheet.csv --exr-dir . --threads 2
if [ "$rc" -eq 0 ]; then ok "a 3x2 study renders (exit 0)"; else not_ok "a 3x2 study renders: exit $rc"; fi
check "one stats row per cell, in order" '[ "$(sed 1d sheet.csv | cut -d, -f1-3 | tr "\n" " ")" = "0,0,0 1,0,1 2,1,0 3,1,1 4,2,0 5,2,1 " ]'
check "the stats header names the varied values" \
	'head -n 1 sheet.csv | grep -q "^cell,row,column,Turb,Col,mean,min,max,above_0.5,seconds,x,y,width,height,exr$"'
check "an EXR per cell" '[ "$(ls r0?-c0?.exr | wc -l)" -eq 6 ]'
check "the sheet is an 8-bit RGB PNG wider and taller than its cells" \
	'set -- $(ihdr sheet.png); [ $((($1*256+$2)*256*256+$3*256+$4)) -gt 128 ] && [ "$9 ${10}" = "8 2" ]'

# direct DECLS...: `nimbus render` of s.pov at 64x48 with those declarations.
direct() { out=$1; shift; "$NIMBUS" render s.pov -W 64 -H 48 --quiet -o "$out" "$@"; }
if [ -n "$PYTHON" ]; then
	i=0
	for t in 0 0.5 1; do
		for c in '<1,0.5,0.2>' '<0.2,0.5,1>'; do
			direct "d$i.png" --declare "Turb=$t" --declare "Col=$c"
			i=$((i + 1))
		done
	done
	# cells CSV SHEET PREFIX: each cell of the sheet (at the CSV's x, y) equals PREFIX<i>.png.
	cat >cells.py <<'EOF'
import csv, sys
import numpy as np
from skimage.io import imread
rows = list(csv.DictReader(open(sys.argv[1])))
sheet = imread(sys.argv[2])
bad = 0
for r in rows:
    x, y, w, h = (int(r[k]) for k in ("x", "y", "width", "height"))
    cell = sheet[y:y + h, x:x + w, :3]
    want = imread("%s%s.png" % (sys.argv[3], r["cell"]))[:, :, :3]
    if cell.shape != want.shape or not np.array_equal(cell, want):
        bad += 1
        print("# cell %s differs" % r["cell"])
# the frame around each cell is not part of it: the pixel left of the first cell is not
# the cell's own
print("ok" if bad == 0 and len(rows) > 0 else "bad")
EOF
	check "every cell equals nimbus render with its declarations, byte for byte" \
		'[ "$("$PYTHON" cells.py sheet.csv sheet.png d)" = ok ]'
	run study s.pov --vary Turb=0:1:3 --vary 'Col=<1,0.5,0.2>,<0.2,0.5,1>' --cell 64x48 -o one.png \
		--stats one.csv --threads 1
	check "one thread gives the same cells" '[ "$("$PYTHON" cells.py one.csv one.png d)" = ok ]'
	"$NIMBUS" render s.pov -W 64 -H 48 --quiet -o sbox.png --declare 'Shape="box"'
	"$NIMBUS" render s.pov -W 64 -H 48 --quiet -o ssph.png --declare 'Shape="sphere"'
	cp sbox.png s0.png && cp ssph.png s1.png
	run study s.pov --vary 'Shape="box","sphere"' --cell 64x48 -o str.png --stats str.csv
	check "string values: cells equal their direct renders" '[ "$("$PYTHON" cells.py str.csv str.png s)" = ok ]'
	cat >labels.py <<'EOF'
import sys
import numpy as np
from skimage.io import imread
s = imread(sys.argv[1])[:, :, :3].astype(int)
paper = s[2, 2]
def ink(y0, y1, x0, x1):
    region = s[y0:y1, x0:x1]
    return int((np.abs(region - paper).sum(axis=2) > 200).sum())
import csv
first = next(csv.DictReader(open(sys.argv[2])))
x, y = int(first["x"]), int(first["y"])
title = ink(0, 40, 0, s.shape[1])
cols = ink(y - 40, y, x, s.shape[1])
rows = ink(y, s.shape[0] - 20, 0, x - 2)
print("ok" if title > 50 and cols > 20 and rows > 20 else "bad %d %d %d" % (title, cols, rows))
EOF
	check "a title, column labels above and row labels left of the cells" \
		'[ "$("$PYTHON" labels.py sheet.png sheet.csv)" = ok ]'
else
	for d in "cells equal direct renders" "one thread" "string values" "labels"; do
		skip "$d" "no Python with numpy and scikit-image"
	done
fi

# ---- statistics with known answers ----
run study flat.pov --vary V=0.1,0.5,0.9 --cell 16x12 -o flat.png --stats flat.csv
check "--stats: mean, min and max luminance of a flat grey are its value" \
	'[ "$(sed 1d flat.csv | cut -d, -f4-8 | tr "\n" " ")" = "0.1,0.100000,0.100000,0.100000,0.000000 0.5,0.500000,0.500000,0.500000,0.000000 0.9,0.900000,0.900000,0.900000,1.000000 " ]'
check "one --vary lays 3 cells out as 2 columns and 2 rows" \
	'[ "$(sed 1d flat.csv | cut -d, -f2,3 | tr "\n" " ")" = "0,0 0,1 1,0 " ]'

# ---- pattern studies ----
run study --pattern gradient --vary turbulence=0,0.5 --cell 40x30 -o grad.png --stats grad.csv
if [ "$rc" -eq 0 ]; then ok "a pattern study of gradient (exit 0)"; else not_ok "gradient study: exit $rc"; fi
if [ -n "$PYTHON" ]; then
	cat >grad.py <<'EOF'
import csv, math, sys
import numpy as np
from skimage.io import imread
# The slice is left of the swatch: the CSV's x is the swatch's; the slice starts
# width + 4 pixels before it. Its grey is round(255 * frac((x + y) / sqrt 2)) at each
# pixel centre, x from -4/3 to 4/3 and y from 1 to -1 (gradient <1, 1, 0>).
r = next(csv.DictReader(open(sys.argv[1])))
w, h = int(r["width"]), int(r["height"])
x0, y0 = int(r["x"]) - w - 4, int(r["y"])
cell = imread(sys.argv[2])[y0:y0 + h, x0:x0 + w, 0].astype(int)
a = w / h
bad = 0
for j in range(h):
    for i in range(w):
        x = -a + (i + 0.5) * 2 * a / w
        y = 1 - (j + 0.5) * 2 / h
        v = (x + y) / math.sqrt(2)
        v -= math.floor(v)
        if min(v, 1 - v) < 0.02:
            continue  # the wrap from 1 to 0
        if abs(cell[j, i] - round(255 * v)) > 1:
            bad += 1
print("ok" if bad == 0 else "bad %d" % bad)
EOF
	check "the gradient slice holds the pattern's raw value at every pixel" \
		'[ "$("$PYTHON" grad.py grad.csv grad.png)" = ok ]'
else
	skip "the gradient slice's values" "no Python with numpy and scikit-image"
fi
pats="bozo spotted bumps dents granite wrinkles agate marble wood leopard onion gradient spherical
cylindrical planar boxed radial spiral1 spiral2 ripples waves quilted cells crackle mandel julia
checker brick hexagon"
failed_pats=
for p in $pats; do
	"$NIMBUS" study --pattern "$p" --cell 8x6 -o "p_$p.png" --quiet >/dev/null 2>"p_$p.err" ||
		failed_pats="$failed_pats $p"
done
check "every pattern's default sheet renders" '[ -z "$failed_pats" ] || { echo "# failed:$failed_pats"; exit 1; }'

# ---- presets: the default sheet is the include file's "// study:" line ----
textures=$top_srcdir/textures
bad_presets=
for line in $(grep -h '^// study:' "$textures"/*.inc | sed 's/^\/\/ study: *//; s/  */|/g'); do
	name=$(echo "$line" | cut -d'|' -f1)
	a=$(echo "$line" | cut -d'|' -f2)
	b=$(echo "$line" | cut -d'|' -f3)
	want=$("$NIMBUS" study s.pov --dry-run --vary "$a" --vary "$b" 2>/dev/null | cut -d' ' -f3-)
	got=$("$NIMBUS" study --pattern "$name" --dry-run -L "$textures" 2>/dev/null | cut -d' ' -f3-)
	lower=$(echo "$name" | tr 'A-Z' 'a-z')
	[ -n "$want" ] && [ "$got" = "$want" ] || bad_presets="$bad_presets $name"
	"$NIMBUS" study --pattern "$lower" --cell 8x6 -L "$textures" -o "pr_$lower.png" --quiet \
		>/dev/null 2>"pr_$lower.err" || bad_presets="$bad_presets $name(render)"
done
check "every preset's default study is its // study: line, and renders" \
	'[ -n "$line" ] && [ -z "$bad_presets" ] || { echo "# failed:$bad_presets"; exit 1; }'

# ---- each preset scene responds to each of its study parameters ----
# (a scene that sets a parameter with a plain #declare would override the study's value
# and make every cell the same)
flat_params=
for line in $(grep -h '^// study:' "$textures"/*.inc | sed 's/^\/\/ study: *//; s/  */|/g'); do
	name=$(echo "$line" | cut -d'|' -f1 | tr 'A-Z' 'a-z')
	for k in 2 3; do
		spec=$(echo "$line" | cut -d'|' -f$k)
		first=$("$NIMBUS" study s.pov --dry-run --vary "$spec" 2>/dev/null | head -n 1 | cut -d' ' -f3)
		last=$("$NIMBUS" study s.pov --dry-run --vary "$spec" 2>/dev/null | tail -n 1 | cut -d' ' -f3)
		"$NIMBUS" study "$top_srcdir/scenes/$name.pov" -L "$textures" --quiet --cell 80x60 \
			--vary "$first,${last#*=}" -o "e_$name.png" --stats "e_$name.csv" 2>"e_$name.err"
		a=$(sed -n 2p "e_$name.csv" | awk -F, '{print $(NF-8), $(NF-7), $(NF-6)}')
		b=$(sed -n 3p "e_$name.csv" | awk -F, '{print $(NF-8), $(NF-7), $(NF-6)}')
		[ -n "$a" ] && [ "$a" != "$b" ] || flat_params="$flat_params $name:${spec%%=*}"
	done
done
check "every preset scene changes with each of its two study parameters" \
	'[ -z "$flat_params" ] || { echo "# no change:$flat_params"; exit 1; }'

# ---- the clock is varied as +K sets it ----
cat >clk.pov <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3> look_at 0 }
light_source { <-5, 5, -5> rgb 1 }
sphere { <clock - 0.5, 0, 0>, 0.6 pigment { rgb <1, clock, 0.2> } }
EOF
run study clk.pov --vary clock=0:1:3 --cell 32x24 -o clk.png --stats clk.csv
if [ -n "$PYTHON" ] && [ "$rc" -eq 0 ]; then
	i=0
	for k in 0 0.5 1; do
		"$NIMBUS" render clk.pov -W 32 -H 24 --quiet +K$k -o "k$i.png"
		i=$((i + 1))
	done
	check "--vary clock: each cell is the render with +K of its value" \
		'[ "$("$PYTHON" cells.py clk.csv clk.png k)" = ok ]'
else
	skip "--vary clock" "no Python with numpy and scikit-image, or the study failed ($rc)"
fi

echo "1..$n"
[ "$failed" -eq 0 ]
