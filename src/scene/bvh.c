/* bvh.c: the bounding volume hierarchy over a scene's top-level objects.
 *
 * Build: top-level unions that are not inverted, clipped or bounded are split into their children first, as
 * POV-Ray splits unions for bounding (a union's hits are exactly its children's hits);
 * a child inherits the union's no_shadow. Objects with infinite bounds go to a list that
 * every ray tests. The rest get a binned surface-area-heuristic tree (12 bins on the
 * widest centroid axis, small leaves); past depth 48 splits fall back to halving by
 * position, which bounds the depth. Everything depends only on the scene order, never on
 * addresses or threads.
 *
 * First hit: POV-Ray keeps, per object, the closest hit at depth >= MIN_ISECT_DEPTH (1e-4),
 * and for shadow rays the closest beyond SMALL_TOLERANCE (1e-3) among objects that cast
 * shadows. Both floors are applied here; smaller depths still count inside CSG. Children
 * are visited nearest box first and boxes beyond the best hit so far are skipped.
 */
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "scene/shape_int.h"

#define BINS 12
#define MAX_LEAF 4
#define SAH_DEPTH_LIMIT 48
/* Deferred nodes of a traversal: at most one per level, and the tree is at most 48 levels
 * of SAH splits plus 31 of halving (n < 2^31 objects) deep, so 128 never fills. */
#define STACK_SIZE 128
#define TRAVERSAL_COST 0.25 /* one box test against one object test */

struct entry {
	const struct nb_object *obj;
	struct nb_bbox box;         /* the union of the two boxes below: what the tree is built from */
	/* The object's bbox and shadow_bbox interleaved as [lo x y z, hi x y z][camera, shadow],
	 * the layout of a node's pair of boxes, so a ray picks its box and each axis's near
	 * face by index. */
	double bounds[12];
	/* Per lane of bounds: that box is, bit for bit, the box of a leaf holding only this entry, so the
	 * slab test that let the leaf be visited was this entry's own (see traverse). */
	unsigned char is_leaf_box[2];
	nb_vec3 centroid;
	int skip; /* NB_HIT_* bits of the rays that pass it by: no_shadow (NB_HIT_SHADOW),
	             no_image, no_reflection, each inherited from enclosing unions */
	/* NB_FLIP_CHILD when the object is a member of a union kept whole (split_union off),
	 * which POV-Ray asks as a CSG child, else 0 */
	int child;
};

/* The tree as built. Interior nodes (count == 0) have their first child right after them
 * and the second at `index`; leaves hold entries [index, index + count). */
struct build_node {
	struct nb_bbox box;
	int index, count;
};

/* The tree as traversed: the same nodes and numbering, but each interior node holds both
 * children's boxes as [lo x y z, hi x y z][first, second child], so one 2-lane slab test
 * (or two scalar ones, with the same arithmetic) serves both and a face is chosen by index. */
struct node {
	double box[12];
	int index, count;
};

struct nb_bvh {
	struct node *nodes;
	int n_nodes;
	double root[12]; /* the root's box in lane 0 of a node's layout */
	struct entry *finite, *infinite;
	int n_finite, n_infinite;
};

/* ---- build ---- */

struct builder {
	struct entry *e;
	int n, cap;
	int failed;
};

/* Stores b as lo x y z, hi x y z at dst[child], dst[child + stride], ...: with stride 2,
 * in lane `child` of a node's pair of boxes. */
static void put_box(double *dst, int child, int stride, struct nb_bbox b)
{
	const double v[6] = { b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z };
	for (int k = 0; k < 6; k++)
		dst[stride * k + child] = v[k];
}

static void add_entry(struct builder *b, const struct nb_object *o, int skip, int child)
{
	if (b->n == b->cap) {
		int cap = b->cap ? 2 * b->cap : 64;
		struct entry *e = realloc(b->e, (size_t)cap * sizeof *e);
		if (!e) {
			b->failed = 1;
			return;
		}
		b->e = e;
		b->cap = cap;
	}
	struct entry *e = &b->e[b->n++];
	e->obj = o;
	const struct nb_bbox *boxes[2] = { &o->bbox, &o->shadow_bbox };
	for (int k = 0; k < 2; k++)
		put_box(e->bounds, k, 2, *boxes[k]);
	e->box = nb_bbox_union(o->bbox, o->shadow_bbox);
	e->centroid = nb_v3_scale(nb_v3_add(e->box.lo, e->box.hi), 0.5);
	e->skip = skip;
	e->child = child;
	e->is_leaf_box[0] = e->is_leaf_box[1] = 0;
}

