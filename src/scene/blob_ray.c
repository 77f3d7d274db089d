/* blob_ray.c: where a ray meets a blob, as POV-Ray 3.7's All_Blob_Intersections finds it.
 *
 * Along a ray each element's field is a quartic in the depth, but only between the points
 * where the ray enters and leaves the element's support. So, as in POV-Ray: the ray goes to
 * blob space with its direction normalised; every element gives the interval of depths
 * where it has influence (clamped at 0 below a depth of 1e-2), sorted into one list of
 * entries and exits (ties in POV-Ray's order, which its insertion sort decides); the ray is restarted at the first entry (unless that is within 1e-3)
 * and its depths rescaled so the last exit is at 1; walking the list, the quartic of the
 * elements active so far (minus the threshold) is kept up to date by adding each element's
 * coefficients as it enters and subtracting them as it leaves, and on each stretch between
 * two bounds (stretches narrower than 1e-10 are merged into the next) the quartic is solved
 * with POV-Ray's solver (polysolve.c: closed form, Sturm with `sturm`, root elimination
 * 1e-11) unless the Bezier hull of the quartic over the stretch shows it keeps one sign.
 * Roots inside the stretch at a depth over 1e-2 are hits. A blob that is not a CSG child
 * and is not clipped stops at the first stretch with a hit, as POV-Ray does (the later
 * ones are farther). docs/povray-behaviour.md, "Blobs".
 */
#include <math.h>
#include <stdlib.h>

#include "scene/blob.h"
#include "scene/polysolve.h"
#include "scene/shape_int.h"

#define BLOB_DEPTH_TOLERANCE 1.0e-2
#define ROOT_TOLERANCE 1.0e-11
#define BOUND_HUGE 2.0e10
/* Blobs up to this many elements keep their per-ray scratch on the stack. */
#define STACK_ELEMENTS 64

struct bound {
	double t;
	int exit;
	int elem;
	int seq;       /* the order bounds were found in */
	int back;      /* an entry whose exit (at t_exit < t) follows it */
	double t_exit;
};

static nb_vec3 divided(nb_vec3 v, double s)
{
	return nb_v3(v.x / s, v.y / s, v.z / s);
}

/* The element's frame: p and d (unit) there, and the length d had. */
static double element_ray(const struct nb_blob_element *e, nb_vec3 P, nb_vec3 D, nb_vec3 *p,
			  nb_vec3 *d)
{
	*p = nb_transform_inv_point(e->trans, P);
	*d = nb_transform_inv_direction(e->trans, D);
	double len = nb_v3_len(*d);
	*d = divided(*d, len);
	return len;
}

/* The two depths where the ray crosses the sphere |x - c|^2 = rad2 (d unit), or 0. */
static int chord(nb_vec3 p, nb_vec3 d, nb_vec3 c, double rad2, double *t0, double *t1)
{
	nb_vec3 v = nb_v3_sub(p, c);
	double b = nb_v3_dot(v, d), t = nb_v3_dot(v, v);
	double disc = b * b - t + rad2;
	if (disc < NB_EPSILON)
		return 0;
	disc = sqrt(disc);
	*t0 = -b - disc;
	*t1 = -b + disc;
	return 1;
}

/* [t0, t1] from two depths with POV-Ray's clamping at mindist; 0 when empty. */
static int clamp_pair(double lo, double hi, double mindist, double *t0, double *t1)
{
	if (hi < mindist)
		hi = 0.0;
	if (lo < mindist)
		lo = 0.0;
	if (hi == lo)
		return 0;
	*t0 = fmin(lo, hi);
	*t1 = fmax(lo, hi);
	return 1;
}

/* A hemisphere's influence: the ball's chord cut at the plane z = 0 (base: z <= 0 kept;
 * apex: z >= 0 around the apex). Depths are in element units until the end, and the
 * clamps compare them with mindist there, as POV-Ray does. */
static int hemisphere(const struct nb_blob_element *e, nb_vec3 P, nb_vec3 D, double mindist,
		      double *t0, double *t1)
{
	nb_vec3 p, d;
	double len = element_ray(e, P, D, &p, &d), lo, hi;
	int apex = e->kind == NB_BLOB_APEX;
	if (apex)
		p.z -= e->len;
	if (!chord(p, d, nb_v3(0, 0, 0), e->rad2, &lo, &hi))
		return 0;
	double z1 = p.z + lo * d.z, z2 = p.z + hi * d.z;
	/* Outside the kept half: the side z > 0 for the base (z < 0 for the apex). */
	int out1 = apex ? z1 <= 0.0 : z1 >= 0.0, out2 = apex ? z2 <= 0.0 : z2 >= 0.0;
	if (out1 && out2)
		return 0;
	if (out1 || out2) {
		double t = -p.z / d.z;
		if (out1)
			lo = t < mindist ? 0.0 : t;
		else
			hi = t < mindist ? 0.0 : t;
	}
	*t0 = lo / len;
	*t1 = hi / len;
	return 1;
}

