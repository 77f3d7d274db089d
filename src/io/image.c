/* image.c: float images, output encoding, format dispatch and PSNR (nimbus/image.h).
 *
 * The encoding reproduces POV-Ray 3.7 bit for bit, which is why it runs in single
 * precision with powf: POV-Ray's gamma curves are float functions, and computing them in
 * double moves about 40 of 19,200 values of a 0..1 ramp to the neighbouring 16-bit code
 * (measured against povray's own +FN16 files, see tests/test_png.c).
 */
#include "nimbus/image.h"
#include "core/error.h"
#include "io/atomic.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

struct nb_image *nb_image_new(int width, int height, int with_depth)
{
	if (width < 1 || height < 1)
		return NULL;
	size_t n = (size_t)width * (size_t)height;
	if (n > SIZE_MAX / (4 * sizeof(float)))
		return NULL;
	struct nb_image *img = calloc(1, sizeof *img);
	if (!img)
		return NULL;
	img->width = width;
	img->height = height;
	img->values = NB_VALUES_LINEAR;
	img->has_alpha = 1;
	img->rgba = calloc(n * 4, sizeof(float));
	if (with_depth)
		img->depth = calloc(n, sizeof(float));
	if (!img->rgba || (with_depth && !img->depth)) {
		nb_image_free(img);
		return NULL;
	}
	return img;
}

void nb_image_free(struct nb_image *img)
{
	if (!img)
		return;
	free(img->rgba);
	free(img->depth);
	free(img->index); /* palette images (png.c) */
	free(img->palette);
	free(img);
}

struct nb_encoding nb_encoding_default(void)
{
	struct nb_encoding e = { NB_GAMMA_SRGB, 1.0, 2.2 };
	return e;
}

/* POV-Ray's sRGB curve, in float like POV-Ray's. */
static float srgb_encode(float x)
{
	if (x <= 0.0031308f)
		return x * 12.92f;
	return 1.055f * powf(x, 1.0f / 2.4f) - 0.055f;
}

double nb_encoding_apply(const struct nb_encoding *enc, double v)
{
	float x = (float)v;
	float ag = (float)enc->assumed_gamma;
	/* Every curve maps 0 to 0; this also sends NaN and negative values (which powf would
	 * turn into NaN) to 0, as POV-Ray's clipped output does. */
	if (!(x > 0.0f))
		return 0.0;
	switch (enc->mode) {
	case NB_GAMMA_NONE:
		break;
	case NB_GAMMA_SRGB:
		x = srgb_encode(ag == 1.0f ? x : powf(x, ag));
		break;
	case NB_GAMMA_POWER: {
		/* POV-Ray folds decode-then-encode of two power curves into one exponent. */
		float p = ag / (float)enc->file_gamma;
		if (p != 1.0f)
			x = powf(x, p);
		break;
	}
	}
	if (!(x > 0.0f))
		return 0.0;
	return x < 1.0f ? x : 1.0;
}


int nb_image_remove_stale_temporaries(const char *path)
{
	return path ? nb_atomic_remove_stale(path) : 0;
}

static int has_extension(const char *path, const char *ext)
{
	size_t n = strlen(path), m = strlen(ext);
	return n > m && strcasecmp(path + n - m, ext) == 0;
}

int nb_image_write(const struct nb_image *img, const char *path, int bits, int with_alpha,
		   const struct nb_encoding *enc, struct nb_error *err)
{
	if (!path)
		return nb_error_set(err, NB_ERR_INVALID, "no output file name given");
	if (has_extension(path, ".png"))
		return nb_image_write_png(img, path, bits ? bits : 8, with_alpha, enc, err);
	if (has_extension(path, ".exr")) {
		if (bits != 0 && bits != 16 && bits != 32)
			return nb_error_set(err, NB_ERR_INVALID,
				    "OpenEXR channels are 16 (half) or 32 (float) bits, not %d", bits);
		return nb_image_write_exr(img, path, bits == 32, err);
	}
	return nb_error_set(err, NB_ERR_INVALID,
		    "unknown output file extension in '%s' (use .png or .exr)", path);
}

/* The sRGB curve undone, in double (a decoded value is compared, not written). */
static double srgb_decode(double v)
{
	return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

void nb_image_linearize(struct nb_image *img)
{
	if (!img || img->values == NB_VALUES_LINEAR)
		return;
	const size_t n = (size_t)img->width * (size_t)img->height;
	const int srgb = img->values == NB_VALUES_SRGB;
	const double g = img->decode_gamma > 0 ? img->decode_gamma : 1.0;
	for (size_t i = 0; i < n; i++) {
		float *p = img->rgba + 4 * i;
		for (int c = 0; c < 3; c++) {
			double v = p[c] < 0 ? 0.0 : p[c];
			v = srgb ? srgb_decode(v) : pow(v, g);
			p[c] = (float)(v * p[3]);
		}
	}
	img->values = NB_VALUES_LINEAR;
}
