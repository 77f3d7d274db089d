/* pattern.c: the pattern pipeline as POV-Ray 3.7 runs it (docs/povray-media.md 4.1): defaults per
 * kind, the warp chain, frequency/phase and wave types, single points and batches.
 * The raw formulas live in pattern_raw.c.
 *
 * Values must match POV-Ray to 1e-6 and noise amplifies differences in the last bit of a
 * warped point, so every formula keeps POV-Ray's order of operations and its float32
 * storage (frequency, phase, exponent, omega, lambda). */
#include "pattern/pattern.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <string.h>

#include "pattern/pattern_int.h"

/* POV-Ray clamps every warped coordinate to this so later integer casts stay defined. */
#define COORDINATE_LIMIT 1.0e17
#define TWO_PI 6.283185307179586476925286766559
#define BATCH 64

/* ---- defaults ---- */

void nb_pattern_init(struct nb_pattern *pat, enum nb_pattern_kind kind, int noise_generator)
{
	*pat = (struct nb_pattern){0};
	pat->kind = kind;
	pat->noise_generator = noise_generator;
	nb_turbulence_init(&pat->turb_params);
	pat->frequency = 1.0f;
	pat->phase = 0.0f;
	pat->wave = NB_WAVE_RAMP;
	pat->exponent = 1.0f;
	switch (kind) {
	case NB_PAT_MARBLE:
	case NB_PAT_WOOD:
	case NB_PAT_SPIRAL1:
	case NB_PAT_SPIRAL2:
		pat->wave = NB_WAVE_TRIANGLE;
		break;
	case NB_PAT_CHECKER:
	case NB_PAT_BRICK:
	case NB_PAT_HEXAGON:
	case NB_PAT_CUBIC:
	case NB_PAT_SQUARE:
	case NB_PAT_TRIANGULAR:
		pat->frequency = 0.0f;
		if (kind == NB_PAT_BRICK) {
			pat->u.brick.size = nb_v3(8.0, 3.0, 4.5);
			pat->u.brick.mortar = 0.5;
		}
		break;
	case NB_PAT_AGATE:
		pat->u.agate_turb = 1.0;
		break;
	case NB_PAT_CRACKLE:
		pat->u.crackle.form = nb_v3(-1.0, 1.0, 0.0);
		pat->u.crackle.metric = 2.0;
		break;
	case NB_PAT_QUILTED:
		pat->u.quilted.c0 = 1.0f;
		pat->u.quilted.c1 = 1.0f;
		break;
	case NB_PAT_MANDEL:
	case NB_PAT_JULIA:
	case NB_PAT_MAGNET:
		pat->u.fractal.exponent = 2;
		pat->u.fractal.interior_type = 0;
		pat->u.fractal.exterior_type = 1;
		pat->u.fractal.interior_factor = 1.0;
		pat->u.fractal.exterior_factor = 1.0;
		break;
	case NB_PAT_RIPPLES:
	case NB_PAT_WAVES:
		pat->u.number_of_waves = 10;
		break;
	case NB_PAT_GRADIENT:
		pat->u.gradient = nb_v3(0.0, 1.0, 0.0);
		break;
	default:
		break;
	}
}

