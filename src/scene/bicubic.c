/* bicubic.c: bicubic_patch, the Bezier patch of POV-Ray 3.7 (scene/bicubic.h).
 *
 * What POV-Ray computes (docs/povray-behaviour.md, "bicubic_patch"): the control net is
 * halved by de Casteljau's construction at u = 1/2 (the first index), at v = 1/2 (the
 * second) or both, until a piece is flat - its 16 points within `flatness` of the plane of
 * three of its corners - or has been split max(u_steps, v_steps) times (u stops splitting
 * after u_steps levels, v after v_steps). Every piece carries the sphere around its control
 * points (centred at their mean); a ray descends only into pieces whose sphere it passes,
 * and a final piece is the two triangles (00, 03, 33) and (00, 33, 30) of its corners. A
 * hit's normal blends the exact surface normals at the triangle's corners by barycentric
 * weight, and so does its (u, v).
 *
 * POV-Ray's type 0 redoes the subdivision for every ray and type 1 keeps it as a tree; the
 * pieces, spheres and triangles are the same, so both are traced here through the tree,
 * built once when the scene is prepared (after every transform) with each triangle's
 * inverse matrix and corner normals precomputed (the same arithmetic as POV-Ray's per-ray
 * code, only done once). Without a tree - not yet built, or one that would pass MAX_NODES
 * - rays subdivide on the fly, as type 0 does.
 */
#include "scene/bicubic.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene/shape_int.h"

/* POV-Ray's BEZIER_EPSILON (degenerate tangents, triangles and directions) and its
 * BEZIER_TOLERANCE, the smallest depth of a hit. */
#define BEZ_EPSILON 1.0e-10
#define BEZ_TOLERANCE 1.0e-5

/* The largest tree kept (about 200 bytes a node); larger patches subdivide per ray. */
#define MAX_NODES (1 << 15)
/* Subdividing on the fly stops here whatever the steps say: past about 50 halvings the
 * pieces no longer change in double precision. */
#define MAX_DEPTH 64

typedef nb_vec3 net[4][4];

void nb_bicubic_init(struct nb_bicubic *b)
{
	memset(b, 0, sizeof *b);
	b->type = -1;
	b->accuracy = 0.01;
	b->st[1][0] = 1.0;
	b->st[2][0] = b->st[2][1] = 1.0;
	b->st[3][1] = 1.0;
}

/* ---- the surface ---- */

void nb_bicubic_eval(const nb_vec3 cp[4][4], double u, double v, nb_vec3 *p, nb_vec3 *n)
{
	static const double binom[4] = {1.0, 3.0, 3.0, 1.0};
	/* Powers of u and 1 - u (and v) and their derivatives, then the Bernstein sums. */
	double pu[4] = {1.0}, qu[4] = {1.0}, dpu[4] = {0.0}, dqu[4] = {0.0};
	double pv[4] = {1.0}, qv[4] = {1.0}, dpv[4] = {0.0}, dqv[4] = {0.0};
	for (int i = 1; i < 4; i++) {
		pu[i] = pu[i - 1] * u;
		qu[i] = qu[i - 1] * (1.0 - u);
		pv[i] = pv[i - 1] * v;
		qv[i] = qv[i - 1] * (1.0 - v);
		dpu[i] = i * pu[i - 1];
		dqu[i] = -i * qu[i - 1];
		dpv[i] = i * pv[i - 1];
		dqv[i] = -i * qv[i - 1];
	}
	nb_vec3 s = nb_v3(0, 0, 0), tu = s, tv = s;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double c = binom[i] * binom[j];
			double bu = pu[i] * qu[3 - i], bv = pv[j] * qv[3 - j];
			s = nb_v3_madd(s, cp[i][j], c * bu * bv);
			tu = nb_v3_madd(tu, cp[i][j], c * bv * (dpu[i] * qu[3 - i] + pu[i] * dqu[3 - i]));
			tv = nb_v3_madd(tv, cp[i][j], c * bu * (dpv[j] * qv[3 - j] + pv[j] * dqv[3 - j]));
		}
	nb_vec3 c = nb_v3_cross(tu, tv);
	double l2 = nb_v3_dot(c, c);
	*p = s;
	if (l2 > BEZ_EPSILON * nb_v3_dot(tu, tu) * nb_v3_dot(tv, tv))
		*n = nb_v3_scale(c, 1.0 / sqrt(l2));
	else
		*n = nb_v3(1, 0, 0);
}

