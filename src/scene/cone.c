/* cone.c: cylinders and cones, capped or `open`.
 *
 * Like POV-Ray, both are solved in a canonical frame: z runs along the axis and x, y are
 * scaled by the radius, so a cylinder is x^2 + y^2 = 1 with 0 <= z <= 1 and a cone is
 * x^2 + y^2 = z^2 with dist <= z <= 1, its apex at the origin and its larger end at z = 1
 * (the ends are swapped when the cap is the smaller one). Cones whose radii differ by less
 * than EPSILON, or so little that the slope vanishes, become cylinders of the cap radius,
 * as in POV-Ray. The ray direction is normalised in the canonical frame and POV-Ray's
 * tolerances apply there (roots beyond 1e-9, EPSILON for parallel rays); depths are scaled
 * back to the ray's own units.
 *
 * The frame is one matrix, built as POV-Ray builds it (nb_transform_coordinate_frame, then
 * the object's own transform composed after it), and world points go through its inverse
 * in one step, as in POV-Ray's Cone::Intersect. The same arithmetic gives the same
 * roundings, so where a cylinder's end lies exactly on a plane (a flame's container
 * standing on the floor) the same pixels find the cap or the plane first as in POV-Ray.
 * nb_scene_prepare caches the frame; parse-time calls (trace, inside) build it per call.
 */
#include "scene/shape_int.h"

#define CONE_TOLERANCE 1.0e-9

enum { BASE_HIT = 1, CAP_HIT = 2, SIDE_HIT = 3 };

struct nb_cone_frame {
	struct nb_transform t; /* canonical space to world space (object transform included) */
	const struct nb_transform *for_trans; /* the object's trans when built */
	double dist;           /* canonical z of the small end (0 for cylinders) */
	int cylinder, closed, valid;
};

/* POV-Ray's Compute_Cone_Data and Compute_Cylinder_Data. valid is 0 for degenerate input
 * (coincident ends, zero radius): such a shape has no surface. */
static void frame_build(struct nb_cone_frame *f, const struct nb_object *o)
{
	/* POV-Ray names the first point of `cone { }` and `cylinder { }` the apex and the
	 * second the base, and its frame runs from the base to the apex: here `cap` is that
	 * apex (the first point as written) and `base` the second. */
	nb_vec3 base, cap;
	double rb, rc;
	f->valid = 0;
	f->for_trans = o->trans;
	if (o->kind == NB_SHAPE_CYLINDER) {
		cap = o->u.cylinder.base;
		base = o->u.cylinder.cap;
		rb = rc = o->u.cylinder.radius;
		f->closed = !o->u.cylinder.open;
	} else {
		cap = o->u.cone.base;
		base = o->u.cone.cap;
		rc = o->u.cone.base_radius;
		rb = o->u.cone.cap_radius;
		f->closed = !o->u.cone.open;
	}
	nb_vec3 axis = nb_v3_sub(cap, base);
	double len = nb_v3_len(axis);
	if (!(len >= NB_EPSILON) || !(fmax(rb, rc) > 0) || !isfinite(rb + rc + len))
		return;
	axis = nb_v3_scale(axis, 1.0 / len);
	struct nb_transform canon;
	f->cylinder = 1;
	f->dist = 0.0;
	if (fabs(rc - rb) < NB_EPSILON) {
		nb_transform_coordinate_frame(&canon, base, axis, rc, len);
	} else {
		if (rc < rb) {
			nb_vec3 t = base;
			base = cap;
			cap = t;
			double s = rb;
			rb = rc;
			rc = s;
			axis = nb_v3_scale(axis, -1.0);
		}
		double apex = rb * len / (rc - rb); /* from the small end back to the apex */
		double tlen = apex + len;
		if ((rc - rb) * len / tlen < NB_EPSILON) {
			/* Compute_Cylinder_Data along the swapped ends. */
			nb_vec3 a2 = nb_v3_sub(cap, base);
			double l2 = nb_v3_len(a2);
			nb_transform_coordinate_frame(&canon, base, nb_v3_scale(a2, 1.0 / l2), rc, l2);
		} else {
			nb_vec3 origin = nb_v3_sub(base, nb_v3_scale(axis, apex));
			f->cylinder = 0;
			f->dist = apex / tlen;
			nb_transform_coordinate_frame(&canon, origin, axis, rc, tlen);
		}
	}
	if (o->trans)
		nb_transform_compose(&f->t, &canon, o->trans);
	else
		f->t = canon;
	f->valid = 1;
}

/* The cached frame when it is for the object's current transform, else `tmp`, built. */
static const struct nb_cone_frame *frame_of(const struct nb_object *o, struct nb_cone_frame *tmp)
{
	const struct nb_cone_frame *c =
		o->kind == NB_SHAPE_CYLINDER ? o->u.cylinder.frame : o->u.cone.frame;
	if (c && c->for_trans == o->trans)
		return c;
	frame_build(tmp, o);
	return tmp;
}

void nb_cone_prepare(struct nb_object *o)
{
	struct nb_cone_frame *f = o->scene ? nb_arena_alloc(&o->scene->arena, sizeof *f) : NULL;
	if (f)
		frame_build(f, o);
	if (o->kind == NB_SHAPE_CYLINDER)
		o->u.cylinder.frame = f;
	else
		o->u.cone.frame = f;
}

struct hits {
	double t[4];
	int part[4], n;
};

static void add(struct hits *h, double t, int part)
{
	h->t[h->n] = t;
	h->part[h->n++] = part;
}

static int root_ok(double t) { return t > CONE_TOLERANCE && t < NB_MAX_DISTANCE; }

