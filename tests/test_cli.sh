#!/bin/sh
# test_cli.sh: the nimbus command line (src/cli): --help, --version, every rejected option
# with its exit status and message, POV-Ray switches giving the same bytes as nimbus's own
# options, output names and formats, parse errors, and `nimbus compare`. TAP output.
#
# Environment: NIMBUS (the binary), top_srcdir (set by the test harness in Makefile.am).

: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${NIMBUS:=${top_builddir:-.}/nimbus}"
data="$top_srcdir/tests/data/io"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/test_cli.XXXXXX") || { echo "Bail out! no temporary folder"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

. "$top_srcdir/tests/cli_lib.sh"

cat >scene.pov <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (V) #declare V = 0.2; #end
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb 1 }
background { rgb <V, 0.3, 0.4> }
sphere { <0, 0, 0>, 1 pigment { rgb <0.9, 0.5, 0.2> } }
#debug "hello from the scene\n"
EOF
# The undeclared identifier starts at line 3, column 33.
cat >bad.pov <<'EOF'
#version 3.7;
camera { location <0, 0, -4> look_at <0, 0, 0> }
sphere { <0, 0, 0>, 1 pigment { undeclared_thing } }
EOF

# ---- help and version ----
run --help
check "--help exits 0 and shows the usage" '[ $rc -eq 0 ] && grep -q "^Usage: nimbus render SCENE" out'
check "--help documents the 160x120 default" 'grep -q "160x120" out'
run --version
check "--version prints 'nimbus X.Y.Z'" '[ $rc -eq 0 ] && grep -Eq "^nimbus [0-9]+\.[0-9]+\.[0-9]+$" out'

# ---- impossible options: exit 2, before any parsing (bad.pov would give exit 1) ----
expect_fail 2 "image size 0x120" "-W 0 rejected" render bad.pov -W 0
expect_fail 2 "image size -5x120" "-W -5 rejected" render bad.pov -W -5
expect_fail 2 "image size 1000000x1000000" "10^6 x 10^6 image rejected" \
	render bad.pov -W 1000000 -H 1000000
expect_fail 2 "image size 160x0" "+H0 rejected" +Ibad.pov +H0
expect_fail 2 "thread count -1" "--threads -1 rejected" render bad.pov --threads -1
expect_fail 2 "unknown option '--frobnicate'" "unknown option rejected" render bad.pov --frobnicate
expect_fail 2 "unknown option '+Zfoo'" "unknown POV-Ray switch rejected" +Ibad.pov +Zfoo
expect_fail 2 "not a whole number" "-W with a non-number rejected" render bad.pov -W 12x
expect_fail 2 "no scene file given" "missing scene argument rejected" render -W 10
expect_fail 2 "cannot open scene 'nope.pov'" "missing scene file rejected" render nope.pov
expect_fail 2 "cannot write to output folder '/proc'" "unwritable output folder rejected" \
	render bad.pov -o /proc/out.png
expect_fail 2 "cannot write to output folder '$tmp/no/such'" "missing output folder rejected" \
	render bad.pov -o "$tmp/no/such/out.png"
expect_fail 2 "unknown output file extension in 'out.jpg'" "unknown extension rejected" \
	render bad.pov -o out.jpg
expect_fail 2 "PNG output has 8 or 16 bits" "+FN12 rejected" +Ibad.pov +FN12
expect_fail 2 "bad declaration '1x=2'" "malformed --declare rejected" render bad.pov --declare 1x=2
expect_fail 2 "compare needs two images" "compare with one image rejected" compare a.png
check "nothing was written by the rejected commands" '[ -z "$(ls -A | grep -v -x -e scene.pov -e bad.pov -e out -e err)" ]'

