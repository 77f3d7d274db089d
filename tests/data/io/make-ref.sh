#!/bin/sh
# Regenerates the POV-Ray reference PNGs used by tests/test_png.c (POV-Ray 3.7.0.10).
# The files are kept in the repository so the test needs no povray; rerun this only to
# check them against another POV-Ray build.
set -e
cd "$(dirname "$0")"
pov() { povray -D +I"$1" +O"$2" +W"$3" +H"$4" -GA +WT1 $5 2>/dev/null; }
pov ramp.pov ramp8.png 160 120 "+FN8"
pov ramp.pov ramp16.png 160 120 "+FN16"
pov ramp.pov ramp16_ag22.png 160 120 "+FN16 Declare=AG=2.2"
pov ramp.pov ramp16_v36.png 160 120 "+FN16 Declare=VER=3.6"
pov ramp.pov ramp16_clip.png 160 120 "+FN16 Declare=LO=-0.5 Declare=HI=2"
pov ramp.pov ramp16_fg18_ag22.png 160 120 "+FN16 File_Gamma=1.8 Declare=AG=2.2"
pov alpha.pov alpha16_bt05.png 4 3 "+FN16 +UA Declare=T=0.5 Declare=BT=0.5"
pov alpha.pov alpha16_bt1.png 4 3 "+FN16 +UA Declare=T=0.5 Declare=BT=1"
