/* sphere.c: spheres, and ellipsoids (transformed spheres).
 *
 * POV-Ray keeps two modes. A sphere that was only translated, rotated or uniformly scaled
 * is intersected in world space with its centre and radius; any other transform switches
 * it to "ellipsoid mode": the ray goes to the unit sphere's space, its direction is
 * normalised there, and the depths are scaled back by that length. Both modes are
 * reproduced, with their tolerances: a half chord squared must exceed EPSILON, and a depth
 * must exceed 1e-6 in the space where it was found. Sphere mode is used when trans is
 * absent or a similarity (its linear part a rotation or mirror times a uniform scale).
 */
#include "scene/shape_int.h"

/* Roots of |o + t d - c|^2 = r2 for unit d, with POV-Ray's early outs: no hit when the
 * origin is outside and the centre is behind, or when the ray only grazes. */
int nb_sphere_unit_roots(nb_vec3 o, nb_vec3 d, nb_vec3 c, double r2, double *t1, double *t2)
{
	nb_vec3 oc = nb_v3_sub(c, o);
	double oc2 = nb_v3_dot(oc, oc);
	double tca = nb_v3_dot(oc, d);
	if (oc2 >= r2 && tca < NB_EPSILON)
		return 0;
	double h2 = r2 - oc2 + tca * tca;
	if (!(h2 > NB_EPSILON))
		return 0;
	double h = sqrt(h2);
	*t1 = tca - h;
	*t2 = tca + h;
	return 1;
}

static int push_pair(struct nb_isect_stack *st, const struct nb_object *o, const struct nb_ray *r,
		     double t1, double t2, double scale, double tmax, int part)
{
	int n = 0;
	double ts[2] = {t1, t2};
	for (int i = 0; i < 2; i++) {
		/* The 1e-6 floor applies in the space the root was found in (POV-Ray). */
		if (!(ts[i] > NB_DEPTH_TOLERANCE && ts[i] < NB_MAX_DISTANCE))
			continue;
		int k = nb_shape_push(st, o, r, ts[i] / scale, tmax, part);
		if (k < 0)
			return -1;
		n += k;
	}
	return n;
}

/* The world centre and radius when o->trans is absent or a similarity; 0 otherwise. */
static int world_sphere(const struct nb_object *o, nb_vec3 *c, double *r)
{
	*c = o->u.sphere.center;
	*r = o->u.sphere.radius;
	const struct nb_transform *t = o->trans;
	if (!t)
		return 1;
	/* Tested per ray (objects keep no mode), so the columns' products are read straight
	 * from the matrix, most likely failure first as before. */
	const double (*m)[4] = t->m;
	double s2 = m[0][0] * m[0][0] + m[1][0] * m[1][0] + m[2][0] * m[2][0], tol = 1e-12 * s2;
	if (!(s2 > 0) ||
	    fabs(m[0][1] * m[0][1] + m[1][1] * m[1][1] + m[2][1] * m[2][1] - s2) > tol ||
	    fabs(m[0][2] * m[0][2] + m[1][2] * m[1][2] + m[2][2] * m[2][2] - s2) > tol ||
	    fabs(m[0][0] * m[0][1] + m[1][0] * m[1][1] + m[2][0] * m[2][1]) > tol ||
	    fabs(m[0][0] * m[0][2] + m[1][0] * m[1][2] + m[2][0] * m[2][2]) > tol ||
	    fabs(m[0][1] * m[0][2] + m[1][1] * m[1][2] + m[2][1] * m[2][2]) > tol)
		return 0;
	*c = nb_transform_point(t, *c);
	*r = fabs(*r) * sqrt(s2);
	return 1;
}

int nb_sphere_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			int inv, struct nb_isect_stack *st)
{
	int part = inv ? NB_PART_INVERTED : 0;
	double rad, t1, t2;
	nb_vec3 c;
	if (world_sphere(o, &c, &rad)) {
		double a = nb_v3_dot(r->d, r->d);
		/* POV-Ray takes world rays as unit without checking; a normalised direction's
		 * squared length is 1 only to the last bits, and normalising it again would move
		 * the depth by an ulp (which decides an onion ring's pixels on a unit sphere). */
		if (fabs(a - 1.0) < 1e-9) {
			if (!nb_sphere_unit_roots(r->o, r->d, c, rad * rad, &t1, &t2))
				return 0;
			return push_pair(st, o, r, t1, t2, 1.0, tmax, part);
		}
		/* A non-unit world ray: normalise, as ellipsoid mode does. */
		double len = sqrt(a);
		if (!(len > 0))
			return 0;
		nb_vec3 d = nb_v3_scale(r->d, 1.0 / len);
		if (!nb_sphere_unit_roots(r->o, d, c, rad * rad, &t1, &t2))
			return 0;
		return push_pair(st, o, r, t1, t2, len, tmax, part);
	}
	rad = o->u.sphere.radius;
	if (!(rad != 0))
		return 0;
	/* Ellipsoid mode: the unit sphere's space is the local space shifted by the centre and
	 * divided by the radius. */
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	p = nb_v3_scale(nb_v3_sub(p, o->u.sphere.center), 1.0 / rad);
	d = nb_v3_scale(d, 1.0 / rad);
	double len = nb_v3_len(d);
	if (!(len > 0))
		return 0;
	d = nb_v3_scale(d, 1.0 / len);
	if (!nb_sphere_unit_roots(p, d, nb_v3(0, 0, 0), 1.0, &t1, &t2))
		return 0;
	return push_pair(st, o, r, t1, t2, len, tmax, part);
}

int nb_sphere_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	nb_vec3 c, q;
	double rad;
	if (world_sphere(o, &c, &rad)) {
		q = nb_v3_sub(p, c);
	} else {
		c = o->u.sphere.center;
		rad = o->u.sphere.radius;
		q = nb_v3_sub(nb_shape_local_point(o, p), c);
	}
	double d2 = nb_v3_dot(q, q), r2 = rad * rad;
	/* Strict both ways: a point on the surface is inside neither the sphere nor its
	 * inverse, as in POV-Ray. */
	return inv ? d2 > r2 : d2 < r2;
}

nb_vec3 nb_sphere_normal(const struct nb_object *o, const struct nb_isect *h)
{
	nb_vec3 c;
	double rad;
	if (world_sphere(o, &c, &rad))
		return nb_v3_norm(nb_v3_sub(h->p, c));
	nb_vec3 q = nb_v3_sub(nb_shape_local_point(o, h->p), o->u.sphere.center);
	return nb_shape_world_normal(o, q);
}

struct nb_bbox nb_sphere_bbox(const struct nb_object *o)
{
	return nb_shape_sphere_bounds(o->trans, o->u.sphere.center, o->u.sphere.radius);
}
