check_PROGRAMS += tests/test_shapes tests/test_csg tests/test_bvh tests/test_transform
TESTS += tests/test_shapes tests/test_csg tests/test_bvh tests/test_transform
tests_test_shapes_LDADD = $(TEST_LIBS)
tests_test_csg_LDADD = $(TEST_LIBS)
tests_test_bvh_LDADD = $(TEST_LIBS)
tests_test_transform_LDADD = $(TEST_LIBS)
if HAVE_GLM
check_PROGRAMS += tests/test_glm
TESTS += tests/test_glm
tests_test_glm_SOURCES = tests/test_glm.cpp
tests_test_glm_LDADD = $(TEST_LIBS)
endif
