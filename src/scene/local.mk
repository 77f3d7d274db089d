# scene: the plain scene structures, shapes and CSG, and the bounding hierarchy.
libnimbus_core_la_SOURCES += src/scene/scene.c src/scene/object.c src/scene/build.c \
	src/scene/camera.c \
	src/scene/shape.c src/scene/sphere.c src/scene/box.c src/scene/plane.c \
	src/scene/cone.c src/scene/disc.c src/scene/torus.c src/scene/csg.c \
	src/scene/bvh.c src/scene/polysolve.c src/scene/quadric.c \
	src/scene/polygon.c src/scene/prism.c src/scene/blob.c src/scene/blob_ray.c \
	src/scene/triangle.c src/scene/mesh.c src/scene/mesh_tree.c src/scene/isosurface.c \
	src/scene/glyph.c
libnimbus_core_la_SOURCES += src/scene/lathe.c src/scene/sor.c src/scene/bcyl.c \
	src/scene/poly.c src/scene/superellipsoid.c
libnimbus_core_la_SOURCES += src/scene/mesh_camera.c
noinst_HEADERS += src/scene/mesh_camera.h
libnimbus_core_la_SOURCES += src/scene/julia.c src/scene/julia_math.c
noinst_HEADERS += src/scene/julia.h
libnimbus_core_la_SOURCES += src/scene/sphere_sweep.c src/scene/ovus.c \
	src/scene/parametric.c
libnimbus_core_la_SOURCES += src/scene/hfield.c src/scene/hfield_ray.c
noinst_HEADERS += src/scene/hfield.h
libnimbus_core_la_SOURCES += src/scene/bicubic.c src/scene/uv.c
libnimbus_core_la_SOURCES += src/scene/povbox.c
check_PROGRAMS += tests/test_povbox
TESTS += tests/test_povbox
tests_test_povbox_LDADD = $(TEST_LIBS)
noinst_HEADERS += src/scene/bicubic.h
noinst_HEADERS += src/scene/scene.h src/scene/camera.h src/scene/shape.h src/scene/shape_int.h \
	src/scene/polysolve.h src/scene/blob.h src/scene/mesh_int.h \
	src/scene/glyph.h
EXTRA_DIST += src/scene/README

check_PROGRAMS += tests/test_shapes tests/test_csg tests/test_bvh tests/test_build
TESTS += tests/test_shapes tests/test_csg tests/test_bvh tests/test_build
check_PROGRAMS += tests/test_blob
TESTS += tests/test_blob
tests_test_blob_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_mesh
TESTS += tests/test_mesh
tests_test_mesh_LDADD = $(TEST_LIBS)
tests_test_shapes_LDADD = $(TEST_LIBS)
tests_test_csg_LDADD = $(TEST_LIBS)
tests_test_bvh_LDADD = $(TEST_LIBS)
tests_test_build_LDADD = $(TEST_LIBS)
# The same tests with the SSE2 paths compiled out (SCALAR_SOURCES, Makefile.am).
check_PROGRAMS += tests/test_bvh_scalar
TESTS += tests/test_bvh_scalar
tests_test_bvh_scalar_SOURCES = tests/test_bvh.c $(SCALAR_SOURCES)
tests_test_bvh_scalar_CFLAGS = $(SCALAR_CFLAGS)
tests_test_bvh_scalar_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_isosurface
TESTS += tests/test_isosurface
tests_test_isosurface_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_lathe
TESTS += tests/test_lathe
tests_test_lathe_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_glyph
TESTS += tests/test_glyph
tests_test_glyph_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_poly
TESTS += tests/test_poly
tests_test_poly_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_julia
TESTS += tests/test_julia
tests_test_julia_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_sphere_sweep
TESTS += tests/test_sphere_sweep
tests_test_sphere_sweep_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_parametric
TESTS += tests/test_parametric
tests_test_parametric_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_hfield
TESTS += tests/test_hfield
tests_test_hfield_LDADD = $(TEST_LIBS)
check_PROGRAMS += tests/test_bicubic
TESTS += tests/test_bicubic
tests_test_bicubic_LDADD = $(TEST_LIBS)
libnimbus_core_la_SOURCES += src/scene/csg_hull.c src/scene/csg_planes.c
check_PROGRAMS += tests/test_csg_planes
TESTS += tests/test_csg_planes
tests_test_csg_planes_LDADD = $(TEST_LIBS)
