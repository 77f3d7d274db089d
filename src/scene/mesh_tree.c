/* mesh_tree.c: the bounding tree inside one mesh, built once when the mesh is made.
 *
 * Build: a binned surface-area-heuristic split (16 bins on the widest centroid axis) of
 * the faces' boxes, leaves of at most 4 faces when the heuristic says so, halving past
 * depth 60 or when all centroids coincide. Boxes are stored in single precision rounded
 * outwards (32 bytes a node), and faces are referred to through one permutation array,
 * so the tree costs about 20 bytes a face. Walk: nearest child first with an explicit
 * stack; a box beyond tmax (or beyond the nearest hit, for meshes that want only that)
 * is skipped.
 */
#include <stdlib.h>
#include <string.h>

#include "core/arena.h"
#include "scene/mesh_int.h"

#define BINS 16
#define MAX_LEAF 4
#define SAH_DEPTH 60
#define STACK 128

struct item {
	float lo[3], hi[3];
	float c[3];
};

struct build {
	struct item *it;
	int *perm;
	struct nb_mesh_node *nodes;
	int n_nodes;
};

static float down(double x)
{
	float f = (float)x;
	return (double)f > x ? nextafterf(f, -INFINITY) : f;
}

static float up(double x)
{
	float f = (float)x;
	return (double)f < x ? nextafterf(f, INFINITY) : f;
}

static double area3(const float *lo, const float *hi)
{
	double dx = (double)hi[0] - lo[0], dy = (double)hi[1] - lo[1], dz = (double)hi[2] - lo[2];
	if (dx < 0 || dy < 0 || dz < 0)
		return 0.0;
	return dx * dy + dy * dz + dz * dx;
}

static void grow(float *lo, float *hi, const float *blo, const float *bhi)
{
	for (int k = 0; k < 3; k++) {
		lo[k] = fminf(lo[k], blo[k]);
		hi[k] = fmaxf(hi[k], bhi[k]);
	}
}

struct bin {
	float lo[3], hi[3];
	int n;
};

static void bin_clear(struct bin *b)
{
	for (int k = 0; k < 3; k++) {
		b->lo[k] = INFINITY;
		b->hi[k] = -INFINITY;
	}
	b->n = 0;
}

static int bin_of(float c, float lo, float width)
{
	int k = (int)(BINS * ((c - lo) / width));
	return k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
}

/* Returns the size of the left part after partitioning perm[first..first+n), or 0 for a
 * leaf. */
static int split(struct build *b, int first, int n, const float *nlo, const float *nhi)
{
	float clo[3] = {INFINITY, INFINITY, INFINITY}, chi[3] = {-INFINITY, -INFINITY, -INFINITY};
	int *p = b->perm + first;
	for (int i = 0; i < n; i++)
		grow(clo, chi, b->it[p[i]].c, b->it[p[i]].c);
	float ext[3] = {chi[0] - clo[0], chi[1] - clo[1], chi[2] - clo[2]};
	int axis = ext[0] >= ext[1] && ext[0] >= ext[2] ? 0 : ext[1] >= ext[2] ? 1 : 2;
	if (!(ext[axis] > 0))
		return 0;
	struct bin bins[BINS];
	for (int k = 0; k < BINS; k++)
		bin_clear(&bins[k]);
	for (int i = 0; i < n; i++) {
		const struct item *it = &b->it[p[i]];
		struct bin *bb = &bins[bin_of(it->c[axis], clo[axis], ext[axis])];
		grow(bb->lo, bb->hi, it->lo, it->hi);
		bb->n++;
	}
	double right_area[BINS];
	int right_n[BINS];
	struct bin acc;
	bin_clear(&acc);
	for (int k = BINS - 1; k > 0; k--) {
		grow(acc.lo, acc.hi, bins[k].lo, bins[k].hi);
		acc.n += bins[k].n;
		right_area[k] = area3(acc.lo, acc.hi);
		right_n[k] = acc.n;
	}
	bin_clear(&acc);
	double best = INFINITY;
	int best_k = -1;
	for (int k = 0; k < BINS - 1; k++) {
		grow(acc.lo, acc.hi, bins[k].lo, bins[k].hi);
		acc.n += bins[k].n;
		if (acc.n == 0 || right_n[k + 1] == 0)
			continue;
		double cost = area3(acc.lo, acc.hi) * acc.n + right_area[k + 1] * right_n[k + 1];
		if (cost < best) {
			best = cost;
			best_k = k;
		}
	}
	double a = area3(nlo, nhi);
	if (best_k < 0 || (n <= MAX_LEAF && a > 0 && 0.3 + best / a >= n))
		return 0;
	int left = 0;
	for (int i = 0; i < n; i++)
		if (bin_of(b->it[p[i]].c[axis], clo[axis], ext[axis]) <= best_k) {
			int t = p[left];
			p[left++] = p[i];
			p[i] = t;
		}
	return left;
}

static void build_node(struct build *b, int first, int n, int depth)
{
	int id = b->n_nodes++;
	struct nb_mesh_node *nd = &b->nodes[id];
	for (int k = 0; k < 3; k++) {
		nd->lo[k] = INFINITY;
		nd->hi[k] = -INFINITY;
	}
	for (int i = first; i < first + n; i++)
		grow(nd->lo, nd->hi, b->it[b->perm[i]].lo, b->it[b->perm[i]].hi);
	int left = 0;
	if (n > 1) {
		if (depth < SAH_DEPTH)
			left = split(b, first, n, nd->lo, nd->hi);
		if (left == 0 && n > MAX_LEAF)
			left = n / 2;
	}
	if (left == 0) {
		nd->index = first;
		nd->count = n;
		return;
	}
	nd->count = 0;
	build_node(b, first, left, depth + 1);
	int right = b->n_nodes;
	build_node(b, first + left, n - left, depth + 1);
	b->nodes[id].index = right;
}

