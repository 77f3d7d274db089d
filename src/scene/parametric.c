/* parametric.c: `parametric { function { x(u, v) } function { y(u, v) } function { z(u, v) }
 * <u1, v1>, <u2, v2> ... }`, POV-Ray 3.7's surface given by three functions, found by
 * subdividing its (u, v) rectangle (docs/povray-behaviour.md, "Parametric surfaces"; read
 * in its fpmetric.cpp and parse.cpp, checked against renders).
 *
 * The ray is clipped to the container and pushed 4 accuracy further in. A stack of (u, v)
 * rectangles starts with the whole one. For each rectangle popped, each coordinate
 * function is bounded over it from its four corners (values less `accuracy`, widened by
 * max_gradient times the part of the side's length its corner difference does not
 * explain, edge by edge then across), or taken from the precomputed table; the depths
 * where the ray is within each coordinate's bounds must meet the container span, each
 * other, and not start beyond the best hit so far. A rectangle smaller than `accuracy`
 * (in parameter or depth) gives a hit at the last depth bound computed; otherwise it is
 * halved across its longer side, the lower half searched first. Only the nearest hit is
 * reported; its (u, v) is the rectangle's low corner. The normal is the cross product of
 * the finite differences (step `accuracy`) along u and v there.
 */
#include <math.h>

#include "pattern/function.h"
#include "scene/shape_int.h"

#define BOUND_HUGE 2.0e10
#define CLOSE_TOLERANCE 1.0e-6
#define MAX_SECTOR 10000000
#define STACK 64

struct precomp {
	int axes, depth;
	double *lo[3], *hi[3]; /* by sector: 1 the whole rectangle, 2s and 2s + 1 its halves */
};

static double eval_uv(const struct nb_function *fn, double u, double v)
{
	return nb_function_eval_xyz(fn, u, v, 0.0);
}

/* POV-Ray's bound of a function along a side of length dx with end values a and b. */
static void side_bounds(double dx, double a, double b, double mg, double *lo, double *hi)
{
	double ofs = mg * (dx - fabs(a - b) / mg) / 2;
	if (ofs < 0)
		ofs = 0;
	*hi = fmax(a, b) + ofs;
	*lo = fmin(a, b) - ofs;
}

/* Bounds of fn - shift over [u0, u1] x [v0, v1] from its corners. */
static void rect_bounds(const struct nb_function *fn, double shift, double u0, double v0,
			double u1, double v1, double mg, double *lo, double *hi)
{
	double f00 = eval_uv(fn, u0, v0) - shift, f01 = eval_uv(fn, u0, v1) - shift;
	double f10 = eval_uv(fn, u1, v0) - shift, f11 = eval_uv(fn, u1, v1) - shift;
	double lo0, hi0, lo1, hi1, junk;
	side_bounds(v1 - v0, f00, f01, mg, &lo0, &hi0);
	side_bounds(v1 - v0, f10, f11, mg, &lo1, &hi1);
	side_bounds(u1 - u0, hi0, hi1, mg, &junk, hi);
	side_bounds(u1 - u0, lo0, lo1, mg, lo, &junk);
}

static void precomp_node(const struct nb_object *o, struct precomp *pc, int node, double u0,
			 double v0, double u1, double v1)
{
	if (node >= 1 << (pc->depth - 1)) {
		for (int k = 0; k < 3; k++)
			if (pc->axes & (1 << k))
				rect_bounds(o->u.param.fn[k], o->u.param.accuracy, u0, v0, u1, v1,
					    o->u.param.max_gradient, &pc->lo[k][node], &pc->hi[k][node]);
		return;
	}
	if (u1 - u0 < v1 - v0) {
		double m = (v0 + v1) / 2.0;
		precomp_node(o, pc, 2 * node, u0, v0, u1, m);
		precomp_node(o, pc, 2 * node + 1, u0, m, u1, v1);
	} else {
		double m = (u0 + u1) / 2.0;
		precomp_node(o, pc, 2 * node, u0, v0, m, v1);
		precomp_node(o, pc, 2 * node + 1, m, v0, u1, v1);
	}
	for (int k = 0; k < 3; k++)
		if (pc->axes & (1 << k)) {
			pc->hi[k][node] = fmax(pc->hi[k][2 * node], pc->hi[k][2 * node + 1]);
			pc->lo[k][node] = fmin(pc->lo[k][2 * node], pc->lo[k][2 * node + 1]);
		}
}

