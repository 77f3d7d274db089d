libnimbus_core_la_SOURCES += src/scene/scene.c \
	src/scene/shape.c src/scene/sphere.c src/scene/box.c src/scene/plane.c \
	src/scene/cone.c src/scene/disc.c src/scene/torus.c src/scene/csg.c \
	src/scene/bvh.c src/scene/polysolve.c src/scene/quadric.c \
	src/scene/polygon.c src/scene/prism.c
noinst_HEADERS += src/scene/scene.h src/scene/shape.h src/scene/shape_int.h \
	src/scene/polysolve.h
EXTRA_DIST += src/scene/README
