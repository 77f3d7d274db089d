# POV-Ray comparison scenes and their test, the fuzzing harness (owner: pov).

# Every scene in tests/pov/ is compared (test_povray.sh lists the folder), so the whole folder
# is distributed rather than a list that would fall behind.
TESTS += tests/test_povray.sh
EXTRA_DIST += tests/test_povray.sh tests/pov_lib.sh tests/pov \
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