int nb_parametric_precompute(struct nb_object *o, struct nb_arena *arena, int axes, int depth)
{
	struct precomp *pc = nb_arena_alloc(arena, sizeof *pc);
	if (!pc)
		return -1;
	pc->axes = axes;
	pc->depth = depth;
	size_t n = (size_t)1 << depth;
	for (int k = 0; k < 3; k++) {
		pc->lo[k] = pc->hi[k] = NULL;
		if (!(axes & (1 << k)))
			continue;
		pc->lo[k] = nb_arena_alloc(arena, n * sizeof(double));
		pc->hi[k] = nb_arena_alloc(arena, n * sizeof(double));
		if (!pc->lo[k] || !pc->hi[k])
			return -1;
	}
	precomp_node(o, pc, 1, o->u.param.umin, o->u.param.vmin, o->u.param.umax, o->u.param.vmax);
	o->u.param.pre = pc;
	return 0;
}

/* ---- the container ---- */

/* One axis of POV-Ray's Box::Intersect, depths only. */
static int slab(double lo, double hi, double p, double d, int k, double *t1, double *t2)
{
	if (!(d < -NB_EPSILON || d > NB_EPSILON))
		return !(p < lo || p > hi);
	double t_far = ((d < 0 ? lo : hi) - p) / d, t_near = ((d < 0 ? hi : lo) - p) / d;
	double close = k > 0 ? CLOSE_TOLERANCE : 0.0;
	if (t_far < *t1)
		return 0;
	if (t_far <= *t2 - close)
		*t2 = t_far;
	if (t_near >= *t1 + close) {
		if (t_near > *t2)
			return 0;
		*t1 = t_near;
	}
	return 1;
}

/* The depths (world units) where the ray is in the container. */
static int container_span(const struct nb_object *o, nb_vec3 p, nb_vec3 d, double *t1, double *t2)
{
	if (o->u.param.sphere) {
		double len = nb_v3_len(d);
		nb_vec3 dn = nb_v3_scale(d, 1.0 / len), oc = nb_v3_sub(o->u.param.center, p);
		double r2 = o->u.param.radius * o->u.param.radius;
		double oc2 = nb_v3_dot(oc, oc), tc = nb_v3_dot(oc, dn);
		if (oc2 >= r2 && tc < NB_EPSILON)
			return 0;
		double h2 = r2 - oc2 + tc * tc;
		if (!(h2 > NB_EPSILON))
			return 0;
		double h = sqrt(h2);
		*t1 = (tc - h) / len;
		*t2 = (tc + h) / len;
		return 1;
	}
	nb_vec3 lo = o->u.param.lo, hi = o->u.param.hi;
	*t1 = 0.0;
	*t2 = BOUND_HUGE;
	if (!slab(lo.x, hi.x, p.x, d.x, 0, t1, t2) || !slab(lo.y, hi.y, p.y, d.y, 1, t1, t2) ||
	    !slab(lo.z, hi.z, p.z, d.z, 2, t1, t2))
		return 0;
	return !(*t2 < NB_DEPTH_TOLERANCE);
}

/* ---- the search ---- */

/* A rectangle of the search with the coordinate functions' values at its corners that are
 * known (bit 4k + c of `have`: corner c of function k; corner c = 2 iu + iv, iu and iv 0 at
 * the low side); a rectangle made by a split shares the corners on the split line with its
 * sibling (`sib`, the sibling's stack slot, or -1). The values are the same doubles POV-Ray
 * computes again for every rectangle. */
struct rect {
	double lo[2], hi[2];
	int sector;
	int have, sib, split;
	double f[3][4];
};

struct search {
	const struct nb_object *o;
	const struct precomp *pc;
	nb_vec3 p, d;
	double t1, t2;    /* the container span, t1 moved in */
	double best;      /* POV-Ray's TResult */
	double pot;       /* its TPotRes: the last depth bound computed, kept across rectangles */
	double uv[2];
};

