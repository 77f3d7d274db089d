# Noise, turbulence and (later) pattern tests (owner: noise).
check_PROGRAMS += tests/test_noise
TESTS += tests/test_noise
tests_test_noise_LDADD = $(TEST_LIBS)
