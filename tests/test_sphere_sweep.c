/* test_sphere_sweep.c: sphere_sweep.c and ovus.c against independent references: a linear
 * sweep of two equal spheres is a capsule (its hits against the capsule's own cylinder and
 * sphere maths), a sweep of growing radius is a truncated cone with spheres, cubic and
 * b_spline sweeps against the union of densely sampled spheres of the spline, the ovus
 * against a bisection of its inside test, inside tests, normals and bounds. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/arena.h"
#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_isect_stack st;
static struct nb_arena arena;

static uint64_t rng = 0x9e3779b97f4a7c15ull;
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

static struct nb_object sweep(int spline, const struct nb_sweep_sphere *s, int n)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_SPHERE_SWEEP;
	o.u.sweep.spline = spline;
	o.u.sweep.tolerance = 1e-6;
	if (nb_sphere_sweep_setup(&o, &arena, s, n) != 0)
		abort();
	nb_object_update_bbox(&o);
	return o;
}

/* The nearest hit of o along the ray, or INFINITY; *hit gets it. */
static double first_hit(const struct nb_object *o, nb_vec3 from, nb_vec3 dir, struct nb_isect *hit)
{
	struct nb_ray r = {from, dir};
	st.n = 0;
	int n = nb_object_intersect(o, &r, INFINITY, &st);
	double best = INFINITY;
	for (int i = 0; i < n; i++)
		if (st.v[i].t < best) {
			best = st.v[i].t;
			if (hit)
				*hit = st.v[i];
		}
	return best;
}

/* The smaller positive root of the ray against a sphere, or INFINITY. */
static double ray_sphere(nb_vec3 o, nb_vec3 d, nb_vec3 c, double r)
{
	nb_vec3 oc = nb_v3_sub(o, c);
	double b = nb_v3_dot(oc, d), k = nb_v3_dot(oc, oc) - r * r, disc = b * b - k;
	if (disc < 0)
		return INFINITY;
	double s = sqrt(disc), t0 = -b - s, t1 = -b + s;
	return t0 > 1e-6 ? t0 : t1 > 1e-6 ? t1 : INFINITY;
}

/* The capsule around a..b of radius r from outside: the cylinder's side between its
 * ends, then the two spheres. */
static double ray_capsule(nb_vec3 o, nb_vec3 d, nb_vec3 a, nb_vec3 b, double r)
{
	nb_vec3 ax = nb_v3_sub(b, a);
	double len = nb_v3_len(ax);
	ax = nb_v3_scale(ax, 1.0 / len);
	nb_vec3 oa = nb_v3_sub(o, a);
	nb_vec3 dp = nb_v3_sub(d, nb_v3_scale(ax, nb_v3_dot(d, ax)));
	nb_vec3 op = nb_v3_sub(oa, nb_v3_scale(ax, nb_v3_dot(oa, ax)));
	double A = nb_v3_dot(dp, dp), B = nb_v3_dot(op, dp), C = nb_v3_dot(op, op) - r * r;
	double best = INFINITY, disc = B * B - A * C;
	if (A > 0 && disc >= 0) {
		double t = (-B - sqrt(disc)) / A;
		double h = nb_v3_dot(nb_v3_add(oa, nb_v3_scale(d, t)), ax);
		if (t > 1e-6 && h >= 0 && h <= len)
			best = t;
	}
	best = fmin(best, ray_sphere(o, d, a, r));
	return fmin(best, ray_sphere(o, d, b, r));
}

static void test_capsule(void)
{
	struct nb_sweep_sphere s[2] = {{nb_v3(-1, 0.2, 0.1), 0.5}, {nb_v3(1.2, -0.3, 0.4), 0.5}};
	struct nb_object o = sweep(0, s, 2);
	int bad = 0, hits = 0;
	double worst = 0;
	for (int i = 0; i < 4000; i++) {
		nb_vec3 from = nb_v3_scale(rnd_unit(), 4.0);
		nb_vec3 to = nb_v3(rnd_in(-1.5, 1.5), rnd_in(-0.8, 0.8), rnd_in(-0.7, 0.9));
		nb_vec3 d = nb_v3_norm(nb_v3_sub(to, from));
		double want = ray_capsule(from, d, s[0].center, s[1].center, 0.5);
		struct nb_isect h;
		double got = first_hit(&o, from, d, &h);
		if (isinf(want) != isinf(got)) {
			bad++;
			continue;
		}
		if (isinf(want))
			continue;
		hits++;
		worst = fmax(worst, fabs(got - want));
		/* the normal of a capsule points away from the nearest axis point */
		nb_vec3 ax = nb_v3_norm(nb_v3_sub(s[1].center, s[0].center));
		double len = nb_v3_len(nb_v3_sub(s[1].center, s[0].center));
		double k = fmin(fmax(nb_v3_dot(nb_v3_sub(h.p, s[0].center), ax), 0.0), len);
		nb_vec3 n = nb_v3_norm(nb_v3_sub(h.p, nb_v3_madd(s[0].center, ax, k)));
		if (nb_v3_dot(n, nb_object_normal(&h)) < 1 - 1e-6)
			bad++;
	}
	tap_ok(bad == 0 && hits > 1000, "a linear sweep of two equal spheres is a capsule (%d hits, %d wrong)",
	       hits, bad);
	/* The side's depth comes from a root u of the envelope's quadratic: good to ~1e-8. */
	tap_near(worst, 0, 1e-6, "its depths agree with the capsule's to 1e-6");
	tap_ok(nb_object_inside(&o, nb_v3(0.1, 0, 0.25)) && !nb_object_inside(&o, nb_v3(0, 1, 0)),
	       "inside the capsule's middle, not above it");
	o.inverse = 1;
	tap_ok(!nb_object_inside(&o, nb_v3(0.1, 0, 0.25)), "inverse swaps inside");
}

