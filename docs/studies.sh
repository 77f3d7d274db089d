#!/bin/sh
# studies.sh: writes the study sheets of docs/studies/ (`make studies`), the pictures of the
# README's gallery: for each preset of textures/ (its "// study:" line), a sheet of its
# scene in scenes/ varying the two parameters the line names; the candle over its clock;
# and pattern studies of granite, bozo, crackle, wood and spherical.
#
# Environment: NIMBUS (the nimbus binary), top_srcdir (the source tree); NB_STUDY_CELL
# (default 160x120).

: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${NIMBUS:=$top_srcdir/nimbus}"
: "${NB_STUDY_CELL:=160x120}"
out=$top_srcdir/docs/studies
textures=$top_srcdir/textures
mkdir -p "$out" || exit 1
status=0
study() {
	echo "studies: $1"
	shift
	"$NIMBUS" study "$@" -L "$textures" --quiet || status=1
}

for line in $(grep -h '^// study:' "$textures"/*.inc | sed 's/^\/\/ study: *//; s/  */|/g'); do
	name=$(echo "$line" | cut -d'|' -f1 | tr 'A-Z' 'a-z')
	a=$(echo "$line" | cut -d'|' -f2)
	b=$(echo "$line" | cut -d'|' -f3)
	study "$name" "$top_srcdir/scenes/$name.pov" --vary "$a" --vary "$b" --cell "$NB_STUDY_CELL" \
		-o "$out/$name.png"
done
study "candle over clock" "$top_srcdir/scenes/candle.pov" --vary clock=0:0.875:8 --cell 90x120 \
	-o "$out/candle-clock.png" --title "candle.pov: the flame as the clock runs from 0 to 0.875"
for p in granite bozo crackle wood spherical; do
	study "pattern $p" --pattern "$p" --cell "$NB_STUDY_CELL" -o "$out/pattern-$p.png"
done
exit $status
