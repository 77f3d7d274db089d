/* test_poly.c: poly.c and superellipsoid.c against analytic cases: a quartic torus's
 * roots against the torus's own intersection and its equation, a poly of order 2 and a
 * superellipsoid <1, 1> equal to the unit sphere, a superellipsoid <0.1, 0.1> close to a
 * box, POV-Ray's coefficient order, inside tests and normals. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_isect_stack st;

static struct nb_object obj(enum nb_shape_kind k)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = k;
	return o;
}

static int cmp_t(const void *a, const void *b)
{
	double x = ((const struct nb_isect *)a)->t, y = ((const struct nb_isect *)b)->t;
	return (x > y) - (x < y);
}

/* All hits (as a CSG child sees them) of o along r, sorted by t, in st.v[0..n). */
static int hits(const struct nb_object *o, nb_vec3 from, nb_vec3 dir)
{
	struct nb_ray r = {from, dir};
	st.n = 0;
	int n = nb_object_intersect_flip(o, &r, INFINITY, NB_FLIP_CHILD, &st);
	if (n > 0)
		qsort(st.v, (size_t)st.n, sizeof *st.v, cmp_t);
	return n;
}

static uint64_t rng = 0x2545f4914f6cdd1dull;
static double rnd_in(double a, double b)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return a + (b - a) * (double)(rng >> 11) / 9007199254740992.0;
}

static nb_vec3 rnd_unit(void)
{
	for (;;) {
		nb_vec3 v = nb_v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
		double l = nb_v3_len(v);
		if (l > 0.1 && l <= 1)
			return nb_v3_scale(v, 1.0 / l);
	}
}

/* The index of x^i y^j z^k among an order's coefficients, walking POV-Ray's order. */
static int term(int order, int i, int j, int k)
{
	int t = 0;
	for (int a = order; a >= 0; a--)
		for (int b = order - a; b >= 0; b--)
			for (int c = order - a - b; c >= 0; c--, t++)
				if (a == i && b == j && c == k)
					return t;
	return -1;
}

static double torus_c[35], sphere_c[10];

/* (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2): the torus around y. */
static struct nb_object quartic_torus(double R, double r, int sturm)
{
	double K = R * R - r * r;
	memset(torus_c, 0, sizeof torus_c);
	torus_c[term(4, 4, 0, 0)] = torus_c[term(4, 0, 4, 0)] = torus_c[term(4, 0, 0, 4)] = 1;
	torus_c[term(4, 2, 2, 0)] = torus_c[term(4, 2, 0, 2)] = torus_c[term(4, 0, 2, 2)] = 2;
	torus_c[term(4, 2, 0, 0)] = torus_c[term(4, 0, 0, 2)] = 2 * K - 4 * R * R;
	torus_c[term(4, 0, 2, 0)] = 2 * K;
	torus_c[term(4, 0, 0, 0)] = K * K;
	struct nb_object o = obj(NB_SHAPE_POLY);
	o.u.poly.order = 4;
	o.u.poly.coeffs = torus_c;
	o.u.poly.sturm = sturm;
	return o;
}

static void test_term_order(void)
{
	tap_ok(nb_poly_term_count(4) == 35 && nb_poly_term_count(3) == 20 &&
	       nb_poly_term_count(2) == 10, "term counts 10, 20, 35");
	/* POV-Ray's quartic: a00 x^4, a01 x^3 y, a02 x^3 z, a03 x^3, a04 x^2 y^2, ... a34. */
	tap_ok(term(4, 3, 1, 0) == 1 && term(4, 3, 0, 0) == 3 && term(4, 2, 2, 0) == 4 &&
	       term(4, 1, 0, 0) == 19 && term(4, 0, 4, 0) == 20 && term(4, 0, 0, 1) == 33,
	       "quartic term order as POV-Ray documents it");
	/* x^2 + y^2 + z^2 - 1 along p + t d: |d|^2 t^2 + 2 p.d t + |p|^2 - 1 (order 3 path
	 * through the general reduction with a zero cubic part). */
	double c[20] = {0}, eqn[4];
	c[term(3, 2, 0, 0)] = c[term(3, 0, 2, 0)] = c[term(3, 0, 0, 2)] = 1;
	c[term(3, 0, 0, 0)] = -1;
	nb_vec3 p = nb_v3(1, 2, 3), d = nb_v3(0.5, -1, 2);
	nb_poly_ray_coeffs(3, c, p, d, eqn);
	tap_ok(eqn[0] == 0 && eqn[1] == 5.25 && eqn[2] == 2 * (0.5 - 2 + 6) && eqn[3] == 13,
	       "ray reduction of a sphere: %g %g %g %g", eqn[0], eqn[1], eqn[2], eqn[3]);
	tap_ok(fabs(nb_poly_value(3, c, p) - 13) < 1e-12, "value at a point");
}