/* The scene language's pattern keywords. */
static const char *const kind_names[] = {
	[NB_PAT_BOZO] = "bozo", [NB_PAT_SPOTTED] = "spotted", [NB_PAT_BUMPS] = "bumps",
	[NB_PAT_DENTS] = "dents", [NB_PAT_GRANITE] = "granite", [NB_PAT_WRINKLES] = "wrinkles",
	[NB_PAT_AGATE] = "agate", [NB_PAT_MARBLE] = "marble", [NB_PAT_WOOD] = "wood",
	[NB_PAT_LEOPARD] = "leopard", [NB_PAT_ONION] = "onion", [NB_PAT_GRADIENT] = "gradient",
	[NB_PAT_SPHERICAL] = "spherical", [NB_PAT_CYLINDRICAL] = "cylindrical",
	[NB_PAT_PLANAR] = "planar", [NB_PAT_BOXED] = "boxed", [NB_PAT_RADIAL] = "radial",
	[NB_PAT_SPIRAL1] = "spiral1", [NB_PAT_SPIRAL2] = "spiral2", [NB_PAT_RIPPLES] = "ripples",
	[NB_PAT_WAVES] = "waves", [NB_PAT_QUILTED] = "quilted", [NB_PAT_CELLS] = "cells",
	[NB_PAT_CRACKLE] = "crackle", [NB_PAT_MANDEL] = "mandel", [NB_PAT_JULIA] = "julia",
	[NB_PAT_CHECKER] = "checker", [NB_PAT_BRICK] = "brick", [NB_PAT_HEXAGON] = "hexagon",
	[NB_PAT_MAGNET] = "magnet", [NB_PAT_CUBIC] = "cubic", [NB_PAT_SQUARE] = "square",
	[NB_PAT_TRIANGULAR] = "triangular", [NB_PAT_TILING] = "tiling",
	[NB_PAT_PAVEMENT] = "pavement",
};

const char *nb_pattern_kind_name(enum nb_pattern_kind kind)
{
	if ((unsigned)kind >= sizeof kind_names / sizeof kind_names[0])
		return NULL;
	return kind_names[kind];
}

int nb_pattern_kind_of(const char *name, enum nb_pattern_kind *kind)
{
	for (size_t i = 0; name && i < sizeof kind_names / sizeof kind_names[0]; i++) {
		if (kind_names[i] && strcmp(kind_names[i], name) == 0) {
			if (kind)
				*kind = (enum nb_pattern_kind)i;
			return NB_OK;
		}
	}
	return NB_ERR_INVALID;
}

int nb_pattern_blocks(enum nb_pattern_kind kind)
{
	switch (kind) {
	case NB_PAT_CHECKER:
	case NB_PAT_BRICK:
	case NB_PAT_OBJECT:
		return 2;
	case NB_PAT_HEXAGON:
		return 3;
	case NB_PAT_SQUARE:
		return 4;
	case NB_PAT_CUBIC:
	case NB_PAT_TRIANGULAR:
		return 6;
	default:
		return 0;
	}
}

int nb_pattern_turb_in_formula(enum nb_pattern_kind kind)
{
	return kind == NB_PAT_MARBLE || kind == NB_PAT_WOOD;
}

/* ---- waves ---- */

double nb_pattern_cycloidal(double v)
{
	if (v >= 0.0)
		return sin((v - floor(v)) * 50000.0 / 50000.0 * TWO_PI);
	return 0.0 - sin((0.0 - (v + floor(0.0 - v))) * 50000.0 / 50000.0 * TWO_PI);
}

double nb_pattern_triangle(double v)
{
	double f = v >= 0.0 ? v - floor(v) : v + 1.0 + floor(fabs(v));
	return f >= 0.5 ? 2.0 * (1.0 - f) : 2.0 * f;
}

/* nb_pattern_wave for the patterns that have a wave step (not the block patterns). */
static inline double wave_step(const struct nb_pattern *pat, double v)
{
	if (pat->frequency != 0.0f) {
		/* fmod(x, y) is x itself, exactly, for 0 <= x < y: skip the call then (most
		 * pattern values, with the default frequency 1 and phase 0). */
		double x = v * pat->frequency + pat->phase;
		v = x >= 0.0 && x < 1.00001 ? x : fmod(x, 1.00001);
	}
	if (v < 0.0)
		v -= floor(v);
	switch (pat->wave) {
	case NB_WAVE_SINE:
		return (1.0 + nb_pattern_cycloidal(v)) * 0.5;
	case NB_WAVE_TRIANGLE:
		return nb_pattern_triangle(v);
	case NB_WAVE_SCALLOP:
		return fabs(nb_pattern_cycloidal(v * 0.5));
	case NB_WAVE_CUBIC:
		return v * v * ((-2.0 * v) + 3.0);
	case NB_WAVE_POLY:
		return pow(v, (double)pat->exponent);
	default:
		return v;
	}
}

