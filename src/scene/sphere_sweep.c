/* sphere_sweep.c: `sphere_sweep { linear_spline | cubic_spline | b_spline n, <c>, r, ...
 * [tolerance t] }`, the volume a sphere sweeps as its centre and radius follow a spline
 * through the modeling spheres, as POV-Ray 3.7 computes it (docs/povray-behaviour.md,
 * "Sphere sweeps"; read in its sphsweep.cpp, checked against renders).
 *
 * Each segment i is a centre polynomial C(u) and a radius polynomial r(u) on [0, 1] (degree 1
 * for linear_spline; degree 3 for the Catmull-Rom cubic_spline and the uniform b_spline, over
 * modeling spheres i..i+3). Along the line o + t d (|d| = 1, in the object's space) the
 * sphere at u is met where F(t, u) = t^2 + B(u) t + G(u) = 0, with B = 2 d.(o - C) and
 * G = |o - C|^2 - r^2; the swept surface is the envelope dF/du = 0, that is t = -G'/B', and
 * putting that back gives P(u) = G'^2 - B B' G' + B'^2 G = 0 (degree 2 or 10). A linear
 * segment's roots give their depth from t = -G'/B' (or, where |B'| <= 1e-4, both hits of the
 * sphere at u); a cubic segment's roots always give both hits of the sphere at u. Each
 * segment also has two flat closing discs (the plane G'(u) = 0 at u = 0 and u = 1, inside
 * the sphere there), and the spheres at the segment joints are added whole. All hits along
 * the whole line (negative depths too) are sorted and the ones inside another part dropped
 * by counting entries and exits; the first and last always stay. Hits deeper than
 * `tolerance` (world units) are kept.
 *
 * POV-Ray tests every part of the sweep; nimbus first skips segments whose bounds (the
 * Bernstein hull of C(u) +- r(u)) the line misses, which cannot have hits.
 */
#include "scene/shape_int.h"

#include "scene/polysolve.h"

enum { SWEEP_LINEAR, SWEEP_CATMULL_ROM, SWEEP_B_SPLINE };

/* What a hit lies on, in the low bits of its `part`; `elem` is the sphere or segment. */
enum { ON_SPHERE = 1, ON_START, ON_END, ON_SIDE_LINE, ON_SIDE_SPHERE };

struct segment {
	nb_vec3 c[4];          /* C(u) = sum c[k] u^k */
	double r[4];           /* r(u) = sum r[k] u^k */
	int deg;               /* 1 or 3 */
	nb_vec3 end_c[2];      /* the spheres at u = 0 and u = 1 */
	double end_r[2];
	nb_vec3 end_dc[2];     /* C'(0), C'(1) */
	double end_dr[2];
	struct nb_bbox box;    /* bounds of every sphere of the segment (object space) */
};

struct sweep {
	struct nb_sweep_sphere *model; /* as written, for the bounds */
	int n_model;
	struct segment *seg;
	int n_seg;
	struct nb_sweep_sphere *joint; /* the sphere at the start of every segment, and the
	                                  last one's end */
	int n_joint;
};

/* The spline bases: coefficient of u^k from modeling sphere i + m is basis[k][m]. */
static const double catmull_rom[4][4] = {
	{0.0 / 2.0, 2.0 / 2.0, 0.0 / 2.0, 0.0 / 2.0},
	{-1.0 / 2.0, 0.0 / 2.0, 1.0 / 2.0, 0.0 / 2.0},
	{2.0 / 2.0, -5.0 / 2.0, 4.0 / 2.0, -1.0 / 2.0},
	{-1.0 / 2.0, 3.0 / 2.0, -3.0 / 2.0, 1.0 / 2.0},
};
static const double b_spline[4][4] = {
	{1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0 / 6.0},
	{-3.0 / 6.0, 0.0 / 6.0, 3.0 / 6.0, 0.0 / 6.0},
	{3.0 / 6.0, -6.0 / 6.0, 3.0 / 6.0, 0.0 / 6.0},
	{-1.0 / 6.0, 3.0 / 6.0, -3.0 / 6.0, 1.0 / 6.0},
};

static nb_vec3 center_at(const struct segment *s, double u)
{
	nb_vec3 c = nb_v3_madd(s->c[0], s->c[1], u);
	if (s->deg == 3) {
		c = nb_v3_madd(c, s->c[2], u * u);
		c = nb_v3_madd(c, s->c[3], u * u * u);
	}
	return c;
}

