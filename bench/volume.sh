#!/bin/sh
# volume.sh: a VDB volume against the same data as a dense df3 file (issue 14). First
# bench/volume_bench (memory of the sparse plume against its dense float32 and 16-bit df3
# equivalents, evaluations per second), then bench/vdb_plume.pov - scenes/vdb_plume.pov's
# plume, scenes/data/plume.vdb grid "density" - rendered at the same size three ways:
#   nimbus from the VDB file; nimbus from the same voxels as a 16-bit df3 file; POV-Ray from
#   that df3 file.
# The df3 file holds the grid's active box with one voxel of background around it (POV-Ray's
# trilinear df3 wraps at the edges), values * 65535, and is placed on the grid's voxels
# (plume_df3.inc); /usr/bin/python3 with pyopenvdb and numpy writes it. Each renderer renders
# once as a warm-up, then BENCH_RUNS times (default 3), the three alternating; the table keeps
# the fastest wall time and the largest peak resident memory (GNU time -v), with the ratios
# POV-Ray df3 / nimbus VDB and nimbus df3 / nimbus VDB (above 1: the VDB render is faster or
# smaller), and the PSNR of the df3 images against the VDB one (the same picture).
#
# Environment: top_srcdir, top_builddir (default: this script's source tree and the current
# folder), POVRAY, NIMBUS, VOLUME_BENCH (default $top_builddir/bench/volume_bench; skipped
# when absent), BENCH_W, BENCH_H (default 640x480; BENCH_QUICK=1: 320x240), BENCH_THREADS
# (default: every core), BENCH_RUNS. Writes $top_builddir/bench/out/volume/ (images, df3
# file, logs) and bench/out/volume.md.
set -u

here=$(cd "$(dirname "$0")" && pwd)
: "${top_srcdir:=$(dirname "$here")}"
: "${top_builddir:=$(pwd)}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
: "${NIMBUS:=$top_builddir/nimbus}"
: "${VOLUME_BENCH:=$top_builddir/bench/volume_bench}"
top_srcdir=$(cd "$top_srcdir" && pwd)
top_builddir=$(cd "$top_builddir" && pwd)
if [ "${BENCH_QUICK:-0}" = 1 ]; then dw=320 dh=240; else dw=640 dh=480; fi
W=${BENCH_W:-$dw}
H=${BENCH_H:-$dh}
threads=${BENCH_THREADS:-$(nproc 2>/dev/null || echo 1)}
n_runs=${BENCH_RUNS:-3}
case $n_runs in '' | *[!0-9]* | 0) echo "volume.sh: BENCH_RUNS must be a positive integer" >&2; exit 2 ;; esac
PY=/usr/bin/python3
TIME=/usr/bin/time
scene=$top_srcdir/bench/vdb_plume.pov
vdb=$top_srcdir/scenes/data/plume.vdb
textures=$top_srcdir/textures
out=$top_builddir/bench/out/volume

die() {
	echo "volume.sh: $*" >&2
	exit 2
}

[ -x "$TIME" ] || die "$TIME not found: install GNU time (apt-get install time)"
[ -x "$NIMBUS" ] || die "nimbus not found at $NIMBUS (build it first, or set NIMBUS)"
[ -f "$vdb" ] || die "no $vdb"
mkdir -p "$out" || die "cannot create $out"

if [ -x "$VOLUME_BENCH" ]; then
	echo "== memory and evaluations: $VOLUME_BENCH =="
	"$VOLUME_BENCH" "$vdb" density | tee "$out/volume_bench.txt"
fi

echo "== the plume as a 16-bit df3 file ($PY, pyopenvdb, numpy) =="
"$PY" - "$vdb" density "$out/plume.df3" "$out/plume_df3.inc" <<'EOF' || die "cannot write the df3 file (needs $PY with pyopenvdb and numpy)"
import sys
import numpy as np
import pyopenvdb as vdb

src, name, df3, inc = sys.argv[1:5]
g = vdb.read(src, name)
lo, hi = g.evalActiveVoxelBoundingBox()
lo = [c - 1 for c in lo]
n = [h + 1 - l + 1 for l, h in zip(lo, hi)]
a = np.zeros(n, dtype=np.float32)
g.copyToArray(a, ijk=tuple(lo))
if a.min() < 0 or a.max() > 1:
    sys.exit("values outside [0, 1] do not fit a df3 file")
raw = np.rint(a.astype(np.float64) * 65535).astype(">u2")
with open(df3, "wb") as f:
    f.write(np.array(n, dtype=">u2").tobytes())
    f.write(raw.transpose(2, 1, 0).tobytes())  # x fastest
o = np.array(g.transform.indexToWorld(tuple(lo)))
step = [np.array(g.transform.indexToWorld(tuple(lo[c] + (c == d) for c in range(3)))) - o for d in range(3)]
if any(abs(step[d][c]) > 1e-12 for d in range(3) for c in range(3) if c != d):
    sys.exit("the grid's map is not axis-aligned")
vec = lambda v: "<%.17g, %.17g, %.17g>" % tuple(v)
with open(inc, "w") as f:
    f.write('#declare Plume_Df3 = "%s";\n' % df3)
    f.write("#declare Plume_Df3_Scale = %s;\n" % vec([step[c][c] * n[c] for c in range(3)]))
    f.write("#declare Plume_Df3_Translate = %s;\n" % vec(o))
print("%d x %d x %d voxels (the active box and one around it), %d bytes" % (n[0], n[1], n[2], 6 + 2 * a.size))
EOF

