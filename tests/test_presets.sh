#!/bin/sh
# test_presets.sh: the preset libraries textures/clouds.inc, fire.inc and smoke.inc through
# their uniform interface (TAP output). For each of the 14 presets:
#   1. its `// study:` line names parameters the file declares, and the file defines the
#      macros Name_Density, Name_Media and Name;
#   2. a scene of `object { Name() }` (camera, sun, ground), with both study parameters
#      declared to the last value of their study range before the #include, renders in
#      nimbus at 160x120: exit 0, a 160x120 PNG, not one colour throughout (when python3
#      is there to read it), different from the same scene without the object (PSNR below
#      60 dB: the preset shows) and from the preset at its defaults (PSNR below 60 dB: the
#      study parameters change it);
#   3. POV-Ray renders the same scene within 40 dB (skipped when povray is not installed).
# Environment: top_srcdir, top_builddir, NIMBUS, POVRAY (set by `make check`), NB_POV_TIMEOUT
# (seconds per render, default 120).

here=$(cd "$(dirname "$0")" && pwd)
: "${top_srcdir:=$(dirname "$here")}"
: "${top_builddir:=$(pwd)}"
: "${NIMBUS:=$top_builddir/nimbus}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
: "${NB_POV_TIMEOUT:=120}"
top_srcdir=$(cd "$top_srcdir" && pwd)
NIMBUS=$(cd "$(dirname "$NIMBUS")" && pwd)/$(basename "$NIMBUS")
textures=$top_srcdir/textures
. "$here/pov_lib.sh"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/test_presets.XXXXXX") || { echo "Bail out! no temporary folder"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
. "$here/cli_lib.sh"
find_python zlib

presets="clouds:Cumulus clouds:Stratocumulus clouds:Stratus clouds:Cirrus
	clouds:Cumulonimbus fire:Candle fire:Campfire fire:Torch fire:Fireball smoke:Plume
	smoke:Wisps smoke:Steam smoke:Fog_Bank smoke:Haze"
echo "1..42"

# last_value SPEC: the last value of a study range (v1,v2,v3 or from:to:count).
last_value() {
	case $1 in
	*:*) echo "$1" | cut -d: -f2 ;;
	*) echo "$1" | tr , '\n' | tail -n 1 ;;
	esac
}

# scene FILE INC DECLS OBJECT: a unit scene of the preset, its declarations first.
scene() {
	cat > "$1" <<EOF
#version 3.7;
global_settings { assumed_gamma 1.0 }
$3
#include "$2"
camera { location <0, 0.9, -4.5> look_at <0, 0.6, 0> angle 50 }
light_source { <-60, 80, -30> color rgb 1.8 parallel point_at <0, 0, 0> }
light_source { <0, 50, -50> color rgb 0.3 shadowless }
background { color rgb <0.08, 0.1, 0.16> }
plane { y, -1 pigment { checker rgb 0.3, rgb 0.5 } finish { diffuse 0.8 ambient 0 } }
$4
EOF
}

# distinct A B: true when the images differ by more than 60 dB of PSNR.
distinct() {
	d_p=$("$NIMBUS" compare "$1" "$2" 2>/dev/null | sed -n 's/^PSNR \([^ ]*\) dB.*/\1/p' | head -n 1)
	[ -n "$d_p" ] && ! psnr_at_least "$d_p" 60
}

# one_colour PNG: true when every pixel of an 8-bit RGB(A) PNG is the same.
one_colour() {
	[ -n "$PYTHON" ] || return 1
	"$PYTHON" - "$1" <<'EOF'
import struct, sys, zlib
data = open(sys.argv[1], 'rb').read()
pos, idat, w, h, ch = 8, b'', 0, 0, 3
while pos < len(data):
    n, kind = struct.unpack('>I4s', data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b'IHDR':
        w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
        ch = {2: 3, 6: 4, 0: 1, 4: 2}[ctype]
    elif kind == b'IDAT':
        idat += body
    pos += 12 + n
raw, stride, prev, rows = zlib.decompress(idat), w * ch, bytearray(w * ch), set()
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - ch] if i >= ch else 0
        b, c = prev[i], prev[i - ch] if i >= ch else 0
        p = a + b - c
        pred = [0, a, b, (a + b) // 2,
                a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else
                b if abs(p - b) <= abs(p - c) else c][f]
        line[i] = (line[i] + pred) & 255
    rows.update(bytes(line[i:i + ch]) for i in range(0, stride, ch))
    prev = line
sys.exit(0 if len(rows) == 1 else 1)
EOF
}

