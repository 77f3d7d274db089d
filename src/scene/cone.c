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
 * The frame is rebuilt per call from base, cap and radii: no field of struct nb_object can
 * cache it, and it costs two square roots.
 */
#include "scene/shape_int.h"

#define CONE_TOLERANCE 1.0e-9

enum { BASE_HIT = 1, CAP_HIT = 2, SIDE_HIT = 3 };

struct frame {
	nb_vec3 origin, axis; /* canonical z = 0 and unit z direction, local space */
	double radius, length; /* canonical unit x (and y) and unit z, in local units */
	double dist;           /* canonical z of the small end (0 for cylinders) */
	int cylinder, closed;
};

/* Returns 0 for degenerate input (coincident ends, zero radius): such a shape has no
 * surface. */
static int frame_init(struct frame *f, const struct nb_object *o)
{
	nb_vec3 base, cap;
	double rb, rc;
	if (o->kind == NB_SHAPE_CYLINDER) {
		base = o->u.cylinder.base;
		cap = o->u.cylinder.cap;
		rb = rc = o->u.cylinder.radius;
		f->closed = !o->u.cylinder.open;
	} else {
		base = o->u.cone.base;
		cap = o->u.cone.cap;
		rb = o->u.cone.base_radius;
		rc = o->u.cone.cap_radius;
		f->closed = !o->u.cone.open;
	}
	nb_vec3 axis = nb_v3_sub(cap, base);
	double len = nb_v3_len(axis);
	if (!(len >= NB_EPSILON))
		return 0;
	axis = nb_v3_scale(axis, 1.0 / len);
	f->cylinder = 1;
	f->dist = 0.0;
	f->origin = base;
	f->axis = axis;
	f->radius = rc;
	f->length = len;
	if (fabs(rc - rb) >= NB_EPSILON) {
		if (rc < rb) {
			nb_vec3 t = base;
			base = cap;
			cap = t;
			double s = rb;
			rb = rc;
			rc = s;
			axis = nb_v3_neg(axis);
		}
		double apex = rb * len / (rc - rb); /* from the small end back to the apex */
		double tlen = apex + len;
		f->origin = base;
		f->axis = axis;
		f->radius = rc;
		if ((rc - rb) * len / tlen >= NB_EPSILON) {
			f->cylinder = 0;
			f->origin = nb_v3_madd(base, axis, -apex);
			f->length = tlen;
			f->dist = apex / tlen;
		}
	}
	return f->radius > 0 && isfinite(f->radius) && isfinite(f->length);
}

/* A local point or direction in canonical coordinates: the part across the axis (a local
 * vector divided by the radius, whose length is the canonical x-y length) and z. */
static void to_canonical(const struct frame *f, nb_vec3 v, int point, nb_vec3 *xy, double *z)
{
	nb_vec3 w = point ? nb_v3_sub(v, f->origin) : v;
	double h = nb_v3_dot(w, f->axis);
	*xy = nb_v3_scale(nb_v3_madd(w, f->axis, -h), 1.0 / f->radius);
	*z = h / f->length;
}

struct hits {
	double t[4];
	int part[4], n;
};

static void add(struct hits *h, double t, int part)
{
	if (t > CONE_TOLERANCE && t < NB_MAX_DISTANCE) {
		h->t[h->n] = t;
		h->part[h->n++] = part;
	}
}

static void side_hits(const struct frame *f, nb_vec3 pp, double pz, nb_vec3 dp, double dz,
		      struct hits *h)
{
	if (f->cylinder) {
		double a = nb_v3_dot(dp, dp);
		if (!(a > NB_EPSILON))
			return;
		double b = nb_v3_dot(pp, dp), c = nb_v3_dot(pp, pp) - 1.0;
		double d = b * b - a * c;
		if (!(d >= 0.0))
			return;
		d = sqrt(d);
		double ts[2] = {(-b + d) / a, (-b - d) / a};
		for (int i = 0; i < 2; i++) {
			double z = pz + ts[i] * dz;
			if (z >= 0.0 && z <= 1.0)
				add(h, ts[i], SIDE_HIT);
		}
		return;
	}
	double a = nb_v3_dot(dp, dp) - dz * dz;
	double b = nb_v3_dot(dp, pp) - dz * pz;
	double c = nb_v3_dot(pp, pp) - pz * pz;
	if (fabs(a) < NB_EPSILON) {
		/* Parallel to the surface's slope: one root at most. */
		if (fabs(b) > NB_EPSILON) {
			double t = -0.5 * c / b, z = pz + t * dz;
			if (z >= f->dist && z <= 1.0)
				add(h, t, SIDE_HIT);
		}
		return;
	}
	double d = b * b - a * c;
	if (!(d >= 0.0))
		return;
	d = sqrt(d);
	double ts[2] = {(-b - d) / a, (-b + d) / a};
	for (int i = 0; i < 2; i++) {
		double z = pz + ts[i] * dz;
		if (z >= f->dist && z <= 1.0)
			add(h, ts[i], SIDE_HIT);
	}
}

