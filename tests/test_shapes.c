/* test_shapes.c: every primitive against analytic hits (t, point, normal), misses, rays
 * from inside, transformed versions, inside tests, agreement of inside tests with hit
 * parity, and bounds containing random surface points; quadrics, polygons and prisms
 * (every spline, both sweeps) with POV-Ray's conventions. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_isect_stack st;

/* ---- helpers ---- */

static struct nb_object obj(enum nb_shape_kind k)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = k;
	return o;
}

static struct nb_ray ray(double ox, double oy, double oz, double dx, double dy, double dz)
{
	struct nb_ray r = {nb_v3(ox, oy, oz), nb_v3(dx, dy, dz)};
	return r;
}

static int cmp_t(const void *a, const void *b)
{
	double x = ((const struct nb_isect *)a)->t, y = ((const struct nb_isect *)b)->t;
	return (x > y) - (x < y);
}

/* All hits of o along r, sorted by t, in st.v[0..n). */
static int hits(const struct nb_object *o, struct nb_ray r)
{
	st.n = 0;
	int n = nb_object_intersect(o, &r, INFINITY, &st);
	if (n > 0)
		qsort(st.v, (size_t)st.n, sizeof *st.v, cmp_t);
	return n;
}

static int near3(nb_vec3 a, nb_vec3 b, double tol)
{
	return fabs(a.x - b.x) <= tol && fabs(a.y - b.y) <= tol && fabs(a.z - b.z) <= tol;
}

/* Checks hit i: t, point on the ray, unit normal. */
static void check_hit(int i, double t, nb_vec3 n, const char *what)
{
	char buf[160];
	snprintf(buf, sizeof buf, "%s: hit %d at t", what, i);
	tap_near(st.v[i].t, t, 1e-9, buf);
	nb_vec3 got = nb_object_normal(&st.v[i]);
	if (!tap_ok(near3(got, n, 1e-9), "%s: hit %d normal", what, i))
		printf("# got <%g,%g,%g> want <%g,%g,%g>\n", got.x, got.y, got.z, n.x, n.y, n.z);
}

static void expect_count(const struct nb_object *o, struct nb_ray r, int want, const char *what)
{
	int n = hits(o, r);
	if (!tap_ok(n == want, "%s: %d hits", what, want))
		printf("# got %d\n", n);
}

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static double rnd(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }
static nb_vec3 rnd_unit(void)
{
	for (;;) {
		nb_vec3 v = nb_v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
		double l = nb_v3_len(v);
		if (l > 0.1 && l <= 1)
			return nb_v3_scale(v, 1.0 / l);
	}
}

/* A random affine transform: scale, rotate, translate. */
static void rnd_transform(struct nb_transform *t)
{
	struct nb_transform s, r, m;
	nb_transform_scale(&s, nb_v3(rnd_in(0.3, 2), rnd_in(0.3, 2), rnd_in(0.3, 2)));
	nb_transform_rotate(&r, nb_v3(rnd_in(-180, 180), rnd_in(-180, 180), rnd_in(-180, 180)));
	nb_transform_compose(&m, &s, &r);
	nb_transform_translate(&s, nb_v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1)));
	nb_transform_compose(t, &m, &s);
}

/* ---- spheres ---- */

static void test_sphere(void)
{
	struct nb_object s = obj(NB_SHAPE_SPHERE);
	s.u.sphere.center = nb_v3(0, 0, 5);
	s.u.sphere.radius = 1;
	expect_count(&s, ray(0, 0, 0, 0, 0, 1), 2, "sphere front");
	check_hit(0, 4, nb_v3(0, 0, -1), "sphere front");
	check_hit(1, 6, nb_v3(0, 0, 1), "sphere front");
	tap_ok(near3(st.v[0].p, nb_v3(0, 0, 4), 1e-12), "sphere: hit point on the surface");
	expect_count(&s, ray(0, 0, 0, 0, 1, 0), 0, "sphere miss");
	expect_count(&s, ray(0, 0, 10, 0, 0, 1), 0, "sphere behind");
	expect_count(&s, ray(0, 0, 5, 0, 0, 1), 1, "sphere from inside");
	check_hit(0, 1, nb_v3(0, 0, 1), "sphere from inside");
	/* Off-axis: x = 0.6 gives half chord 0.8. */
	expect_count(&s, ray(0.6, 0, 0, 0, 0, 1), 2, "sphere off axis");
	check_hit(0, 4.2, nb_v3(0.6, 0, -0.8), "sphere off axis");
	/* A non-unit direction: t is in the ray's own units. */
	expect_count(&s, ray(0, 0, 0, 0, 0, 2), 2, "sphere long direction");
	check_hit(0, 2, nb_v3(0, 0, -1), "sphere long direction");
	tap_ok(nb_object_inside(&s, nb_v3(0, 0, 5)), "sphere: centre inside");
	tap_ok(!nb_object_inside(&s, nb_v3(0, 0, 7)), "sphere: far point outside");
	tap_ok(!nb_object_inside(&s, nb_v3(0, 0, 4)), "sphere: surface not inside (strict)");
	s.inverse = 1;
	tap_ok(!nb_object_inside(&s, nb_v3(0, 0, 5)), "inverse sphere: centre outside");
	tap_ok(nb_object_inside(&s, nb_v3(0, 0, 7)), "inverse sphere: far point inside");
	tap_ok(!nb_object_inside(&s, nb_v3(0, 0, 4)), "inverse sphere: surface not inside");
	expect_count(&s, ray(0, 0, 0, 0, 0, 1), 2, "inverse sphere");
	check_hit(0, 4, nb_v3(0, 0, 1), "inverse sphere normal points in");

	struct nb_object z = obj(NB_SHAPE_SPHERE);
	z.u.sphere.center = nb_v3(0, 0, 5);
	expect_count(&z, ray(0, 0, 0, 0, 0, 1), 0, "zero-radius sphere");
	expect_count(&s, ray(0, 0, 0, 0, 0, 0), 0, "sphere, zero direction");
}

