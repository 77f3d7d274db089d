#!/bin/sh
# test_animation.sh: the animation clock against POV-Ray 3.7, frame file names, +C
# (continue) and frames rendered several at once (src/cli/render.c, animate.c). TAP output.
#
# The clock part runs a scene that #debugs every animation value with full precision under
# many option sets, and compares what nimbus prints per frame, and the files it writes,
# with tests/data/anim/povray_clock.txt (POV-Ray 3.7.0.10's own output, kept so the test
# needs no POV-Ray) and, when POV-Ray is installed, with a live povray run.
#
# Environment: NIMBUS (the binary), POVRAY (default povray), top_srcdir.

: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${NIMBUS:=${top_builddir:-.}/nimbus}"
: "${POVRAY:=povray}"
expected="$top_srcdir/tests/data/anim/povray_clock.txt"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/test_animation.XXXXXX") || { echo "Bail out! no temporary folder"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

. "$top_srcdir/tests/cli_lib.sh"

# POV-Ray wraps #debug lines at 80 columns, so each line stays short.
cat >clk.pov <<'EOF2'
#version 3.7;
#debug concat("F ", str(frame_number,0,0), " c=", str(clock,0,10), " d=", str(clock_delta,0,10), "\n")
#debug concat("  if=", str(initial_frame,0,0), " ff=", str(final_frame,0,0), " on=", str(clock_on,0,0), "\n")
#debug concat("  ic=", str(initial_clock,0,10), " fc=", str(final_clock,0,10), "\n")
camera { location <0,0,-3> look_at 0 }
sphere { 0, 1 pigment { rgb 1 } }
EOF2
cat >anim.ini <<'EOF2'
Initial_Frame=2
Final_Frame=6
Initial_Clock=-1
Final_Clock=1
Cyclic_Animation=on
Subset_Start_Frame=3
Subset_End_Frame=5
EOF2
echo "Clock=0.25" >clock.ini

# Every animation option, alone and together: none, +K still clocks, frames, clocks,
# cyclic, subsets (numbers, fractions, past the final frame), one-frame animations,
# negative and fractional values, and INI keys.
cases='
-
+K0.7
+K-2.75
clock.ini
+KFI0 +KFF3
+KFI1 +KFF7
+KFF4 +KI-1.5 +KF2.25 +KC
+KFF4 +KI-1 +KF-3 +KC
+KFI1 +KFF9 +KC
+KFF12 +SF3 +EF5
+KFF10 +SF0.5 +EF0.7
+KFI5 +KFF15 +SF0.5 +EF0.6
+KFF5 +SF4 +EF2
+KFF3 +SF5
+KFF9 +SF8 +EF11
+KFF1
+KFI5 +KFF5
+KFI1 +KFF1 +KC
+KFI0 +KFF0
+KFI-2 +KFF2
+KI2 +KF3
+KC
+K0.5 +KFF3
+KI0.123456789 +KF0.987654321 +KFF3
+KFF3 +KI1000.1 +KF2000.3
anim.ini
'

# block RENDERER ARGS: "== ARGS", the #debug lines of every frame, "files: NAMES".
block() {
	b_bin=$1; b_args=$2
	[ "$b_args" = - ] && b_args=
	rm -rf run && mkdir run && cp clk.pov anim.ini clock.ini run/ || return 1
	# shellcheck disable=SC2086 # the options are words
	(cd run && "$b_bin" +Iclk.pov +W8 +H8 -D -GA +GDdbg.txt +Oo.png $b_args >/dev/null 2>&1)
	echo "== ${2}"
	cat run/dbg.txt 2>/dev/null
	echo "files: $(cd run && ls *.png 2>/dev/null | tr '\n' ' ')"
}

# stored ARGS: the block POV-Ray printed for ARGS, from the data file.
stored() {
	awk -v want="== $1" '$0 == want { on = 1; print; next } /^== / { on = 0 } on' "$expected"
}

have_povray=0
command -v "$POVRAY" >/dev/null 2>&1 && have_povray=1

echo "$cases" | while IFS= read -r args; do
	[ -n "$args" ] || continue
	block "$NIMBUS" "$args" >nimbus.txt
	stored "$args" >want.txt
	if [ -s want.txt ] && cmp -s want.txt nimbus.txt; then ok "'$args': the clock values and files POV-Ray 3.7 gives"
	else diff want.txt nimbus.txt | sed 's/^/# /' | head -n 12; not_ok "'$args': the clock values and files POV-Ray 3.7 gives"; fi
	if [ $have_povray = 1 ]; then
		block "$POVRAY" "$args" >povray.txt
		check "'$args': same as a live povray run" 'cmp -s povray.txt nimbus.txt'
	else
		skip "'$args': same as a live povray run" "povray is not installed"
	fi
done >cases.tap
cat cases.tap
n=$((n + $(grep -c '^ok\|^not ok' cases.tap)))
failed=$((failed + $(grep -c '^not ok' cases.tap)))