static void test_torus(void)
{
	for (int sturm = 0; sturm < 2; sturm++) {
		const char *name = sturm ? "quartic torus (sturm)" : "quartic torus";
		struct nb_object q = quartic_torus(2, 0.5, sturm);
		int n = hits(&q, nb_v3(-5, 0, 0), nb_v3(1, 0, 0));
		tap_ok(n == 4, "%s: 4 hits along x (%d)", name, n);
		const double want[4] = {2.5, 3.5, 6.5, 7.5};
		for (int i = 0; i < 4 && i < n; i++)
			tap_near(st.v[i].t, want[i], 1e-9, name);
		if (n == 4) {
			nb_vec3 n0 = nb_object_normal(&st.v[0]), n1 = nb_object_normal(&st.v[1]);
			tap_ok(fabs(n0.x + 1) < 1e-9 && fabs(n1.x - 1) < 1e-9,
			       "%s: normals point out of the tube", name);
		}
		struct nb_object t = obj(NB_SHAPE_TORUS);
		t.u.torus.major = 2;
		t.u.torus.minor = 0.5;
		t.u.torus.sturm = sturm;
		int bad = 0, tried = 0;
		for (int k = 0; k < 400; k++) {
			nb_vec3 from = nb_v3_scale(rnd_unit(), 6);
			nb_vec3 to = nb_v3(rnd_in(-2.5, 2.5), rnd_in(-0.5, 0.5), rnd_in(-2.5, 2.5));
			nb_vec3 dir = nb_v3_norm(nb_v3_sub(to, from));
			double tq[8], tt[8];
			int nq = hits(&q, from, dir);
			for (int i = 0; i < nq && i < 8; i++) {
				nb_vec3 p = st.v[i].p;
				double a = sqrt(p.x * p.x + p.z * p.z) - 2;
				if (fabs(a * a + p.y * p.y - 0.25) > 1e-6)
					bad++;
				tq[i] = st.v[i].t;
			}
			int nt = hits(&t, from, dir);
			for (int i = 0; i < nt && i < 8; i++)
				tt[i] = st.v[i].t;
			tried++;
			if (nt != nq) {
				bad++;
				continue;
			}
			for (int i = 0; i < nq && i < 8; i++)
				if (fabs(tq[i] - tt[i]) > 1e-6)
					bad++;
		}
		tap_ok(bad == 0, "%s: %d random rays agree with the torus (%d off)", name, tried, bad);
		tap_ok(nb_object_inside(&q, nb_v3(2, 0.2, 0)) && !nb_object_inside(&q, nb_v3(0, 0, 0)) &&
		       !nb_object_inside(&q, nb_v3(3, 0, 0)), "%s: inside is f < 0", name);
	}
}

static struct nb_object sphere_poly(void)
{
	memset(sphere_c, 0, sizeof sphere_c);
	sphere_c[term(2, 2, 0, 0)] = sphere_c[term(2, 0, 2, 0)] = sphere_c[term(2, 0, 0, 2)] = 1;
	sphere_c[term(2, 0, 0, 0)] = -1;
	struct nb_object o = obj(NB_SHAPE_POLY);
	o.u.poly.order = 2;
	o.u.poly.coeffs = sphere_c;
	return o;
}

static struct nb_object super(double e, double n)
{
	struct nb_object o = obj(NB_SHAPE_SUPERELLIPSOID);
	o.u.superellipsoid.power[0] = 2 / e;
	o.u.superellipsoid.power[1] = e / n;
	o.u.superellipsoid.power[2] = 2 / n;
	return o;
}

/* o against the unit sphere along random rays: hits (t, normal) within tol; with
 * `first`, only the first hit (a ray meeting POV-Ray's superellipsoid twice between two
 * of its sample points, with no sign change at them, gets only the first root). */
