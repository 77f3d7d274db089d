/* emitter.c: density emitters (spheres, ellipsoids, line segments) and point sets
 * (nimbus/density.h): strength * (1 - r^2)^2 inside each source, summed.
 *
 * Every path (eval, eval_n, with or without the acceleration grid) adds the contributions
 * of one point in source order and skips only sources whose contribution is exactly 0 (the
 * point lies outside the source's padded bounding box, or r >= 1), so all paths agree bit for
 * bit: adding +0 never changes a sum that starts at +0.
 *
 * A set of more than GRID_MIN sources gets a uniform grid over their boxes, built once: each
 * cell lists, in ascending order, the sources whose box touches it, so a point visits only
 * the few sources near it.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "volume/density_int.h"

enum { GRID_MIN = 32, GRID_MAX_AXIS = 64 };

struct source {
	double c[3];      /* centre, or end a of a segment */
	double d[3];      /* segment: b - a */
	double inv[3];    /* 1 / radius per axis (sphere and segment: all three 1 / R) */
	double inv_len2;  /* segment: 1 / |b - a|^2, 0 when a == b */
	double strength;
	double lo[3], hi[3]; /* padded bounding box of the support */
	int segment;
};

struct emitter_set {
	int n;
	struct source *s;
	/* acceleration grid (n > GRID_MIN): cells[k] .. cells[k + 1] index into list */
	int use_grid, dim[3];
	double glo[3], ghi[3], cell_inv[3];
	uint32_t *cells, *list;
};

/* ---- one source ---- */

/* r^2 of point p for source s (not clamped). */
static inline double radius2(const struct source *s, double x, double y, double z)
{
	double px = x - s->c[0], py = y - s->c[1], pz = z - s->c[2];
	if (s->segment) {
		double t = (px * s->d[0] + py * s->d[1] + pz * s->d[2]) * s->inv_len2;
		t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
		px -= t * s->d[0];
		py -= t * s->d[1];
		pz -= t * s->d[2];
	}
	px *= s->inv[0];
	py *= s->inv[1];
	pz *= s->inv[2];
	return px * px + py * py + pz * pz;
}

static inline int in_box(const struct source *s, double x, double y, double z)
{
	return x >= s->lo[0] && x <= s->hi[0] && y >= s->lo[1] && y <= s->hi[1] && z >= s->lo[2] &&
	       z <= s->hi[2];
}

/* Adds source s's contribution at p to *sum (nothing when it is 0). */
static inline void accumulate(const struct source *s, double x, double y, double z, double *sum)
{
	if (!in_box(s, x, y, z))
		return;
	double r2 = radius2(s, x, y, z);
	if (r2 < 1.0) {
		double u = 1.0 - r2;
		*sum += s->strength * (u * u);
	}
}

/* ---- evaluation ---- */

static int cell_of(const struct emitter_set *e, int k, double v)
{
	double f = floor((v - e->glo[k]) * e->cell_inv[k]);
	int i = f < 0.0 ? 0 : f >= e->dim[k] ? e->dim[k] - 1 : (int)f;
	return i;
}

static double value_at(const struct emitter_set *e, double x, double y, double z)
{
	double sum = 0.0;
	if (!e->use_grid) {
		for (int i = 0; i < e->n; i++)
			accumulate(&e->s[i], x, y, z, &sum);
		return sum;
	}
	if (!(x >= e->glo[0] && x <= e->ghi[0] && y >= e->glo[1] && y <= e->ghi[1] &&
	      z >= e->glo[2] && z <= e->ghi[2]))
		return sum;
	int c = (cell_of(e, 2, z) * e->dim[1] + cell_of(e, 1, y)) * e->dim[0] + cell_of(e, 0, x);
	for (uint32_t k = e->cells[c]; k < e->cells[c + 1]; k++)
		accumulate(&e->s[e->list[k]], x, y, z, &sum);
	return sum;
}