for entry in $presets; do
	inc=${entry%%:*}.inc
	name=${entry#*:}
	file=$textures/$inc
	# 1: the study line and the interface.
	study=$(sed -n "s|^// study: $name  *||p" "$file" | head -n 1)
	decls=
	missing=
	for spec in $study; do
		param=${spec%%=*}
		grep -q "#declare $param = " "$file" || missing="$missing $param"
		decls="$decls#declare $param = $(last_value "${spec#*=}");
"
	done
	for m in "${name}_Density" "${name}_Media" "$name"; do
		grep -q "^#macro $m()" "$file" || missing="$missing $m()"
	done
	if [ -z "$study" ] || [ "$(echo $study | wc -w)" -ne 2 ]; then
		not_ok "$name: $inc has no study line with two parameters"
	elif [ -n "$missing" ]; then
		not_ok "$name: $inc does not define$missing"
	else
		ok "$name: study parameters $(echo $study | tr '\n' ' ')declared, macros defined"
	fi

	# 2: nimbus renders it, with the study parameters changed.
	scene "$name.pov" "$inc" "$decls" "object { $name() }"
	scene "$name.default.pov" "$inc" "" "object { $name() }"
	scene "$name.empty.pov" "$inc" "" ""
	run render "$name.pov" -o "$name.png" -W 160 -H 120 -L "$textures" --quiet
	size=$(ihdr "$name.png" 2>/dev/null | cut -d' ' -f1-8)
	if [ "$rc" -ne 0 ] || ! [ -s "$name.png" ]; then
		not_ok "$name: nimbus failed (exit $rc)"
	elif [ "$size" != "0 0 0 160 0 0 0 120" ]; then
		not_ok "$name: the image is not 160x120 (IHDR $size)"
	elif one_colour "$name.png"; then
		not_ok "$name: the image is one colour"
	elif ! "$NIMBUS" render "$name.empty.pov" -o "$name.empty.png" -W 160 -H 120 --quiet -L "$textures" ||
		! distinct "$name.png" "$name.empty.png"; then
		not_ok "$name: the preset does not show (same image as without it)"
	elif ! "$NIMBUS" render "$name.default.pov" -o "$name.default.png" -W 160 -H 120 --quiet -L "$textures" ||
		! distinct "$name.png" "$name.default.png"; then
		not_ok "$name: the study parameters change nothing"
	else
		ok "$name: nimbus renders it with$(echo $decls | sed 's/#declare//g; s/;//g')"
	fi

	# 3: POV-Ray agrees.
	if [ -z "$POVRAY" ] || ! [ -x "$POVRAY" ]; then
		skip "$name: POV-Ray agrees" "povray is not installed"
		continue
	fi
	if ! run_timeout "$POVRAY" -D "+I$name.pov" "+O$name.povray.png" "+L$textures" +W160 +H120 \
		+FN8 +WT2 >/dev/null 2>"$name.povray.log" || ! [ -s "$name.povray.png" ]; then
		not_ok "$name: povray failed"
		comment_file "$name.povray.log"
		continue
	fi
	psnr=$("$NIMBUS" compare "$name.povray.png" "$name.png" 2>/dev/null |
		sed -n 's/^PSNR \([^ ]*\) dB.*/\1/p' | head -n 1)
	if [ -n "$psnr" ] && psnr_at_least "$psnr" 40; then
		ok "$name: POV-Ray agrees, PSNR $psnr dB >= 40"
	else
		not_ok "$name: POV-Ray differs, PSNR ${psnr:-?} dB < 40"
	fi
done
exit 0