static void test_ellipsoid(void)
{
	struct nb_transform t;
	struct nb_object s = obj(NB_SHAPE_SPHERE);
	s.u.sphere.radius = 1;
	nb_transform_scale(&t, nb_v3(2, 1, 1));
	s.trans = &t;
	expect_count(&s, ray(-5, 0, 0, 1, 0, 0), 2, "ellipsoid along x");
	check_hit(0, 3, nb_v3(-1, 0, 0), "ellipsoid along x");
	check_hit(1, 7, nb_v3(1, 0, 0), "ellipsoid along x");
	/* x = 1: y = sqrt(1 - 1/4); normal along the gradient (x/4, y, 0). */
	double y = sqrt(0.75);
	expect_count(&s, ray(1, -5, 0, 0, 1, 0), 2, "ellipsoid along y");
	check_hit(0, 5 - y, nb_v3_norm(nb_v3(0.25, -y, 0)), "ellipsoid along y");
	tap_ok(nb_object_inside(&s, nb_v3(1.9, 0, 0)), "ellipsoid: <1.9,0,0> inside");
	tap_ok(!nb_object_inside(&s, nb_v3(0, 1.1, 0)), "ellipsoid: <0,1.1,0> outside");

	/* rotate <0,0,90> takes <3,0,0> to <0,3,0> (POV-Ray's sign). */
	struct nb_transform rot;
	nb_transform_rotate(&rot, nb_v3(0, 0, 90));
	struct nb_object r = obj(NB_SHAPE_SPHERE);
	r.u.sphere.center = nb_v3(3, 0, 0);
	r.u.sphere.radius = 1;
	r.trans = &rot;
	expect_count(&r, ray(0, 0, 0, 0, 1, 0), 2, "rotated sphere");
	check_hit(0, 2, nb_v3(0, -1, 0), "rotated sphere");
	check_hit(1, 4, nb_v3(0, 1, 0), "rotated sphere");
	/* Uniform scale 3 of a unit sphere at <1,0,0>: centre <3,0,0>, radius 3. */
	struct nb_transform sc;
	nb_transform_scale(&sc, nb_v3(3, 3, 3));
	struct nb_object u = obj(NB_SHAPE_SPHERE);
	u.u.sphere.center = nb_v3(1, 0, 0);
	u.u.sphere.radius = 1;
	u.trans = &sc;
	expect_count(&u, ray(3, 0, -10, 0, 0, 1), 2, "scaled sphere");
	check_hit(0, 7, nb_v3(0, 0, -1), "scaled sphere");
}

/* ---- boxes ---- */

static void test_box(void)
{
	struct nb_object b = obj(NB_SHAPE_BOX);
	b.u.box.lo = nb_v3(-1, -1, -1);
	b.u.box.hi = nb_v3(1, 1, 1);
	expect_count(&b, ray(0, 0, -5, 0, 0, 1), 2, "box front");
	check_hit(0, 4, nb_v3(0, 0, -1), "box front");
	check_hit(1, 6, nb_v3(0, 0, 1), "box front");
	expect_count(&b, ray(0, 0, 0, 1, 0, 0), 1, "box from inside");
	check_hit(0, 1, nb_v3(1, 0, 0), "box from inside");
	expect_count(&b, ray(0, 2, -5, 0, 0, 1), 0, "box parallel miss");
	expect_count(&b, ray(0, 0, 5, 0, 0, 1), 0, "box behind");
	expect_count(&b, ray(3, 0, -5, 0, 0, 1), 0, "box beside");
	/* On a face plane, parallel to it: POV-Ray counts the origin as within the slab. */
	expect_count(&b, ray(0, 1, -5, 0, 0, 1), 2, "box grazing a face");
	/* Through the edge x = -1, z = -1: the face met most head-on wins. */
	expect_count(&b, ray(-3, 0, -2, 1, 0, 0.5), 2, "box edge, mostly along x");
	check_hit(0, 2, nb_v3(-1, 0, 0), "box edge, mostly along x");
	expect_count(&b, ray(-2, 0, -3, 0.5, 0, 1), 2, "box edge, mostly along z");
	check_hit(0, 2, nb_v3(0, 0, -1), "box edge, mostly along z");
	tap_ok(nb_object_inside(&b, nb_v3(0.5, 0.5, 0.5)), "box: inside point");
	tap_ok(nb_object_inside(&b, nb_v3(1, 0, 0)), "box: surface counts as inside");
	tap_ok(!nb_object_inside(&b, nb_v3(1.01, 0, 0)), "box: outside point");
	b.inverse = 1;
	tap_ok(!nb_object_inside(&b, nb_v3(0.5, 0.5, 0.5)), "inverse box: inside point is out");
	expect_count(&b, ray(0, 0, -5, 0, 0, 1), 2, "inverse box");
	check_hit(0, 4, nb_v3(0, 0, 1), "inverse box normal points in");

	/* The unit cube turned 45 degrees about y is a diamond in xz. */
	struct nb_transform t;
	nb_transform_rotate(&t, nb_v3(0, 45, 0));
	struct nb_object r = obj(NB_SHAPE_BOX);
	r.u.box.lo = nb_v3(0, 0, 0);
	r.u.box.hi = nb_v3(1, 1, 1);
	r.trans = &t;
	double h = sqrt(0.5);
	expect_count(&r, ray(0.2, 0.5, -5, 0, 0, 1), 2, "rotated box");
	check_hit(0, 4.8, nb_v3(-h, 0, -h), "rotated box");
	check_hit(1, 5.2, nb_v3(-h, 0, h), "rotated box");
	tap_ok(nb_object_inside(&r, nb_v3(1.0, 0.5, 0)), "rotated box: inside point");
	tap_ok(!nb_object_inside(&r, nb_v3(0.2, 0.5, 0.3)), "rotated box: outside point");
	/* Scaled: the normal of a stretched face stays a unit axis. */
	struct nb_transform s;
	nb_transform_scale(&s, nb_v3(1, 3, 1));
	b.inverse = 0;
	b.trans = &s;
	expect_count(&b, ray(0, -5, 0, 0, 1, 0), 2, "scaled box");
	check_hit(0, 2, nb_v3(0, -1, 0), "scaled box");
}

/* ---- planes ---- */

