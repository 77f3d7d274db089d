#!/bin/sh
# compatibility.sh: renders POV-Ray's own sample scenes with nimbus and with POV-Ray 3.7 and
# writes docs/compatibility.md: the scenes whose 8-bit PNGs agree to PSNR >= 40 dB, and for
# every other scene what stopped it (nimbus's first error line, or the PSNR reached).
#
# Usage (from a build folder, after `make`):
#   sh /path/to/docs/compatibility.sh [scene-folder-or-file ...]
# or `make compatibility`. Environment: NIMBUS (default ./nimbus), POVRAY (default: povray on
# PATH), NB_COMPAT_JOBS (parallel scenes, default 2), NB_COMPAT_TIMEOUT (seconds per render,
# default 120), NB_COMPAT_OUT (work folder, default tests/out/compat), NB_COMPAT_DOC (the
# file written, default docs/compatibility.md next to this script), NB_COMPAT_POV_CACHE
# (folder keeping POV-Ray's images between runs, default tests/out/compat-povray; the sample
# scenes and POV-Ray do not change between runs; `off` renders them again). Scenes are rendered at
# 160x120 with POV-Ray's defaults otherwise (clock 0, no antialiasing), each from its own
# folder so its relative #include and image files resolve as they do for POV-Ray users.
set -u
here=$(cd "$(dirname "$0")" && pwd)
: "${NIMBUS:=$(pwd)/nimbus}"
: "${POVRAY:=$(command -v povray 2>/dev/null || true)}"
: "${NB_COMPAT_JOBS:=2}"
: "${NB_COMPAT_TIMEOUT:=120}"
: "${NB_COMPAT_OUT:=$(pwd)/tests/out/compat}"
: "${NB_COMPAT_DOC:=$here/compatibility.md}"
: "${NB_COMPAT_MIN_PSNR:=40}"
: "${NB_COMPAT_POV_CACHE:=$(pwd)/tests/out/compat-povray}"
SCENES_ROOT=/usr/share/povray-3.7/scenes

[ -x "$NIMBUS" ] || { echo "compatibility.sh: no nimbus binary at $NIMBUS (run make first)" >&2; exit 2; }
[ -n "$POVRAY" ] || { echo "compatibility.sh: povray is not installed" >&2; exit 2; }
NIMBUS=$(cd "$(dirname "$NIMBUS")" && pwd)/$(basename "$NIMBUS")
mkdir -p "$NB_COMPAT_OUT" || exit 2
if [ "$NB_COMPAT_POV_CACHE" != off ] && [ "${1:-}" != --one ]; then
	# Keyed by POV-Ray's version: another POV-Ray renders the scenes again.
	NB_COMPAT_POV_CACHE=$NB_COMPAT_POV_CACHE/$("$POVRAY" --version 2>&1 | sed -n 's/^POV-Ray \([^ ,]*\).*/\1/p' | head -n 1)
	mkdir -p "$NB_COMPAT_POV_CACHE" || exit 2
fi

