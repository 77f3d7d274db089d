/* supersample.c: camera samples and anti-aliasing as POV-Ray 3.7 computes them (TraceTask:
 * SimpleSamplingM0, NonAdaptiveSupersamplingM1, AdaptiveSupersamplingM2). The sample
 * positions, the order in which pixels are compared, the float arithmetic of the averages
 * and the jitter table are POV-Ray's, so non-jittered and jittered images both match it. */
#include "render/supersample.h"
#include "pattern/noise.h"
#include "render/focal_blur.h"
#include "scene/mesh_camera.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

/* POV-Ray's EPSILON, which ends its sub-sample loops. */
#define LOOP_EPSILON 1.0e-10

/* ---- POV-Ray's jitter: a 256-entry table read through the 4096-entry noise hash ---- */

/* The hash is the noise's own table (nb_noise_hash1), as in POV-Ray. */
static float jitter_table[256];
static pthread_once_t tables_once = PTHREAD_ONCE_INIT;
/* nb_noise_hash_table, and set once both tables are ready (then nb_aa_jitter skips
 * pthread_once). */
static const unsigned short *hash_table;
static _Atomic int jitter_ready;

/* POV-Ray's jitter table is a digital (0,1)-sequence in 15 bits: bit k of the index
 * contributes the generator 0x4001 ^ (0xC0 << k) by exclusive or. Its source lists the
 * values printed to 6 decimals (halves rounded away from zero) and stores them as float;
 * rounding the same way reproduces every entry. */
static void build_jitter(void)
{
	for (int i = 0; i < 256; i++) {
		unsigned bits = 0;
		for (int k = 0; k < 8; k++)
			if (i >> k & 1)
				bits ^= 0x4001u ^ (0xC0u << k);
		bits &= 0x7FFFu;
		double v = bits / 32768.0 - 0.5;
		jitter_table[i] = (float)(round(v * 1e6) / 1e6);
	}
	hash_table = nb_noise_hash_table();
	atomic_store_explicit(&jitter_ready, 1, memory_order_release);
}

float nb_aa_jitter_table(int i)
{
	pthread_once(&tables_once, build_jitter);
	return jitter_table[i & 0xFF];
}

void nb_aa_jitter(double x, double y, double *jx, double *jy)
{
	if (!atomic_load_explicit(&jitter_ready, memory_order_acquire))
		pthread_once(&tables_once, build_jitter);
	/* The multipliers 1021 and 1019 are primes, swapped between the two offsets so they
	 * come out uncorrelated; the int conversions truncate towards zero as in C++. The
	 * lookups are nb_noise_hash1's, on its table. */
	const unsigned short *h = hash_table;
	int ax = (int)(x * 1021.0), ay = (int)(y * 1019.0);
	int bx = (int)(x * 1019.0), by = (int)(y * 1021.0);
	*jx = jitter_table[h[(h[(unsigned)ax & 0xFFFu] ^ (unsigned)ay) & 0xFFFu] & 0xFF];
	*jy = jitter_table[h[(h[(unsigned)bx & 0xFFFu] ^ (unsigned)by) & 0xFFFu] & 0xFF];
}

/* ---- the view ---- */