static void test_plane(void)
{
	struct nb_object p = obj(NB_SHAPE_PLANE);
	p.u.plane.normal = nb_v3(0, 1, 0);
	p.u.plane.distance = -1;
	expect_count(&p, ray(0, 0, 0, 0, -1, 0), 1, "plane below");
	check_hit(0, 1, nb_v3(0, 1, 0), "plane below");
	expect_count(&p, ray(0, 0, 0, 0, 1, 0), 0, "plane, ray away");
	expect_count(&p, ray(0, 0, 0, 1, 0, 0), 0, "plane, parallel ray");
	expect_count(&p, ray(0, -3, 0, 0.6, 0.8, 0), 1, "plane from inside");
	check_hit(0, 2.5, nb_v3(0, 1, 0), "plane from inside");
	tap_ok(nb_object_inside(&p, nb_v3(5, -2, 3)), "plane: below is inside");
	tap_ok(!nb_object_inside(&p, nb_v3(0, 0, 0)), "plane: above is outside");
	tap_ok(nb_object_inside(&p, nb_v3(0, -1, 0)), "plane: on the plane is inside");
	p.inverse = 1;
	tap_ok(nb_object_inside(&p, nb_v3(0, 0, 0)), "inverse plane: above is inside");
	tap_ok(nb_object_inside(&p, nb_v3(0, -1, 0)), "inverse plane: on the plane inside too");
	tap_ok(!nb_object_inside(&p, nb_v3(0, -2, 0)), "inverse plane: below is outside");
	expect_count(&p, ray(0, 0, 0, 0, -1, 0), 1, "inverse plane");
	check_hit(0, 1, nb_v3(0, -1, 0), "inverse plane normal flipped");

	struct nb_transform t;
	nb_transform_rotate(&t, nb_v3(0, 0, -90)); /* y normal turns to +x */
	struct nb_object q = obj(NB_SHAPE_PLANE);
	q.u.plane.normal = nb_v3(0, 1, 0);
	q.u.plane.distance = 2;
	q.trans = &t;
	expect_count(&q, ray(0, 0, 0, 1, 0, 0), 1, "rotated plane");
	check_hit(0, 2, nb_v3(1, 0, 0), "rotated plane");
	nb_object_update_bbox(&q);
	tap_ok(isinf(q.bbox.hi.x) && isinf(q.bbox.lo.y), "plane: infinite bounds");
}

/* ---- cylinders and cones ---- */

static void test_cylinder(void)
{
	struct nb_object c = obj(NB_SHAPE_CYLINDER);
	c.u.cylinder.base = nb_v3(0, 0, 0);
	c.u.cylinder.cap = nb_v3(0, 2, 0);
	c.u.cylinder.radius = 1;
	expect_count(&c, ray(-5, 1, 0, 1, 0, 0), 2, "cylinder side");
	check_hit(0, 4, nb_v3(-1, 0, 0), "cylinder side");
	check_hit(1, 6, nb_v3(1, 0, 0), "cylinder side");
	expect_count(&c, ray(0.5, 5, 0, 0, -1, 0), 2, "cylinder caps");
	check_hit(0, 3, nb_v3(0, 1, 0), "cylinder caps");
	check_hit(1, 5, nb_v3(0, -1, 0), "cylinder caps");
	expect_count(&c, ray(2, 5, 0, 0, -1, 0), 0, "cylinder, parallel outside");
	expect_count(&c, ray(0, 1, 0, 0, 0, 1), 1, "cylinder from inside");
	check_hit(0, 1, nb_v3(0, 0, 1), "cylinder from inside");
	tap_ok(nb_object_inside(&c, nb_v3(0.5, 1, 0)), "cylinder: inside point");
	tap_ok(!nb_object_inside(&c, nb_v3(0, 2.1, 0)), "cylinder: above the cap");
	tap_ok(!nb_object_inside(&c, nb_v3(1.1, 1, 0)), "cylinder: beside");
	c.u.cylinder.open = 1;
	expect_count(&c, ray(0.5, 5, 0, 0, -1, 0), 0, "open cylinder: no caps");
	expect_count(&c, ray(-5, 1, 0, 1, 0, 0), 2, "open cylinder side");
	tap_ok(nb_object_inside(&c, nb_v3(0.5, 1, 0)), "open cylinder: still solid inside");
	c.u.cylinder.open = 0;

	/* Stretched and turned: base <0,0,0>, cap <0,0,1>, r 1, scaled <1,1,4>, then
	 * rotated so the axis is along +x. */
	struct nb_transform s, r, t;
	nb_transform_scale(&s, nb_v3(1, 1, 4));
	nb_transform_rotate(&r, nb_v3(0, 90, 0));
	nb_transform_compose(&t, &s, &r);
	struct nb_object k = obj(NB_SHAPE_CYLINDER);
	k.u.cylinder.cap = nb_v3(0, 0, 1);
	k.u.cylinder.radius = 1;
	k.trans = &t;
	expect_count(&k, ray(-5, 0, 0, 1, 0, 0), 2, "transformed cylinder caps");
	check_hit(0, 5, nb_v3(-1, 0, 0), "transformed cylinder caps");
	check_hit(1, 9, nb_v3(1, 0, 0), "transformed cylinder caps");
	expect_count(&k, ray(2, 5, 0, 0, -1, 0), 2, "transformed cylinder side");
	check_hit(0, 4, nb_v3(0, 1, 0), "transformed cylinder side");

	struct nb_object d = c;
	d.u.cylinder.cap = d.u.cylinder.base;
	expect_count(&d, ray(-5, 0, 0, 1, 0, 0), 0, "degenerate cylinder (no length)");
	d = c;
	d.u.cylinder.radius = 0;
	expect_count(&d, ray(0, 5, 0, 0, -1, 0), 0, "degenerate cylinder (no radius)");
	tap_ok(!nb_object_inside(&d, nb_v3(0, 1, 0)), "degenerate cylinder has no inside");
}

