# Noise, turbulence and pattern tests (owner: pattern).
check_PROGRAMS += tests/test_noise tests/test_pattern tests/pattern_probe
TESTS += tests/test_noise tests/test_pattern tests/test_pattern_pov.sh
tests_test_noise_LDADD = $(TEST_LIBS)
tests_test_pattern_LDADD = $(TEST_LIBS)
# pattern_probe is not a test itself: test_pattern_pov.sh runs it beside povray.
tests_pattern_probe_LDADD = $(TEST_LIBS)
EXTRA_DIST += tests/test_pattern_pov.sh tests/pattern_probe.def
# User functions (owner: function).
check_PROGRAMS += tests/test_function
TESTS += tests/test_function tests/test_function_pov.sh
tests_test_function_LDADD = $(TEST_LIBS)
EXTRA_DIST += tests/test_function_pov.sh
# POV-Ray comparison scenes of the pattern engine (run by tests/test_povray.sh, and the
# pattern-heavy ones by make bench at 640x480).
EXTRA_DIST += tests/pov/pat_granite.pov tests/pov/pat_bozo_turb.pov tests/pov/pat_wood.pov \
	tests/pov/pat_warps.pov tests/pov/pat_cells.pov
# Phase functions (owner: phase).
check_PROGRAMS += tests/test_phase
TESTS += tests/test_phase
tests_test_phase_LDADD = $(TEST_LIBS)
