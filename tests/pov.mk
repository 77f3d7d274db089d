# POV-Ray comparison scenes and their test, the fuzzing harness (owner: pov).

POV_SCENES = \
	tests/pov/camera_tilt.pov \
	tests/pov/colour_forms.pov \
	tests/pov/csg.pov \
	tests/pov/finishes.pov \
	tests/pov/glass.pov \
	tests/pov/inside_glass.pov \
	tests/pov/isometric.pov \
	tests/pov/lights.pov \
	tests/pov/mirrors.pov \
	tests/pov/open_shapes.pov \
	tests/pov/ortho_angle.pov \
	tests/pov/primitives.pov \
	tests/pov/spotlights.pov \
	tests/pov/transforms.pov

TESTS += tests/test_povray.sh
EXTRA_DIST += tests/test_povray.sh tests/pov/README $(POV_SCENES) \
	tests/fuzz/README tests/fuzz/run.sh tests/fuzz/fuzz_parser.c
# The showcase scenes are compared with POV-Ray by the same test.
EXTRA_DIST += scenes/README scenes/default.pov scenes/pawns.pov scenes/desk_lamp.pov \
	scenes/marbles.pov

# libFuzzer harness for the parser. Configure with CC=clang --enable-fuzzing (and give the
# library coverage instrumentation through CFLAGS=-fsanitize=fuzzer-no-link,...):
# tests/fuzz/run.sh does all of that in its own build folder.
if ENABLE_FUZZING
noinst_PROGRAMS += tests/fuzz/fuzz_parser
tests_fuzz_fuzz_parser_SOURCES = tests/fuzz/fuzz_parser.c
tests_fuzz_fuzz_parser_CFLAGS = $(AM_CFLAGS) -fsanitize=fuzzer,address,undefined
tests_fuzz_fuzz_parser_LDFLAGS = $(AM_LDFLAGS) -fsanitize=fuzzer,address,undefined
tests_fuzz_fuzz_parser_LDADD = libnimbus_core.la -lm
endif
