# Tests (density).
check_PROGRAMS += tests/test_density
TESTS += tests/test_density
tests_test_density_LDADD = $(TEST_LIBS)
