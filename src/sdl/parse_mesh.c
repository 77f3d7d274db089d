/* parse_mesh.c: triangle, smooth_triangle, mesh and mesh2 as POV-Ray 3.7 reads them
 * (Parse_Triangle, Parse_Smooth_Triangle, Parse_Mesh, Parse_Mesh2), with its checks and
 * messages; the object modifiers after them are parse_object.c's.
 *
 * A mesh's triangles share vertices: mesh {} merges equal vertices and normals (after
 * rounding to single precision, as POV-Ray stores them) through a hash table; mesh2 {}
 * gives them by index. Degenerate triangles of mesh {} are dropped as POV-Ray drops them.
 * Per-triangle textures of mesh {} must be texture identifiers (`texture { T }`), each
 * distinct identifier copied once into the object's texture list.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "scene/shape.h"
#include "sdl/grammar.h"

/* ---- growing arrays in malloc'ed memory (freed once the mesh is built) ---- */

struct buf {
	void *v;
	int n, cap;
	size_t elem;
};

static void *buf_add(struct buf *b)
{
	if (b->n == b->cap) {
		int cap = b->cap ? 2 * b->cap : 256;
		void *v = realloc(b->v, (size_t)cap * b->elem);
		if (!v)
			return NULL;
		b->v = v;
		b->cap = cap;
	}
	return (char *)b->v + (size_t)b->n++ * b->elem;
}

/* Index of float vector f in b (added when new): an open-addressing table on its bits. */
struct vhash {
	int *slot;
	size_t cap; /* a power of two */
};

static uint64_t hash3(const float *f)
{
	uint32_t u[3];
	memcpy(u, f, sizeof u);
	uint64_t h = 1469598103934665603ull;
	for (int k = 0; k < 3; k++)
		h = (h ^ u[k]) * 1099511628211ull;
	return h ^ (h >> 29);
}

static int vhash_index(struct vhash *h, struct buf *b, const float *f)
{
	if ((size_t)b->n * 2 >= h->cap) {
		size_t cap = h->cap ? 2 * h->cap : 1024;
		int *slot = malloc(cap * sizeof *slot);
		if (!slot)
			return -1;
		memset(slot, 0xff, cap * sizeof *slot);
		for (int i = 0; i < b->n; i++) {
			size_t s = hash3((float *)b->v + 3 * i) & (cap - 1);
			while (slot[s] >= 0)
				s = (s + 1) & (cap - 1);
			slot[s] = i;
		}
		free(h->slot);
		h->slot = slot;
		h->cap = cap;
	}
	size_t s = hash3(f) & (h->cap - 1);
	for (; h->slot[s] >= 0; s = (s + 1) & (h->cap - 1))
		if (memcmp((float *)b->v + 3 * h->slot[s], f, 3 * sizeof *f) == 0)
			return h->slot[s];
	float *dst = buf_add(b);
	if (!dst)
		return -1;
	memcpy(dst, f, 3 * sizeof *f);
	return h->slot[s] = b->n - 1;
}

static void to_float(nb_vec3 v, float *f)
{
	f[0] = (float)v.x;
	f[1] = (float)v.y;
	f[2] = (float)v.z;
}

/* ---- triangle and smooth_triangle ---- */

static int vectors(struct nb_parser *p, nb_vec3 *v, int n)
{
	int rc = NB_OK;
	for (int i = 0; i < n && !rc; i++)
		if (!(rc = nb_expr_vector(p, &v[i])) && i < n - 1)
			rc = nb_grammar_comma(p);
	return rc;
}

int nb_grammar_triangle_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct nb_triangle *t = nb_arena_alloc(p->arena, sizeof *t);
	if (!t)
		return nb_grammar_nomem(p);
	memset(t, 0, sizeof *t);
	int rc = vectors(p, t->p, 3);
	if (rc)
		return rc;
	if (nb_triangle_setup(t) != 0)
		nb_parser_warning(p, NULL, "Degenerate triangle. Please remove.");
	o->u.triangle.t = t;
	return NB_OK;
}

