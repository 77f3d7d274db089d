# Density functions: interface, arithmetic, emitters, grids (owner: density).
nimbusinclude_HEADERS += include/nimbus/density.h
libnimbus_core_la_SOURCES += src/volume/density.c src/volume/emitter.c src/volume/grid.c
noinst_HEADERS += src/volume/density_int.h
