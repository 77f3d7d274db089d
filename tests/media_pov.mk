# Tests (media_pov).
# fog {} (parse and render) lives with the POV-Ray media scenes' owner.
libnimbus_core_la_SOURCES += src/sdl/parse_fog.c src/render/fog.c
noinst_HEADERS += src/render/fog.h
check_PROGRAMS += tests/test_fog
TESTS += tests/test_fog
tests_test_fog_LDADD = $(TEST_LIBS)
# Palette PNGs and image_map's per-entry filter/transmit (media3.pov's `transmit 5, 1`).
check_PROGRAMS += tests/test_palette
TESTS += tests/test_palette
tests_test_palette_LDADD = $(TEST_LIBS)
# POV-Ray's ten media scenes (scenes/interior/media), unmodified, against nimbus.
TESTS += tests/test_media_pov.sh
EXTRA_DIST += tests/test_media_pov.sh
