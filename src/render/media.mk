# POV-Ray's media integrator (owner: integrator).
libnimbus_core_la_SOURCES += src/render/media.c src/render/media_refine.c src/render/media_chi2.c
noinst_HEADERS += src/render/media.h src/render/media_int.h
