#!/bin/sh
# test_grid_pov.sh: density_file df3 against POV-Ray 3.7 itself (TAP).
#
# tests/grid_probe writes three df3 files (4x3x5 8-bit, 4x3x5 16-bit, 3x4x2 32-bit, with
# full-scale and zero voxels among pseudo-random ones) and a scene printing, with #debug,
# function { pattern { density_file df3 F interpolate N } } at 20 points for N = 0, 1, 2;
# povray runs it; the probe prints the same values from nimbus's nb_density_grid placed in
# a pattern. Every value must agree within 1e-6 (NB_GRID_TOL). One TAP line per file and
# mode. Skips when povray is missing.
: "${top_builddir:=$(pwd)}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
: "${NB_GRID_TOL:=1e-6}"
probe=$top_builddir/tests/grid_probe

if [ -z "$POVRAY" ] || [ ! -x "$POVRAY" ]; then
	echo "1..0 # SKIP povray not installed (set POVRAY to the povray binary)"
	exit 0
fi
if [ ! -x "$probe" ]; then
	echo "1..1"
	echo "not ok 1 - $probe not built"
	exit 1
fi

out=$top_builddir/tests/out/grid
mkdir -p "$out" || exit 1
"$probe" write "$out" || exit 1
"$probe" scene > "$out/probe.pov" || exit 1
"$probe" values "$out" > "$out/nimbus.txt" || exit 1
(cd "$out" && "$POVRAY" -D +Iprobe.pov +O/dev/null +W1 +H1 +GA 2>&1) > "$out/povray.log"
grep '^V ' "$out/povray.log" > "$out/povray.txt"

# Lines are "V file mode point value".
awk -v tol="$NB_GRID_TOL" -v pov="$out/povray.txt" '
BEGIN {
	while ((getline line < pov) > 0) {
		split(line, f, " ")
		pv[f[2] " " f[3] " " f[4]] = f[5]
	}
}
{
	key = $2 " " $3
	if (!(key in seen)) { order[++n] = key; seen[key] = 1; worst[key] = 0; missing[key] = 0 }
	k = $2 " " $3 " " $4
	if (!(k in pv)) { missing[key]++; next }
	d = $5 - pv[k]
	if (d < 0) d = -d
	if (d > worst[key]) { worst[key] = d; at[key] = $4 " (nimbus " $5 ", povray " pv[k] ")" }
}
END {
	printf "1..%d\n", n
	bad = 0
	for (i = 1; i <= n; i++) {
		key = order[i]
		split(key, f, " ")
		if (missing[key] > 0) {
			printf "not ok %d - %s interpolate %s: %d values missing from povray\n", i, f[1], f[2], missing[key]
			bad++
		} else if (worst[key] > tol) {
			printf "not ok %d - %s interpolate %s: differs by %g at point %s\n", i, f[1], f[2], worst[key], at[key]
			bad++
		} else {
			printf "ok %d - %s interpolate %s: 20 points within %g of povray (worst %g)\n", i, f[1], f[2], tol, worst[key]
		}
	}
	exit bad > 0
}' "$out/nimbus.txt"
