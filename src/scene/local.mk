libnimbus_core_la_SOURCES += src/scene/scene.c
noinst_HEADERS += src/scene/scene.h src/scene/shape.h
EXTRA_DIST += src/scene/README
