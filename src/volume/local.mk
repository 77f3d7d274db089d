libnimbus_core_la_SOURCES += src/volume/noise.c
noinst_HEADERS += src/volume/noise.h src/volume/pattern.h
EXTRA_DIST += src/volume/README
# user functions (owner: function)
libnimbus_core_la_SOURCES += src/volume/function.c src/volume/fn_internal.c
noinst_HEADERS += src/volume/function.h