double nb_pattern_wave(const struct nb_pattern *pat, double v)
{
	/* Block patterns select map entries by their raw value, untouched (POV-Ray's
	 * discrete patterns have no wave step at all). */
	if (nb_pattern_blocks(pat->kind) ||
	    (pat->kind == NB_PAT_CALLBACK && pat->u.callback.rules == NB_CALLBACK_DATA))
		return v;
	return wave_step(pat, v);
}

/* ---- ripple and wave sources ---- */

static nb_vec3 wave_src[NB_PATTERN_WAVE_TABLE];
static double wave_freq[NB_PATTERN_WAVE_TABLE];
static pthread_once_t wave_once = PTHREAD_ONCE_INIT;

#define WAVE_SEED ((uint32_t)-560851967)
#define WAVE_MUL 1812433253u
#define WAVE_ADD 12345u

static nb_vec3 wave_source(int i) { return nb_v3_norm(nb_noise_dnoise(nb_v3(i, 0.0, 0.0))); }
static double wave_frequency(uint32_t s) { return (double)((s >> 16) & 0x7FFFu) * 0.000030518509476 + 0.01; }

static void build_waves(void)
{
	uint32_t s = WAVE_SEED;
	for (int i = 0; i < NB_PATTERN_WAVE_TABLE; i++) {
		wave_src[i] = wave_source(i);
		s = s * WAVE_MUL + WAVE_ADD;
		wave_freq[i] = wave_frequency(s);
	}
}

/* The LCG's state after k steps from s, in log2(k) steps: the k-th power of the affine map
 * s -> WAVE_MUL s + WAVE_ADD, by squaring (all mod 2^32). */
static uint32_t lcg_jump(uint32_t s, uint64_t k)
{
	uint32_t mul = 1, add = 0, m = WAVE_MUL, a = WAVE_ADD;
	for (; k; k >>= 1) {
		if (k & 1) {
			mul *= m;
			add = add * m + a;
		}
		a *= m + 1;
		m *= m;
	}
	return mul * s + add;
}

void nb_pattern_wave_at(int i, nb_vec3 *src, double *freq)
{
	*src = wave_source(i);
	*freq = wave_frequency(lcg_jump(WAVE_SEED, (uint64_t)i + 1));
}

const nb_vec3 *nb_pattern_wave_sources(void)
{
	pthread_once(&wave_once, build_waves);
	return wave_src;
}

const double *nb_pattern_wave_frequencies(void)
{
	pthread_once(&wave_once, build_waves);
	return wave_freq;
}

/* ---- warps ---- */

static double vget(nb_vec3 v, int i)
{
	return i == 0 ? v.x : i == 1 ? v.y : v.z;
}

static void vset(nb_vec3 *v, int i, double x)
{
	if (i == 0)
		v->x = x;
	else if (i == 1)
		v->y = x;
	else
		v->z = x;
}

static nb_vec3 warp_repeat(const struct nb_warp *w, nb_vec3 p)
{
	int axis = w->u.repeat.axis;
	float width = (float)w->u.repeat.width;
	if (width == 0.0f) {
		nb_vec3 d = w->u.repeat.dir;
		axis = d.x != 0.0 ? 0 : d.y != 0.0 ? 1 : 2;
		width = (float)vget(d, axis);
	}
	/* POV-Ray 3.7.0 keeps the width and the block number in single precision, and their
	 * product too (measured: 12.345 in blocks of 0.7 is off by 3.9e-7 otherwise). */
	float blk = (float)floor(vget(p, axis) / width);
	float shift = blk * width;
	vset(&p, axis, vget(p, axis) - shift);
	if (((int)blk) & 1) {
		/* POV-Ray turns `flip <v>` into factors: -1 where v is non-zero, 1 elsewhere. */
		nb_vec3 f = w->u.repeat.flip;
		nb_vec3 k = nb_v3(f.x != 0.0 ? -1.0 : 1.0, f.y != 0.0 ? -1.0 : 1.0, f.z != 0.0 ? -1.0 : 1.0);
		p = nb_v3_mul(p, k);
		if (vget(k, axis) < 0.0)
			vset(&p, axis, vget(p, axis) + width);
	}
	return nb_v3_add(p, nb_v3_scale(w->u.repeat.offset, (double)blk));
}

