/* polygon.c: flat polygons in the local xy plane (the parser projects the points there and
 * puts the plane's frame into the object's transform, as POV-Ray's Compute_Polygon does).
 *
 * As in POV-Ray: the ray goes to local space with its direction normalised; a direction
 * with |d.z| < 1e-10 misses; depths (in local units) must lie in [1e-8, MAX_DISTANCE]; the
 * hit's (x, y) is tested with Haines's crossings-multiply even-odd rule, where a vertex
 * equal to the first vertex of the current sub-polygon closes it and the next vertex
 * starts another. A polygon is never solid: nothing is inside it, inverted or not. The
 * normal is the local +z taken to world space, whichever side the ray came from.
 */
#include "scene/shape_int.h"

#define POLY_DEPTH_TOLERANCE 1.0e-8
#define ZERO_TOLERANCE 1.0e-10

int nb_polygon_contains(const double (*pts)[2], int n, double u, double v)
{
	if (n < 2)
		return 0;
	const double *v0 = pts[0], *v1 = pts[1], *first = v0;
	int y0 = v0[1] >= v, inside = 0;
	for (int i = 1; i < n;) {
		int y1 = v1[1] >= v;
		/* An edge straddling the +x ray from (u, v) crosses it right of u when this
		 * sign test (the crossing's x compared with u, without a division) agrees. */
		if (y0 != y1 && (((v1[1] - v) * (v0[0] - v1[0]) >= (v1[0] - u) * (v0[1] - v1[1])) == y1))
			inside = !inside;
		if (i < n - 2 && v1[0] == first[0] && v1[1] == first[1]) {
			v0 = pts[++i];
			v1 = pts[++i];
			y0 = v0[1] >= v;
			first = v0;
		} else {
			v0 = v1;
			v1 = pts[++i < n ? i : n - 1];
			y0 = y1;
		}
	}
	return inside;
}

int nb_polygon_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			 int inv, struct nb_isect_stack *st)
{
	(void)inv;
	if (o->u.polygon.n < 3)
		return 0; /* degenerate: POV-Ray ignores it */
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	double len = nb_v3_len(d);
	if (!(len > 0))
		return 0;
	d = nb_v3_scale(d, 1.0 / len);
	if (fabs(d.z) < ZERO_TOLERANCE)
		return 0;
	double k = -p.z / d.z;
	if (k < POLY_DEPTH_TOLERANCE || k > NB_MAX_DISTANCE)
		return 0;
	if (!nb_polygon_contains((const double (*)[2])o->u.polygon.pts, o->u.polygon.n,
				 p.x + k * d.x, p.y + k * d.y))
		return 0;
	return nb_shape_push(st, o, r, k / len, tmax, 0);
}

int nb_polygon_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	(void)o;
	(void)p;
	(void)inv;
	return 0;
}

nb_vec3 nb_polygon_normal(const struct nb_object *o, const struct nb_isect *h)
{
	(void)h;
	return nb_shape_world_normal(o, nb_v3(0, 0, 1));
}

struct nb_bbox nb_polygon_bbox(const struct nb_object *o)
{
	struct nb_bbox b = nb_bbox_empty();
	for (int i = 0; i < o->u.polygon.n; i++) {
		nb_vec3 q = nb_v3(o->u.polygon.pts[i][0], o->u.polygon.pts[i][1], 0.0);
		if (o->trans)
			q = nb_transform_point(o->trans, q);
		b = nb_bbox_union(b, (struct nb_bbox){q, q});
	}
	if (nb_bbox_is_empty(b))
		return b;
	/* A flat box gets POV-Ray's thickness, SMALL_TOLERANCE each side. */
	double *lo[3] = {&b.lo.x, &b.lo.y, &b.lo.z}, *hi[3] = {&b.hi.x, &b.hi.y, &b.hi.z};
	for (int k = 0; k < 3; k++)
		if (*hi[k] - *lo[k] < NB_SMALL_TOLERANCE) {
			*lo[k] -= NB_SMALL_TOLERANCE;
			*hi[k] += NB_SMALL_TOLERANCE;
		}
	return b;
}
