# The SDL scene grammar: objects, textures, camera, lights and settings.
libnimbus_core_la_SOURCES += src/sdl/parse_object.c src/sdl/parse_texture.c src/sdl/parse_camera.c
noinst_HEADERS += src/sdl/grammar.h