static void test_cone(void)
{
	/* Narrowing upwards: r = 1 - y/4 for 0 <= y <= 2 (cap smaller: ends swapped). */
	struct nb_object c = obj(NB_SHAPE_CONE);
	c.u.cone.base = nb_v3(0, 0, 0);
	c.u.cone.base_radius = 1;
	c.u.cone.cap = nb_v3(0, 2, 0);
	c.u.cone.cap_radius = 0.5;
	nb_vec3 side = nb_v3_norm(nb_v3(-1, 0.25, 0));
	expect_count(&c, ray(-5, 1, 0, 1, 0, 0), 2, "cone side");
	check_hit(0, 4.25, side, "cone side");
	check_hit(1, 5.75, nb_v3(-side.x, side.y, 0), "cone side");
	expect_count(&c, ray(0.2, 5, 0, 0, -1, 0), 2, "cone ends");
	check_hit(0, 3, nb_v3(0, 1, 0), "cone ends");
	check_hit(1, 5, nb_v3(0, -1, 0), "cone ends");
	/* Between the cap radius and the base radius from above: side, then base. */
	expect_count(&c, ray(0.75, 5, 0, 0, -1, 0), 2, "cone side from above");
	check_hit(0, 4, nb_v3_norm(nb_v3(1, 0.25, 0)), "cone side from above");
	tap_ok(nb_object_inside(&c, nb_v3(0.7, 1, 0)), "cone: inside point");
	tap_ok(!nb_object_inside(&c, nb_v3(0.8, 1, 0)), "cone: outside the slope");
	c.u.cone.open = 1;
	expect_count(&c, ray(0.2, 5, 0, 0, -1, 0), 0, "open cone: no ends");

	/* Pointed: apex at <0,1,0>, base radius 1 at the origin. */
	struct nb_object a = obj(NB_SHAPE_CONE);
	a.u.cone.base_radius = 1;
	a.u.cone.cap = nb_v3(0, 1, 0);
	expect_count(&a, ray(-5, 0.5, 0, 1, 0, 0), 2, "pointed cone");
	check_hit(0, 4.5, nb_v3_norm(nb_v3(-1, 1, 0)), "pointed cone");
	/* Equal radii: really a cylinder. */
	struct nb_object e = c;
	e.u.cone.open = 0;
	e.u.cone.cap_radius = 1;
	expect_count(&e, ray(-5, 1, 0, 1, 0, 0), 2, "cone with equal radii");
	check_hit(0, 4, nb_v3(-1, 0, 0), "cone with equal radii");
	struct nb_object z = a;
	z.u.cone.base_radius = 0;
	expect_count(&z, ray(-5, 0.5, 0, 1, 0, 0), 0, "cone with both radii zero");
}

/* ---- discs ---- */

static void test_disc(void)
{
	struct nb_object d = obj(NB_SHAPE_DISC);
	d.u.disc.normal = nb_v3(0, 2, 0); /* not unit on purpose */
	d.u.disc.radius = 1;
	d.u.disc.hole_radius = 0.5;
	expect_count(&d, ray(0.75, 5, 0, 0, -1, 0), 1, "disc ring");
	check_hit(0, 5, nb_v3(0, 1, 0), "disc ring");
	expect_count(&d, ray(0.25, 5, 0, 0, -1, 0), 0, "disc hole");
	expect_count(&d, ray(1.5, 5, 0, 0, -1, 0), 0, "disc outside");
	expect_count(&d, ray(-5, 0, 0, 1, 0, 0), 0, "disc, parallel ray");
	expect_count(&d, ray(0.75, -5, 0, 0, 1, 0), 1, "disc from below");
	check_hit(0, 5, nb_v3(0, 1, 0), "disc from below (normal unchanged)");
	tap_ok(nb_object_inside(&d, nb_v3(3, -1, 0)), "disc: below is inside");
	tap_ok(!nb_object_inside(&d, nb_v3(0, 1, 0)), "disc: above is outside");
	struct nb_transform t;
	nb_transform_translate(&t, nb_v3(0, 0, 3));
	d.trans = &t;
	d.u.disc.normal = nb_v3(0, 0, -1);
	d.u.disc.hole_radius = 0;
	expect_count(&d, ray(0.1, 0.1, 0, 0, 0, 1), 1, "translated disc");
	check_hit(0, 3, nb_v3(0, 0, -1), "translated disc");
}

/* ---- tori ---- */

static void test_torus(void)
{
	for (int sturm = 0; sturm < 2; sturm++) {
		const char *name = sturm ? "torus (sturm)" : "torus";
		char what[64];
		struct nb_object t = obj(NB_SHAPE_TORUS);
		t.u.torus.major = 2;
		t.u.torus.minor = 0.5;
		t.u.torus.sturm = sturm;
		snprintf(what, sizeof what, "%s along x", name);
		expect_count(&t, ray(-5, 0, 0, 1, 0, 0), 4, what);
		check_hit(0, 2.5, nb_v3(-1, 0, 0), what);
		check_hit(1, 3.5, nb_v3(1, 0, 0), what);
		check_hit(2, 6.5, nb_v3(-1, 0, 0), what);
		check_hit(3, 7.5, nb_v3(1, 0, 0), what);
		snprintf(what, sizeof what, "%s from above", name);
		expect_count(&t, ray(2, 5, 0, 0, -1, 0), 2, what);
		check_hit(0, 4.5, nb_v3(0, 1, 0), what);
		check_hit(1, 5.5, nb_v3(0, -1, 0), what);
		snprintf(what, sizeof what, "%s through the hole", name);
		expect_count(&t, ray(0, 5, 0, 0, -1, 0), 0, what);
		snprintf(what, sizeof what, "%s from far away", name);
		expect_count(&t, ray(-1000, 0, 0, 1, 0, 0), 4, what);
		check_hit(0, 997.5, nb_v3(-1, 0, 0), what);
		/* Along z from the tube's core: out where sqrt(4 + z^2) - 2 = 0.5. Sturm brackets
		 * roots in [0, 1e7] and stops after 50 halvings (POV-Ray's limits): ~1e-8. */
		snprintf(what, sizeof what, "%s from inside the tube", name);
		expect_count(&t, ray(2, 0, 0, 0, 0, 1), 1, what);
		tap_near(st.v[0].t, 1.5, sturm ? 2e-8 : 1e-9, what);
		tap_ok(near3(nb_object_normal(&st.v[0]), nb_v3(0.8, 0, 0.6), 1e-8), "%s: normal", what);
	}
	struct nb_object t = obj(NB_SHAPE_TORUS);
	t.u.torus.major = 2;
	t.u.torus.minor = 0.5;
	tap_ok(nb_object_inside(&t, nb_v3(0, 0, 2.2)), "torus: in the tube");
	tap_ok(!nb_object_inside(&t, nb_v3(0, 0, 0)), "torus: the hole is outside");
	/* Turned into the xy plane. */
	struct nb_transform r;
	nb_transform_rotate(&r, nb_v3(90, 0, 0));
	t.trans = &r;
	expect_count(&t, ray(0, -5, 0, 0, 1, 0), 4, "rotated torus");
	check_hit(0, 2.5, nb_v3(0, -1, 0), "rotated torus");
	/* Grazing the top of the tube: whatever the solver keeps must be finite. */
	t.trans = NULL;
	int n = hits(&t, ray(-5, 0.5, 0, 1, 0, 0)), finite = 1;
	for (int i = 0; i < n; i++)
		finite &= isfinite(st.v[i].t) && st.v[i].t > 0;
	tap_ok(n >= 0 && finite, "torus: grazing ray gives finite hits (%d)", n);
}

