#!/bin/sh
# test_blender_vdb.sh: a real Blender smoke and fire cache (TAP). tests/data/volume/
# blender_smoke.vdb is frame 24 of a Mantaflow gas simulation baked by Debian's Blender
# 3.4.1 (bake_blender_smoke.py; README): Blosc-compressed half floats, float grids
# color_b/g/r, density, flame, shadow, temperature and a staggered vec3 velocity, 21 x 21
# x 32 voxels of 3/32 with no offset, Blender's z up. blender_smoke.pov renders it at
# 160x120 (MODE 0 smoke, 1 coloured smoke and fire, 2 empty, 3 through nimbus convert's
# df3, 4 without `grid`). Checks: the grids nimbus lists, where the smoke shows (pixels
# differing from the empty render by more than 8/255: most of the plume's column, none
# outside the domain), the flame's colour, the default grid, and `nimbus convert`.
: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${top_builddir:=$(pwd)}"
: "${NIMBUS:=$top_builddir/nimbus}"
out=$top_builddir/tests/out/blender
mkdir -p "$out" || exit 1
echo "1..9"
cp "$top_srcdir/tests/data/volume/blender_smoke.pov" "$top_srcdir/tests/data/volume/blender_smoke.vdb" "$out/" || exit 1
n=0
check() { # OK MESSAGE
	n=$((n + 1))
	if [ "$1" = 1 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fi
}
render() { # OUTPUT MODE [options]
	o=$1 m=$2
	shift 2
	(cd "$out" && "$NIMBUS" render blender_smoke.pov -o "$o" -W 160 -H 120 -q --declare MODE="$m" "$@") > "$out/$o.log" 2>&1
}
# probe A B X0 Y0 X1 Y1: over the pixels [X0, X1) x [Y0, Y1), the share differing from B
# by more than 8/255 in some channel, and A's mean R, G, B (0..1). 8-bit RGB or RGBA PNG,
# decoded with the standard library alone.
probe() {
	/usr/bin/python3 - "$out/$1" "$out/$2" "$3" "$4" "$5" "$6" <<'PY'
import struct, sys, zlib
def png(path):
    data = open(path, "rb").read()
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        size, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + size]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6), "8-bit RGB(A) only"
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + size
    raw, rows, prev, at = zlib.decompress(idat), [], bytearray(w * bpp), 0
    for _ in range(h):
        f, line = raw[at], bytearray(raw[at + 1:at + 1 + w * bpp])
        at += 1 + w * bpp
        for i in range(len(line)):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(w)])
        prev = line
    return rows
A, B = png(sys.argv[1]), png(sys.argv[2])
x0, y0, x1, y1 = map(int, sys.argv[3:7])
px = [(A[y][x], B[y][x]) for y in range(y0, y1) for x in range(x0, x1)]
diff = sum(1 for a, b in px if max(abs(p - q) for p, q in zip(a, b)) > 8) / len(px)
mean = [sum(a[c] for a, _ in px) / len(px) / 255 for c in range(3)]
print("%.3f %.3f %.3f %.3f" % (diff, mean[0], mean[1], mean[2]))
PY
}
awk_ok() { awk "BEGIN { print ($1) ? 1 : 0 }"; }

# 1: the grids, as nimbus lists them when a name is wrong
sed 's/grid "density" } }$/grid "heat" } }/' "$out/blender_smoke.pov" > "$out/heat.pov"
(cd "$out" && "$NIMBUS" render heat.pov -o x.png -q) > "$out/heat.log" 2>&1
check "$(grep -q "no grid 'heat' (its grids: 'color_b', 'color_g', 'color_r', 'density', 'flame', 'shadow', 'temperature', 'velocity')" "$out/heat.log" && echo 1)" \
	"the grids Blender wrote, listed ($(head -1 "$out/heat.log"))"

render smoke.png 0
render colour.png 1
render empty.png 2
render default.png 4
check "$(test -s "$out/smoke.png" && test -s "$out/colour.png" && test -s "$out/empty.png" && echo 1)" \
	"the smoke renders from one density_file line, and the fire from five"
# The plume's column (the source at x = z = 0, 0.4 high; the smoke's cap near y = 2.3)
# and the image's sides, beyond the domain's x = +-0.94 even at its front face.
set -- $(probe smoke.png empty.png 72 40 88 100)
check "$(awk_ok "$1 >= 0.9")" "the smoke covers the plume's column: $1 of its pixels differ from the empty render (>= 0.9)"
set -- $(probe smoke.png empty.png 0 0 8 120)
l=$1
set -- $(probe smoke.png empty.png 152 0 160 120)
check "$(awk_ok "$l == 0 && $1 == 0")" "nothing outside the domain: $l left, $1 right (0)"
set -- $(probe colour.png empty.png 74 88 86 100)
check "$(awk_ok "$2 > 0.8 && $2 > 1.3 * $4")" "the flame low in the column glows orange: mean R $2 G $3 B $4 (R > 0.8, > 1.3 B)"
set -- $(probe colour.png smoke.png 60 20 100 40)
check "$(awk_ok "$2 > $4 && $1 > 0.5")" "the cap is coloured by color_r/g/b: mean R $2 > B $4, $1 differ from grey smoke"
check "$(cmp -s "$out/smoke.png" "$out/default.png" && echo 1)" "without grid the default is 'density' (the same bytes)"

# nimbus convert: the default grid is density, and its df3 renders what the vdb renders
(cd "$out" && "$NIMBUS" convert blender_smoke.vdb smoke.df3) > "$out/convert.log" 2>&1
check "$(grep -q 'grid "density", float) -> smoke.df3 (df3): 21 x 21 x 28 voxels, 16-bit, range 0:1.01464844' "$out/convert.log" && echo 1)" \
	"nimbus convert ($(head -1 "$out/convert.log"))"
render df3.png 3 --declare DF3_FILE='"smoke.df3"' --declare DF3_INC='"smoke.inc"'
p=$("$NIMBUS" compare "$out/smoke.png" "$out/df3.png" 2>&1 | awk '$1 == "PSNR" { print ($2 == "inf" ? 1000 : $2) }')
check "$(awk_ok "${p:-0} >= 60")" "the converted df3 renders the same smoke: PSNR $p dB (>= 60)"