/* ---- pieces of the net ---- */

static nb_vec3 half(nb_vec3 a, nb_vec3 b)
{
	return nb_v3(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z));
}

/* de Casteljau at 1/2 on the curve c[0..3]: lo and hi get the two halves. */
static void halve(const nb_vec3 c[4], nb_vec3 lo[4], nb_vec3 hi[4])
{
	nb_vec3 a = half(c[0], c[1]), m = half(c[1], c[2]), z = half(c[2], c[3]);
	nb_vec3 b = half(a, m), y = half(m, z);
	lo[0] = c[0];
	lo[1] = a;
	lo[2] = b;
	lo[3] = hi[0] = half(b, y);
	hi[1] = y;
	hi[2] = z;
	hi[3] = c[3];
}

/* Halves along u (the first index). lo may not alias n; hi may not either. */
static void split_u(const net n, net lo, net hi)
{
	for (int j = 0; j < 4; j++) {
		nb_vec3 c[4] = {n[0][j], n[1][j], n[2][j], n[3][j]}, a[4], b[4];
		halve(c, a, b);
		for (int i = 0; i < 4; i++) {
			lo[i][j] = a[i];
			hi[i][j] = b[i];
		}
	}
}

/* Halves along v (the second index); lo may be n itself. */
static void split_v(const net n, net lo, net hi)
{
	for (int i = 0; i < 4; i++) {
		nb_vec3 c[4] = {n[i][0], n[i][1], n[i][2], n[i][3]}, a[4], b[4];
		halve(c, a, b);
		memcpy(lo[i], a, sizeof a);
		memcpy(hi[i], b, sizeof b);
	}
}

/* The sphere around the 16 points: centre their mean, *r2 the largest squared distance. */
static void bounding_sphere(const net n, nb_vec3 *c, double *r2)
{
	double x = 0, y = 0, z = 0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			x += n[i][j].x;
			y += n[i][j].y;
			z += n[i][j].z;
		}
	*c = nb_v3(x / 16.0, y / 16.0, z / 16.0);
	double r = 0.0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			nb_vec3 d = nb_v3_sub(n[i][j], *c);
			double l = d.x * d.x + d.y * d.y + d.z * d.z;
			if (l > r)
				r = l;
		}
	*r2 = r;
}

/* POV-Ray's test: the ray's origin in the sphere, or its line within it (the sphere may be
 * behind the origin; the triangles reject what is). d of unit length. */
static int sphere_admits(nb_vec3 c, double r2, nb_vec3 o, nb_vec3 d)
{
	nb_vec3 w = nb_v3_sub(c, o);
	double l2 = w.x * w.x + w.y * w.y + w.z * w.z;
	if (l2 < r2)
		return 1;
	double k = w.x * d.x + w.y * d.y + w.z * d.z;
	k *= k;
	return k > 0 && l2 - k <= r2 + BEZ_EPSILON;
}

static int apart(nb_vec3 a, nb_vec3 b)
{
	return !(nb_v3_len(nb_v3_sub(a, b)) < NB_EPSILON);
}

/* How far the net's points stray from the plane of three of its corners; -1 when no
 * three usable corners are found (then the piece is never flat). */
