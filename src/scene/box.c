/* box.c: axis-aligned boxes in local space (slab test).
 *
 * Faces are numbered x-low, x-high, y-low, y-high, z-low, z-high (0..5). Where two slab
 * crossings are within CLOSE_TOLERANCE of each other (a ray through an edge), POV-Ray picks
 * the face the ray meets most head-on instead of whichever slab came last, which keeps
 * box corners free of wrong normals; that rule is reproduced here. A ray starting inside
 * gives one hit (the exit); a ray whose direction component is within EPSILON of zero is
 * tested against that slab by its origin alone.
 *
 * POV-Ray moves and scales a box's corners instead of keeping a transform, so a box whose
 * transform only scales and translates (a diagonal linear part) is intersected in world
 * space with transformed corners, which keeps edge pixels the same as POV-Ray's.
 */
#include "scene/shape_int.h"

#define CLOSE_TOLERANCE 1.0e-6
#define BOUND_HUGE 2.0e10

enum { X0, X1, Y0, Y1, Z0, Z1 };

struct slab_state {
	double tmin, tmax;
	int smin, smax;
};

/* Intersects one slab; returns 0 when the ray misses the box. `axis` > 0 enables the
 * tie-break with faces of earlier axes, which prefers the face the ray meets most head-on:
 * ad[k] is |d| along axis k, so a face's squareness is ad[side / 2]. */
static inline int slab(struct slab_state *s, int axis, double lo, double hi, double p, double dd,
		       const double ad[3])
{
	double head_on = ad[axis];
	if (!(head_on > NB_EPSILON))
		return p >= lo && p <= hi;
	/* Entering through `near`, leaving through `far`. */
	double t_far = ((dd < 0 ? lo : hi) - p) / dd;
	double t_near = ((dd < 0 ? hi : lo) - p) / dd;
	int far_side = 2 * axis + (dd < 0 ? 0 : 1);
	int near_side = 2 * axis + (dd < 0 ? 1 : 0);
	double close = axis > 0 ? CLOSE_TOLERANCE : 0.0;

	if (t_far < s->tmin)
		return 0;
	if (t_far <= s->tmax - close) {
		s->smax = far_side;
		s->tmax = t_far;
	} else if (axis > 0 && t_far <= s->tmax + close && head_on > ad[s->smax / 2]) {
		s->smax = far_side;
	}
	if (t_near >= s->tmin + close) {
		if (t_near > s->tmax)
			return 0;
		s->smin = near_side;
		s->tmin = t_near;
	} else if (axis > 0 && t_near >= s->tmin - close && head_on > ad[s->smin / 2]) {
		s->smin = near_side;
	}
	return 1;
}

/* Whether trans only scales and translates along the axes. */
static int axis_aligned(const struct nb_transform *t)
{
	return t->m[0][1] == 0 && t->m[0][2] == 0 && t->m[1][0] == 0 && t->m[1][2] == 0 &&
	       t->m[2][0] == 0 && t->m[2][1] == 0;
}

/* The box to intersect and the ray in its frame: world corners when the transform is
 * axis-aligned (or absent), local ones otherwise. Returns whether the frame is world. */
static int frame(const struct nb_object *o, nb_vec3 *lo, nb_vec3 *hi)
{
	*lo = o->u.box.lo;
	*hi = o->u.box.hi;
	if (!o->trans)
		return 1;
	if (!axis_aligned(o->trans))
		return 0;
	double a[3] = {lo->x, lo->y, lo->z}, b[3] = {hi->x, hi->y, hi->z};
	for (int k = 0; k < 3; k++) {
		double s = o->trans->m[k][k], t = o->trans->m[k][3];
		double p = a[k] * s + t, q = b[k] * s + t;
		a[k] = p < q ? p : q;
		b[k] = p < q ? q : p;
	}
	*lo = nb_v3(a[0], a[1], a[2]);
	*hi = nb_v3(b[0], b[1], b[2]);
	return 1;
}

