#!/bin/sh
# test_volume_files.sh: every kind of volume file nimbus reads, in a scene (TAP). From the
# blob of tests/mkvdb (blob.df3, 32^3 8-bit), tests/data/volume/make_files.py writes the same
# values as a raw uint8 file, a big-endian uint16 raw file, a NIfTI float32 file placed by
# its affine, a NIfTI int16 file scaled to 1000 v - 500 (scl_slope, scl_inter) and an
# OpenVDB vec3 grid (v, v/2, 0). tests/data/volume/files.pov renders each; each image must
# agree with the df3 reference to PSNR >= 50 dB (they are identical: the same values at
# the same places with the same trilinear blend): the raw layout and byte order, the NIfTI
# affine and scaling, values outside 0..1 reaching the colour map unwrapped, a vec3 grid as
# the block's colour. Then bad input: a raw size that does not match the file, an unknown
# raw type, a NIfTI volume index out of range, each a located error.
: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${top_builddir:=$(pwd)}"
: "${NIMBUS:=$top_builddir/nimbus}"
out=$top_builddir/tests/out/volume_files
mkdir -p "$out" || exit 1
echo "1..8"
if ! "$top_builddir/tests/mkvdb" "$out" || ! /usr/bin/python3 "$top_srcdir/tests/data/volume/make_files.py" "$out"; then
	echo "Bail out! cannot write the volume files (tests/mkvdb, make_files.py)"
	exit 1
fi
cp "$top_srcdir/tests/data/volume/files.pov" "$out/files.pov"
render() { # KIND
	"$NIMBUS" render "$out/files.pov" -o "$out/f$1.png" -W 160 -H 120 -q --declare KIND=$1 > "$out/f$1.log" 2>&1
}
psnr() { # A B: the PSNR in dB (1000 for identical images)
	"$NIMBUS" compare "$out/$1" "$out/$2" 2>&1 | awk '$1 == "PSNR" { print ($2 == "inf" ? 1000 : $2) }'
}
n=0
check() { # OK MESSAGE
	n=$((n + 1))
	if [ "$1" = 1 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fi
}
for k in 0 1 2 3 4 5 6; do render $k; done
same() { # KIND REF WHAT
	p=$(psnr "f$2.png" "f$1.png")
	check "$(awk -v p="$p" 'BEGIN { print (p >= 50) }')" "$3: PSNR $p dB against the df3 (>= 50)"
}
same 1 0 "raw uint8, placed as df3"
same 2 0 "raw uint16 big-endian"
same 3 0 "NIfTI float32 placed by its affine"
same 4 0 "NIfTI int16 with scl_slope and scl_inter, values -500..500 through a colour map"
same 5 6 "OpenVDB vec3 grid as the block's colour"
bad() { # SED-EXPRESSION MESSAGE-PATTERN WHAT
	sed "$1" "$out/files.pov" > "$out/bad.pov"
	"$NIMBUS" render "$out/bad.pov" -o "$out/bad.png" -W 16 -H 12 -q --declare KIND=1 > "$out/bad.log" 2>&1
	rc=$?
	check "$( [ $rc -ne 0 ] && grep -q "$2" "$out/bad.log" && [ ! -e "$out/bad.png" ] && echo 1)" "$3 ($(head -1 "$out/bad.log"))"
}
bad 's/<32, 32, 32> type uint8/<31, 32, 32> type uint8/' 'bad.pov:13:[0-9]*: error: .*blob.raw.*31744.*32768' \
	"a raw size that does not match the file's length"
bad 's/type uint8 interpolate/type uint12 interpolate/' 'bad.pov:13:[0-9]*: error: Expected .uint8, uint16, int16 or float32' \
	"an unknown raw type"
sed 's/#case (1) density_file raw .*#break/#case (1) density_file nifti "blob.nii" volume 3 #break/' "$out/files.pov" > "$out/vol.pov"
"$NIMBUS" render "$out/vol.pov" -o "$out/vol.png" -W 16 -H 12 -q --declare KIND=1 > "$out/vol.log" 2>&1
check "$( [ $? -ne 0 ] && grep -q 'vol.pov:13:[0-9]*: error: .*blob.nii.*volume' "$out/vol.log" && echo 1)" \
	"a NIfTI volume index out of range ($(head -1 "$out/vol.log"))"