static double flatness_of(const net n)
{
	nb_vec3 p0 = n[0][0], p1 = n[0][3], p2 = n[3][0];
	if (!apart(p0, p1)) {
		/* The u = 0 edge has shrunk to a point: the other two corners instead. */
		p1 = n[3][3];
		if (!apart(p0, p1) || !apart(p1, p2))
			return -1.0;
	} else if (!apart(p1, p2)) {
		return -1.0;
	}
	nb_vec3 e1 = nb_v3_sub(p0, p1), e2 = nb_v3_sub(p2, p1);
	nb_vec3 nn = nb_v3_cross(e1, e2);
	double l2 = nb_v3_dot(nn, nn);
	if (l2 <= BEZ_EPSILON * nb_v3_dot(e1, e1) * nb_v3_dot(e2, e2))
		return -1.0;
	nn = nb_v3_scale(nn, 1.0 / sqrt(l2));
	double dist = 0.0 - nb_v3_dot(nn, p0);
	double len = nb_v3_len(nn), worst = 0.0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double h = nb_v3_dot(n[i][j], nn) + dist;
			h = fabs(len) < NB_EPSILON ? 0.0 : h / len;
			if (fabs(h) > worst)
				worst = fabs(h);
		}
	return worst;
}

/* A piece's parameter range. */
struct range {
	double u0, u1, v0, v1;
};

/* The children of the piece n at `depth`: 0 when it is final, else 2 or 4 nets and ranges
 * in POV-Ray's order (low u before high u, low v before high v within each). */
static int children(const struct nb_bicubic *b, const net n, struct range r, int depth,
		    net kid[4], struct range kr[4])
{
	double f = flatness_of(n);
	if (f >= 0.0 && f < b->flatness)
		return 0;
	int su = depth < b->u_steps, sv = depth < b->v_steps;
	double um = (r.u0 + r.u1) / 2.0, vm = (r.v0 + r.v1) / 2.0;
	if (su && sv) {
		net lo, hi;
		split_u(n, lo, hi);
		split_v(lo, kid[0], kid[1]);
		split_v(hi, kid[2], kid[3]);
		kr[0] = (struct range){r.u0, um, r.v0, vm};
		kr[1] = (struct range){r.u0, um, vm, r.v1};
		kr[2] = (struct range){um, r.u1, r.v0, vm};
		kr[3] = (struct range){um, r.u1, vm, r.v1};
		return 4;
	}
	if (su) {
		split_u(n, kid[0], kid[1]);
		kr[0] = (struct range){r.u0, um, r.v0, r.v1};
		kr[1] = (struct range){um, r.u1, r.v0, r.v1};
		return 2;
	}
	if (sv) {
		split_v(n, kid[0], kid[1]);
		kr[0] = (struct range){r.u0, r.u1, r.v0, vm};
		kr[1] = (struct range){r.u0, r.u1, vm, r.v1};
		return 2;
	}
	return 0;
}

/* ---- the triangles of a final piece ---- */

/* POV-Ray's MInvers3 of the rows e1, e2, nn: the cofactors over the determinant, row k
 * being what a dot product with gives coordinate k. 0 when singular. */
static int inverse_rows(nb_vec3 a, nb_vec3 b, nb_vec3 c, nb_vec3 out[3])
{
	out[0] = nb_v3(b.y * c.z - b.z * c.y, -(b.x * c.z - b.z * c.x), b.x * c.y - b.y * c.x);
	out[1] = nb_v3(-(a.y * c.z - a.z * c.y), a.x * c.z - a.z * c.x, -(a.x * c.y - a.y * c.x));
	out[2] = nb_v3(a.y * b.z - a.z * b.y, -(a.x * b.z - a.z * b.x), a.x * b.y - a.y * b.x);
	double det = a.x * b.y * c.z + a.y * b.z * c.x + a.z * b.x * c.y - a.z * b.y * c.x -
		     a.x * b.z * c.y - a.y * b.x * c.z;
	if (fabs(det) < 1.0e-10)
		return 0;
	det = 1.0 / det;
	for (int k = 0; k < 3; k++)
		out[k] = nb_v3_scale(out[k], det);
	return 1;
}