/* Corner c of function k of r, evaluated when not known; a corner on the split line is
 * given to the sibling too. */
static double corner(struct rect *stack, struct rect *r, const struct nb_function *fn, int k,
		     int c)
{
	int bit = 1 << (4 * k + c);
	if (r->have & bit)
		return r->f[k][c];
	double u = c & 2 ? r->hi[0] : r->lo[0], v = c & 1 ? r->hi[1] : r->lo[1];
	double val = eval_uv(fn, u, v);
	r->f[k][c] = val;
	r->have |= bit;
	/* r is the lower half: its high corners across the split are the sibling's low ones */
	int across = r->split == 0 ? 2 : 1;
	if (r->sib >= 0 && (c & across)) {
		struct rect *o = &stack[r->sib];
		int oc = c & ~across;
		o->f[k][oc] = val;
		o->have |= 1 << (4 * k + oc);
	}
	return val;
}

/* Coordinate k's bounds over rectangle r (POV-Ray's corner order). */
static void corner_bounds(struct rect *stack, struct rect *r, const struct nb_function *fn,
			  int k, double shift, double mg, double *lo, double *hi)
{
	double f00 = corner(stack, r, fn, k, 0) - shift, f01 = corner(stack, r, fn, k, 1) - shift;
	double f10 = corner(stack, r, fn, k, 2) - shift, f11 = corner(stack, r, fn, k, 3) - shift;
	double lo0, hi0, lo1, hi1, junk;
	double du = r->hi[0] - r->lo[0], dv = r->hi[1] - r->lo[1];
	side_bounds(dv, f00, f01, mg, &lo0, &hi0);
	side_bounds(dv, f10, f11, mg, &lo1, &hi1);
	side_bounds(du, hi0, hi1, mg, &junk, hi);
	side_bounds(du, lo0, lo1, mg, lo, &junk);
}

/* Coordinate k's bounds over rectangle r. */
static void coord_bounds(const struct search *s, struct rect *stack, struct rect *r, int k,
			 double *lo, double *hi)
{
	const struct precomp *pc = s->pc;
	int max = pc && (pc->axes & (1 << k)) ? 1 << pc->depth : 0;
	if (r->sector < max && (k < 2 || r->sector > 0)) {
		*lo = pc->lo[k][r->sector];
		*hi = pc->hi[k][r->sector];
		return;
	}
	corner_bounds(stack, r, s->o->u.param.fn[k], k, s->o->u.param.accuracy,
		      s->o->u.param.max_gradient, lo, hi);
}

/* Whether the ray may meet the surface over r; *tlen gets the longest depth range. */
static int admits(struct search *s, struct rect *stack, struct rect *r, double *tlen)
{
	const double pp[3] = {s->p.x, s->p.y, s->p.z}, dd[3] = {s->d.x, s->d.y, s->d.z};
	double rmin[3], rmax[3];
	int par[3];
	*tlen = 0;
	for (int k = 0; k < 3; k++) {
		double lo, hi;
		coord_bounds(s, stack, r, k, &lo, &hi);
		par[k] = fabs(dd[k]) < NB_EPSILON;
		if (par[k]) {
			if (hi < pp[k] || lo > pp[k])
				return 0;
			continue;
		}
		double a = (hi - pp[k]) / dd[k], b = (lo - pp[k]) / dd[k];
		rmin[k] = a > b ? b : a;
		rmax[k] = a > b ? a : b;
		if (rmin[k] > s->t2 || rmax[k] < s->t1)
			return 0;
		if ((s->pot = rmin[k]) > s->best)
			return 0;
		for (int j = 0; j < k; j++)
			if (!par[j] && (rmin[k] > rmax[j] || rmax[k] < rmin[j]))
				return 0;
		if (rmax[k] - rmin[k] > *tlen)
			*tlen = rmax[k] - rmin[k];
	}
	return 1;
}

