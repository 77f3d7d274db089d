# Noise, turbulence and (later) pattern tests (owner: noise).
check_PROGRAMS += tests/test_noise
TESTS += tests/test_noise
tests_test_noise_LDADD = $(TEST_LIBS)
# User functions (owner: function).
check_PROGRAMS += tests/test_function
TESTS += tests/test_function tests/test_function_pov.sh
tests_test_function_LDADD = $(TEST_LIBS)
EXTRA_DIST += tests/test_function_pov.sh
