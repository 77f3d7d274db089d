libnimbus_core_la_SOURCES += src/render/camera.c src/render/pigment.c src/render/shade.c \
	src/render/trace.c src/render/render.c src/render/light.c \
	src/render/supersample.c
noinst_HEADERS += src/render/render_int.h src/render/pigment.h src/render/supersample.h
EXTRA_DIST += src/render/README
# trender: normals, patterned textures and image maps (pigment.h declares them).
libnimbus_core_la_SOURCES += src/render/normal.c src/render/texture.c src/render/image_map.c
check_PROGRAMS += tests/test_texture
TESTS += tests/test_texture
tests_test_texture_LDADD = $(TEST_LIBS)
