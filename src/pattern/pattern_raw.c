/* pattern_raw.c: the raw value of every pattern kind at a warped point (docs/povray-media.md 4.5),
 * each computed as POV-Ray 3.7's Evaluate function computes it, operation for operation,
 * so the results agree to the last bits and survive frequency and wave shaping. */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "pattern/pattern_int.h"

#define TWO_PI 6.283185307179586476925286766559
/* For the patterns with loops or many temporaries: kept out of nb_pattern_raw, whose
 * switch then needs no registers saved and reaches each of them by a jump. */
#define NOINLINE __attribute__((noinline))

/* POV-Ray's FLOOR: unlike floor(), a negative integer maps to the integer below it. */
static double pov_floor(double x)
{
	return x >= 0.0 ? floor(x) : (0.0 - floor(0.0 - x) - 1.0);
}

/* max(0, 1 - d) with POV-Ray's odd rule that a negative distance gives 1. */
static double clip_density(double d)
{
	if (d < 0.0)
		return 1.0;
	if (d > 1.0)
		return 0.0;
	return 1.0 - d;
}

static double len3(nb_vec3 p)
{
	return sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
}

/* ---- noise family ---- */

static int original_gen(int gen)
{
	return gen != NB_NOISE_RANGE_CORRECTED && gen != NB_NOISE_PERLIN;
}

/* The octave scales of granite (on 4p) and wrinkles (on p): doubling, from 1. */
static const double octave_scale[10] = {1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0, 512.0};

static NOINLINE double granite(int gen, nb_vec3 p)
{
	/* 4p * freq is POV-Ray's (p * 4) * freq; the six octaves are independent, so they are
	 * evaluated as one batch. */
	double n[6], noise = 0.0;
	nb_noise_eval_scaled(gen, nb_v3(p.x * 4.0, p.y * 4.0, p.z * 4.0), 6, octave_scale, n);
	for (int i = 0; i < 6; i++) {
		double t;
		if (original_gen(gen)) {
			t = fabs(0.5 - n[i]);
		} else {
			t = fabs(1.0 - 2.0 * n[i]);
			if (t > 0.5)
				t = 0.5;
		}
		noise += t / octave_scale[i];
	}
	return noise;
}

static double wrinkle_term(int gen, double n)
{
	return original_gen(gen) ? n : fmin(fmax(n * 2.0 - 0.5, 0.0), 1.0);
}

static NOINLINE double wrinkles(int gen, nb_vec3 p)
{
	/* Octave i at p * 2^i (p * 1.0 is p) with weight 2^-i, as POV-Ray's running products. */
	double n[10], omega = 0.5;
	nb_noise_eval_scaled(gen, p, 10, octave_scale, n);
	double value = wrinkle_term(gen, n[0]);
	for (int i = 1; i < 10; i++) {
		value += omega * wrinkle_term(gen, n[i]);
		omega *= 0.5;
	}
	return value / 2.0;
}

static NOINLINE double agate(const struct nb_pattern *pat, nb_vec3 p)
{
	double turb = pat->u.agate_turb *
		      nb_noise_turbulence(pat->noise_generator, p, &pat->turb_params);
	double v = 0.5 * (nb_pattern_cycloidal(1.3 * turb + 1.1 * p.z) + 1.0);
	if (v < 0.0)
		return 0.0;
	return pow(fmin(1.0, v), 0.77);
}

static NOINLINE double marble(const struct nb_pattern *pat, nb_vec3 p)
{
	double t = 0.0;
	if (pat->has_turb)
		t = pat->turb.x * nb_noise_turbulence(pat->noise_generator, p, &pat->turb_params);
	return p.x + t;
}

static NOINLINE double wood(const struct nb_pattern *pat, nb_vec3 p)
{
	double x = 0.0, y = 0.0;
	if (pat->has_turb) {
		nb_vec3 d = nb_noise_dturbulence(p, &pat->turb_params);
		x = nb_pattern_cycloidal((p.x + d.x) * pat->turb.x);
		y = nb_pattern_cycloidal((p.y + d.y) * pat->turb.y);
	}
	x += p.x;
	y += p.y;
	return sqrt(x * x + y * y + 0.0 * 0.0);
}

