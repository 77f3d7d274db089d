#!/bin/sh
# test_volume_scenes.sh: the volume scenes against committed images (TAP). POV-Ray reads no
# OpenVDB or NIfTI files, so tests/test_povray.sh skips scenes/vdb_plume.pov,
# scenes/vdb_fire.pov and scenes/medical_head.pov; instead each is rendered here at 160x120
# (under 5 s each) and compared with its image in tests/data/volume/golden/ by
# `nimbus compare --fail-below-psnr 60`, so a change anywhere on the path of the VDB and
# NIfTI readers, the volume filters, interpolation, the Levoy transfers and gradient
# shading that changes these images fails here.
#
# The threshold: the scenes use no jitter and render the same PNG on 1 and 2 threads, so
# the same build gives PSNR inf; 60 dB leaves room for rounding on another compiler or libm
# (one 8-bit step on every pixel is 48.1 dB, on 6 % of them 60 dB) and still catches small
# changes, measured at 160x120: medical_head with its Gaussian filter at 0.9 voxel instead
# of 1 gives 49.5 dB, its bone isosurface at 420 HU instead of 400 52.9 dB; vdb_plume with
# nearest-voxel lookup instead of trilinear 48.0 dB, vdb_fire with tricubic 50.3 dB. (The
# 40 dB of the POV-Ray comparison would pass all four.)
#
# After an intended change, look at the new images in $top_builddir/tests/out/volume_scenes/
# and copy them over the committed ones: NB_GOLDEN_UPDATE=1 does it.
# Environment: top_srcdir, top_builddir (set by `make check`), NB_GOLDEN_UPDATE.
here=$(cd "$(dirname "$0")" && pwd)
: "${top_srcdir:=$(dirname "$here")}"
: "${top_builddir:=$(pwd)}"
nimbus=$top_builddir/nimbus
golden=$top_srcdir/tests/data/volume/golden
out=$top_builddir/tests/out/volume_scenes
mkdir -p "$out" || { echo "Bail out! cannot create $out"; exit 1; }
scenes="vdb_plume vdb_fire medical_head"
echo "1..3"
i=0
for s in $scenes; do
	i=$((i + 1))
	png=$out/$s.png
	rm -f "$png"
	if ! "$nimbus" render "$top_srcdir/scenes/$s.pov" -o "$png" -W 160 -H 120 \
		-L "$top_srcdir/textures" --quiet >/dev/null 2>"$out/$s.log" || ! [ -s "$png" ]; then
		echo "not ok $i - $s: render failed"
		sed 's/^/#   /' "$out/$s.log" | head -n 10
		continue
	fi
	if [ -n "$NB_GOLDEN_UPDATE" ]; then
		cp "$png" "$golden/$s.png"
		echo "ok $i - $s # SKIP golden image written: $golden/$s.png"
		continue
	fi
	line=$("$nimbus" compare "$golden/$s.png" "$png" --fail-below-psnr 60 2>"$out/$s.compare.log")
	rc=$?
	psnr=$(echo "$line" | sed -n 's/^PSNR \(.*\)$/\1/p' | head -n 1)
	if [ $rc -eq 0 ]; then
		echo "ok $i - $s: PSNR $psnr >= 60 dB against the golden image"
	else
		echo "not ok $i - $s: PSNR ${psnr:-?} against $golden/$s.png (exit $rc; want >= 60 dB)"
		echo "#   new image: $png"
		sed 's/^/#   /' "$out/$s.compare.log" | head -n 5
	fi
done
exit 0
