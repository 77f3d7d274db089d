# Tests of the SDL scene grammar (src/sdl/parse_*.c).
check_PROGRAMS += tests/test_parse
TESTS += tests/test_parse
tests_test_parse_LDADD = $(TEST_LIBS)
EXTRA_DIST += tests/data/parse/decl.pov tests/data/parse/objects.inc
