/* mesh.c: POV-Ray's mesh and mesh2: triangles sharing single-precision vertex and normal
 * arrays, in the object's local space (a mesh keeps its transform, as POV-Ray's does), with
 * a bounding tree of its own over the triangles (mesh_tree.c).
 *
 * Each face is set up as POV-Ray's Compute_Mesh_Triangle does (docs/povray-behaviour.md
 * "Triangles and meshes"): plane normal (p3 - p1) x (p2 - p1) normalised and kept in
 * single precision, the distance in double, the dominant axis, the swap of the first two
 * vertices (with their normal and uv indices) and the smooth frame. A face with a zero
 * cross product keeps a zero normal and is never hit. Rays go to local space with the
 * direction normalised; local depths divided by its length are world depths. A mesh is
 * solid only with an inside_vector: a point is inside when a ray from it along that
 * vector crosses the triangles an odd number of times (every crossing counts, a shared
 * edge twice, as in POV-Ray).
 */
#include <stdlib.h>
#include <string.h>

#include "core/arena.h"
#include "scene/mesh_int.h"

static void vert3(const struct nb_mesh *m, int i, double *p)
{
	p[0] = m->vert[i][0];
	p[1] = m->vert[i][1];
	p[2] = m->vert[i][2];
}

static nb_vec3 nrm3(const struct nb_mesh *m, int i)
{
	return nb_v3(m->nrm[i][0], m->nrm[i][1], m->nrm[i][2]);
}

static int same_normals(const struct nb_mesh_input *in, const int *n)
{
	double l1 = 0, l2 = 0;
	for (int k = 0; k < 3; k++) {
		double a = (double)in->nrm[n[0]][k] - in->nrm[n[1]][k];
		double b = (double)in->nrm[n[0]][k] - in->nrm[n[2]][k];
		l1 += a * a;
		l2 += b * b;
	}
	return !(fabs(l1) > NB_EPSILON || fabs(l2) > NB_EPSILON);
}

static void setup_face(struct nb_mesh *m, const struct nb_mesh_input *in, int i)
{
	const struct nb_mesh_face *f = &in->faces[i];
	struct nb_mesh_tri *t = &m->tri[i];
	int v[3] = {f->v[0], f->v[1], f->v[2]}, n[3] = {f->n[0], f->n[1], f->n[2]};
	int uv[3] = {f->uv[0], f->uv[1], f->uv[2]};
	int smooth = n[0] >= 0 && !same_normals(in, n);
	double p1[3], p2[3], p3[3];
	vert3(m, v[0], p1);
	vert3(m, v[1], p2);
	vert3(m, v[2], p3);
	nb_vec3 e1 = nb_v3(p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]);
	nb_vec3 e2 = nb_v3(p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]);
	nb_vec3 nn = nb_v3_cross(e2, e1);
	double len = nb_v3_len(nn);
	memset(t, 0, sizeof *t);
	if (len == 0.0) {
		memcpy(t->v, v, sizeof v);
		return; /* a zero normal: never hit */
	}
	nn = nb_v3_scale(nn, 1.0 / len);
	t->dist = -nb_v3_dot(nn, nb_v3(p1[0], p1[1], p1[2]));
	t->axis = (unsigned char)nb_tri_axis(fabs(nn.x), fabs(nn.y), fabs(nn.z));
	if (nb_tri_swap(t->axis, p1, p2, p3)) {
		int s = v[0]; v[0] = v[1]; v[1] = s;
		s = uv[0]; uv[0] = uv[1]; uv[1] = s;
		s = n[0]; n[0] = n[1]; n[1] = s;
		double q[3];
		memcpy(q, p1, sizeof q);
		memcpy(p1, p2, sizeof q);
		memcpy(p2, q, sizeof q);
	}
	t->normal[0] = (float)nn.x;
	t->normal[1] = (float)nn.y;
	t->normal[2] = (float)nn.z;
	memcpy(t->v, v, sizeof v);
	if (m->uvi)
		memcpy(m->uvi[i], uv, sizeof uv);
	if (smooth) {
		struct nb_mesh_smooth *s = &m->smooth[i];
		int vaxis;
		nb_tri_perp(p1, p2, p3, &s->perp, &vaxis);
		memcpy(s->n, n, sizeof n);
		t->vaxis = (unsigned char)vaxis;
		t->smooth = 1;
	}
}