/* ---- geometric ---- */

static NOINLINE double gradient(const struct nb_pattern *pat, nb_vec3 p)
{
	nb_vec3 g = pat->u.gradient;
	double l = len3(g);
	if (l > 0.0)
		g = nb_v3(g.x / l, g.y / l, g.z / l);
	double r = p.x * g.x + p.y * g.y + p.z * g.z;
	return r > 1.0 ? fmod(r, 1.0) : r;
}

static NOINLINE double radial(nb_vec3 p)
{
	if (fabs(p.x) < 0.001 && fabs(p.z) < 0.001)
		return 0.25;
	return 0.25 + (atan2(p.x, p.z) + M_PI) / TWO_PI;
}

/* The spiral's turbulence term: the classic turbulence amount times the scalar
 * turbulence, added on top of the displacement the point already had. */
static double spiral_turb(const struct nb_pattern *pat, nb_vec3 p)
{
	if (!pat->has_turb)
		return 0.0;
	return pat->turb.x * nb_noise_turbulence(pat->noise_generator, p, &pat->turb_params);
}

static double spiral_angle(double x, double y, double rad)
{
	if (rad == 0.0)
		return 0.0;
	return x < 0.0 ? 3.0 * M_PI_2 - asin(y / rad) : M_PI_2 + asin(y / rad);
}

static NOINLINE double spiral1(const struct nb_pattern *pat, nb_vec3 p)
{
	double t = spiral_turb(pat, p);
	double rad = sqrt(p.x * p.x + p.y * p.y);
	double phi = spiral_angle(p.x, p.y, rad);
	return p.z + rad + (double)pat->u.arms * phi / TWO_PI + t;
}

static NOINLINE double spiral2(const struct nb_pattern *pat, nb_vec3 p)
{
	double t = spiral_turb(pat, p);
	double rad = sqrt(p.x * p.x + p.y * p.y);
	double phi = spiral_angle(p.x, p.y, rad);
	t = nb_pattern_triangle(p.z + rad + (double)pat->u.arms * phi / TWO_PI + t);
	return nb_pattern_triangle(rad) + t;
}

/* One source's term of ripples (freq 0) or waves. */
static inline double wave_term(const struct nb_pattern *pat, nb_vec3 p, nb_vec3 src, double freq)
{
	double len = len3(nb_v3_sub(p, src));
	if (len == 0.0)
		len = 1.0;
	if (freq == 0.0)
		return nb_pattern_cycloidal(len * pat->frequency + pat->phase);
	return nb_pattern_cycloidal(len * pat->frequency * freq + pat->phase) / freq;
}

/* The sum of the terms of the pattern's number_of_waves sources (the table's, then any past
 * it); *n their number. */
static double wave_sum(const struct nb_pattern *pat, nb_vec3 p, int waves, int *n)
{
	const nb_vec3 *src = nb_pattern_wave_sources();
	const double *fr = nb_pattern_wave_frequencies();
	*n = pat->u.number_of_waves > 0 ? pat->u.number_of_waves : 10;
	const int table = *n < NB_PATTERN_WAVE_TABLE ? *n : NB_PATTERN_WAVE_TABLE;
	double scalar = 0.0;
	for (int i = 0; i < table; i++)
		scalar += wave_term(pat, p, src[i], waves ? fr[i] : 0.0);
	for (int i = table; i < *n; i++) {
		nb_vec3 s;
		double f;
		nb_pattern_wave_at(i, &s, &f);
		scalar += wave_term(pat, p, s, waves ? f : 0.0);
	}
	return scalar;
}

static NOINLINE double ripples(const struct nb_pattern *pat, nb_vec3 p)
{
	int n;
	double scalar = wave_sum(pat, p, 0, &n);
	return 0.5 * (1.0 + (scalar / (double)n));
}

static NOINLINE double waves(const struct nb_pattern *pat, nb_vec3 p)
{
	int n;
	double scalar = wave_sum(pat, p, 1, &n);
	return 0.2 * (2.5 + (scalar / (double)n));
}

