#!/bin/sh
# test_pattern_pov.sh: every pattern of the engine against POV-Ray 3.7 itself (TAP).
#
# tests/pattern_probe holds a table of pattern texts (every kind, each noise generator,
# turbulence on and off, warps, wave types, frequency and phase, crackle forms and metrics,
# brick sizes, fractal exponents, ...) with the C initialiser nimbus builds for each. The
# probe writes a scene printing, with #debug, function { pattern { P } } at 20 fixed points
# for every P; povray runs it; the probe prints the same values from nimbus; every value
# must agree within 1e-6. One TAP line per pattern text. Skips when povray is missing.
#
# Environment: top_builddir (where tests/pattern_probe is), POVRAY, NB_PATTERN_TOL.
: "${top_builddir:=$(pwd)}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
: "${NB_PATTERN_TOL:=1e-6}"
probe=$top_builddir/tests/pattern_probe

if [ -z "$POVRAY" ] || [ ! -x "$POVRAY" ]; then
	echo "1..0 # SKIP povray not installed (set POVRAY to the povray binary)"
	exit 0
fi
if [ ! -x "$probe" ]; then
	echo "1..1"
	echo "not ok 1 - $probe not built"
	exit 1
fi

out=$top_builddir/tests/out/pattern
mkdir -p "$out" || exit 1
"$probe" scene > "$out/probe.pov" || exit 1
"$probe" names > "$out/names.txt" || exit 1
"$probe" values > "$out/nimbus.txt" || exit 1
# +GA sends #debug output to the terminal streams; POV-Ray writes in its own folder only.
(cd "$out" && "$POVRAY" -D +Iprobe.pov +O/dev/null +W1 +H1 +GA 2>&1) > "$out/povray.log"
grep '^V ' "$out/povray.log" > "$out/povray.txt"

# Lines are "V entry point value"; both files list the same entries and points in order.
paste -d ' ' "$out/povray.txt" "$out/nimbus.txt" | awk -v tol="$NB_PATTERN_TOL" -v names="$out/names.txt" '
BEGIN {
	n = 0
	while ((getline line < names) > 0) {
		i = index(line, " ")
		name[n++] = substr(line, i + 1)
	}
}
{
	if ($2 != $6 || $3 != $7) { bad_order = 1; next }
	e = $2; d = $4 - $8; if (d < 0) d = -d
	seen[e]++
	if (d > worst[e]) { worst[e] = d; at[e] = $3; pv[e] = $4; nv[e] = $8 }
	if (d > all) all = d
}
END {
	print "1.." n
	for (e = 0; e < n; e++) {
		ok = seen[e] > 0 && worst[e] <= tol && !bad_order
		printf "%s %d - %s (max |diff| %.3g)\n", ok ? "ok" : "not ok", e + 1, name[e], worst[e]
		if (!seen[e]) print "# no povray values (see povray.log)"
		else if (!ok) printf "# point %d: povray %s nimbus %s\n", at[e], pv[e], nv[e]
	}
	printf "# largest difference over all patterns: %.3g\n", all
}'