int nb_grammar_smooth_triangle_params(struct nb_parser *p, const struct nb_token *kw,
				      struct nb_object *o)
{
	struct nb_triangle *t = nb_arena_alloc(p->arena, sizeof *t);
	nb_vec3 v[6];
	if (!t)
		return nb_grammar_nomem(p);
	memset(t, 0, sizeof *t);
	int rc = vectors(p, v, 6), degenerate = 0;
	if (rc)
		return rc;
	t->smooth = 1;
	for (int k = 0; k < 3; k++) {
		t->p[k] = v[2 * k];
		double len = nb_v3_len(v[2 * k + 1]);
		degenerate |= len == 0.0;
		t->n[k] = len == 0.0 ? v[2 * k + 1] : nb_v3_norm(v[2 * k + 1]);
	}
	if (degenerate)
		t->degenerate = 1;
	else
		degenerate = nb_triangle_setup(t) != 0;
	if (degenerate)
		nb_parser_warning(p, NULL, "Degenerate triangle. Please remove.");
	o->u.triangle.t = t;
	return NB_OK;
}

/* ---- what mesh and mesh2 collect ---- */

struct mesh_parse {
	struct buf vert, nrm, uv, face;
	struct vhash vh, nh;
	struct nb_texture **tex;     /* the object's textures (arena) */
	const void **tex_src;        /* mesh {}: the identifiers' textures they copy */
	int n_tex;
	nb_vec3 inside;
};

static void mesh_parse_init(struct mesh_parse *m)
{
	memset(m, 0, sizeof *m);
	m->vert.elem = m->nrm.elem = 3 * sizeof(float);
	m->uv.elem = 2 * sizeof(double);
	m->face.elem = sizeof(struct nb_mesh_face);
}

static void mesh_parse_release(struct mesh_parse *m)
{
	free(m->vert.v);
	free(m->nrm.v);
	free(m->uv.v);
	free(m->face.v);
	free(m->vh.slot);
	free(m->nh.slot);
	free(m->tex_src);
}

static int mesh_finish(struct nb_parser *p, const struct nb_token *kw, struct mesh_parse *m,
		       struct nb_object *o)
{
	struct nb_mesh_input in = {m->vert.v, m->vert.n, m->nrm.v, m->nrm.n, m->uv.v, m->uv.n,
				   m->face.v, m->face.n, m->inside};
	(void)kw;
	const struct nb_mesh *mesh = nb_mesh_new(p->arena, &in);
	if (!mesh)
		return nb_grammar_nomem(p);
	o->u.mesh.data = mesh;
	o->u.mesh.textures = m->tex;
	o->u.mesh.n_textures = m->n_tex;
	return NB_OK;
}

/* ---- mesh { } ---- */

static int uv_vectors(struct nb_parser *p, double uv[3][2])
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	memset(uv, 0, 6 * sizeof(double));
	if (rc)
		return rc;
	if (!nb_tok_is_kw(&t, "uv_vectors")) {
		nb_parser_unget(p, &t);
		return NB_OK;
	}
	for (int k = 0; k < 3 && !rc; k++)
		if (!(rc = nb_expr_vector_n(p, 2, uv[k])) && k < 2)
			rc = nb_grammar_comma(p);
	return rc;
}