static void keep(double t, double *lo, double *hi)
{
	if (t < *lo)
		*lo = t;
	if (t > *hi)
		*hi = t;
}

/* A cylinder's influence: where the ray is inside the finite cylinder of radius^2 rad2. */
static int cylinder(const struct nb_blob_element *e, nb_vec3 P, nb_vec3 D, double mindist,
		    double *t0, double *t1)
{
	nb_vec3 p, d;
	double len = element_ray(e, P, D, &p, &d);
	double lo = BOUND_HUGE, hi = -BOUND_HUGE;
	double a = d.x * d.x + d.y * d.y;
	if (a > NB_EPSILON) {
		double b = p.x * d.x + p.y * d.y, c = p.x * p.x + p.y * p.y - e->rad2;
		double disc = b * b - a * c;
		if (disc > NB_EPSILON) {
			disc = sqrt(disc);
			double ts[2] = {(-b + disc) / a, (-b - disc) / a};
			for (int i = 0; i < 2; i++) {
				double w = p.z + ts[i] * d.z;
				if (w >= 0.0 && w <= e->len)
					keep(ts[i], &lo, &hi);
			}
		}
	}
	if (fabs(d.z) > NB_EPSILON) {
		double ends[2] = {-p.z / d.z, (e->len - p.z) / d.z};
		for (int i = 0; i < 2; i++) {
			double u = p.x + ends[i] * d.x, v = p.y + ends[i] * d.y;
			if (u * u + v * v <= e->rad2)
				keep(ends[i], &lo, &hi);
		}
	}
	lo /= len;
	hi /= len;
	if (lo < mindist)
		lo = 0.0;
	if (hi < mindist)
		hi = 0.0;
	*t0 = lo;
	*t1 = hi;
	return lo < hi;
}

static int influence(const struct nb_blob_element *e, nb_vec3 P, nb_vec3 D, double *t0,
		     double *t1)
{
	const double mindist = BLOB_DEPTH_TOLERANCE;
	double lo, hi;
	nb_vec3 p, d;
	switch (e->kind) {
	case NB_BLOB_SPHERE:
		return chord(P, D, e->o, e->rad2, &lo, &hi) && clamp_pair(lo, hi, mindist, t0, t1);
	case NB_BLOB_ELLIPSOID: {
		double len = element_ray(e, P, D, &p, &d);
		if (!chord(p, d, e->o, e->rad2, &lo, &hi))
			return 0;
		return clamp_pair(lo / len, hi / len, mindist, t0, t1);
	}
	case NB_BLOB_BASE:
	case NB_BLOB_APEX: return hemisphere(e, P, D, mindist, t0, t1);
	case NB_BLOB_CYLINDER: return cylinder(e, P, D, mindist, t0, t1);
	}
	return 0;
}

/* POV-Ray inserts each new bound before the first one >= it, and an exit after its own
 * entry, so the list is sorted by depth with equal depths in the reverse of the order they
 * were found in. An interval that ends before it starts (a hemisphere behind the ray,
 * clamped at 0, gives one) has its exit right after its entry and otherwise sorts by its
 * entry: such a pair is kept as one item until the sort is done. */
static int cmp_bound(const void *pa, const void *pb)
{
	const struct bound *a = pa, *b = pb;
	if (a->t != b->t)
		return a->t < b->t ? -1 : 1;
	return (a->seq < b->seq) - (a->seq > b->seq);
}

/* Sorts the n items of b, then expands the n_back backwards pairs in place (b has room);
 * returns how many bounds there are. */
static int sort_bounds(struct bound *b, int n, int n_back)
{
	if (n > 24) {
		qsort(b, (size_t)n, sizeof *b, cmp_bound);
	} else {
		for (int i = 1; i < n; i++) {
			struct bound x = b[i];
			int j = i;
			while (j > 0 && cmp_bound(&b[j - 1], &x) > 0) {
				b[j] = b[j - 1];
				j--;
			}
			b[j] = x;
		}
	}
	int w = n + n_back;
	for (int i = n - 1; i >= 0 && w > i + 1; i--) {
		if (b[i].back)
			b[--w] = (struct bound){b[i].t_exit, 1, b[i].elem, 0, 0, 0.0};
		b[--w] = b[i];
	}
	return n + n_back;
}

struct gather {
	struct bound *b;
	int n, n_back, seq;
};