/* The nearest entry of the ray into any sphere of the spline, sampled at n values of u per
 * segment: never nearer than the true envelope, and within O(1/n^2) of it. */
static double sampled_first(const struct nb_sweep_sphere *m, int n_model, int spline, nb_vec3 o,
			    nb_vec3 d, int n)
{
	static const double cr[4][4] = {{0, 1, 0, 0}, {-0.5, 0, 0.5, 0}, {1, -2.5, 2, -0.5},
					{-0.5, 1.5, -1.5, 0.5}};
	static const double bs[4][4] = {{1 / 6.0, 4 / 6.0, 1 / 6.0, 0}, {-0.5, 0, 0.5, 0},
					{0.5, -1, 0.5, 0}, {-1 / 6.0, 0.5, -0.5, 1 / 6.0}};
	const double (*m4)[4] = spline == 1 ? cr : bs;
	double best = INFINITY;
	for (int s = 0; s + 3 < n_model; s++)
		for (int i = 0; i <= n; i++) {
			double u = (double)i / n, pw[4] = {1, u, u * u, u * u * u}, r = 0;
			nb_vec3 c = nb_v3(0, 0, 0);
			for (int k = 0; k < 4; k++)
				for (int j = 0; j < 4; j++) {
					c = nb_v3_madd(c, m[s + j].center, pw[k] * m4[k][j]);
					r += pw[k] * m4[k][j] * m[s + j].radius;
				}
			best = fmin(best, ray_sphere(o, d, c, r));
		}
	return best;
}

static void test_spline(int spline, const char *name)
{
	struct nb_sweep_sphere s[6] = {
		{nb_v3(0.5, 1, 0), 0.35}, {nb_v3(-0.5, 1, 0), 0.25}, {nb_v3(-0.5, 0, 0), 0.15},
		{nb_v3(0.5, 0, 0), 0.25}, {nb_v3(0.5, 1, 0.3), 0.15}, {nb_v3(-0.5, 1, 0), 0.1}};
	struct nb_object o = sweep(spline, s, 6);
	int bad = 0, hits = 0;
	double worst = 0;
	for (int i = 0; i < 600; i++) {
		nb_vec3 from = nb_v3_add(nb_v3(0, 0.5, 0), nb_v3_scale(rnd_unit(), 3.0));
		nb_vec3 to = nb_v3(rnd_in(-0.7, 0.7), rnd_in(-0.2, 1.2), rnd_in(-0.3, 0.5));
		nb_vec3 d = nb_v3_norm(nb_v3_sub(to, from));
		double want = sampled_first(s, 6, spline, from, d, 2000);
		double got = first_hit(&o, from, d, NULL);
		if (isinf(want) || isinf(got)) {
			bad += isinf(want) != isinf(got);
			continue;
		}
		hits++;
		worst = fmax(worst, fabs(got - want));
	}
	/* A ray grazing the surface may miss the sampled spheres: one such is allowed. */
	tap_ok(bad <= 1 && hits > 200, "%s: hits where the sampled spheres are (%d, %d apart)", name,
	       hits, bad);
	tap_near(worst, 0, 2e-4, "its depths agree with the densely sampled spheres");
	tap_ok(nb_object_inside(&o, nb_v3(-0.5, 0.5, 0)) != 0, "%s: inside on the curve", name);
	tap_ok(!nb_object_inside(&o, nb_v3(0, 0.5, 0)), "%s: outside in the loop's hole", name);
}

/* A linear sweep of growing radius: a cone's side between two spheres; its silhouette
 * along any ray is found by sampling too. */
