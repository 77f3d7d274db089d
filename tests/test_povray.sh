#!/bin/sh
# test_povray.sh: renders every comparison scene with POV-Ray 3.7 and with nimbus at 160x120
# and checks that the two 8-bit PNGs agree to a PSNR of at least 40 dB (TAP output).
#
# A scene may carry, anywhere in it, the comment lines
#   // povray-options: +A0.1 +AM2 -J      switches given to both renderers (after +W/+H)
#   // psnr-min: 30 (reason)              its own threshold instead of NB_POV_MIN_PSNR
#   // povray-compare: no (reason)        no comparison: the test is skipped with the reason
#                                         (scenes whose data POV-Ray cannot read, such as
#                                         OpenVDB or NIfTI volumes, render stand-ins there)
#
# Scenes: tests/pov/*.pov and scenes/*.pov. Images and the table of measured values go to
# $top_builddir/tests/out/povray/ and $top_builddir/tests/out/psnr.md, and are kept so a
# failure can be looked at. Every test is skipped when POV-Ray is not installed.
#
# Include folders: POV-Ray looks for #include and data files (df3, images) in its current
# folder and its library paths only, not in the scene's folder, so it gets +L for the
# scene's folder and for textures/ (the media presets); nimbus gets -L textures/ (it
# searches the scene's folder itself).
#
# POV-Ray's images are cached, so reruns and the suite's second (sanitizer) run do not
# render them again: the key is a checksum of the scene file, the options, the image size,
# the first line of `povray --version`, and every file the scene names in a string
# ("...") that exists in the scene's folder or textures/ (includes, df3 files, image maps;
# followed into those files too). A changed scene or include therefore renders again.
# Cache folder: $NB_POV_CACHE, default ${XDG_CACHE_HOME:-$HOME/.cache}/nimbus/povray;
# NB_POV_CACHE=off disables it.
#
# Environment (set by `make check`; defaults allow running it by hand from a build folder):
#   top_srcdir, top_builddir, POVRAY (path to povray), NIMBUS (path to the nimbus binary),
#   NB_POV_MIN_PSNR (threshold, default 40), NB_POV_SCENES (space-separated list of scene
#   files to use instead of all of them), NB_POV_TIMEOUT (seconds per render, default 600),
#   NB_POV_CACHE (see above).

here=$(cd "$(dirname "$0")" && pwd)
. "$here/pov_lib.sh"
: "${top_srcdir:=$(dirname "$here")}"
: "${top_builddir:=$(pwd)}"
: "${POVRAY:=$(command -v povray 2>/dev/null)}"
: "${NIMBUS:=$top_builddir/nimbus}"
: "${NB_POV_MIN_PSNR:=40}"
: "${NB_POV_TIMEOUT:=600}"
W=160
H=120
top_srcdir=$(cd "$top_srcdir" && pwd)
top_builddir=$(cd "$top_builddir" && pwd)
textures=$top_srcdir/textures
: "${NB_POV_CACHE:=${XDG_CACHE_HOME:-$HOME/.cache}/nimbus/povray}"

if [ -n "$NB_POV_SCENES" ]; then
	# POV-Ray runs in the output folder, so every scene path must be absolute.
	scenes=
	for s in $NB_POV_SCENES; do
		scenes="$scenes $(cd "$(dirname "$s")" && pwd)/$(basename "$s")"
	done
else
	scenes=$(ls "$top_srcdir"/tests/pov/*.pov "$top_srcdir"/scenes/*.pov 2>/dev/null)
fi
n=$(echo $scenes | wc -w)
echo "1..$n"

# A scene's label: tests/pov/x.pov is "x", scenes/x.pov is "scenes/x".
label() {
	case $1 in
	*/scenes/*) echo "scenes/$(basename "$1" .pov)" ;;
	*) basename "$1" .pov ;;
	esac
}

# deps FILE DIR: prints, one per line, the files FILE names in double-quoted strings that
# exist in DIR or textures/, and those that .inc/.pov/.mcr files among them name in turn
# (each once; at most 50 files in all).
deps() {
	d_seen=" "
	d_todo=$1
	d_n=0
	while [ -n "$d_todo" ] && [ $d_n -lt 50 ]; do
		d_next=
		for d_f in $d_todo; do
			for d_name in $(sed -n 's/[^"]*"\([^"]*\)"[^"]*/\1 /gp' "$d_f" | tr -s ' ' '\n' |
				grep -v '^$' | sort -u); do
				for d_dir in "$2" "$textures"; do
					d_p=$d_dir/$d_name
					[ -f "$d_p" ] || continue
					case $d_seen in *" $d_p "*) continue ;; esac
					d_seen="$d_seen$d_p "
					d_n=$((d_n + 1))
					echo "$d_p"
					# Only scene-language files can name more files.
					case $d_name in *.inc | *.pov | *.mcr) d_next="$d_next $d_p" ;; esac
					break
				done
			done
		done
		d_todo=$d_next
	done
}

# cache_key SCENE ARGS: the cache key of POV-Ray's render of SCENE with ARGS (see the top).
cache_key() {
	k_tmp=$out/cache_key.tmp
	{
		echo "scene $(checksum "$1")"
		echo "args $2"
		echo "version $pov_version"
		for k_f in $(deps "$1" "$(dirname "$1")"); do
			echo "dep $(basename "$k_f") $(checksum "$k_f")"
		done
	} > "$k_tmp"
	checksum "$k_tmp"
	rm -f "$k_tmp"
}