static int any_smooth(const struct nb_mesh_input *in)
{
	for (int i = 0; i < in->n_faces; i++)
		if (in->faces[i].n[0] >= 0)
			return 1;
	return 0;
}

struct nb_mesh *nb_mesh_new(struct nb_arena *arena, const struct nb_mesh_input *in)
{
	struct nb_mesh *m = nb_arena_alloc(arena, sizeof *m);
	if (!m)
		return NULL;
	memset(m, 0, sizeof *m);
	m->n_tris = in->n_faces;
	m->n_verts = in->n_verts;
	m->tri = nb_arena_alloc(arena, (size_t)in->n_faces * sizeof *m->tri);
	m->vert = nb_arena_dup(arena, in->vert, (size_t)in->n_verts * sizeof *m->vert);
	if (!m->tri || !m->vert)
		return NULL;
	if (in->n_normals > 0 && any_smooth(in)) {
		m->nrm = nb_arena_dup(arena, in->nrm, (size_t)in->n_normals * sizeof *m->nrm);
		m->smooth = nb_arena_alloc(arena, (size_t)in->n_faces * sizeof *m->smooth);
		if (!m->nrm || !m->smooth)
			return NULL;
	}
	int has_uv = 0, has_tex = 0, has_three = 0;
	for (int i = 0; i < in->n_faces; i++) {
		has_uv |= in->faces[i].uv[0] | in->faces[i].uv[1] | in->faces[i].uv[2];
		has_tex |= in->faces[i].tex >= 0;
		has_three |= in->faces[i].three;
	}
	if (in->n_uvs > 0 && has_uv) {
		m->uv = nb_arena_dup(arena, in->uv, (size_t)in->n_uvs * sizeof *m->uv);
		m->uvi = nb_arena_alloc(arena, (size_t)in->n_faces * sizeof *m->uvi);
		if (!m->uv || !m->uvi)
			return NULL;
	} else if (in->n_uvs > 0) {
		m->uv0[0] = in->uv[0][0];
		m->uv0[1] = in->uv[0][1];
	}
	if (has_tex) {
		m->tex = nb_arena_alloc(arena, (size_t)in->n_faces * sizeof *m->tex);
		if (!m->tex)
			return NULL;
		for (int i = 0; i < in->n_faces; i++)
			m->tex[i] = in->faces[i].tex;
	}
	if (has_tex && has_three) {
		m->tex23 = nb_arena_alloc(arena, (size_t)in->n_faces * sizeof *m->tex23);
		if (!m->tex23)
			return NULL;
		for (int i = 0; i < in->n_faces; i++) {
			const struct nb_mesh_face *f = &in->faces[i];
			m->tex23[i][0] = f->three ? f->tex23[0] : -1;
			m->tex23[i][1] = f->three ? f->tex23[1] : -1;
		}
	}
	for (int i = 0; i < in->n_faces; i++)
		setup_face(m, in, i);
	nb_vec3 iv = in->inside;
	if (fabs(iv.x) < NB_EPSILON && fabs(iv.y) < NB_EPSILON && fabs(iv.z) < NB_EPSILON) {
		m->has_inside = 0;
	} else {
		m->has_inside = 1;
		m->inside = nb_v3_norm(iv);
	}
	return nb_mesh_tree_build(m, arena) == 0 ? m : NULL;
}

int nb_mesh_triangle_count(const struct nb_mesh *m)
{
	return m->n_tris;
}