static void flatten(struct builder *b, const struct nb_object *o, int skip, int child)
{
	skip |= (o->no_shadow ? NB_HIT_SHADOW : 0) | (o->no_image ? NB_HIT_IMAGE : 0) |
		(o->no_reflection ? NB_HIT_REFLECTION : 0);
	/* Clipping and bounding act on the union as a whole. */
	if (o->kind == NB_SHAPE_UNION && !o->inverse && o->n_clip == 0 && o->n_bound == 0 &&
	    !o->bound_bbox_only) {
		for (int i = 0; i < o->u.csg.n; i++)
			flatten(b, o->u.csg.children[i], skip, NB_FLIP_CHILD);
		return;
	}
	/* An empty box has no surface to hit. */
	if (nb_bbox_is_empty(o->bbox) && nb_bbox_is_empty(o->shadow_bbox))
		return;
	add_entry(b, o, skip, child);
}

static double area(struct nb_bbox b)
{
	if (nb_bbox_is_empty(b))
		return 0.0;
	nb_vec3 d = nb_v3_sub(b.hi, b.lo);
	return 2.0 * (d.x * d.y + d.y * d.z + d.z * d.x);
}

struct bin {
	struct nb_bbox box;
	int n;
};

/* Chooses a split of e[0..n) by SAH; returns the number of entries on the left after
 * partitioning, or 0 to make a leaf. */
static int sah_split(struct entry *e, int n, struct nb_bbox node_box)
{
	struct nb_bbox cb = nb_bbox_empty();
	for (int i = 0; i < n; i++)
		cb = nb_bbox_union(cb, (struct nb_bbox){e[i].centroid, e[i].centroid});
	nb_vec3 ext = nb_v3_sub(cb.hi, cb.lo);
	int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
	double lo = nb_v3_get(cb.lo, axis), width = nb_v3_get(ext, axis);
	if (!(width > 0))
		return 0;

	struct bin bins[BINS];
	for (int k = 0; k < BINS; k++) {
		bins[k].box = nb_bbox_empty();
		bins[k].n = 0;
	}
	for (int i = 0; i < n; i++) {
		int k = (int)(BINS * ((nb_v3_get(e[i].centroid, axis) - lo) / width));
		k = k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
		bins[k].n++;
		bins[k].box = nb_bbox_union(bins[k].box, e[i].box);
	}
	/* Right-hand sweeps, then the left-hand pass picks the cheapest plane. */
	double right_area[BINS];
	int right_n[BINS];
	struct nb_bbox acc = nb_bbox_empty();
	int cnt = 0;
	for (int k = BINS - 1; k > 0; k--) {
		acc = nb_bbox_union(acc, bins[k].box);
		cnt += bins[k].n;
		right_area[k] = area(acc);
		right_n[k] = cnt;
	}
	double best = INFINITY, a = area(node_box);
	int best_k = -1;
	acc = nb_bbox_empty();
	cnt = 0;
	for (int k = 0; k < BINS - 1; k++) {
		acc = nb_bbox_union(acc, bins[k].box);
		cnt += bins[k].n;
		if (cnt == 0 || right_n[k + 1] == 0)
			continue;
		double cost = area(acc) * cnt + right_area[k + 1] * right_n[k + 1];
		if (cost < best) {
			best = cost;
			best_k = k;
		}
	}
	if (best_k < 0)
		return 0;
	if (n <= MAX_LEAF && a > 0 && TRAVERSAL_COST + best / a >= n)
		return 0;

	int left = 0;
	for (int i = 0; i < n; i++) {
		int k = (int)(BINS * ((nb_v3_get(e[i].centroid, axis) - lo) / width));
		k = k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
		if (k <= best_k) {
			struct entry t = e[left];
			e[left++] = e[i];
			e[i] = t;
		}
	}
	return left;
}

struct tree {
	struct build_node *nodes;
	int n_nodes;
};