int nb_mesh_tree_build(struct nb_mesh *m, struct nb_arena *arena)
{
	int n = m->n_tris;
	struct build b = {malloc((size_t)n * sizeof *b.it), NULL,
			  malloc((size_t)2 * n * sizeof *b.nodes), 0};
	m->perm = nb_arena_alloc(arena, (size_t)n * sizeof *m->perm);
	if (!b.it || !b.nodes || !m->perm) {
		free(b.it);
		free(b.nodes);
		return -1;
	}
	b.perm = m->perm;
	for (int i = 0; i < n; i++) {
		struct item *it = &b.it[i];
		for (int k = 0; k < 3; k++) {
			float a = m->vert[m->tri[i].v[0]][k], c = m->vert[m->tri[i].v[1]][k],
			      d = m->vert[m->tri[i].v[2]][k];
			it->lo[k] = fminf(a, fminf(c, d));
			it->hi[k] = fmaxf(a, fmaxf(c, d));
			it->c[k] = 0.5f * (it->lo[k] + it->hi[k]);
		}
		m->perm[i] = i;
	}
	build_node(&b, 0, n, 0);
	/* Pad each box by a relative hair: the depth and the point are computed in double. */
	for (int i = 0; i < b.n_nodes; i++)
		for (int k = 0; k < 3; k++) {
			double lo = b.nodes[i].lo[k], hi = b.nodes[i].hi[k];
			double e = 1e-7 * (1.0 + fmax(fabs(lo), fabs(hi)));
			b.nodes[i].lo[k] = down(lo - e);
			b.nodes[i].hi[k] = up(hi + e);
		}
	m->nodes = nb_arena_dup(arena, b.nodes, (size_t)b.n_nodes * sizeof *b.nodes);
	m->n_nodes = b.n_nodes;
	free(b.it);
	free(b.nodes);
	return m->nodes ? 0 : -1;
}

struct nb_bbox nb_mesh_tree_bounds(const struct nb_mesh *m)
{
	struct nb_bbox b = nb_bbox_empty();
	for (int i = 0; i < m->n_tris; i++)
		for (int j = 0; j < 3; j++) {
			const float *v = m->vert[m->tri[i].v[j]];
			nb_vec3 p = nb_v3(v[0], v[1], v[2]);
			b = nb_bbox_union(b, (struct nb_bbox){p, p});
		}
	if (nb_bbox_is_empty(b))
		return b;
	double e = 1e-7 * (1.0 + fmax(fmax(fabs(b.lo.x), fabs(b.hi.x)),
				      fmax(fmax(fabs(b.lo.y), fabs(b.hi.y)),
					   fmax(fabs(b.lo.z), fabs(b.hi.z)))));
	b.lo = nb_v3(b.lo.x - e, b.lo.y - e, b.lo.z - e);
	b.hi = nb_v3(b.hi.x + e, b.hi.y + e, b.hi.z + e);
	return b;
}

static double safe_inv(double d)
{
	double inv = 1.0 / d;
	return isinf(inv) ? copysign(1e300, inv) : inv;
}

/* Entry depth into the node's box within [0, tmax], or INFINITY. */
static double enter(const struct nb_mesh_node *nd, const double *o, const double *inv,
		    const int *neg, double tmax)
{
	double t0 = 0.0, t1 = tmax;
	for (int k = 0; k < 3; k++) {
		double a = ((double)(neg[k] ? nd->hi[k] : nd->lo[k]) - o[k]) * inv[k];
		double b = ((double)(neg[k] ? nd->lo[k] : nd->hi[k]) - o[k]) * inv[k];
		if (a > t0)
			t0 = a;
		if (b < t1)
			t1 = b;
	}
	return t0 <= t1 ? t0 : INFINITY;
}

int nb_mesh_tree_walk(const struct nb_mesh *m, nb_vec3 ro, nb_vec3 rd, double tmax, int nearest,
		      int (*hit)(void *user, int face, double depth), void *user)
{
	if (m->n_nodes == 0)
		return 0;
	const double o[3] = {ro.x, ro.y, ro.z};
	const double inv[3] = {safe_inv(rd.x), safe_inv(rd.y), safe_inv(rd.z)};
	const int neg[3] = {inv[0] < 0, inv[1] < 0, inv[2] < 0};
	double limit = fmin(tmax, NB_MAX_DISTANCE);
	int stack[STACK], sp = 0;
	double near[STACK];
	if (enter(&m->nodes[0], o, inv, neg, limit) == INFINITY)
		return 0;
	int id = 0;
	for (;;) {
		const struct nb_mesh_node *nd = &m->nodes[id];
		if (nd->count > 0) {
			for (int i = nd->index; i < nd->index + nd->count; i++) {
				int f = m->perm[i];
				double t;
				if (!nb_mesh_tri_hit(m, f, ro, rd, &t) || t > limit)
					continue;
				int rc = hit(user, f, t);
				if (rc)
					return rc;
				if (nearest && t < limit)
					limit = t;
			}
		} else {
			int a = id + 1, b = nd->index;
			double ta = enter(&m->nodes[a], o, inv, neg, limit);
			double tb = enter(&m->nodes[b], o, inv, neg, limit);
			if (ta > tb) {
				int s = a;
				a = b;
				b = s;
				double u = ta;
				ta = tb;
				tb = u;
			}
			if (ta != INFINITY) {
				if (tb != INFINITY && sp < STACK) {
					stack[sp] = b;
					near[sp++] = tb;
				}
				id = a;
				continue;
			}
		}
		do {
			if (sp == 0)
				return 0;
			sp--;
		} while (near[sp] > limit);
		id = stack[sp];
	}
}