# ---- parse errors: exit 1, file:line:column, source line, caret, no image ----
run render bad.pov -o bad.png
check "parse error exits 1" '[ $rc -eq 1 ]'
# Parser warnings may come first; the error line is followed by the source line and caret.
at=$(grep -n "^bad.pov:3:33: error: ." err | head -n 1 | cut -d: -f1)
check "parse error message is 'bad.pov:3:33: error: ...'" '[ -n "$at" ]'
check "the offending source line follows" 'sed -n "$((${at:-0} + 1))p" err | grep -qxF "sphere { <0, 0, 0>, 1 pigment { undeclared_thing } }"'
check "a caret sits under column 33" '[ "$(sed -n "$((${at:-0} + 2))p" err)" = "$(printf "%32s^" "")" ]'
check "no image after a parse error" '[ ! -e bad.png ] && [ -z "$(ls -A | grep "^\.bad")" ]'

# ---- rendering: POV-Ray switches give the same bytes as nimbus's own options ----
run render scene.pov -o own.png -W 40 -H 30
cp err own.err
check "render with -o -W -H exits 0" '[ $rc -eq 0 ] && [ -s own.png ]'
check "summary line on stderr: pixels, time, rays/s and 'wrote own.png'" \
	'grep -q "1200 pixels in .* s, .* M rays/s.*wrote own.png" err'
check "#debug text from the scene goes to stderr" 'grep -q "^hello from the scene" err'
check "own.png is a 40x30 8-bit RGB PNG" '[ "$(ihdr own.png)" = "0 0 0 40 0 0 0 30 8 2" ]'
run +Iscene.pov +Opov.png +W40 +H30
check "+I +O +W +H exits 0" '[ $rc -eq 0 ]'
check "+I +O +W +H: same bytes as -o -W -H" 'cmp -s own.png pov.png'
run Input_File_Name=scene.pov Output_File_Name=ini.png Width=40 Height=30 -D -GA +WT1
check "INI keys Width= Height= ...: same bytes" '[ $rc -eq 0 ] && cmp -s own.png ini.png'
run render scene.pov --output=long.png --width=40 --height=30 --threads 2 --quiet
check "--output= --width= --height= --threads: same bytes" '[ $rc -eq 0 ] && cmp -s own.png long.png'
check "--quiet prints nothing but the scene's own #debug text" '[ -z "$(grep -v "^hello from the scene" err)" ]'
run render scene.pov -o v1.png -W 40 -H 30 --declare V=0.7 --quiet
run +Iscene.pov +Ov2.png +W40 +H30 Declare=V=0.7
check "--declare V=0.7 and Declare=V=0.7: same bytes" '[ $rc -eq 0 ] && cmp -s v1.png v2.png'
check "the declaration changes the image" '! cmp -s v1.png own.png'

# ---- progress bar: only on a terminal (script(1) provides one) ----
if command -v script >/dev/null 2>&1 && script -qec true /dev/null >/dev/null 2>&1; then
	script -qec "'$NIMBUS' render scene.pov -o tty.png -W 64 -H 48" /dev/null >tty.log 2>&1
	check "on a terminal: a progress bar reaching 100% on stderr" 'grep -q "\[=*\] 100%" tty.log'
	check "on a terminal: the summary line after the bar" 'grep -q "wrote tty.png" tty.log'
	script -qec "'$NIMBUS' render scene.pov -o tty.png -W 64 -H 48 --quiet" /dev/null >tty.log 2>&1
	check "on a terminal with --quiet: no bar" '! grep -q "100%" tty.log'
else
	for t in 1 2 3; do n=$((n + 1)); echo "ok $n - progress bar # SKIP script(1) not available"; done
fi
check "off a terminal: no bar, just the summary" '! grep -q "%" own.err && [ "$(grep -c "" own.err)" -eq 2 ]'

