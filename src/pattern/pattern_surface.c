/* pattern_surface.c: slope, aoi and the facets normal, the patterns that read the
 * intersection (pattern_surface.h; what they compute is in docs/povray-behaviour.md,
 * "Surface patterns"). */
#include "pattern/pattern_surface.h"

#include <math.h>
#include <stdlib.h>

#include "pattern/noise.h"
#include "pattern/pattern_int.h"

#define PI 3.1415926535897932384626

/* ---- slope ---- */

static double axis_of(nb_vec3 v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }

/* +-(i + 1) for the first component that is exactly +-1, else 0: the shortcut POV-Ray takes
 * (the same value as the dot product, without its rounding). */
static int unit_axis(nb_vec3 v)
{
	for (int i = 0; i < 3; i++) {
		double c = axis_of(v, i);
		if (c == 1.0)
			return i + 1;
		if (c == -1.0)
			return -(i + 1);
	}
	return 0;
}

static double along(nb_vec3 v, int axis, nb_vec3 dir)
{
	if (axis > 0)
		return axis_of(v, axis - 1);
	if (axis < 0)
		return -axis_of(v, -axis - 1);
	return nb_v3_dot(v, dir);
}

/* The range as lo and width; an empty one (lo == hi, hi != 0) is none. */
static int range(double lo, double hi, double *out_lo, double *out_w)
{
	if (hi != 0.0 && hi == lo) {
		*out_lo = *out_w = 0.0;
		return 1;
	}
	*out_lo = lo;
	*out_w = hi - lo;
	return 0;
}

int nb_pattern_slope_setup(struct nb_pattern *pat, nb_vec3 dir, double slope_lo, double slope_hi,
			   nb_vec3 alt, double alt_lo, double alt_hi, int point_at,
			   int *empty_slope, int *empty_alt)
{
	typeof(pat->u.slope) *s = &pat->u.slope;
	*empty_slope = range(slope_lo, slope_hi, &s->slope_lo, &s->slope_width);
	*empty_alt = range(alt_lo, alt_hi, &s->alt_lo, &s->alt_width);
	s->point_at = point_at;
	s->dir = dir;
	s->alt = alt;
	s->slope_axis = s->alt_axis = 0;
	if (point_at) {
		s->slope_len = 1.0;
		s->alt_len = 0.0;
		return NB_OK;
	}
	double ls = nb_v3_len(dir), la = nb_v3_len(alt);
	if (ls != 0.0)
		s->dir = nb_v3_scale(dir, 1.0 / ls);
	if (la != 0.0)
		s->alt = nb_v3_scale(alt, 1.0 / la);
	double total = ls + la;
	if (total == 0.0)
		return NB_ERR_INVALID;
	s->slope_len = ls / total;
	s->alt_len = 1.0 - s->slope_len;
	s->slope_axis = unit_axis(s->dir);
	s->alt_axis = unit_axis(s->alt);
	return NB_OK;
}

/* The fraction of v in [0, 1), except that a value just at or above 1 (within `eps`) stays
 * just below 1 instead of wrapping to the bottom of the map. */
static double wrap_unit(double v, int exact_one, double eps)
{
	if (exact_one ? v == 1.0 : (v - 1.0 < eps && v >= 1.0))
		return v - eps;
	return v < 0.0 ? 1.0 + fmod(v, 1.0) : fmod(v, 1.0);
}

static double slope(const struct nb_pattern *pat, nb_vec3 q, const struct nb_pattern_surface *hit)
{
	const typeof(pat->u.slope) *s = &pat->u.slope;
	double v1;
	if (s->point_at)
		v1 = nb_v3_dot(hit->normal, nb_v3_norm(nb_v3_sub(s->dir, hit->point)));
	else
		v1 = along(hit->normal, s->slope_axis, s->dir);
	v1 = v1 > 1.0 ? 1.0 : v1 < -1.0 ? -1.0 : v1;
	v1 = asin(v1) / PI * 2;
	v1 = (v1 + 1.0) * 0.5;
	if (s->slope_width != 0.0)
		v1 = (v1 - s->slope_lo) / s->slope_width;
	if (s->alt_len == 0.0)
		return wrap_unit(v1, 1, NB_PATTERN_EPSILON);

	double v2 = along(q, s->alt_axis, s->alt);
	if (s->alt_width != 0.0)
		v2 = (v2 - s->alt_lo) / s->alt_width;
	return wrap_unit(s->slope_len * v1 + s->alt_len * v2, 0, NB_PATTERN_EPSILON);
}

/* ---- aoi ---- */