static void add_element(const struct nb_blob *bl, int i, int hierarchy, nb_vec3 P, nb_vec3 D,
			struct gather *g)
{
	const struct nb_blob_element *e = &bl->e[i];
	if (hierarchy) {
		nb_vec3 v = nb_v3_sub(e->bc, P);
		double s = nb_v3_dot(v, D), t = nb_v3_dot(v, v);
		if (!(t - s * s <= e->br2))
			return;
	}
	double t0, t1;
	if (!influence(e, P, D, &t0, &t1))
		return;
	int seq = g->seq;
	g->seq += 2;
	if (!(t0 <= t1)) {
		g->b[g->n++] = (struct bound){t0, 0, i, seq, 1, t1};
		g->n_back++;
		return;
	}
	g->b[g->n++] = (struct bound){t0, 0, i, seq, 0, 0.0};
	g->b[g->n++] = (struct bound){t1, 1, i, seq + 1, 0, 0.0};
}

static int influences(const struct nb_blob *bl, int hierarchy, nb_vec3 P, nb_vec3 D,
		      struct bound *b)
{
	struct gather g = {b, 0, 0, 0};
	if (!hierarchy || !bl->nodes) {
		for (int i = 0; i < bl->n; i++)
			add_element(bl, i, hierarchy, P, D, &g);
		return sort_bounds(b, g.n, g.n_back);
	}
	/* The tree's boxes hold the bounding spheres, which are tested as lines. */
	nb_vec3 inv_d = nb_shape_inv_dir(D);
	int stack[NB_BLOB_TREE_DEPTH], top = 0;
	stack[top++] = 0;
	while (top > 0) {
		const struct nb_blob_node *node = &bl->nodes[stack[--top]];
		if (!nb_bbox_hit(&node->box, P, inv_d, -INFINITY, INFINITY))
			continue;
		if (node->count == 0) {
			stack[top++] = node->first + 1;
			stack[top++] = node->first;
			continue;
		}
		for (int i = node->first; i < node->first + node->count; i++)
			add_element(bl, bl->order[i], 1, P, D, &g);
	}
	return sort_bounds(b, g.n, g.n_back);
}

/* The element's quartic along the ray p + t d (d of length sqrt(dd) when the element has
 * no frame: the rescaled unit direction), into c[0..4] (t^4 first). */
static void element_quartic(const struct nb_blob_element *e, nb_vec3 P, nb_vec3 D, double dd,
			    double *c)
{
	double t0, t1, t2;
	nb_vec3 p = P, d = D;
	if (e->trans) {
		p = nb_transform_inv_point(e->trans, P);
		d = nb_transform_inv_direction(e->trans, D);
	}
	switch (e->kind) {
	case NB_BLOB_SPHERE:
		p = nb_v3_sub(p, e->o);
		t0 = nb_v3_dot(p, p);
		t1 = nb_v3_dot(p, d);
		t2 = dd;
		break;
	case NB_BLOB_ELLIPSOID:
		p = nb_v3_sub(p, e->o);
		t0 = nb_v3_dot(p, p);
		t1 = nb_v3_dot(p, d);
		t2 = nb_v3_dot(d, d);
		break;
	case NB_BLOB_APEX:
		p.z -= e->len;
		/* fall through */
	case NB_BLOB_BASE:
		t0 = nb_v3_dot(p, p);
		t1 = nb_v3_dot(p, d);
		t2 = nb_v3_dot(d, d);
		break;
	default:
		t0 = p.x * p.x + p.y * p.y;
		t1 = p.x * d.x + p.y * d.y;
		t2 = d.x * d.x + d.y * d.y;
		break;
	}
	double c0 = e->c0, c1 = e->c1, c2 = e->c2;
	c[0] = c0 * t2 * t2;
	c[1] = 4.0 * c0 * t1 * t2;
	c[2] = 2.0 * c0 * (2.0 * t1 * t1 + t0 * t2) + c1 * t2;
	c[3] = 2.0 * t1 * (2.0 * c0 * t0 + c1);
	c[4] = t0 * (c0 * t0 + c1) + c2;
}

/* Whether the quartic c keeps one sign on [l, l + w]: the control values of its Bezier
 * form there are all >= 0 or all <= 0. */
static int one_sign(const double *c, double l, double w)
{
	double w2 = w * w;
	double n0 = c[0] * w2 * w2;
	double n1 = (c[1] + 4.0 * c[0] * l) * w2 * w;
	double n2 = (3.0 * l * (2.0 * c[0] * l + c[1]) + c[2]) * w2;
	double n3 = (2.0 * l * (2.0 * l * (c[0] * l + 0.75 * c[1]) + c[2]) + c[3]) * w;
	double n4 = l * (l * (l * (c[0] * l + c[1]) + c[2]) + c[3]) + c[4];
	double k[5] = {
		n4,
		n4 + 0.25 * n3,
		n4 + 0.50 * (n3 + n2 / 3.0),
		n4 + 0.50 * (1.5 * n3 + n2 + 0.5 * n1),
		n4 + n3 + n2 + n1 + n0,
	};
	int pos = 1, neg = 1;
	for (int i = 0; i < 5; i++) {
		pos &= k[i] >= 0.0;
		neg &= k[i] <= 0.0;
	}
	return pos || neg;
}

