libnimbus_core_la_SOURCES += src/volume/noise.c
noinst_HEADERS += src/volume/noise.h src/volume/pattern.h
EXTRA_DIST += src/volume/README
