#!/bin/sh
# bench.sh: times POV-Ray 3.7 and nimbus on the comparison scenes and prints a table of wall
# time and peak memory (resident set), with the ratios povray/nimbus (above 1: nimbus is
# faster or smaller). Each renderer renders each scene once as a warm-up (file cache, page
# cache), then BENCH_RUNS times measured, the two alternating, at the same size and threads.
#
#   bench/bench.sh [SCENE.pov ...]          (default: tests/pov/*.pov and scenes/*.pov but
#                                           the media scenes)
#   BENCH_SET=media bench/bench.sh          the media scenes: POV-Ray's ten in
#                                           $POV_MEDIA_DIR and the 19 media scenes of
#                                           scenes/ (writes bench/out/bench_media.md)
#
# Environment: top_srcdir, top_builddir (default: the source tree of this script and the
# current folder), POVRAY, NIMBUS, BENCH_W, BENCH_H (default 640x480), BENCH_THREADS
# (default: every core), BENCH_SET (all or media), BENCH_WARMUP (0: no warm-up run),
# BENCH_RUNS (measured runs per renderer and scene, default 3: the table keeps the fastest
# time and the largest peak memory, so one run slowed by another process on a shared machine
# does not decide the ratio),
# POV_MEDIA_DIR (default /usr/share/povray-3.7/scenes/interior/media). Writes
# $top_builddir/bench/out/bench.md (or bench_media.md) and keeps the images there. POV-Ray gets the scene's folder and textures/
# as library paths (+L: it does not search the scene's folder), nimbus gets -L textures/.
# Needs GNU time as /usr/bin/time (Debian package `time`).
set -u