static NOINLINE double quilted(const struct nb_pattern *pat, nb_vec3 p)
{
	nb_vec3 v = nb_v3(p.x - pov_floor(p.x) - 0.5, p.y - pov_floor(p.y) - 0.5,
			  p.z - pov_floor(p.z) - 0.5);
	double t = len3(v), c0 = pat->u.quilted.c0, c1 = pat->u.quilted.c1;
	double it = 1 - t, it2 = it * it, t2 = t * t, t3 = t * t2;
	t = (t3 + 3.0 * t * it2 * c0 + 3.0 * t2 * it * c1) * 1.154700538;
	v = nb_v3_scale(v, t);
	return (fabs(v.x) + fabs(v.y) + fabs(v.z)) / 3.0;
}

/* ---- cellular ---- */

static NOINLINE double cells(nb_vec3 p)
{
	unsigned h = nb_noise_hash3(nb_noise_cell(p.x + NB_PATTERN_EPSILON),
				    nb_noise_cell(p.y + NB_PATTERN_EPSILON),
				    nb_noise_cell(p.z + NB_PATTERN_EPSILON));
	return fmin(nb_noise_pattern_random(h), 1.0);
}

/* The 81 cells crackle searches, in POV-Ray's order (the order decides ties). */
static int crackle_cells[81][3];
/* The same cells split into the 27 of the 3x3x3 block and the 54 outer ones, each outer
 * cell with its offsets + 2 (indices into per-axis gap tables) and the axis along which it
 * lies two cells out. */
static unsigned char crackle_inner[27];
static unsigned char crackle_outer[54][5];
/* nb_noise_cell_tables' tables, fetched once with the cells: they never move, and
 * fetching them per point cost a call and a once-check. */
static const unsigned short *crackle_hash;
static const double *crackle_pr;
static pthread_once_t crackle_once = PTHREAD_ONCE_INIT;
/* Set once the tables above are built, so that each point costs one load, not a call. */
static _Atomic int crackle_ready;

static void build_crackle_cells(void)
{
	int k = 0, n_in = 0, n_out = 0;
	for (int x = -2; x <= 2; x++)
		for (int y = -2; y <= 2; y++)
			for (int z = -2; z <= 2; z++)
				if ((abs(x) == 2) + (abs(y) == 2) + (abs(z) == 2) <= 1) {
					crackle_cells[k][0] = x;
					crackle_cells[k][1] = y;
					crackle_cells[k][2] = z;
					if (abs(x) == 2 || abs(y) == 2 || abs(z) == 2) {
						unsigned char *o = crackle_outer[n_out++];
						o[0] = (unsigned char)k;
						o[1] = (unsigned char)(x + 2);
						o[2] = (unsigned char)(y + 2);
						o[3] = (unsigned char)(z + 2);
						o[4] = abs(x) == 2 ? 0 : abs(y) == 2 ? 1 : 2;
					}
					k++;
				}
	/* The inner cells shell by shell (own cell, faces, edges, corners): the nearer shells
	 * usually hold the three nearest nuclei, and once they are found the rest are
	 * skipped two at a time. The order of the inner cells never changes a result. */
	for (int shell = 0; shell <= 3; shell++)
		for (int i = 0; i < 81; i++) {
			const int *o = crackle_cells[i];
			if (abs(o[0]) < 2 && abs(o[1]) < 2 && abs(o[2]) < 2 &&
			    (o[0] != 0) + (o[1] != 0) + (o[2] != 0) == shell)
				crackle_inner[n_in++] = (unsigned char)i;
		}
	nb_noise_cell_tables(&crackle_hash, &crackle_pr);
	atomic_store_explicit(&crackle_ready, 1, memory_order_release);
}

static double crackle_dist(nb_vec3 d, double metric)
{
	if (metric == 2.0)
		return d.x * d.x + d.y * d.y + d.z * d.z;
	if (metric == 1.0)
		return fabs(d.x) + fabs(d.y) + fabs(d.z);
	return pow(fabs(d.x), metric) + pow(fabs(d.y), metric) + pow(fabs(d.z), metric);
}

