/* mesh_camera.c: POV-Ray 3.7's mesh_camera rays (TracePixel::CreateCameraRay, MESH_CAMERA)
 * and the face index it builds while parsing (Parser::Parse_Mesh_Camera). */
#include "scene/mesh_camera.h"

#include <math.h>
#include <string.h>

#include "core/arena.h"
#include "math/transform.h"
#include "scene/camera.h"
#include "scene/mesh_int.h"

/* POV-Ray's EPSILON: a direction.z below -EPSILON turns the rays round. */
#define FLIP_EPSILON 1e-10

int nb_mesh_camera_faces(const struct nb_mesh *data)
{
	return data->n_tris;
}

int nb_mesh_camera_index(struct nb_mesh_camera *mc, struct nb_arena *arena)
{
	unsigned faces = 0;
	mc->face_end = nb_arena_alloc(arena, (size_t)mc->n_meshes * sizeof *mc->face_end);
	if (!mc->face_end)
		return -1;
	for (int i = 0; i < mc->n_meshes; i++)
		mc->face_end[i] = faces += (unsigned)mc->meshes[i].data->n_tris;
	if (mc->method != 3)
		return 0;
	const struct nb_mesh *m = mc->meshes[0].data;
	mc->words = (m->n_tris + 31) / 32;
	for (int i = 0; i < 10; i++) {
		mc->u_xref[i] = nb_arena_alloc(arena, (size_t)(mc->words ? mc->words : 1) * 4);
		mc->v_xref[i] = nb_arena_alloc(arena, (size_t)(mc->words ? mc->words : 1) * 4);
		if (!mc->u_xref[i] || !mc->v_xref[i])
			return -1;
		memset(mc->u_xref[i], 0, (size_t)(mc->words ? mc->words : 1) * 4);
		memset(mc->v_xref[i], 0, (size_t)(mc->words ? mc->words : 1) * 4);
	}
	for (int f = 0; f < m->n_tris; f++) {
		int lo[2] = { 9, 9 }, hi[2] = { 0, 0 };
		for (int k = 0; k < 3; k++) {
			const double *uv = m->uv ? m->uv[m->uvi[f][k]] : m->uv0;
			for (int a = 0; a < 2; a++) {
				int c = (int)(uv[a] * 10); /* truncated towards zero, as POV-Ray's int() */
				if (k == 0 || c < lo[a])
					lo[a] = c;
				if (k == 0 || c > hi[a])
					hi[a] = c;
			}
		}
		for (int a = 0; a < 2; a++) {
			lo[a] = lo[a] < 9 ? lo[a] : 9;
			hi[a] = hi[a] < 9 ? hi[a] : 9;
		}
		/* POV-Ray indexes the columns from the (clipped) minimum without a lower clip. */
		for (int c = lo[0] < 0 ? 0 : lo[0]; c <= hi[0]; c++)
			mc->u_xref[c][f / 32] |= 1u << (f % 32);
		for (int c = lo[1] < 0 ? 0 : lo[1]; c <= hi[1]; c++)
			mc->v_xref[c][f / 32] |= 1u << (f % 32);
	}
	return 0;
}

/* The face's centroid, summed and divided in single precision as POV-Ray's float
 * vertices are, and its stored (single precision) normal. */
static void centroid_ray(const struct nb_mesh *m, int f, struct nb_ray *r)
{
	const struct nb_mesh_tri *t = &m->tri[f];
	const float *a = m->vert[t->v[0]], *b = m->vert[t->v[1]], *c = m->vert[t->v[2]];
	float x = (a[0] + b[0] + c[0]) / 3, y = (a[1] + b[1] + c[1]) / 3, z = (a[2] + b[2] + c[2]) / 3;
	r->o = nb_v3(x, y, z);
	r->d = nb_v3(t->normal[0], t->normal[1], t->normal[2]);
}

/* What every distribution type does once it has a point and a normal on the face. */
static void place(const struct nb_camera *cam, const struct nb_mesh_camera_mesh *mm,
		  struct nb_ray *r)
{
	r->o = nb_v3_madd(r->o, r->d, cam->location.z);
	if (cam->direction.z < -FLIP_EPSILON)
		r->d = nb_v3_scale(r->d, -1.0);
	if (mm->trans) {
		r->o = nb_transform_point(mm->trans, r->o);
		r->d = nb_transform_normal(mm->trans, r->d);
	}
}

