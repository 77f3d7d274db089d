/* normal.c: surface normal perturbation as POV-Ray 3.7's Perturb_Normal computes it (normal.cpp):
 * the normal-only patterns with their own formulas (bumps, dents, wrinkles, ripples, waves,
 * quilted), every other pattern by the slope of its value, normal_map and average. */
#include "texture/normal.h"

#include "pattern/pattern_surface.h"

#include <math.h>

#include "pattern/noise.h"
#include "pattern/pattern_surface.h"

/* POV-Ray's EPSILON, for the degenerate frame of a bump map. */
#define NB_BUMP_EPSILON 1.0e-10

/* POV-Ray samples slope normals at the corners of a regular tetrahedron around the point. */
static const nb_vec3 pyramid[4] = {
	{0.942809041, -0.333333333, 0.0},
	{-0.471404521, -0.333333333, 0.816496581},
	{-0.471404521, -0.333333333, -0.816496581},
	{0.0, 1.0, 0.0}
};

/* ---- warping normals ---- */

/* The transpose of t's linear part applied to n: a world normal in t's local space. */
static nb_vec3 transpose_apply(const struct nb_transform *t, nb_vec3 n)
{
	return nb_v3(t->m[0][0] * n.x + t->m[1][0] * n.y + t->m[2][0] * n.z,
		     t->m[0][1] * n.x + t->m[1][1] * n.y + t->m[2][1] * n.z,
		     t->m[0][2] * n.x + t->m[1][2] * n.y + t->m[2][2] * n.z);
}

nb_vec3 nb_normal_warp(const struct nb_pattern *pat, nb_vec3 n, int raw)
{
	if (!raw)
		n = nb_v3_norm(n);
	/* The same order the point goes through (the last warp acts first). */
	for (int i = pat->n_warps - 1; i >= 0; i--)
		if (pat->warps[i].kind == NB_WARP_TRANSFORM)
			n = transpose_apply(&pat->warps[i].u.trans, n);
	return raw ? n : nb_v3_norm(n);
}

nb_vec3 nb_normal_unwarp(const struct nb_pattern *pat, nb_vec3 n, int raw)
{
	if (!raw)
		n = nb_v3_norm(n);
	for (int i = 0; i < pat->n_warps; i++)
		if (pat->warps[i].kind == NB_WARP_TRANSFORM)
			n = nb_transform_normal(&pat->warps[i].u.trans, n);
	return raw ? n : nb_v3_norm(n);
}

/* ---- the normal-only patterns, at pattern-space point q ---- */

static nb_vec3 wrinkles(nb_vec3 q)
{
	nb_vec3 r = nb_v3(0, 0, 0);
	double scale = 1.0;
	for (int i = 0; i < 10; i++, scale *= 2.0) {
		nb_vec3 d = nb_noise_dnoise(nb_v3_scale(q, scale));
		r.x += fabs(d.x / scale);
		r.y += fabs(d.y / scale);
		r.z += fabs(d.z / scale);
	}
	return r;
}

/* Ripples (waves: each source at its own frequency, damped by it) summed as a displacement
 * along the direction from each source: the pattern engine's sources and frequencies
 * (global_settings { number_of_waves }, the pattern's u.number_of_waves, default 10). */
/* sum plus one source's displacement. */
static nb_vec3 ripple_add(nb_vec3 sum, const struct nb_pattern *pat, nb_vec3 q, double amount,
			  int waves, nb_vec3 src, double freq, int n)
{
	nb_vec3 d = nb_v3_sub(q, src);
	double len = nb_v3_len(d);
	if (len == 0.0)
		len = 1.0;
	double scalar;
	if (waves) {
		double index = len * pat->frequency * freq + pat->phase;
		scalar = nb_pattern_cycloidal(index) * amount / freq;
	} else {
		scalar = nb_pattern_cycloidal(len * pat->frequency + pat->phase) * amount;
	}
	return nb_v3_madd(sum, d, scalar / (len * (double)n));
}

static nb_vec3 ripples(const struct nb_pattern *pat, nb_vec3 q, double amount, int waves)
{
	const nb_vec3 *wave_src = nb_pattern_wave_sources();
	const double *wave_freq = nb_pattern_wave_frequencies();
	nb_vec3 sum = nb_v3(0, 0, 0);
	const int n = pat->u.number_of_waves;
	const int table = n < NB_PATTERN_WAVE_TABLE ? n : NB_PATTERN_WAVE_TABLE;
	for (int i = 0; i < table; i++)
		sum = ripple_add(sum, pat, q, amount, waves, wave_src[i], wave_freq[i], n);
	for (int i = table; i < n; i++) {
		nb_vec3 src;
		double freq;
		nb_pattern_wave_at(i, &src, &freq);
		sum = ripple_add(sum, pat, q, amount, waves, src, freq, n);
	}
	return sum;
}

/* The Bezier blend of the quilted pattern, scaled by POV-Ray's 1/sqrt(3/4). */
static double quilt_cubic(double t, double p1, double p2)
{
	double it = 1.0 - t;
	return (t * t * t + 3.0 * t * it * it * p1 + 3.0 * t * t * it * p2) * 1.154700538;
}