static double radius_at(const struct segment *s, double u)
{
	if (s->deg == 1)
		return s->r[1] * u + s->r[0];
	return s->r[3] * u * u * u + s->r[2] * u * u + s->r[1] * u + s->r[0];
}

/* Bounds of a + b u (+ c u^2 + d u^3) on [0, 1] from its Bernstein coefficients. */
static void poly_range(const double *a, int deg, double *lo, double *hi)
{
	double b[4];
	if (deg == 1) {
		b[0] = a[0];
		b[1] = a[0] + a[1];
	} else {
		b[0] = a[0];
		b[1] = a[0] + a[1] / 3.0;
		b[2] = a[0] + 2.0 * a[1] / 3.0 + a[2] / 3.0;
		b[3] = a[0] + a[1] + a[2] + a[3];
	}
	*lo = *hi = b[0];
	for (int i = 1; i <= deg; i++) {
		*lo = fmin(*lo, b[i]);
		*hi = fmax(*hi, b[i]);
	}
}

static struct nb_bbox segment_box(const struct segment *s)
{
	double lo[3], hi[3];
	for (int k = 0; k < 3; k++) {
		double plus[4], minus[4], l1, h1, l2, h2;
		for (int i = 0; i <= s->deg; i++) {
			double c = k == 0 ? s->c[i].x : k == 1 ? s->c[i].y : s->c[i].z;
			plus[i] = c + s->r[i];
			minus[i] = c - s->r[i];
		}
		poly_range(plus, s->deg, &l1, &h1);
		poly_range(minus, s->deg, &l2, &h2);
		lo[k] = fmin(l1, l2);
		hi[k] = fmax(h1, h2);
	}
	/* Roots are only approximate: a line grazing the box may still find one. */
	double e = 1e-6 * (1.0 + fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]), hi[2] - lo[2]));
	struct nb_bbox b = {nb_v3(lo[0] - e, lo[1] - e, lo[2] - e),
			    nb_v3(hi[0] + e, hi[1] + e, hi[2] + e)};
	return nb_bbox_pad(b);
}

/* The polynomials of one segment from its modeling spheres m[0..] and the basis. */
static void segment_init(struct segment *s, const struct nb_sweep_sphere *m, int spline)
{
	if (spline == SWEEP_LINEAR) {
		s->deg = 1;
		s->c[1] = nb_v3_sub(m[1].center, m[0].center);
		s->r[1] = m[1].radius - m[0].radius;
		s->c[0] = m[0].center;
		s->r[0] = m[0].radius;
	} else {
		const double (*basis)[4] = spline == SWEEP_CATMULL_ROM ? catmull_rom : b_spline;
		s->deg = 3;
		for (int k = 0; k < 4; k++) {
			s->c[k] = nb_v3_scale(m[0].center, basis[k][0]);
			s->r[k] = m[0].radius * basis[k][0];
			for (int j = 1; j < 4; j++) {
				s->c[k] = nb_v3_madd(s->c[k], m[j].center, basis[k][j]);
				s->r[k] += basis[k][j] * m[j].radius;
			}
		}
	}
	s->end_c[0] = s->c[0];
	s->end_r[0] = s->r[0];
	s->end_dc[0] = s->c[1];
	s->end_dr[0] = s->r[1];
	s->end_c[1] = s->c[0];
	s->end_r[1] = s->r[0];
	for (int k = 1; k <= s->deg; k++) {
		s->end_c[1] = nb_v3_add(s->end_c[1], s->c[k]);
		s->end_r[1] += s->r[k];
	}
	s->end_dc[1] = s->c[1];
	s->end_dr[1] = s->r[1];
	for (int k = 2; k <= s->deg; k++) {
		s->end_dc[1] = nb_v3_madd(s->end_dc[1], s->c[k], (double)k);
		s->end_dr[1] += k * s->r[k];
	}
	s->box = segment_box(s);
}

