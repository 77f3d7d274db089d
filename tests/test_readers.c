/* test_readers.c: the Targa, PPM/PGM, Radiance HDR and GIF readers (src/io/readers.h)
 * against the known pixel values of the pictures tests/data/io/make-formats.py writes into
 * tests/pov, plus small files written here for POV-Ray's corner cases (a Targa run that
 * passes a row end, RGBE decoding), and half-precision rounding for EXR image maps. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/readers.h"
#include "tap.h"

#define POV NB_SRCDIR "/tests/pov/"

static struct nb_image *load(int (*read)(const char *, struct nb_image **, struct nb_error *),
			     const char *path)
{
	struct nb_image *img = NULL;
	struct nb_error err;
	memset(&err, 0, sizeof err);
	if (read(path, &img, &err) != NB_OK)
		printf("# %s: %s\n", path, err.message);
	return img;
}

static const float *px(const struct nb_image *img, int x, int y)
{
	return img->rgba + 4 * ((size_t)y * (size_t)img->width + (size_t)x);
}

/* The make-formats.py pattern at (x, y), row 0 the top. */
static void pattern(int x, int y, float out[3])
{
	out[0] = (float)(16 * x + y) / 255.0f;
	out[1] = (float)(255 - (16 * y + x)) / 255.0f;
	out[2] = (float)((x * y * 7 + 40) % 256) / 255.0f;
}

static int same_pattern(const struct nb_image *img)
{
	for (int y = 0; y < 16; y++)
		for (int x = 0; x < 16; x++) {
			float want[3];
			pattern(x, y, want);
			if (memcmp(px(img, x, y), want, sizeof want) != 0)
				return 0;
		}
	return 1;
}

static void write_file(const char *path, const void *data, size_t n)
{
	FILE *fp = fopen(path, "wb");
	if (fp) {
		fwrite(data, 1, n, fp);
		fclose(fp);
	}
}

static void test_tga(const char *tmp)
{
	struct nb_image *a = load(nb_image_read_tga, POV "fmt_rgb24.tga");
	tap_ok(a && a->width == 16 && same_pattern(a) && px(a, 3, 2)[3] == 1.0f &&
	       a->values == NB_VALUES_SRGB && !a->has_alpha, "tga: 24-bit bottom-up rows");
	struct nb_image *b = load(nb_image_read_tga, POV "fmt_rgba32_top.tga");
	tap_ok(b && same_pattern(b) && px(b, 5, 7)[3] == 85.0f / 255.0f && b->has_alpha,
	       "tga: 32-bit top-down with alpha");
	struct nb_image *c = load(nb_image_read_tga, POV "fmt_rgb16.tga");
	tap_ok(c && px(c, 1, 0)[0] == 16.0f / 255.0f && px(c, 1, 0)[1] == 248.0f / 255.0f &&
	       px(c, 1, 0)[2] == 40.0f / 255.0f && px(c, 1, 0)[3] == 1.0f && px(c, 0, 0)[3] == 0.0f,
	       "tga: 16-bit 5:5:5 shifted up, top bit alpha");
	struct nb_image *d = load(nb_image_read_tga, POV "fmt_cmap.tga");
	struct nb_image *e = load(nb_image_read_tga, POV "fmt_cmap_rle.tga");
	tap_ok(d && d->index && d->n_palette == 16 && d->index[9 * 16 + 5] == 9 &&
	       d->palette[36] == 221.0f / 255.0f && d->palette[37] == 135.0f / 255.0f &&
	       d->palette[38] == 111.0f / 255.0f && px(d, 5, 9)[0] == d->palette[36],
	       "tga: colour-mapped indices and map");
	tap_ok(e && e->index && memcmp(d->index, e->index, 256) == 0,
	       "tga: RLE colour-mapped, top-down, as the raw file");
	/* 2x2 top-down RLE: one run of 4 red pixels. POV-Ray writes it all into row 0. */
	unsigned char rle[18 + 4] = {0, 0, 10};
	rle[12] = rle[14] = 2;
	rle[16] = 24;
	rle[17] = 0x20;
	rle[18] = 0x83;
	rle[19] = 0, rle[20] = 0, rle[21] = 255;
	char path[4096];
	snprintf(path, sizeof path, "%s/test_readers_run.tga", tmp);
	write_file(path, rle, sizeof rle);
	struct nb_image *f = load(nb_image_read_tga, path);
	tap_ok(f && px(f, 1, 0)[0] == 1.0f && px(f, 0, 1)[0] == 0.0f && px(f, 0, 1)[3] == 1.0f,
	       "tga: a run past a row end stays on its row; the rest is opaque black");
	remove(path);
	nb_image_free(a), nb_image_free(b), nb_image_free(c), nb_image_free(d), nb_image_free(e);
	nb_image_free(f);
}

