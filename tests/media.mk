# Tests (media): the integrator against MEDIA.md's closed forms and POV-Ray's values.
check_PROGRAMS += tests/test_media
TESTS += tests/test_media
tests_test_media_LDADD = $(TEST_LIBS)