here=$(cd "$(dirname "$0")" && pwd)
: "${top_srcdir:=$(dirname "$here")}"
: "${top_builddir:=$(pwd)}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
: "${NIMBUS:=$top_builddir/nimbus}"
W=${BENCH_W:-640}
H=${BENCH_H:-480}
threads=${BENCH_THREADS:-$(nproc 2>/dev/null || echo 1)}
top_srcdir=$(cd "$top_srcdir" && pwd)
top_builddir=$(cd "$top_builddir" && pwd)
TIME=/usr/bin/time
set_name=${BENCH_SET:-all}
n_runs=${BENCH_RUNS:-3}
case $n_runs in '' | *[!0-9]* | 0) echo "bench.sh: BENCH_RUNS must be a positive integer" >&2; exit 2 ;; esac
runs=warmup
i=1
while [ "$i" -le "$n_runs" ]; do runs="$runs measured$i"; i=$((i + 1)); done
warm_note=" after a warm-up"
[ "${BENCH_WARMUP:-1}" = 0 ] && { runs=${runs#warmup }; warm_note=" (no warm-up)"; }
: "${POV_MEDIA_DIR:=/usr/share/povray-3.7/scenes/interior/media}"
textures=$top_srcdir/textures
media_scenes="cumulus stratocumulus stratus cirrus cumulonimbus candle campfire torch fireball plume
	wisps steam fog_bank haze smoke ground_fog spotlight_beams df3_volume emitter_cloud"

die() {
	echo "bench.sh: $*" >&2
	exit 2
}

[ -x "$TIME" ] || die "$TIME not found: install GNU time (apt-get install time)"
[ -n "$POVRAY" ] && [ -x "$POVRAY" ] || die "povray not found (set POVRAY)"
[ -x "$NIMBUS" ] || die "nimbus not found at $NIMBUS (build it first, or set NIMBUS)"

if [ $# -gt 0 ]; then
	scenes=
	for s in "$@"; do
		scenes="$scenes $(cd "$(dirname "$s")" && pwd)/$(basename "$s")"
	done
elif [ "$set_name" = media ]; then
	scenes=$(ls "$POV_MEDIA_DIR"/*.pov 2>/dev/null)
	for m in $media_scenes; do
		[ -f "$top_srcdir/scenes/$m.pov" ] && scenes="$scenes $top_srcdir/scenes/$m.pov"
	done
else
	# The media scenes of scenes/ have their own set (make bench runs both).
	scenes=
	for s in $(ls "$top_srcdir"/tests/pov/*.pov "$top_srcdir"/scenes/*.pov 2>/dev/null); do
		case " $media_scenes " in *" $(basename "$s" .pov) "*) continue ;; esac
		scenes="$scenes $s"
	done
fi
[ -n "$scenes" ] || die "no scenes"

out=$top_builddir/bench/out
mkdir -p "$out" || die "cannot create $out"

# measure NAME CMD...: runs CMD under GNU time and prints "seconds KiB", or "fail" when the
# command failed. Output of the command itself goes to $out/NAME.log.
measure() {
	m_log=$1
	shift
	if "$TIME" -o "$out/$m_log.time" -f '%e %M' "$@" >"$out/$m_log.log" 2>&1; then
		tail -n 1 "$out/$m_log.time"
	else
		echo fail
	fi
}

# best A B: of two "seconds KiB" results the smaller time and the larger memory; "fail"
# when either failed; B alone when A is empty.
best() {
	if [ -z "$1" ]; then echo "$2"; return; fi
	if [ "$1" = fail ] || [ "$2" = fail ]; then echo fail; return; fi
	echo "$1 $2" | awk '{ printf "%s %s\n", ($3 < $1 ? $3 : $1), ($4 > $2 ? $4 : $2) }'
}

# GNU time measures the process it starts, so each renderer must be that process: POV-Ray
# is started by a shell that enters the output folder (where it may always write) and then
# replaces itself with povray.

# ratio A B: A/B with two decimals, or "-" when either is missing or B is zero.
ratio() {
	awk -v a="$1" -v b="$2" 'BEGIN {
		if (a == "" || b == "" || a == "-" || b == "-" || b + 0 == 0) print "-";
		else printf "%.2f\n", a / b }'
}
mib() {
	awk -v k="$1" 'BEGIN { if (k == "" || k == "-") print "-"; else printf "%.1f\n", k / 1024 }'
}

result=bench.md
[ "$set_name" = media ] && result=bench_media.md
table=$out/$result.tmp
{
	echo "POV-Ray 3.7 versus nimbus at ${W}x${H}, $threads thread(s), the fastest of $n_runs runs$warm_note"
	echo "(the renderers alternating); wall time and the largest peak resident memory from GNU time. Ratios are povray/nimbus"
	echo "(above 1: nimbus is faster / smaller). Written by bench/bench.sh on $(date -u +%Y-%m-%d)."
	echo
	echo "| scene | povray s | nimbus s | time ratio | povray MiB | nimbus MiB | memory ratio |"
	echo "|---|---:|---:|---:|---:|---:|---:|"
} > "$table"

printf '%-22s %9s %9s %7s %10s %10s %7s\n' scene "povray s" "nimbus s" ratio \
	"povray MiB" "nimbus MiB" ratio
for s in $scenes; do
	case $s in
	"$top_srcdir"/scenes/*) name=scenes_$(basename "$s" .pov) ;;
	*) name=$(basename "$s" .pov) ;;
	esac
	# The renderers alternate run by run, so a slow spell of the machine falls on both.
	p= n=
	for run in $runs; do
		pr=$(measure "$name.povray.$run" sh -c 'cd "$1" && shift && exec "$@"' sh "$out" \
			"$POVRAY" -D "+I$s" "+O$name.povray.png" "+L$(dirname "$s")" "+L$textures" \
			+W$W +H$H +FN8 -GA +WT$threads)
		nr=$(measure "$name.nimbus.$run" "$NIMBUS" render "$s" -o "$out/$name.nimbus.png" \
			-L "$textures" -W $W -H $H --threads $threads --quiet)
		[ "$run" = warmup ] && continue
		p=$(best "$p" "$pr")
		n=$(best "$n" "$nr")
	done
	ps=- pk=- ns=- nk=-
	[ "$p" != fail ] && { ps=${p% *}; pk=${p#* }; }
	[ "$n" != fail ] && { ns=${n% *}; nk=${n#* }; }
	tr=$(ratio "$ps" "$ns")
	pm=$(mib "$pk")
	nm=$(mib "$nk")
	mr=$(ratio "$pk" "$nk")
	[ "$p" = fail ] && ps="fail"
	[ "$n" = fail ] && ns="fail"
	printf '%-22s %9s %9s %7s %10s %10s %7s\n' "$name" "$ps" "$ns" "$tr" "$pm" "$nm" "$mr"
	echo "| $name | $ps | $ns | $tr | $pm | $nm | $mr |" >> "$table"
done
mv "$table" "$out/$result"
echo "wrote $out/$result"