int nb_mesh_tri_hit(const struct nb_mesh *m, int i, nb_vec3 o, nb_vec3 d, double *depth)
{
	const struct nb_mesh_tri *t = &m->tri[i];
	double p1[3], p2[3], p3[3];
	nb_vec3 n = nb_v3(t->normal[0], t->normal[1], t->normal[2]);
	/* The plane test first: most triangles a box lets through miss it. */
	double nd = n.x * d.x + n.y * d.y + n.z * d.z;
	if (fabs(nd) < NB_EPSILON)
		return 0;
	vert3(m, t->v[0], p1);
	vert3(m, t->v[1], p2);
	vert3(m, t->v[2], p3);
	return nb_tri_hit(o, d, n, t->dist, t->axis, p1, p2, p3, depth);
}

/* The ray in mesh space, direction normalised; *len is the factor from local depths to
 * world depths. */
static void local_ray(const struct nb_object *o, nb_vec3 ro, nb_vec3 rd, nb_vec3 *p, nb_vec3 *d,
		      double *len)
{
	if (o->trans) {
		*p = nb_transform_inv_point(o->trans, ro);
		*d = nb_transform_inv_direction(o->trans, rd);
		*len = nb_v3_len(*d);
		*d = nb_v3_scale(*d, 1.0 / *len);
	} else {
		*p = ro;
		*d = rd;
		*len = 1.0;
	}
}

struct push_ctx {
	const struct nb_object *o;
	const struct nb_ray *r;
	double len, tmax;
	int part, n;
	struct nb_isect_stack *st;
};

static int push_hit(void *user, int tri, double depth)
{
	struct push_ctx *c = user;
	int rc = nb_shape_push(c->st, c->o, c->r, depth / c->len, c->tmax, c->part);
	if (rc < 0)
		return -1;
	if (rc > 0) {
		c->st->v[c->st->n - 1].elem = tri;
		c->n++;
	}
	return 0;
}

int nb_mesh_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st)
{
	const struct nb_mesh *m = o->u.mesh.data;
	struct push_ctx c = {o, r, 1.0, tmax, inv ? NB_PART_INVERTED : 0, 0, st};
	nb_vec3 p, d;
	local_ray(o, r->o, r->d, &p, &d, &c.len);
	/* A mesh that is not solid needs only its nearest hits (POV-Ray stops there too); a
	 * solid one gives every hit, for CSG. */
	double local_max = tmax * c.len;
	if (nb_mesh_tree_walk(m, p, d, local_max, !m->has_inside, push_hit, &c) < 0)
		return -1;
	return c.n;
}

static int count_hit(void *user, int tri, double depth)
{
	(void)tri;
	(void)depth;
	++*(int *)user;
	return 0;
}

int nb_mesh_inside(const struct nb_object *o, nb_vec3 pt, int inv)
{
	const struct nb_mesh *m = o->u.mesh.data;
	if (!m->has_inside)
		return 0;
	nb_vec3 p, d;
	double len;
	local_ray(o, pt, m->inside, &p, &d, &len);
	int n = 0;
	nb_mesh_tree_walk(m, p, d, INFINITY, 0, count_hit, &n);
	return (n & 1) ^ (inv != 0);
}

nb_vec3 nb_mesh_normal(const struct nb_object *o, const struct nb_isect *h)
{
	const struct nb_mesh *m = o->u.mesh.data;
	const struct nb_mesh_tri *t = &m->tri[h->elem];
	nb_vec3 n;
	if (t->smooth) {
		const struct nb_mesh_smooth *s = &m->smooth[h->elem];
		nb_vec3 ip = o->trans ? nb_transform_inv_point(o->trans, h->p) : h->p;
		double p1[3], p2[3], p3[3];
		vert3(m, t->v[0], p1);
		vert3(m, t->v[1], p2);
		vert3(m, t->v[2], p3);
		n = nb_tri_smooth(ip, p1, p2, p3, s->perp, t->vaxis, nrm3(m, s->n[0]),
				  nrm3(m, s->n[1]), nrm3(m, s->n[2]));
		if (o->trans)
			n = nb_transform_normal(o->trans, n);
		return nb_v3_norm(n);
	}
	n = nb_v3(t->normal[0], t->normal[1], t->normal[2]);
	return o->trans ? nb_v3_norm(nb_transform_normal(o->trans, n)) : n;
}

