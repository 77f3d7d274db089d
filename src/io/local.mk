# io: image files (PNG as POV-Ray 3.7 writes them, OpenEXR, GIF through giflib) and atomic file writing.
libnimbus_core_la_SOURCES += src/io/image.c src/io/png.c src/io/exr.c src/io/atomic.c
noinst_HEADERS += src/io/atomic.h
libnimbus_core_la_SOURCES += src/io/gif.c src/io/jpeg.c
noinst_HEADERS += src/io/gif.h src/io/jpeg.h
libnimbus_core_la_SOURCES += src/io/bytes.c src/io/tga.c src/io/pnm.c src/io/hdr.c src/io/exr_rgba.c
noinst_HEADERS += src/io/bytes.h src/io/readers.h
# Volume files as dense data: NIfTI through libnifti2 and zlib, raw voxels, df3 output.
libnimbus_core_la_SOURCES += src/io/nifti.c src/io/raw.c src/io/volume_dense.c
noinst_HEADERS += src/io/volume_files.h
# The public volume writers (df3, NIfTI, raw, OpenVDB) over those formats and vdb.cpp.
libnimbus_core_la_SOURCES += src/io/volume_write.c
libnimbus_core_la_CFLAGS += $(NIFTI_CFLAGS)
libnimbus_core_la_LIBADD += $(NIFTI_LIBS)
EXTRA_DIST += src/io/README

check_PROGRAMS += tests/test_png tests/test_exr tests/test_gif tests/test_readers
TESTS += tests/test_png tests/test_exr tests/test_gif tests/test_readers
tests_test_readers_LDADD = $(TEST_LIBS)
# test_gif writes its GIFs with giflib's encoder.
tests_test_gif_CFLAGS = $(AM_CFLAGS) $(GIF_CFLAGS)
tests_test_gif_LDADD = $(TEST_LIBS) $(GIF_LIBS)
tests_test_png_LDADD = $(TEST_LIBS)
# test_exr also writes and inspects files with OpenEXRCore directly.
tests_test_exr_CFLAGS = $(AM_CFLAGS) $(OPENEXR_CFLAGS)
tests_test_exr_LDADD = $(TEST_LIBS) $(OPENEXR_LIBS)
EXTRA_DIST += tests/data/io/README tests/data/io/make-ref.sh tests/data/io/make-kinds.py \
	tests/data/io/ramp.pov tests/data/io/alpha.pov \
	tests/data/io/make-formats.py tests/data/io/make-jpeg.c \
	tests/data/io/ramp8.png tests/data/io/ramp16.png tests/data/io/ramp16_ag22.png \
	tests/data/io/ramp16_v36.png tests/data/io/ramp16_clip.png \
	tests/data/io/ramp16_fg18_ag22.png tests/data/io/alpha16_bt05.png \
	tests/data/io/alpha16_bt1.png tests/data/io/grey2.png tests/data/io/grey8.png \
	tests/data/io/greya16.png tests/data/io/palette.png tests/data/io/rgb16.png \
	tests/data/io/broken.png
# test_nifti runs tests/mknifti.py (nibabel) to write its files and to check the written ones.
check_PROGRAMS += tests/test_nifti tests/test_raw
TESTS += tests/test_nifti tests/test_raw
tests_test_nifti_CFLAGS = $(AM_CFLAGS) $(NIFTI_CFLAGS)
tests_test_nifti_LDADD = $(TEST_LIBS) $(NIFTI_LIBS)
tests_test_raw_CFLAGS = $(AM_CFLAGS) $(NIFTI_CFLAGS)
tests_test_raw_LDADD = $(TEST_LIBS) $(NIFTI_LIBS)
EXTRA_DIST += tests/mknifti.py
# OpenVDB files (the library's one C++ file, behind vdb.h's C interface).
libnimbus_core_la_SOURCES += src/io/vdb.cpp
noinst_HEADERS += src/io/vdb.h
libnimbus_core_la_CXXFLAGS = $(AM_CXXFLAGS) -std=c++17
# C programs linking the convenience library need the C++ runtime named.
libnimbus_core_la_LIBADD += $(OPENVDB_LIBS)
# Linked as C: with the C++ tag libtool would drop -lstdc++ from the dependencies that the
# C programs linking this convenience library inherit.
libnimbus_core_la_LINK = $(LIBTOOL) $(AM_V_lt) --tag=CC $(AM_LIBTOOLFLAGS) $(LIBTOOLFLAGS) \
	--mode=link $(CCLD) $(libnimbus_core_la_CFLAGS) $(CFLAGS) $(libnimbus_core_la_LDFLAGS) \
	$(LDFLAGS) -o $@
libnimbus_la_LDFLAGS += -Wl,--version-script=$(top_srcdir)/src/io/exports.map
EXTRA_DIST += src/io/exports.map
# OpenVDB's templates make vdb.cpp the slowest file to build (about 150 s and 3.6 GB with
# -g); line tables alone (-g1) cut that by a third. GNU make's target-specific variable,
# because the user's CXXFLAGS come last on the command line.
nb_vdb_object = src/io/libnimbus_core_la-vdb.lo
$(nb_vdb_object): CXXFLAGS += -g1
