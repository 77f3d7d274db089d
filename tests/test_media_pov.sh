#!/bin/sh
# test_media_pov.sh: POV-Ray 3.7's own media scenes, unmodified, against nimbus (TAP).
#
# Renders every scene of $NB_MEDIA_POV_DIR (default /usr/share/povray-3.7/scenes/interior/
# media: galaxy, hollow1-3, media1-5, micro) with POV-Ray and with nimbus at 160x120, prints
# each PSNR of the two 8-bit PNGs and requires NB_POV_MIN_PSNR (default 40 dB). Scenes read
# their data files (spiral.df3, test.png) from POV-Ray's include folder, where both
# renderers look by default.
#
# POV-Ray's images are cached in $top_builddir/tests/out/media_pov/cache, keyed by a
# checksum of the scene file, the files it names that exist in its folder or in POV-Ray's
# include folder, the render switches and the first line of `povray --version`; a rerun of
# make check (or the sanitizer run) only renders nimbus. POV-Ray renders with one thread
# (+WT1), so the references do not depend on its thread scheduling. The test prints how long
# it took. Every test is skipped when POV-Ray or the scene folder is missing.
#
# Environment (set by `make check`): top_srcdir, top_builddir, POVRAY, NIMBUS; and
# NB_POV_MIN_PSNR, NB_POV_TIMEOUT (seconds per render, default 600), NB_MEDIA_POV_DIR,
# NB_MEDIA_POV_SCENES (names without .pov, to run only those).

here=$(cd "$(dirname "$0")" && pwd)
. "$here/pov_lib.sh"
: "${top_srcdir:=$(dirname "$here")}"
: "${top_builddir:=$(pwd)}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
: "${NIMBUS:=$top_builddir/nimbus}"
: "${NB_POV_MIN_PSNR:=40}"
: "${NB_POV_TIMEOUT:=600}"
: "${NB_MEDIA_POV_DIR:=/usr/share/povray-3.7/scenes/interior/media}"
W=160
H=120
top_builddir=$(cd "$top_builddir" && pwd)
pov_include=/usr/share/povray-3.7/include
start=$(date +%s)

if [ -n "$NB_MEDIA_POV_SCENES" ]; then
	scenes=
	for n in $NB_MEDIA_POV_SCENES; do
		scenes="$scenes $NB_MEDIA_POV_DIR/$n.pov"
	done
else
	scenes=$(ls "$NB_MEDIA_POV_DIR"/*.pov 2>/dev/null)
fi
if [ -z "$scenes" ]; then
	echo "1..0 # SKIP no POV-Ray media scenes in $NB_MEDIA_POV_DIR"
	exit 0
fi
n=$(echo $scenes | wc -w)
echo "1..$n"

if [ -z "$POVRAY" ] || ! [ -x "$POVRAY" ]; then
	i=0
	for s in $scenes; do
		i=$((i + 1))
		echo "ok $i - $(basename "$s" .pov) # SKIP povray is not installed"
	done
	exit 0
fi

out=$top_builddir/tests/out/media_pov
cache=$out/cache
mkdir -p "$cache" || { echo "Bail out! cannot create $cache"; exit 1; }
pov_version=$("$POVRAY" --version 2>&1 | grep -m 1 '^POV-Ray')
pov_args="+W$W +H$H +FN8 +WT1 -GA"

# cache_key SCENE: see the top. The files a scene names are the "..." strings of the scene
# that exist beside it or in POV-Ray's include folder (includes, df3 files, images).
cache_key() {
	k_tmp=$out/key.$$
	{
		echo "scene $(checksum "$1")"
		echo "args $pov_args"
		echo "version $pov_version"
		for k_name in $(sed -n 's/[^"]*"\([^"]*\)"/\1\n/gp' "$1" | sed '/^$/d' | sort -u); do
			for k_dir in "$(dirname "$1")" "$pov_include"; do
				if [ -f "$k_dir/$k_name" ]; then
					echo "dep $k_name $(checksum "$k_dir/$k_name")"
					break
				fi
			done
		done
	} > "$k_tmp"
	checksum "$k_tmp"
	rm -f "$k_tmp"
}

i=0
for s in $scenes; do
	i=$((i + 1))
	name=$(basename "$s" .pov)
	pov_png=$name.povray.png
	nb_png=$name.nimbus.png
	rm -f "$out/$pov_png" "$out/$nb_png"
	key=$(cache_key "$s")
	t0=$(date +%s)
	from=
	if [ -s "$cache/$key.png" ] && cp "$cache/$key.png" "$out/$pov_png"; then
		from=", POV-Ray's image cached"
	# POV-Ray may only write into its permitted folders; "." always is, so run it there.
	elif ! (cd "$out" && run_timeout "$POVRAY" -D "+I$s" "+O$pov_png" $pov_args \
		>/dev/null 2>"$name.povray.log") || ! [ -s "$out/$pov_png" ]; then
		echo "not ok $i - $name: povray failed"
		comment_file "$out/$name.povray.log"
		continue
	else
		# Copy then rename, so a run that stops half-way leaves no truncated image.
		cp "$out/$pov_png" "$cache/$key.png.$$" && mv "$cache/$key.png.$$" "$cache/$key.png"
		from=", POV-Ray $(($(date +%s) - t0)) s"
	fi
	t1=$(date +%s)
	if ! run_timeout "$NIMBUS" render "$s" -o "$out/$nb_png" -W $W -H $H --quiet \
		>/dev/null 2>"$out/$name.nimbus.log" || ! [ -s "$out/$nb_png" ]; then
		echo "not ok $i - $name: nimbus render failed"
		comment_file "$out/$name.nimbus.log"
		continue
	fi
	took=$(($(date +%s) - t1))
	line=$("$NIMBUS" compare "$out/$pov_png" "$out/$nb_png" 2>"$out/$name.compare.log")
	psnr=$(echo "$line" | sed -n 's/^PSNR \([^ ]*\) dB.*/\1/p' | head -n 1)
	if [ -z "$psnr" ]; then
		echo "not ok $i - $name: nimbus compare printed no PSNR"
		comment_file "$out/$name.compare.log"
		continue
	fi
	echo "# $name: PSNR $psnr dB (nimbus $took s$from)"
	if psnr_at_least "$psnr" "$NB_POV_MIN_PSNR"; then
		echo "ok $i - $name: PSNR $psnr dB >= $NB_POV_MIN_PSNR"
	else
		echo "not ok $i - $name: PSNR $psnr dB < $NB_POV_MIN_PSNR"
		echo "#   images: $out/$pov_png $out/$nb_png"
	fi
done
echo "# the $n scenes took $(($(date +%s) - start)) s"
exit 0