static void like_sphere(const struct nb_object *o, double tol, int first, const char *name)
{
	struct nb_object s = obj(NB_SHAPE_SPHERE);
	s.u.sphere.radius = 1;
	int bad = 0;
	for (int k = 0; k < 500; k++) {
		nb_vec3 from = nb_v3_scale(rnd_unit(), rnd_in(0.3, 4));
		nb_vec3 dir = nb_v3_norm(nb_v3_sub(nb_v3_scale(rnd_unit(), rnd_in(0, 1.2)), from));
		struct nb_isect a[4];
		int ns = hits(&s, from, dir);
		for (int i = 0; i < ns && i < 4; i++)
			a[i] = st.v[i];
		/* Tolerances differ for rays starting on the surface, and two roots between
		 * the same samples (a grazing ray) count once in POV-Ray's superellipsoid. */
		if (fabs(nb_v3_len(from) - 1) < 1e-3 || (ns == 2 && a[1].t - a[0].t < 0.1))
			continue;
		int np = hits(o, from, dir);
		if (first && np > 0 && ns > 0)
			np = ns = 1;
		if (np != ns) {
			if (getenv("DEBUG"))
				printf("# %s: from %.17g %.17g %.17g dir %.17g %.17g %.17g: %d vs %d (%g)\n", name,
				       from.x, from.y, from.z, dir.x, dir.y, dir.z, np, ns, ns ? a[0].t : 0);
			bad++;
			continue;
		}
		for (int i = 0; i < np && i < 4; i++) {
			nb_vec3 n0 = nb_object_normal(&a[i]), n1 = nb_object_normal(&st.v[i]);
			if (fabs(a[i].t - st.v[i].t) > tol || nb_v3_len(nb_v3_sub(n0, n1)) > tol)
				bad++;
		}
		nb_vec3 p = nb_v3_scale(rnd_unit(), rnd_in(0, 2));
		if (fabs(nb_v3_len(p) - 1) > 1e-3 && nb_object_inside(o, p) != nb_object_inside(&s, p))
			bad++;
	}
	tap_ok(bad == 0, "%s equals the unit sphere on 500 rays (%d off)", name, bad);
}

static void test_sphere_like(void)
{
	struct nb_object p = sphere_poly();
	like_sphere(&p, 1e-9, 0, "poly of order 2");
	struct nb_object s = super(1, 1);
	like_sphere(&s, 1e-6, 1, "superellipsoid <1, 1>");
	/* Not a CSG child: only the first hit. */
	struct nb_ray r = {nb_v3(0, 0, -3), nb_v3(0, 0, 1)};
	st.n = 0;
	int n = nb_object_intersect(&s, &r, INFINITY, &st);
	tap_ok(n == 1 && fabs(st.v[0].t - 2) < 1e-6, "superellipsoid: a top-level one stops at its first hit");
}

static void test_box_like(void)
{
	struct nb_object s = super(0.1, 0.1);
	int bad = 0;
	const nb_vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
	for (int k = 0; k < 300; k++) {
		int a = k % 3, side = (k / 3) % 2 ? 1 : -1;
		nb_vec3 n = nb_v3_scale(axes[a], side);
		nb_vec3 u = axes[(a + 1) % 3], v = axes[(a + 2) % 3];
		nb_vec3 onface = nb_v3_add(n, nb_v3_add(nb_v3_scale(u, rnd_in(-0.5, 0.5)),
							  nb_v3_scale(v, rnd_in(-0.5, 0.5))));
		nb_vec3 from = nb_v3_madd(onface, n, 3);
		if (hits(&s, from, nb_v3_neg(n)) != 2 || fabs(st.v[0].t - 3) > 1e-5 ||
		    fabs(st.v[1].t - 5) > 1e-5) {
			bad++;
			continue;
		}
		nb_vec3 got = nb_object_normal(&st.v[0]);
		if (nb_v3_len(nb_v3_sub(got, n)) > 1e-4)
			bad++;
	}
	tap_ok(bad == 0, "superellipsoid <0.1, 0.1>: face hits and normals as a box's (%d off)", bad);
	/* The corners are rounded: the diagonal meets it at 3^(-1/20) per axis. */
	double c = pow(3, -1.0 / 20);
	int n = hits(&s, nb_v3(3, 3, 3), nb_v3_norm(nb_v3(-1, -1, -1)));
	tap_ok(n == 2 && fabs(st.v[0].t - (3 - c) * sqrt(3)) < 1e-6, "superellipsoid <0.1, 0.1>: rounded corner");
	tap_ok(nb_object_inside(&s, nb_v3(0.9, 0.9, 0.9)) && nb_object_inside(&s, nb_v3(0.99, 0, 0)) &&
	       !nb_object_inside(&s, nb_v3(1.01, 0, 0)) && !nb_object_inside(&s, nb_v3(0.97, 0.97, 0.97)),
	       "superellipsoid <0.1, 0.1>: inside");
	struct nb_bbox b = nb_superellipsoid_bbox(&s);
	tap_ok(b.lo.x == -1.0001 && b.hi.z == 1.0001, "superellipsoid: bounds are POV-Ray's box");
}

int main(void)
{
	nb_isect_stack_init(&st);
	test_term_order();
	test_torus();
	test_sphere_like();
	test_box_like();
	nb_isect_stack_release(&st);
	return tap_done();
}