/* One axis of a repeated black hole as POV-Ray 3.7.0's parser leaves it (Check_BH_Parameters):
 * on an axis with a positive repeat the centre is raised to at least the radius and the
 * repeat to at least centre + radius + uncertainty; other axes are left alone and are not
 * repeated. Returns the axis's repeat (0: not repeated); *c is the centre. */
static double hole_repeat(double *c, double r, double u, double radius)
{
	if (!(r > 0.0))
		return 0.0;
	*c = fmax(*c, radius);
	r = fmax(r, *c + radius + u);
	return r < NB_PATTERN_EPSILON ? 0.0 : r;
}

/* The centre on that axis in block b: moved by the uncertainty times the random number pr
 * (in blocks below 0 down instead of up: measured) and then by b repeats. */
static double hole_axis(double c, double r, double u, double pr, int b)
{
	if (r == 0.0)
		return c + pr * u;
	return c + pr * u + r * b;
}

static int hole_block(double p, double r)
{
	return r != 0.0 ? nb_noise_cell(p / r) : 0;
}

static nb_vec3 warp_black_hole(const struct nb_warp *w, nb_vec3 p)
{
	nb_vec3 c = w->u.black_hole.center;
	double radius = w->u.black_hole.radius;
	if (w->u.black_hole.repeat) {
		nb_vec3 r = w->u.black_hole.repeat_dir, u = w->u.black_hole.uncertainty;
		if (w->u.black_hole.has_turb)
			u = w->u.black_hole.turb;
		r = nb_v3(hole_repeat(&c.x, r.x, u.x, radius), hole_repeat(&c.y, r.y, u.y, radius),
			  hole_repeat(&c.z, r.z, u.z, radius));
		int bx = hole_block(p.x, r.x), by = hole_block(p.y, r.y), bz = hole_block(p.z, r.z);
		double px = 0.0, py = 0.0, pz = 0.0;
		if (u.x != 0.0 || u.y != 0.0 || u.z != 0.0) {
			unsigned seed = nb_noise_hash3(bx, by, bz);
			px = nb_noise_pattern_random(seed);
			py = nb_noise_pattern_random(seed + 1);
			pz = nb_noise_pattern_random(seed + 2);
		}
		c = nb_v3(hole_axis(c.x, r.x, u.x, px, bx), hole_axis(c.y, r.y, u.y, py, by),
			  hole_axis(c.z, r.z, u.z, pz, bz));
	}
	nb_vec3 d = nb_v3_sub(p, c);
	double len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
	if (len >= radius)
		return p;
	double s = pow((radius - len) / radius, w->u.black_hole.falloff) * w->u.black_hole.strength;
	if (s > 1.0)
		s = 1.0;
	d = nb_v3_scale(d, w->u.black_hole.inverse ? -s : s);
	return nb_v3_add(p, d);
}

/* The common last step of the mapping warps: (x, y, z) are the mapped coordinates,
 * turned so that `orientation` takes the place of +z. */
static nb_vec3 orient(nb_vec3 o, double x, double y, double z)
{
	if (o.x == 0.0 && o.y == 0.0 && o.z == 1.0)
		return nb_v3(x, y, z);
	return nb_v3(o.x * z + o.y * x + o.z * x, o.x * y + o.y * -z + o.z * y,
		     o.x * -x + o.y * y + o.z * z);
}

