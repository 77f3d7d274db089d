# nimbus: one non-recursive Makefile. The library is built from the modules below, each of
# which contributes a local.mk fragment; the public API is include/nimbus/.
ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_srcdir)/include -I$(top_srcdir)/src -I$(top_builddir) \
	-DNB_PKGDATADIR='"$(pkgdatadir)"' -DNB_SRCDIR='"$(abs_top_srcdir)"'
AM_CFLAGS = $(NB_CFLAGS)
AM_CXXFLAGS = $(NB_CXXFLAGS)
AM_LDFLAGS = $(NB_LDFLAGS)

lib_LTLIBRARIES = libnimbus.la
noinst_LTLIBRARIES = libnimbus_core.la
libnimbus_core_la_SOURCES =
# Hidden by default: only NB_API functions (include/nimbus/) leave the shared library.
libnimbus_core_la_CFLAGS = $(AM_CFLAGS) -fvisibility=hidden $(SPNG_CFLAGS) $(GIF_CFLAGS) $(JPEG_CFLAGS) $(OPENEXR_CFLAGS) $(FREETYPE_CFLAGS)
libnimbus_core_la_LIBADD = $(SPNG_LIBS) $(GIF_LIBS) $(JPEG_LIBS) $(OPENEXR_LIBS) $(FREETYPE_LIBS) -lm
libnimbus_la_SOURCES =
libnimbus_la_LIBADD = libnimbus_core.la
libnimbus_la_LDFLAGS = $(AM_LDFLAGS) -version-info 0:0:0

nimbusincludedir = $(includedir)/nimbus
nimbusinclude_HEADERS = include/nimbus/nimbus.h include/nimbus/vector.h include/nimbus/image.h \
	include/nimbus/scene.h include/nimbus/render.h include/nimbus/density.h \
	include/nimbus/pattern.h include/nimbus/transfer.h include/nimbus/phase.h \
	include/nimbus/material.h include/nimbus/compare.h include/nimbus/volume.h

pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = nimbus.pc

bin_PROGRAMS =
noinst_PROGRAMS =
check_PROGRAMS =
TESTS =
EXTRA_DIST = README.md LICENSE docs textures/README
CLEANFILES =
dist_man_MANS =
dist_pkgdata_DATA =
noinst_HEADERS =

TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
AM_LOG_DRIVER_FLAGS = --ignore-exit
AM_SH_LOG_DRIVER_FLAGS = --ignore-exit
AM_TESTS_ENVIRONMENT = top_srcdir='$(abs_top_srcdir)' top_builddir='$(abs_top_builddir)' \
	POVRAY='$(POVRAY)' NIMBUS='$(abs_top_builddir)/nimbus'; export top_srcdir top_builddir POVRAY NIMBUS;

# Programs that test internal modules link the convenience library directly. Tests that run
# a module's code again with its SSE2 paths compiled out build these files into the test
# program with -U__SSE2__ (the program's own objects then define every symbol they would
# take from the library), so the scalar fallbacks answer the same bit-for-bit checks.
TEST_LIBS = libnimbus_core.la -lm
SCALAR_SOURCES = src/pattern/noise.c src/pattern/pattern_raw.c src/volume/grid.c \
	src/volume/transfer.c src/scene/bvh.c
SCALAR_CFLAGS = $(AM_CFLAGS) -U__SSE2__

# The modules, from the ground floor up (docs/architecture.md): each fragment lists the
# module's sources, its headers and its tests.
include src/core/local.mk
include src/math/local.mk
include src/pattern/local.mk
include src/io/local.mk
include src/volume/local.mk
include src/compare/local.mk
include src/texture/local.mk
include src/scene/local.mk
include src/render/local.mk
include src/sdl/local.mk
include src/cli/local.mk
# The showcase scenes, the library's examples, the tests that cross modules, the benchmark.
include scenes/local.mk
include examples/local.mk
include tests/local.mk
include bench/local.mk

# nimbus's include files for scenes (media presets), installed where nimbus looks for
# includes after the scene's own folders ($(pkgdatadir)/textures, src/sdl/fileio.c).
nimbustexturesdir = $(pkgdatadir)/textures
dist_nimbustextures_DATA = textures/nimbus_media.inc textures/clouds.inc textures/fire.inc \
	textures/smoke.inc

# Test, benchmark and make compare output (renders, logs, tables, reports) lives here.
clean-local:
	-rm -rf tests/out bench/out compare

# docs/layers.svg, the picture of docs/architecture.md, drawn from docs/layers.dot with
# Graphviz (tests/test_layers.sh checks that the committed picture is current).
figures:
	dot -Tsvg $(top_srcdir)/docs/layers.dot -o $(top_srcdir)/docs/layers.svg
.PHONY: figures

# Renders POV-Ray's sample scenes with both renderers and rewrites docs/compatibility.md
# (about half an hour on two cores; not part of `make check`).
compatibility: nimbus$(EXEEXT)
	NIMBUS=$(abs_top_builddir)/nimbus$(EXEEXT) POVRAY=$(POVRAY) \
		NB_COMPAT_OUT=$(abs_top_builddir)/tests/out/compat \
		sh $(top_srcdir)/docs/compatibility.sh
.PHONY: compatibility

# Renders the study sheets of docs/studies/ (the README's gallery): each preset's scene over
# its two study parameters, the candle over its clock, five pattern studies (a few minutes).
studies: nimbus$(EXEEXT)
	NIMBUS=$(abs_top_builddir)/nimbus$(EXEEXT) sh $(top_srcdir)/docs/studies.sh
.PHONY: studies