static void end_hits(const struct frame *f, nb_vec3 pp, double pz, nb_vec3 dp, double dz,
		     struct hits *h)
{
	if (!f->closed || !(fabs(dz) > NB_EPSILON))
		return;
	double t = (1.0 - pz) / dz;
	nb_vec3 q = nb_v3_madd(pp, dp, t);
	if (nb_v3_dot(q, q) <= 1.0)
		add(h, t, CAP_HIT);
	t = (f->dist - pz) / dz;
	q = nb_v3_madd(pp, dp, t);
	if (nb_v3_dot(q, q) <= (f->cylinder ? 1.0 : f->dist * f->dist))
		add(h, t, BASE_HIT);
}

int nb_cone_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st)
{
	struct frame f;
	if (!frame_init(&f, o))
		return 0;
	nb_vec3 p, d, pp, dp;
	double pz, dz;
	nb_shape_local_ray(o, r, &p, &d);
	to_canonical(&f, p, 1, &pp, &pz);
	to_canonical(&f, d, 0, &dp, &dz);
	double len = sqrt(nb_v3_dot(dp, dp) + dz * dz);
	if (!(len > 0))
		return 0;
	dp = nb_v3_scale(dp, 1.0 / len);
	dz /= len;

	struct hits h = {.n = 0};
	side_hits(&f, pp, pz, dp, dz, &h);
	end_hits(&f, pp, pz, dp, dz, &h);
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
	struct frame f;
	if (!frame_init(&f, o))
		return inv;
	nb_vec3 xy;
	double z;
	to_canonical(&f, nb_shape_local_point(o, p), 1, &xy, &z);
	/* POV-Ray shrinks a capped shape and grows an open one by EPSILON. */
	double off = f.closed ? -NB_EPSILON : NB_EPSILON;
	double w2 = nb_v3_dot(xy, xy);
	int out;
	if (f.cylinder)
		out = w2 > 1.0 + off || z < 0.0 - off || z > 1.0 + off;
	else
		out = w2 > z * z + off || z < f.dist - off || z > 1.0 + off;
	return !out != !!inv;
}

nb_vec3 nb_cone_normal(const struct nb_object *o, const struct nb_isect *h)
{
	struct frame f;
	if (!frame_init(&f, o))
		return nb_v3(0, 0, 1);
	nb_vec3 xy;
	double z, nz;
	to_canonical(&f, nb_shape_local_point(o, h->p), 1, &xy, &z);
	switch (NB_PART_FACE(h->part)) {
	case BASE_HIT:
		xy = nb_v3(0, 0, 0);
		nz = -1.0;
		break;
	case CAP_HIT:
		xy = nb_v3(0, 0, 0);
		nz = 1.0;
		break;
	default:
		nz = f.cylinder ? 0.0 : -z;
		break;
	}
	/* Canonical normal (xy, nz) back to local space: the inverse transpose of the frame
	 * divides each canonical axis by its scale. */
	nb_vec3 n = nb_v3_madd(nb_v3_scale(xy, 1.0 / f.radius), f.axis, nz / f.length);
	return nb_shape_world_normal(o, n);
}

struct nb_bbox nb_cone_bbox(const struct nb_object *o)
{
	struct frame f;
	if (!frame_init(&f, o))
		return nb_bbox_empty();
	nb_vec3 small = nb_v3_madd(f.origin, f.axis, f.dist * f.length);
	nb_vec3 big = nb_v3_madd(f.origin, f.axis, f.length);
	double small_radius = f.cylinder ? f.radius : f.dist * f.radius;
	return nb_bbox_union(nb_shape_disc_bounds(o->trans, small, f.axis, small_radius),
			     nb_shape_disc_bounds(o->trans, big, f.axis, f.radius));
}