static void make_tri(const struct nb_bicubic *b, const nb_vec3 p[3], const double u[3],
		     const double v[3], struct nb_bicubic_tri *t)
{
	memset(t, 0, sizeof *t);
	nb_vec3 e1 = nb_v3_sub(p[1], p[0]), e2 = nb_v3_sub(p[2], p[0]);
	nb_vec3 nn = nb_v3_cross(e1, e2);
	double l2 = nb_v3_dot(nn, nn);
	if (l2 <= BEZ_EPSILON * nb_v3_dot(e2, e2) * nb_v3_dot(e1, e1))
		return;
	nn = nb_v3_scale(nn, 1.0 / sqrt(l2));
	if (!inverse_rows(e1, e2, nn, t->ib))
		return;
	t->ok = 1;
	t->p0 = p[0];
	for (int k = 0; k < 3; k++) {
		nb_vec3 at;
		nb_bicubic_eval(b->cp, u[k], v[k], &at, &t->n[k]);
		t->u[k] = u[k];
		t->v[k] = v[k];
	}
}

/* Triangles (00, 03, 33) and (00, 33, 30) of the final piece n over r. */
static void make_tris(const struct nb_bicubic *b, const net n, struct range r,
		      struct nb_bicubic_tri t[2])
{
	const nb_vec3 a[3] = {n[0][0], n[0][3], n[3][3]}, c[3] = {n[0][0], n[3][3], n[3][0]};
	const double ua[3] = {r.u0, r.u0, r.u1}, va[3] = {r.v0, r.v1, r.v1};
	const double uc[3] = {r.u0, r.u1, r.u1}, vc[3] = {r.v0, r.v1, r.v0};
	make_tri(b, a, ua, va, &t[0]);
	make_tri(b, c, uc, vc, &t[1]);
}

/* The texture (u, v) of patch parameters (u, v): uv_vectors' corners blended by v, then
 * by u (POV-Ray's Compute_Texture_UV of (v, u)). */
static void texture_uv(const double st[4][2], double u, double v, double out[2])
{
	double ax = st[0][0] + v * (st[1][0] - st[0][0]);
	double ay = st[0][1] + v * (st[1][1] - st[0][1]);
	double bx = st[3][0] + v * (st[2][0] - st[3][0]);
	double by = st[3][1] + v * (st[2][1] - st[3][1]);
	out[0] = ax + u * (bx - ax);
	out[1] = ay + u * (by - ay);
}

/* The ray against one triangle: fills h and returns 1 on a hit. */
static int tri_hit(const struct nb_bicubic *b, const struct nb_bicubic_tri *t, nb_vec3 o,
		   nb_vec3 d, struct nb_bicubic_hit *h)
{
	if (!t->ok)
		return 0;
	double dn = nb_v3_dot(d, t->ib[2]);
	if (fabs(dn) < BEZ_EPSILON)
		return 0;
	double depth = nb_v3_dot(nb_v3_sub(t->p0, o), t->ib[2]) / dn;
	if (depth < BEZ_TOLERANCE)
		return 0;
	nb_vec3 q = nb_v3_sub(nb_v3_add(o, nb_v3_scale(d, depth)), t->p0);
	double wa = nb_v3_dot(q, t->ib[0]), wb = nb_v3_dot(q, t->ib[1]);
	if (wa < 0.0 || wb < 0.0 || wa + wb > 1.0)
		return 0;
	double wr = 1.0 - wa - wb;
	nb_vec3 n = nb_v3_add(nb_v3_add(nb_v3_add(nb_v3(0, 0, 0), nb_v3_scale(t->n[0], wr)),
					nb_v3_scale(t->n[1], wa)),
			      nb_v3_scale(t->n[2], wb));
	double l2 = nb_v3_dot(n, n);
	h->n = l2 > BEZ_EPSILON ? nb_v3_scale(n, 1.0 / sqrt(l2)) : nb_v3(1, 0, 0);
	h->t = depth;
	double u = wr * t->u[0] + wa * t->u[1] + wb * t->u[2];
	double v = wr * t->v[0] + wa * t->v[1] + wb * t->v[2];
	texture_uv(b->st, u, v, h->uv);
	return 1;
}

