/* julia.c: the ray search of julia_fractal, as POV-Ray 3.7's Fractal::All_Intersections
 * does it (read in its fractal.cpp; docs/povray-behaviour.md, "julia_fractal").
 *
 * The ray is taken to the object's space with a unit direction and clipped to the sphere
 * of radius^2 radius2 about the origin (POV-Ray's sphere test, so a ray leaving the sphere
 * misses). From the near end (no nearer than 1e-7) the search steps along the ray by the
 * distance estimate of each sample, never less than the precision, until the in-set test
 * changes; the crossing is then bisected down to 1e-7 and the normal is taken from the
 * orbit of the point on the inside of the crossing. A hit outside the clip objects is
 * skipped and the search goes on; one that is not a CSG child stops at its first hit.
 */
#include "scene/julia.h"
#include "scene/shape_int.h"

#include <stdlib.h>

/* Orbits up to this length live on the C stack; longer ones are allocated per ray. */
#define ORBIT_ON_STACK 128

struct orbit_buf {
	struct nb_julia_stack s;
	double local[8 * (ORBIT_ON_STACK + 1)];
	double *heap;
};

/* The orbit stack for n iterations, with room for the function values when the object
 * iterates a function (julia_math.c keeps them there). */
static int orbit_init(struct orbit_buf *b, const struct nb_object *o)
{
	int n = o->u.julia.iterations;
	double *m = b->local;
	b->heap = NULL;
	if (n > ORBIT_ON_STACK) {
		b->heap = malloc(8 * (size_t)(n + 1) * sizeof *m);
		if (!b->heap)
			return -1;
		m = b->heap;
	}
	b->s.x = m;
	b->s.y = m + (n + 1);
	b->s.z = m + 2 * (n + 1);
	b->s.w = m + 3 * (n + 1);
	b->s.fx = b->s.fy = b->s.fz = b->s.fw = NULL;
	b->s.nf = 0;
	if (nb_julia_keeps_f(o)) {
		b->s.fx = m + 4 * (n + 1);
		b->s.fy = m + 5 * (n + 1);
		b->s.fz = m + 6 * (n + 1);
		b->s.fw = m + 7 * (n + 1);
	}
	return 0;
}

struct search {
	const struct nb_object *o;
	const struct nb_ray *r;
	double tmax, scale; /* world t per local unit */
	int part, first_only, n;
	struct nb_isect_stack *st;
};

/* Records the hit at local point ip, depth `depth`, with the orbit in s. Returns 1 when
 * it passed the clip objects (pushed when within (NB_DEPTH_TOLERANCE, tmax): POV-Ray
 * keeps it and its caller drops it, so it still ends a first-hit search), 0 when clipped
 * away, -1 when out of memory. */
static int record(struct search *w, nb_vec3 ip, double depth, const struct nb_julia_stack *s)
{
	const struct nb_object *o = w->o;
	nb_vec3 p = ip, n = nb_julia_orbit_normal(o, s);
	if (o->trans) {
		p = nb_transform_point(o->trans, ip);
		n = nb_transform_normal(o->trans, n);
	}
	if (o->n_clip > 0 && !nb_shape_in_clip(o, p))
		return 0;
	int k = nb_shape_push(w->st, o, w->r, depth * w->scale, w->tmax, w->part);
	if (k <= 0)
		return k < 0 ? -1 : 1;
	struct nb_isect *h = &w->st->v[w->st->n - 1];
	double l = nb_v3_len(n);
	h->p = p;
	h->n = l > 0 ? nb_v3(n.x / l, n.y / l, n.z / l) : n;
	w->n++;
	return 1;
}

/* The search along p + t d, t in [depth, dmax]. */
static int march(struct search *w, nb_vec3 p, nb_vec3 d, double depth, double dmax,
		 struct nb_julia_stack *s)
{
	const struct nb_object *o = w->o;
	double prec = o->u.julia.precision, dist, dist_next;
	nb_vec3 next = nb_v3_madd(p, d, depth), ip;
	int cur = nb_julia_d_iterate(o, next, d, &dist, s), nxt, last = 0;
	if (cur) {
		/* starting inside: step just past the surface first */
		next = nb_v3_madd(next, d, 2.0 * NB_JULIA_TOLERANCE);
		depth += 2.0 * NB_JULIA_TOLERANCE;
		if (depth > dmax)
			return 0;
		cur = nb_julia_d_iterate(o, next, d, &dist, s);
	}
	while (depth < dmax) {
		/* step until the in-set test changes */
		for (;;) {
			if (dist < prec)
				dist = prec;
			depth += dist;
			if (depth > dmax)
				return 0;
			ip = next;
			next = nb_v3_madd(next, d, dist);
			nxt = nb_julia_d_iterate(o, next, d, &dist_next, s);
			if (nxt != cur) {
				depth -= dist;
				break;
			}
			dist = dist_next;
		}
		/* bisect: ip stays on the side the search came from */
		while (dist > NB_JULIA_TOLERANCE) {
			dist *= 0.5;
			nb_vec3 mid = nb_v3_madd(ip, d, dist);
			last = nb_julia_iterate(o, mid, s);
			if (last == cur) {
				ip = mid;
				depth += dist;
				if (depth > dmax)
					return 0;
			}
		}
		/* the normal comes from the orbit of the inside point */
		if (!cur) {
			ip = nb_v3_madd(ip, d, dist);
			depth += dist;
			nb_julia_iterate(o, ip, s);
		} else if (last != cur) {
			nb_julia_iterate(o, ip, s);
		}
		int k = record(w, ip, depth, s);
		if (k < 0)
			return -1;
		if (k > 0 && w->first_only)
			return 0;
		ip = next;
		dist = dist_next;
		cur = nxt;
	}
	return 0;
}

int nb_julia_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax, int flip,
		       struct nb_isect_stack *st)
{
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	double scale = 1.0;
	if (o->trans) {
		double l2 = nb_v3_dot(d, d);
		if (l2 == 0.0)
			return 0;
		if (l2 != 1.0) {
			scale = 1.0 / sqrt(l2);
			d = nb_v3_scale(d, scale);
		}
	}
	double t0, t1;
	if (!nb_sphere_unit_roots(p, d, nb_v3(0, 0, 0), o->u.julia.radius2, &t0, &t1) || t1 < NB_JULIA_TOLERANCE)
		return 0;
	if (t0 < NB_JULIA_TOLERANCE)
		t0 = NB_JULIA_TOLERANCE;
	struct orbit_buf b;
	if (orbit_init(&b, o))
		return -1;
	int inv = o->inverse ^ NB_FLIP_INV(flip);
	struct search w = {o, r, tmax, scale, inv ? NB_PART_INVERTED : 0,
			   !(flip & NB_FLIP_CHILD), 0, st};
	int rc = march(&w, p, d, t0, t1, &b.s);
	free(b.heap);
	return rc < 0 ? -1 : w.n;
}

int nb_julia_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	struct orbit_buf b;
	if (orbit_init(&b, o))
		return 0;
	int in = nb_julia_iterate(o, nb_shape_local_point(o, p), &b.s);
	free(b.heap);
	return in != inv;
}

nb_vec3 nb_julia_normal(const struct nb_object *o, const struct nb_isect *h)
{
	(void)o;
	return h->n;
}

struct nb_bbox nb_julia_bbox(const struct nb_object *o)
{
	double rad = sqrt(o->u.julia.radius2);
	struct nb_bbox b = {nb_v3(-rad, -rad, -rad), nb_v3(rad, rad, rad)};
	return nb_bbox_pad(o->trans ? nb_transform_bbox(o->trans, b) : b);
}