static double aoi(const struct nb_pattern_surface *hit)
{
	double c = nb_v3_dot(nb_v3_norm(hit->normal), nb_v3_norm(hit->dir));
	c = c < -1.0 ? -1.0 : c > 1.0 ? 1.0 : c;
	return acos(c) / PI;
}

double nb_pattern_raw_surface(const struct nb_pattern *pat, nb_vec3 q,
			      const struct nb_pattern_surface *s)
{
	switch (pat->kind) {
	case NB_PAT_SLOPE:
		return s ? slope(pat, q, s) : 0.0;
	case NB_PAT_AOI:
		return s ? aoi(s) : 0.0;
	default:
		return nb_pattern_raw(pat, q);
	}
}

nb_vec3 nb_pattern_surface_uv(const struct nb_pattern_surface *s, nb_vec3 p)
{
	double uv[2] = {p.x, p.y};
	if (s && s->uv)
		s->uv(s->hit, uv);
	return nb_v3(uv[0], uv[1], 0.0);
}

/* ---- facets ---- */

/* The random point of the unit cell that holds t (POV-Ray's PickInCube: floor of t less
 * EPSILON, so that points on a cell face belong to the cell below). */
static nb_vec3 pick_in_cube(nb_vec3 t)
{
	double fx = floor(t.x - NB_PATTERN_EPSILON), fy = floor(t.y - NB_PATTERN_EPSILON),
	       fz = floor(t.z - NB_PATTERN_EPSILON);
	unsigned seed = nb_noise_hash3((int)fx, (int)fy, (int)fz);
	return nb_v3(fx + nb_noise_pattern_random(seed), fy + nb_noise_pattern_random(seed + 1),
		     fz + nb_noise_pattern_random(seed + 2));
}

static double metric_dist(nb_vec3 d, double metric)
{
	if (metric == 2.0)
		return d.x * d.x + d.y * d.y + d.z * d.z;
	if (metric == 1.0)
		return d.x + d.y + d.z; /* sic: POV-Ray sums the signed differences */
	return pow(fabs(d.x), metric) + pow(fabs(d.y), metric) + pow(fabs(d.z), metric);
}

/* The 81 random points around one cell, kept per thread for the last cell asked (POV-Ray
 * keeps the same cache): neighbouring pixels mostly fall in the same cell. The cache holds
 * only values computed from the cell, so results never depend on the order of calls. */
struct facets_cells {
	int valid, cx, cy, cz;
	nb_vec3 pt[81];
};
static _Thread_local struct facets_cells facets_cache;

/* The cells of the 5x5x5 block around t's cell that are at most one step of 2 away along
 * one axis (81 of them), in POV-Ray's order (x outer, z inner). */
static const struct facets_cells *cells_around(nb_vec3 t)
{
	struct facets_cells *c = &facets_cache;
	int cx = (int)floor(t.x - NB_PATTERN_EPSILON), cy = (int)floor(t.y - NB_PATTERN_EPSILON),
	    cz = (int)floor(t.z - NB_PATTERN_EPSILON);
	if (c->valid && c->cx == cx && c->cy == cy && c->cz == cz)
		return c;
	int n = 0;
	for (int ax = -2; ax <= 2; ax++)
		for (int ay = -2; ay <= 2; ay++)
			for (int az = -2; az <= 2; az++)
				if ((abs(ax) == 2) + (abs(ay) == 2) + (abs(az) == 2) <= 1)
					c->pt[n++] = pick_in_cube(nb_v3_add(t, nb_v3(ax, ay, az)));
	c->valid = 1;
	c->cx = cx;
	c->cy = cy;
	c->cz = cz;
	return c;
}

nb_vec3 nb_pattern_facets(const struct nb_pattern *pat, nb_vec3 q, nb_vec3 n)
{
	const double coords = pat->u.facets.coords, size = pat->u.facets.size;
	const double metric = pat->u.facets.metric;
	n = nb_v3_norm(n);
	nb_vec3 t = coords != 0.0 ? q : n;
	t = nb_v3_scale(t, size < 1e-6 ? 1e6 : 1.0 / size);

	/* The first nearest wins ties. */
	const struct facets_cells *c = cells_around(t);
	nb_vec3 best = c->pt[0];
	double best_d = metric_dist(nb_v3_sub(best, t), metric);
	for (int i = 1; i < 81; i++) {
		double d = metric_dist(nb_v3_sub(c->pt[i], t), metric);
		if (d < best_d) {
			best = c->pt[i];
			best_d = d;
		}
	}
	if (coords == 0.0)
		return best;
	nb_vec3 pert = nb_noise_dnoise(best);
	double along_n = nb_v3_dot(pert, n);
	pert = nb_v3_sub(pert, nb_v3_scale(n, along_n));
	return nb_v3_madd(n, pert, coords);
}
