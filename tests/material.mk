# Tests (material): transfer functions and participating material (owner: transfer).
check_PROGRAMS += tests/test_transfer tests/test_material
TESTS += tests/test_transfer tests/test_material
tests_test_transfer_LDADD = $(TEST_LIBS)
tests_test_material_LDADD = $(TEST_LIBS)
