/* focal_blur.c: POV-Ray 3.7's focal blur plan (FocalBlurData) and its sample offsets
 * (TraceRayWithFocalBlur). The hexagonal grids, the jitter widths and the order of the
 * batches are POV-Ray's; the remaining lens positions come from the same Halton points on
 * the disc, so every number here is what POV-Ray computes. */
#include "render/focal_blur.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "pattern/noise.h"
#include "render/media.h"
#include "render/supersample.h"

/* The cells per side of the sub-pixel grid the samples are spread over. */
#define SUB_PIXEL_GRID 16

/* POV-Ray's hexagonal lens grids of 7, 19 and 37 points (rings of a hexagonal lattice of
 * spacing 1/(2 sqrt 3), 1/3 sqrt 3 ... inside the unit-diameter disc), the order it
 * samples them in, the batch sizes between confidence tests and the jitter widths. The
 * 4-point default is a 2 x 2 grid. */
static const double grid1[4][2] = { { -0.25, 0.25 }, { 0.25, 0.25 }, { -0.25, -0.25 },
				     { 0.25, -0.25 } };
static const int batches2[] = { 7, 0 };
static const double hex2[7][2] = {
	{ -0.288675, 0.0 }, { 0.0, 0.0 }, { 0.288675, 0.0 }, { -0.144338, 0.25 },
	{ -0.144338, -0.25 }, { 0.144338, 0.25 }, { 0.144338, -0.25 } };
static const int batches3[] = { 7, 6, 6, 0 };
static const double hex3[19][2] = {
	{ -0.192450, 0.333333 }, { -0.192450, -0.333333 }, { 0.192450, 0.333333 },
	{ 0.192450, -0.333333 }, { 0.384900, 0.0 }, { -0.384900, 0.0 }, { 0.0, 0.0 },
	{ 0.0, 0.333333 }, { 0.0, -0.333333 }, { -0.288675, 0.166667 }, { -0.288675, -0.166667 },
	{ 0.288675, 0.166667 }, { 0.288675, -0.166667 },
	{ -0.096225, 0.166667 }, { -0.096225, -0.166667 }, { 0.096225, 0.166667 },
	{ 0.096225, -0.166667 }, { -0.192450, 0.0 }, { 0.192450, 0.0 } };
static const int batches4[] = { 7, 6, 6, 4, 4, 4, 4, 2, 0 };
static const double hex4[37][2] = {
	{ 0.0, 0.0 }, { -0.216506, 0.375 }, { 0.216506, -0.375 }, { -0.216506, -0.375 },
	{ 0.216506, 0.375 }, { -0.433013, 0.0 }, { 0.433013, 0.0 },
	{ -0.144338, 0.25 }, { 0.144338, -0.25 }, { -0.144338, -0.25 }, { 0.144338, 0.25 },
	{ -0.288675, 0.0 }, { 0.288675, 0.0 },
	{ -0.072169, 0.125 }, { 0.072169, -0.125 }, { -0.072169, -0.125 }, { 0.072169, 0.125 },
	{ -0.144338, 0.0 }, { 0.144338, 0.0 },
	{ -0.360844, 0.125 }, { -0.360844, -0.125 }, { 0.360844, 0.125 }, { 0.360844, -0.125 },
	{ -0.288675, 0.25 }, { -0.288675, -0.25 }, { 0.288675, 0.25 }, { 0.288675, -0.25 },
	{ -0.072169, 0.375 }, { -0.072169, -0.375 }, { 0.072169, 0.375 }, { 0.072169, -0.375 },
	{ -0.216506, 0.125 }, { -0.216506, -0.125 }, { 0.216506, 0.125 }, { 0.216506, -0.125 },
	{ 0.0, 0.25 }, { 0.0, -0.25 } };

/* Element `index` (from 0) of the van der Corput sequence in `base`, starting from 1 as
 * POV-Ray's Halton generator does. */
static double halton(unsigned base, size_t index)
{
	size_t i = index + 1;
	double h = 0.0, q = 1.0 / base;
	while (i > 0) {
		h += (double)(unsigned)(i % base) * q;
		i /= base;
		q /= base;
	}
	return h;
}

/* Point `index` of POV-Ray's Halton points in the disc of radius 0.5 (bases 2 and 3: the
 * squared radius and the angle). */
static void disc_point(size_t index, double v[2])
{
	double r = sqrt(0.0 + halton(2, index) * (0.5 * 0.5));
	double theta = 0.0 + halton(3, index) * (2 * M_PI);
	v[0] = r * cos(theta);
	v[1] = r * sin(theta);
}

static int cell(double c, int size)
{
	int i = (int)((c + 0.5) * (double)size);
	return i < size - 1 ? i : size - 1;
}

/* The samples beyond the standard grid: Halton points in the disc, each moved on (up to
 * ten per sample in all) while it falls in a cell of a (2 ceil(sqrt(n / pi)) + 1)-cell
 * grid that holds a sample already. */
