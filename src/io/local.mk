libnimbus_core_la_SOURCES += src/io/image.c src/io/png.c src/io/exr.c src/io/atomic.c
noinst_HEADERS += src/io/atomic.h
EXTRA_DIST += src/io/README
