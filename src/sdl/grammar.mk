# The SDL scene grammar: objects, textures, patterns, camera, lights and settings.
libnimbus_core_la_SOURCES += src/sdl/parse_object.c src/sdl/parse_texture.c src/sdl/parse_camera.c
libnimbus_core_la_SOURCES += src/sdl/parse_pattern.c src/sdl/parse_surface.c src/sdl/parse_image.c \
	src/sdl/parse_function.c
noinst_HEADERS += src/sdl/grammar.h
# tests of the texture grammar
check_PROGRAMS += tests/test_parse_texture
TESTS += tests/test_parse_texture
tests_test_parse_texture_LDADD = $(TEST_LIBS)
