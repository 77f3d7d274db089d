/* exr_rgba.c: OpenEXR files as POV-Ray 3.7's image_map reads them (base/image/openexr.cpp,
 * read): through OpenEXR's RgbaInputFile, whose Rgba pixels are half, into a container
 * that keeps premultiplied alpha; nimbus's image maps hold straight alpha. */
#include <math.h>

#include "io/readers.h"

float nb_half_round(float x)
{
	if (!isfinite(x) || x == 0.0f)
		return x;
	float a = fabsf(x);
	int e;
	frexpf(a, &e); /* a = m * 2^e, m in [0.5, 1) */
	/* ten mantissa bits for normal halves (a >= 2^-14), a fixed 2^-24 step below */
	double step = e - 1 >= -14 ? ldexp(1.0, e - 1 - 10) : ldexp(1.0, -24);
	double r = nearbyint((double)a / step) * step;
	if (r > 65504.0)
		r = INFINITY;
	return (float)(x < 0.0f ? -r : r);
}

int nb_image_read_exr_rgba(const char *path, struct nb_image **out, struct nb_error *err)
{
	int rc = nb_image_read_exr(path, out, err);
	if (rc != NB_OK)
		return rc;
	struct nb_image *img = *out;
	const size_t n = (size_t)img->width * (size_t)img->height * 4;
	for (size_t i = 0; i < n; i++)
		img->rgba[i] = nb_half_round(img->rgba[i]);
	for (size_t i = 0; i < n; i += 4)
		for (int k = 0; k < 3 && img->rgba[i + 3] > 0.0f; k++)
			img->rgba[i + k] /= img->rgba[i + 3];
	img->values = NB_VALUES_LINEAR;
	return NB_OK;
}