static double emitter_eval(const struct nb_density *d, double x, double y, double z)
{
	return value_at(d->data, x, y, z);
}

static void emitter_eval_n(const struct nb_density *d, size_t n, const double *x, const double *y,
			   const double *z, double *out)
{
	const struct emitter_set *e = d->data;
	if (e->use_grid) {
		for (size_t i = 0; i < n; i++)
			out[i] = value_at(e, x[i], y[i], z[i]);
		return;
	}
	/* Chunk by chunk: the sources whose box meets the chunk's box, then per point those
	 * in source order, as value_at adds them (the others give exactly 0 there). */
	enum { CHUNK_PTS = 64 };
	int active[GRID_MIN];
	for (size_t base = 0; base < n; base += CHUNK_PTS) {
		size_t m = n - base < CHUNK_PTS ? n - base : CHUNK_PTS;
		double lo[3] = {x[base], y[base], z[base]}, hi[3] = {x[base], y[base], z[base]};
		for (size_t i = base + 1; i < base + m; i++) {
			lo[0] = fmin(lo[0], x[i]), hi[0] = fmax(hi[0], x[i]);
			lo[1] = fmin(lo[1], y[i]), hi[1] = fmax(hi[1], y[i]);
			lo[2] = fmin(lo[2], z[i]), hi[2] = fmax(hi[2], z[i]);
		}
		int na = 0;
		for (int k = 0; k < e->n; k++) {
			const struct source *s = &e->s[k];
			if (hi[0] >= s->lo[0] && lo[0] <= s->hi[0] && hi[1] >= s->lo[1] &&
			    lo[1] <= s->hi[1] && hi[2] >= s->lo[2] && lo[2] <= s->hi[2])
				active[na++] = k;
		}
		/* Source by source over the chunk, without branches: a point outside a source's
		 * padded box has r^2 >= 1 and adds +0, which leaves a sum that started at +0
		 * unchanged, so this is value_at's sum bit for bit. */
		double acc[CHUNK_PTS] = {0.0};
		const double *px = x + base, *py = y + base, *pz = z + base;
		for (int k = 0; k < na; k++) {
			const struct source s = e->s[active[k]];
			for (size_t i = 0; i < m; i++) {
				double r2 = radius2(&s, px[i], py[i], pz[i]), u = 1.0 - r2;
				acc[i] += r2 < 1.0 ? s.strength * (u * u) : 0.0;
			}
		}
		memcpy(out + base, acc, m * sizeof *out);
	}
}

/* ---- bounds ---- */

/* Nearest and farthest r^2 of the box lo..hi from an ellipsoid or sphere source. */
static void box_r2_point(const struct source *s, const double lo[3], const double hi[3],
			 double *near2, double *far2)
{
	double n2 = 0.0, f2 = 0.0;
	for (int k = 0; k < 3; k++) {
		double a = (lo[k] - s->c[k]) * s->inv[k], b = (hi[k] - s->c[k]) * s->inv[k];
		double near = a > 0.0 ? a : b < 0.0 ? -b : 0.0;
		double far = fmax(fabs(a), fabs(b));
		n2 += near * near;
		f2 += far * far;
	}
	*near2 = n2;
	*far2 = f2;
}

/* Squared distance (unscaled) of segment point a + t d from the box. */
static double seg_box_d2(const struct source *s, const double lo[3], const double hi[3], double t)
{
	double d2 = 0.0;
	for (int k = 0; k < 3; k++) {
		double v = s->c[k] + t * s->d[k];
		double e = v < lo[k] ? lo[k] - v : v > hi[k] ? v - hi[k] : 0.0;
		d2 += e * e;
	}
	return d2;
}

/* Nearest and farthest r^2 of the box from a segment source. The distance to a segment is
 * convex in the point, so the farthest is at a corner. The squared distance of the box from
 * the point a + t d is a convex piecewise quadratic in t with breaks where a coordinate
 * crosses a face: on each piece its minimum is at an end or at the vertex, so the nearest is
 * exact too. */
