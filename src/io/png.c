/* png.c: PNG files through libspng, written the way POV-Ray 3.7 writes them.
 *
 * Measured from povray's own files (tests/test_png.c holds the numbers):
 * - a channel is encoded with nb_encoding_apply and quantised as floor(e*max + 0.5) in
 *   float, no dithering;
 * - with alpha, the file holds straight (unassociated) colour: the premultiplied film value
 *   is divided by alpha before encoding, and alpha itself is quantised linearly; where the
 *   colour's grey (0.297 r + 0.589 g + 0.114 b) exceeds alpha, alpha is first raised to
 *   that grey, at most 1 (POV-Ray 3.7's encoder does this to keep highlights and glows);
 * - chunks: gAMA 45455 plus sRGB (intent 0) for the sRGB curve, gAMA 100000/file_gamma
 *   for a power curve, and sBIT. POV-Ray also writes tIME, oFFs and a Comment with the
 *   render date; nimbus leaves those out so that the same render gives the same bytes.
 */
#include "nimbus/image.h"
#include "core/error.h"
#include "io/atomic.h"

#include <errno.h>
#include <math.h>
#include <spng.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* POV-Ray's stand-in for alpha 0 when un-premultiplying, so a fully transparent pixel
 * with some colour still gets a defined (clipped) value. */
#define ALPHA_EPSILON 1.0e-6f

/* POV-Ray's greyscale weights (RED_INTENSITY and its kin), as doubles. */
#define NB_POV_GREY_R 0.297
#define NB_POV_GREY_G 0.589
#define NB_POV_GREY_B 0.114

/* Largest PNG accepted for reading: 2^28 pixels (1 GiB of 16-bit RGBA before decoding). */
#define PNG_MAX_PIXELS (1ull << 28)


static unsigned quantise(float e, unsigned max)
{
	return (unsigned)floorf(e * (float)max + 0.5f);
}

static float clip01(float v)
{
	if (!(v > 0.0f))
		return 0.0f;
	return v < 1.0f ? v : 1.0f;
}

/* Fills `out` with the file's samples (row-major, `nch` channels, 8 or 16 bits in host
 * order as libspng wants them). */
static void encode_pixels(const struct nb_image *img, int bits, int with_alpha,
			  const struct nb_encoding *enc, void *out)
{
	unsigned max = bits == 16 ? 65535u : 255u;
	int nch = with_alpha ? 4 : 3;
	size_t n = (size_t)img->width * (size_t)img->height;
	for (size_t i = 0; i < n; i++) {
		const float *p = img->rgba + 4 * i;
		unsigned q[4];
		float a = clip01(p[3]);
		float scale = 1.0f;
		if (with_alpha) {
			/* A premultiplied colour brighter than its alpha (an emitting medium
			 * in front of a transparent background) would lose its brightness to
			 * clipping; POV-Ray raises alpha to the colour's grey instead. */
			float bright = (float)(NB_POV_GREY_R * p[0] + NB_POV_GREY_G * p[1] +
					       NB_POV_GREY_B * p[2]);
			if (bright > a)
				a = bright < 1.0f ? bright : 1.0f;
		}
		if (with_alpha && a < 1.0f)
			scale = a > 0.0f ? a : ALPHA_EPSILON;
		for (int c = 0; c < 3; c++)
			q[c] = quantise((float)nb_encoding_apply(enc, p[c] / scale), max);
		q[3] = quantise(a, max);
		for (int c = 0; c < nch; c++) {
			if (bits == 16)
				((uint16_t *)out)[i * nch + c] = (uint16_t)q[c];
			else
				((uint8_t *)out)[i * nch + c] = (uint8_t)q[c];
		}
	}
}

void nb_image_encode(const struct nb_image *img, int bits, int with_alpha,
		     const struct nb_encoding *enc, void *out)
{
	encode_pixels(img, bits == 16 ? 16 : 8, with_alpha, enc, out);
}

