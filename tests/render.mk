check_PROGRAMS += tests/test_render tests/test_camera
TESTS += tests/test_render tests/test_camera
tests_test_render_LDADD = $(TEST_LIBS)
tests_test_camera_LDADD = $(TEST_LIBS)
