libnimbus_core_la_SOURCES += src/volume/noise.c src/volume/pattern.c src/volume/pattern_raw.c
noinst_HEADERS += src/volume/noise.h src/volume/pattern.h src/volume/pattern_int.h
EXTRA_DIST += src/volume/README
# user functions (owner: function)
libnimbus_core_la_SOURCES += src/volume/function.c src/volume/fn_internal.c
noinst_HEADERS += src/volume/function.h
# Phase functions (owner: phase).
libnimbus_core_la_SOURCES += src/volume/phase.c
nimbusinclude_HEADERS += include/nimbus/phase.h
