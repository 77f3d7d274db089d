/* image_map.c: image_map pigments as POV-Ray 3.7 samples them (imageutil.cpp: map_pos and
 * its planar, spherical, cylindrical and torus mappers, no interpolation, bilinear and
 * normalised-distance interpolation). */
#include "texture/image_map.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>

/* POV-Ray adds this to image coordinates before wrapping them (its EPSILON). */
#define IMAGE_EPSILON 1.0e-10
#define TWO_PI (2.0 * M_PI)

/* v wrapped into [0, size). */
static double wrap(double v, double size)
{
	v = fmod(v, size);
	if (v < 0.0)
		v += size;
	if (v >= size)
		v = 0.0;
	return v;
}

/* Angle of (x, z) from +x in the xz plane, counter-clockwise seen from +y, in [0, 2pi). */
static double xz_angle(double x, double z, double len)
{
	if (z == 0.0)
		return x > 0.0 ? 0.0 : M_PI;
	double theta = acos(fmax(-1.0, fmin(1.0, x / len)));
	return z < 0.0 ? TWO_PI - theta : theta;
}

/* Image coordinates (pixels, before wrapping) of q; returns 0 when q maps to no point. */
static int map_coords(const struct nb_image_map *im, nb_vec3 q, double w, double h, double *u,
		      double *v)
{
	double x = q.x, y = q.y, z = q.z, len;
	switch (im->map_type) {
	case 1: /* spherical */
		len = sqrt(x * x + y * y + z * z);
		if (len == 0.0)
			return 0;
		x /= len;
		y /= len;
		z /= len;
		len = sqrt(x * x + z * z);
		*u = (len == 0.0 ? 0.0 : xz_angle(x, z, len) / TWO_PI) * w;
		*v = (0.5 + asin(fmax(-1.0, fmin(1.0, y))) / M_PI) * h;
		return 1;
	case 2: /* cylindrical */
		if (im->once && (y < 0.0 || y > 1.0))
			return 0;
		*v = fmod(y * h, h);
		len = sqrt(x * x + y * y + z * z);
		if (len == 0.0)
			return 0;
		x /= len;
		z /= len;
		len = sqrt(x * x + z * z);
		if (len == 0.0)
			return 0;
		*u = xz_angle(x, z, len) / TWO_PI * w;
		return 1;
	case 5: { /* torus, major radius 1 */
		len = sqrt(x * x + z * z);
		if (len == 0.0)
			return 0;
		double theta = -xz_angle(x, z, len);
		x = len - 1.0;
		len = sqrt(x * x + y * y);
		double phi = len == 0.0 ? 0.0 : acos(fmax(-1.0, fmin(1.0, -x / len)));
		if (y > 0.0)
			phi = TWO_PI - phi;
		*u = -theta / TWO_PI * w;
		*v = phi / TWO_PI * h;
		return 1;
	}
	default: /* planar: x across, y up */
		if (im->once && (x < 0.0 || x > 1.0 || y < 0.0 || y > 1.0))
			return 0;
		*u = fmod(x * w, w);
		*v = fmod(y * h, h);
		return 1;
	}
}

/* A file value as linear light: POV-Ray 3.7 decodes PNG images without gamma information
 * with the sRGB curve (measured: test.png's palette value 85/255 renders as 0.0908 with
 * assumed_gamma 1), and with `gamma g` as v^g. */
static double srgb_decode(double x)
{
	return x <= 0.04045 ? x / 12.92 : pow((x + 0.055) / 1.055, 2.4);
}

/* The sRGB curve at the 256 values an 8-bit file gives (images hold v16 / 65535 and libspng
 * widens 8-bit samples to v8 * 257): each key with its decoded value, the same pow, so a
 * lookup that finds its key equal gives the same bits as the curve. */
static struct {
	float key[256];
	double value[256];
} srgb8;
static pthread_once_t srgb8_once = PTHREAD_ONCE_INIT;
static _Atomic int srgb8_ready;

static void build_srgb8(void)
{
	for (int k = 0; k < 256; k++) {
		srgb8.key[k] = (float)(k * 257) / 65535.0f;
		srgb8.value[k] = srgb_decode(srgb8.key[k]);
	}
	atomic_store_explicit(&srgb8_ready, 1, memory_order_release);
}