# measure NAME CMD...: runs CMD under GNU time -v; prints "seconds KiB", or "fail".
measure() {
	m_log=$1
	shift
	if "$TIME" -v -o "$out/$m_log.time" "$@" >"$out/$m_log.log" 2>&1; then
		awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0
				for (i = 1; i <= n; i++) s = s * 60 + t[i] }
			/Maximum resident set size/ { k = $2 }
			END { printf "%.2f %d\n", s, k }' "$out/$m_log.time"
	else
		echo fail
	fi
}
best() {
	if [ -z "$1" ]; then echo "$2"; return; fi
	if [ "$1" = fail ] || [ "$2" = fail ]; then echo fail; return; fi
	echo "$1 $2" | awk '{ printf "%s %s\n", ($3 < $1 ? $3 : $1), ($4 > $2 ? $4 : $2) }'
}
ratio() {
	awk -v a="$1" -v b="$2" 'BEGIN {
		if (a == "" || b == "" || a == "-" || b == "-" || b + 0 == 0) print "-";
		else printf "%.2f\n", a / b }'
}

render_nimbus_vdb() {
	measure "nimbus_vdb.$1" "$NIMBUS" render "$scene" -o "$out/nimbus_vdb.png" -L "$textures" \
		--declare "Plume_Vdb=\"$vdb\"" -W "$W" -H "$H" --threads "$threads" --quiet
}
render_nimbus_df3() {
	measure "nimbus_df3.$1" "$NIMBUS" render "$scene" -o "$out/nimbus_df3.png" -L "$textures" \
		-L "$out" --declare Use_Df3=1 -W "$W" -H "$H" --threads "$threads" --quiet
}
# GNU time measures the process it starts: a shell enters the output folder (where POV-Ray
# may write) and replaces itself with povray.
render_povray_df3() {
	measure "povray_df3.$1" sh -c 'cd "$1" && shift && exec "$@"' sh "$out" "$POVRAY" -D \
		"+I$scene" +Opovray_df3.png "+L$top_srcdir/bench" "+L$textures" "+L$out" \
		Declare=Use_Df3=1 +W"$W" +H"$H" +FN8 -GA +WT"$threads"
}

have_povray=1
[ -n "$POVRAY" ] && [ -x "$POVRAY" ] || { have_povray=0; echo "volume.sh: no povray: its column stays empty" >&2; }
echo "== renders at ${W}x${H}, $threads thread(s), warm-up then the fastest of $n_runs =="
nv= nd= pd=
runs=warmup
i=1
while [ "$i" -le "$n_runs" ]; do runs="$runs run$i"; i=$((i + 1)); done
for run in $runs; do
	a=$(render_nimbus_vdb "$run")
	b=$(render_nimbus_df3 "$run")
	c=fail
	[ $have_povray = 1 ] && c=$(render_povray_df3 "$run")
	echo "  $run: nimbus vdb $a, nimbus df3 $b, povray df3 $c (s KiB)"
	[ "$run" = warmup ] && continue
	nv=$(best "$nv" "$a")
	nd=$(best "$nd" "$b")
	pd=$(best "$pd" "$c")
done

psnr() {
	[ -f "$1" ] && [ -f "$2" ] || { echo -; return; }
	"$NIMBUS" compare "$1" "$2" 2>/dev/null | sed -n 's/.*PSNR[^0-9i]*\([0-9.]*\|inf\) *dB.*/\1/p' | head -n 1
}
p_nd=$(psnr "$out/nimbus_vdb.png" "$out/nimbus_df3.png")
p_pd=$(psnr "$out/nimbus_vdb.png" "$out/povray_df3.png")

field() { [ "$1" = fail ] || [ -z "$1" ] && { echo -; return; }; echo "$1" | cut -d' ' -f"$2"; }
mib() { awk -v k="$1" 'BEGIN { if (k == "" || k == "-") print "-"; else printf "%.1f\n", k / 1024 }'; }
vs=$(field "$nv" 1) vk=$(field "$nv" 2)
ds=$(field "$nd" 1) dk=$(field "$nd" 2)
ps=$(field "$pd" 1) pk=$(field "$pd" 2)
md=$out/../volume.md
{
	echo "bench/vdb_plume.pov (scenes/data/plume.vdb) at ${W}x${H}, $threads thread(s), the fastest of"
	echo "$n_runs runs after a warm-up; wall time and peak resident memory from GNU time -v. Ratios: that"
	echo "render over nimbus from the VDB file (above 1: the VDB render is faster / smaller)."
	echo "Written by bench/volume.sh on $(date -u +%Y-%m-%d)."
	echo
	echo "| render | s | MiB | time ratio | memory ratio | PSNR against nimbus VDB |"
	echo "|---|---:|---:|---:|---:|---:|"
	echo "| nimbus, VDB | $vs | $(mib "$vk") | 1 | 1 | - |"
	echo "| nimbus, 16-bit df3 | $ds | $(mib "$dk") | $(ratio "$ds" "$vs") | $(ratio "$dk" "$vk") | ${p_nd:--} dB |"
	echo "| POV-Ray 3.7, 16-bit df3 | $ps | $(mib "$pk") | $(ratio "$ps" "$vs") | $(ratio "$pk" "$vk") | ${p_pd:--} dB |"
} >"$md"
cat "$md"
echo "wrote $(cd "$(dirname "$md")" && pwd)/volume.md"