static nb_vec3 quilted(const struct nb_pattern *pat, nb_vec3 q)
{
	nb_vec3 v = nb_v3(q.x - floor(q.x) - 0.5, q.y - floor(q.y) - 0.5, q.z - floor(q.z) - 0.5);
	double t = quilt_cubic(nb_v3_len(v), pat->u.quilted.c0, pat->u.quilted.c1);
	return nb_v3_scale(v, t);
}

static int normal_only(enum nb_pattern_kind kind)
{
	switch (kind) {
	case NB_PAT_BUMPS: case NB_PAT_DENTS: case NB_PAT_WRINKLES: case NB_PAT_RIPPLES:
	case NB_PAT_WAVES: case NB_PAT_QUILTED: case NB_PAT_AVERAGE: case NB_PAT_FACETS:
		return 1;
	default:
		return 0;
	}
}

/* ---- bump_map (POV-Ray's bump_map in imageutil.cpp) ---- */

static double greyscale(struct nb_color c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }

static double wrap_to(double v, double size)
{
	if (v < 0.0)
		return v + size;
	return v >= size ? v - size : v;
}

/* The normal of the triangle through the heights of the pixel at q and of its neighbours
 * one pixel left-down and right-down, turned into the frame of `n` (y along n). The heights
 * are the pixels' greyscale, or with use_index on a palette image their palette indices
 * (POV-Ray's default is use_color). */
static nb_vec3 bump_map(const struct nb_normal *nm, nb_vec3 q, nb_vec3 n)
{
	/* Heights are the file's values: POV-Ray 3.7 does not gamma-decode bump maps (measured:
	 * an RGB PNG matches povray only undecoded). */
	struct nb_image_map linear = *nm->image;
	linear.gamma = 1.0f;
	const struct nb_image_map *im = &linear;
	double x, y;
	if (!nb_image_map_locate(im, q, &x, &y))
		return n;
	const double w = im->image->width, h = im->image->height;
	double x2 = wrap_to(x - 1.0, w), y2 = wrap_to(y + 1.0, h), x3 = wrap_to(x2 + 2.0, w);
	double g1, g2, g3;
	int i1 = -1, i2 = -1, i3 = -1;
	if (nm->bump_use_index) {
		i1 = nb_image_map_sample_index(im, x, y);
		i2 = nb_image_map_sample_index(im, x2, y2);
		i3 = nb_image_map_sample_index(im, x3, y2);
	}
	if (i1 >= 0 && i2 >= 0 && i3 >= 0) {
		/* use_index on a palette image: the heights are the indices themselves. */
		g1 = i1;
		g2 = i2;
		g3 = i3;
	} else {
		g1 = greyscale(nb_image_map_sample(im, x, y));
		g2 = greyscale(nb_image_map_sample(im, x2, y2));
		g3 = greyscale(nb_image_map_sample(im, x3, y2));
	}
	nb_vec3 p1 = nb_v3(0, nm->amount * g1, 0), p2 = nb_v3(-1, nm->amount * g2, 1),
		p3 = nb_v3(1, nm->amount * g3, 1);
	nb_vec3 b = nb_v3_norm(nb_v3_cross(nb_v3_sub(p3, p2), nb_v3_sub(p1, p2)));

	nb_vec3 yp = n, xp = nb_v3_cross(n, nb_v3(0, 1, 0));
	double len = nb_v3_len(xp);
	if (len < NB_BUMP_EPSILON) {
		yp = fabs(n.y - 1.0) < NB_BUMP_EPSILON ? nb_v3(0, 1, 0) : nb_v3(0, -1, 0);
		xp = nb_v3(1, 0, 0);
		len = 1.0;
	}
	xp = nb_v3_scale(xp, 1.0 / len);
	nb_vec3 zp = nb_v3_norm(nb_v3_cross(xp, yp));
	return nb_v3_sub(nb_v3_add(nb_v3_scale(xp, b.x), nb_v3_scale(yp, b.y)), nb_v3_scale(zp, b.z));
}

/* ---- slope normals ---- */

/* POV-Ray's Hermite cubic between slope_map entries (height, slope). */
static double hermite(double t, const double *a, const double *b)
{
	double tt = t * t, ttt = tt * t;
	return ttt * (a[1] + b[1] + 2.0 * (a[0] - b[0])) -
	       tt * (2.0 * a[1] + b[1] + 3.0 * (a[0] - b[0])) + t * a[1] + a[0];
}

static double slope_value(const struct nb_map *map, double v)
{
	if (!map || map->kind != NB_MAP_SLOPE || map->n <= 0)
		return v;
	struct nb_map_pick k = nb_map_search(map, v);
	if (k.prev == k.cur)
		return map->entries[k.cur].slope[0];
	return hermite(k.w_cur, map->entries[k.prev].slope, map->entries[k.cur].slope);
}

static double pattern_value(const struct nb_pattern *pat, nb_vec3 q)
{
	return nb_pattern_wave(pat, nb_pattern_raw(pat, q));
}

