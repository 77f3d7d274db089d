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
#include <stdlib.h>

#include "scene/shape_int.h"

#define BINS 12
#define MAX_LEAF 4
#define SAH_DEPTH_LIMIT 48
#define STACK_SIZE 128
#define TRAVERSAL_COST 0.25 /* one box test against one object test */

struct entry {
	const struct nb_object *obj;
	struct nb_bbox box;         /* both boxes below: what the tree is built from */
	struct nb_bbox cam, shadow; /* the object's bbox and shadow_bbox */
	nb_vec3 centroid;
	int no_shadow;
};

/* Interior nodes (count == 0) have their first child right after them and the second at
 * `index`; leaves hold entries [index, index + count). */
struct node {
	struct nb_bbox box;
	int index, count;
};

struct nb_bvh {
	struct node *nodes;
	int n_nodes;
	struct entry *finite, *infinite;
	int n_finite, n_infinite;
};

/* ---- build ---- */

struct builder {
	struct entry *e;
	int n, cap;
	int failed;
};

static void add_entry(struct builder *b, const struct nb_object *o, int no_shadow)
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
	e->cam = o->bbox;
	e->shadow = o->shadow_bbox;
	e->box = nb_bbox_union(o->bbox, o->shadow_bbox);
	e->centroid = nb_v3_scale(nb_v3_add(e->box.lo, e->box.hi), 0.5);
	e->no_shadow = no_shadow;
}

