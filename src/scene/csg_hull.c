/* csg_hull.c: the box of an intersection's solid when its planes close it.
 *
 * Every plane child of an intersection is a half-space, whose box is infinite unless the
 * plane is axis-aligned, so the box of a polyhedron made of tilted planes (shapes2.inc's
 * Octahedron, Icosahedron...) used to come out infinite and every shadow ray of the scene
 * tested all its faces. Here the half-spaces (and the boxes of the other children's solids)
 * are taken together: the box of their common part is the box of its vertices, each the
 * meeting point of three of the bounding planes. A huge cube is added so the part is
 * always a closed polytope; when a vertex ends up on the cube the part is open and the
 * box stays infinite.
 *
 * The box only culls: a hit survives only where it is inside every child, and for a plane
 * that means s < EPSILON with s its local signed distance, which in world space is the
 * half-space wn . x <= wd + EPSILON (wn through the inverse transpose, so s = wn . x - wd
 * exactly, up to rounding). The vertices are accepted with a relative tolerance and the
 * box is widened by 1e-6 of its size, so rounding never puts a surviving hit outside it.
 */
#include "scene/shape_int.h"

#define HULL_MAX 64		/* constraints; more planes than this keep the box infinite */
#define HULL_CUBE 1.0e7		/* the closing cube's half-width (NB_MAX_DISTANCE) */

struct half {
	nb_vec3 a;
	double b; /* a . x <= b */
};

static void add(struct half *h, int *n, nb_vec3 a, double b)
{
	if (*n < HULL_MAX) {
		h[*n].a = a;
		h[*n].b = b;
	}
	(*n)++;
}

static void add_box(struct half *h, int *n, struct nb_bbox b)
{
	double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
	for (int k = 0; k < 3; k++) {
		nb_vec3 e = nb_v3(k == 0, k == 1, k == 2);
		if (hi[k] < HULL_CUBE)
			add(h, n, e, hi[k]);
		if (lo[k] > -HULL_CUBE)
			add(h, n, nb_v3_neg(e), -lo[k]);
	}
}

/* The vertex where three planes meet, by Cramer's rule; 0 when they are (near) parallel. */
static int meet(const struct half *p, const struct half *q, const struct half *r, nb_vec3 *v)
{
	nb_vec3 qr = nb_v3_cross(q->a, r->a);
	double det = nb_v3_dot(p->a, qr);
	double scale = sqrt(nb_v3_dot(p->a, p->a) * nb_v3_dot(q->a, q->a) * nb_v3_dot(r->a, r->a));
	if (!(fabs(det) > 1e-12 * scale))
		return 0;
	nb_vec3 s = nb_v3_add(nb_v3_add(nb_v3_scale(qr, p->b),
					nb_v3_scale(nb_v3_cross(r->a, p->a), q->b)),
			      nb_v3_scale(nb_v3_cross(p->a, q->a), r->b));
	*v = nb_v3_scale(s, 1.0 / det);
	return 1;
}

static int feasible(const struct half *h, int n, nb_vec3 v)
{
	double size = fabs(v.x) + fabs(v.y) + fabs(v.z);
	for (int k = 0; k < n; k++) {
		double len = sqrt(nb_v3_dot(h[k].a, h[k].a));
		if (nb_v3_dot(h[k].a, v) - h[k].b > 1e-7 * (1.0 + fabs(h[k].b) + len * size))
			return 0;
	}
	return 1;
}

struct nb_bbox nb_csg_hull_bounds(const struct nb_object *o, int inv)
{
	struct half h[HULL_MAX];
	int n = 0;
	struct nb_bbox others = nb_bbox_infinite();
	int planes = 0;
	for (int i = 0; i < o->u.csg.n; i++) {
		const struct nb_object *c = o->u.csg.children[i];
		if (c->kind != NB_SHAPE_PLANE) {
			others = nb_bbox_intersect(others, nb_csg_solid_bounds(c, inv));
			continue;
		}
		/* A clip only shrinks the plane's inside; bounds do not change it. */
		nb_vec3 ln = c->u.plane.normal;
		double ld = c->u.plane.distance;
		nb_vec3 wn = ln;
		double wd = ld;
		if (c->trans) {
			wn = nb_transform_normal(c->trans, ln);
			/* s = ln . (M^-1 x) - ld = wn . x + ln . (M^-1 0) - ld */
			wd = ld - nb_v3_dot(ln, nb_transform_inv_point(c->trans, nb_v3(0, 0, 0)));
		}
		if (c->inverse ^ inv) {
			wn = nb_v3_neg(wn);
			wd = -wd;
		}
		add(h, &n, wn, wd + NB_EPSILON);
		planes++;
	}
	if (planes == 0 || nb_bbox_is_empty(others))
		return nb_bbox_infinite();
	add_box(h, &n, others);
	for (int k = 0; k < 3; k++) {
		nb_vec3 e = nb_v3(k == 0, k == 1, k == 2);
		add(h, &n, e, HULL_CUBE);
		add(h, &n, nb_v3_neg(e), HULL_CUBE);
	}
	if (n > HULL_MAX)
		return nb_bbox_infinite();
	struct nb_bbox b = nb_bbox_empty();
	for (int i = 0; i < n; i++)
		for (int j = i + 1; j < n; j++)
			for (int k = j + 1; k < n; k++) {
				nb_vec3 v;
				if (meet(&h[i], &h[j], &h[k], &v) && feasible(h, n, v))
					b = nb_bbox_union(b, (struct nb_bbox){v, v});
			}
	/* No vertex: the planes may leave nothing, but rounding is not trusted to say so. */
	if (nb_bbox_is_empty(b) || nb_bbox_is_infinite(b) || !(b.hi.x < 0.5 * HULL_CUBE) ||
	    !(b.lo.x > -0.5 * HULL_CUBE) || !(b.hi.y < 0.5 * HULL_CUBE) ||
	    !(b.lo.y > -0.5 * HULL_CUBE) || !(b.hi.z < 0.5 * HULL_CUBE) ||
	    !(b.lo.z > -0.5 * HULL_CUBE))
		return nb_bbox_infinite();
	double pad = 1e-6 * (1.0 + fmax(fmax(fabs(b.lo.x), fabs(b.hi.x)),
				     fmax(fmax(fabs(b.lo.y), fabs(b.hi.y)),
					  fmax(fabs(b.lo.z), fabs(b.hi.z)))));
	b.lo = nb_v3_sub(b.lo, nb_v3(pad, pad, pad));
	b.hi = nb_v3_add(b.hi, nb_v3(pad, pad, pad));
	return b;
}