/* Cone::Intersect's roots, in its order and arithmetic (P, D canonical, D unit). */
static void side_hits(const struct nb_cone_frame *f, nb_vec3 P, nb_vec3 D, struct hits *h)
{
	double a, b, c, d, z;
	if (f->cylinder) {
		a = D.x * D.x + D.y * D.y;
		if (!(a > NB_EPSILON))
			return;
		b = P.x * D.x + P.y * D.y;
		c = P.x * P.x + P.y * P.y - 1.0;
		d = b * b - a * c;
		if (!(d >= 0.0))
			return;
		d = sqrt(d);
		double ts[2] = {(-b + d) / a, (-b - d) / a};
		for (int i = 0; i < 2; i++) {
			z = P.z + ts[i] * D.z;
			if (root_ok(ts[i]) && z >= 0.0 && z <= 1.0)
				add(h, ts[i], SIDE_HIT);
		}
		return;
	}
	a = D.x * D.x + D.y * D.y - D.z * D.z;
	b = D.x * P.x + D.y * P.y - D.z * P.z;
	c = P.x * P.x + P.y * P.y - P.z * P.z;
	if (fabs(a) < NB_EPSILON) {
		/* Parallel to the surface's slope: one root at most. */
		if (fabs(b) > NB_EPSILON) {
			double t = -0.5 * c / b;
			z = P.z + t * D.z;
			if (root_ok(t) && z >= f->dist && z <= 1.0)
				add(h, t, SIDE_HIT);
		}
		return;
	}
	d = b * b - a * c;
	if (!(d >= 0.0))
		return;
	d = sqrt(d);
	double ts[2] = {(-b - d) / a, (-b + d) / a};
	for (int i = 0; i < 2; i++) {
		z = P.z + ts[i] * D.z;
		if (root_ok(ts[i]) && z >= f->dist && z <= 1.0)
			add(h, ts[i], SIDE_HIT);
	}
}

static void end_hits(const struct nb_cone_frame *f, nb_vec3 P, nb_vec3 D, struct hits *h)
{
	if (!f->closed || !(fabs(D.z) > NB_EPSILON))
		return;
	double d = (1.0 - P.z) / D.z;
	double a = P.x + d * D.x, b = P.y + d * D.y;
	if (a * a + b * b <= 1.0 && root_ok(d))
		add(h, d, CAP_HIT);
	d = (f->dist - P.z) / D.z;
	a = P.x + d * D.x;
	b = P.y + d * D.y;
	if (a * a + b * b <= (f->cylinder ? 1.0 : f->dist * f->dist) && root_ok(d))
		add(h, d, BASE_HIT);
}

int nb_cone_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st)
{
	struct nb_cone_frame tmp;
	const struct nb_cone_frame *f = frame_of(o, &tmp);
	if (!f->valid)
		return 0;
	nb_vec3 P = nb_transform_inv_point(&f->t, r->o);
	nb_vec3 D = nb_transform_inv_direction(&f->t, r->d);
	double len = nb_v3_len(D);
	if (!(len > 0))
		return 0;
	D = nb_v3_scale(D, 1.0 / len);

	struct hits h = {.n = 0};
	side_hits(f, P, D, &h);
	end_hits(f, P, D, &h);
	int n = 0, flag = inv ? NB_PART_INVERTED : 0;
	for (int i = 0; i < h.n; i++) {
		int k = nb_shape_push(st, o, r, h.t[i] / len, tmax, h.part[i] | flag);
		if (k < 0)
			return -1;
		n += k;
	}
	return n;
}

int nb_cone_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	struct nb_cone_frame tmp;
	const struct nb_cone_frame *f = frame_of(o, &tmp);
	if (!f->valid)
		return inv;
	nb_vec3 q = nb_transform_inv_point(&f->t, p);
	/* POV-Ray shrinks a capped shape and grows an open one by EPSILON. */
	double off = f->closed ? -NB_EPSILON : NB_EPSILON;
	double w2 = q.x * q.x + q.y * q.y;
	int out;
	if (f->cylinder)
		out = w2 > 1.0 + off || q.z < 0.0 - off || q.z > 1.0 + off;
	else
		out = w2 > q.z * q.z + off || q.z < f->dist - off || q.z > 1.0 + off;
	return !out != !!inv;
}

nb_vec3 nb_cone_normal(const struct nb_object *o, const struct nb_isect *h)
{
	struct nb_cone_frame tmp;
	const struct nb_cone_frame *f = frame_of(o, &tmp);
	if (!f->valid)
		return nb_v3(0, 0, 1);
	nb_vec3 n = nb_transform_inv_point(&f->t, h->p);
	switch (NB_PART_FACE(h->part)) {
	case BASE_HIT: n = nb_v3(0, 0, -1); break;
	case CAP_HIT: n = nb_v3(0, 0, 1); break;
	default: n.z = f->cylinder ? 0.0 : -n.z; break;
	}
	return nb_v3_norm(nb_transform_normal(&f->t, n));
}

/* The boxes of the two end discs, carried to world space by the frame (any affine
 * transform keeps a disc flat, so its box is exact). */
struct nb_bbox nb_cone_bbox(const struct nb_object *o)
{
	struct nb_cone_frame tmp;
	const struct nb_cone_frame *f = frame_of(o, &tmp);
	if (!f->valid)
		return nb_bbox_empty();
	nb_vec3 z = nb_v3(0, 0, 1);
	double small_radius = f->cylinder ? 1.0 : f->dist;
	return nb_bbox_union(nb_shape_disc_bounds(&f->t, nb_v3(0, 0, f->dist), z, small_radius),
			     nb_shape_disc_bounds(&f->t, z, z, 1.0));
}