static void box_r2_segment(const struct source *s, const double lo[3], const double hi[3],
			   double *near2, double *far2)
{
	double inv2 = s->inv[0] * s->inv[0];
	double f2 = 0.0;
	for (int c = 0; c < 8; c++) {
		double x = c & 1 ? hi[0] : lo[0], y = c & 2 ? hi[1] : lo[1], z = c & 4 ? hi[2] : lo[2];
		f2 = fmax(f2, radius2(s, x, y, z));
	}
	double t[8];
	int nt = 0;
	t[nt++] = 0.0;
	t[nt++] = 1.0;
	for (int k = 0; k < 3; k++) {
		if (s->d[k] == 0.0)
			continue;
		double t0 = (lo[k] - s->c[k]) / s->d[k], t1 = (hi[k] - s->c[k]) / s->d[k];
		if (t0 > 0.0 && t0 < 1.0) t[nt++] = t0;
		if (t1 > 0.0 && t1 < 1.0) t[nt++] = t1;
	}
	/* sort the breaks (at most 8) */
	for (int i = 1; i < nt; i++)
		for (int j = i; j > 0 && t[j] < t[j - 1]; j--) {
			double w = t[j]; t[j] = t[j - 1]; t[j - 1] = w;
		}
	double best = INFINITY;
	for (int i = 0; i < nt; i++)
		best = fmin(best, seg_box_d2(s, lo, hi, t[i]));
	for (int i = 0; i + 1 < nt; i++) {
		/* on (t[i], t[i+1]) each axis is below, inside or above the box throughout */
		double tm = 0.5 * (t[i] + t[i + 1]), qa = 0.0, qb = 0.0;
		for (int k = 0; k < 3; k++) {
			double v = s->c[k] + tm * s->d[k];
			double face = v < lo[k] ? lo[k] : v > hi[k] ? hi[k] : NAN;
			if (isnan(face))
				continue;
			/* (c + t d - face)^2: coefficients of t^2 and t */
			qa += s->d[k] * s->d[k];
			qb += 2.0 * s->d[k] * (s->c[k] - face);
		}
		if (qa > 0.0) {
			double tv = -qb / (2.0 * qa);
			if (tv > t[i] && tv < t[i + 1])
				best = fmin(best, seg_box_d2(s, lo, hi, tv));
		}
	}
	/* The vertex value is computed, not derived: it can only be slightly above the true
	 * minimum, so shrink it a little to stay below. */
	*near2 = best * inv2 * (1.0 - 1e-9);
	*far2 = f2 * (1.0 + 1e-9);
}

static int box_overlap(const struct source *s, const double lo[3], const double hi[3])
{
	for (int k = 0; k < 3; k++)
		if (hi[k] < s->lo[k] || lo[k] > s->hi[k])
			return 0;
	return 1;
}

static double falloff(double r2) { return r2 < 1.0 ? (1.0 - r2) * (1.0 - r2) : 0.0; }

static void emitter_bounds(const struct nb_density *d, const double lo[3], const double hi[3],
			   double *vmin, double *vmax)
{
	const struct emitter_set *e = d->data;
	double sum_lo = 0.0, sum_hi = 0.0, size = 0.0;
	int signed_ = 0;
	for (int i = 0; i < e->n; i++) {
		const struct source *s = &e->s[i];
		if (!box_overlap(s, lo, hi))
			continue;
		double n2, f2;
		if (s->segment)
			box_r2_segment(s, lo, hi, &n2, &f2);
		else
			box_r2_point(s, lo, hi, &n2, &f2);
		double fmax_ = falloff(n2), fmin_ = falloff(f2);
		if (s->strength >= 0.0) {
			sum_lo += s->strength * fmin_;
			sum_hi += s->strength * fmax_;
		} else {
			sum_lo += s->strength * fmax_;
			sum_hi += s->strength * fmin_;
			signed_ = 1;
		}
		size += fabs(s->strength) * fmax_;
	}
	/* The points' sums round differently from ours (other terms, other partial sums): a
	 * margin relative to the sum of the terms' sizes covers that, cancellation included.
	 * Non-negative sources never give less than 0. */
	double margin = 1e-12 * size;
	*vmin = sum_lo - margin;
	*vmax = sum_hi + margin;
	if (!signed_ && *vmin < 0.0)
		*vmin = 0.0;
}

