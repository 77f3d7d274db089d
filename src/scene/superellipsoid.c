/* superellipsoid.c: Barr's superquadric ellipsoid `superellipsoid { <e, n> }`, the set
 *   (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) <= 1
 * inside the unit box.
 *
 * As in POV-Ray 3.7 (read in its super.cpp): the implicit function is evaluated as
 * g(g(|x|, |y|, 2/e), |z|, 2/n) - 1 with g(a, b, p) = max * (1 + (min/max)^p)^(1/p),
 * which stays finite for tiny exponents. The ray (local, direction normalised) is clipped
 * to the box [-1.01, 1.01]^3 (starting no nearer than 1e-4) and cut further where it
 * crosses the planes x = 0, y = 0, z = 0, x = +-y, x = +-z and y = +-z, inside which the
 * surface is well behaved; the function is sampled at the sorted cut points, a sign change
 * between two neighbours is refined by a mix of secant and bisection steps (20 at most),
 * and where the sign does not change a few secant steps from the near end look for a
 * grazing root. A value within 1e-10 of zero at a sample is a hit itself. Hits must lie in
 * (1e-4, 1e7) in world t and pass the clip objects; a superellipsoid that is not a CSG
 * child stops at the first such hit. The inside is f < 1e-10; the normal is POV-Ray's
 * closed-form gradient; the bounds are the box [-1.0001, 1.0001]^3 transformed.
 */
#include "scene/shape_int.h"

#include <stdlib.h>

#define SE_DEPTH_TOLERANCE 1.0e-4
#define SE_ZERO_TOLERANCE 1.0e-10
#define SE_MIN_VALUE -1.01
#define SE_MAX_VALUE 1.01
#define SE_MAX_ITERATIONS 20
#define SE_PLANES 9

/* The planes n . p = 0 that cut the superellipsoid into well-behaved pieces. */
static const double cut_planes[SE_PLANES][3] = {
	{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1},
	{1, 0, 0}, {0, 1, 0}, {0, 0, 1},
};

/* x^e, with small integer exponents by multiplication (POV-Ray's power()). */
static double power(double x, double e)
{
	int i = (int)e;
	if (e != (double)i)
		return pow(x, e);
	double b = x;
	switch (i) {
	case 0: return 1.0;
	case 1: return b;
	case 2: return b * b;
	case 3: return b * b * b;
	case 4: b *= b; return b * b;
	case 5: b *= b; return b * b * x;
	case 6: b *= b; return b * b * b;
	default: return pow(x, e);
	}
}

static double g(double x, double y, double e)
{
	double v = 0.0;
	if (x > y) {
		v = 1 + power(y / x, e);
		if (v != 1)
			v = power(v, 1 / e);
		v *= x;
	} else if (y != 0) {
		v = 1 + power(x / y, e);
		if (v != 1)
			v = power(v, 1 / e);
		v *= y;
	}
	return v;
}

double nb_superellipsoid_value(const struct nb_object *o, nb_vec3 p)
{
	const double *e = o->u.superellipsoid.power;
	return g(g(fabs(p.x), fabs(p.y), e[0]), fabs(p.z), e[2]) - 1;
}

/* One slab of POV-Ray's box test, narrowing [*lo, *hi]; returns 0 for a miss. */
static int slab(double p, double d, double *lo, double *hi)
{
	if (!(fabs(d) > NB_EPSILON))
		return p >= SE_MIN_VALUE && p <= SE_MAX_VALUE;
	double t0, t1;
	if (d > NB_EPSILON) {
		t0 = (SE_MIN_VALUE - p) / d;
		t1 = (SE_MAX_VALUE - p) / d;
	} else {
		t1 = (SE_MIN_VALUE - p) / d;
		t0 = (SE_MAX_VALUE - p) / d;
	}
	if (t1 < *hi) {
		if (t1 < NB_EPSILON)
			return 0;
		if (t0 > *lo) {
			if (t0 > t1)
				return 0;
			*lo = t0;
		} else if (*lo > t1) {
			return 0;
		}
		*hi = t1;
	} else if (t0 > *lo) {
		if (t0 > *hi)
			return 0;
		*lo = t0;
	}
	return 1;
}

/* POV-Ray's intersect_box: the x slab sets the interval (or leaves it unbounded), the
 * y and z slabs narrow it. */