static double crackle_root(double s, double metric)
{
	if (metric == 2.0)
		return sqrt(s);
	if (metric == 1.0)
		return s;
	return pow(s, 1.0 / metric);
}

/* The gap along one axis between coordinate v and the cell c + o (o in -2..2), where c is
 * v's own cell: 0 for o = 0. The nucleus of that cell lies at least this far from v along
 * the axis, and computing both the same way keeps the gap a lower bound after rounding
 * (the nucleus is c + o + PR with 0 <= PR < 1, and subtraction rounds monotonically). */
static double crackle_gap(double v, int c, int o)
{
	double d = o > 0 ? (double)(c + o) - v : o < 0 ? v - (double)(c + o + 1) : 0.0;
	return d > 0.0 ? d : 0.0;
}

/* The nucleus (feature point) of cell (x, y, z). */
static nb_vec3 crackle_nucleus(int x, int y, int z)
{
	const unsigned short *h = crackle_hash;
	const double *pr = crackle_pr;
	unsigned seed = h[h[h[x & 0xFFF] ^ (y & 0xFFF)] ^ (z & 0xFFF)];
	return nb_v3(x + pr[seed], y + pr[seed + 1], z + pr[seed + 2]);
}

/* The nuclei of the 27 cells of the 3x3x3 block around a cell, kept per thread in a small
 * direct-mapped cache: the points a ray samples fall in the same cells many times in a row
 * (POV-Ray keeps a per-thread cache of cells for the same reason), and several crackle
 * densities (one per medium) take turns. The cache holds only values computed from the
 * cell, so results never depend on what a thread evaluated before. The coordinates are
 * stored axis by axis, in crackle_inner's order, padded to an even count with a nucleus at
 * infinity (never among the three nearest) so that two are measured at a time. */
#define CRACKLE_CACHE 32
#define CRACKLE_INNER 28
struct crackle_block {
	_Alignas(16) double x[CRACKLE_INNER];
	_Alignas(16) double y[CRACKLE_INNER];
	_Alignas(16) double z[CRACKLE_INNER];
	int valid, fx, fy, fz;
};
static _Thread_local struct crackle_block crackle_cache[CRACKLE_CACHE];

static const struct crackle_block *crackle_block_nuclei(int fx, int fy, int fz)
{
	unsigned slot = ((unsigned)fx * 73856093u ^ (unsigned)fy * 19349663u ^
			 (unsigned)fz * 83492791u) % CRACKLE_CACHE;
	struct crackle_block *b = &crackle_cache[slot];
	if (b->valid && b->fx == fx && b->fy == fy && b->fz == fz)
		return b;
	for (int k = 0; k < 27; k++) {
		const int *o = crackle_cells[crackle_inner[k]];
		nb_vec3 q = crackle_nucleus(fx + o[0], fy + o[1], fz + o[2]);
		b->x[k] = q.x;
		b->y[k] = q.y;
		b->z[k] = q.z;
	}
	b->x[27] = b->y[27] = b->z[27] = INFINITY;
	b->fx = fx;
	b->fy = fy;
	b->fz = fz;
	b->valid = 1;
	return b;
}

/* The three smallest of the values fed to it, kept sorted (duplicates count; a NaN is
 * never smaller, so it is dropped). */
static void keep3(double m[3], double v)
{
	if (v < m[2]) {
		if (v < m[1]) {
			m[2] = m[1];
			if (v < m[0]) {
				m[1] = m[0];
				m[0] = v;
			} else {
				m[1] = v;
			}
		} else {
			m[2] = v;
		}
	}
}

#ifdef __SSE2__
/* Two lanes of keep3 without branches: v goes down the sorted m0 <= m1 <= m2, each step
 * keeping the smaller (minpd: v < m ? v : m) and passing the larger on (maxpd: m > v ?
 * m : v). Only values move, so each lane ends with the three smallest of its values as
 * keep3 would keep them; a NaN is passed on to the end and dropped, as keep3 drops it. */