/* The angle of (x, z) from +x in the x-z plane, in [0, 2 pi), POV-Ray's way. */
static double xz_angle(double x, double z, double len)
{
	if (z == 0.0)
		return x > 0 ? 0.0 : M_PI;
	double theta = acos(x / len);
	return z < 0.0 ? TWO_PI - theta : theta;
}

static nb_vec3 warp_cylindrical(const struct nb_warp *w, nb_vec3 p)
{
	double len = sqrt(p.x * p.x + p.z * p.z);
	if (len == 0.0)
		return p;
	double theta = xz_angle(p.x, p.z, len) / TWO_PI, e = w->u.mapping.dist_exp;
	if (e == 1.0)
		theta *= len;
	else if (e != 0.0)
		theta *= pow(len, e);
	return orient(w->u.mapping.orientation, theta, p.y, len);
}

static nb_vec3 warp_spherical(const struct nb_warp *w, nb_vec3 p)
{
	double dist = sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
	if (dist == 0.0)
		return p;
	double x = p.x / dist, y = p.y / dist, z = p.z / dist;
	double phi = 0.5 + asin(y) / M_PI, theta = 0.0, e = w->u.mapping.dist_exp;
	double len = sqrt(x * x + z * z);
	if (len != 0.0)
		theta = xz_angle(x, z, len) / TWO_PI;
	if (e == 1.0) {
		theta *= dist;
		phi *= dist;
	} else if (e != 0.0) {
		theta *= pow(dist, e);
		phi *= pow(dist, e);
	}
	return orient(w->u.mapping.orientation, theta, phi, dist);
}

static nb_vec3 warp_toroidal(const struct nb_warp *w, nb_vec3 p)
{
	double len = sqrt(p.x * p.x + p.z * p.z);
	if (len == 0.0)
		return p;
	double theta = 0.0 - xz_angle(p.x, p.z, len), e = w->u.mapping.dist_exp;
	double x = len - w->u.mapping.major_radius;
	len = sqrt(x * x + p.y * p.y);
	double phi = acos(-x / len);
	if (p.y > 0.0)
		phi = TWO_PI - phi;
	theta /= -TWO_PI;
	phi /= TWO_PI;
	if (e == 1.0) {
		theta *= len;
		phi *= len;
	} else if (e != 0.0) {
		theta *= pow(len, e);
		phi *= pow(len, e);
	}
	return orient(w->u.mapping.orientation, theta, phi, len);
}

static nb_vec3 warp_one(const struct nb_warp *w, nb_vec3 p)
{
	switch (w->kind) {
	case NB_WARP_TRANSFORM:
		return nb_transform_inv_point(&w->u.trans, p);
	case NB_WARP_TURBULENCE:
		return nb_v3_add(p, nb_v3_mul(nb_noise_dturbulence(p, &w->u.turb.t), w->u.turb.amount));
	case NB_WARP_REPEAT:
		return warp_repeat(w, p);
	case NB_WARP_BLACK_HOLE:
		return warp_black_hole(w, p);
	case NB_WARP_CYLINDRICAL:
		return warp_cylindrical(w, p);
	case NB_WARP_SPHERICAL:
		return warp_spherical(w, p);
	case NB_WARP_TOROIDAL:
		return warp_toroidal(w, p);
	case NB_WARP_PLANAR:
		return orient(w->u.mapping.orientation, p.x, p.y, w->u.mapping.offset);
	}
	return p;
}

static double limit(double v)
{
	return v > COORDINATE_LIMIT ? COORDINATE_LIMIT : v < -COORDINATE_LIMIT ? -COORDINATE_LIMIT : v;
}

