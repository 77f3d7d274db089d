# Tests (parse_media).
check_PROGRAMS += tests/test_parse_media
TESTS += tests/test_parse_media
tests_test_parse_media_LDADD = $(TEST_LIBS)