static int fill_disc(struct nb_focal_blur *fb, int standard)
{
	int n = fb->samples;
	int size = 2 * (int)ceil(sqrt(n / M_PI)) + 1;
	char *used = calloc((size_t)size * size, 1);
	if (!used)
		return NB_ERR_NOMEM;
	for (int i = 0; i < standard; i++) {
		int xi = (int)((fb->grid[i][0] + 0.5) * (double)size);
		int yi = (int)((fb->grid[i][1] + 0.5) * (double)size);
		used[yi * size + xi]++;
	}
	size_t count = (size_t)n * 10, remain = count, next = 0;
	for (int i = standard; i < n; i++) {
		double v[2];
		disc_point(next++ % count, v);
		int xi = cell(v[0], size), yi = cell(v[1], size);
		remain--;
		while ((used[yi * size + xi] || v[0] * v[0] + v[1] * v[1] > 0.25) &&
		       remain > (size_t)(n - i)) {
			disc_point(next++ % count, v);
			xi = cell(v[0], size);
			yi = cell(v[1], size);
			remain--;
		}
		fb->grid[i][0] = v[0];
		fb->grid[i][1] = v[1];
		used[yi * size + xi]++;
	}
	free(used);
	return NB_OK;
}

int nb_focal_blur_init(struct nb_focal_blur *fb, const struct nb_camera *cam)
{
	const struct nb_camera_blur *b = &cam->blur;
	int n = b->samples;
	memset(fb, 0, sizeof *fb);
	fb->samples = n;
	fb->samples_min = b->samples_min;
	fb->threshold = malloc((size_t)n * sizeof *fb->threshold);
	fb->grid = calloc((size_t)n, sizeof *fb->grid);
	if (!fb->threshold || !fb->grid)
		return NB_ERR_NOMEM;
	/* The variance bound after i + 1 samples scales with the chi-square quantile. */
	if (n > 1) {
		double t1 = b->variance / nb_media_chi2_inverse(n - 1, b->confidence);
		for (int i = 0; i < n; i++)
			fb->threshold[i] = t1 * nb_media_chi2_inverse(i + 1, b->confidence);
	} else {
		fb->threshold[0] = 0.0;
	}
	const double (*standard)[2] = grid1;
	int size = 4;
	if (n >= 37) {
		standard = hex4, size = 37, fb->batches = batches4;
	} else if (n >= 19) {
		standard = hex3, size = 19, fb->batches = batches3;
	} else if (n >= 7) {
		standard = hex2, size = 7, fb->batches = batches2;
	}
	fb->max_jitter = n == 7 ? 0.144338 : n == 19 ? 0.096225 : n == 37 ? 0.0721688
			 : 0.5 / sqrt((double)n);
	for (int i = 0; i < size && i < n; i++) {
		fb->grid[i][0] = standard[i][0];
		fb->grid[i][1] = standard[i][1];
	}
	return n > size ? fill_disc(fb, size) : NB_OK;
}

void nb_focal_blur_release(struct nb_focal_blur *fb)
{
	free(fb->grid);
	free(fb->threshold);
	fb->grid = NULL;
	fb->threshold = NULL;
}

struct nb_bbox nb_focal_blur_origin_box(const struct nb_focal_blur *fb,
					const struct nb_camera *cam)
{
	/* nb_focal_blur_lens adds at most max_jitter to each grid coordinate (the jitter
	 * table lies in [-0.5, 0.5]); the perpendiculars are unit vectors. */
	double reach = 0.0;
	for (int i = 0; i < fb->samples; i++) {
		double r = fabs(fb->grid[i][0]) + fabs(fb->grid[i][1]) + 2.0 * fb->max_jitter;
		if (r > reach)
			reach = r;
	}
	nb_vec3 c = cam->location;
	double big = fmax(fabs(c.x), fmax(fabs(c.y), fabs(c.z)));
	double e = fabs(cam->blur.aperture * 0.5) * reach * (1.0 + 1e-6) + 1e-6 * (1.0 + big);
	return (struct nb_bbox){ nb_v3(c.x - e, c.y - e, c.z - e), nb_v3(c.x + e, c.y + e, c.z + e) };
}

void nb_focal_blur_lens(const struct nb_focal_blur *fb, int i, double x, double y,
			double lens[2])
{
	double jx, jy;
	nb_aa_jitter(x, y, &jx, &jy);
	jx *= fb->max_jitter * 2.0;
	jy *= fb->max_jitter * 2.0;
	lens[0] = fb->grid[i][0] + jx;
	lens[1] = fb->grid[i][1] + jy;
}

void nb_focal_blur_offset(double x, double y, int nr, double *dx, double *dy)
{
	/* POV-Ray seeds from the sample's own position, so pixels are independent. */
	int seed = (int)(x * 313.0 + 11.0) + (int)(y * 311.0 + 17.0);
	const unsigned short *h = nb_noise_hash_table(); /* nb_noise_hash1's lookups */
	int dxi = (int)h[(unsigned)(seed + nr) & 0xFFFu] % SUB_PIXEL_GRID;
	int dyi = (int)h[(unsigned)(seed + nr + 1) & 0xFFFu] % SUB_PIXEL_GRID;
	double rx, ry;
	*dx = (double)(2 * dxi + 1) / (double)(2 * SUB_PIXEL_GRID) - 0.5;
	*dy = (double)(2 * dyi + 1) / (double)(2 * SUB_PIXEL_GRID) - 0.5;
	nb_aa_jitter(*dx, *dy, &rx, &ry);
	*dx += (rx - 0.5) / (double)SUB_PIXEL_GRID;
	*dy += (ry - 0.5) / (double)SUB_PIXEL_GRID;
}