static const struct nb_density_ops emitter_ops = {emitter_eval, emitter_eval_n, emitter_bounds,
						  NULL};

/* ---- construction ---- */

static int make_source(const struct nb_emitter *in, struct source *s, int index,
		       struct nb_error *err)
{
	memset(s, 0, sizeof *s);
	int axes = in->shape == NB_EMITTER_ELLIPSOID ? 3 : 1;
	for (int k = 0; k < axes; k++)
		if (!(in->radius[k] > 0.0) || !isfinite(in->radius[k]))
			return nb_error_set(err, NB_ERR_INVALID,
					    "emitter %d: radius %g must be > 0", index + 1,
					    in->radius[k]);
	if (in->shape != NB_EMITTER_SPHERE && in->shape != NB_EMITTER_ELLIPSOID &&
	    in->shape != NB_EMITTER_CYLINDER)
		return nb_error_set(err, NB_ERR_INVALID, "emitter %d: unknown shape %d", index + 1,
				    (int)in->shape);
	double rad[3];
	for (int k = 0; k < 3; k++) {
		rad[k] = in->radius[axes == 3 ? k : 0];
		s->c[k] = in->center[k];
		s->inv[k] = 1.0 / rad[k];
	}
	s->strength = in->strength;
	s->segment = in->shape == NB_EMITTER_CYLINDER;
	double blo[3], bhi[3];
	for (int k = 0; k < 3; k++) {
		double a = in->center[k], b = s->segment ? in->end[k] : a;
		if (s->segment)
			s->d[k] = in->end[k] - in->center[k];
		blo[k] = fmin(a, b) - rad[k];
		bhi[k] = fmax(a, b) + rad[k];
	}
	double len2 = s->d[0] * s->d[0] + s->d[1] * s->d[1] + s->d[2] * s->d[2];
	s->inv_len2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
	/* Pad the box so a point whose computed r^2 rounds below 1 is surely inside. */
	for (int k = 0; k < 3; k++) {
		double pad = rad[k] * 1e-6 + (fabs(blo[k]) + fabs(bhi[k])) * 1e-12;
		s->lo[k] = blo[k] - pad;
		s->hi[k] = bhi[k] + pad;
	}
	return NB_OK;
}