static int build_node(struct tree *bvh, struct entry *base, int first, int n, int depth)
{
	int id = bvh->n_nodes++;
	struct build_node *nd = &bvh->nodes[id];
	nd->box = nb_bbox_empty();
	for (int i = first; i < first + n; i++)
		nd->box = nb_bbox_union(nd->box, base[i].box);
	int left = 0;
	if (n > 1) {
		if (depth < SAH_DEPTH_LIMIT)
			left = sah_split(base + first, n, nd->box);
		if (left == 0 && n > MAX_LEAF)
			left = n / 2; /* overlapping or too deep: halve in scene order */
	}
	if (left == 0) {
		nd->index = first;
		nd->count = n;
		return id;
	}
	nd->count = 0;
	build_node(bvh, base, first, left, depth + 1);
	int right = build_node(bvh, base, first + left, n - left, depth + 1);
	bvh->nodes[id].index = right;
	return id;
}

/* Copies the built tree into bvh->nodes, keeping its numbering. */
static void pack(struct nb_bvh *bvh, const struct tree *t)
{
	for (int i = 0; i < t->n_nodes; i++) {
		const struct build_node *b = &t->nodes[i];
		struct node *nd = &bvh->nodes[i];
		nd->index = b->index;
		nd->count = b->count;
		if (b->count == 0) {
			put_box(nd->box, 0, 2, t->nodes[i + 1].box);
			put_box(nd->box, 1, 2, t->nodes[b->index].box);
		}
	}
	bvh->n_nodes = t->n_nodes;
	for (int i = 0; i < t->n_nodes; i++) {
		const struct build_node *b = &t->nodes[i];
		if (b->count != 1)
			continue;
		double box[12];
		put_box(box, 0, 2, b->box);
		struct entry *e = &bvh->finite[b->index];
		for (int k = 0; k < 2; k++) {
			e->is_leaf_box[k] = 1;
			for (int f = 0; f < 6; f++)
				e->is_leaf_box[k] &= memcmp(&box[2 * f], &e->bounds[2 * f + k], sizeof box[0]) == 0;
		}
	}
	put_box(bvh->root, 0, 2, t->nodes[0].box);
}

struct nb_bvh *nb_bvh_build(struct nb_object *const *objects, int n)
{
	struct nb_bvh *bvh = calloc(1, sizeof *bvh);
	if (!bvh)
		return NULL;
	struct builder b = {0};
	for (int i = 0; i < n && !b.failed; i++)
		flatten(&b, objects[i], 0, 0);
	if (b.failed) {
		free(b.e);
		free(bvh);
		return NULL;
	}
	/* Infinite entries move to the back, keeping scene order in both parts. */
	struct entry *sorted = malloc((size_t)(b.n ? b.n : 1) * sizeof *sorted);
	struct tree t = { malloc((size_t)(b.n ? 2 * b.n : 1) * sizeof *t.nodes), 0 };
	bvh->nodes = malloc((size_t)(b.n ? 2 * b.n : 1) * sizeof *bvh->nodes);
	if (!sorted || !t.nodes || !bvh->nodes) {
		free(sorted);
		free(t.nodes);
		free(b.e);
		nb_bvh_free(bvh);
		return NULL;
	}
	int k = 0;
	for (int i = 0; i < b.n; i++)
		if (!nb_bbox_is_infinite(b.e[i].box))
			sorted[k++] = b.e[i];
	bvh->n_finite = k;
	for (int i = 0; i < b.n; i++)
		if (nb_bbox_is_infinite(b.e[i].box))
			sorted[k++] = b.e[i];
	free(b.e);
	bvh->finite = sorted;
	bvh->infinite = sorted + bvh->n_finite;
	bvh->n_infinite = b.n - bvh->n_finite;
	if (bvh->n_finite > 0) {
		build_node(&t, bvh->finite, 0, bvh->n_finite, 0);
		pack(bvh, &t);
	}
	free(t.nodes);
	return bvh;
}

void nb_bvh_free(struct nb_bvh *bvh)
{
	if (!bvh)
		return;
	free(bvh->nodes);
	free(bvh->finite);
	free(bvh);
}

/* ---- traversal ---- */

struct query {
	const struct nb_ray *ray;
	double o[3], inv_d[3]; /* inv_d: 1/d, with zero components replaced by +-1e300 */
	/* Per axis k, where the face the ray enters (near) and leaves (far) by sits in a
	 * node's pair of boxes: 2 * ((0 or 3) + k). */
	ptrdiff_t near[3], far[3];
	double best, min_depth;
	int shadow, found;     /* shadow is 0 or 1: it indexes an entry's bounds */
	int skip;              /* the ray's NB_HIT_* bits: entries sharing one are passed by */
	struct nb_isect *hit;
	struct nb_isect_stack *st;
#ifdef __SSE2__
	__m128d o2[3], inv_d2[3]; /* o and inv_d in both lanes */
#endif
};

