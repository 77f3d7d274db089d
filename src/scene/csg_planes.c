/* csg_planes.c: intersections, made fast when their children are planes.
 *
 * An intersection keeps a child's hit only where it is inside every other child; for a
 * polyhedron of n planes that is n hits per ray and n - 1 inside tests for each survivor,
 * every plane taking the ray or the point to its local space. Here each plane's signed
 * distance along the ray is first taken in world space from its prepared world form
 * (nb_plane_prepare): s(t) = s0 + t nd, which differs from what the exact code computes by
 * less than the margin m0 + t m1 (1e8 times the rounding of either). Then
 *
 * - a plane whose hit lies, whatever its rounding, where another plane is certainly
 *   outside (s > EPSILON + margin over the whole band where the hit can be) is not
 *   intersected at all: its hit would have been dropped;
 * - for a plane's hit (a point exactly ray_at(t)), another plane with s < -margin is
 *   certainly inside and one with s > EPSILON + margin certainly outside, without its
 *   exact test.
 *
 * Everything else (other children, and planes within the margin) takes the exact test, so
 * the hits kept, their order and their values are those of the plain loop in csg.c.
 */
#include "scene/shape_int.h"

struct est {
	double s0, nd, m0, m1; /* inside is s < EPSILON (the inversion folded in) */
};

static int simple_plane(const struct nb_object *c)
{
	return c->kind == NB_SHAPE_PLANE && c->n_clip == 0 && c->n_bound == 0 &&
	       !c->bound_bbox_only;
}

static double max_abs(nb_vec3 v)
{
	double x = fabs(v.x), y = fabs(v.y), z = fabs(v.z);
	double m = x > y ? x : y;
	return m > z ? m : z;
}

static void est_init(struct est *e, const struct nb_object *c, const struct nb_ray *r,
		     double ao, double ad, int inv)
{
	const struct nb_object *pc = c;
	struct nb_object tmp;
	if (!(c->u.plane.err_a > 0.0)) { /* never prepared (nb_object_update_bbox does it) */
		tmp = *c;
		nb_plane_prepare(&tmp);
		pc = &tmp;
	}
	double sign = (c->inverse ^ inv) ? -1.0 : 1.0;
	nb_vec3 wn = pc->u.plane.world_normal;
	e->s0 = sign * (nb_v3_dot(wn, r->o) - pc->u.plane.world_distance);
	e->nd = sign * nb_v3_dot(wn, r->d);
	e->m0 = pc->u.plane.err_b + pc->u.plane.err_a * ao;
	e->m1 = pc->u.plane.err_a * ad;
}

/* Certainly outside at every t of [lo, hi] (t >= 0): the margin is linear there too.
 * NaN answers no. */
static int outside_over(const struct est *e, double lo, double hi)
{
	double glo = e->s0 + lo * e->nd - NB_EPSILON - (e->m0 + lo * e->m1);
	double ghi = e->s0 + hi * e->nd - NB_EPSILON - (e->m0 + hi * e->m1);
	return glo > 0.0 && ghi > 0.0;
}

/* Whether plane i certainly yields no surviving hit in (0, tmax). */
static int plane_dropped(const struct est *q, const unsigned char *ok, int n, int i,
			 double tmax, int *hint)
{
	const struct est *e = &q[i];
	double dp = fabs(e->nd), sp = e->nd > 0.0 ? e->s0 : -e->s0;
	if (!(dp > e->m1))
		return 0;
	/* The band |s(t)| <= margin(t), where the exact hit lies, clipped to t >= 0. */
	double lo = -(sp + e->m0) / (dp + e->m1), hi = (e->m0 - sp) / (dp - e->m1);
	if (!(lo > 0.0))
		lo = 0.0;
	if (hi < lo || lo >= tmax)
		return 1;
	if (*hint >= 0 && *hint != i && ok[*hint] && outside_over(&q[*hint], lo, hi))
		return 1;
	for (int j = 0; j < n; j++)
		if (j != i && ok[j] && outside_over(&q[j], lo, hi)) {
			*hint = j;
			return 1;
		}
	return 0;
}

/* A hit of plane `self` at h (on the ray) survives the other children. */
static int plane_hit_survives(const struct nb_object *o, const struct est *q,
			      const unsigned char *ok, int self, const struct nb_isect *h, int inv)
{
	int n = o->u.csg.n;
	double t = h->t;
	for (int j = 0; j < n; j++) {
		if (j == self)
			continue;
		if (ok[j]) {
			double s = q[j].s0 + t * q[j].nd, m = q[j].m0 + t * q[j].m1;
			if (s < -m)
				continue;
			if (s > NB_EPSILON + m)
				return 0;
		}
		if (!nb_object_inside_flip(o->u.csg.children[j], h->p, inv))
			return 0;
	}
	return 1;
}

/* Any other child's hit: every test exact, the last rejecter asked first. */
static int hit_survives(const struct nb_object *o, int self, nb_vec3 p, int inv, int *hint)
{
	int n = o->u.csg.n, first = *hint;
	if (first >= 0 && first != self && !nb_object_inside_flip(o->u.csg.children[first], p, inv))
		return 0;
	for (int j = 0; j < n; j++) {
		if (j == self || j == first)
			continue;
		if (!nb_object_inside_flip(o->u.csg.children[j], p, inv)) {
			*hint = j;
			return 0;
		}
	}
	return 1;
}

int nb_csg_intersect_planes(const struct nb_object *o, const struct nb_ray *r, double tmax,
			    int flip, int inv, struct nb_isect_stack *st)
{
	struct est q[NB_CSG_PLANES_MAX];
	unsigned char ok[NB_CSG_PLANES_MAX];
	int n = o->u.csg.n, total = 0, hint = -1, drop_hint = -1;
	int mode = flip & ~1; /* the ray's kind passes down with the inversion */
	double ao = max_abs(r->o), ad = max_abs(r->d);
	for (int i = 0; i < n; i++) {
		ok[i] = (unsigned char)simple_plane(o->u.csg.children[i]);
		if (ok[i])
			est_init(&q[i], o->u.csg.children[i], r, ao, ad, inv);
	}
	nb_vec3 inv_d = nb_shape_inv_dir(r->d);
	for (int i = 0; i < n; i++) {
		const struct nb_object *c = o->u.csg.children[i];
		if (!nb_bbox_hit(nb_cull_box(c, flip), r->o, inv_d, 0.0, tmax))
			continue;
		int start = st->n, k;
		if (ok[i]) {
			if (plane_dropped(q, ok, n, i, tmax, &drop_hint))
				continue;
			nb_vec3 p, d;
			nb_shape_local_ray(c, r, &p, &d);
			k = nb_plane_intersect_local(c, r, p, d, tmax, c->inverse ^ inv, st);
		} else {
			k = nb_object_intersect_flip(c, r, tmax, inv | mode | NB_FLIP_CHILD, st);
		}
		if (k < 0)
			return -1;
		int keep = start;
		for (int h = start; h < st->n; h++) {
			int in = ok[i] ? plane_hit_survives(o, q, ok, i, &st->v[h], inv)
				       : hit_survives(o, i, st->v[h].p, inv, &hint);
			if (in)
				st->v[keep++] = st->v[h];
		}
		st->n = keep;
		total += st->n - start;
	}
	return total;
}