/* A texture identifier's index in the object's list, added when new. */
static int texture_index(struct nb_parser *p, struct mesh_parse *m, const struct nb_token *id,
			 int *index)
{
	int rc;
	*index = -1;
	if (id->kind != NB_TOK_IDENT || !id->value || id->value->kind != NB_VAL_TEXTURE)
		return nb_parser_expected(p, id, "texture identifier");
	for (int i = 0; i < m->n_tex; i++)
		if (m->tex_src[i] == id->value->ptr)
			*index = i;
	if (*index < 0) {
		struct nb_texture *copy = nb_grammar_texture_copy(p, id->value->ptr, &rc);
		if (!copy)
			return rc ? rc : nb_grammar_nomem(p);
		if ((rc = nb_grammar_push_ptr(p, (void ***)&m->tex, &m->n_tex, copy)))
			return rc;
		const void **src = realloc(m->tex_src, (size_t)m->n_tex * sizeof *src);
		if (!src)
			return nb_grammar_nomem(p);
		m->tex_src = src;
		src[m->n_tex - 1] = id->value->ptr;
		*index = m->n_tex - 1;
	}
	return NB_OK;
}

/* `texture { T }` after a mesh triangle (its index in the object's list, or -1), or
 * `texture_list { T1, T2, T3 }`: one per vertex (POV-Ray's Parse_Mesh_Texture). */
static int mesh_texture(struct nb_parser *p, struct mesh_parse *m, int idx[3], int *three)
{
	struct nb_token t, id;
	int rc = nb_parser_next(p, &t);
	idx[0] = idx[1] = idx[2] = -1;
	*three = 0;
	if (rc)
		return rc;
	if (nb_tok_is_kw(&t, "texture_list")) {
		if ((rc = nb_grammar_begin(p, &t)))
			return rc;
		for (int k = 0; k < 3; k++) {
			if ((rc = nb_parser_next(p, &id)) || (rc = texture_index(p, m, &id, &idx[k])))
				return rc;
			if (k < 2 && (rc = nb_grammar_comma(p)))
				return rc;
		}
		*three = 1;
		return nb_grammar_end(p, &t);
	}
	if (!nb_tok_is_kw(&t, "texture")) {
		nb_parser_unget(p, &t);
		return NB_OK;
	}
	if ((rc = nb_grammar_begin(p, &t)) || (rc = nb_parser_next(p, &id)) ||
	    (rc = texture_index(p, m, &id, &idx[0])))
		return rc;
	return nb_grammar_end(p, &t);
}

static int add_uv(struct mesh_parse *m, const double *uv)
{
	/* Equal uv pairs share one entry (POV-Ray hashes them); only the first is kept
	 * shared here, the rest are stored as given. */
	const double (*all)[2] = m->uv.v;
	if (m->uv.n > 0 && all[0][0] == uv[0] && all[0][1] == uv[1])
		return 0;
	double *d = buf_add(&m->uv);
	if (!d)
		return -1;
	d[0] = uv[0];
	d[1] = uv[1];
	return m->uv.n - 1;
}

static int degenerate3(nb_vec3 a, nb_vec3 b, nb_vec3 c)
{
	return nb_v3_len(nb_v3_cross(nb_v3_sub(a, b), nb_v3_sub(c, b))) == 0.0;
}

static int mesh_triangle(struct nb_parser *p, const struct nb_token *kw, struct mesh_parse *m,
			 int smooth, int *warned)
{
	nb_vec3 v[6];
	double uv[3][2];
	int tex[3], three, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = vectors(p, v, smooth ? 6 : 3)))
		return rc;
	nb_vec3 pt[3], nm[3];
	for (int k = 0; k < 3; k++) {
		pt[k] = smooth ? v[2 * k] : v[k];
		nm[k] = smooth ? v[2 * k + 1] : nb_v3(0, 0, 0);
		if (smooth && fabs(nm[k].x) < NB_GRAMMAR_EPSILON && fabs(nm[k].y) < NB_GRAMMAR_EPSILON &&
		    fabs(nm[k].z) < NB_GRAMMAR_EPSILON) {
			nm[k].x = 1.0;
			if (!*warned)
				nb_parser_warning(p, kw, "Normal vector in mesh cannot be zero - changing it to <1,0,0>.");
			*warned = 1;
		}
	}
	if ((rc = uv_vectors(p, uv)) || (rc = mesh_texture(p, m, tex, &three)))
		return rc;
	if (!degenerate3(pt[0], pt[1], pt[2])) {
		struct nb_mesh_face *f = buf_add(&m->face);
		if (!f)
			return nb_grammar_nomem(p);
		f->tex = tex[0];
		f->three = three;
		f->tex23[0] = tex[1];
		f->tex23[1] = tex[2];
		for (int k = 0; k < 3; k++) {
			float fv[3];
			to_float(pt[k], fv);
			f->v[k] = vhash_index(&m->vh, &m->vert, fv);
			f->uv[k] = add_uv(m, uv[k]);
			f->n[k] = -1;
			if (smooth) {
				to_float(nb_v3_norm(nm[k]), fv);
				f->n[k] = vhash_index(&m->nh, &m->nrm, fv);
			}
			if (f->v[k] < 0 || f->uv[k] < 0 || (smooth && f->n[k] < 0))
				return nb_grammar_nomem(p);
		}
	}
	return nb_grammar_end(p, kw);
}

