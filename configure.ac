AC_PREREQ([2.69])
AC_INIT([nimbus], [0.1.0], [], [nimbus])
AC_CONFIG_SRCDIR([src/cli/main.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_REQUIRE_AUX_FILE([tap-driver.sh])
AM_INIT_AUTOMAKE([1.16 foreign subdir-objects -Wall -Werror -Wno-portability parallel-tests])
AM_SILENT_RULES([yes])
# -O3 unless the user chose: the renderer's inner loops (noise, interpolation, the slab tests)
# gain 3-8% fewer instructions, and with -ffp-contract=off below the images are the same bits.
# (Before AM_PROG_AR and LT_INIT, which run the compiler checks.)
: ${CFLAGS="-g -O3"}
AM_PROG_AR
LT_INIT([disable-static])
AC_PROG_CC
AC_PROG_CXX
AC_PROG_AWK
PKG_PROG_PKG_CONFIG

AC_CHECK_LIB([m], [sqrt])
AC_SEARCH_LIBS([pthread_create], [pthread])

PKG_CHECK_MODULES([SPNG], [spng])
# giflib decodes GIF (and POV-Ray's pot) height fields.
PKG_CHECK_MODULES([GIF], [libgif])
# libjpeg (libjpeg62-turbo) decodes JPEG height fields.
PKG_CHECK_MODULES([JPEG], [libjpeg])
# cairo draws the command line's annotated images (compare's heat maps and their scales);
# its text goes through fontconfig, which the command shuts down at exit (no leak reports).
PKG_CHECK_MODULES([CAIRO], [cairo])
PKG_CHECK_MODULES([FONTCONFIG], [fontconfig])
PKG_CHECK_MODULES([FREETYPE], [freetype2])
PKG_CHECK_MODULES([OPENEXR], [OpenEXR >= 3.1], [have_openexr=yes], [have_openexr=no])
AS_IF([test "x$have_openexr" = xyes], [
  AC_DEFINE([HAVE_OPENEXR], [1], [Define to 1 if the OpenEXR C API is available.])
  # Only the C core is needed; pkg-config's OpenEXR lists the C++ libraries too.
  OPENEXR_LIBS="-lOpenEXRCore-3_1"
  OPENEXR_CFLAGS=`$PKG_CONFIG --cflags-only-I OpenEXR`
])
AM_CONDITIONAL([HAVE_OPENEXR], [test "x$have_openexr" = xyes])
# libnifti2 (with znzlib and zlib) reads NIfTI-1 and NIfTI-2 headers (src/io/nifti.c); zlib
# reads and writes the voxels of .nii and .nii.gz files. Required. Debian installs the
# headers under /usr/include/nifti; NIFTI_CFLAGS and NIFTI_LIBS override the defaults.
AC_ARG_VAR([NIFTI_CFLAGS], [C compiler flags for libnifti2 (default -I/usr/include/nifti)])
AC_ARG_VAR([NIFTI_LIBS], [linker flags for libnifti2 (default -lnifti2 -lznz -lz -lm)])
: ${NIFTI_CFLAGS="-I/usr/include/nifti"}
: ${NIFTI_LIBS="-lnifti2 -lznz -lz -lm"}
nb_save_CPPFLAGS=$CPPFLAGS
nb_save_LIBS=$LIBS
CPPFLAGS="$CPPFLAGS $NIFTI_CFLAGS"
LIBS="$NIFTI_LIBS $LIBS"
AC_CHECK_HEADERS([nifti2_io.h zlib.h], [],
  [AC_MSG_ERROR([libnifti2 or zlib headers not found (Debian: libnifti2-dev libznz-dev zlib1g-dev)])])
AC_MSG_CHECKING([for nifti_convert_n2hdr2nim in $NIFTI_LIBS])
AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <nifti2_io.h>
#include <zlib.h>]], [[nifti_2_header h; (void)nifti_convert_n2hdr2nim(h, 0); (void)gzopen("", "rb");]])],
  [AC_MSG_RESULT([yes])],
  [AC_MSG_RESULT([no]); AC_MSG_ERROR([cannot link libnifti2 (Debian: libnifti2-dev libznz-dev)])])
CPPFLAGS=$nb_save_CPPFLAGS
LIBS=$nb_save_LIBS

# GLM (headers only) for the C++ cross-check of the vector and matrix maths.
AC_LANG_PUSH([C++])
AC_CHECK_HEADER([glm/glm.hpp], [have_glm=yes], [have_glm=no])
AC_LANG_POP([C++])
AM_CONDITIONAL([HAVE_GLM], [test "x$have_glm" = xyes])

# OpenVDB reads .vdb files (src/io/vdb.cpp, C++17) and NanoVDB holds every volume in memory
# (sampled from C through PNanoVDB.h); both are required. OpenVDB needs TBB and Imath at link
# time (Imath's half tables).
AC_LANG_PUSH([C++])
nb_save_CXXFLAGS=$CXXFLAGS
CXXFLAGS="$CXXFLAGS -std=c++17"
AC_CHECK_HEADER([openvdb/openvdb.h], [], [AC_MSG_ERROR([OpenVDB headers not found (libopenvdb-dev)])])
AC_CHECK_HEADER([nanovdb/util/OpenToNanoVDB.h], [],
  [AC_MSG_ERROR([NanoVDB headers not found (libnanovdb-dev)])])
nb_save_LIBS=$LIBS
LIBS="-lopenvdb -ltbb -lImath-3_1 $LIBS"
AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <openvdb/openvdb.h>]], [[openvdb::initialize();]])],
  [], [AC_MSG_ERROR([cannot link with -lopenvdb -ltbb -lImath-3_1])])