/* The file's value as linear light, by the file's curve: `gamma g` (v^g), the value as it
 * is (gamma 1, which scenes before #version 3.7 get), a PNG's gAMA power, or the sRGB curve
 * (PNG with an sRGB chunk or no gamma information). */
static double file_decode(const struct nb_image_map *im, float v)
{
	double x = v;
	/* pow(x, 1) is x for every value an image holds (v16 / 65535; test_texture checks all
	 * 65536 against libm). */
	if (im->gamma == 1.0f)
		return x;
	if (im->gamma > 0.0f)
		return pow(x, (double)im->gamma);
	if (im->image->values == NB_VALUES_LINEAR || im->image->values == NB_VALUES_WORKING)
		return x;
	if (im->image->values == NB_VALUES_GAMMA)
		return pow(x, im->image->decode_gamma);
	float s = v * 255.0f;
	if (s >= 0.0f && s <= 255.0f) {
		if (!atomic_load_explicit(&srgb8_ready, memory_order_acquire))
			pthread_once(&srgb8_once, build_srgb8);
		int k = (int)(s + 0.5f);
		if (srgb8.key[k] == v)
			return srgb8.value[k];
	}
	return srgb_decode(x);
}

/* A file value in the scene's working space. POV-Ray 3.7 transcodes image_map colours from
 * the file's curve to assumed_gamma's power curve (linear^(1/assumed_gamma), in single
 * precision as it computes it). A grey PNG of 8 bits or fewer it reads as a palette of
 * such values stored into an 8-bit grey picture through its RGB-to-grey weights, in single
 * precision and truncated, so 85/255 reads back as 84/255 even untranscoded
 * (docs/povray-behaviour.md, "Image files and gamma"). */
static double decode(const struct nb_image_map *im, float v)
{
	/* PPM and PGM values are working-space values unless `gamma` says otherwise. */
	if (im->image->values == NB_VALUES_WORKING && im->gamma == 0.0f)
		return v;
	double x = file_decode(im, v);
	if (im->working_gamma > 0.0f)
		x = powf(fmaxf((float)x, 0.0f), 1.0f / im->working_gamma);
	if (im->grey_store8) {
		float g = fminf(fmaxf((float)x, 0.0f), 1.0f);
		float grey = g * 0.297f + g * 0.589f + g * 0.114f;
		x = (double)((float)(unsigned char)(grey * 255.0f) / 255.0f);
	}
	return x;
}

/* Pixel (ix, iy), row 0 at the top, decoded to linear, with alpha as transmit and the
 * `filter all` / `transmit all` amounts added; a palette image's pixel takes its entry's
 * filter and transmit instead (POV-Ray's no_interpolation). Off-image indices wrap, or
 * clamp to the edge for `once` images. */
static struct nb_color pixel(const struct nb_image_map *im, int ix, int iy)
{
	const struct nb_image *img = im->image;
	if (im->once) {
		ix = ix < 0 ? 0 : ix >= img->width ? img->width - 1 : ix;
		iy = iy < 0 ? 0 : iy >= img->height ? img->height - 1 : iy;
	} else {
		ix %= img->width;
		iy %= img->height;
		if (ix < 0)
			ix += img->width;
		if (iy < 0)
			iy += img->height;
	}
	const float *px = img->rgba + 4 * ((size_t)iy * (size_t)img->width + (size_t)ix);
	struct nb_color c = {decode(im, px[0]), decode(im, px[1]), decode(im, px[2]), 0.0,
			     1.0 - px[3]};
	if (im->palette_ft) {
		unsigned e = img->index[(size_t)iy * (size_t)img->width + (size_t)ix];
		if ((int)e < img->n_palette) {
			c.f = im->palette_ft[2 * e];
			c.t = im->palette_ft[2 * e + 1];
		}
		return c;
	}
	c.f += im->filter_all;
	c.t += im->transmit_all;
	return c;
}

static struct nb_color weighted(struct nb_color sum, struct nb_color c, double w)
{
	return (struct nb_color){sum.r + c.r * w, sum.g + c.g * w, sum.b + c.b * w,
				 sum.f + c.f * w, sum.t + c.t * w};
}

/* The weights of the four pixels around a point at fractions (p, q) between them, in the
 * order (ix, iy), (ix - 1, iy), (ix, iy - 1), (ix - 1, iy - 1): bilinear, or (4) normalised
 * inverse squared distance. */