# ---- output names and formats ----
mkdir sub
run render "$tmp/scene.pov" -W 16 -H 12 --quiet
check "default output: the scene's base name with .png in the current folder" '[ $rc -eq 0 ] && [ -s scene.png ]'
rm -f scene.png
(cd sub && "$NIMBUS" render ../scene.pov --quiet 2>/dev/null)
check "default size is 160x120" '[ "$(ihdr sub/scene.png)" = "0 0 0 160 0 0 0 120 8 2" ]'
run +Iscene.pov +Osub +W16 +H12 -GA
check "+O with a folder writes FOLDER/scene.png" '[ $rc -eq 0 ] && [ -s sub/scene.png ] && [ "$(ihdr sub/scene.png)" = "0 0 0 16 0 0 0 12 8 2" ]'
run +Iscene.pov +Onoext +W16 +H12 +FN16 +UA
check "+FN16 +UA: name without extension gets .png, 16-bit RGBA" '[ $rc -eq 0 ] && [ "$(ihdr noext.png)" = "0 0 0 16 0 0 0 12 16 6" ]'
run +Iscene.pov +W16 +H12 +FE --quiet
check "+FE: OpenEXR scene.exr" '[ $rc -eq 0 ] && [ "$(od -An -tx1 -N4 scene.exr | tr -d " ")" = "762f3101" ]'
run render scene.pov -o f32.exr -W 16 -H 12 --exr-float --quiet
check "-o x.exr --exr-float writes OpenEXR" '[ $rc -eq 0 ] && [ -s f32.exr ]'
# gAMA chunk: 100000/File_Gamma, the sRGB default being 45455 with an sRGB chunk.
gama() { od -An -tx1 -v "$1" | tr -d ' \n' | grep -o "67414d41........" | cut -c9-; }
run +Iscene.pov +Olin.png +W16 +H12 +FN16 File_Gamma=1.0 --quiet
check "File_Gamma=1.0: linear file, gAMA 100000" '[ $rc -eq 0 ] && [ "$(gama lin.png)" = "000186a0" ]'
run render scene.pov -o g18.png -W 16 -H 12 --file-gamma 1.8 --quiet
check "--file-gamma 1.8: gAMA 55556" '[ $rc -eq 0 ] && [ "$(gama g18.png)" = "0000d904" ]'
check "default: gAMA 45455" '[ "$(gama own.png)" = "0000b18f" ]'
expect_fail 2 "File_Gamma: '-1' is not a positive number" "File_Gamma=-1 rejected" +Iscene.pov File_Gamma=-1
expect_fail 2 "is an OpenEXR name but PNG output" "+FN with a .exr name rejected" +Iscene.pov +FN -ox.exr

# ---- anti-aliasing, quality, clock and animation ----
cat >clock.pov <<'EOF2'
#version 3.7;
#debug concat("clock=", str(clock, 0, 3), " frame=", str(frame_number, 0, 0), " delta=", str(clock_delta, 0, 3), "\n")
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb 1 }
sphere { <clock, 0, 0>, 1 pigment { rgb <0.9, 0.5, 0.2> } }
EOF2
run render scene.pov -o aa.png -W 40 -H 30 +A0.1 +AM2 +R2 -J
check "+A0.1 +AM2 +R2 -J renders and reports supersampled pixels" '[ $rc -eq 0 ] && grep -q "supersampled" err'
check "anti-aliasing changes the image" '! cmp -s aa.png own.png'
run render scene.pov -o aa_ini.png Width=40 Height=30 Antialias=on Antialias_Threshold=0.1 Sampling_Method=2 Antialias_Depth=2 Jitter=off
check "the same with INI keys: same bytes" '[ $rc -eq 0 ] && cmp -s aa.png aa_ini.png'
expect_fail 2 "anti-aliasing method 3" "+AM3 rejected" render scene.pov +A +AM3
expect_fail 2 "anti-aliasing depth 12" "+R12 rejected" render scene.pov +A +R12
expect_fail 2 "quality 12" "+Q12 rejected" render scene.pov +Q12
expect_fail 2 "+A (antialias threshold): 'x' is not a number" "+Ax rejected" render scene.pov +Ax
run render clock.pov -o k.png -W 16 -H 12 +K0.25
check "+K0.25: clock is 0.25 in the scene" '[ $rc -eq 0 ] && grep -q "^clock=0.250 frame=0 delta=0.000" err'
run render clock.pov -o k2.png -W 16 -H 12 Clock=0.25
check "Clock=0.25: same bytes as +K0.25" '[ $rc -eq 0 ] && cmp -s k.png k2.png'
run render clock.pov -o anim.png -W 16 -H 12 +KFI1 +KFF5 +SF3 +EF4
# POV-Ray numbers the frames with the width of the final frame: anim3.png, anim4.png.
check "+KFI1 +KFF5 +SF3 +EF4: frames 3 and 4 at clock 0.5 and 0.75" '[ $rc -eq 0 ] && grep -q "^clock=0.500 frame=3 delta=0.250" err && grep -q "^clock=0.750 frame=4" err'
check "animation frames are written as anim3.png and anim4.png" '[ -s anim3.png ] && [ -s anim4.png ] && [ ! -e anim.png ]'
run render clock.pov -o cyc.png -W 16 -H 12 +KFI1 +KFF12 +KC +KI0 +KF2 +SF2 +EF2
check "+KC: cyclic clock 2/12, frame names with two digits" '[ $rc -eq 0 ] && grep -q "^clock=0.167 frame=2 delta=0.167" err && [ -s cyc02.png ]'
run render clock.pov -o out.png -W 16 -H 12 +KFF5 +SF7 +EF8
# POV-Ray renders a subset past the final frame too, the clock going on (measured).
check "+SF/+EF past the final frame: frames 7 and 8 at clock 1.5 and 1.75" '[ $rc -eq 0 ] && grep -q "^clock=1.500 frame=7" err && grep -q "^clock=1.750 frame=8" err && [ -s out7.png ] && [ -s out8.png ]'