static int build_grid(struct nb_density_pool *pool, struct emitter_set *e)
{
	double ext[3], vol = 1.0;
	for (int k = 0; k < 3; k++) {
		e->glo[k] = INFINITY;
		e->ghi[k] = -INFINITY;
	}
	for (int i = 0; i < e->n; i++)
		for (int k = 0; k < 3; k++) {
			e->glo[k] = fmin(e->glo[k], e->s[i].lo[k]);
			e->ghi[k] = fmax(e->ghi[k], e->s[i].hi[k]);
		}
	for (int k = 0; k < 3; k++) {
		ext[k] = fmax(e->ghi[k] - e->glo[k], 1e-300);
		vol *= ext[k];
	}
	/* about two sources per cell on average, cells roughly cubic */
	double side = cbrt(vol / (0.5 * e->n));
	size_t ncell = 1;
	for (int k = 0; k < 3; k++) {
		double m = ceil(ext[k] / side);
		e->dim[k] = m < 1.0 ? 1 : m > GRID_MAX_AXIS ? GRID_MAX_AXIS : (int)m;
		e->cell_inv[k] = e->dim[k] / ext[k];
		ncell *= (size_t)e->dim[k];
	}
	e->cells = nb_density_pool_alloc(pool, (ncell + 1) * sizeof *e->cells);
	if (!e->cells)
		return NB_ERR_NOMEM;
	/* two passes: count, then fill in source order (so every cell's list ascends) */
	size_t total = 0;
	for (int pass = 0; pass < 2; pass++) {
		for (int i = 0; i < e->n; i++) {
			const struct source *s = &e->s[i];
			int a[3], b[3];
			for (int k = 0; k < 3; k++) {
				a[k] = cell_of(e, k, s->lo[k]);
				b[k] = cell_of(e, k, s->hi[k]);
			}
			for (int z = a[2]; z <= b[2]; z++)
				for (int y = a[1]; y <= b[1]; y++)
					for (int x = a[0]; x <= b[0]; x++) {
						size_t c = ((size_t)z * e->dim[1] + y) * e->dim[0] + x;
						if (pass == 0)
							e->cells[c + 1]++;
						else
							e->list[e->cells[c]++] = (uint32_t)i;
					}
		}
		if (pass == 0) {
			for (size_t c = 0; c < ncell; c++)
				e->cells[c + 1] += e->cells[c];
			total = e->cells[ncell];
			e->list = nb_density_pool_alloc(pool, (total + 1) * sizeof *e->list);
			if (!e->list)
				return NB_ERR_NOMEM;
		}
	}
	/* the fill pass advanced each start to the next cell's start: shift back */
	for (size_t c = ncell; c > 0; c--)
		e->cells[c] = e->cells[c - 1];
	e->cells[0] = 0;
	e->use_grid = 1;
	return NB_OK;
}

struct nb_density *nb_density_emitters(struct nb_density_pool *pool, const struct nb_emitter *src,
				       int n, struct nb_error *err)
{
	if (n < 1 || !src) {
		nb_error_set(err, NB_ERR_INVALID, "an emitter needs at least one source (got %d)", n);
		return NULL;
	}
	struct emitter_set *e = nb_density_pool_alloc(pool, sizeof *e);
	struct source *s = e ? nb_density_pool_alloc(pool, (size_t)n * sizeof *s) : NULL;
	if (!s) {
		nb_error_set(err, NB_ERR_NOMEM, "out of memory");
		return NULL;
	}
	e->n = n;
	e->s = s;
	for (int i = 0; i < n; i++)
		if (make_source(&src[i], &s[i], i, err) != NB_OK)
			return NULL;
	if (n > GRID_MIN && build_grid(pool, e) != NB_OK) {
		nb_error_set(err, NB_ERR_NOMEM, "out of memory");
		return NULL;
	}
	struct nb_density *d = nb_density_pool_alloc(pool, sizeof *d);
	if (!d) {
		nb_error_set(err, NB_ERR_NOMEM, "out of memory");
		return NULL;
	}
	d->ops = &emitter_ops;
	d->kind = NB_DENSITY_EMITTER;
	d->data = e;
	return d;
}

struct nb_density *nb_density_point_set(struct nb_density_pool *pool, const double *xyz, int n,
					double radius, double strength, struct nb_error *err)
{
	if (n < 1 || !xyz) {
		nb_error_set(err, NB_ERR_INVALID, "a point set needs at least one point (got %d)", n);
		return NULL;
	}
	if (!(radius > 0.0) || !isfinite(radius)) {
		nb_error_set(err, NB_ERR_INVALID, "point set: radius %g must be > 0", radius);
		return NULL;
	}
	struct nb_emitter *src = malloc((size_t)n * sizeof *src);
	if (!src) {
		nb_error_set(err, NB_ERR_NOMEM, "out of memory");
		return NULL;
	}
	for (int i = 0; i < n; i++) {
		src[i] = (struct nb_emitter){.shape = NB_EMITTER_SPHERE, .strength = strength};
		for (int k = 0; k < 3; k++)
			src[i].center[k] = xyz[3 * i + k];
		src[i].radius[0] = radius;
	}
	struct nb_density *d = nb_density_emitters(pool, src, n, err);
	free(src);
	return d;
}
