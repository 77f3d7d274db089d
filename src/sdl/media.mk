# media {}, density {}, interior media, nimbus density extensions (owner: parse).
libnimbus_core_la_SOURCES += src/sdl/parse_media.c src/sdl/parse_density.c
