#!/bin/sh
# test_levoy_render.sh: Levoy's isosurface in a media render (TAP). tests/data/levoy_shell.pov
# shows an emitter ball's 0.5 iso-value as a shell of radius 0.541, a ring 27 px from the
# centre at 120x120. Seen edge-on the shell is crossed along a long chord, face-on twice
# across its thickness: the ring must be over 2x brighter (measured 2.74x) than the centre, the centre lit
# (> 0.01), and beyond the shell exactly black. The same image on 1 and 2 threads.
: "${top_srcdir:=$(pwd)}"
: "${top_builddir:=$(pwd)}"
nimbus=$top_builddir/nimbus
probe=$top_builddir/tests/levoy_probe
out=$top_builddir/tests/out/levoy
mkdir -p "$out" || exit 1
echo "1..3"
scene=$top_srcdir/tests/data/levoy_shell.pov
"$nimbus" render "$scene" -o "$out/shell1.png" -W 120 -H 120 --threads 1 >/dev/null 2>&1
"$nimbus" render "$scene" -o "$out/shell2.png" -W 120 -H 120 --threads 2 >/dev/null 2>&1
set -- $("$probe" "$out/shell1.png" 27.06)
echo "# centre $1, ring $2, outside $3 (linear luminance)"
if awk -v c="$1" -v r="$2" 'BEGIN { exit !(c > 0.01 && r > 2 * c) }'; then
	echo "ok 1 - the shell's ring is over 2x its centre ($2 vs $1)"
else
	echo "not ok 1 - ring $2, centre $1: want centre > 0.01 and ring > 2x centre"
fi
if [ "$3" = "0.000000" ]; then echo "ok 2 - black beyond the shell"
else echo "not ok 2 - beyond the shell: $3, want 0"; fi
if cmp -s "$out/shell1.png" "$out/shell2.png"; then echo "ok 3 - the same image on 1 and 2 threads"
else echo "not ok 3 - 1 and 2 threads differ"; fi
