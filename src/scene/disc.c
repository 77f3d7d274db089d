/* disc.c: a flat ring (hole_radius <= r <= radius) around `center`, facing `normal`.
 *
 * POV-Ray solves it in a rigid frame with z along the normal and the direction normalised
 * there; hits need hole^2 <= r^2 <= radius^2 and a direction more than EPSILON off the
 * plane. Its inside is the half-space behind the disc (the side the normal points away
 * from), which matters only in CSG.
 */
#include "scene/shape_int.h"

static nb_vec3 unit_normal(const struct nb_object *o)
{
	return nb_v3_norm(o->u.disc.normal);
}

int nb_disc_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st)
{
	nb_vec3 n = unit_normal(o), p, d;
	nb_shape_local_ray(o, r, &p, &d);
	double len = nb_v3_len(d);
	if (!(len > 0))
		return 0;
	d = nb_v3_scale(d, 1.0 / len);
	double dz = nb_v3_dot(d, n);
	if (!(fabs(dz) > NB_EPSILON))
		return 0;
	nb_vec3 w = nb_v3_sub(p, o->u.disc.center);
	double z = nb_v3_dot(w, n);
	double t = -z / dz;
	if (!(t >= 0.0))
		return 0;
	/* Distance from the centre within the plane. */
	nb_vec3 q = nb_v3_madd(nb_v3_madd(w, n, -z), nb_v3_madd(d, n, -dz), t);
	double r2 = nb_v3_dot(q, q);
	double ro = o->u.disc.radius, ri = o->u.disc.hole_radius;
	if (!(r2 >= ri * ri && r2 <= ro * ro))
		return 0;
	t /= len;
	if (!(t < NB_MAX_DISTANCE))
		return 0;
	return nb_shape_push(st, o, r, t, tmax, inv ? NB_PART_INVERTED : 0);
}

int nb_disc_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	nb_vec3 w = nb_v3_sub(nb_shape_local_point(o, p), o->u.disc.center);
	int in = nb_v3_dot(w, unit_normal(o)) < 0.0;
	return in != !!inv;
}

nb_vec3 nb_disc_normal(const struct nb_object *o, const struct nb_isect *h)
{
	return nb_shape_world_normal(o, unit_normal(o));
}

struct nb_bbox nb_disc_bbox(const struct nb_object *o)
{
	return nb_shape_disc_bounds(o->trans, o->u.disc.center, unit_normal(o), o->u.disc.radius);
}