static void keep3_x2(__m128d *m0, __m128d *m1, __m128d *m2, __m128d v)
{
	__m128d hi = _mm_max_pd(*m0, v);
	*m0 = _mm_min_pd(v, *m0);
	v = hi;
	hi = _mm_max_pd(*m1, v);
	*m1 = _mm_min_pd(v, *m1);
	*m2 = _mm_min_pd(hi, *m2);
}
#endif

#ifdef __SSE2__
/* The distances (metric 1 if l1, else 2) from p to nuclei k and k + 1 of block b. */
static inline __attribute__((always_inline)) __m128d crackle_dist_x2(const struct crackle_block *b,
								     int k, __m128d px,
								     __m128d py, __m128d pz,
								     const int l1)
{
	__m128d dx = _mm_sub_pd(_mm_load_pd(b->x + k), px);
	__m128d dy = _mm_sub_pd(_mm_load_pd(b->y + k), py);
	__m128d dz = _mm_sub_pd(_mm_load_pd(b->z + k), pz);
	if (l1) {
		const __m128d sign = _mm_set1_pd(-0.0);
		return _mm_add_pd(_mm_add_pd(_mm_andnot_pd(sign, dx), _mm_andnot_pd(sign, dy)),
				  _mm_andnot_pd(sign, dz));
	}
	return _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
}
#endif

/* The inner nuclei measured two lanes at a time before the lanes are merged: the own cell,
 * the six face neighbours and one edge neighbour, which usually hold the three nearest. */
#define CRACKLE_HEAD 8

/* The three smallest distances (metric 1 if l1, else 2, before any root) from p to the 27
 * nuclei of block b, sorted, in m. Always inlined with l1 a constant, so that the loop
 * does not test the metric. */
static inline __attribute__((always_inline)) void crackle_inner_3(const struct crackle_block *b,
								  nb_vec3 p, const int l1,
								  double m[3])
{
#ifdef __SSE2__
	const __m128d px = _mm_set1_pd(p.x), py = _mm_set1_pd(p.y), pz = _mm_set1_pd(p.z);
	__m128d m0 = _mm_set1_pd(INFINITY), m1 = m0, m2 = m0;
	for (int k = 0; k < CRACKLE_HEAD; k += 2)
		keep3_x2(&m0, &m1, &m2, crackle_dist_x2(b, k, px, py, pz, l1));
	/* Lane 0 holds the three smallest of the even nuclei, lane 1 of the odd ones; the three
	 * smallest of both are among these six. */
	_mm_storel_pd(&m[0], m0);
	_mm_storel_pd(&m[1], m1);
	_mm_storel_pd(&m[2], m2);
	double t;
	_mm_storeh_pd(&t, m0);
	keep3(m, t);
	_mm_storeh_pd(&t, m1);
	keep3(m, t);
	_mm_storeh_pd(&t, m2);
	keep3(m, t);
	/* The rest are measured two at a time and inserted only where below the third
	 * distance so far (keep3 would leave m as it is for the others). */
	__m128d third = _mm_set1_pd(m[2]);
	for (int k = CRACKLE_HEAD; k < CRACKLE_INNER; k += 2) {
		__m128d d = crackle_dist_x2(b, k, px, py, pz, l1);
		int below = _mm_movemask_pd(_mm_cmplt_pd(d, third));
		if (!below)
			continue;
		if (below & 1)
			keep3(m, _mm_cvtsd_f64(d));
		if (below & 2)
			keep3(m, _mm_cvtsd_f64(_mm_unpackhi_pd(d, d)));
		third = _mm_set1_pd(m[2]);
	}
#else
	m[0] = m[1] = m[2] = INFINITY;
	for (int k = 0; k < 27; k++) {
		double dx = b->x[k] - p.x, dy = b->y[k] - p.y, dz = b->z[k] - p.z;
		keep3(m, l1 ? fabs(dx) + fabs(dy) + fabs(dz) : dx * dx + dy * dy + dz * dz);
	}
#endif
}