/* Type 3: the first face (in index order) whose uv triangle holds (u, v). */
static int uv_ray(const struct nb_mesh_camera *mc, double u, double v, struct nb_ray *r)
{
	const struct nb_mesh *m = mc->meshes[0].data;
	int cu = (u * 10) < 9 ? (int)(unsigned)(u * 10) : 9;
	int cv = (v * 10) < 9 ? (int)(unsigned)(v * 10) : 9;
	for (int w = 0; w < mc->words; w++) {
		uint32_t bits = mc->u_xref[cu][w] & mc->v_xref[cv][w];
		for (int b = 0; bits && b < 32; b++) {
			if (!(bits >> b & 1))
				continue;
			int f = w * 32 + b;
			const struct nb_mesh_tri *t = &m->tri[f];
			const double *p1 = m->uv ? m->uv[m->uvi[f][0]] : m->uv0;
			const double *p2 = m->uv ? m->uv[m->uvi[f][1]] : m->uv0;
			const double *p3 = m->uv ? m->uv[m->uvi[f][2]] : m->uv0;
			double scale = (p2[0] - p1[0]) * (p3[1] - p1[1]) - (p3[0] - p1[0]) * (p2[1] - p1[1]);
			double b1 = ((p2[0] - u) * (p3[1] - v) - (p3[0] - u) * (p2[1] - v)) / scale;
			double b2 = ((p3[0] - u) * (p1[1] - v) - (p1[0] - u) * (p3[1] - v)) / scale;
			double b3 = ((p1[0] - u) * (p2[1] - v) - (p2[0] - u) * (p1[1] - v)) / scale;
			if (b1 < 0 || b2 < 0 || b3 < 0)
				continue;
			const float *a = m->vert[t->v[0]], *bb = m->vert[t->v[1]], *c = m->vert[t->v[2]];
			r->o = nb_v3(a[0] * b1 + bb[0] * b2 + c[0] * b3, a[1] * b1 + bb[1] * b2 + c[1] * b3,
				     a[2] * b1 + bb[2] * b2 + c[2] * b3);
			r->d = nb_v3(t->normal[0], t->normal[1], t->normal[2]);
			if (mc->smooth && t->smooth) {
				const struct nb_mesh_smooth *s = &m->smooth[f];
				double q1[3] = { a[0], a[1], a[2] }, q2[3] = { bb[0], bb[1], bb[2] };
				double q3[3] = { c[0], c[1], c[2] };
				nb_vec3 n1 = nb_v3(m->nrm[s->n[0]][0], m->nrm[s->n[0]][1], m->nrm[s->n[0]][2]);
				nb_vec3 n2 = nb_v3(m->nrm[s->n[1]][0], m->nrm[s->n[1]][1], m->nrm[s->n[1]][2]);
				nb_vec3 n3 = nb_v3(m->nrm[s->n[2]][0], m->nrm[s->n[2]][1], m->nrm[s->n[2]][2]);
				r->d = nb_tri_smooth(r->o, q1, q2, q3, s->perp, t->vaxis, n1, n2, n3);
			}
			return 1;
		}
	}
	return 0;
}

int nb_mesh_camera_ray(const struct nb_camera *cam, int width, int height, double px,
		       double py, int ray_number, struct nb_ray *out)
{
	const struct nb_mesh_camera *mc = cam->mesh;
	double w = width, h = height;
	/* The position is clipped to the image; types 0..2 then take whole pixels. */
	double x = px < w - 1.0 ? px : w - 1.0, y = py < h - 1.0 ? py : h - 1.0;
	x = x > 0.0 ? x : 0.0;
	y = y > 0.0 ? y : 0.0;
	unsigned face = (unsigned)y * (unsigned)width + (unsigned)x;
	const struct nb_mesh_camera_mesh *mm;

	switch (mc->method) {
	case 0:
		mm = &mc->meshes[ray_number];
		if (face >= (unsigned)mm->data->n_tris)
			return 0;
		centroid_ray(mm->data, (int)face, out);
		break;
	case 1: {
		unsigned total = mc->face_end[mc->n_meshes - 1], last = 0;
		int i;
		face += (unsigned)ray_number * total;
		if (face >= total)
			return 0;
		for (i = 0; i < mc->n_meshes && mc->face_end[i] <= face; i++)
			last = mc->face_end[i];
		mm = &mc->meshes[i];
		centroid_ray(mm->data, (int)(face - last), out);
		break;
	}
	case 2: {
		unsigned n = (unsigned)mc->n_meshes;
		unsigned k = (unsigned)(x / (w / n));
		if (k >= n)
			k = n - 1;
		mm = &mc->meshes[k];
		face = (unsigned)y * ((unsigned)width / n) + (unsigned)x;
		if (face >= (unsigned)mm->data->n_tris)
			return 0;
		centroid_ray(mm->data, (int)face, out);
		break;
	}
	default:
		mm = &mc->meshes[0];
		if (!uv_ray(mc, (x - 0.5) / w, 1.0 - (y + 0.5) / h, out))
			return 0;
		break;
	}
	place(cam, mm, out);
	if (cam->normal) {
		/* POV-Ray perturbs at (0, 0, 0): the mesh camera sets no image-plane point */
		out->d = nb_v3_norm(out->d);
		out->d = nb_normal_perturb(cam->normal, out->d, nb_v3(0, 0, 0));
	}
	out->d = nb_v3_norm(out->d);
	return 1;
}