nb_vec3 nb_pattern_warp(const struct nb_pattern *pat, nb_vec3 p)
{
	for (int i = pat->n_warps - 1; i >= 0; i--)
		p = warp_one(&pat->warps[i], p);
	/* The classic turbulence is POV-Ray's first warp, so it acts last. */
	if (pat->has_turb && !nb_pattern_turb_in_formula(pat->kind))
		p = nb_v3_add(p, nb_v3_mul(nb_noise_dturbulence(p, &pat->turb_params), pat->turb));
	return nb_v3(limit(p.x), limit(p.y), limit(p.z));
}

/* nb_pattern_warp over a batch of at most BATCH points, in place, warp by warp: each point
 * goes through the same steps in the same order as nb_pattern_warp; only the dispatch and
 * the turbulence set-up move out of the point loop. */
static void warp_n(const struct nb_pattern *pat, size_t m, double *x, double *y, double *z)
{
	double dx[BATCH], dy[BATCH], dz[BATCH];
	for (int k = pat->n_warps - 1; k >= 0; k--) {
		const struct nb_warp *w = &pat->warps[k];
		if (w->kind == NB_WARP_TURBULENCE) {
			nb_noise_dturbulence_n(&w->u.turb.t, m, x, y, z, dx, dy, dz);
			nb_vec3 a = w->u.turb.amount;
			for (size_t i = 0; i < m; i++) {
				x[i] = x[i] + dx[i] * a.x;
				y[i] = y[i] + dy[i] * a.y;
				z[i] = z[i] + dz[i] * a.z;
			}
			continue;
		}
		for (size_t i = 0; i < m; i++) {
			nb_vec3 q = nb_v3(x[i], y[i], z[i]);
			q = w->kind == NB_WARP_TRANSFORM ? nb_transform_inv_point(&w->u.trans, q) : warp_one(w, q);
			x[i] = q.x;
			y[i] = q.y;
			z[i] = q.z;
		}
	}
	if (pat->has_turb && !nb_pattern_turb_in_formula(pat->kind)) {
		nb_noise_dturbulence_n(&pat->turb_params, m, x, y, z, dx, dy, dz);
		for (size_t i = 0; i < m; i++) {
			x[i] = x[i] + dx[i] * pat->turb.x;
			y[i] = y[i] + dy[i] * pat->turb.y;
			z[i] = z[i] + dz[i] * pat->turb.z;
		}
	}
	for (size_t i = 0; i < m; i++) {
		x[i] = limit(x[i]);
		y[i] = limit(y[i]);
		z[i] = limit(z[i]);
	}
}

/* ---- evaluation ---- */

double nb_pattern_eval(const struct nb_pattern *pat, nb_vec3 p)
{
	if (pat->kind == NB_PAT_NONE || pat->kind == NB_PAT_AVERAGE)
		return 0.0;
	return nb_pattern_wave(pat, nb_pattern_raw(pat, nb_pattern_warp(pat, p)));
}

/* Raw values of a callback with a batch form, with nb_pattern_raw's rule for functions.
 * Returns 0 when there is no batch form. */
static int raw_callback_n(const struct nb_pattern *pat, size_t n, const double *x, const double *y,
			  const double *z, double *out)
{
	if (pat->kind != NB_PAT_CALLBACK || !pat->u.callback.fn || !pat->u.callback.fn_n)
		return 0;
	pat->u.callback.fn_n(pat->u.callback.data, n, x, y, z, out);
	if (pat->u.callback.rules == NB_CALLBACK_FUNCTION)
		for (size_t i = 0; i < n; i++)
			if (out[i] > 1.0)
				out[i] = fmod(out[i], 1.0);
	return 1;
}

/* Raw values of the noise patterns over a batch of warped points with nb_noise_eval_n,
 * in the same arithmetic as nb_pattern_raw. Returns 0 when the kind has no batch form. */