int nb_grammar_mesh_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct mesh_parse m;
	int rc = NB_OK, warned = 0;
	mesh_parse_init(&m);
	for (;;) {
		struct nb_token t;
		if ((rc = nb_parser_next(p, &t)))
			break;
		if (nb_tok_is_kw(&t, "triangle") || nb_tok_is_kw(&t, "smooth_triangle")) {
			if ((rc = mesh_triangle(p, &t, &m, nb_tok_is_kw(&t, "smooth_triangle"), &warned)))
				break;
		} else if (nb_tok_is_kw(&t, "inside_vector")) {
			if ((rc = nb_expr_vector(p, &m.inside)))
				break;
		} else {
			nb_parser_unget(p, &t);
			if (m.face.n == 0)
				rc = nb_grammar_error(p, kw, NB_ERR_PARSE, "No triangles in triangle mesh.");
			else
				rc = mesh_finish(p, kw, &m, o);
			break;
		}
	}
	mesh_parse_release(&m);
	return rc;
}

/* ---- mesh2 { } ---- */


/* `n, v1, v2, ...`: the count (as POV-Ray truncates it) then n vectors of dimension dim,
 * each through `store`. */
static int count_of(struct nb_parser *p, int *n)
{
	double v;
	int rc = nb_expr_float(p, &v);
	if (!rc)
		rc = nb_grammar_comma(p);
	*n = v > 2e9 ? 2000000000 : v < -2e9 ? -2000000000 : (int)v;
	return rc;
}

static int vector_block(struct nb_parser *p, const struct nb_token *kw, struct buf *b, int normals,
			int *warned)
{
	int n, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = count_of(p, &n)))
		return rc;
	if (b->n > 0) {
		const char *what = b->elem == 2 * sizeof(double) ? "uv_vectors" : normals ? "normal_vectors" : "vertex_vectors";
		nb_parser_warning(p, kw, "Duplicate %s block; ignoring previous block.", what);
		b->n = 0;
	}
	if (!normals && b->elem != 2 * sizeof(double) && n <= 0)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "No vertices in triangle mesh.");
	for (int i = 0; i < n; i++) {
		void *dst = buf_add(b);
		if (!dst)
			return nb_grammar_nomem(p);
		if (b->elem == 2 * sizeof(double)) {
			if ((rc = nb_expr_vector_n(p, 2, dst)))
				return rc;
		} else {
			nb_vec3 v;
			if ((rc = nb_expr_vector(p, &v)))
				return rc;
			if (normals) {
				if (fabs(v.x) < NB_GRAMMAR_EPSILON && fabs(v.y) < NB_GRAMMAR_EPSILON &&
				    fabs(v.z) < NB_GRAMMAR_EPSILON) {
					v.x = 1.0;
					if (!*warned)
						nb_parser_warning(p, kw, "Normal vector in mesh2 cannot be zero - changing it to <1,0,0>.");
					*warned = 1;
				}
				v = nb_v3_norm(v);
			}
			to_float(v, dst);
		}
		if ((rc = nb_grammar_comma(p)))
			return rc;
	}
	return nb_grammar_end(p, kw);
}

