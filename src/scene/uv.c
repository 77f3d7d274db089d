/* uv.c: the (u, v) texture coordinates of a hit, as POV-Ray's UVCoord gives them for
 * `uv_mapping` (docs/povray-behaviour.md, "UV coordinates").
 *
 * Spheres, ovus and lathes measure the longitude from +x towards +z in [0, 1); spheres
 * and ovus add the latitude 0.5 + asin(y)/pi, lathes and sors the position along their
 * segments (a sor's caps: the distance from the rim). Tori take
 * their own two angles, boxes a cross-shaped unfolding of the six faces onto a 4 x 3
 * grid. Meshes, bicubic patches and parametric surfaces carry their uv with the hit. Any
 * other object gives the hit's world x and y, as POV-Ray's default does.
 */
#include "scene/shape_int.h"

/* The longitude of (x, z) about the y axis over 2 pi, 0 near the axis (POV-Ray's rule:
 * acos of the normalised x, mirrored where z < 0, 0 or pi exactly where z is 0). */
static double longitude(double x, double z)
{
	double len = x * x + z * z, theta;
	if (!(len > NB_EPSILON))
		return 0.0;
	len = sqrt(len);
	if (z == 0.0) {
		theta = x > 0 ? 0.0 : M_PI;
	} else {
		theta = acos(x / len);
		if (z < 0.0)
			theta = 2.0 * M_PI - theta;
	}
	return theta / (2.0 * M_PI);
}

/* A point relative to a sphere's centre: latitude and longitude. At the centre itself
 * POV-Ray leaves the coordinates unset; nimbus gives 0, 0. */
static void sphere_uv(double x, double y, double z, double uv[2])
{
	double len = sqrt(x * x + y * y + z * z);
	uv[0] = uv[1] = 0.0;
	if (len == 0.0)
		return;
	x /= len;
	y /= len;
	z /= len;
	uv[1] = 0.5 + asin(y) / M_PI;
	uv[0] = longitude(x, z);
}

static nb_vec3 local(const struct nb_object *o, nb_vec3 p)
{
	return o->trans ? nb_transform_inv_point(o->trans, p) : p;
}

void nb_object_hit_uv(const struct nb_isect *h, double uv[2])
{
	const struct nb_object *o = h->obj;
	nb_vec3 q;
	switch (o->kind) {
	case NB_SHAPE_MESH:
		nb_mesh_hit_uv(h, uv);
		return;
	case NB_SHAPE_BICUBIC:
		uv[0] = h->uv[0];
		uv[1] = h->uv[1];
		return;
	case NB_SHAPE_PARAMETRIC:
		uv[0] = h->w;
		uv[1] = h->w2;
		return;
	case NB_SHAPE_SPHERE:
		q = nb_v3_sub(local(o, h->p), o->u.sphere.center);
		sphere_uv(q.x, q.y, q.z, uv);
		return;
	case NB_SHAPE_OVUS:
		/* POV-Ray takes the ovus as a sphere about <0, top / 2, 0>. */
		q = local(o, h->p);
		sphere_uv(q.x, q.y - o->u.ovus.top / 2.0, q.z, uv);
		return;
	case NB_SHAPE_TORUS:
		q = local(o, h->p);
		uv[0] = 1.0 - (atan2(q.z, q.x) + M_PI) / (2.0 * M_PI);
		uv[1] = (atan2(q.y, sqrt(q.x * q.x + q.z * q.z) - o->u.torus.major) + M_PI) /
			(2.0 * M_PI);
		return;
	case NB_SHAPE_BOX:
		nb_box_uv(o, h, uv);
		return;
	case NB_SHAPE_LATHE:
		q = local(o, h->p);
		uv[0] = longitude(q.x, q.z);
		uv[1] = nb_lathe_hit_v(o, h);
		return;
	case NB_SHAPE_SOR:
		q = local(o, h->p);
		uv[0] = longitude(q.x, q.z);
		uv[1] = nb_sor_hit_v(o, h, q);
		return;
	default:
		uv[0] = h->p.x;
		uv[1] = h->p.y;
		return;
	}
}
