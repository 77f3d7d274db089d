# Tests (media_pov).
# fog {} (parse and render) lives with the POV-Ray media scenes' owner.
libnimbus_core_la_SOURCES += src/sdl/parse_fog.c src/render/fog.c
noinst_HEADERS += src/render/fog.h
check_PROGRAMS += tests/test_fog
TESTS += tests/test_fog
tests_test_fog_LDADD = $(TEST_LIBS)