/* ---- properties over random rays ---- */

/* Random closed primitives, half of them transformed. */
static struct nb_transform ptrans[8];

static struct nb_object random_primitive(int i)
{
	struct nb_object o;
	switch (i % 6) {
	case 0:
		o = obj(NB_SHAPE_SPHERE);
		o.u.sphere.center = nb_v3(rnd_in(-0.5, 0.5), 0, 0);
		o.u.sphere.radius = rnd_in(0.5, 1.5);
		break;
	case 1:
		o = obj(NB_SHAPE_BOX);
		o.u.box.lo = nb_v3(-rnd_in(0.2, 1), -rnd_in(0.2, 1), -rnd_in(0.2, 1));
		o.u.box.hi = nb_v3(rnd_in(0.2, 1), rnd_in(0.2, 1), rnd_in(0.2, 1));
		break;
	case 2:
		o = obj(NB_SHAPE_CYLINDER);
		o.u.cylinder.base = nb_v3(rnd_in(-1, 0), rnd_in(-1, 0), 0);
		o.u.cylinder.cap = nb_v3(rnd_in(0, 1), rnd_in(0, 1), rnd_in(-1, 1));
		o.u.cylinder.radius = rnd_in(0.2, 1);
		break;
	case 3:
		o = obj(NB_SHAPE_CONE);
		o.u.cone.base = nb_v3(0, -1, 0);
		o.u.cone.cap = nb_v3(rnd_in(-0.5, 0.5), 1, 0);
		o.u.cone.base_radius = rnd_in(0, 1);
		o.u.cone.cap_radius = rnd_in(0, 1);
		break;
	case 4:
		o = obj(NB_SHAPE_TORUS);
		o.u.torus.major = rnd_in(0.6, 1.5);
		o.u.torus.minor = rnd_in(0.1, 0.5);
		o.u.torus.sturm = i & 1;
		break;
	default:
		o = obj(NB_SHAPE_DISC);
		o.u.disc.center = nb_v3(0, rnd_in(-0.5, 0.5), 0);
		o.u.disc.normal = rnd_unit();
		o.u.disc.radius = rnd_in(0.5, 1.5);
		o.u.disc.hole_radius = rnd_in(0, 0.4);
		break;
	}
	if (i & 2) {
		rnd_transform(&ptrans[i % 8]);
		o.trans = &ptrans[i % 8];
	}
	return o;
}

static double scale_of(const struct nb_object *o)
{
	if (!o->trans)
		return 1.0;
	double s = 0;
	for (int k = 0; k < 3; k++)
		for (int j = 0; j < 3; j++)
			s = fmax(s, fabs(o->trans->m[k][j]));
	return s;
}

/* Every hit lies on the ray, inside the bounds, and its normal is unit. */
static void test_bounds_and_points(void)
{
	int bad_box = 0, bad_point = 0, bad_normal = 0, total = 0;
	for (int i = 0; i < 240; i++) {
		struct nb_object o = random_primitive(i);
		nb_object_update_bbox(&o);
		for (int k = 0; k < 40; k++) {
			nb_vec3 from = nb_v3_scale(rnd_unit(), 6.0);
			nb_vec3 to = nb_v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
			struct nb_ray r = {from, nb_v3_norm(nb_v3_sub(to, from))};
			int n = hits(&o, r);
			for (int h = 0; h < n; h++) {
				nb_vec3 p = st.v[h].p;
				total++;
				double e = 1e-9 * (1 + scale_of(&o));
				if (p.x < o.bbox.lo.x - e || p.x > o.bbox.hi.x + e || p.y < o.bbox.lo.y - e ||
				    p.y > o.bbox.hi.y + e || p.z < o.bbox.lo.z - e || p.z > o.bbox.hi.z + e)
					bad_box++;
				if (!near3(p, nb_ray_at(&r, st.v[h].t), 1e-12))
					bad_point++;
				if (fabs(nb_v3_len(nb_object_normal(&st.v[h])) - 1) > 1e-12)
					bad_normal++;
			}
		}
	}
	tap_ok(total > 5000, "random primitives: %d surface points sampled", total);
	tap_ok(bad_box == 0, "random primitives: every hit inside the bounds (%d outside)", bad_box);
	tap_ok(bad_point == 0, "random primitives: hit points lie on the ray (%d off)", bad_point);
	tap_ok(bad_normal == 0, "random primitives: unit normals (%d not)", bad_normal);
}

/* Along a line from far outside, crossings of a closed primitive alternate outside, inside,
 * outside...: the inside test must agree, and normals face the ray when entering. */
static void test_parity(void)
{
	int bad_inside = 0, bad_normal = 0, lines = 0;
	for (int i = 0; i < 300; i++) {
		struct nb_object o = random_primitive(i);
		if (o.kind == NB_SHAPE_DISC)
			continue; /* not closed */
		for (int k = 0; k < 30; k++) {
			nb_vec3 from = nb_v3_scale(rnd_unit(), 12.0);
			nb_vec3 to = nb_v3(rnd_in(-0.7, 0.7), rnd_in(-0.7, 0.7), rnd_in(-0.7, 0.7));
			struct nb_ray r = {from, nb_v3_norm(nb_v3_sub(to, from))};
			int n = hits(&o, r);
			if (n < 2)
				continue;
			lines++;
			int in = 0;
			for (int h = 0; h < n; h++) {
				in = !in;
				/* Skip crossings too close together to probe between. */
				double next = h + 1 < n ? st.v[h + 1].t : st.v[h].t + 1.0;
				if (next - st.v[h].t < 1e-6)
					continue;
				nb_vec3 mid = nb_ray_at(&r, 0.5 * (st.v[h].t + next));
				if (nb_object_inside(&o, mid) != in)
					bad_inside++;
				double dn = nb_v3_dot(nb_object_normal(&st.v[h]), r.d);
				if (in ? dn > 1e-9 : dn < -1e-9)
					bad_normal++;
			}
		}
	}
	tap_ok(lines > 2000, "parity: %d lines through closed primitives", lines);
	tap_ok(bad_inside == 0, "parity: inside tests agree with crossings (%d disagree)", bad_inside);
	tap_ok(bad_normal == 0, "parity: normals point out of the solid (%d wrong)", bad_normal);
}