static int texture_list(struct nb_parser *p, const struct nb_token *kw, struct mesh_parse *m)
{
	int n, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = count_of(p, &n)))
		return rc;
	for (int i = 0; i < n; i++) {
		struct nb_token t;
		struct nb_texture *tex;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (!nb_tok_is_kw(&t, "texture"))
			return nb_parser_expected(p, &t, "texture");
		if ((rc = nb_grammar_parse_texture(p, &t, &tex)) ||
		    (rc = nb_grammar_push_ptr(p, (void ***)&m->tex, &m->n_tex, tex)) ||
		    (rc = nb_grammar_comma(p)))
			return rc;
	}
	return nb_grammar_end(p, kw);
}

/* Three indices from a vector, each in [0, limit), else `msg`. */
static int indices(struct nb_parser *p, const struct nb_token *kw, int limit, const char *msg, int *out)
{
	nb_vec3 v;
	int rc = nb_expr_vector(p, &v);
	if (rc || (rc = nb_grammar_comma(p)))
		return rc;
	double d[3] = {v.x, v.y, v.z};
	for (int k = 0; k < 3; k++) {
		if (!(d[k] > -1.0 && d[k] < (double)limit))
			return nb_grammar_error(p, kw, NB_ERR_PARSE, "%s", msg);
		out[k] = (int)d[k];
	}
	return NB_OK;
}

/* The optional texture indices after a face: one is the face's, three one per vertex,
 * blended across the face (POV-Ray's ThreeTex). */
static int face_textures(struct nb_parser *p, const struct nb_token *kw, struct mesh_parse *m,
			 struct nb_mesh_face *f)
{
	int *tex = &f->tex;
	*tex = -1;
	f->three = 0;
	for (int k = 0; k < 3; k++) {
		int yes, rc = nb_grammar_peek_float(p, &yes);
		double v;
		if (rc || !yes)
			return rc;
		if ((rc = nb_expr_float(p, &v)) || (rc = nb_grammar_comma(p)))
			return rc;
		if (!(v > -1.0 && v < (double)m->n_tex))
			return nb_grammar_error(p, kw, NB_ERR_PARSE, "Texture index out of range in mesh2.");
		if (k == 0) {
			*tex = (int)v;
		} else {
			f->tex23[k - 1] = (int)v;
			f->three = k == 2;
		}
	}
	return NB_OK;
}

static int face_indices(struct nb_parser *p, const struct nb_token *kw, struct mesh_parse *m)
{
	int n, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = count_of(p, &n)))
		return rc;
	if (n == 0)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "No triangles in triangle mesh.");
	for (int i = 0; i < n; i++) {
		struct nb_mesh_face *f = buf_add(&m->face);
		if (!f)
			return nb_grammar_nomem(p);
		if ((rc = indices(p, kw, m->vert.n, "Mesh face index out of range.", f->v)) ||
		    (rc = face_textures(p, kw, m, f)))
			return rc;
		for (int k = 0; k < 3; k++)
			f->n[k] = f->uv[k] = -1;
	}
	return nb_grammar_end(p, kw);
}

static int index_block(struct nb_parser *p, const struct nb_token *kw, struct mesh_parse *m,
		       int normals, int *found)
{
	int n, rc;
	if (*found)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Only one %s section is allowed in mesh2",
					normals ? "normal_indices" : "uv_indices");
	*found = 1;
	if ((rc = nb_grammar_begin(p, kw)) || (rc = count_of(p, &n)))
		return rc;
	if (!normals && n != m->face.n)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Number of uv indices must equal number of faces.");
	if (normals && n > m->face.n)
		return nb_grammar_error(p, kw, NB_ERR_PARSE,
					"Number of normal indices cannot be more than the number of faces.");
	struct nb_mesh_face *f = m->face.v;
	for (int i = 0; i < n; i++)
		if ((rc = indices(p, kw, normals ? m->nrm.n : m->uv.n,
				  normals ? "Mesh normal index out of range." : "Mesh UV index out of range.",
				  normals ? f[i].n : f[i].uv)))
			return rc;
	return nb_grammar_end(p, kw);
}

