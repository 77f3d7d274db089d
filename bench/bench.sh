#!/bin/sh
# bench.sh: times POV-Ray 3.7 and nimbus on the comparison scenes and prints a table of wall
# time and peak memory (resident set), with the ratios povray/nimbus (above 1: nimbus is
# faster or smaller). Each renderer renders each scene once as a warm-up (file cache,
# page cache) and once measured, with the same image size and thread count.
#
#   bench/bench.sh [SCENE.pov ...]          (default: tests/pov/*.pov and scenes/*.pov)
#
# Environment: top_srcdir, top_builddir (default: the source tree of this script and the
# current folder), POVRAY, NIMBUS, BENCH_W, BENCH_H (default 640x480), BENCH_THREADS
# (default: every core). Writes $top_builddir/bench/out/bench.md and keeps the images there.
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
else
	scenes=$(ls "$top_srcdir"/tests/pov/*.pov "$top_srcdir"/scenes/*.pov 2>/dev/null)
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

table=$out/bench.md.tmp
{
	echo "POV-Ray 3.7 versus nimbus at ${W}x${H}, $threads thread(s), one measured run after a"
	echo "warm-up; wall time and peak resident memory from GNU time. Ratios are povray/nimbus"
	echo "(above 1: nimbus is faster / smaller). Written by bench/bench.sh on $(date -u +%Y-%m-%d)."
	echo
	echo "| scene | povray s | nimbus s | time ratio | povray MiB | nimbus MiB | memory ratio |"
	echo "|---|---:|---:|---:|---:|---:|---:|"
} > "$table"

printf '%-22s %9s %9s %7s %10s %10s %7s\n' scene "povray s" "nimbus s" ratio \
	"povray MiB" "nimbus MiB" ratio
for s in $scenes; do
	case $s in
	*/scenes/*) name=scenes_$(basename "$s" .pov) ;;
	*) name=$(basename "$s" .pov) ;;
	esac
	for run in warmup measured; do
		p=$(measure "$name.povray.$run" sh -c 'cd "$1" && shift && exec "$@"' sh "$out" \
			"$POVRAY" -D "+I$s" "+O$name.povray.png" +W$W +H$H +FN8 -GA +WT$threads)
	done
	for run in warmup measured; do
		n=$(measure "$name.nimbus.$run" "$NIMBUS" render "$s" -o "$out/$name.nimbus.png" \
			-W $W -H $H --threads $threads --quiet)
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
mv "$table" "$out/bench.md"
echo "wrote $out/bench.md"