# ---- .ini files ----
cat >a.ini <<'EOF2'
; options for scene.pov
Input_File_Name=scene.pov   ; a comment after a value
Output_File_Name = "ini_a.png"
Width=40
Height=30
+WT1
[small]
Width=16
Height=12
Output_File_Name=ini_small.png
[aa]
Antialias=on
Antialias_Threshold=0.1
Sampling_Method=2
Antialias_Depth=2
Jitter=off
Output_File_Name=ini_aa.png
EOF2
run a.ini
check "nimbus a.ini: the part before the first section, same bytes as -W 40 -H 30" '[ $rc -eq 0 ] && cmp -s ini_a.png own.png'
run render 'a.ini[small]'
check "a.ini[small]: the section's keys win" '[ $rc -eq 0 ] && [ "$(ihdr ini_small.png)" = "0 0 0 16 0 0 0 12 8 2" ]'
run render 'a.ini[aa]'
check "a.ini[aa]: anti-aliasing from a section, same bytes as +A0.1 +AM2 +R2 -J" '[ $rc -eq 0 ] && cmp -s ini_aa.png aa.png'
run render scene.pov a.ini -o ini_b.png
check "nimbus scene.pov a.ini -o X: later options override the file's" '[ $rc -eq 0 ] && cmp -s ini_b.png own.png'
printf 'Width=40\n; fine\nFrobnicate=3\n' >bad.ini
expect_fail 2 "bad.ini:3: unknown option 'Frobnicate'" "unknown INI key: error with file:line" render scene.pov bad.ini
printf 'Width=forty\n' >bad2.ini
expect_fail 2 "bad2.ini:1: Width: 'forty' is not a whole number" "bad INI value: error with file:line" render scene.pov bad2.ini
printf -- '-o\n' >dash_o.ini
expect_fail 2 "dash_o.ini:1: -o needs a value" "an INI option never takes the next command-line argument" render scene.pov dash_o.ini x.png
expect_fail 2 "no section \[nope\]" "missing INI section rejected" render scene.pov 'a.ini[nope]'
expect_fail 2 "cannot open INI file 'missing.ini'" "missing INI file rejected" render scene.pov missing.ini

# POV-Ray's own INI files name others without extension and set keys nimbus has no use for.
printf 'Width=40\nHeight=30\n' >size40.ini
printf 'Pre_Scene_Command=false\nPost_Frame_Return=f\nDisplay=On\nVerbose=On\nBounding_Threshold=3\n+SP16 +EP1 -d +v\nsize40\nOutput_File_Name=ini_c.png\n' >pov.ini
run scene.pov pov.ini
check "POV-Ray-style INI: bare INI names, ignored keys and switches, same bytes" '[ $rc -eq 0 ] && cmp -s ini_c.png own.png'

