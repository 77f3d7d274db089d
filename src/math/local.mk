libnimbus_core_la_SOURCES += src/math/transform.c
noinst_HEADERS += src/math/vec.h src/math/transform.h
EXTRA_DIST += src/math/README