/* A finite stand-in for 1/0: with it a box face exactly through the origin of an
 * axis-parallel ray gives t = 0 instead of NaN. Boxes here are padded, so such a face is
 * never the exact boundary of a shape. */
static double safe_inverse(double d)
{
	double inv = 1.0 / d;
	return isinf(inv) ? copysign(1e300, inv) : inv;
}

static double max2(double a, double b) { return a > b ? a : b; }
static double min2(double a, double b) { return a < b ? a : b; }

/* Entry distance of the ray into the box b (a lane of a node's layout) within [0, q->best], or
 * INFINITY when it misses: the slab test with each axis's near face chosen by the
 * direction's sign. */
static double enter(const struct query *q, const double *b)
{
	double nx = (b[q->near[0]] - q->o[0]) * q->inv_d[0];
	double fx = (b[q->far[0]] - q->o[0]) * q->inv_d[0];
	double ny = (b[q->near[1]] - q->o[1]) * q->inv_d[1];
	double fy = (b[q->far[1]] - q->o[1]) * q->inv_d[1];
	double nz = (b[q->near[2]] - q->o[2]) * q->inv_d[2];
	double fz = (b[q->far[2]] - q->o[2]) * q->inv_d[2];
	double tmin = max2(max2(nx, ny), max2(nz, 0.0));
	double tmax = min2(min2(fx, fy), min2(fz, q->best));
	return tmin <= tmax ? tmin : INFINITY;
}

/* enter() for both children of the interior node nd, into t[0] and t[1]. The SSE2 lanes
 * do exactly the scalar operations in the same order (maxpd and minpd return their second
 * operand on ties and NaN, as max2 and min2 do), so the results are the same bits. */
static void enter_children(const struct query *q, const struct node *nd, double t[2])
{
	const double *b = nd->box;
#ifdef __SSE2__
	__m128d nx = _mm_mul_pd(_mm_sub_pd(_mm_loadu_pd(b + q->near[0]), q->o2[0]), q->inv_d2[0]);
	__m128d fx = _mm_mul_pd(_mm_sub_pd(_mm_loadu_pd(b + q->far[0]), q->o2[0]), q->inv_d2[0]);
	__m128d ny = _mm_mul_pd(_mm_sub_pd(_mm_loadu_pd(b + q->near[1]), q->o2[1]), q->inv_d2[1]);
	__m128d fy = _mm_mul_pd(_mm_sub_pd(_mm_loadu_pd(b + q->far[1]), q->o2[1]), q->inv_d2[1]);
	__m128d nz = _mm_mul_pd(_mm_sub_pd(_mm_loadu_pd(b + q->near[2]), q->o2[2]), q->inv_d2[2]);
	__m128d fz = _mm_mul_pd(_mm_sub_pd(_mm_loadu_pd(b + q->far[2]), q->o2[2]), q->inv_d2[2]);
	__m128d tmin = _mm_max_pd(_mm_max_pd(nx, ny), _mm_max_pd(nz, _mm_setzero_pd()));
	__m128d tmax = _mm_min_pd(_mm_min_pd(fx, fy), _mm_min_pd(fz, _mm_set1_pd(q->best)));
	__m128d in = _mm_cmple_pd(tmin, tmax);
	_mm_storeu_pd(t, _mm_or_pd(_mm_and_pd(in, tmin), _mm_andnot_pd(in, _mm_set1_pd(INFINITY))));
#else
	t[0] = enter(q, b);
	t[1] = enter(q, b + 1);
#endif
}