int nb_sphere_sweep_setup(struct nb_object *o, struct nb_arena *arena,
			  const struct nb_sweep_sphere *m, int n)
{
	int spline = o->u.sweep.spline;
	struct sweep *sw = nb_arena_alloc(arena, sizeof *sw);
	if (!sw)
		return -1;
	sw->n_model = n;
	sw->n_seg = spline == SWEEP_LINEAR ? n - 1 : n - 3;
	sw->n_joint = sw->n_seg + 1;
	sw->model = nb_arena_alloc(arena, (size_t)n * sizeof *sw->model);
	sw->seg = nb_arena_alloc(arena, (size_t)sw->n_seg * sizeof *sw->seg);
	sw->joint = nb_arena_alloc(arena, (size_t)sw->n_joint * sizeof *sw->joint);
	if (!sw->model || !sw->seg || !sw->joint)
		return -1;
	for (int i = 0; i < n; i++)
		sw->model[i] = m[i];
	for (int i = 0; i < sw->n_seg; i++) {
		segment_init(&sw->seg[i], m + i, spline);
		sw->joint[i].center = sw->seg[i].end_c[0];
		sw->joint[i].radius = sw->seg[i].end_r[0];
	}
	const struct segment *last = &sw->seg[sw->n_seg - 1];
	sw->joint[sw->n_seg].center = last->end_c[1];
	sw->joint[sw->n_seg].radius = last->end_r[1];
	o->u.sweep.data = sw;
	return 0;
}

/* ---- polynomials in u, lowest power first ---- */

/* G(u) = |q - C(u)|^2 - r(u)^2 (degree 2 deg) and, with d, B(u) = 2 d.(q - C(u)). */
static void sphere_polys(const struct segment *s, nb_vec3 q, const nb_vec3 *d, double *g,
			 double *b)
{
	nb_vec3 w[4];
	w[0] = nb_v3_sub(q, s->c[0]);
	for (int k = 1; k <= s->deg; k++)
		w[k] = nb_v3_neg(s->c[k]);
	for (int n = 0; n <= 2 * s->deg; n++) {
		double v = 0.0;
		for (int i = 0; i <= s->deg; i++) {
			int j = n - i;
			if (j >= 0 && j <= s->deg)
				v += nb_v3_dot(w[i], w[j]) - s->r[i] * s->r[j];
		}
		g[n] = v;
	}
	if (d)
		for (int k = 0; k <= s->deg; k++)
			b[k] = 2.0 * nb_v3_dot(*d, w[k]);
}

/* The envelope polynomial P = G'^2 - B B' G' + B'^2 G collected by powers of u (derived
 * with a computer algebra system), so that no monomial is computed twice and cancelled:
 * term {c, x, y, z} adds c v[x] v[y] v[z] (z < 0: c v[x] v[y]), v = b0..b3, g0..g6 the
 * coefficients of B and G; the terms of u^k are start[k]..start[k + 1] - 1. */
struct term {
	signed char c, x, y, z;
};
static const struct term linear_terms[] = {
	{1, 5, 5, -1}, {1, 4, 1, 1}, {-1, 0, 1, 5}, {4, 5, 6, -1}, {-2, 0, 1, 6}, {4, 6, 6, -1},
	{-1, 6, 1, 1},
};
static const unsigned char linear_start[] = {0, 3, 5, 7};
static const struct term cubic_terms[] = {
	{1, 5, 5, -1}, {1, 4, 1, 1}, {-1, 0, 1, 5}, {4, 5, 6, -1}, {-2, 0, 1, 6}, {-2, 0, 2, 5},
	{4, 1, 2, 4}, {4, 6, 6, -1}, {-1, 6, 1, 1}, {4, 4, 2, 2}, {6, 5, 7, -1}, {1, 1, 2, 5},
	{-4, 0, 2, 6}, {-3, 0, 1, 7}, {-3, 0, 3, 5}, {6, 1, 3, 4}, {-2, 7, 1, 1}, {2, 5, 2, 2},
	{8, 5, 8, -1}, {12, 6, 7, -1}, {-6, 0, 2, 7}, {-6, 0, 3, 6}, {-4, 0, 1, 8}, {-2, 1, 2, 6},
	{2, 1, 3, 5}, {12, 2, 3, 4}, {9, 7, 7, -1}, {-3, 8, 1, 1}, {9, 4, 3, 3}, {10, 5, 9, -1},
	{16, 6, 8, -1}, {-9, 0, 3, 7}, {-8, 0, 2, 8}, {-5, 0, 1, 9}, {-5, 1, 2, 7}, {-2, 1, 3, 6},
	{7, 2, 3, 5}, {-4, 9, 1, 1}, {-2, 7, 2, 2}, {6, 5, 3, 3}, {12, 5, 10, -1}, {20, 6, 9, -1},
	{24, 7, 8, -1}, {-12, 0, 3, 8}, {-10, 0, 2, 9}, {-8, 1, 2, 8}, {-6, 0, 1, 10}, {-6, 1, 3, 7},
	{2, 2, 3, 6}, {16, 8, 8, -1}, {-5, 10, 1, 1}, {-4, 8, 2, 2}, {3, 6, 3, 3}, {24, 6, 10, -1},
	{30, 7, 9, -1}, {-15, 0, 3, 9}, {-12, 0, 2, 10}, {-11, 1, 2, 9}, {-10, 1, 3, 8}, {-3, 2, 3, 7},
	{-6, 9, 2, 2}, {36, 7, 10, -1}, {40, 8, 9, -1}, {-18, 0, 3, 10}, {-14, 1, 2, 10}, {-14, 1, 3, 9},
	{-8, 2, 3, 8}, {25, 9, 9, -1}, {-8, 10, 2, 2}, {-3, 8, 3, 3}, {48, 8, 10, -1}, {-18, 1, 3, 10},
	{-13, 2, 3, 9}, {-6, 9, 3, 3}, {60, 9, 10, -1}, {-18, 2, 3, 10}, {36, 10, 10, -1}, {-9, 10, 3, 3},
};
static const unsigned char cubic_start[] = {0, 3, 7, 16, 26, 37, 49, 60, 67, 73, 76, 78};

