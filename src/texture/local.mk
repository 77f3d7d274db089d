# texture: pigments, image maps, normal perturbation, layered and patterned textures.
libnimbus_core_la_SOURCES += src/texture/pigment.c src/texture/image_map.c \
	src/texture/normal.c src/texture/texture.c src/texture/pattern_source.c
noinst_HEADERS += src/texture/pigment.h src/texture/image_map.h src/texture/normal.h \
	src/texture/texture.h src/texture/pattern_source.h
EXTRA_DIST += src/texture/README
libnimbus_core_la_SOURCES += src/texture/material_map.c
noinst_HEADERS += src/texture/material_map.h

# test_palette: palette PNGs as image maps with per-entry filter and transmit.
check_PROGRAMS += tests/test_texture tests/test_palette
TESTS += tests/test_texture tests/test_palette
tests_test_texture_LDADD = $(TEST_LIBS)
tests_test_palette_LDADD = $(TEST_LIBS)