static double clip(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

void nb_view_init(struct nb_view *v, const struct nb_scene *scene,
		  const struct nb_render_options *opts, const struct nb_interiors *camera_inside)
{
	memset(v, 0, sizeof *v);
	v->scene = scene;
	v->camera_inside = camera_inside;
	v->width = opts->width;
	v->height = opts->height;
	v->method = opts->antialias ? (opts->method == 2 ? 2 : opts->method == 0 ? 0 : 1) : 0;
	v->depth = opts->depth < 1 ? 1 : opts->depth > 9 ? 9 : opts->depth;
	v->threshold = (float)clip(opts->threshold, 0.0, 1.0);
	v->jitter = opts->jitter ? clip(opts->jitter_amount, 0.0, 1.0) : 0.0;
	/* POV-Ray compares in the Antialias_Gamma space after decoding the working gamma
	 * (assumed_gamma; 3.7 scenes without it are linear, older ones are taken as is). */
	v->decode_gamma = scene->global.have_assumed_gamma ? (float)scene->global.assumed_gamma
							     : 1.0f;
	v->encode_power = opts->antialias_gamma > 0.0 ? 1.0f / (float)opts->antialias_gamma : 1.0f;
}

/* ---- scratch ---- */

int nb_aa_scratch_init(struct nb_aa_scratch *s, const struct nb_view *v, int tile_size)
{
	memset(s, 0, sizeof *s);
	if (v->method == 0)
		return NB_OK;
	s->stride = tile_size + 2;
	size_t cells = (size_t)s->stride * s->stride;
	s->pix = calloc(cells, sizeof *s->pix);
	s->flag = calloc(cells, 1);
	if (!s->pix || !s->flag)
		return NB_ERR_NOMEM;
	if (v->method == 2) {
		s->sub_size = 1 << v->depth;
		size_t n = (size_t)(s->sub_size + 1) * (s->sub_size + 1);
		s->sub = calloc(n, sizeof *s->sub);
		s->have = calloc(n, 1);
		if (!s->sub || !s->have)
			return NB_ERR_NOMEM;
	}
	return NB_OK;
}

void nb_aa_scratch_release(struct nb_aa_scratch *s)
{
	free(s->pix);
	free(s->flag);
	free(s->sub);
	free(s->have);
	s->pix = s->sub = NULL;
	s->flag = s->have = NULL;
}

/* ---- samples ---- */

/* Traces one camera ray (traced = 0: the camera shot none there). */
static struct nb_rgbt trace_camera_ray(const struct nb_view *v, struct nb_tracer *t,
				       struct nb_path *path, int traced, float *depth)
{
	struct nb_rgb c = nb_rgb_make(0, 0, 0);
	double transm = traced ? 0.0 : 1.0; /* no ray: black and fully transparent, as POV-Ray has it */
	double d = INFINITY;
	if (traced && nb_interiors_init(&path->inside, t, v->camera_inside) == NB_OK) {
		if (!v->camera_inside)
			nb_interiors_at(t, path->ray.o, &path->inside);
		path->below_reflection = 0;
		d = nb_trace_ray(t, path, 1.0, 0, &c, &transm);
		nb_interiors_release(&path->inside, t);
	}
	if (depth)
		*depth = (float)d;
	return (struct nb_rgbt){ (float)c.r, (float)c.g, (float)c.b, (float)transm };
}

/* POV-Ray's TraceRayWithFocalBlur: samples in batches (the grid's, then 4 at a time) from
 * sub-pixel cells hashed from the position, until the variance of the mean is below the
 * confidence threshold in every channel or the samples run out. Sums in float as
 * POV-Ray's colours are; samples where the camera shoots no ray add to the statistics
 * only. */
static struct nb_rgbt blurred(const struct nb_view *v, struct nb_tracer *t, double x, double y,
			      float *depth)
{
	const struct nb_focal_blur *fb = v->blur;
	float col[4] = { 0 }, s1[4] = { 0 }, s2[4] = { 0 };
	int nr = 0, level = 0;
	if (depth)
		*depth = INFINITY;
	do {
		int batch = 4;
		if (fb->batches && fb->batches[level] > 0)
			batch = fb->batches[level++];
		for (int i = 0; i < batch && nr < fb->samples; i++, nr++) {
			double dx, dy, lens[2];
			struct nb_path path;
			nb_focal_blur_offset(x, y, nr, &dx, &dy);
			double sx = x + dx, sy = y + dy;
			nb_focal_blur_lens(fb, nr, sx + 0.5, sy - 0.5, lens);
			int traced = nb_camera_ray_lens(&v->scene->camera, v->width, v->height, sx, sy,
							lens, nr, &path.ray);
			struct nb_rgbt c = trace_camera_ray(v, t, &path, traced, nr == 0 ? depth : NULL);
			float ch[4] = { c.r, c.g, c.b, c.t };
			for (int k = 0; k < 4; k++) {
				if (traced)
					col[k] += ch[k];
				s1[k] += ch[k];
				s2[k] = (float)(s2[k] + (double)ch[k] * (double)ch[k]);
			}
		}
		double n = nr;
		int settled = nr >= fb->samples_min;
		for (int k = 0; k < 4 && settled; k++) {
			double mean = s1[k] / n;
			float var = (float)((s2[k] / n - mean * mean) / n);
			settled = var < fb->threshold[nr - 1];
		}
		if (settled)
			break;
	} while (nr < fb->samples);
	return (struct nb_rgbt){ (float)(col[0] / (double)nr), (float)(col[1] / (double)nr),
				 (float)(col[2] / (double)nr), (float)(col[3] / (double)nr) };
}

/* One camera sample at image position (x, y) (pixel centres at integers): one ray, the
 * mean of a mesh camera's rays_per_pixel rays (over those it shoots), or focal blur. */
static struct nb_rgbt sample(const struct nb_view *v, struct nb_tracer *t,
			     struct nb_aa_scratch *s, double x, double y, float *depth)
{
	const struct nb_camera *cam = &v->scene->camera;
	struct nb_path path;
	s->samples++;
	if (v->blur)
		return blurred(v, t, x, y, depth);
	int rays = cam->mesh ? cam->mesh->rays_per_pixel : 1;
	if (rays == 1) {
		int traced = nb_camera_ray(cam, v->width, v->height, x, y, &path.ray);
		return trace_camera_ray(v, t, &path, traced, depth);
	}
	float sum[4] = { 0 };
	int n = 0;
	if (depth)
		*depth = INFINITY;
	for (int i = 0; i < rays; i++) {
		if (!nb_camera_ray_lens(cam, v->width, v->height, x, y, NULL, i, &path.ray))
			continue;
		struct nb_rgbt c = trace_camera_ray(v, t, &path, 1, n == 0 ? depth : NULL);
		sum[0] += c.r, sum[1] += c.g, sum[2] += c.b, sum[3] += c.t;
		n++;
	}
	if (n == 0)
		return (struct nb_rgbt){ 0, 0, 0, 1 };
	return (struct nb_rgbt){ (float)(sum[0] / (double)n), (float)(sum[1] / (double)n),
				 (float)(sum[2] / (double)n), (float)(sum[3] / (double)n) };
}

/* A sample moved by POV-Ray's jitter, looked up at the unjittered position. */
static struct nb_rgbt jittered(const struct nb_view *v, struct nb_tracer *t,
			       struct nb_aa_scratch *s, double x, double y, double scale)
{
	if (scale > 0.0) {
		double jx, jy;
		nb_aa_jitter(x, y, &jx, &jy);
		return sample(v, t, s, x + jx * scale, y + jy * scale, NULL);
	}
	return sample(v, t, s, x, y, NULL);
}

static void store(struct nb_image *img, int x, int y, struct nb_rgbt c, float depth)
{
	size_t i = (size_t)y * img->width + x;
	img->rgba[4 * i + 0] = c.r;
	img->rgba[4 * i + 1] = c.g;
	img->rgba[4 * i + 2] = c.b;
	img->rgba[4 * i + 3] = 1.0f - c.t;
	if (img->depth)
		img->depth[i] = depth;
}

/* The colour in the space POV-Ray compares in (GammaCurve::Encode of its aaGamma). */
static struct nb_rgbt encode(const struct nb_view *v, struct nb_rgbt c)
{
	float *ch[4] = { &c.r, &c.g, &c.b, &c.t };
	for (int k = 0; k < 4; k++) {
		float x = *ch[k] > 0.0f ? *ch[k] : 0.0f;
		if (v->decode_gamma != 1.0f)
			x = powf(x, v->decode_gamma);
		if (v->encode_power != 1.0f)
			x = powf(x, v->encode_power);
		*ch[k] = x;
	}
	return c;
}

/* ColourDistanceRGBT on encoded colours, compared with the threshold. */
static int differs(const struct nb_view *v, struct nb_rgbt a, struct nb_rgbt b)
{
	float d = fabsf(a.r - b.r) + fabsf(a.g - b.g) + fabsf(a.b - b.b) + fabsf(a.t - b.t);
	return d >= v->threshold;
}

static void add(struct nb_rgbt *a, struct nb_rgbt b)
{
	a->r += b.r;
	a->g += b.g;
	a->b += b.b;
	a->t += b.t;
}

static void divide(struct nb_rgbt *a, float n)
{
	a->r /= n;
	a->g /= n;
	a->b /= n;
	a->t /= n;
}

/* ---- method 0 ---- */

static void tile_m0(const struct nb_view *v, struct nb_tracer *t, struct nb_aa_scratch *s,
		    struct nb_image *img, int x0, int y0, int x1, int y1)
{
	for (int y = y0; y < y1; y++)
		for (int x = x0; x < x1; x++) {
			float depth;
			struct nb_rgbt c = sample(v, t, s, x, y, &depth);
			store(img, x, y, c, depth);
		}
}

/* ---- method 1 ---- */

/* Adds a depth x depth grid of samples to *col, which holds the pixel's centre sample,
 * and averages all of them (SupersampleOnePixel). */
static void supersample(const struct nb_view *v, struct nb_tracer *t, struct nb_aa_scratch *s,
			double x, double y, struct nb_rgbt *col)
{
	double step = 1.0 / v->depth;
	double range = 0.5 - step * 0.5;
	double scale = v->jitter / v->depth;
	/* The loops step by accumulation, as POV-Ray's do, so the positions agree to the bit. */
	for (double yy = -range; yy <= range + LOOP_EPSILON; yy += step)
		for (double xx = -range; xx <= range + LOOP_EPSILON; xx += step)
			add(col, jittered(v, t, s, x + xx, y + yy, scale));
	divide(col, (float)(v->depth * v->depth + 1));
	s->supersampled++;
}

/* Pixel (x, y) of the tile, with the frame: column x0 - 1 and row y0 - 1. */
static size_t cell(const struct nb_aa_scratch *s, int x0, int y0, int x, int y)
{
	return (size_t)(y - y0 + 1) * s->stride + (size_t)(x - x0 + 1);
}

/* POV-Ray traces the tile row by row. After each pixel it compares it with its left and
 * upper neighbours (both possibly already supersampled, hence the order matters) and
 * supersamples whichever of the three differ and were not supersampled yet. The frame
 * pixels outside the tile count as done, so they are never supersampled here. */
static void tile_m1(const struct nb_view *v, struct nb_tracer *t, struct nb_aa_scratch *s,
		    struct nb_image *img, int x0, int y0, int x1, int y1)
{
	struct nb_rgbt *p = s->pix;
	unsigned char *done = s->flag;
	memset(done, 0, (size_t)s->stride * s->stride);

	for (int x = x0; x < x1; x++) {
		p[cell(s, x0, y0, x, y0 - 1)] = sample(v, t, s, x, y0 - 1.0, NULL);
		done[cell(s, x0, y0, x, y0 - 1)] = 1;
	}
	for (int y = y0; y < y1; y++) {
		p[cell(s, x0, y0, x0 - 1, y)] = sample(v, t, s, x0 - 1.0, y, NULL);
		done[cell(s, x0, y0, x0 - 1, y)] = 1;
		for (int x = x0; x < x1; x++) {
			size_t c = cell(s, x0, y0, x, y), l = c - 1, u = c - s->stride;
			size_t i = (size_t)y * img->width + x;
			p[c] = sample(v, t, s, x, y, img->depth ? &img->depth[i] : NULL);
			struct nb_rgbt ec = encode(v, p[c]);
			int left_diff = differs(v, encode(v, p[l]), ec);
			int up_diff = differs(v, encode(v, p[u]), ec);
			if (!done[l] && left_diff) {
				supersample(v, t, s, x - 1.0, y, &p[l]);
				done[l] = 1;
			}
			if (!done[u] && up_diff) {
				supersample(v, t, s, x, y - 1.0, &p[u]);
				done[u] = 1;
			}
			if (left_diff || up_diff) {
				supersample(v, t, s, x, y, &p[c]);
				done[c] = 1;
			}
		}
	}
	for (int y = y0; y < y1; y++)
		for (int x = x0; x < x1; x++) {
			size_t i = (size_t)y * img->width + x;
			store(img, x, y, p[cell(s, x0, y0, x, y)], img->depth ? img->depth[i] : 0.0f);
		}
}

/* ---- method 2 ---- */

static size_t sub_at(const struct nb_aa_scratch *s, int bx, int by)
{
	return (size_t)by * (s->sub_size + 1) + (size_t)bx;
}

/* Traces sub-sample (bx, by) at image position (x, y) unless it is there already. */
static void sub_sample(const struct nb_view *v, struct nb_tracer *t, struct nb_aa_scratch *s,
		       int bx, int by, double x, double y, double scale)
{
	size_t i = sub_at(s, bx, by);
	if (s->have[i])
		return;
	s->sub[i] = jittered(v, t, s, x, y, scale);
	s->have[i] = 1;
}

static struct nb_rgbt average4(struct nb_rgbt a, struct nb_rgbt b, struct nb_rgbt c,
			       struct nb_rgbt d)
{
	struct nb_rgbt r = a;
	add(&r, b);
	add(&r, c);
	add(&r, d);
	divide(&r, 4.0f);
	return r;
}

/* The square of half-size d centred on (x, y), whose corners are sub-samples (bx, by) and
 * (bx + step, by + step): subdivided into four while levels remain and any two corners
 * differ (SubdivideOnePixel). */
static struct nb_rgbt subdivide(const struct nb_view *v, struct nb_tracer *t,
				struct nb_aa_scratch *s, double x, double y, double d, int bx,
				int by, int step, int level, double scale)
{
	struct nb_rgbt c00 = s->sub[sub_at(s, bx, by)];
	struct nb_rgbt c02 = s->sub[sub_at(s, bx, by + step)];
	struct nb_rgbt c20 = s->sub[sub_at(s, bx + step, by)];
	struct nb_rgbt c22 = s->sub[sub_at(s, bx + step, by + step)];
	if (level <= 0)
		return average4(c00, c02, c20, c22);
	struct nb_rgbt e00 = encode(v, c00), e02 = encode(v, c02);
	struct nb_rgbt e20 = encode(v, c20), e22 = encode(v, c22);
	if (!(differs(v, e00, e02) || differs(v, e00, e20) || differs(v, e00, e22) ||
	      differs(v, e02, e20) || differs(v, e02, e22) || differs(v, e20, e22)))
		return average4(c00, c02, c20, c22);

	int half = step / 2;
	double d2 = d * 0.5;
	sub_sample(v, t, s, bx, by + half, x - d, y, scale);
	sub_sample(v, t, s, bx + half, by, x, y - d, scale);
	sub_sample(v, t, s, bx + step, by + half, x + d, y, scale);
	sub_sample(v, t, s, bx + half, by + step, x, y + d, scale);
	sub_sample(v, t, s, bx + half, by + half, x, y, scale);
	struct nb_rgbt r00 = subdivide(v, t, s, x - d2, y - d2, d2, bx, by, half, level - 1, scale);
	struct nb_rgbt r01 = subdivide(v, t, s, x - d2, y + d2, d2, bx, by + half, half, level - 1,
				       scale);
	struct nb_rgbt r10 = subdivide(v, t, s, x + d2, y - d2, d2, bx + half, by, half, level - 1,
				       scale);
	struct nb_rgbt r11 = subdivide(v, t, s, x + d2, y + d2, d2, bx + half, by + half, half,
				       level - 1, scale);
	return average4(r00, r01, r10, r11);
}

/* POV-Ray traces the upper-left corner of every pixel of the tile plus one more row and
 * column, then refines each pixel from its four corners. */
static void tile_m2(const struct nb_view *v, struct nb_tracer *t, struct nb_aa_scratch *s,
		    struct nb_image *img, int x0, int y0, int x1, int y1)
{
	struct nb_rgbt *p = s->pix;
	int n = s->sub_size;
	size_t n_sub = (size_t)(n + 1) * (n + 1);
	double scale = v->jitter / (double)(n + 1);

	for (int y = y0; y <= y1; y++)
		for (int x = x0; x <= x1; x++) {
			float d;
			p[cell(s, x0, y0, x, y)] = sample(v, t, s, x - 0.5, y - 0.5, &d);
			if (img->depth && x < x1 && y < y1)
				img->depth[(size_t)y * img->width + x] = d;
		}
	for (int y = y0; y < y1; y++)
		for (int x = x0; x < x1; x++) {
			size_t c = cell(s, x0, y0, x, y);
			memset(s->have, 0, n_sub);
			s->sub[sub_at(s, 0, 0)] = p[c];
			s->sub[sub_at(s, 0, n)] = p[c + s->stride];
			s->sub[sub_at(s, n, 0)] = p[c + 1];
			s->sub[sub_at(s, n, n)] = p[c + s->stride + 1];
			s->have[sub_at(s, 0, 0)] = s->have[sub_at(s, 0, n)] = 1;
			s->have[sub_at(s, n, 0)] = s->have[sub_at(s, n, n)] = 1;
			int64_t before = s->samples;
			struct nb_rgbt r = subdivide(v, t, s, x, y, 0.5, 0, 0, n, v->depth - 1, scale);
			if (s->samples != before)
				s->supersampled++;
			size_t i = (size_t)y * img->width + x;
			store(img, x, y, r, img->depth ? img->depth[i] : 0.0f);
		}
}

void nb_aa_render_tile(const struct nb_view *v, struct nb_tracer *t, struct nb_aa_scratch *s,
		       struct nb_image *img, int x0, int y0, int x1, int y1)
{
	switch (v->method) {
	case 1:
		tile_m1(v, t, s, img, x0, y0, x1, y1);
		break;
	case 2:
		tile_m2(v, t, s, img, x0, y0, x1, y1);
		break;
	default:
		tile_m0(v, t, s, img, x0, y0, x1, y1);
		break;
	}
}
