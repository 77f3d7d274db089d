#!/bin/sh
# test_scenes.sh: checks the data behind the media showcase scenes (TAP output).
#   1. scenes/ammonite.df3 has a df3 header whose sizes match its length (8-bit voxels);
#   2. scenes/mkdf3 writes exactly the committed scenes/ammonite.df3 (the data can be
#      remade from its generator);
#   3. every media scene in scenes/ says in its header what it shows and which media
#      features it uses ("Media features:"), and includes textures/nimbus_media.inc or one
#      of the preset libraries built on it (clouds.inc, fire.inc, smoke.inc).
# Environment: top_srcdir, top_builddir (set by `make check`).
here=$(cd "$(dirname "$0")" && pwd)
: "${top_srcdir:=$(dirname "$here")}"
: "${top_builddir:=$(pwd)}"
df3=$top_srcdir/scenes/ammonite.df3
gen=$top_builddir/scenes/mkdf3
echo "1..3"

# 1: header sizes (three big-endian 16-bit numbers) times one byte, plus 6.
if [ -f "$df3" ]; then
	set -- $(od -An -tu1 -N6 "$df3")
	nx=$(($1 * 256 + $2)) ny=$(($3 * 256 + $4)) nz=$(($5 * 256 + $6))
	len=$(wc -c < "$df3" | tr -d ' ')
	if [ "$len" -eq $((nx * ny * nz + 6)) ]; then
		echo "ok 1 - ammonite.df3: ${nx}x${ny}x${nz} 8-bit voxels, $len bytes"
	else
		echo "not ok 1 - ammonite.df3: header ${nx}x${ny}x${nz} but $len bytes"
	fi
else
	echo "not ok 1 - $df3 is missing"
fi

# 2: the generator's output is the committed file, byte for byte.
tmp=$top_builddir/tests/out/scenes
mkdir -p "$tmp"
if ! [ -x "$gen" ]; then
	echo "not ok 2 - $gen was not built"
elif ! "$gen" "$tmp/ammonite.df3"; then
	echo "not ok 2 - mkdf3 failed"
elif cmp -s "$tmp/ammonite.df3" "$df3"; then
	echo "ok 2 - mkdf3 writes the committed ammonite.df3"
else
	echo "not ok 2 - mkdf3's output differs from scenes/ammonite.df3 ($(cmp "$tmp/ammonite.df3" "$df3" | head -n 1))"
fi

# 3: header comments of the media scenes.
bad=
media="cumulus stratocumulus stratus cirrus cumulonimbus candle campfire torch fireball plume
	wisps steam fog_bank haze smoke ground_fog spotlight_beams df3_volume emitter_cloud
	vdb_plume vdb_fire medical_head"
for n in $media; do
	f=$top_srcdir/scenes/$n.pov
	if ! [ -f "$f" ] || ! head -n 15 "$f" | grep -q '^// Media features:' ||
		! grep -Eq '#include "(nimbus_media|clouds|fire|smoke).inc"' "$f"; then
		bad="$bad $n"
	fi
done
if [ -z "$bad" ]; then
	echo "ok 3 - the $(echo $media | wc -w) media scenes describe their features and use the presets"
else
	echo "not ok 3 - scenes without a 'Media features:' header or the presets:$bad"
fi
exit 0