# ---- message streams ----
run render scene.pov -o g.png -W 16 -H 12 +GAall.log
check "+GAfile: the debug text and the summary go to the file" '[ $rc -eq 0 ] && grep -q "^hello from the scene" all.log && grep -q "wrote g.png" all.log'
check "+GAfile keeps the console" 'grep -q "^hello from the scene" err'
run render scene.pov -o g.png -W 16 -H 12 -GA
check "-GA: nothing on the console" '[ $rc -eq 0 ] && [ ! -s err ]'
run render scene.pov -o g.png -W 16 -H 12 -GD
check "-GD: no #debug text, the summary stays" '[ $rc -eq 0 ] && ! grep -q "hello" err && grep -q "wrote g.png" err'
run render scene.pov -o g.png -W 16 -H 12 -GA -GDdebug.log
check "-GA -GDfile: #debug text in the file only" '[ $rc -eq 0 ] && [ ! -s err ] && [ "$(cat debug.log)" = "hello from the scene" ]'
run render bad.pov -o g.png -GA -GFfatal.log
check "-GA +GFfile: the parse error goes to the file" '[ $rc -eq 1 ] && grep -q "bad.pov:3:33: error" fatal.log && ! grep -q "bad.pov" err'
check "-GA: one line still says the render failed, as POV-Ray does" '[ "$(grep -c "" err)" -eq 1 ] && grep -q "render failed" err'

# ---- #fopen writes: the scene's folder, the output's folder and --allow-write ----
mkdir -p wscene wout wother
cat >wscene/w.pov <<'EOF2'
#version 3.7;
#fopen F concat(Dir, "/note.txt") write
#write (F, "written\n")
#fclose F
camera { location <0, 0, -4> look_at <0, 0, 0> }
EOF2
run render wscene/w.pov -o wout/w.png -W 8 -H 6 "Declare=Dir=\"$tmp/wother\""
check "#fopen write outside the allowed folders is refused" '[ $rc -eq 1 ] && grep -q "allow-write" err && [ ! -e wother/note.txt ]'
run render wscene/w.pov -o wout/w.png -W 8 -H 6 "Declare=Dir=\"$tmp/wother\"" --allow-write "$tmp/wother"
check "--allow-write DIR lets the scene write there" '[ $rc -eq 0 ] && [ "$(cat wother/note.txt)" = "written" ]'
run render wscene/w.pov -o wout/w.png -W 8 -H 6 "Declare=Dir=\"$tmp/wout\""
check "the output image's folder is writable" '[ $rc -eq 0 ] && [ "$(cat wout/note.txt)" = "written" ]'

# ---- compare (tests/test_compare_cli.sh checks the rest) ----
psnr_line() { grep '^PSNR ' out; }
run compare "$data/ramp16.png" "$data/ramp16.png"
check "compare identical images: 'PSNR inf dB', exit 0" '[ $rc -eq 0 ] && [ "$(psnr_line)" = "PSNR inf dB (identical colours)" ]'
run compare "$data/ramp8.png" "$data/ramp16.png" --min-psnr 40
# 58.92 dB computed independently (Python, double precision) from the two files.
check "compare 8-bit vs 16-bit ramp: PSNR 58.92 dB" '[ $rc -eq 0 ] && [ "$(psnr_line)" = "PSNR 58.92 dB" ]'
run compare "$data/ramp16.png" "$data/ramp16_ag22.png" --min-psnr 40
check "compare below --min-psnr: PSNR 13.41 dB, exit 1" '[ $rc -eq 1 ] && [ "$(psnr_line)" = "PSNR 13.41 dB" ]'
run compare f32.exr f32.exr --min-psnr=100
check "compare reads OpenEXR" '[ $rc -eq 0 ] && [ "$(psnr_line)" = "PSNR inf dB (identical colours)" ]'
expect_fail 1 "differ in size" "compare images of different sizes" compare "$data/ramp8.png" "$data/grey8.png"
expect_fail 2 "cannot open" "compare a missing file" compare "$data/ramp8.png" missing.png

echo "1..$n"
[ "$failed" -eq 0 ]
