# Density functions: interface, arithmetic, emitters, grids (owner: density).
nimbusinclude_HEADERS += include/nimbus/density.h
