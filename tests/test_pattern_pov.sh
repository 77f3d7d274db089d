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
# The same texts are then parsed by nimbus itself (NIMBUS) and must
# give the same values; a text nimbus's parser rejects fails.
#
# Environment: top_builddir (where tests/pattern_probe is), POVRAY, NIMBUS, NB_PATTERN_TOL.
: "${top_builddir:=$(pwd)}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
: "${NIMBUS:=$top_builddir/nimbus}"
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

# The texts through nimbus's own parser. nimbus stops at a text it cannot parse; the run
# then goes on from the next text, so such a text fails alone.
: > "$out/parsed.txt"
: > "$out/parsed.log"
if [ -x "$NIMBUS" ]; then
	n=$(wc -l < "$out/names.txt")
	e=0
	while [ "$e" -lt "$n" ]; do
		"$probe" scene "$e" > "$out/from.pov"
		"$NIMBUS" render "$out/from.pov" -o "$out/from.png" -W 1 -H 1 > "$out/from.log" 2>&1
		grep '^V ' "$out/from.log" >> "$out/parsed.txt"
		# The first text without its 20 values is where nimbus stopped.
		stop=$(awk -v e="$e" -v n="$n" '$1 == "V" { c[$2]++ }
			END { for (i = e; i < n; i++) if (c[i] < 20) { print i; exit } print n }' \
			"$out/from.log")
		[ "$stop" -lt "$n" ] && grep -v '^V ' "$out/from.log" | sed "s/^/[$stop] /" >> "$out/parsed.log"
		e=$((stop + 1))
	done
fi

# Lines are "V entry point value". The C table must match povray at every point; so must
# the parsed texts, where nimbus parsed them.
awk -v tol="$NB_PATTERN_TOL" -v names="$out/names.txt" -v pov="$out/povray.txt" \
    -v nb="$out/nimbus.txt" -v parsed="$out/parsed.txt" -v plog="$out/parsed.log" '
function load(file, arr,    line, f) {
	while ((getline line < file) > 0) {
		split(line, f, " ")
		arr[f[2] " " f[3]] = f[4]
		npts[f[2]]++
	}
}
# Largest |difference| of entry e against povray, -1 when a value is missing.
function worst(arr, e,    i, d, w) {
	w = -1
	for (i = 0; i < 20; i++) {
		if (!((e " " i) in pv) || !((e " " i) in arr))
			return -1
		d = arr[e " " i] - pv[e " " i]
		if (d < 0) d = -d
		if (d > w) { w = d; wi = i }
	}
	return w
}
BEGIN {
	n = 0
	while ((getline line < names) > 0)
		name[n++] = substr(line, index(line, " ") + 1)
	while ((getline line < plog) > 0)
		if (line ~ /error/ && !(substr(line, 2, index(line, "]") - 2) in err))
			err[substr(line, 2, index(line, "]") - 2)] = line
	load(pov, pv)
	load(nb, cv)
	load(parsed, qv)
	print "1.." 2 * n
	all = 0
	pall = 0
	for (e = 0; e < n; e++) {
		w = worst(cv, e)
		ok = w >= 0 && w <= tol
		if (w > all) all = w
		printf "%s %d - %s (max |diff| %.3g)\n", ok ? "ok" : "not ok", e + 1, name[e], w
		if (w < 0)
			print "# values missing from povray (see povray.log) or the probe"
		else if (!ok)
			printf "# point %d: povray %s nimbus %s\n", wi, pv[e " " wi], cv[e " " wi]
	}
	for (e = 0; e < n; e++) {
		w = worst(qv, e)
		if (w < 0) {
			printf "not ok %d - parsed by nimbus: %s (nimbus does not parse it)\n", n + e + 1, name[e]
			if (e in err) print "# " err[e]
			continue
		}
		ok = w <= tol
		if (w > pall) pall = w
		printf "%s %d - parsed by nimbus: %s (max |diff| %.3g)\n", ok ? "ok" : "not ok", n + e + 1, name[e], w
		if (!ok)
			printf "# point %d: povray %s nimbus %s\n", wi, pv[e " " wi], qv[e " " wi]
	}
	printf "# largest difference, C table: %.3g; parsed by nimbus: %.3g\n", all, pall
}'