static void search_run(struct search *s)
{
	struct rect stack[STACK];
	int i = 0;
	stack[0] = (struct rect){{s->o->u.param.umin, s->o->u.param.vmin},
				 {s->o->u.param.umax, s->o->u.param.vmax}, 1, 0, -1, 0, {{0}}};
	double acc = s->o->u.param.accuracy;
	while (i >= 0) {
		struct rect *r = &stack[i];
		double len = r->hi[0] - r->lo[0], tlen;
		int split = 0;
		if (r->hi[1] - r->lo[1] > len) {
			len = r->hi[1] - r->lo[1];
			split = 1;
		}
		if (!admits(s, stack, r, &tlen)) {
			i--;
			continue;
		}
		if (len > tlen)
			len = tlen;
		if (len < acc || i + 1 >= STACK) {
			if (s->best > s->pot && s->pot > s->t1) {
				s->best = s->pot;
				s->uv[0] = r->lo[0];
				s->uv[1] = r->lo[1];
			}
			i--;
			continue;
		}
		int sector = r->sector * 2 >= MAX_SECTOR ? MAX_SECTOR : r->sector * 2;
		double mid = (r->hi[split] + r->lo[split]) / 2.0;
		/* corners kept: the low side's for the lower half, the high side's for the upper */
		int across = split == 0 ? 2 : 1, keep_lo = 0, keep_hi = 0;
		for (int k = 0; k < 3; k++)
			for (int c = 0; c < 4; c++)
				*(c & across ? &keep_hi : &keep_lo) |= 1 << (4 * k + c);
		struct rect *lower = &stack[i + 1];
		*lower = *r;
		lower->sector = sector;
		lower->hi[split] = mid;
		lower->have = r->have & keep_lo;
		lower->sib = i;
		lower->split = split;
		r->sector = sector + 1;
		r->lo[split] = mid;
		r->have &= keep_hi;
		r->sib = -1;
		i++;
	}
}

int nb_parametric_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			    struct nb_isect_stack *st)
{
	struct search s = {.o = o, .pc = o->u.param.pre, .best = HUGE_VAL, .pot = HUGE_VAL};
	nb_shape_local_ray(o, r, &s.p, &s.d);
	if (!(nb_v3_len(s.d) > 0) || !container_span(o, s.p, s.d, &s.t1, &s.t2))
		return 0;
	if (s.t1 == s.t2)
		s.t1 = 0;
	if ((s.t1 += 4 * o->u.param.accuracy) > s.t2)
		return 0;
	search_run(&s);
	if (!(s.best < s.t2))
		return 0;
	int n = nb_shape_push(st, o, r, s.best, tmax, 0);
	if (n > 0) {
		st->v[st->n - 1].w = s.uv[0];
		st->v[st->n - 1].w2 = s.uv[1];
	}
	return n;
}

nb_vec3 nb_parametric_normal(const struct nb_object *o, const struct nb_isect *h)
{
	double u = h->w, v = h->w2, acc = o->u.param.accuracy;
	double f[3], fu[3], fv[3];
	for (int k = 0; k < 3; k++) {
		f[k] = eval_uv(o->u.param.fn[k], u, v);
		fu[k] = eval_uv(o->u.param.fn[k], u + acc, v) - f[k];
		fv[k] = eval_uv(o->u.param.fn[k], u, v + acc) - f[k];
	}
	nb_vec3 n = nb_v3_cross(nb_v3(fu[0], fu[1], fu[2]), nb_v3(fv[0], fv[1], fv[2]));
	n = o->trans ? nb_transform_normal(o->trans, n) : n;
	/* POV-Ray divides by the length even when it is 0: a degenerate point (all of its
	 * differences 0) gets a NaN normal, which shades black. */
	double len = nb_v3_len(n);
	return nb_v3_scale(n, 1.0 / len);
}

/* POV-Ray's bounds: the container's box, moved by the transform. */
struct nb_bbox nb_parametric_bbox(const struct nb_object *o)
{
	struct nb_bbox b;
	if (o->u.param.sphere) {
		double rr = o->u.param.radius;
		b.lo = nb_v3_sub(o->u.param.center, nb_v3(rr, rr, rr));
		b.hi = nb_v3_add(o->u.param.center, nb_v3(rr, rr, rr));
	} else {
		b.lo = o->u.param.lo;
		b.hi = o->u.param.hi;
	}
	b = nb_bbox_pad(b);
	return o->trans ? nb_transform_bbox(o->trans, b) : b;
}