/* `boxed`: the entry's box test is already known to pass. */
static int test_entry(struct query *q, const struct entry *e, int boxed)
{
	if (e->skip & q->skip)
		return 0;
	/* Leaves hold several objects; their own boxes spare the costlier tests. Shadow rays
	 * ignore bounded_by, as POV-Ray's do. */
	if (!boxed && enter(q, e->bounds + q->shadow) == INFINITY)
		return 0;
	struct nb_isect_stack *st = q->st;
	int base = st->n;
	if (nb_object_intersect_flip(e->obj, q->ray, q->best,
				     (q->shadow ? NB_FLIP_SHADOW : 0) | e->child, st) < 0) {
		st->n = base;
		return -1;
	}
	/* POV-Ray's Find_Intersection pops the object's hits off its stack, the last pushed
	 * first, and keeps a later one only when strictly nearer: of hits at the same depth
	 * the last pushed wins. */
	for (int i = st->n - 1; i >= base; i--) {
		double t = st->v[i].t;
		int deep = q->shadow ? t > q->min_depth : t >= q->min_depth;
		if (deep && t < q->best) {
			q->best = t;
			*q->hit = st->v[i];
			q->found = 1;
		}
	}
	st->n = base;
	return 0;
}

/* Visits the nodes nearest box first. A node whose box was just found to pass goes on
 * without the stack: popping it would test near > best, which cannot hold yet (its entry
 * was at most best when computed). Only deferred boxes are tested again on popping. */
static int traverse(const struct nb_bvh *bvh, struct query *q)
{
	int stack[STACK_SIZE], sp = 0;
	double near[STACK_SIZE];
	if (enter(q, bvh->root) == INFINITY)
		return 0;
	int id = 0;
	for (;;) {
		const struct node *nd = &bvh->nodes[id];
		if (nd->count == 1) {
			/* The leaf's box passed with the best hit at that time, and near <= best
			 * now; enter() on the same box would pass again, as its far side is no
			 * nearer than near. */
			const struct entry *e = &bvh->finite[nd->index];
			if (test_entry(q, e, e->is_leaf_box[q->shadow]) < 0)
				return -1;
		} else if (nd->count > 0) {
			for (int i = nd->index; i < nd->index + nd->count; i++)
				if (test_entry(q, &bvh->finite[i], 0) < 0)
					return -1;
		} else {
			int a = id + 1, b = nd->index;
			double tc[2];
			enter_children(q, nd, tc);
			double ta = tc[0], tb = tc[1];
			if (ta > tb) {
				int t = a;
				a = b;
				b = t;
				double s = ta;
				ta = tb;
				tb = s;
			}
			/* ta <= tb, so when the nearer misses both do. */
			if (ta != INFINITY) {
				if (tb != INFINITY) {
					stack[sp] = b;
					near[sp++] = tb;
				}
				id = a;
				continue;
			}
		}
		/* q->best may have shrunk since these boxes were deferred. */
		do {
			if (sp == 0)
				return 0;
			sp--;
		} while (near[sp] > q->best);
		id = stack[sp];
	}
}

int nb_bvh_first_hit(const struct nb_bvh *bvh, const struct nb_ray *ray, double tmax,
		     int shadow_ray, struct nb_isect *hit, struct nb_isect_stack *st)
{
	/* Field by field: an initialiser would first clear the whole struct, per ray. */
	struct query q;
	q.ray = ray;
	q.o[0] = ray->o.x;
	q.o[1] = ray->o.y;
	q.o[2] = ray->o.z;
	q.inv_d[0] = safe_inverse(ray->d.x);
	q.inv_d[1] = safe_inverse(ray->d.y);
	q.inv_d[2] = safe_inverse(ray->d.z);
	q.best = tmax;
	q.min_depth = (shadow_ray & NB_HIT_SHADOW) ? NB_SMALL_TOLERANCE : NB_MIN_ISECT_DEPTH;
	q.shadow = (shadow_ray & NB_HIT_SHADOW) != 0;
	q.skip = shadow_ray;
	q.found = 0;
	q.hit = hit;
	q.st = st;
	for (int k = 0; k < 3; k++) {
		q.near[k] = 2 * ((q.inv_d[k] < 0 ? 3 : 0) + k);
		q.far[k] = 2 * ((q.inv_d[k] < 0 ? 0 : 3) + k);
#ifdef __SSE2__
		q.o2[k] = _mm_set1_pd(q.o[k]);
		q.inv_d2[k] = _mm_set1_pd(q.inv_d[k]);
#endif
	}
	/* Unbounded objects first: a plane under the scene often bounds the search. */
	for (int i = 0; i < bvh->n_infinite; i++)
		if (test_entry(&q, &bvh->infinite[i], 0) < 0)
			return -1;
	if (bvh->n_finite > 0 && traverse(bvh, &q) < 0)
		return -1;
	return q.found;
}
