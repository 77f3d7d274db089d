# Tests (density).
check_PROGRAMS += tests/test_density tests/test_grid
TESTS += tests/test_density tests/test_grid tests/test_grid_pov.sh
EXTRA_DIST += tests/test_grid_pov.sh
tests_test_density_LDADD = $(TEST_LIBS)
tests_test_grid_LDADD = $(TEST_LIBS)
# grid_probe is not a test itself: test_grid_pov.sh runs it beside povray.
check_PROGRAMS += tests/grid_probe
tests_grid_probe_LDADD = $(TEST_LIBS)
# Density evaluations per second (not run by make check): tests/density_bench [seconds].
noinst_PROGRAMS += tests/density_bench
tests_density_bench_LDADD = $(TEST_LIBS)