if [ -z "$POVRAY" ] || ! [ -x "$POVRAY" ]; then
	i=0
	for s in $scenes; do
		i=$((i + 1))
		echo "ok $i - $(label "$s") # SKIP povray is not installed"
	done
	exit 0
fi

out=$top_builddir/tests/out/povray
mkdir -p "$out" || { echo "Bail out! cannot create $out"; exit 1; }
table=$top_builddir/tests/out/psnr.md
tmp_table=$out/psnr.md.tmp
pov_version=$("$POVRAY" --version 2>&1 | grep -m 1 '^POV-Ray')
cache=
if [ "$NB_POV_CACHE" != off ] && mkdir -p "$NB_POV_CACHE" 2>/dev/null; then
	cache=$NB_POV_CACHE
fi
{
	echo "| scene | PSNR (dB) | result |"
	echo "|---|---:|---|"
} > "$tmp_table"

i=0
failed=0
for s in $scenes; do
	i=$((i + 1))
	name=$(label "$s")
	base=$(echo "$name" | tr / _)
	pov_png=$base.povray.png
	nb_png=$base.nimbus.png
	rm -f "$out/$pov_png" "$out/$nb_png"
	# The first "povray-compare: no" line's text after "no" is the reason.
	no_compare=$(grep -E '^[[:space:]]*//[[:space:]]*povray-compare:[[:space:]]*no([[:space:]]|$)' "$s" |
		head -n 1)
	if [ -n "$no_compare" ]; then
		why=$(echo "$no_compare" | sed 's|^[[:space:]]*//[[:space:]]*povray-compare:[[:space:]]*no[[:space:]]*||')
		echo "ok $i - $name # SKIP not compared with POV-Ray ${why:-(no reason given)}"
		echo "| $name | - | skipped: ${why:-not compared} |" >> "$tmp_table"
		continue
	fi
	opts=$(sed -n 's|^[[:space:]]*//[[:space:]]*povray-options:[[:space:]]*||p' "$s" | tr '\n' ' ')
	min=$(sed -n 's|^[[:space:]]*//[[:space:]]*psnr-min:[[:space:]]*\([0-9.]*\).*|\1|p' "$s" | head -n 1)
	: "${min:=$NB_POV_MIN_PSNR}"

	sdir=$(dirname "$s")
	pov_args="+W$W +H$H +FN8 +WT2 $opts"
	key=
	[ -n "$cache" ] && key=$(cache_key "$s" "$pov_args")
	cached=
	if [ -n "$key" ] && [ -s "$cache/$key.png" ] && cp "$cache/$key.png" "$out/$pov_png"; then
		cached=" (POV-Ray image from the cache)"
	# POV-Ray may only write into its permitted folders; "." always is, so run it there.
	elif ! (cd "$out" && run_timeout "$POVRAY" -D "+I$s" "+O$pov_png" "+L$sdir" "+L$textures" \
		$pov_args >/dev/null 2>"$base.povray.log") || ! [ -s "$out/$pov_png" ]; then
		echo "not ok $i - $name: povray failed"
		comment_file "$out/$base.povray.log"
		echo "| $name | - | povray failed |" >> "$tmp_table"
		failed=$((failed + 1))
		continue
	elif [ -n "$key" ]; then
		# Copy then rename, so a run that stops half-way leaves no truncated image.
		cp "$out/$pov_png" "$cache/$key.png.$$" && mv "$cache/$key.png.$$" "$cache/$key.png"
	fi
	if ! run_timeout "$NIMBUS" render "$s" -o "$out/$nb_png" -W $W -H $H -L "$textures" --quiet $opts \
		>/dev/null 2>"$out/$base.nimbus.log" || ! [ -s "$out/$nb_png" ]; then
		echo "not ok $i - $name: nimbus render failed"
		comment_file "$out/$base.nimbus.log"
		echo "| $name | - | nimbus failed |" >> "$tmp_table"
		failed=$((failed + 1))
		continue
	fi
	line=$("$NIMBUS" compare "$out/$pov_png" "$out/$nb_png" 2>"$out/$base.compare.log")
	psnr=$(echo "$line" | sed -n 's/^PSNR \([^ ]*\) dB.*/\1/p' | head -n 1)
	if [ -z "$psnr" ]; then
		echo "not ok $i - $name: nimbus compare printed no PSNR"
		echo "$line" | sed 's/^/#   /'
		comment_file "$out/$base.compare.log"
		echo "| $name | - | compare failed |" >> "$tmp_table"
		failed=$((failed + 1))
		continue
	fi
	echo "# $name: PSNR $psnr dB${opts:+ (options: $opts)}$cached"
	if psnr_at_least "$psnr" "$min"; then
		echo "ok $i - $name: PSNR $psnr dB >= $min"
		echo "| $name | $psnr | pass (>= $min) |" >> "$tmp_table"
	else
		echo "not ok $i - $name: PSNR $psnr dB < $min"
		echo "#   images: $out/$pov_png $out/$nb_png"
		echo "| $name | $psnr | FAIL |" >> "$tmp_table"
		failed=$((failed + 1))
	fi
done

{
	echo "POV-Ray 3.7 versus nimbus, ${W}x${H}, 8-bit PNG, no antialiasing unless the scene's"
	echo "povray-options say otherwise; pass at PSNR >= $NB_POV_MIN_PSNR dB or the scene's"
	echo "psnr-min. Written by tests/test_povray.sh."
	echo
	cat "$tmp_table"
} > "$table"
rm -f "$tmp_table"
exit 0
