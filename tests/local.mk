include tests/sdl.mk
include tests/scene.mk
include tests/render.mk
include tests/io.mk
include tests/cli.mk
include tests/pov.mk
EXTRA_DIST += tests/tap.h tests/scene_text.h
include tests/light.mk
