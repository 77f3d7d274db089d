/* torus.c: the torus around the local y axis (major radius in the xz plane).
 *
 * As in POV-Ray: the ray goes to local space with its direction normalised; a "thick
 * cylinder" (the annulus swept between heights -minor and +minor) rejects most misses;
 * the origin is moved along the ray to just outside the sphere of radius major + 2 minor,
 * which keeps the quartic well conditioned for distant rays; the quartic is solved with
 * POV-Ray's solver (closed form, or Sturm with `sturm`) and a root tolerance of 1e-4, and
 * depths under 1e-4 are dropped (this shape's own, larger tolerance).
 */
#include "scene/polysolve.h"
#include "scene/shape_int.h"

#define TORUS_DEPTH_TOLERANCE 1.0e-4
#define ROOT_TOLERANCE 1.0e-4

/* Whether a ray crossing height h at parameter k lands in the annulus r1 <= r^2 <= r2. */
static int cap_hit(nb_vec3 p, nb_vec3 d, double h, double r1, double r2)
{
	double k = (h - p.y) / d.y;
	if (!(k > NB_EPSILON && k < NB_MAX_DISTANCE))
		return 0;
	double u = p.x + k * d.x, v = p.z + k * d.z, r = u * u + v * v;
	return r >= r1 && r <= r2;
}

/* Whether the ray meets the cylinder x^2 + z^2 = rr between heights h1 and h2. */
static int wall_hit(nb_vec3 p, nb_vec3 d, double a, double b, double rr, double h1, double h2)
{
	double c = p.x * p.x + p.z * p.z - rr;
	double disc = b * b - a * c;
	if (!(disc >= 0.0))
		return 0;
	disc = sqrt(disc);
	double ks[2] = {(-b + disc) / a, (-b - disc) / a};
	for (int i = 0; i < 2; i++) {
		if (!(ks[i] > NB_EPSILON && ks[i] < NB_MAX_DISTANCE))
			continue;
		double h = p.y + ks[i] * d.y;
		if (h >= h1 && h <= h2)
			return 1;
	}
	return 0;
}

/* The bounding test: the solid between the cylinders r1 <= x^2 + z^2 <= r2 (squared
 * radii) and heights h1..h2. It is a surface test, as POV-Ray's, so a ray starting inside
 * that solid and never crossing its boundary is rejected. */
static int thick_cylinder(nb_vec3 p, nb_vec3 d, double h1, double h2, double r1, double r2)
{
	if (fabs(d.y) < NB_EPSILON) {
		if (p.y < h1 || p.y > h2)
			return 0;
	} else if (cap_hit(p, d, h2, r1, r2) || cap_hit(p, d, h1, r1, r2)) {
		return 1;
	}
	double a = d.x * d.x + d.z * d.z;
	if (!(a > NB_EPSILON))
		return 0;
	double b = p.x * d.x + p.z * d.z;
	return wall_hit(p, d, a, b, r2, h1, h2) || wall_hit(p, d, a, b, r1, h1, h2);
}

int nb_torus_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		       int inv, struct nb_isect_stack *st)
{
	double big = o->u.torus.major, small = o->u.torus.minor;
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	double len = nb_v3_len(d);
	if (!(len > 0))
		return 0;
	d = nb_v3_scale(d, 1.0 / len);

	double r_in = big < small ? 0.0 : (big - small) * (big - small);
	double r_out = (big + small) * (big + small);
	if (!thick_cylinder(p, d, -small, small, r_in, r_out))
		return 0;

	/* Start the quartic from near the bounding sphere: the roots keep their precision. */
	double bound = big + 2.0 * small, closer = 0.0;
	double dist2 = nb_v3_dot(p, p);
	if (dist2 > bound * bound) {
		closer = sqrt(dist2) - bound;
		p = nb_v3_madd(p, d, closer);
	}
	double R2 = big * big, r2 = small * small;
	double py2 = p.y * p.y, dy2 = d.y * d.y, pdy2 = p.y * d.y;
	double k1 = p.x * p.x + p.z * p.z + py2 - R2 - r2;
	double k2 = p.x * d.x + p.z * d.z + pdy2;
	double c[5] = {
		1.0,
		4.0 * k2,
		2.0 * (k1 + 2.0 * (k2 * k2 + R2 * dy2)),
		4.0 * (k2 * k1 + 2.0 * R2 * pdy2),
		k1 * k1 + 4.0 * R2 * (py2 - r2),
	};
	double roots[4];
	int nr = nb_polysolve_roots(4, c, roots, o->u.torus.sturm, ROOT_TOLERANCE);
	int n = 0, part = inv ? NB_PART_INVERTED : 0;
	for (int i = 0; i < nr; i++) {
		double t = (roots[i] + closer) / len;
		if (!(t > TORUS_DEPTH_TOLERANCE && t < NB_MAX_DISTANCE))
			continue;
		int k = nb_shape_push(st, o, r, t, tmax, part);
		if (k < 0)
			return -1;
		n += k;
	}
	return n;
}

int nb_torus_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	nb_vec3 q = nb_shape_local_point(o, p);
	double rr = sqrt(q.x * q.x + q.z * q.z) - o->u.torus.major;
	int in = q.y * q.y + rr * rr <= o->u.torus.minor * o->u.torus.minor;
	return in != !!inv;
}

nb_vec3 nb_torus_normal(const struct nb_object *o, const struct nb_isect *h)
{
	nb_vec3 q = nb_shape_local_point(o, h->p);
	/* From the nearest point of the major circle to the hit. */
	double dist = sqrt(q.x * q.x + q.z * q.z);
	nb_vec3 m = nb_v3(0, 0, 0);
	if (dist > NB_EPSILON)
		m = nb_v3(o->u.torus.major * q.x / dist, 0.0, o->u.torus.major * q.z / dist);
	return nb_shape_world_normal(o, nb_v3_sub(q, m));
}

struct nb_bbox nb_torus_bbox(const struct nb_object *o)
{
	return nb_shape_sweep_bounds(o->trans, nb_v3(0, 0, 0), nb_v3(0, 1, 0), o->u.torus.major,
				     o->u.torus.minor);
}