/* POV-Ray's crackle looks at 81 cells around the point and keeps the three nearest nuclei.
 * For metrics 1 and 2 without `solid`, the 27 cells of the 3x3x3 block are measured first;
 * each of the other 54 is skipped when the gap between the point and the cell already
 * exceeds the third smallest distance found so far, since no point of that cell can then be
 * among the three nearest. The three distances are exactly POV-Ray's (the three smallest of
 * the same values, whatever the order). `solid` and other metrics measure every cell in
 * POV-Ray's order, which decides the nearest nucleus when distances tie. */
static inline __attribute__((always_inline)) void crackle_fast(nb_vec3 p, int fx, int fy,
							       int fz, const int l1, double m[3])
{
	crackle_inner_3(crackle_block_nuclei(fx, fy, fz), p, l1, m);
	const double v[3] = {p.x, p.y, p.z};
	const int c[3] = {fx, fy, fz};
	/* The outer cells lie in six slabs (offset -2 or +2 along one axis); a slab whose gap
	 * along that axis alone exceeds the third distance holds no candidate (the other two
	 * gaps only add). Most points stop here, so the other gaps wait. */
	double lo[3], hi[3];
	for (int a = 0; a < 3; a++) {
		double dl = crackle_gap(v[a], c[a], -2), dh = crackle_gap(v[a], c[a], 2);
		lo[a] = l1 ? dl : dl * dl;
		hi[a] = l1 ? dh : dh * dh;
	}
	if (lo[0] > m[2] && hi[0] > m[2] && lo[1] > m[2] && hi[1] > m[2] && lo[2] > m[2] &&
	    hi[2] > m[2])
		return;
	double g[3][5]; /* per axis, the gap to the cells at offsets -2..2 */
	int slab_far[3][2];
	for (int a = 0; a < 3; a++) {
		g[a][0] = lo[a];
		g[a][4] = hi[a];
		slab_far[a][0] = lo[a] > m[2];
		slab_far[a][1] = hi[a] > m[2];
		for (int o = -1; o <= 1; o++) {
			double d = crackle_gap(v[a], c[a], o);
			g[a][o + 2] = l1 ? d : d * d;
		}
	}
	for (int k = 0; k < 54; k++) {
		const unsigned char *o = crackle_outer[k];
		int a = o[4];
		if (slab_far[a][o[a + 1] == 4])
			continue;
		if (g[0][o[1]] + g[1][o[2]] + g[2][o[3]] > m[2])
			continue;
		nb_vec3 q = crackle_nucleus(fx + o[1] - 2, fy + o[2] - 2, fz + o[3] - 2);
		double dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
		keep3(m, l1 ? fabs(dx) + fabs(dy) + fabs(dz) : dx * dx + dy * dy + dz * dz);
	}
}