/* Degenerate shapes and axis-parallel rays from face planes: never a NaN or an infinite
 * hit, never a non-finite normal. */
static void test_degenerate(void)
{
	struct nb_object d[10];
	for (int i = 0; i < 10; i++)
		d[i] = obj(NB_SHAPE_SPHERE);
	d[1] = obj(NB_SHAPE_BOX); /* flat box */
	d[1].u.box.lo = nb_v3(-1, 0, -1);
	d[1].u.box.hi = nb_v3(1, 0, 1);
	d[2] = obj(NB_SHAPE_CYLINDER); /* zero length */
	d[2].u.cylinder.radius = 1;
	d[3] = obj(NB_SHAPE_CONE); /* apex only */
	d[3].u.cone.cap = nb_v3(0, 1, 0);
	d[4] = obj(NB_SHAPE_TORUS); /* no tube */
	d[4].u.torus.major = 1;
	d[5] = obj(NB_SHAPE_TORUS); /* no hole: a spindle torus */
	d[5].u.torus.minor = 1;
	d[6] = obj(NB_SHAPE_DISC); /* zero normal, zero radius */
	d[7] = obj(NB_SHAPE_PLANE); /* zero normal */
	d[8] = obj(NB_SHAPE_BOX); /* a point */
	d[9] = obj(NB_SHAPE_CONE); /* nearly a cylinder */
	d[9].u.cone.cap = nb_v3(0, 1, 0);
	d[9].u.cone.base_radius = 1;
	d[9].u.cone.cap_radius = 1 + 1e-12;
	int bad = 0, total = 0;
	double coords[5] = {-1, 0, 1, 0.5, 2};
	for (int i = 0; i < 10; i++) {
		nb_object_update_bbox(&d[i]);
		bad += !(d[i].bbox.lo.x == d[i].bbox.lo.x && d[i].bbox.hi.z == d[i].bbox.hi.z);
		for (int a = 0; a < 125; a++)
			for (int axis = 0; axis < 6; axis++) {
				nb_vec3 o = nb_v3(coords[a % 5], coords[a / 5 % 5], coords[a / 25]);
				nb_vec3 dir = nb_v3(0, 0, 0);
				double sgn = axis & 1 ? -1 : 1;
				if (axis / 2 == 0)
					dir.x = sgn;
				else if (axis / 2 == 1)
					dir.y = sgn;
				else
					dir.z = sgn;
				struct nb_ray r = {nb_v3_sub(o, nb_v3_scale(dir, 5)), dir};
				int n = hits(&d[i], r);
				for (int h = 0; h < n; h++) {
					nb_vec3 nn = nb_object_normal(&st.v[h]);
					total++;
					bad += !isfinite(st.v[h].t) || !isfinite(nn.x) || !isfinite(nn.y) ||
					       !isfinite(nn.z);
				}
				(void)nb_object_inside(&d[i], o);
			}
	}
	tap_ok(bad == 0, "degenerate shapes, axis rays: %d hits, all finite (%d bad)", total, bad);
}

static void test_stack(void)
{
	struct nb_isect_stack s;
	nb_isect_stack_init(&s);
	struct nb_isect h = {0};
	int ok = 1;
	for (int i = 0; i < 1000; i++) {
		h.t = i;
		ok &= nb_isect_stack_push(&s, &h) == 0;
	}
	tap_ok(ok && s.n == 1000 && s.v[999].t == 999, "stack grows to 1000 entries");
	nb_isect_stack_release(&s);
	tap_ok(s.v == NULL && s.n == 0, "stack released");
}


/* ---- quadric, polygon, prism ---- */

static struct nb_object quadric(nb_vec3 sq, nb_vec3 mixed, nb_vec3 lin, double k)
{
	struct nb_object q = obj(NB_SHAPE_QUADRIC);
	q.u.quadric.sq = sq;
	q.u.quadric.mixed = mixed;
	q.u.quadric.lin = lin;
	q.u.quadric.k = k;
	return q;
}