LIBS=$nb_save_LIBS
CXXFLAGS=$nb_save_CXXFLAGS
AC_LANG_POP([C++])
AC_CHECK_HEADER([nanovdb/PNanoVDB.h], [], [AC_MSG_ERROR([PNanoVDB.h not found (libnanovdb-dev)])],
  [#define PNANOVDB_C])
# (-lstdc++: C programs link the library that holds the C++ code.)
OPENVDB_LIBS="-lopenvdb -ltbb -lImath-3_1 -lstdc++"
AC_SUBST([OPENVDB_LIBS])

AC_PATH_PROG([POVRAY], [povray], [])
AC_SUBST([POVRAY])

AC_ARG_ENABLE([werror], [AS_HELP_STRING([--enable-werror], [treat warnings as errors])],
  [], [enable_werror=no])
AC_ARG_ENABLE([sanitizers], [AS_HELP_STRING([--enable-sanitizers],
  [build with AddressSanitizer and UndefinedBehaviorSanitizer])], [], [enable_sanitizers=no])
AC_ARG_ENABLE([fuzzing], [AS_HELP_STRING([--enable-fuzzing],
  [build the libFuzzer harness in tests/fuzz (needs clang)])], [], [enable_fuzzing=no])
AM_CONDITIONAL([ENABLE_FUZZING], [test "x$enable_fuzzing" = xyes])

NB_WARN="-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wpointer-arith -Wvla -Wformat=2 -Wno-unused-parameter"
NB_CXXWARN="-Wall -Wextra -Wshadow"
AS_IF([test "x$enable_werror" = xyes], [NB_WARN="$NB_WARN -Werror"; NB_CXXWARN="$NB_CXXWARN -Werror"])
# Reproducible floating point: no FMA contraction, no -march=native.
NB_CFLAGS="-std=gnu11 -ffp-contract=off $NB_WARN"
NB_CXXFLAGS="-ffp-contract=off $NB_CXXWARN"
NB_LDFLAGS=""
# Calls inside the library may bind locally (and inline) instead of through the PLT; nothing
# interposes nimbus's own symbols.
nb_save_CFLAGS=$CFLAGS
CFLAGS="$CFLAGS -fno-semantic-interposition -Werror"
AC_COMPILE_IFELSE([AC_LANG_PROGRAM([], [])],
  [NB_CFLAGS="$NB_CFLAGS -fno-semantic-interposition"])
CFLAGS=$nb_save_CFLAGS
AS_IF([test "x$enable_sanitizers" = xyes], [
  NB_CFLAGS="$NB_CFLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer"
  NB_CXXFLAGS="$NB_CXXFLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer"
  NB_LDFLAGS="-fsanitize=address,undefined,float-cast-overflow"
])
AC_SUBST([NB_CFLAGS])
AC_SUBST([NB_CXXFLAGS])
AC_SUBST([NB_LDFLAGS])

AC_CONFIG_HEADERS([config.h])
AC_CONFIG_FILES([Makefile nimbus.pc])
AC_OUTPUT