struct walk {
	const struct nb_object *o;
	const struct nb_ray *r;
	double tmax, start, scale, len;
	int part, first_only;
};

/* Walks the sorted bounds, solving each stretch; pushes the hits. */
static int solve_stretches(const struct walk *w, const struct bound *b, int n, nb_vec3 P,
			   nb_vec3 D, double *coef, struct nb_isect_stack *st)
{
	const struct nb_blob *bl = w->o->u.blob.data;
	double c[5] = {0, 0, 0, 0, -bl->threshold}, dd = w->scale * w->scale;
	int active = 0, found = 0;
	for (int i = 0; i < n; i++) {
		double *ec = coef + 5 * b[i].elem;
		if (!b[i].exit) {
			active++;
			element_quartic(&bl->e[b[i].elem], P, D, dd, ec);
			for (int j = 0; j < 5; j++)
				c[j] += ec[j];
		} else {
			for (int j = 0; j < 5; j++)
				c[j] -= ec[j];
			if (--active == 0)
				continue;
		}
		if (i + 1 < n && fabs(b[i].t - b[i + 1].t) < NB_EPSILON)
			continue;
		double lo = b[i].t, hi = b[i + 1].t;
		/* Farther stretches cannot beat tmax. */
		if ((lo * w->scale + w->start) / w->len >= w->tmax)
			break;
		if (one_sign(c, lo, hi - lo))
			continue;
		double roots[4];
		int nr = nb_polysolve_roots(4, c, roots, w->o->u.blob.sturm, ROOT_TOLERANCE);
		for (int j = 0; j < nr; j++) {
			if (!(roots[j] >= lo && roots[j] <= hi))
				continue;
			double t = (roots[j] * w->scale + w->start) / w->len;
			if (!(t > BLOB_DEPTH_TOLERANCE && t < NB_MAX_DISTANCE))
				continue;
			int k = nb_shape_push(st, w->o, w->r, t, w->tmax, w->part);
			if (k < 0)
				return -1;
			found += k;
		}
		if (found && w->first_only)
			break;
	}
	return found;
}

int nb_blob_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax, int flip,
		      struct nb_isect_stack *st)
{
	const struct nb_blob *bl = o->u.blob.data;
	struct walk w = {o, r, tmax, 0.0, 1.0, 1.0, 0, 0};
	int inv = o->inverse ^ NB_FLIP_INV(flip);
	w.part = inv ? NB_PART_INVERTED : 0;
	w.first_only = !(flip & NB_FLIP_CHILD) && o->n_clip == 0;
	nb_vec3 P = r->o, D = r->d;
	if (o->trans) {
		P = nb_transform_inv_point(o->trans, r->o);
		D = nb_transform_inv_direction(o->trans, r->d);
		w.len = nb_v3_len(D);
		D = divided(D, w.len);
	}

	struct bound bstack[2 * STACK_ELEMENTS + 1];
	double cstack[5 * STACK_ELEMENTS];
	struct bound *b = bstack;
	double *coef = cstack;
	void *heap = NULL;
	if (bl->n > STACK_ELEMENTS) {
		size_t nb = (size_t)(2 * bl->n + 1) * sizeof *b;
		heap = malloc(nb + (size_t)(5 * bl->n) * sizeof *coef);
		if (!heap)
			return -1;
		b = heap;
		coef = (double *)((char *)heap + nb);
	}
	int n = influences(bl, o->u.blob.hierarchy, P, D, b), found = 0;
	if (n > 0) {
		/* Restart the ray at the first entry and rescale the depths to [0, 1]. */
		w.start = b[0].t < NB_SMALL_TOLERANCE ? 0.0 : b[0].t;
		double most = 0.0;
		for (int i = 0; i < n; i++) {
			b[i].t -= w.start;
			most = i == 0 || b[i].t > most ? b[i].t : most;
		}
		P = nb_v3_madd(P, D, w.start);
		if (most != 0.0) {
			D = nb_v3_scale(D, most);
			for (int i = 0; i < n; i++)
				b[i].t /= most;
			w.scale = most;
		}
		found = solve_stretches(&w, b, n, P, D, coef, st);
	}
	free(heap);
	return found;
}