# One scene: prints a tab-separated result line "scene<TAB>status<TAB>detail".
# status is pass, psnr (below the threshold), nimbus (nimbus failed), povray (POV-Ray failed),
# both (neither gives an image).
one() {
	s=$1
	dir=$(dirname "$s")
	rel=${s#"$SCENES_ROOT"/}
	base=$(echo "$rel" | tr '/' '_' | sed 's/\.pov$//')
	nb=$NB_COMPAT_OUT/$base.nimbus.png
	pv=$NB_COMPAT_OUT/$base.povray.png
	rm -f "$nb" "$pv"
	cached=
	[ "$NB_COMPAT_POV_CACHE" != off ] && cached=$NB_COMPAT_POV_CACHE/$base
	if [ -n "$cached" ] && [ -f "$cached.none" ]; then
		:
	elif [ -n "$cached" ] && [ -s "$cached.png" ]; then
		cp "$cached.png" "$pv"
	else
		(cd "$dir" && timeout "$NB_COMPAT_TIMEOUT" "$POVRAY" -D "+I$s" "+O$pv" +W160 +H120 +FN8 -GA \
			+WT1 >/dev/null 2>&1)
		if [ -n "$cached" ]; then
			if [ -s "$pv" ]; then cp "$pv" "$cached.png"; else : > "$cached.none"; fi
		fi
	fi
	pov_ok=0
	[ -s "$pv" ] && pov_ok=1
	if ! (cd "$dir" && timeout "$NB_COMPAT_TIMEOUT" "$NIMBUS" render "$s" -o "$nb" -W 160 -H 120 \
		--threads 1 --quiet >/dev/null 2>"$NB_COMPAT_OUT/$base.nimbus.log") || ! [ -s "$nb" ]; then
		if [ $pov_ok = 0 ]; then
			printf '%s\tboth\tPOV-Ray gives no image either (run alone, without its .ini)\n' "$rel"
			return
		fi
		# The reason, not where it happened: the text after "error: " (scenes print #debug
		# text without newlines, so it need not start the line).
		log=$NB_COMPAT_OUT/$base.nimbus.log
		why=$(grep -o 'error: .*' "$log" | head -n 1 | sed 's/^error: //')
		[ -n "$why" ] || why=$(grep -v 'warning:' "$log" | grep -m1 -i 'not supported\|cannot\|unknown')
		[ -n "$why" ] || why="no image (timeout after ${NB_COMPAT_TIMEOUT}s or crash)"
		why=$(echo "$why" | cut -c1-160)
		printf '%s\tnimbus\t%s\n' "$rel" "$why"
		return
	fi
	if [ $pov_ok = 0 ]; then
		printf '%s\tpovray\tPOV-Ray gave no image within %ss\n' "$rel" "$NB_COMPAT_TIMEOUT"
		return
	fi
	psnr=$("$NIMBUS" compare "$pv" "$nb" 2>/dev/null | sed -n 's/^PSNR \([^ ]*\) dB.*/\1/p' | head -n 1)
	if awk -v p="$psnr" -v t="$NB_COMPAT_MIN_PSNR" \
		'BEGIN { if (p == "inf" || p == "+inf" || (p != "" && p + 0 >= t + 0)) exit 0; exit 1 }'; then
		printf '%s\tpass\t%s\n' "$rel" "$psnr"
	else
		printf '%s\tpsnr\t%s\n' "$rel" "${psnr:-?}"
	fi
}

if [ "${1:-}" = --one ]; then
	one "$2"
	exit 0
fi

if [ $# -eq 0 ]; then
	set -- "$SCENES_ROOT"
fi
list=$NB_COMPAT_OUT/scenes.txt
for arg in "$@"; do
	if [ -d "$arg" ]; then
		find -L "$arg" -name '*.pov' -type f
	else
		echo "$arg"
	fi
done | sort > "$list"

results=$NB_COMPAT_OUT/results.tsv
export NIMBUS POVRAY NB_COMPAT_OUT NB_COMPAT_TIMEOUT NB_COMPAT_MIN_PSNR NB_COMPAT_POV_CACHE
# Each scene runs in a copy of this script (`--one`), NB_COMPAT_JOBS at a time.
xargs -r -P "$NB_COMPAT_JOBS" -n 1 sh "$here/compatibility.sh" --one < "$list" | sort > "$results"

total=$(wc -l < "$results")
npass=$(awk -F'\t' '$2 == "pass"' "$results" | wc -l)
{
	echo "# POV-Ray sample scenes that nimbus renders"
	echo
	echo "Written by \`docs/compatibility.sh\` (\`make compatibility\`) on $(date -u +%Y-%m-%d) with"
	echo "$("$NIMBUS" --version 2>/dev/null | head -n 1) and $("$POVRAY" --version 2>&1 | grep -m1 'POV-Ray' || echo POV-Ray)."
	echo "Each scene in \`$SCENES_ROOT\` is rendered unmodified by both at 160x120"
	echo "(8-bit PNG, clock 0, no antialiasing); it passes when the PSNR is at least $NB_COMPAT_MIN_PSNR dB."
	echo
	echo "**$npass of $total scenes pass.**"
	echo
	echo "## What stops the others"
	echo
	echo "| reason | scenes |"
	echo "|---|---:|"
	awk -F'\t' '$2 == "nimbus" { r = $3; sub(/ in .*/, "", r); n[r]++ }
		$2 == "psnr" { n["renders, but below " t " dB"]++ }
		$2 == "povray" { n["POV-Ray itself gives no image in time"]++ }
		$2 == "both" { n["neither renders it alone (the scene needs its .ini or animation)"]++ }
		END { for (k in n) printf "| %s | %d |\n", k, n[k] }' t="$NB_COMPAT_MIN_PSNR" "$results" |
		sort -t'|' -k3,3nr
	echo
	echo "## Scenes within $NB_COMPAT_MIN_PSNR dB"
	echo
	echo "| scene | PSNR (dB) |"
	echo "|---|---:|"
	awk -F'\t' '$2 == "pass" { printf "| %s | %s |\n", $1, $3 }' "$results"
	echo
	echo "## The other scenes"
	echo
	echo "| scene | result |"
	echo "|---|---|"
	awk -F'\t' '$2 == "psnr" { printf "| %s | PSNR %s dB |\n", $1, $3 }
		$2 == "nimbus" { d = $3; gsub(/\|/, "\\|", d); printf "| %s | %s |\n", $1, d }
		$2 == "povray" || $2 == "both" { printf "| %s | %s |\n", $1, $3 }' "$results"
} > "$NB_COMPAT_DOC.tmp" && mv "$NB_COMPAT_DOC.tmp" "$NB_COMPAT_DOC"
echo "compatibility.sh: $npass of $total scenes within $NB_COMPAT_MIN_PSNR dB; wrote $NB_COMPAT_DOC"
