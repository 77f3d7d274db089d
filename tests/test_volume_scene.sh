#!/bin/sh
# test_volume_scene.sh: an OpenVDB medium in a scene (TAP). tests/mkvdb writes one blob as
# blob.vdb (placed on [-1, 1)^3 by the file's transform) and as blob.df3 (the same 8-bit
# voxels); tests/data/volume/blob.pov renders it through `density_file df3 ... scale 2
# translate -1` and through `density_file vdb` (plain, and inside a density tree). The
# images must agree to PSNR >= 50 dB (they are identical: both read the same values at the
# same places with the same trilinear blend), one voxel's move must show (PSNR < 40 dB),
# one thread and two must give the same bytes, and errors are located at the file name.
: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${top_builddir:=$(pwd)}"
: "${NIMBUS:=$top_builddir/nimbus}"
out=$top_builddir/tests/out/volume
mkdir -p "$out" || exit 1
echo "1..7"
if ! "$top_builddir/tests/mkvdb" "$out"; then
	echo "Bail out! tests/mkvdb failed"
	exit 1
fi
cp "$top_srcdir/tests/data/volume/blob.pov" "$out/blob.pov"
render() { # OUTPUT [options]
	o=$1
	shift
	"$NIMBUS" render "$out/blob.pov" -o "$out/$o" -W 160 -H 120 "$@" > "$out/$o.log" 2>&1
}
psnr() { # A B: the PSNR in dB (1000 for identical images)
	"$NIMBUS" compare "$out/$1" "$out/$2" 2>&1 | awk '$1 == "PSNR" { print ($2 == "inf" ? 1000 : $2) }'
}
n=0
check() { # OK MESSAGE
	n=$((n + 1))
	if [ "$1" = 1 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fi
}
render df3.png
render vdb.png --declare VDB=1
render tree.png --declare VDB=2
render moved.png --declare VDB=3
render vdb1.png --declare VDB=1 --threads 1
p=$(psnr df3.png vdb.png)
check "$(awk -v p="$p" 'BEGIN { print (p >= 50) }')" "vdb against df3 with the matching transform: PSNR $p dB (>= 50)"
p=$(psnr vdb.png tree.png)
check "$(awk -v p="$p" 'BEGIN { print (p >= 50) }')" "vdb inside a density tree: PSNR $p dB (>= 50)"
p=$(psnr df3.png moved.png)
check "$(awk -v p="$p" 'BEGIN { print (p > 0 && p < 40) }')" "moved by one voxel it differs: PSNR $p dB (< 40)"
check "$(cmp -s "$out/vdb.png" "$out/vdb1.png" && echo 1)" "one thread and two give the same bytes"
sed 's/"blob.vdb"/"nope.vdb"/' "$out/blob.pov" > "$out/missing.pov"
"$NIMBUS" render "$out/missing.pov" --declare VDB=1 -o "$out/x.png" > "$out/missing.log" 2>&1
check "$(grep -q 'missing.pov:11:22: error: Cannot read volume file' "$out/missing.log" && echo 1)" \
	"a missing file is located at its name ($(head -1 "$out/missing.log"))"
sed 's/"blob.vdb" interpolate 1$/"blob.vdb" grid "heat" interpolate 1/' "$out/blob.pov" > "$out/grid.pov"
"$NIMBUS" render "$out/grid.pov" --declare VDB=1 -o "$out/x.png" > "$out/grid.log" 2>&1
check "$(grep -q "grid.pov:11:22: error: .*no grid 'heat' (its grids: 'density')" "$out/grid.log" && echo 1)" \
	"a missing grid lists the file's grids ($(head -1 "$out/grid.log"))"
sed 's/"blob.vdb" interpolate 1$/"blob.vdb" interpolate 1 filter gaussian 0/' "$out/blob.pov" > "$out/filter.pov"
"$NIMBUS" render "$out/filter.pov" --declare VDB=1 -o "$out/x.png" > "$out/filter.log" 2>&1
check "$(grep -q "filter.pov:11:22: error: gaussian filter sigma 0" "$out/filter.log" && echo 1)" \
	"a bad filter is refused at the name ($(head -1 "$out/filter.log"))"