static NOINLINE double crackle(const struct nb_pattern *pat, nb_vec3 p)
{
	double metric = pat->u.crackle.metric, off = pat->u.crackle.offset;
	int fx = nb_noise_cell(p.x - NB_PATTERN_EPSILON), fy = nb_noise_cell(p.y - NB_PATTERN_EPSILON);
	int fz = nb_noise_cell(p.z - NB_PATTERN_EPSILON);
	double m1, m2, m3, t;
	nb_vec3 nearest = p;
	if (!atomic_load_explicit(&crackle_ready, memory_order_acquire))
		pthread_once(&crackle_once, build_crackle_cells);

	if (!pat->u.crackle.solid && (metric == 2.0 || metric == 1.0)) {
		double m[3];
		if (metric == 1.0)
			crackle_fast(p, fx, fy, fz, 1, m);
		else
			crackle_fast(p, fx, fy, fz, 0, m);
		m1 = m[0];
		m2 = m[1];
		m3 = m[2];
	} else {
		nb_vec3 nuc[81];
		for (int i = 0; i < 81; i++)
			nuc[i] = crackle_nucleus(fx + crackle_cells[i][0], fy + crackle_cells[i][1],
						 fz + crackle_cells[i][2]);
		int best = 0;
		m1 = crackle_dist(nb_v3_sub(nuc[0], p), metric);
		m2 = crackle_dist(nb_v3_sub(nuc[1], p), metric);
		m3 = crackle_dist(nb_v3_sub(nuc[2], p), metric);
		/* POV-Ray's three-element sort, kept as it is: it decides which nucleus `solid`
		 * takes when distances tie. */
		if (m2 < m1) {
			t = m1; m1 = m2; m2 = t;
			best = 1;
		}
		if (m3 < m1) {
			t = m1; m1 = m3; m3 = t;
			best = 2;
		}
		if (m3 < m2) {
			t = m2; m2 = m3; m3 = t;
		}
		for (int i = 3; i < 81; i++) {
			double s = crackle_dist(nb_v3_sub(nuc[i], p), metric);
			if (s < m1) {
				m3 = m2;
				m2 = m1;
				m1 = s;
				best = i;
			} else if (s < m2) {
				m3 = m2;
				m2 = s;
			} else if (s < m3) {
				m3 = s;
			}
		}
		nearest = nuc[best];
	}
	if (off != 0.0) {
		double o = metric == 2.0 ? off * off : metric == 1.0 ? off : pow(off, metric);
		m1 += o;
		m2 += o;
		m3 += o;
	}
	nb_vec3 f = pat->u.crackle.form;
	if (pat->u.crackle.solid)
		t = nb_noise_eval(pat->noise_generator, nearest);
	else
		t = f.x * crackle_root(m1, metric) + f.y * crackle_root(m2, metric) +
		    f.z * crackle_root(m3, metric);
	return t > 1.0 ? 1.0 : t > 0.0 ? t : 0.0;
}

/* ---- block patterns ---- */

static double checker(nb_vec3 p)
{
	int v = nb_noise_cell(floor(p.x + NB_PATTERN_EPSILON) + floor(p.y + NB_PATTERN_EPSILON) +
			      floor(p.z + NB_PATTERN_EPSILON));
	return (v & 1) ? 1.0 : 0.0;
}

/* The fraction of v with POV-Ray's truncation (negative fractions move up by one). */
static double brick_frac(double v)
{
	v -= (double)(int)v;
	return v < 0.0 ? v + 1.0 : v;
}

static NOINLINE double brick(const struct nb_pattern *pat, nb_vec3 p)
{
	double mortar = pat->u.brick.mortar, fudge = NB_PATTERN_EPSILON + mortar;
	double x = p.x + fudge, y = p.y + fudge, z = p.z + fudge;
	nb_vec3 s = pat->u.brick.size;
	double mw = mortar / s.x, mh = mortar / s.y, md = mortar / s.z;
	if (brick_frac(y / s.y) <= mh)
		return 0.0;
	double by = brick_frac((y / s.y) * 0.5);
	if (brick_frac(x / s.x) <= mw && by <= 0.5)
		return 0.0;
	if (brick_frac((x / s.x) + 0.5) <= mw && by > 0.5)
		return 0.0;
	if (brick_frac(z / s.z) <= md && by > 0.5)
		return 0.0;
	if (brick_frac((z / s.z) + 0.5) <= md && by <= 0.5)
		return 0.0;
	return 1.0;
}

static NOINLINE double hexagon(nb_vec3 p)
{
	/* Which of the three hexagons a cell of the 6x6 grid belongs to: rows are xm, columns
	 * zm; for the diagonal cells (xm 1 and 4) the two halves are told apart below. */
	static const signed char plain[6][6] = {
		{0, 1, 1, 2, 2, 0}, {-1, -1, -1, -1, -1, -1}, {2, 2, 0, 0, 1, 1},
		{2, 2, 0, 0, 1, 1}, {-1, -1, -1, -1, -1, -1}, {0, 1, 1, 2, 2, 0}};
	static const signed char below[6] = {0, 2, 1, 0, 2, 1}, above[6] = {2, 1, 0, 2, 1, 0};
	double x = fabs(p.x), z = p.z < 0.0 ? 5.196152424 - fabs(p.z) : p.z;
	double xs = x / 0.5, zs = z / 0.866025404;
	xs -= floor(xs / 6.0) * 6.0;
	zs -= floor(zs / 6.0) * 6.0;
	int xm = (int)pov_floor(xs) % 6, zm = (int)pov_floor(zs) % 6;
	if (plain[xm][zm] >= 0)
		return plain[xm][zm];
	double xl = xs - xm, zl = zs - zm;
	if (((xm + zm) % 2) == 1)
		xl = 1.0 - xl;
	if (xl == 0.0)
		xl = 0.0001;
	return (zl / xl) < 1.0 ? below[zm] : above[zm];
}