# ---- +C: continue an interrupted animation ----
cat >spin.pov <<'EOF2'
#version 3.7;
#debug concat("frame ", str(frame_number,0,0), " clock ", str(clock,0,4), "\n")
#if (frame_number = 3) #warning "frame three" #end
camera { location <0, 1, -4> look_at 0 }
light_source { <-3, 4, -5> color rgb 1 }
box { -0.8, 0.8 rotate <20, clock*360, 0> pigment { checker rgb <1,0.5,0.2> rgb 0.2 scale 0.4 } }
plane { y, -1 pigment { rgb 0.7 } }
EOF2
# Timings and thread counts differ between runs; the rest of the messages must not.
messages() { sed 's/in [0-9.]* s, [0-9.]* M rays\/s, [0-9]* threads*/T/; s/wrote [a-z]*\//wrote /' "$1"; }
mkdir ref par
run render spin.pov -o ref/s.png -W 32 -H 24 +KFF12 --threads 1
cp err ref.err
check "12 frames with --threads 1" '[ $rc -eq 0 ] && [ $(ls ref | wc -l) -eq 12 ]'
run render spin.pov -o par/s.png -W 32 -H 24 +KFF12 --threads 4
cp err par.err
check "--threads 4 on 32x24 frames: 4 frames at once (1 thread each)" '[ $rc -eq 0 ] && grep -q "1 thread; wrote par/s01.png" err'
check "frames at once: the same bytes as --threads 1" 'for f in ref/*; do cmp -s $f par/${f#ref/} || exit 1; done'
check "frames at once: the same messages in the same order (#debug, warning, summaries)" 'messages ref.err >a && messages par.err >b && cmp -s a b'

# A killed run: frames missing, one cut short, temporaries of a dead writer and of a live one.
mkdir c && cp ref/* c/
rm c/s05.png c/s09.png
head -c "$(( $(wc -c <c/s07.png) / 2 ))" ref/s07.png >c/s07.png
sh -c 'exit 0' & dead=$!; wait $dead
touch "c/.s05.png.tmp-$dead-1f" "c/.s08.png.tmp-$$-2e"
stat -c '%n %i %y' c/s01.png c/s02.png c/s03.png c/s04.png c/s06.png c/s08.png c/s10.png c/s11.png c/s12.png >before
ino07=$(stat -c %i c/s07.png)
run render spin.pov -o c/s.png -W 32 -H 24 +KFF12 +C
check "+C: says 9 of 12 frames were kept" '[ $rc -eq 0 ] && grep -q "9 of 12 frames already complete, kept; 3 to render" err'
check "+C: the kept frames were not rewritten (inode and mtime)" 'stat -c "%n %i %y" c/s01.png c/s02.png c/s03.png c/s04.png c/s06.png c/s08.png c/s10.png c/s11.png c/s12.png | cmp -s before -'
check "+C: the cut frame and the missing ones were rendered" '[ "$(stat -c %i c/s07.png)" != "$ino07" ] && grep -q "wrote c/s05.png" err && grep -q "wrote c/s07.png" err && grep -q "wrote c/s09.png" err && [ $(grep -c wrote err) -eq 3 ]'
check "+C: every frame is byte-identical to an uninterrupted run" 'for f in ref/*; do cmp -s $f c/${f#ref/} || exit 1; done'
check "+C: the temporary of a dead writer is removed, that of a live one kept" '[ ! -e "c/.s05.png.tmp-$dead-1f" ] && [ -e "c/.s08.png.tmp-$$-2e" ]'
rm -f "c/.s08.png.tmp-$$-2e"
run render spin.pov -o c/s.png -W 32 -H 24 +KFF12 --continue
check "--continue on a finished animation: all 12 kept, nothing rendered" '[ $rc -eq 0 ] && grep -q "12 of 12 frames already complete" err && ! grep -q wrote err'
echo "Continue_Trace=on" >cont.ini
run render spin.pov -o c/s.png -W 32 -H 24 +KFF12 cont.ini --quiet
check "Continue_Trace=on in an INI file; --quiet prints no count" '[ $rc -eq 0 ] && ! grep -q "already complete" err && ! grep -q wrote err'
run render spin.pov -o c/s.png -W 16 -H 12 +KFF12 +C +SF11
check "+C with another size: the frames are not complete for this run, rendered again" '[ $rc -eq 0 ] && grep -q "0 of 2 frames already complete" err && [ "$(ihdr c/s12.png | cut -d" " -f4)" = 16 ]'
run render spin.pov -o c/s.png -W 32 -H 24 +KFF12 +C +SF11 +FN16
check "+C with another bit depth: rendered again" '[ $rc -eq 0 ] && grep -q "0 of 2 frames already complete" err'
run render spin.pov -o still.png -W 32 -H 24
run render spin.pov -o still.png -W 32 -H 24 +C
check "+C on a still image: a complete file is kept" '[ $rc -eq 0 ] && grep -q "1 of 1 frame already complete" err'

# A real kill -9 part way (how far it got depends on the machine), then +C.
mkdir k
"$NIMBUS" render spin.pov -o k/s.png -W 160 -H 120 +KFF12 --threads 1 -q >/dev/null 2>&1 & pid=$!
i=0; while [ $i -lt 200 ] && [ "$(ls k | grep -c '^s')" -lt 3 ]; do sleep 0.05; i=$((i + 1)); done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
run render spin.pov -o k/s.png -W 160 -H 120 +KFF12 +C
cp err k.err
mkdir k2 && run render spin.pov -o k2/s.png -W 160 -H 120 +KFF12 --threads 1 -q
check "kill -9 then +C: $(grep -o '[0-9]* of 12' k.err) kept, every frame as an uninterrupted run's, no temporary left" 'for f in k2/*; do cmp -s $f k/${f#k2/} || exit 1; done && [ -z "$(ls -A k | grep tmp)" ]'

echo "1..$n"
[ "$failed" -eq 0 ]
