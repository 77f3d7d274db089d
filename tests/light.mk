check_PROGRAMS += tests/test_light
TESTS += tests/test_light
tests_test_light_LDADD = $(TEST_LIBS)