/* ---- dispatch ---- */

double nb_pattern_raw(const struct nb_pattern *pat, nb_vec3 q)
{
	int gen = pat->noise_generator;
	switch (pat->kind) {
	case NB_PAT_BOZO:
	case NB_PAT_SPOTTED:
	case NB_PAT_BUMPS:
		return nb_noise_eval(gen, q);
	case NB_PAT_DENTS: {
		double n = nb_noise_eval(gen, q);
		return n * n * n;
	}
	case NB_PAT_GRANITE:
		return granite(gen, q);
	case NB_PAT_WRINKLES:
		return wrinkles(gen, q);
	case NB_PAT_AGATE:
		return agate(pat, q);
	case NB_PAT_MARBLE:
		return marble(pat, q);
	case NB_PAT_WOOD:
		return wood(pat, q);
	case NB_PAT_LEOPARD: {
		double v = (sin(q.x) + sin(q.y) + sin(q.z)) / 3.0;
		return v * v;
	}
	case NB_PAT_ONION:
		return fmod(len3(q), 1.0);
	case NB_PAT_GRADIENT:
		return gradient(pat, q);
	case NB_PAT_SPHERICAL:
		return clip_density(len3(q));
	case NB_PAT_CYLINDRICAL:
		return clip_density(sqrt(q.x * q.x + q.z * q.z));
	case NB_PAT_PLANAR:
		return clip_density(fabs(q.y));
	case NB_PAT_BOXED:
		return clip_density(fmax(fabs(q.x), fmax(fabs(q.y), fabs(q.z))));
	case NB_PAT_RADIAL:
		return radial(q);
	case NB_PAT_SPIRAL1:
		return spiral1(pat, q);
	case NB_PAT_SPIRAL2:
		return spiral2(pat, q);
	case NB_PAT_RIPPLES:
		return ripples(pat, q);
	case NB_PAT_WAVES:
		return waves(pat, q);
	case NB_PAT_QUILTED:
		return quilted(pat, q);
	case NB_PAT_CELLS:
		return cells(q);
	case NB_PAT_CRACKLE:
		return crackle(pat, q);
	case NB_PAT_MANDEL:
	case NB_PAT_JULIA:
	case NB_PAT_MAGNET:
		return nb_pattern_fractal(pat, q);
	case NB_PAT_CHECKER:
		return checker(q);
	case NB_PAT_BRICK:
		return brick(pat, q);
	case NB_PAT_HEXAGON:
		return hexagon(q);
	case NB_PAT_CUBIC:
	case NB_PAT_SQUARE:
	case NB_PAT_TRIANGULAR:
		return nb_pattern_block(pat, q);
	case NB_PAT_TILING:
		return nb_pattern_tiling(pat, q);
	case NB_PAT_PAVEMENT:
		return nb_pattern_pavement(pat, q);
	case NB_PAT_CALLBACK: {
		double v = pat->u.callback.fn ? pat->u.callback.fn(pat->u.callback.data, q) : 0.0;
		/* POV-Ray's function pattern wraps values above 1 in its raw value; 1 stays. */
		if (pat->u.callback.rules == NB_CALLBACK_FUNCTION && v > 1.0)
			v = fmod(v, 1.0);
		return v;
	}
	case NB_PAT_OBJECT:
		return pat->u.callback.fn ? pat->u.callback.fn(pat->u.callback.data, q) : 0.0;
	case NB_PAT_SLOPE: /* without an intersection (pattern_surface.h) */
	case NB_PAT_AOI:
	case NB_PAT_FACETS:
	case NB_PAT_NONE:
	case NB_PAT_AVERAGE:
		break;
	}
	return 0.0;
}
