/* plane.c: the plane normal . p = distance (local space); inside is the side the normal
 * points away from.
 *
 * POV-Ray inverts a plane by negating its normal and distance rather than by a flag, and
 * its inside test allows EPSILON: inside means normal . p - distance < EPSILON, so with
 * `inverse` the surface band is inside both ways. Rays within EPSILON of parallel miss.
 */
#include "scene/shape_int.h"

int nb_plane_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		       int inv, struct nb_isect_stack *st)
{
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	nb_vec3 n = o->u.plane.normal;
	double nd = nb_v3_dot(n, d);
	if (!(fabs(nd) >= NB_EPSILON))
		return 0;
	double t = (o->u.plane.distance - nb_v3_dot(n, p)) / nd;
	if (!(t <= NB_MAX_DISTANCE))
		return 0;
	return nb_shape_push(st, o, r, t, tmax, inv ? NB_PART_INVERTED : 0);
}

int nb_plane_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	double s = nb_v3_dot(o->u.plane.normal, nb_shape_local_point(o, p)) - o->u.plane.distance;
	return (inv ? -s : s) < NB_EPSILON;
}

nb_vec3 nb_plane_normal(const struct nb_object *o, const struct nb_isect *h)
{
	return nb_shape_world_normal(o, o->u.plane.normal);
}