static void corner_weights(int interpolate, double p, double q, double f[4])
{
	if (interpolate == 4) {
		double w[4] = {1.0 / ((1 - p) * (1 - p) + (1 - q) * (1 - q)),
			       1.0 / (p * p + (1 - q) * (1 - q)),
			       1.0 / ((1 - p) * (1 - p) + q * q),
			       1.0 / (p * p + q * q)};
		double sum = w[0] + w[1] + w[2] + w[3];
		for (int i = 0; i < 4; i++)
			f[i] = w[i] / sum;
	} else {
		f[0] = p * q;
		f[1] = (1 - p) * q;
		f[2] = p * (1 - q);
		f[3] = (1 - p) * (1 - q);
	}
}

/* POV-Ray's Interp: the four pixels around (x, y) shifted by half a pixel, weighted
 * bilinearly (2) or by normalised inverse squared distance (4). */
static struct nb_color interpolate(const struct nb_image_map *im, double x, double y)
{
	x += 0.5;
	y += 0.5;
	int ix = (int)x, iy = (int)y;
	double p = x - ix, q = y - iy;
	double f[4];
	corner_weights(im->interpolate, p, q, f);
	struct nb_color c = {0, 0, 0, 0, 0};
	c = weighted(c, pixel(im, ix, iy), f[0]);
	c = weighted(c, pixel(im, ix - 1, iy), f[1]);
	c = weighted(c, pixel(im, ix, iy - 1), f[2]);
	c = weighted(c, pixel(im, ix - 1, iy - 1), f[3]);
	return c;
}

int nb_image_map_locate(const struct nb_image_map *im, nb_vec3 q, double *x, double *y)
{
	const struct nb_image *img = im->image;
	if (!img || img->width <= 0 || img->height <= 0)
		return 0;
	double w = img->width, h = img->height, u = 0.0, v = 0.0;
	if (!map_coords(im, q, w, h, &u, &v))
		return 0;
	u += IMAGE_EPSILON;
	v += IMAGE_EPSILON;
	if (im->once && (u >= w || v >= h || u < 0.0 || v < 0.0))
		return 0;
	*x = wrap(u, w);
	*y = wrap(-v, h); /* image rows run down, pattern y runs up */
	return 1;
}

struct nb_color nb_image_map_sample(const struct nb_image_map *im, double x, double y)
{
	if (im->interpolate == 2 || im->interpolate == 4)
		return interpolate(im, x, y);
	return pixel(im, (int)x, (int)y);
}

/* The palette index of pixel (ix, iy), wrapped or clamped as pixel() does. */
static int pixel_index(const struct nb_image_map *im, int ix, int iy)
{
	const struct nb_image *img = im->image;
	if (im->once) {
		ix = ix < 0 ? 0 : ix >= img->width ? img->width - 1 : ix;
		iy = iy < 0 ? 0 : iy >= img->height ? img->height - 1 : iy;
	} else {
		ix %= img->width;
		iy %= img->height;
		if (ix < 0)
			ix += img->width;
		if (iy < 0)
			iy += img->height;
	}
	return img->index[(size_t)iy * (size_t)img->width + (size_t)ix];
}

int nb_image_map_sample_index(const struct nb_image_map *im, double x, double y)
{
	if (!im->image->index)
		return -1;
	if (im->interpolate != 2 && im->interpolate != 4)
		return pixel_index(im, (int)x, (int)y);
	/* The corners' indices weighted as interpolate() weights their colours, truncated. */
	x += 0.5;
	y += 0.5;
	int ix = (int)x, iy = (int)y;
	double p = x - ix, q = y - iy, f[4];
	corner_weights(im->interpolate, p, q, f);
	double v = pixel_index(im, ix, iy) * f[0] + pixel_index(im, ix - 1, iy) * f[1] +
		   pixel_index(im, ix, iy - 1) * f[2] + pixel_index(im, ix - 1, iy - 1) * f[3];
	return (int)v;
}

int nb_image_map_eval(const struct nb_image_map *im, nb_vec3 q, struct nb_color *out)
{
	double x, y;
	*out = (struct nb_color){1, 1, 1, 0, 1};
	if (!nb_image_map_locate(im, q, &x, &y))
		return 0;
	*out = nb_image_map_sample(im, x, y);
	return 1;
}
