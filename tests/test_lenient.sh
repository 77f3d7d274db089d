#!/bin/sh
# test_lenient.sh: nimbus render --lenient. An unsupported object modifier or block
# (photons {} in global_settings, an object and a light; radiosity {}) is skipped, nested
# braces and all, with one located warning per keyword, and the rest renders (exit 0, the
# same image as the scene without them); without --lenient the first one is a located
# error (exit 1). TAP output.
#
# Environment: NIMBUS, top_srcdir.

: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${NIMBUS:=${top_builddir:-.}/nimbus}"
case $NIMBUS in /*) ;; *) NIMBUS=$(pwd)/$NIMBUS ;; esac
. "$top_srcdir/tests/cli_lib.sh"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/test_lenient.XXXXXX") || { echo "Bail out! no temporary folder"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

cat >full.pov <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1.0
	photons { spacing 0.01 media 100 { } } radiosity { brightness 1 } }
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> rgb 1 photons { reflection on } }
// (line 6: no object keyword is unsupported any more; light_group was the example)
union { sphere { 0, 1 photons { target } pigment { rgb x } }
	sphere { 0, 0.5 cutaway_textures } }
sphere { x, 0.5 cutaway_textures pigment { rgb y } photons { collect off } }
SCENE
cat >plain.pov <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> rgb 1 }
union { sphere { 0, 1 pigment { rgb x } } sphere { 0, 0.5 } }
sphere { x, 0.5 pigment { rgb y } }
SCENE

run render full.pov -o full.png -W 40 -H 30 -q --lenient
check "--lenient renders the rest (exit 0)" '[ "$rc" -eq 0 ] && [ -s full.png ]'
check "a located warning for the photons block in global_settings" \
	'grep -qx "full.pov:3:2: warning: photons is not supported; skipped" err'
check "a located warning for radiosity" \
	'grep -qx "full.pov:3:41: warning: radiosity is not supported; skipped" err'
check "a located warning for the unsupported modifier (in a CSG: the first one)" \
	'grep -qx "full.pov:8:18: warning: cutaway_textures is not supported; skipped" err'
check "one warning per keyword, no error" \
	'[ "$(grep -c "warning: photons" err)" -eq 1 ] && [ "$(grep -c "warning: cutaway_textures" err)" -eq 1 ] &&
	 [ "$(wc -l <err)" -eq 3 ]'
run render plain.pov -o plain.png -W 40 -H 30 -q
run compare plain.png full.png
check "the same image as the scene without the unsupported parts" 'grep -q "PSNR inf dB" out'

expect_fail 1 "^full.pov:3:2: error: photons is not supported yet" \
	"without --lenient: a located error" render full.pov -o strict.png -W 40 -H 30 -q
check "without --lenient: no image" '[ ! -e strict.png ]'

printf '#version 3.7;\nsphere { 0, 1 photons { target { }\n' >open.pov
expect_fail 1 "No matching } in 'photons'" "an unclosed skipped block is an error" \
	render open.pov -o open.png -W 8 -H 6 -q --lenient
printf '#version 3.7;\nsphere { 0, 1 photons }\n' >bare.pov
expect_fail 1 "bare.pov:2:15: error: photons is not supported yet" \
	"a block keyword without its block stays an error" render bare.pov -o bare.png -W 8 -H 6 -q --lenient

echo "1..$n"
[ "$failed" -eq 0 ]