static int box_span(nb_vec3 p, nb_vec3 d, double *t1, double *t2)
{
	if (fabs(d.x) > NB_EPSILON) {
		if (d.x > NB_EPSILON) {
			*t1 = (SE_MIN_VALUE - p.x) / d.x;
			*t2 = (SE_MAX_VALUE - p.x) / d.x;
		} else {
			*t2 = (SE_MIN_VALUE - p.x) / d.x;
			*t1 = (SE_MAX_VALUE - p.x) / d.x;
		}
		if (*t2 < NB_EPSILON || *t1 > *t2)
			return 0;
	} else {
		if (p.x < SE_MIN_VALUE || p.x > SE_MAX_VALUE)
			return 0;
		*t1 = -2.0e10;
		*t2 = 2.0e10;
	}
	return slab(p.y, d.y, t1, t2) && slab(p.z, d.z, t1, t2);
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x == y ? 0 : 1;
}

/* Adds the cut-plane crossings within [lo, hi] (widened by a hair) and sorts. */
static int cut_points(nb_vec3 p, nb_vec3 d, int n, double *dist, double lo, double hi)
{
	double w = NB_EPSILON * (hi - lo);
	lo -= w;
	hi += w;
	for (int i = 0; i < SE_PLANES; i++) {
		const double *c = cut_planes[i];
		double dn = d.x * c[0] + d.y * c[1] + d.z * c[2];
		if (fabs(dn) < NB_EPSILON)
			continue;
		double t = -(p.x * c[0] + p.y * c[1] + p.z * c[2]) / dn;
		if (t >= lo && t <= hi)
			dist[n++] = t;
	}
	qsort(dist, (size_t)n, sizeof *dist, cmp_double);
	return n;
}

/* A root between p0 (value v0) and p1 (v1) of opposite signs: secant and midpoint each
 * step, keeping whichever bracket is tighter. */
static nb_vec3 refine(const struct nb_object *o, double v0, nb_vec3 p0, double v1, nb_vec3 p1)
{
	for (int i = 0; i < SE_MAX_ITERATIONS; i++) {
		if (fabs(v0) < SE_ZERO_TOLERANCE)
			return p0;
		if (fabs(v1) < SE_ZERO_TOLERANCE)
			return p1;
		double x = fabs(v0) / fabs(v1 - v0);
		nb_vec3 p2 = nb_v3_add(p0, nb_v3_scale(nb_v3_sub(p1, p0), x));
		double v2 = nb_superellipsoid_value(o, p2);
		nb_vec3 p3 = nb_v3_add(p0, nb_v3_scale(nb_v3_sub(p1, p0), 0.5));
		double v3 = nb_superellipsoid_value(o, p3);
		if (v2 * v3 < 0.0) {
			v0 = v2, p0 = p2;
			v1 = v3, p1 = p3;
		} else if (fabs(v2) < fabs(v3)) {
			if (v0 * v2 < 0)
				v1 = v2, p1 = p2;
			else
				v0 = v2, p0 = p2;
		} else {
			if (v0 * v3 < 0)
				v1 = v3, p1 = p3;
			else
				v0 = v3, p0 = p3;
		}
	}
	return fabs(v0) < fabs(v1) ? p0 : p1;
}

/* No sign change between t0 (value v0 at p0) and t1: secant steps from t0 looking for a
 * root the samples straddled. Returns 1 with *t (local) when one is found. */
static int grazing(const struct nb_object *o, nb_vec3 p, nb_vec3 d, double t0, nb_vec3 p0,
		   double v0, double t1, double *t)
{
	double dt0 = t0, dt1 = t0 + 0.0001 * (t1 - t0), maxdelta = t1 - t0;
	for (int i = 0; dt0 < t1 && i < SE_MAX_ITERATIONS; i++) {
		nb_vec3 p1 = nb_v3_madd(p, d, dt1);
		double v1 = nb_superellipsoid_value(o, p1);
		if (v0 * v1 < 0) {
			*t = nb_v3_len(nb_v3_sub(refine(o, v0, p0, v1, p1), p));
			return 1;
		}
		if (fabs(v1) < SE_ZERO_TOLERANCE) {
			*t = dt1;
			return 1;
		}
		if ((v0 > 0.0 && v1 > v0) || (v0 < 0.0 && v1 < v0) || v1 == v0)
			return 0;
		double delta = v1 * (dt1 - dt0) / (v1 - v0);
		if (fabs(delta) > maxdelta)
			return 0;
		v0 = v1;
		dt0 = dt1;
		dt1 -= delta;
	}
	return 0;
}