static void test_quadric(void)
{
	/* The unit sphere x^2 + y^2 + z^2 - 1 = 0. */
	struct nb_object q = quadric(nb_v3(1, 1, 1), nb_v3(0, 0, 0), nb_v3(0, 0, 0), -1);
	expect_count(&q, ray(0, 0, -5, 0, 0, 1), 2, "quadric sphere");
	check_hit(0, 4, nb_v3(0, 0, -1), "quadric sphere");
	check_hit(1, 6, nb_v3(0, 0, 1), "quadric sphere");
	expect_count(&q, ray(0, 1.5, -5, 0, 0, 1), 0, "quadric sphere miss");
	expect_count(&q, ray(1, 0, -5, 0, 0, 1), 0, "quadric sphere tangent (discriminant 0 misses)");
	tap_ok(nb_object_inside(&q, nb_v3(0, 0, 0)), "quadric: centre inside");
	tap_ok(nb_object_inside(&q, nb_v3(0, 0, 1)), "quadric: surface inside (f <= 0)");
	tap_ok(!nb_object_inside(&q, nb_v3(0, 0, 1.01)), "quadric: outside");
	q.inverse = 1;
	tap_ok(nb_object_inside(&q, nb_v3(0, 0, 1)), "inverse quadric: surface inside too (f >= 0)");
	tap_ok(!nb_object_inside(&q, nb_v3(0, 0, 0)), "inverse quadric: centre outside");
	expect_count(&q, ray(0, 0, -5, 0, 0, 1), 2, "inverse quadric");
	check_hit(0, 4, nb_v3(0, 0, 1), "inverse quadric normal points in");

	/* shapes_old.inc's Cylinder_Y, x^2 + z^2 - 1: a ray along the axis has no quadratic
	 * and no linear term: no hit, and it is inside. */
	struct nb_object c = quadric(nb_v3(1, 0, 1), nb_v3(0, 0, 0), nb_v3(0, 0, 0), -1);
	expect_count(&c, ray(0, -5, 0, 0, 1, 0), 0, "quadric cylinder along its axis");
	tap_ok(nb_object_inside(&c, nb_v3(0, 100, 0.5)), "quadric cylinder: infinite inside");
	expect_count(&c, ray(-5, 3, 0, 1, 0, 0), 2, "quadric cylinder across");
	check_hit(0, 4, nb_v3(-1, 0, 0), "quadric cylinder across");
	check_hit(1, 6, nb_v3(1, 0, 0), "quadric cylinder across");
	nb_object_update_bbox(&c);
	tap_ok(nb_bbox_is_infinite(c.bbox), "quadric: unbounded unless clipped");

	/* A linear quadric (the plane y = 0): the equation along the ray is linear. */
	struct nb_object pl = quadric(nb_v3(0, 0, 0), nb_v3(0, 0, 0), nb_v3(0, 1, 0), 0);
	expect_count(&pl, ray(0.3, 5, 0, 0, -1, 0), 1, "linear quadric");
	check_hit(0, 5, nb_v3(0, 1, 0), "linear quadric");

	/* The mixed term: xy - 1 = 0 meets the diagonal at (1, 1). */
	struct nb_object h = quadric(nb_v3(0, 0, 0), nb_v3(1, 0, 0), nb_v3(0, 0, 0), -1);
	double r2 = sqrt(0.5);
	expect_count(&h, ray(0, 0, 0, r2, r2, 0), 1, "quadric xy = 1");
	check_hit(0, sqrt(2.0), nb_v3(r2, r2, 0), "quadric xy = 1");

	/* Transformed: the sphere scaled by 2 and moved to z = 10. */
	struct nb_transform t, a, b;
	nb_transform_scale(&a, nb_v3(2, 2, 2));
	nb_transform_translate(&b, nb_v3(0, 0, 10));
	nb_transform_compose(&t, &a, &b);
	q.inverse = 0;
	q.trans = &t;
	expect_count(&q, ray(0, 0, 0, 0, 0, 1), 2, "transformed quadric");
	check_hit(0, 8, nb_v3(0, 0, -1), "transformed quadric");
	check_hit(1, 12, nb_v3(0, 0, 1), "transformed quadric");
}

static void test_polygon(void)
{
	/* A 2x2 square with a 1x1 square hole, each closed by repeating its first point. */
	static double pts[10][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0},
				    {0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}, {0.5, 0.5}};
	struct nb_object o = obj(NB_SHAPE_POLYGON);
	o.u.polygon.pts = pts;
	o.u.polygon.n = 10;
	expect_count(&o, ray(0.25, 0.25, -1, 0, 0, 1), 1, "polygon");
	check_hit(0, 1, nb_v3(0, 0, 1), "polygon");
	expect_count(&o, ray(0.25, 0.25, 1, 0, 0, -1), 1, "polygon from behind");
	check_hit(0, 1, nb_v3(0, 0, 1), "polygon normal is +z from either side");
	expect_count(&o, ray(1, 1, -1, 0, 0, 1), 0, "polygon: the hole");
	expect_count(&o, ray(3, 1, -1, 0, 0, 1), 0, "polygon: outside");
	expect_count(&o, ray(-1, 1, 0, 1, 0, 0), 0, "polygon: ray in its plane");
	tap_ok(!nb_object_inside(&o, nb_v3(0.25, 0.25, 0)), "polygon: never inside");
	o.inverse = 1;
	tap_ok(!nb_object_inside(&o, nb_v3(0.25, 0.25, 0)), "inverse polygon: never inside");
	tap_ok(nb_polygon_contains((const double (*)[2])pts, 10, 1.75, 1.0) &&
	       !nb_polygon_contains((const double (*)[2])pts, 10, 1.25, 1.0),
	       "polygon: even-odd rule across the hole");
	o.inverse = 0;
	struct nb_transform t;
	nb_transform_rotate(&t, nb_v3(90, 0, 0)); /* the square now lies in the xz plane */
	o.trans = &t;
	expect_count(&o, ray(0.25, 5, 0.25, 0, -1, 0), 1, "rotated polygon");
	nb_vec3 n = nb_object_normal(&st.v[0]);
	tap_ok(fabs(fabs(n.y) - 1) < 1e-12, "rotated polygon: normal along y");
	nb_object_update_bbox(&o);
	tap_ok(o.bbox.hi.y - o.bbox.lo.y >= 2e-3 - 1e-12 && o.bbox.hi.x >= 2 - 1e-9,
	       "polygon bbox: points, flat axis widened by SMALL_TOLERANCE");
}

static struct nb_arena arena;

static struct nb_object prism(int spline, int sweep, double h1, double h2, double (*pts)[2], int n)
{
	struct nb_object o = obj(NB_SHAPE_PRISM);
	const char *msg;
	o.u.prism.spline = spline;
	o.u.prism.sweep = sweep;
	o.u.prism.height1 = h1;
	o.u.prism.height2 = h2;
	o.u.prism.pts = pts;
	o.u.prism.n = n;
	if (nb_prism_setup(&o, &arena, 0, &msg) != 0)
		tap_ok(0, "prism setup: %s", msg);
	return o;
}

/* Hit counts along random lines agree with inside tests between them. */
static void prism_parity(const struct nb_object *o, const char *what)
{
	int bad = 0, lines = 0;
	for (int k = 0; k < 400; k++) {
		nb_vec3 from = nb_v3_scale(rnd_unit(), 8.0);
		nb_vec3 to = nb_v3(rnd_in(-1, 1), rnd_in(0, 1), rnd_in(-1, 1));
		struct nb_ray r = {from, nb_v3_norm(nb_v3_sub(to, from))};
		int n = hits(o, r);
		if (n < 2)
			continue;
		lines++;
		for (int h = 0; h + 1 < n; h++) {
			if (st.v[h + 1].t - st.v[h].t < 1e-6)
				continue;
			nb_vec3 mid = nb_ray_at(&r, 0.5 * (st.v[h].t + st.v[h + 1].t));
			if (nb_object_inside(o, mid) != !(h & 1))
				bad++;
		}
	}
	if (!tap_ok(bad == 0 && lines > 20, "%s: inside agrees with hit parity", what))
		printf("# %d disagreements on %d lines\n", bad, lines);
}