static int leaf_hits(const struct nb_bicubic *b, const struct nb_bicubic_tri t[2], nb_vec3 o,
		     nb_vec3 d, int (*hit)(void *, const struct nb_bicubic_hit *), void *user)
{
	struct nb_bicubic_hit h;
	int rc;
	for (int k = 0; k < 2; k++)
		if (tri_hit(b, &t[k], o, d, &h) && (rc = hit(user, &h)))
			return rc;
	return 0;
}

/* ---- the tree ---- */

struct builder {
	const struct nb_bicubic *b;
	struct nb_bicubic_node *nodes;
	struct nb_bicubic_tri *tris;
	int n_nodes, n_tris, cap_tris;
	int full; /* MAX_NODES reached, or out of memory (nomem) */
	int nomem;
};

static int build(struct builder *w, int at, const net n, struct range r, int depth)
{
	struct nb_bicubic_node *node = &w->nodes[at];
	bounding_sphere(n, &node->center, &node->r2);
	net kid[4];
	struct range kr[4];
	int k = children(w->b, n, r, depth, kid, kr);
	if (k == 0) {
		if (w->n_tris + 2 > w->cap_tris) {
			int cap = w->cap_tris ? 2 * w->cap_tris : 64;
			void *g = realloc(w->tris, (size_t)cap * sizeof *w->tris);
			if (!g)
				return w->nomem = w->full = 1;
			w->tris = g;
			w->cap_tris = cap;
		}
		node->first = w->n_tris;
		node->n_children = 0;
		make_tris(w->b, n, r, &w->tris[w->n_tris]);
		w->n_tris += 2;
		return 0;
	}
	if (w->n_nodes + k > MAX_NODES)
		return w->full = 1;
	node->first = w->n_nodes;
	node->n_children = k;
	int first = w->n_nodes;
	w->n_nodes += k;
	for (int i = 0; i < k; i++)
		if (build(w, first + i, kid[i], kr[i], depth + 1))
			return 1;
	return 0;
}

int nb_bicubic_setup(struct nb_bicubic *b, struct nb_arena *arena)
{
	b->nodes = NULL;
	b->tris = NULL;
	b->n_nodes = b->n_tris = 0;
	b->tried = 1;
	struct builder w = {b, malloc(MAX_NODES * sizeof *w.nodes), NULL, 1, 0, 0, 0, 0};
	if (!w.nodes)
		return -1;
	build(&w, 0, (const nb_vec3 (*)[4])b->cp, (struct range){0.0, 1.0, 0.0, 1.0}, 0);
	int rc = w.nomem ? -1 : 0;
	if (!w.full) {
		b->nodes = nb_arena_dup(arena, w.nodes, (size_t)w.n_nodes * sizeof *w.nodes);
		b->tris = nb_arena_dup(arena, w.tris, (size_t)w.n_tris * sizeof *w.tris);
		if (!b->nodes || !b->tris) {
			b->nodes = NULL;
			b->tris = NULL;
			rc = -1;
		} else {
			b->n_nodes = w.n_nodes;
			b->n_tris = w.n_tris;
		}
	}
	free(w.nodes);
	free(w.tris);
	return rc;
}

struct nb_bicubic *nb_bicubic_moved(const struct nb_bicubic *src, const struct nb_transform *t,
				    struct nb_arena *arena)
{
	struct nb_bicubic *b = nb_arena_dup(arena, src, sizeof *b);
	if (!b)
		return NULL;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			b->cp[i][j] = nb_transform_point(t, b->cp[i][j]);
	b->nodes = NULL;
	b->tris = NULL;
	b->n_nodes = b->n_tris = 0;
	b->tried = 0;
	return b;
}

/* ---- tracing ---- */

struct tracer {
	const struct nb_bicubic *b;
	nb_vec3 o, d;
	int (*hit)(void *, const struct nb_bicubic_hit *);
	void *user;
};

static int walk(const struct tracer *w, int at)
{
	const struct nb_bicubic_node *node = &w->b->nodes[at];
	if (!sphere_admits(node->center, node->r2, w->o, w->d))
		return 0;
	if (node->n_children == 0)
		return leaf_hits(w->b, &w->b->tris[node->first], w->o, w->d, w->hit, w->user);
	int rc;
	for (int i = 0; i < node->n_children; i++)
		if ((rc = walk(w, node->first + i)))
			return rc;
	return 0;
}