static void test_growing(void)
{
	struct nb_sweep_sphere s[3] = {{nb_v3(0, 0, 0), 0.2}, {nb_v3(1, 1, 0), 0.6}, {nb_v3(2, 0, 0), 0.3}};
	struct nb_object o = sweep(0, s, 3);
	double worst = 0;
	int n = 0;
	for (int i = 0; i < 600; i++) {
		nb_vec3 from = nb_v3_add(nb_v3(1, 0.4, 0), nb_v3_scale(rnd_unit(), 4.0));
		nb_vec3 d = nb_v3_norm(nb_v3_sub(nb_v3(rnd_in(0, 2), rnd_in(-0.2, 1), rnd_in(-0.3, 0.3)), from));
		double want = INFINITY;
		for (int k = 0; k < 2; k++)
			for (int j = 0; j <= 4000; j++) {
				double u = j / 4000.0;
				nb_vec3 c = nb_v3_madd(s[k].center, nb_v3_sub(s[k + 1].center, s[k].center), u);
				want = fmin(want, ray_sphere(from, d, c, s[k].radius + u * (s[k + 1].radius - s[k].radius)));
			}
		double got = first_hit(&o, from, d, NULL);
		if (isinf(want) || isinf(got))
			continue;
		worst = fmax(worst, fabs(got - want));
		n++;
	}
	tap_ok(n > 200, "a growing linear sweep is hit (%d)", n);
	tap_near(worst, 0, 1e-5, "its depths agree with the sampled spheres");
	struct nb_bbox b = o.bbox;
	tap_ok(b.lo.x <= -0.2 && b.hi.x >= 2.3 && b.hi.y >= 1.6 && b.hi.y < 1.61,
	       "bounds: the modeling spheres' boxes");
}

/* The ovus's first boundary crossing along the ray, by stepping its inside test and
 * bisecting. */
static double ovus_march(const struct nb_object *o, nb_vec3 from, nb_vec3 d)
{
	double step = 1e-3, t = 1e-3;
	int in0 = nb_object_inside(o, nb_ray_at(&(struct nb_ray){from, d}, t));
	for (; t < 10; t += step) {
		int in = nb_object_inside(o, nb_ray_at(&(struct nb_ray){from, d}, t + step));
		if (in != in0) {
			double a = t, b = t + step;
			for (int k = 0; k < 60; k++) {
				double m = 0.5 * (a + b);
				if (nb_object_inside(o, nb_ray_at(&(struct nb_ray){from, d}, m)) == in0)
					a = m;
				else
					b = m;
			}
			return 0.5 * (a + b);
		}
	}
	return INFINITY;
}

static void test_ovus(double bottom, double top)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_OVUS;
	o.u.ovus.bottom = bottom;
	o.u.ovus.top = top;
	nb_ovus_setup(&o);
	nb_object_update_bbox(&o);
	/* the spindle touches both spheres: same point, same tangent */
	double y0 = o.u.ovus.y_lo, y1 = o.u.ovus.y_hi;
	double h0 = sqrt(bottom * bottom - y0 * y0), h1 = sqrt(top * top - (y1 - bottom) * (y1 - bottom));
	double c0 = (h0 + o.u.ovus.hpos) * (h0 + o.u.ovus.hpos) + (y0 - o.u.ovus.vpos) * (y0 - o.u.ovus.vpos);
	double c1 = (h1 + o.u.ovus.hpos) * (h1 + o.u.ovus.hpos) + (y1 - o.u.ovus.vpos) * (y1 - o.u.ovus.vpos);
	double cc = o.u.ovus.conn * o.u.ovus.conn;
	tap_ok(fabs(c0 - cc) < 1e-9 && fabs(c1 - cc) < 1e-9, "ovus %g, %g: the spindle meets both spheres",
	       bottom, top);
	int bad = 0, n = 0;
	double worst = 0;
	for (int i = 0; i < 300; i++) {
		nb_vec3 from = nb_v3_add(nb_v3(0, bottom * 0.5, 0), nb_v3_scale(rnd_unit(), 4 * (bottom + top)));
		nb_vec3 to = nb_v3(rnd_in(-bottom, bottom), rnd_in(-bottom, bottom + top), rnd_in(-bottom, bottom));
		nb_vec3 d = nb_v3_norm(nb_v3_sub(to, from));
		struct nb_isect h;
		double got = first_hit(&o, from, d, &h), want = ovus_march(&o, from, d);
		if (isinf(got) || isinf(want)) {
			bad += isinf(got) != isinf(want);
			continue;
		}
		n++;
		worst = fmax(worst, fabs(got - want));
		/* the normal leaves the solid */
		nb_vec3 out = nb_v3_madd(h.p, nb_object_normal(&h), 1e-5);
		nb_vec3 in = nb_v3_madd(h.p, nb_object_normal(&h), -1e-5);
		bad += nb_object_inside(&o, out) || !nb_object_inside(&o, in);
	}
	tap_ok(bad == 0 && n > 100, "ovus %g, %g: hits and normals agree with its inside test (%d)",
	       bottom, top, n);
	tap_near(worst, 0, 1e-7, "ovus: depths agree with bisection");
}

int main(void)
{
	nb_arena_init(&arena);
	nb_isect_stack_init(&st);
	test_capsule();
	test_growing();
	test_spline(1, "cubic_spline");
	test_spline(2, "b_spline");
	test_ovus(1, 0.65);
	test_ovus(0.5, 0.8);
	nb_isect_stack_release(&st);
	nb_arena_release(&arena);
	return tap_done();
}