/* POV-Ray's defaults for missing index blocks. */
static int mesh2_defaults(struct nb_parser *p, const struct nb_token *kw, struct mesh_parse *m,
			  int found_uv, int found_n)
{
	struct nb_mesh_face *f = m->face.v;
	if (m->uv.n == 0) {
		double *d = buf_add(&m->uv);
		if (!d)
			return nb_grammar_nomem(p);
		d[0] = d[1] = 0.0;
	}
	if (!found_uv) {
		if (m->uv.n != m->vert.n && m->uv.n != 1)
			return nb_grammar_error(p, kw, NB_ERR_PARSE, "Missing uv_indicies section in mesh2.");
		for (int i = 0; i < m->face.n; i++)
			for (int k = 0; k < 3; k++)
				f[i].uv[k] = m->uv.n == 1 ? 0 : f[i].v[k];
	}
	if (!found_n && m->nrm.n > 0) {
		if (m->nrm.n != m->vert.n)
			return nb_grammar_error(p, kw, NB_ERR_PARSE, "Missing normal_indicies section in mesh2.");
		for (int i = 0; i < m->face.n; i++)
			memcpy(f[i].n, f[i].v, sizeof f[i].n);
	}
	return NB_OK;
}

int nb_grammar_mesh2_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct mesh_parse m;
	struct nb_token t;
	int rc, warned = 0, found_uv = 0, found_n = 0, stage = 0;
	mesh_parse_init(&m);
	/* Vertex, normal and uv vectors in any order, then texture_list, face_indices, the
	 * index blocks in either order and inside_vector. */
	while (!(rc = nb_parser_next(p, &t))) {
		if (stage == 0 && nb_tok_is_kw(&t, "vertex_vectors"))
			rc = vector_block(p, &t, &m.vert, 0, &warned);
		else if (stage == 0 && nb_tok_is_kw(&t, "normal_vectors"))
			rc = vector_block(p, &t, &m.nrm, 1, &warned);
		else if (stage == 0 && nb_tok_is_kw(&t, "uv_vectors"))
			rc = vector_block(p, &t, &m.uv, 0, &warned);
		else if (stage == 0 && nb_tok_is_kw(&t, "texture_list"))
			rc = texture_list(p, &t, &m), stage = 1;
		else if (stage <= 1 && nb_tok_is_kw(&t, "face_indices")) {
			if (m.vert.n == 0)
				rc = nb_grammar_error(p, &t, NB_ERR_PARSE, "Vertex vectors not found in mesh2");
			else
				rc = face_indices(p, &t, &m), stage = 2;
		} else if (stage == 2 && nb_tok_is_kw(&t, "uv_indices"))
			rc = index_block(p, &t, &m, 0, &found_uv);
		else if (stage == 2 && nb_tok_is_kw(&t, "normal_indices"))
			rc = index_block(p, &t, &m, 1, &found_n);
		else if (stage >= 2 && nb_tok_is_kw(&t, "inside_vector"))
			rc = nb_expr_vector(p, &m.inside), stage = 3;
		else if (stage < 2) {
			rc = m.vert.n == 0 ? nb_grammar_error(p, &t, NB_ERR_PARSE, "Vertex vectors not found in mesh2")
					   : nb_parser_expected(p, &t, "face_indices");
		} else {
			nb_parser_unget(p, &t);
			if (!(rc = mesh2_defaults(p, kw, &m, found_uv, found_n)))
				rc = mesh_finish(p, kw, &m, o);
			break;
		}
		if (rc)
			break;
	}
	mesh_parse_release(&m);
	return rc;
}