static void flatten(struct builder *b, const struct nb_object *o, int no_shadow)
{
	no_shadow |= o->no_shadow;
	/* Clipping and bounding act on the union as a whole. */
	if (o->kind == NB_SHAPE_UNION && !o->inverse && o->n_clip == 0 && o->n_bound == 0 &&
	    !o->bound_bbox_only) {
		for (int i = 0; i < o->u.csg.n; i++)
			flatten(b, o->u.csg.children[i], no_shadow);
		return;
	}
	/* An empty box has no surface to hit. */
	if (nb_bbox_is_empty(o->bbox) && nb_bbox_is_empty(o->shadow_bbox))
		return;
	add_entry(b, o, no_shadow);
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

static int build_node(struct nb_bvh *bvh, struct entry *base, int first, int n, int depth)
{
	int id = bvh->n_nodes++;
	struct node *nd = &bvh->nodes[id];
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

struct nb_bvh *nb_bvh_build(struct nb_object *const *objects, int n)
{
	struct nb_bvh *bvh = calloc(1, sizeof *bvh);
	if (!bvh)
		return NULL;
	struct builder b = {0};
	for (int i = 0; i < n && !b.failed; i++)
		flatten(&b, objects[i], 0);
	if (b.failed) {
		free(b.e);
		free(bvh);
		return NULL;
	}
	/* Infinite entries move to the back, keeping scene order in both parts. */
	struct entry *sorted = malloc((size_t)(b.n ? b.n : 1) * sizeof *sorted);
	bvh->nodes = malloc((size_t)(b.n ? 2 * b.n : 1) * sizeof *bvh->nodes);
	if (!sorted || !bvh->nodes) {
		free(sorted);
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
	if (bvh->n_finite > 0)
		build_node(bvh, bvh->finite, 0, bvh->n_finite, 0);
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
	nb_vec3 inv_d;   /* 1/d, with zero components replaced by +-1e300 */
	int neg[3];      /* direction component negative: enter through the high face */
	double best, min_depth;
	int shadow, found;
	struct nb_isect *hit;
	struct nb_isect_stack *st;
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

/* Entry distance of the ray into b within [0, q->best], or INFINITY when it misses: the
 * slab test with each axis's near face chosen by the direction's sign. */
static double enter(const struct query *q, const struct nb_bbox *b)
{
	const nb_vec3 o = q->ray->o, id = q->inv_d;
	double nx = ((q->neg[0] ? b->hi.x : b->lo.x) - o.x) * id.x;
	double fx = ((q->neg[0] ? b->lo.x : b->hi.x) - o.x) * id.x;
	double ny = ((q->neg[1] ? b->hi.y : b->lo.y) - o.y) * id.y;
	double fy = ((q->neg[1] ? b->lo.y : b->hi.y) - o.y) * id.y;
	double nz = ((q->neg[2] ? b->hi.z : b->lo.z) - o.z) * id.z;
	double fz = ((q->neg[2] ? b->lo.z : b->hi.z) - o.z) * id.z;
	double tmin = max2(max2(nx, ny), max2(nz, 0.0));
	double tmax = min2(min2(fx, fy), min2(fz, q->best));
	return tmin <= tmax ? tmin : INFINITY;
}

static int test_entry(struct query *q, const struct entry *e)
{
	if (q->shadow && e->no_shadow)
		return 0;
	/* Leaves hold several objects; their own boxes spare the costlier tests. Shadow rays
	 * ignore bounded_by, as POV-Ray's do. */
	if (enter(q, q->shadow ? &e->shadow : &e->cam) == INFINITY)
		return 0;
	struct nb_isect_stack *st = q->st;
	int base = st->n;
	if (nb_object_intersect_flip(e->obj, q->ray, q->best, q->shadow ? NB_FLIP_SHADOW : 0, st) < 0) {
		st->n = base;
		return -1;
	}
	for (int i = base; i < st->n; i++) {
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

static int traverse(const struct nb_bvh *bvh, struct query *q)
{
	int stack[STACK_SIZE], sp = 0;
	double near[STACK_SIZE];
	double t0 = enter(q, &bvh->nodes[0].box);
	if (t0 == INFINITY)
		return 0;
	stack[sp] = 0;
	near[sp++] = t0;
	while (sp > 0) {
		sp--;
		/* q->best may have shrunk since this box was pushed. */
		if (near[sp] > q->best)
			continue;
		const struct node *nd = &bvh->nodes[stack[sp]];
		if (nd->count > 0) {
			for (int i = nd->index; i < nd->index + nd->count; i++)
				if (test_entry(q, &bvh->finite[i]) < 0)
					return -1;
			continue;
		}
		int a = (int)(nd - bvh->nodes) + 1, b = nd->index;
		double ta = enter(q, &bvh->nodes[a].box), tb = enter(q, &bvh->nodes[b].box);
		if (ta > tb) {
			int t = a;
			a = b;
			b = t;
			double s = ta;
			ta = tb;
			tb = s;
		}
		/* The farther child goes below the nearer, so the nearer pops first. */
		if (tb != INFINITY) {
			stack[sp] = b;
			near[sp++] = tb;
		}
		if (ta != INFINITY) {
			stack[sp] = a;
			near[sp++] = ta;
		}
	}
	return 0;
}

int nb_bvh_first_hit(const struct nb_bvh *bvh, const struct nb_ray *ray, double tmax,
		     int shadow_ray, struct nb_isect *hit, struct nb_isect_stack *st)
{
	struct query q = {
		.ray = ray,
		.inv_d = nb_v3(safe_inverse(ray->d.x), safe_inverse(ray->d.y), safe_inverse(ray->d.z)),
		.best = tmax,
		.min_depth = shadow_ray ? NB_SMALL_TOLERANCE : NB_MIN_ISECT_DEPTH,
		.shadow = shadow_ray,
		.found = 0,
		.hit = hit,
		.st = st,
	};
	q.neg[0] = q.inv_d.x < 0;
	q.neg[1] = q.inv_d.y < 0;
	q.neg[2] = q.inv_d.z < 0;
	/* Unbounded objects first: a plane under the scene often bounds the search. */
	for (int i = 0; i < bvh->n_infinite; i++)
		if (test_entry(&q, &bvh->infinite[i]) < 0)
			return -1;
	if (bvh->n_finite > 0 && traverse(bvh, &q) < 0)
		return -1;
	return q.found;
}