int nb_box_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		     int inv, struct nb_isect_stack *st)
{
	nb_vec3 p = r->o, d = r->d, lo, hi;
	if (!frame(o, &lo, &hi))
		nb_shape_local_ray(o, r, &p, &d);
	struct slab_state s = {0.0, BOUND_HUGE, X0, X0};
	const double ad[3] = { fabs(d.x), fabs(d.y), fabs(d.z) };
	if (!slab(&s, 0, lo.x, hi.x, p.x, d.x, ad) || !slab(&s, 1, lo.y, hi.y, p.y, d.y, ad) ||
	    !slab(&s, 2, lo.z, hi.z, p.z, d.z, ad))
		return 0;
	if (s.tmax < NB_DEPTH_TOLERANCE)
		return 0;
	int flag = inv ? NB_PART_INVERTED : 0, n = 0;
	int k = nb_shape_push(st, o, r, s.tmin, tmax, s.smin | flag);
	if (k < 0)
		return -1;
	n += k;
	k = nb_shape_push(st, o, r, s.tmax, tmax, s.smax | flag);
	if (k < 0)
		return -1;
	return n + k;
}

int nb_box_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	nb_vec3 q = p, lo, hi;
	if (!frame(o, &lo, &hi))
		q = nb_shape_local_point(o, p);
	/* The surface counts as inside. */
	int in = q.x >= lo.x && q.x <= hi.x && q.y >= lo.y && q.y <= hi.y && q.z >= lo.z &&
		 q.z <= hi.z;
	return in != inv;
}

nb_vec3 nb_box_normal(const struct nb_object *o, const struct nb_isect *h)
{
	int side = NB_PART_FACE(h->part);
	double s = (side & 1) ? 1.0 : -1.0;
	nb_vec3 n = nb_v3(0, 0, 0);
	if (side / 2 == 0)
		n.x = s;
	else if (side / 2 == 1)
		n.y = s;
	else
		n.z = s;
	nb_vec3 lo, hi;
	/* Faces of world-frame boxes are already world faces. */
	return frame(o, &lo, &hi) ? n : nb_shape_world_normal(o, n);
}

struct nb_bbox nb_box_bbox(const struct nb_object *o)
{
	struct nb_bbox b = {o->u.box.lo, o->u.box.hi};
	if (o->trans)
		b = nb_transform_bbox(o->trans, b);
	return nb_bbox_pad(b);
}

/* POV-Ray's Box::UVCoord: the point scaled to the unit cube, then each face placed on a
 * 4 x 3 grid like an unfolded cube, none mirrored when seen from outside. */
void nb_box_uv(const struct nb_object *o, const struct nb_isect *h, double uv[2])
{
	nb_vec3 q = h->p, lo, hi;
	if (!frame(o, &lo, &hi))
		q = nb_shape_local_point(o, h->p);
	double x = (q.x - lo.x) / (hi.x - lo.x), y = (q.y - lo.y) / (hi.y - lo.y),
	       z = (q.z - lo.z) / (hi.z - lo.z);
	switch (NB_PART_FACE(h->part)) {
	case X0: uv[0] = z / 4.0; uv[1] = 1.0 / 3.0 + y / 3.0; break;
	case X1: uv[0] = 3.0 / 4.0 - z / 4.0; uv[1] = 1.0 / 3.0 + y / 3.0; break;
	case Y0: uv[0] = 1.0 / 4.0 + x / 4.0; uv[1] = z / 3.0; break;
	case Y1: uv[0] = 1.0 / 4.0 + x / 4.0; uv[1] = 3.0 / 3.0 - z / 3.0; break;
	case Z0: uv[0] = 1.0 - x / 4.0; uv[1] = 1.0 / 3.0 + y / 3.0; break;
	default: uv[0] = 1.0 / 4.0 + x / 4.0; uv[1] = 1.0 / 3.0 + y / 3.0; break;
	}
}