static void test_pnm(void)
{
	struct nb_image *a = load(nb_image_read_pnm, POV "fmt_p6.ppm");
	struct nb_image *b = load(nb_image_read_pnm, POV "fmt_p3.ppm");
	tap_ok(a && b && same_pattern(a) && same_pattern(b) && a->values == NB_VALUES_WORKING &&
	       a->bits == 8 && !a->grey, "ppm: P6 and P3 values over 255, working-space values");
	struct nb_image *c = load(nb_image_read_pnm, POV "fmt_p6_16.ppm");
	tap_ok(c && c->bits == 16 && px(c, 2, 1)[0] == (float)((16 * 2 + 1) * 257 - 6) / 65535.0f,
	       "ppm: 16-bit samples, most significant byte first");
	struct nb_image *d = load(nb_image_read_pnm, POV "fmt_p2.pgm");
	struct nb_image *e = load(nb_image_read_pnm, POV "fmt_p5.pgm");
	tap_ok(d && e && d->grey == 1 && px(d, 3, 5)[0] == (float)((3 * 16 + 15) % 256 / 4) / 63.0f &&
	       px(d, 3, 5)[2] == px(d, 3, 5)[0] && px(e, 3, 5)[1] == 63.0f / 255.0f,
	       "pgm: P2 over its maxval 63, P5 over 255");
	nb_image_free(a), nb_image_free(b), nb_image_free(c), nb_image_free(d), nb_image_free(e);
}

static void test_hdr(const char *tmp)
{
	const char head[] = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n";
	unsigned char buf[sizeof head - 1 + 8];
	memcpy(buf, head, sizeof head - 1);
	const unsigned char pix[8] = {128, 64, 0, 129, 0, 0, 0, 0};
	memcpy(buf + sizeof head - 1, pix, 8);
	char path[4096];
	snprintf(path, sizeof path, "%s/test_readers.hdr", tmp);
	write_file(path, buf, sizeof buf);
	struct nb_image *a = load(nb_image_read_hdr, path);
	tap_ok(a && a->width == 2 && a->height == 1 && px(a, 0, 0)[0] == 128.5f / 128.0f &&
	       px(a, 0, 0)[1] == 64.5f / 128.0f && px(a, 0, 0)[2] == 0.5f / 128.0f &&
	       px(a, 1, 0)[0] > 0.0f && px(a, 1, 0)[0] < 1e-40f && a->values == NB_VALUES_LINEAR,
	       "hdr: (m + 0.5) * 2^(e - 136), even for e = 0");
	remove(path);
	struct nb_image *b = load(nb_image_read_hdr, POV "fmt_rle.hdr");
	struct nb_image *c = load(nb_image_read_hdr, POV "fmt_flat.hdr");
	tap_ok(b && c && b->width == 16 && memcmp(b->rgba, c->rgba, 16 * 16 * 4 * sizeof(float)) == 0 &&
	       px(b, 15, 15)[0] > 1.0f, "hdr: run-length scanlines as the flat file");
	nb_image_free(a), nb_image_free(b), nb_image_free(c);
}

static void test_gif(void)
{
	struct nb_image *a = load(nb_image_read_gif, POV "fmt_pal.gif");
	tap_ok(a && a->index && a->n_palette == 16 && a->index[9 * 16 + 5] == 9 &&
	       a->palette[4 * 5 + 3] == 0.0f && a->palette[4 * 6 + 3] == 1.0f &&
	       a->palette[4 * 9] == 221.0f / 255.0f && a->values == NB_VALUES_SRGB,
	       "gif: indices, global colour map, transparent entry");
	nb_image_free(a);
}

static void test_half(void)
{
	tap_ok(nb_half_round(1.0f + 1.0f / 4096.0f) == 1.0f &&
	       nb_half_round(1.0f + 3.0f / 2048.0f) == 1.0f + 2.0f / 1024.0f &&
	       nb_half_round(70000.0f) > 1e30f && nb_half_round(0x1p-25f) == 0.0f &&
	       nb_half_round(3 * 0x1p-25f) == 0x1p-23f && nb_half_round(-0.1f) == -0.0999755859375f,
	       "half rounding: ties to even, subnormals, overflow");
}

int main(void)
{
	const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
	test_tga(tmp);
	test_pnm();
	test_hdr(tmp);
	test_gif();
	test_half();
	return tap_done();
}
