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
	return nb_plane_intersect_local(o, r, p, d, tmax, inv, st);
}

int nb_plane_intersect_local(const struct nb_object *o, const struct nb_ray *r, nb_vec3 p,
			     nb_vec3 d, double tmax, int inv, struct nb_isect_stack *st)
{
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

void nb_plane_prepare(struct nb_object *o)
{
	nb_vec3 n = o->u.plane.normal, wn = n;
	double dist = o->u.plane.distance, wd = dist;
	double a = 1.0, c = 0.0;
	if (o->trans) {
		const double(*m)[4] = o->trans->inv;
		a = 0.0;
		for (int i = 0; i < 3; i++) {
			double row = fabs(m[i][0]) + fabs(m[i][1]) + fabs(m[i][2]);
			a = row > a ? row : a;
			c = fabs(m[i][3]) > c ? fabs(m[i][3]) : c;
		}
		/* s = n . (M^-1 x) - dist, where M^-1 x = (linear part) x + M^-1 0 */
		wn = nb_transform_normal(o->trans, n);
		wd = dist - nb_v3_dot(n, nb_v3(m[0][3], m[1][3], m[2][3]));
	}
	double k = 1.0 + fabs(n.x) + fabs(n.y) + fabs(n.z);
	double wk = fabs(wn.x) + fabs(wn.y) + fabs(wn.z);
	o->u.plane.world_normal = wn;
	o->u.plane.world_distance = wd;
	o->u.plane.err_a = 1e-8 * (k * a + wk);
	o->u.plane.err_b = 1e-8 * (k * (1.0 + fabs(dist) + c) + fabs(wd));
}