static void test_prism(void)
{
	static double square[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
	struct nb_object o = prism(0, 0, 0, 1, square, 5);
	expect_count(&o, ray(-1, 0.5, 0.5, 1, 0, 0), 2, "linear prism through its sides");
	check_hit(0, 1, nb_v3(-1, 0, 0), "linear prism side x = 0");
	check_hit(1, 2, nb_v3(1, 0, 0), "linear prism side x = 1");
	expect_count(&o, ray(0.5, 5, 0.25, 0, -1, 0), 2, "linear prism through its caps");
	/* POV-Ray's cap and base normals are both +y. */
	check_hit(0, 4, nb_v3(0, 1, 0), "linear prism cap");
	check_hit(1, 5, nb_v3(0, 1, 0), "linear prism base (normal +y as POV-Ray's)");
	tap_ok(nb_object_inside(&o, nb_v3(0.5, 0.5, 0.5)) && nb_object_inside(&o, nb_v3(0.5, 0, 0.5)) &&
	       !nb_object_inside(&o, nb_v3(0.5, 1, 0.5)) && !nb_object_inside(&o, nb_v3(1.5, 0.5, 0.5)),
	       "linear prism inside: height1 <= y < height2, inside the curve");
	o.u.prism.open = 1;
	expect_count(&o, ray(0.5, 5, 0.25, 0, -1, 0), 0, "open prism: no caps");
	o.u.prism.open = 0;
	o.inverse = 1;
	tap_ok(!nb_object_inside(&o, nb_v3(0.5, 0.5, 0.5)) && nb_object_inside(&o, nb_v3(2, 0.5, 0.5)),
	       "inverse prism inside");
	o.inverse = 0;
	prism_parity(&o, "linear prism");

	/* Conic sweep: at height y the curve is scaled by y (a pyramid, apex at the origin). */
	static double sq2[5][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {1, 1}};
	struct nb_object c = prism(0, 1, 0, 1, sq2, 5);
	expect_count(&c, ray(-5, 0.5, 0, 1, 0, 0), 2, "conic prism sides");
	double r2 = sqrt(0.5);
	check_hit(0, 4.5, nb_v3(-r2, -r2, 0), "conic prism side x = -y");
	check_hit(1, 5.5, nb_v3(r2, -r2, 0), "conic prism side x = y");
	expect_count(&c, ray(0, 5, 0.2, 0, -1, 0), 1, "conic prism: cap only (no base at height 0)");
	check_hit(0, 4, nb_v3(0, 1, 0), "conic prism cap");
	tap_ok(nb_object_inside(&c, nb_v3(0.4, 0.5, 0)) && !nb_object_inside(&c, nb_v3(0.6, 0.5, 0)),
	       "conic prism inside scales with height");
	prism_parity(&c, "conic prism");

	/* Bezier: two arcs from (-1, 0) to (1, 0) through controls at z = +-1; the top of
	 * each arc is at z = +-0.75 with its normal along z. */
	static double bez[8][2] = {{-1, 0}, {-1, 1}, {1, 1}, {1, 0}, {1, 0}, {1, -1}, {-1, -1}, {-1, 0}};
	struct nb_object b = prism(3, 0, 0, 1, bez, 8);
	expect_count(&b, ray(0, 0.5, -5, 0, 0, 1), 2, "bezier prism");
	check_hit(0, 4.25, nb_v3(0, 0, -1), "bezier prism lower arc");
	check_hit(1, 5.75, nb_v3(0, 0, 1), "bezier prism upper arc");
	prism_parity(&b, "bezier prism");

	/* Quadratic and cubic curves: the first point (and for cubic the last) are control
	 * points; the curve passes through the others. */
	static double quad[6][2] = {{1, 0}, {1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {1, 1}};
	struct nb_object q = prism(1, 0, 0, 1, quad, 6);
	tap_ok(nb_object_inside(&q, nb_v3(0, 0.5, 0)) && !nb_object_inside(&q, nb_v3(2, 0.5, 0)),
	       "quadratic prism inside");
	prism_parity(&q, "quadratic prism");
	static double cub[8][2] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}};
	struct nb_object k = prism(2, 0, 0, 1, cub, 8);
	expect_count(&k, ray(-5, 0.5, 0, 1, 0, 0), 2, "cubic prism");
	check_hit(0, 4, nb_v3(-1, 0, 0), "cubic prism passes through (-1, 0)");
	check_hit(1, 6, nb_v3(1, 0, 0), "cubic prism passes through (1, 0)");
	/* Off the segment joints (a ray through a joint hits both segments, as in POV-Ray),
	 * the Sturm solver finds the closed form's roots. */
	expect_count(&k, ray(-5, 0.5, 0.3, 1, 0, 0), 2, "cubic prism off the joints");
	double t0 = st.v[0].t, t1 = st.v[1].t;
	k.u.prism.sturm = 1;
	expect_count(&k, ray(-5, 0.5, 0.3, 1, 0, 0), 2, "cubic prism, sturm");
	tap_ok(fabs(st.v[0].t - t0) < 1e-9 && fabs(st.v[1].t - t1) < 1e-9 && t0 > 4 && t1 < 6,
	       "cubic prism: sturm agrees with the closed form");
	prism_parity(&k, "cubic prism");

	/* Too few points for the walk: POV-Ray's message. */
	static double few[3][2] = {{0, 0}, {1, 0}, {1, 1}};
	struct nb_object f = obj(NB_SHAPE_PRISM);
	const char *msg = NULL;
	f.u.prism.spline = 2;
	f.u.prism.pts = few;
	f.u.prism.n = 3;
	tap_ok(nb_prism_setup(&f, &arena, 0, &msg) != 0 && msg && !strcmp(msg, "Too few points in prism."),
	       "prism: too few points");
}

int main(void)
{
	nb_isect_stack_init(&st);
	test_stack();
	test_sphere();
	test_ellipsoid();
	test_box();
	test_plane();
	test_cylinder();
	test_cone();
	test_disc();
	test_torus();
	test_bounds_and_points();
	test_parity();
	test_degenerate();
	nb_arena_init(&arena);
	test_quadric();
	test_polygon();
	test_prism();
	nb_arena_release(&arena);
	nb_isect_stack_release(&st);
	return tap_done();
}