struct walk {
	const struct nb_object *o;
	const struct nb_ray *r;
	double len, tmax;
	int part, first_only, n;
	struct nb_isect_stack *st;
};

/* POV-Ray's insert_hit at local depth t: 1 when the hit counts (in range and inside
 * the clip objects), 0 when not, -1 when out of memory. */
static int insert(struct walk *w, double t)
{
	double depth = t / w->len;
	if (!(depth > SE_DEPTH_TOLERANCE && depth < NB_MAX_DISTANCE))
		return 0;
	nb_vec3 ip = nb_ray_at(w->r, depth);
	if (w->o->n_clip > 0 && !nb_shape_in_clip(w->o, ip))
		return 0;
	int k = nb_shape_push(w->st, w->o, w->r, depth, w->tmax, w->part);
	if (k < 0)
		return -1;
	w->n += k;
	return 1;
}

int nb_superellipsoid_intersect(const struct nb_object *o, const struct nb_ray *r,
				double tmax, int flip, struct nb_isect_stack *st)
{
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	double len = nb_v3_len(d);
	if (!(len > 0))
		return 0;
	d = nb_v3_scale(d, 1.0 / len);
	double t1, t2;
	if (!box_span(p, d, &t1, &t2) || t2 < SE_DEPTH_TOLERANCE)
		return 0;
	if (t1 < SE_DEPTH_TOLERANCE)
		t1 = SE_DEPTH_TOLERANCE;
	double dist[SE_PLANES + 2] = {t1, t2};
	int cnt = cut_points(p, d, 2, dist, t1, t2);
	if (cnt <= 1)
		return 0;
	int inv = o->inverse ^ NB_FLIP_INV(flip);
	struct walk w = {o, r, len, tmax, inv ? NB_PART_INVERTED : 0,
			 !(flip & NB_FLIP_CHILD), 0, st};
	nb_vec3 p0 = nb_v3_madd(p, d, dist[0]);
	double v0 = nb_superellipsoid_value(o, p0);
	int k;
	if (fabs(v0) < SE_ZERO_TOLERANCE && (k = insert(&w, dist[0])) != 0)
		if (k < 0 || w.first_only)
			return k < 0 ? -1 : w.n;
	for (int i = 1; i < cnt; i++) {
		nb_vec3 p1 = nb_v3_madd(p, d, dist[i]);
		double v1 = nb_superellipsoid_value(o, p1), t;
		k = 0;
		if (fabs(v1) < SE_ZERO_TOLERANCE) {
			k = insert(&w, dist[i]);
		} else if (v0 * v1 < 0.0) {
			k = insert(&w, nb_v3_len(nb_v3_sub(refine(o, v0, p0, v1, p1), p)));
		} else if (grazing(o, p, d, dist[i - 1], p0, v0, dist[i], &t)) {
			k = insert(&w, t);
			if (k == 0)
				break;
		}
		if (k < 0)
			return -1;
		if (k > 0 && w.first_only)
			return w.n;
		v0 = v1;
		p0 = p1;
	}
	return w.n;
}

int nb_superellipsoid_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	int in = nb_superellipsoid_value(o, nb_shape_local_point(o, p)) < NB_EPSILON;
	return in != !!inv;
}

nb_vec3 nb_superellipsoid_normal(const struct nb_object *o, const struct nb_isect *h)
{
	const double *e = o->u.superellipsoid.power;
	nb_vec3 q = nb_shape_local_point(o, h->p);
	double r = 0.0, z2n = 0.0;
	if (q.z != 0) {
		z2n = power(fabs(q.z), e[2]);
		q.z = z2n / q.z;
	}
	if (fabs(q.x) > fabs(q.y)) {
		r = power(fabs(q.y / q.x), e[0]);
		q.x = (1 - z2n) / q.x;
		q.y = q.y ? (1 - z2n) * r / q.y : 0;
	} else if (q.y != 0) {
		r = power(fabs(q.x / q.y), e[0]);
		q.x = q.x ? (1 - z2n) * r / q.x : 0;
		q.y = (1 - z2n) / q.y;
	}
	if (q.z != 0)
		q.z *= 1 + r;
	return nb_shape_world_normal(o, q);
}

struct nb_bbox nb_superellipsoid_bbox(const struct nb_object *o)
{
	struct nb_bbox b = {nb_v3(-1.0001, -1.0001, -1.0001), nb_v3(1.0001, 1.0001, 1.0001)};
	return o->trans ? nb_transform_bbox(o->trans, b) : b;
}
