libnimbus_core_la_SOURCES += src/volume/noise.c
noinst_HEADERS += src/volume/noise.h
EXTRA_DIST += src/volume/README