/* P's coefficients (lowest power first) from B (b) and G (g) of a segment of degree deg. */
static int envelope(const double *b, const double *g, int deg, double *poly)
{
	double v[11] = {0};
	for (int k = 0; k <= deg; k++)
		v[k] = b[k];
	for (int k = 0; k <= 2 * deg; k++)
		v[4 + k] = g[k];
	const struct term *t = deg == 1 ? linear_terms : cubic_terms;
	const unsigned char *start = deg == 1 ? linear_start : cubic_start;
	int n = 4 * deg - 2;
	for (int k = 0; k <= n; k++) {
		double s = 0.0;
		for (int i = start[k]; i < start[k + 1]; i++) {
			double m = t[i].c * v[t[i].x] * v[t[i].y];
			s += t[i].z < 0 ? m : m * v[t[i].z];
		}
		poly[k] = s;
	}
	return n;
}

/* Whether the polynomial a (degree 6 or 10) may have a root in [0, 1]: its Bernstein
 * coefficients, scaled to integers' weights, do not all share a sign. POV-Ray solves only
 * then. */
static int may_have_unit_root(const double *a, int deg)
{
	static const double w6[7] = {60, 10, 4, 3, 4, 10, 60};
	static const double w10[11] = {2520, 252, 56, 21, 12, 10, 12, 21, 56, 252, 2520};
	const double *w = deg == 6 ? w6 : w10;
	double s[11];
	int pos = 1, neg = 1;
	for (int i = 0; i <= deg; i++)
		s[i] = a[i] * w[i];
	for (int k = 0; k <= deg; k++) {
		pos = pos && s[k] >= 0;
		neg = neg && s[k] <= 0;
		if (!pos && !neg)
			return 1;
		for (int q = deg; q > k; q--)
			s[q] += s[q - 1];
	}
	return 0;
}

/* Roots of a (lowest power first, degree deg) in [0, 1], in the solver's order. */
static int unit_roots(const double *a, int deg, double *root)
{
	double c[11];
	for (int i = 0; i <= deg; i++)
		c[i] = a[deg - i];
	int n = nb_polysolve_roots(deg, c, root, 1, 1e-10), k = 0;
	for (int i = 0; i < n; i++)
		if (root[i] >= 0.0 && root[i] <= 1.0)
			root[k++] = root[i];
	return k;
}

/* ---- intersections ---- */

struct cand {
	double t;
	int on, elem;
	double u;
};

/* POV-Ray's sphere test on the whole line, but skipping spheres the line leaves behind
 * its origin when it starts outside them. */
static int line_sphere(nb_vec3 o, nb_vec3 d, nb_vec3 c, double r, double t[2])
{
	double r2 = r * r;
	nb_vec3 oc = nb_v3_sub(c, o);
	double oc2 = nb_v3_dot(oc, oc), tc = nb_v3_dot(oc, d);
	if (oc2 >= r2 && tc < NB_EPSILON)
		return 0;
	double h2 = r2 - oc2 + tc * tc;
	if (!(h2 > NB_EPSILON))
		return 0;
	double h = sqrt(h2);
	t[0] = tc - h;
	t[1] = tc + h;
	return 1;
}