/* The colour-space chunks POV-Ray writes for this encoding. */
static int set_gamma_chunks(spng_ctx *ctx, const struct nb_encoding *enc)
{
	int r;
	if (enc->mode == NB_GAMMA_POWER && enc->file_gamma > 0.0) {
		return spng_set_gama_int(ctx, (uint32_t)floor(100000.0 / enc->file_gamma + 0.5));
	}
	/* NB_GAMMA_NONE too: POV-Ray's file gamma is still the default sRGB there; only the
	 * working space is taken to be the file's. */
	r = spng_set_gama_int(ctx, 45455);
	if (r == 0)
		r = spng_set_srgb(ctx, 0);
	return r;
}

static int encode_png(FILE *fp, const struct nb_image *img, int bits, int with_alpha,
		      const struct nb_encoding *enc, const void *pixels, size_t size)
{
	spng_ctx *ctx = spng_ctx_new(SPNG_CTX_ENCODER);
	if (!ctx)
		return SPNG_EMEM;
	struct spng_ihdr ihdr = { 0 };
	ihdr.width = (uint32_t)img->width;
	ihdr.height = (uint32_t)img->height;
	ihdr.bit_depth = (uint8_t)bits;
	ihdr.color_type = with_alpha ? SPNG_COLOR_TYPE_TRUECOLOR_ALPHA : SPNG_COLOR_TYPE_TRUECOLOR;
	struct spng_sbit sbit = { 0, (uint8_t)bits, (uint8_t)bits, (uint8_t)bits,
				  (uint8_t)(with_alpha ? bits : 0) };
	char software[] = "nimbus " NB_VERSION_STRING;
	struct spng_text text = { .keyword = "Software", .type = SPNG_TEXT,
				  .length = sizeof software - 1, .text = software };
	int r = spng_set_png_file(ctx, fp);
	/* libspng's defaults (every filter tried per row, zlib level 6) made writing a 640x480
	 * render take 130 ms, longer than some renders; the Sub filter at level 3 takes 27 ms
	 * for files about 13% larger. */
	if (r == 0)
		r = spng_set_option(ctx, SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
	if (r == 0)
		r = spng_set_option(ctx, SPNG_IMG_COMPRESSION_LEVEL, 3);
	if (r == 0)
		r = spng_set_ihdr(ctx, &ihdr);
	if (r == 0)
		r = set_gamma_chunks(ctx, enc);
	if (r == 0)
		r = spng_set_sbit(ctx, &sbit);
	if (r == 0)
		r = spng_set_text(ctx, &text, 1);
	if (r == 0)
		r = spng_encode_image(ctx, pixels, size, SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
	spng_ctx_free(ctx);
	return r;
}

int nb_image_write_png(const struct nb_image *img, const char *path, int bits, int with_alpha,
		       const struct nb_encoding *enc, struct nb_error *err)
{
	if (!img || !img->rgba || img->width < 1 || img->height < 1)
		return nb_error_set(err, NB_ERR_INVALID, "no image to write");
	if (bits != 8 && bits != 16)
		return nb_error_set(err, NB_ERR_INVALID, "PNG files have 8 or 16 bits per channel, not %d",
			    bits);
	struct nb_encoding def = nb_encoding_default();
	if (!enc)
		enc = &def;
	size_t nch = with_alpha ? 4 : 3;
	size_t size = (size_t)img->width * (size_t)img->height * nch * (size_t)(bits / 8);
	void *pixels = malloc(size);
	if (!pixels)
		return nb_error_set(err, NB_ERR_NOMEM, "out of memory for a %dx%d PNG", img->width,
			    img->height);
	encode_pixels(img, bits, with_alpha, enc, pixels);

	struct nb_atomic out;
	int status = nb_atomic_open(&out, path, err);
	if (status == NB_OK) {
		int r = encode_png(out.fp, img, bits, with_alpha, enc, pixels, size);
		if (r != 0) {
			nb_atomic_abort(&out);
			status = nb_error_set(err, r == SPNG_EMEM ? NB_ERR_NOMEM : NB_ERR_IO,
				      "cannot write '%s': %s", path, spng_strerror(r));
		} else {
			status = nb_atomic_commit(&out, err);
		}
	}
	free(pixels);
	return status;
}

/* What decode_png hands back: RGBA16 samples, or for a palette file its indices (one byte
 * each, unpacked from 1, 2, 4 or 8 bits) with the palette and its tRNS alphas. */
struct decoded {
	uint32_t w, h;
	int bits, has_alpha, grey;
	enum nb_values values;
	double decode_gamma;
	uint16_t *rgba16;
	unsigned char *index;
	struct spng_plte plte;
	struct spng_trns trns;
	int has_trns;
};

/* Unpacks the file's rows of `bits`-bit indices (most significant bits first, each row
 * padded to a whole byte) into one byte per pixel, in place from the back, so `buf` must
 * hold w*h bytes. */
static void unpack_indices(unsigned char *buf, uint32_t w, uint32_t h, int bits)
{
	size_t row_bytes = ((size_t)w * (size_t)bits + 7) / 8;
	unsigned mask = (1u << bits) - 1u;
	for (size_t y = h; y-- > 0;) {
		const unsigned char *src = buf + y * row_bytes;
		unsigned char *dst = buf + y * (size_t)w;
		for (size_t x = w; x-- > 0;) {
			size_t bit = x * (size_t)bits;
			unsigned shift = 8u - (unsigned)bits - (unsigned)(bit % 8);
			dst[x] = (unsigned char)((src[bit / 8] >> shift) & mask);
		}
	}
}

/* Decodes into d; returns a libspng code. */
static int decode_png(FILE *fp, struct decoded *d)
{
	spng_ctx *ctx = spng_ctx_new(0);
	if (!ctx)
		return SPNG_EMEM;
	struct spng_ihdr ihdr;
	size_t size = 0;
	memset(d, 0, sizeof *d);
	/* Bounds on what a hostile file can make us allocate. */
	int r = spng_set_image_limits(ctx, 1u << 20, 1u << 20);
	if (r == 0)
		r = spng_set_chunk_limits(ctx, 1u << 26, 1u << 26);
	if (r == 0)
		r = spng_set_png_file(ctx, fp);
	if (r == 0)
		r = spng_get_ihdr(ctx, &ihdr);
	if (r == 0 && (uint64_t)ihdr.width * ihdr.height > PNG_MAX_PIXELS)
		r = SPNG_EWIDTH;
	int indexed = r == 0 && ihdr.color_type == SPNG_COLOR_TYPE_INDEXED;
	if (indexed) {
		/* SPNG_FMT_PNG gives the file's own packed indices. */
		if ((r = spng_get_plte(ctx, &d->plte)) == 0)
			r = spng_decoded_image_size(ctx, SPNG_FMT_PNG, &size);
		size_t need = (size_t)ihdr.width * ihdr.height;
		if (r == 0 && !(d->index = malloc(size > need ? size : need)))
			r = SPNG_EMEM;
		if (r == 0)
			r = spng_decode_image(ctx, d->index, size, SPNG_FMT_PNG, 0);
		if (r == 0) {
			d->has_trns = spng_get_trns(ctx, &d->trns) == 0;
			unpack_indices(d->index, ihdr.width, ihdr.height, ihdr.bit_depth);
		}
	} else if (r == 0) {
		r = spng_decoded_image_size(ctx, SPNG_FMT_RGBA16, &size);
		if (r == 0 && !(d->rgba16 = malloc(size)))
			r = SPNG_EMEM;
		if (r == 0)
			r = spng_decode_image(ctx, d->rgba16, size, SPNG_FMT_RGBA16, SPNG_DECODE_TRNS);
	}
	if (r == 0) {
		d->w = ihdr.width;
		d->h = ihdr.height;
		d->bits = ihdr.bit_depth;
		d->grey = ihdr.color_type == SPNG_COLOR_TYPE_GRAYSCALE ? 1
			  : ihdr.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ? 2 : 0;
		struct spng_trns trns;
		d->has_alpha = ihdr.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ||
			       ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA ||
			       spng_get_trns(ctx, &trns) == 0;
		/* An sRGB chunk, or no gamma information at all, means the sRGB curve; a gAMA
		 * chunk alone gives the file's power curve (POV-Ray writes both chunks for sRGB,
		 * and gAMA alone for a File_Gamma power, docs/povray-behaviour.md). */
		uint8_t intent;
		double gama;
		d->values = NB_VALUES_SRGB;
		if (spng_get_srgb(ctx, &intent) != 0 && spng_get_gama(ctx, &gama) == 0 && gama > 0) {
			d->values = NB_VALUES_GAMMA;
			d->decode_gamma = 1.0 / gama;
		}
	} else {
		free(d->rgba16);
		free(d->index);
		d->rgba16 = NULL;
		d->index = NULL;
	}
	spng_ctx_free(ctx);
	return r;
}

/* A palette image: the palette as RGBA (8-bit values over 255, as libspng's expansion would
 * give them; tRNS alphas for the first entries, 1 for the rest), the colours expanded from
 * it, and the indices kept. An index beyond the palette reads as black, opaque. */
static int fill_indexed(struct nb_image *img, struct decoded *d)
{
	int n = (int)d->plte.n_entries;
	img->n_palette = n;
	img->palette = malloc((size_t)(n > 0 ? n : 1) * 4 * sizeof *img->palette);
	if (!img->palette)
		return 0;
	for (int i = 0; i < n; i++) {
		float *e = img->palette + 4 * i;
		e[0] = (float)d->plte.entries[i].red / 255.0f;
		e[1] = (float)d->plte.entries[i].green / 255.0f;
		e[2] = (float)d->plte.entries[i].blue / 255.0f;
		e[3] = d->has_trns && (uint32_t)i < d->trns.n_type3_entries
			       ? (float)d->trns.type3_alpha[i] / 255.0f : 1.0f;
	}
	size_t px = (size_t)d->w * d->h;
	for (size_t i = 0; i < px; i++) {
		float *c = img->rgba + 4 * i;
		if (d->index[i] < n) {
			memcpy(c, img->palette + 4 * d->index[i], 4 * sizeof *c);
		} else {
			c[0] = c[1] = c[2] = 0.0f;
			c[3] = 1.0f;
		}
	}
	img->index = d->index; /* over-allocated for the packed rows; harmless */
	d->index = NULL;
	return 1;
}

int nb_image_read_png(const char *path, struct nb_image **out, struct nb_error *err)
{
	*out = NULL;
	FILE *fp = fopen(path, "rb");
	if (!fp)
		return nb_error_set(err, NB_ERR_IO, "cannot open '%s': %s", path, strerror(errno));
	struct decoded d;
	int r = decode_png(fp, &d);
	fclose(fp);
	if (r != 0)
		return nb_error_set(err, r == SPNG_EMEM ? NB_ERR_NOMEM : NB_ERR_FORMAT,
			    "cannot read PNG '%s': %s", path, spng_strerror(r));
	struct nb_image *img = nb_image_new((int)d.w, (int)d.h, 0);
	if (img && d.index && !fill_indexed(img, &d)) {
		nb_image_free(img);
		img = NULL;
	}
	if (!img) {
		free(d.rgba16);
		free(d.index);
		return nb_error_set(err, NB_ERR_NOMEM, "out of memory for a %ux%u image", d.w, d.h);
	}
	img->values = d.values;
	img->decode_gamma = d.decode_gamma;
	img->bits = d.bits;
	img->has_alpha = d.has_alpha;
	img->grey = d.grey;
	if (d.rgba16) {
		/* libspng widens every depth to 16 bits by bit replication (v*257 for 8 bits), so
		 * v16/65535 equals v/(2^bits - 1) exactly, for any bit depth. */
		size_t n = (size_t)d.w * d.h * 4;
		for (size_t i = 0; i < n; i++)
			img->rgba[i] = (float)d.rgba16[i] / 65535.0f;
		free(d.rgba16);
	}
	*out = img;
	return NB_OK;
}
