# Transfer functions and participating material (owner: transfer).
nimbusinclude_HEADERS += include/nimbus/transfer.h include/nimbus/material.h
libnimbus_core_la_SOURCES += src/volume/transfer.c src/volume/material.c
noinst_HEADERS += src/volume/transfer_int.h