static int in_range(double t)
{
	return t > -NB_MAX_DISTANCE && t < NB_MAX_DISTANCE;
}

/* The closing disc at end e (0: u = 0, 1: u = 1). */
static int closing_hit(const struct segment *s, int e, nb_vec3 o, nb_vec3 d, double *t)
{
	double dd = nb_v3_dot(d, s->end_dc[e]);
	if (!(fabs(dd) > NB_EPSILON))
		return 0;
	double od = nb_v3_dot(nb_v3_sub(o, s->end_c[e]), s->end_dc[e]);
	double k = -(od + s->end_r[e] * s->end_dr[e]) / dd;
	if (!in_range(k))
		return 0;
	nb_vec3 off = nb_v3_sub(nb_v3_madd(o, d, k), s->end_c[e]);
	if (!(nb_v3_dot(off, off) < s->end_r[e] * s->end_r[e]))
		return 0;
	*t = k;
	return 1;
}

/* Every hit of the line with segment si's closing discs and side, into c (room for 22). */
static int segment_hits(const struct sweep *sw, int si, nb_vec3 o, nb_vec3 d,
			struct cand *c)
{
	const struct segment *s = &sw->seg[si];
	int n = 0;
	double t;
	for (int e = 0; e < 2; e++)
		if (closing_hit(s, e, o, d, &t))
			c[n++] = (struct cand){t, e == 0 ? ON_START : ON_END, si, (double)e};
	double g[7], b[4], poly[11], root[10];
	sphere_polys(s, o, &d, g, b);
	envelope(b, g, s->deg, poly);
	int nr = 0;
	if (s->deg == 1)
		nr = unit_roots(poly, 2, root);
	else if (may_have_unit_root(poly, 10))
		nr = unit_roots(poly, 10, root);
	for (int i = 0; i < nr; i++) {
		double u = root[i];
		if (s->deg == 1 && fabs(b[1]) > 1e-4) {
			t = -(2.0 * g[2] * u + g[1]) / b[1];
			if (in_range(t))
				c[n++] = (struct cand){t, ON_SIDE_LINE, si, u};
			continue;
		}
		double ts[2];
		if (line_sphere(o, d, center_at(s, u), radius_at(s, u), ts)) {
			c[n++] = (struct cand){ts[0], ON_SIDE_SPHERE, si, u};
			c[n++] = (struct cand){ts[1], ON_SIDE_SPHERE, si, u};
		}
	}
	return n;
}

/* The normal (object space, not normalised; its sign is the surface's side) at q. */
static nb_vec3 local_normal(const struct sweep *sw, int on, int elem, double u, nb_vec3 q)
{
	const struct segment *s = &sw->seg[elem];
	switch (on) {
	case ON_SPHERE:
		return nb_v3_scale(nb_v3_sub(q, sw->joint[elem].center), 1.0 / sw->joint[elem].radius);
	case ON_START:
		return nb_v3_neg(s->end_dc[0]);
	case ON_END:
		return s->end_dc[1];
	case ON_SIDE_LINE:
		return nb_v3_sub(q, center_at(s, u));
	default:
		return nb_v3_scale(nb_v3_sub(q, center_at(s, u)), 1.0 / radius_at(s, u));
	}
}

static int push_cand(struct nb_isect_stack *st, const struct cand *c)
{
	struct nb_isect h = {0};
	h.t = c->t;
	h.part = c->on;
	h.elem = c->elem;
	h.w = c->u;
	return nb_isect_stack_push(st, &h);
}

/* Stable, as the hits arrive nearly sorted and ties keep the order POV-Ray finds them. */
static void sort_hits(struct nb_isect *v, int n)
{
	for (int i = 1; i < n; i++) {
		struct nb_isect h = v[i];
		int j = i;
		for (; j > 0 && v[j - 1].t > h.t; j--)
			v[j] = v[j - 1];
		v[j] = h;
	}
}

/* POV-Ray's count of the parts the line is in: the first hit is taken as an entry, and
 * a middle hit stays only where it enters from outside every part or leaves the last. */
static int keep_outer(const struct sweep *sw, struct nb_isect *v, int n, nb_vec3 o, nb_vec3 d)
{
	int inside = 1, i = 1;
	while (i < n - 1) {
		nb_vec3 q = nb_v3_madd(o, d, v[i].t);
		nb_vec3 nl = local_normal(sw, v[i].part, v[i].elem, v[i].w, q);
		int keep;
		if (nb_v3_dot(nl, d) < 0.0)
			keep = inside++ == 0;
		else
			keep = inside-- == 1;
		if (keep) {
			i++;
			continue;
		}
		for (int j = i + 1; j < n; j++)
			v[j - 1] = v[j];
		n--;
	}
	return n;
}

