/* quadric.c: the general second-degree surface
 *   a x^2 + b y^2 + c z^2 + d xy + e xz + f yz + g x + h y + i z + j = 0.
 *
 * As in POV-Ray's quadric: the ray's quadratic is solved directly (a linear equation when
 * the ray's direction has no quadratic term), a discriminant <= 0 is a miss, depths must
 * lie in (DEPTH_TOLERANCE, MAX_DISTANCE), the inside is f <= 0 (f >= 0 inverted: POV-Ray
 * inverts by negating the coefficients, so the surface is inside either way), and the
 * normal is the gradient, <1,0,0> where it vanishes. POV-Ray moves the coefficients into
 * world space instead of keeping a transform; solving in local space with the ray's
 * direction left unnormalised gives the same depths. Quadrics are unbounded: POV-Ray
 * bounds them only through clipped_by (see nb_object_update_bbox).
 */
#include "scene/shape_int.h"

/* f(p) for the quadric's coefficients. */
static double value(const struct nb_object *o, nb_vec3 p)
{
	nb_vec3 s = o->u.quadric.sq, m = o->u.quadric.mixed, l = o->u.quadric.lin;
	return p.x * (s.x * p.x + m.x * p.y + m.y * p.z + l.x) +
	       p.y * (s.y * p.y + m.z * p.z + l.y) + p.z * (s.z * p.z + l.z) + o->u.quadric.k;
}

int nb_quadric_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			 int inv, struct nb_isect_stack *st)
{
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	nb_vec3 s = o->u.quadric.sq, m = o->u.quadric.mixed, l = o->u.quadric.lin;
	double a = d.x * (s.x * d.x + m.x * d.y + m.y * d.z) + d.y * (s.y * d.y + m.z * d.z) +
		   d.z * s.z * d.z;
	double b = d.x * (s.x * p.x + 0.5 * (m.x * p.y + m.y * p.z + l.x)) +
		   d.y * (s.y * p.y + 0.5 * (m.x * p.x + m.z * p.z + l.y)) +
		   d.z * (s.z * p.z + 0.5 * (m.y * p.x + m.z * p.y + l.z));
	double c = value(o, p);
	double t[2];
	int nt;
	if (a != 0.0) {
		double disc = b * b - a * c;
		if (!(disc > 0.0))
			return 0;
		disc = sqrt(disc);
		t[0] = (-b + disc) / a;
		t[1] = (-b - disc) / a;
		nt = 2;
	} else {
		if (b == 0.0)
			return 0;
		t[0] = -0.5 * c / b;
		nt = 1;
	}
	int n = 0, part = inv ? NB_PART_INVERTED : 0;
	for (int i = 0; i < nt; i++) {
		if (!(t[i] < NB_MAX_DISTANCE))
			continue;
		int k = nb_shape_push(st, o, r, t[i], tmax, part);
		if (k < 0)
			return -1;
		n += k;
	}
	return n;
}

int nb_quadric_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	double f = value(o, nb_shape_local_point(o, p));
	return inv ? f >= 0.0 : f <= 0.0;
}

nb_vec3 nb_quadric_normal(const struct nb_object *o, const struct nb_isect *h)
{
	nb_vec3 q = nb_shape_local_point(o, h->p);
	nb_vec3 s = o->u.quadric.sq, m = o->u.quadric.mixed, l = o->u.quadric.lin;
	nb_vec3 g = nb_v3(2.0 * s.x * q.x + m.x * q.y + m.y * q.z + l.x,
			  m.x * q.x + 2.0 * s.y * q.y + m.z * q.z + l.y,
			  m.y * q.x + m.z * q.y + 2.0 * s.z * q.z + l.z);
	nb_vec3 w = o->trans ? nb_transform_normal(o->trans, g) : g;
	if (nb_v3_dot(w, w) == 0.0)
		return nb_v3(1, 0, 0);
	return nb_v3_norm(w);
}
