/* triangle.c: POV-Ray's triangle and smooth_triangle, kept in world space as POV-Ray keeps
 * them (a transform moves the vertices and normals and the triangle is set up again).
 *
 * Set-up (POV-Ray's Compute_Triangle, docs/povray-behaviour.md "Triangles and meshes"):
 * the plane normal is (p1 - p2) x (p3 - p2), normalised; a zero cross product makes the
 * triangle degenerate. p1 and p2 are swapped (with their normals) when the edge test would
 * otherwise face outwards. A smooth triangle also gets the frame of its normal
 * interpolation, and is degenerate unless its three vertex normals all lie strictly on
 * the same side of the plane. A degenerate triangle is never hit and is not moved by
 * later transforms. Nothing is inside a triangle.
 */
#include "scene/shape_int.h"

static void to3(nb_vec3 v, double *a)
{
	a[0] = v.x;
	a[1] = v.y;
	a[2] = v.z;
}

void nb_tri_perp(const double *p1, const double *p2, const double *p3, nb_vec3 *perp,
		 int *vaxis)
{
	*vaxis = nb_tri_axis(fabs(p3[0] - p2[0]), fabs(p3[1] - p2[1]), fabs(p3[2] - p2[2]));
	nb_vec3 t1 = nb_v3_norm(nb_v3(p2[0] - p3[0], p2[1] - p3[1], p2[2] - p3[2]));
	nb_vec3 t2 = nb_v3(p1[0] - p3[0], p1[1] - p3[1], p1[2] - p3[2]);
	double proj = nb_v3_dot(t2, t1);
	nb_vec3 q = nb_v3_norm(nb_v3_sub(nb_v3_scale(t1, proj), t2));
	double den = nb_v3_dot(t2, q);
	*perp = nb_v3_scale(q, 1.0 / -den);
}

int nb_triangle_setup(struct nb_triangle *t)
{
	nb_vec3 v1 = nb_v3_sub(t->p[0], t->p[1]), v2 = nb_v3_sub(t->p[2], t->p[1]);
	nb_vec3 n = nb_v3_cross(v1, v2);
	double len = nb_v3_len(n);
	if (len == 0.0) {
		t->degenerate = 1;
		return -1;
	}
	t->normal = nb_v3_scale(n, 1.0 / len);
	t->distance = -nb_v3_dot(t->normal, t->p[0]);
	t->axis = nb_tri_axis(fabs(t->normal.x), fabs(t->normal.y), fabs(t->normal.z));
	double p1[3], p2[3], p3[3];
	to3(t->p[0], p1);
	to3(t->p[1], p2);
	to3(t->p[2], p3);
	if (nb_tri_swap(t->axis, p1, p2, p3)) {
		nb_vec3 s = t->p[0];
		t->p[0] = t->p[1];
		t->p[1] = s;
		s = t->n[0];
		t->n[0] = t->n[1];
		t->n[1] = s;
		to3(t->p[0], p1);
		to3(t->p[1], p2);
	}
	if (!t->smooth)
		return 0;
	nb_tri_perp(p1, p2, p3, &t->perp, &t->vaxis);
	double x = nb_v3_dot(t->normal, t->n[0]), y = nb_v3_dot(t->normal, t->n[1]),
	       z = nb_v3_dot(t->normal, t->n[2]);
	if ((x < 0.0 && y < 0.0 && z < 0.0) || (x > 0.0 && y > 0.0 && z > 0.0))
		return 0;
	t->degenerate = 1;
	return -1;
}

/* A pure scale (diagonal, no translation): POV-Ray's Scale renormalises the vertex
 * normals, its other transforms leave their lengths as the transform makes them. */
static int is_scale(const struct nb_transform *tr)
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 4; j++)
			if (i != j && tr->m[i][j] != 0.0)
				return 0;
	return 1;
}

int nb_triangle_move(struct nb_object *o, const struct nb_transform *tr)
{
	const struct nb_triangle *src = o->u.triangle.t;
	if (!src || src->degenerate)
		return NB_OK;
	struct nb_triangle *t = nb_arena_dup(&o->scene->arena, src, sizeof *t);
	if (!t)
		return NB_ERR_NOMEM;
	int scale = is_scale(tr);
	for (int k = 0; k < 3; k++) {
		t->p[k] = nb_transform_point(tr, t->p[k]);
		if (t->smooth) {
			t->n[k] = nb_transform_normal(tr, t->n[k]);
			if (scale)
				t->n[k] = nb_v3_norm(t->n[k]);
		}
	}
	nb_triangle_setup(t);
	o->u.triangle.t = t;
	return NB_OK;
}

int nb_triangle_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			  int inv, struct nb_isect_stack *st)
{
	const struct nb_triangle *t = o->u.triangle.t;
	if (t->degenerate)
		return 0;
	double p1[3], p2[3], p3[3], depth;
	to3(t->p[0], p1);
	to3(t->p[1], p2);
	to3(t->p[2], p3);
	if (!nb_tri_hit(r->o, r->d, t->normal, t->distance, t->axis, p1, p2, p3, &depth))
		return 0;
	return nb_shape_push(st, o, r, depth, tmax, inv ? NB_PART_INVERTED : 0);
}

nb_vec3 nb_triangle_normal(const struct nb_object *o, const struct nb_isect *h)
{
	const struct nb_triangle *t = o->u.triangle.t;
	if (!t->smooth)
		return t->normal;
	double p1[3], p2[3], p3[3];
	to3(t->p[0], p1);
	to3(t->p[1], p2);
	to3(t->p[2], p3);
	return nb_v3_norm(nb_tri_smooth(h->p, p1, p2, p3, t->perp, t->vaxis, t->n[0], t->n[1],
					t->n[2]));
}

/* POV-Ray's Compute_BBox: the vertices' box widened by NB_EPSILON. */
struct nb_bbox nb_triangle_bbox(const struct nb_object *o)
{
	const struct nb_triangle *t = o->u.triangle.t;
	struct nb_bbox b = nb_bbox_empty();
	for (int k = 0; k < 3; k++)
		b = nb_bbox_union(b, (struct nb_bbox){t->p[k], t->p[k]});
	nb_vec3 e = nb_v3(NB_EPSILON, NB_EPSILON, NB_EPSILON);
	b.lo = nb_v3_sub(b.lo, e);
	b.hi = nb_v3_add(b.hi, e);
	/* Rounding in the hit point can put it a hair outside; the BVH pads too. */
	return b;
}