int nb_sphere_sweep_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			      int inv, struct nb_isect_stack *st)
{
	const struct sweep *sw = o->u.sweep.data;
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	double len = nb_v3_len(d);
	if (!(len > 0))
		return 0;
	d = nb_v3_scale(d, 1.0 / len);
	nb_vec3 inv_d = nb_shape_inv_dir(d);
	/* POV-Ray's room for hits; a segment whose hits would not fit is dropped. */
	int cap = (sw->n_joint + sw->n_seg) * 2 + 64, base = st->n, count = 0;
	struct cand c[22];
	for (int i = 0; i < sw->n_joint; i++) {
		double ts[2];
		if (!line_sphere(p, d, sw->joint[i].center, sw->joint[i].radius, ts) ||
		    count + 2 > cap)
			continue;
		for (int k = 0; k < 2; k++) {
			if (!in_range(ts[k]))
				continue;
			struct cand h = {ts[k], ON_SPHERE, i, 0.0};
			if (push_cand(st, &h) < 0)
				goto nomem;
			count++;
		}
	}
	for (int i = 0; i < sw->n_seg; i++) {
		if (!nb_bbox_hit(&sw->seg[i].box, p, inv_d, -INFINITY, INFINITY))
			continue;
		int n = segment_hits(sw, i, p, d, c);
		if (count + n > cap)
			continue;
		for (int k = 0; k < n; k++)
			if (push_cand(st, &c[k]) < 0)
				goto nomem;
		count += n;
	}
	if (count == 0)
		return 0;
	sort_hits(st->v + base, count);
	count = keep_outer(sw, st->v + base, count, p, d);
	int kept = base, part_inv = inv ? NB_PART_INVERTED : 0;
	for (int k = base; k < base + count; k++) {
		struct nb_isect *h = &st->v[k];
		double t = h->t / len;
		if (!(t > o->u.sweep.tolerance && t < tmax))
			continue;
		h->t = t;
		h->p = nb_ray_at(r, t);
		h->obj = o;
		h->part |= part_inv;
		st->v[kept++] = *h;
	}
	st->n = kept;
	return kept - base;
nomem:
	st->n = base;
	return -1;
}

int nb_sphere_sweep_inside(const struct nb_object *o, nb_vec3 pt, int inv)
{
	const struct sweep *sw = o->u.sweep.data;
	nb_vec3 q = nb_shape_local_point(o, pt);
	int in = 0;
	for (int i = 0; i < sw->n_seg && !in; i++) {
		const struct segment *s = &sw->seg[i];
		const struct nb_bbox *b = &s->box;
		if (q.x < b->lo.x || q.x > b->hi.x || q.y < b->lo.y || q.y > b->hi.y ||
		    q.z < b->lo.z || q.z > b->hi.z)
			continue;
		double g[7], root[6];
		sphere_polys(s, q, NULL, g, NULL);
		if (s->deg == 1)
			in = unit_roots(g, 2, root) > 0;
		else
			in = may_have_unit_root(g, 6) && unit_roots(g, 6, root) > 0;
	}
	return in != !!inv;
}

nb_vec3 nb_sphere_sweep_normal(const struct nb_object *o, const struct nb_isect *h)
{
	const struct sweep *sw = o->u.sweep.data;
	nb_vec3 q = nb_shape_local_point(o, h->p);
	return nb_shape_world_normal(o, local_normal(sw, NB_PART_FACE(h->part), h->elem, h->w, q));
}

/* POV-Ray's bounds: the modeling spheres' boxes, twice their radius for cubic_spline
 * (whose curve can leave its spheres' hull); rays are culled by them. */
struct nb_bbox nb_sphere_sweep_bbox(const struct nb_object *o)
{
	const struct sweep *sw = o->u.sweep.data;
	double k = o->u.sweep.spline == SWEEP_CATMULL_ROM ? 2.0 : 1.0;
	struct nb_bbox b = nb_bbox_empty();
	for (int i = 0; i < sw->n_model; i++)
		b = nb_bbox_union(b, nb_shape_sphere_bounds(o->trans, sw->model[i].center,
							    k * sw->model[i].radius));
	return b;
}
