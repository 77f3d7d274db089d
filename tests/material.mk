# Tests (material): transfer functions and participating material (owner: transfer).
check_PROGRAMS += tests/test_transfer tests/test_material
TESTS += tests/test_transfer tests/test_material
tests_test_transfer_LDADD = $(TEST_LIBS)
tests_test_material_LDADD = $(TEST_LIBS)
# Scenes through parser, density and integrator against POV-Ray (run by tests/test_povray.sh).
EXTRA_DIST += tests/pov/media_transfer_maps.pov tests/pov/media_transfer_defaults.pov