static int raw_noise_n(const struct nb_pattern *pat, size_t n, const double *x, const double *y,
		       const double *z, double *out)
{
	int gen = pat->noise_generator;
	int original = gen != NB_NOISE_RANGE_CORRECTED && gen != NB_NOISE_PERLIN;
	double tx[BATCH], ty[BATCH], tz[BATCH], nv[BATCH];
	switch (pat->kind) {
	case NB_PAT_BOZO:
	case NB_PAT_SPOTTED:
	case NB_PAT_BUMPS:
		nb_noise_eval_n(gen, n, x, y, z, out);
		return 1;
	case NB_PAT_DENTS:
		nb_noise_eval_n(gen, n, x, y, z, out);
		for (size_t i = 0; i < n; i++)
			out[i] = out[i] * out[i] * out[i];
		return 1;
	case NB_PAT_GRANITE: {
		double freq = 1.0;
		for (size_t i = 0; i < n; i++)
			out[i] = 0.0;
		for (int k = 0; k < 6; freq *= 2.0, k++) {
			for (size_t i = 0; i < n; i++) {
				tx[i] = x[i] * 4.0 * freq;
				ty[i] = y[i] * 4.0 * freq;
				tz[i] = z[i] * 4.0 * freq;
			}
			nb_noise_eval_n(gen, n, tx, ty, tz, nv);
			for (size_t i = 0; i < n; i++) {
				double t;
				if (original) {
					t = fabs(0.5 - nv[i]);
				} else {
					t = fabs(1.0 - 2.0 * nv[i]);
					if (t > 0.5)
						t = 0.5;
				}
				out[i] += t / freq;
			}
		}
		return 1;
	}
	case NB_PAT_WRINKLES: {
		double lambda = 2.0, omega = 0.5;
		nb_noise_eval_n(gen, n, x, y, z, out);
		if (!original)
			for (size_t i = 0; i < n; i++)
				out[i] = fmin(fmax(out[i] * 2.0 - 0.5, 0.0), 1.0);
		for (int k = 1; k < 10; k++) {
			for (size_t i = 0; i < n; i++) {
				tx[i] = x[i] * lambda;
				ty[i] = y[i] * lambda;
				tz[i] = z[i] * lambda;
			}
			nb_noise_eval_n(gen, n, tx, ty, tz, nv);
			for (size_t i = 0; i < n; i++)
				out[i] += original ? omega * nv[i]
						   : omega * fmin(fmax(nv[i] * 2.0 - 0.5, 0.0), 1.0);
			lambda *= 2.0;
			omega *= 0.5;
		}
		for (size_t i = 0; i < n; i++)
			out[i] = out[i] / 2.0;
		return 1;
	}
	default:
		return 0;
	}
}

void nb_pattern_eval_n(const struct nb_pattern *pat, size_t n, const double *xs,
		       const double *ys, const double *zs, double *out)
{
	double qx[BATCH], qy[BATCH], qz[BATCH];
	if (pat->kind == NB_PAT_NONE || pat->kind == NB_PAT_AVERAGE) {
		for (size_t i = 0; i < n; i++)
			out[i] = 0.0;
		return;
	}
	for (size_t base = 0; base < n; base += BATCH) {
		size_t m = n - base < BATCH ? n - base : BATCH;
		for (size_t i = 0; i < m; i++) {
			qx[i] = xs[base + i];
			qy[i] = ys[base + i];
			qz[i] = zs[base + i];
		}
		warp_n(pat, m, qx, qy, qz);
		double *o = out + base;
		if (!raw_noise_n(pat, m, qx, qy, qz, o) && !raw_callback_n(pat, m, qx, qy, qz, o))
			for (size_t i = 0; i < m; i++)
				o[i] = nb_pattern_raw(pat, nb_v3(qx[i], qy[i], qz[i]));
		if (!nb_pattern_blocks(pat->kind) &&
		    !(pat->kind == NB_PAT_CALLBACK && pat->u.callback.rules == NB_CALLBACK_DATA))
			for (size_t i = 0; i < m; i++)
				o[i] = wave_step(pat, o[i]);
	}
}