struct nb_bbox nb_mesh_bbox(const struct nb_object *o)
{
	struct nb_bbox b = nb_mesh_tree_bounds(o->u.mesh.data);
	return o->trans ? nb_transform_bbox(o->trans, b) : b;
}

const struct nb_texture *nb_object_hit_texture(const struct nb_isect *h)
{
	const struct nb_object *o = h->obj;
	if (o->kind != NB_SHAPE_MESH || !o->u.mesh.data->tex)
		return NULL;
	int k = o->u.mesh.data->tex[h->elem];
	return k >= 0 && k < o->u.mesh.n_textures ? o->u.mesh.textures[k] : NULL;
}

/* POV-Ray's Mesh::UVCoord: each vertex's weight is one plus the projection of the point's
 * offset from it onto the perpendicular from the opposite side, over that perpendicular's
 * length squared. */
static double weight(const double *a, const double *b, const double *c, nb_vec3 p)
{
	nb_vec3 side1 = nb_v3(c[0] - b[0], c[1] - b[1], c[2] - b[2]);
	nb_vec3 side2 = nb_v3(c[0] - a[0], c[1] - a[1], c[2] - a[2]);
	nb_vec3 va = nb_v3(p.x - a[0], p.y - a[1], p.z - a[2]);
	double t1 = nb_v3_dot(side2, side1), t2 = nb_v3_dot(side1, side1);
	nb_vec3 vb = nb_v3_sub(nb_v3_scale(side1, t1 / t2), side2);
	return 1.0 + nb_v3_dot(va, vb) / nb_v3_dot(vb, vb);
}

int nb_object_hit_textures3(const struct nb_isect *h, const struct nb_texture *tex[3], float w[3])
{
	const struct nb_object *o = h->obj;
	if (o->kind != NB_SHAPE_MESH || !o->u.mesh.data->tex23)
		return 0;
	const struct nb_mesh *m = o->u.mesh.data;
	const int *k23 = m->tex23[h->elem];
	int k[3] = {m->tex[h->elem], k23[0], k23[1]};
	if (k23[0] < 0)
		return 0;
	for (int i = 0; i < 3; i++)
		tex[i] = k[i] >= 0 && k[i] < o->u.mesh.n_textures ? o->u.mesh.textures[k[i]] : NULL;
	const struct nb_mesh_tri *t = &m->tri[h->elem];
	nb_vec3 p = o->trans ? nb_transform_inv_point(o->trans, h->p) : h->p;
	double p1[3], p2[3], p3[3];
	vert3(m, t->v[0], p1);
	vert3(m, t->v[1], p2);
	vert3(m, t->v[2], p3);
	w[0] = (float)weight(p1, p2, p3, p);
	w[1] = (float)weight(p2, p3, p1, p);
	w[2] = (float)weight(p3, p1, p2, p);
	float sum = (float)(1.0 / (w[0] + w[1] + w[2]));
	for (int i = 0; i < 3; i++)
		w[i] *= sum;
	return 3;
}

void nb_mesh_hit_uv(const struct nb_isect *h, double uv[2])
{
	const struct nb_object *o = h->obj;
	const struct nb_mesh *m = o->u.mesh.data;
	if (!m->uvi) {
		uv[0] = m->uv0[0];
		uv[1] = m->uv0[1];
		return;
	}
	const struct nb_mesh_tri *t = &m->tri[h->elem];
	nb_vec3 p = o->trans ? nb_transform_inv_point(o->trans, h->p) : h->p;
	double p1[3], p2[3], p3[3];
	vert3(m, t->v[0], p1);
	vert3(m, t->v[1], p2);
	vert3(m, t->v[2], p3);
	double w1 = weight(p1, p2, p3, p), w2 = weight(p2, p1, p3, p), w3 = weight(p3, p1, p2, p);
	const int *k = m->uvi[h->elem];
	uv[0] = w1 * m->uv[k[0]][0] + w2 * m->uv[k[1]][0] + w3 * m->uv[k[2]][0];
	uv[1] = w1 * m->uv[k[0]][1] + w2 * m->uv[k[1]][1] + w3 * m->uv[k[2]][1];
}