/* ---- Perturb_Normal ---- */

static nb_vec3 perturb(const struct nb_normal *nm, nb_vec3 n, nb_vec3 p);

static nb_vec3 blend_normal_map(const struct nb_normal *nm, nb_vec3 n, nb_vec3 p)
{
	const struct nb_pattern *pat = &nm->pattern;
	const struct nb_map *map = nm->map;
	nb_vec3 q = nb_pattern_warp(pat, p);
	struct nb_map_pick k = nb_map_search(map, pattern_value(pat, q));
	nb_vec3 base = nb_normal_warp(pat, n, nm->no_bump_scale);
	nb_vec3 r = perturb(map->entries[k.cur].normal, base, q);
	if (k.prev != k.cur) {
		nb_vec3 a = perturb(map->entries[k.prev].normal, base, q);
		r = nb_v3_add(nb_v3_scale(a, k.w_prev), nb_v3_scale(r, k.w_cur));
	}
	return nb_v3_norm(nb_normal_unwarp(pat, r, nm->no_bump_scale));
}

static nb_vec3 average_normals(const struct nb_map *map, nb_vec3 n, nb_vec3 q)
{
	nb_vec3 sum = nb_v3(0, 0, 0);
	float total = 0.0f;
	for (int i = 0; map && i < map->n; i++) {
		nb_vec3 v = perturb(map->entries[i].normal, n, q);
		sum = nb_v3_madd(sum, v, (double)map->entries[i].value);
		total += map->entries[i].value;
	}
	return total != 0.0f ? nb_v3_scale(sum, 1.0 / (double)total) : n;
}

/* A block pattern's list whose entries are all empty normals (`normal { checker 1.6 }`
 * written without entries) is no list: POV-Ray then perturbs by the pattern's slope
 * (measured: checker, hexagon and brick normals without entries match slope normals). */
static int has_entries(const struct nb_map *map)
{
	for (int i = 0; i < map->n; i++) {
		const struct nb_normal *e = map->entries[i].normal;
		if (e && (e->pattern.kind != NB_PAT_NONE || e->is_bump_map))
			return 1;
	}
	return 0;
}

static nb_vec3 perturb(const struct nb_normal *nm, nb_vec3 n, nb_vec3 p)
{
	if (!nm)
		return n;
	const struct nb_pattern *pat = &nm->pattern;
	const int raw = nm->no_bump_scale;
	if (nm->map && nm->map->kind == NB_MAP_NORMAL && nm->map->n > 0 &&
	    pat->kind != NB_PAT_AVERAGE && has_entries(nm->map))
		return blend_normal_map(nm, n, p);

	nb_vec3 w = nb_normal_warp(pat, n, raw);
	nb_vec3 q = nb_pattern_warp(pat, p);
	const double amount = nm->amount;
	if (nm->is_bump_map)
		return nb_normal_unwarp(pat, nm->image ? bump_map(nm, q, w) : w, raw);
	if (normal_only(pat->kind)) {
		switch (pat->kind) {
		case NB_PAT_BUMPS:
			w = nb_v3_madd(w, nb_noise_dnoise(q), amount);
			break;
		case NB_PAT_DENTS: {
			double k = nb_noise_eval(pat->noise_generator, q);
			w = nb_v3_madd(w, nb_noise_dnoise(q), k * k * k * amount);
			break;
		}
		case NB_PAT_WRINKLES:
			w = nb_v3_madd(w, wrinkles(q), amount);
			break;
		case NB_PAT_RIPPLES:
		case NB_PAT_WAVES:
			w = nb_v3_add(w, ripples(pat, q, amount, pat->kind == NB_PAT_WAVES));
			break;
		case NB_PAT_QUILTED:
			w = nb_v3_madd(w, quilted(pat, q), amount);
			break;
		case NB_PAT_FACETS: /* pattern/pattern_surface.c; no amount */
			w = nb_pattern_facets(pat, q, w);
			break;
		default: /* average */
			w = average_normals(nm->map, w, q);
			break;
		}
		return nb_normal_unwarp(pat, w, raw);
	}

	/* The slope of the pattern from four samples; POV-Ray's fudge factor -5 keeps the
	 * strength comparable with bumps, and scaling by 0.02/accuracy keeps it independent of
	 * the sampling distance. */
	const double acc = nm->accuracy > 0.0f ? nm->accuracy : 0.02;
	const double k = amount * -5.0 * (0.02 / acc);
	const struct nb_map *slope = nm->map && nm->map->kind == NB_MAP_SLOPE ? nm->map : NULL;
	for (int i = 0; i < 4; i++) {
		nb_vec3 p1 = nb_v3_madd(q, pyramid[i], acc);
		double v = slope_value(slope, pattern_value(pat, p1));
		w = nb_v3_madd(w, pyramid[i], v * k);
	}
	return nb_normal_unwarp(pat, w, raw);
}

nb_vec3 nb_normal_perturb(const struct nb_normal *nm, nb_vec3 n, nb_vec3 p)
{
	return perturb(nm, n, p);
}