/* POV-Ray's type 0: the same pieces, made for this ray only where its sphere admits it. */
static int subdivide(const struct tracer *w, const net n, struct range r, int depth)
{
	nb_vec3 c;
	double r2;
	bounding_sphere(n, &c, &r2);
	if (!sphere_admits(c, r2, w->o, w->d))
		return 0;
	net kid[4];
	struct range kr[4];
	int k = depth >= MAX_DEPTH ? 0 : children(w->b, n, r, depth, kid, kr);
	if (k == 0) {
		struct nb_bicubic_tri t[2];
		make_tris(w->b, n, r, t);
		return leaf_hits(w->b, t, w->o, w->d, w->hit, w->user);
	}
	int rc;
	for (int i = 0; i < k; i++)
		if ((rc = subdivide(w, kid[i], kr[i], depth + 1)))
			return rc;
	return 0;
}

int nb_bicubic_trace(const struct nb_bicubic *b, nb_vec3 o, nb_vec3 d,
		     int (*hit)(void *user, const struct nb_bicubic_hit *h), void *user)
{
	struct tracer w = {b, o, d, hit, user};
	if (b->nodes)
		return walk(&w, 0);
	return subdivide(&w, (const nb_vec3 (*)[4])b->cp, (struct range){0.0, 1.0, 0.0, 1.0}, 0);
}

/* ---- the shape ---- */

struct push_ctx {
	const struct nb_object *o;
	const struct nb_ray *r;
	double tmax;
	struct nb_isect_stack *st;
	int n;
};

static int push_hit(void *user, const struct nb_bicubic_hit *h)
{
	struct push_ctx *c = user;
	int rc = nb_shape_push(c->st, c->o, c->r, h->t, c->tmax, 0);
	if (rc < 0)
		return -1;
	if (rc > 0) {
		struct nb_isect *s = &c->st->v[c->st->n - 1];
		s->n = h->n;
		s->uv[0] = h->uv[0];
		s->uv[1] = h->uv[1];
		c->n++;
	}
	return 0;
}

int nb_bicubic_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			 struct nb_isect_stack *st)
{
	/* POV-Ray's Invert does nothing to a patch: inversion changes no hit. */
	struct push_ctx c = {o, r, tmax, st, 0};
	if (nb_bicubic_trace(o->u.bicubic.data, r->o, r->d, push_hit, &c) < 0)
		return -1;
	return c.n;
}

nb_vec3 nb_bicubic_normal(const struct nb_object *o, const struct nb_isect *h)
{
	(void)o;
	return h->n;
}

struct nb_bbox nb_bicubic_bbox(const struct nb_object *o)
{
	const struct nb_bicubic *b = o->u.bicubic.data;
	struct nb_bbox box = {b->cp[0][0], b->cp[0][0]};
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			nb_vec3 p = b->cp[i][j];
			box.lo = nb_v3(fmin(box.lo.x, p.x), fmin(box.lo.y, p.y), fmin(box.lo.z, p.z));
			box.hi = nb_v3(fmax(box.hi.x, p.x), fmax(box.hi.y, p.y), fmax(box.hi.z, p.z));
		}
	return nb_bbox_pad(box);
}

struct nb_bbox nb_bicubic_prepare(struct nb_object *o)
{
	struct nb_bicubic *b = o->u.bicubic.data;
	/* Out of memory leaves no tree: rays then subdivide on the fly. */
	if (!b->tried && o->scene)
		nb_bicubic_setup(b, &o->scene->arena);
	return nb_bicubic_bbox(o);
}

int nb_bicubic_move(struct nb_object *o, const struct nb_transform *t)
{
	struct nb_bicubic *b = nb_bicubic_moved(o->u.bicubic.data, t, &o->scene->arena);
	if (!b)
		return NB_ERR_NOMEM;
	o->u.bicubic.data = b;
	return NB_OK;
}
