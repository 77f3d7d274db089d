/* test_png.c: PNG encoding against POV-Ray 3.7's own files, round trips, reading every PNG
 * colour type, atomic writes, format dispatch and PSNR (src/io/png.c, image.c, atomic.c).
 *
 * The reference PNGs in tests/data/io were written by povray 3.7.0.10 (make-ref.sh): a
 * 160x120 ramp whose pixel K holds the working value (float)(LO + (HI-LO)*K/19199). The
 * test encodes the same values with nimbus and requires every one of the 19,200 file codes
 * to be identical, for 8 and 16 bits, the default sRGB file gamma, assumed_gamma 2.2,
 * #version 3.6 (no gamma), values outside [0,1], and File_Gamma 1.8 with assumed_gamma 2.2.
 */
#include "nimbus/image.h"

#include <dirent.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tap.h"

#define DATA NB_SRCDIR "/tests/data/io/"

static char tmpdir[256];

static const char *tmp_path(const char *name)
{
	static char buf[512];
	snprintf(buf, sizeof buf, "%s/%s", tmpdir, name);
	return buf;
}

static int exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0;
}

/* Number of entries in a folder besides . and .. */
static int count_entries(const char *dir)
{
	DIR *d = opendir(dir);
	int n = 0;
	struct dirent *e;
	if (!d)
		return -1;
	while ((e = readdir(d)))
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
			n++;
	closedir(d);
	return n;
}

static struct nb_image *read_png(const char *path)
{
	struct nb_image *img = NULL;
	struct nb_error err;
	if (nb_image_read_png(path, &img, &err) != NB_OK)
		printf("# reading %s: %s\n", path, err.message);
	return img;
}

/* The integer code a read-back value came from. */
static unsigned code(float v, int bits)
{
	return (unsigned)lrintf(v * (float)((1u << bits) - 1));
}

/* Writes `img` and reads it back; NULL on failure. */
static struct nb_image *write_read(const struct nb_image *img, int bits, int alpha,
				   const struct nb_encoding *enc)
{
	struct nb_error err;
	const char *p = tmp_path("rt.png");
	if (nb_image_write_png(img, p, bits, alpha, enc, &err) != NB_OK) {
		printf("# write: %s\n", err.message);
		return NULL;
	}
	struct nb_image *back = read_png(p);
	unlink(p);
	return back;
}

static struct nb_encoding encoding(enum nb_gamma_mode mode, double ag, double fg)
{
	struct nb_encoding e = { mode, ag, fg };
	return e;
}

/* The ramp as POV-Ray holds it: pigment values are single-precision colours. */
static struct nb_image *ramp(double lo, double hi)
{
	struct nb_image *img = nb_image_new(160, 120, 0);
	for (int k = 0; k < 160 * 120; k++) {
		float v = (float)(lo + (hi - lo) * k / 19199.0);
		img->rgba[4 * k] = img->rgba[4 * k + 1] = img->rgba[4 * k + 2] = v;
		img->rgba[4 * k + 3] = 1.0f;
	}
	return img;
}

static void check_ramp(const char *file, int bits, double lo, double hi,
		       struct nb_encoding enc)
{
	char path[512];
	snprintf(path, sizeof path, DATA "%s", file);
	struct nb_image *pov = read_png(path);
	struct nb_image *src = ramp(lo, hi);
	struct nb_image *ours = write_read(src, bits, 0, &enc);
	int bad = 0, first = -1;
	for (int k = 0; pov && ours && k < 160 * 120; k++)
		for (int c = 0; c < 3; c++)
			if (code(pov->rgba[4 * k + c], bits) != code(ours->rgba[4 * k + c], bits)) {
				if (first < 0)
					first = k;
				bad++;
			}
	if (!tap_ok(pov && ours && bad == 0, "%s: all 19200 codes equal povray's", file) && first >= 0)
		printf("# %d differ; first at K=%d: povray %u, nimbus %u\n", bad, first,
		       code(pov->rgba[4 * first], bits), code(ours->rgba[4 * first], bits));
	nb_image_free(pov);
	nb_image_free(src);
	nb_image_free(ours);
}

/* Encodes one flat value and returns the first pixel's code. */
static unsigned flat_code(float v, int bits, struct nb_encoding enc)
{
	struct nb_image *img = nb_image_new(2, 2, 0);
	for (int i = 0; i < 4; i++) {
		img->rgba[4 * i] = img->rgba[4 * i + 1] = img->rgba[4 * i + 2] = v;
		img->rgba[4 * i + 3] = 1.0f;
	}
	struct nb_image *back = write_read(img, bits, 0, &enc);
	unsigned c = back ? code(back->rgba[0], bits) : 99999;
	nb_image_free(img);
	nb_image_free(back);
	return c;
}

static void test_measured_constants(void)
{
	struct nb_encoding def = nb_encoding_default();
	/* From povray renders of `background { rgb 0.2 }` and of the ramp (docs/povray-media.md
	 * 6). */
	tap_ok(flat_code(0.2f, 8, def) == 124, "linear 0.2 -> 124/255 (sRGB, not 123 of power 2.2)");
	tap_ok(flat_code(0.2f, 8, encoding(NB_GAMMA_SRGB, 2.2, 2.2)) == 48,
	       "assumed_gamma 2.2: 0.2 -> 48/255");
	tap_ok(flat_code(0.2f, 8, encoding(NB_GAMMA_NONE, 1.0, 2.2)) == 51,
	       "#version 3.6 without assumed_gamma: 0.2 -> 51/255");
	/* Ramp pixels K=506 and K=1423 sit within 0.002 of a rounding tie at 16 bits, where a
	 * double-precision curve gives 11592 and 19777: povray wrote 11593 and 19776. */
	tap_ok(flat_code((float)(506 / 19199.0), 16, def) == 11593, "16-bit tie K=506 -> 11593");
	tap_ok(flat_code((float)(1423 / 19199.0), 16, def) == 19776, "16-bit tie K=1423 -> 19776");
	tap_ok(flat_code((float)(3840 / 19199.0), 16, def) == 31754, "16-bit K=3840 -> 31754");
	tap_ok(flat_code(1.0f / 19199.0f, 16, def) == 44, "16-bit K=1 (linear segment) -> 44");
	tap_ok(flat_code(1.5f, 8, def) == 255 && flat_code(-0.25f, 16, def) == 0,
	       "values outside [0,1] clip to 255 and 0");
	tap_ok(flat_code(NAN, 8, def) == 0, "NaN encodes as 0");
	tap_near(nb_encoding_apply(&def, 1.0), 1.0, 1e-7, "encoding of 1 is 1");
	tap_near(nb_encoding_apply(&def, 0.0031308 / 2), 0.0031308 / 2 * 12.92, 1e-7,
		 "linear segment of the sRGB curve");
}

static void test_ramps(void)
{
	check_ramp("ramp8.png", 8, 0, 1, nb_encoding_default());
	check_ramp("ramp16.png", 16, 0, 1, nb_encoding_default());
	check_ramp("ramp16_ag22.png", 16, 0, 1, encoding(NB_GAMMA_SRGB, 2.2, 2.2));
	check_ramp("ramp16_v36.png", 16, 0, 1, encoding(NB_GAMMA_NONE, 1.0, 2.2));
	check_ramp("ramp16_clip.png", 16, -0.5, 2, nb_encoding_default());
	check_ramp("ramp16_fg18_ag22.png", 16, 0, 1, encoding(NB_GAMMA_POWER, 2.2, 1.8));
}

/* povray +UA writes straight colour: the premultiplied film value divided by alpha. */
static void test_alpha_vs_povray(void)
{
	/* Box of rgbt <0.8,0.4,0.1,0.5> (crossed twice) over background rgbt <.2,.4,.6,BT>. */
	struct nb_image *img = nb_image_new(4, 3, 0);
	const float box05[4] = { 0.625f, 0.35f, 0.15f, 0.875f }; /* BT = 0.5 */
	const float bg05[4] = { 0.1f, 0.2f, 0.3f, 0.5f };
	for (int i = 0; i < 12; i++)
		memcpy(img->rgba + 4 * i, (i % 4) < 2 ? box05 : bg05, sizeof box05);
	struct nb_encoding def = nb_encoding_default();
	struct nb_image *ours = write_read(img, 16, 1, &def);
	struct nb_image *pov = read_png(DATA "alpha16_bt05.png");
	int same = ours && pov;
	for (int i = 0; same && i < 12 * 4; i++)
		same = code(ours->rgba[i], 16) == code(pov->rgba[i], 16);
	if (!tap_ok(same, "+UA, background transmit 0.5: same 16-bit RGBA as povray") && ours && pov)
		printf("# box: povray %u %u %u %u, nimbus %u %u %u %u\n", code(pov->rgba[4], 16),
		       code(pov->rgba[5], 16), code(pov->rgba[6], 16), code(pov->rgba[7], 16),
		       code(ours->rgba[4], 16), code(ours->rgba[5], 16), code(ours->rgba[6], 16),
		       code(ours->rgba[7], 16));
	nb_image_free(ours);
	nb_image_free(pov);

	const float box1[4] = { 0.6f, 0.3f, 0.075f, 0.75f }; /* BT = 1 */
	const float bg1[4] = { 0, 0, 0, 0 };
	for (int i = 0; i < 12; i++)
		memcpy(img->rgba + 4 * i, (i % 4) < 2 ? box1 : bg1, sizeof box1);
	ours = write_read(img, 16, 1, &def);
	pov = read_png(DATA "alpha16_bt1.png");
	same = ours && pov;
	for (int i = 0; same && i < 12 * 4; i++)
		same = code(ours->rgba[i], 16) == code(pov->rgba[i], 16);
	tap_ok(same, "+UA, transparent background: same 16-bit RGBA as povray (59396 43593 22884 49151)");
	nb_image_free(ours);
	nb_image_free(pov);
	nb_image_free(img);
}

/* Where the premultiplied colour's grey exceeds alpha (an emitting medium over a
 * transparent background), POV-Ray's encoder raises alpha to that grey before dividing;
 * measured on a flame (tests/pov/alpha_emission.pov is identical to povray +UA). */
static void test_alpha_boost(void)
{
	struct nb_image *img = nb_image_new(3, 1, 0);
	const float px[3][4] = {
		{ 0.9f, 0.6f, 0.3f, 0.4f },  /* grey 0.6549 > 0.4: alpha 0.6549 */
		{ 2.0f, 1.5f, 1.0f, 0.2f },  /* grey 1.6 > 1: alpha 1, colour clipped */
		{ 0.2f, 0.1f, 0.05f, 0.4f }, /* grey 0.1240 < 0.4: unchanged */
	};
	memcpy(img->rgba, px, sizeof px);
	struct nb_encoding none = encoding(NB_GAMMA_NONE, 1.0, 1.0);
	struct nb_image *back = write_read(img, 16, 1, &none);
	if (!tap_ok(back != NULL, "boosted alpha: written and read"))
		return;
	float g0 = (float)(0.297 * 0.9f + 0.589 * 0.6f + 0.114 * 0.3f);
	tap_ok(code(back->rgba[3], 16) == code(g0, 16), "alpha raised to the colour's grey (%u, want %u)",
	       code(back->rgba[3], 16), code(g0, 16));
	/* The file holds straight colour: the film value over the raised alpha. */
	tap_ok(code(back->rgba[1], 16) == code(0.6f / g0, 16), "colour divided by the raised alpha (%.6f)",
	       back->rgba[1]);
	tap_ok(code(back->rgba[7], 16) == 65535 && code(back->rgba[4], 16) == 65535,
	       "grey above 1: alpha 1 and the colour clipped");
	tap_ok(code(back->rgba[11], 16) == code(0.4f, 16), "a dim colour keeps its alpha");
	nb_image_free(back);
	nb_image_free(img);
}

/* Exact round trips with NB_GAMMA_NONE: every code must come back as itself. */
static void test_round_trips(void)
{
	struct nb_encoding none = encoding(NB_GAMMA_NONE, 1.0, 1.0);
	for (int bits = 8; bits <= 16; bits += 8)
		for (int alpha = 0; alpha <= 1; alpha++) {
			unsigned max = (1u << bits) - 1;
			struct nb_image *img = nb_image_new(37, 29, 0);
			size_t n = 37 * 29;
			for (size_t i = 0; i < n; i++)
				for (int c = 0; c < 4; c++) {
					unsigned v = (unsigned)((i * 4 + c) * 2654435761u % (max + 1));
					img->rgba[4 * i + c] = c == 3 && !alpha ? 1.0f : (float)v / (float)max;
				}
			/* Opaque pixels make straight == premultiplied, so codes survive. */
			if (alpha)
				for (size_t i = 0; i < n; i += 2)
					img->rgba[4 * i + 3] = 1.0f;
			struct nb_image *back = write_read(img, bits, alpha, &none);
			int ok = back && back->width == 37 && back->height == 29;
			double worst = 0;
			for (size_t i = 0; ok && i < n; i++) {
				const float *p = img->rgba + 4 * i;
				float a = p[3];
				/* Colour brighter than alpha raises alpha to its grey
				 * (test_alpha_boost). */
				float bright = (float)(0.297 * p[0] + 0.589 * p[1] + 0.114 * p[2]);
				if (alpha && bright > a)
					a = bright < 1.0f ? bright : 1.0f;
				for (int c = 0; c < 4; c++) {
					float want = c == 3 ? a : img->rgba[4 * i + c];
					float got = back->rgba[4 * i + c];
					if (a == 1.0f || c == 3) {
						ok = ok && code(got, bits) == code(want, bits);
					} else if (a > 0.0f && want <= a) {
						/* straight in the file: got*alpha is the
						 * premultiplied value */
						double d = fabs((double)got * a - want);
						worst = d > worst ? d : worst;
					}
				}
			}
			tap_ok(ok && worst <= 1.0 / max, "%d-bit %s round trip (premultiplied error %.2g)",
			       bits, alpha ? "RGBA" : "RGB", worst);
			nb_image_free(img);
			nb_image_free(back);
		}
}

/* Reads the file's chunk types and the gAMA value; returns a string of 4-letter types. */
static void chunk_list(const char *path, char *types, size_t n, uint32_t *gama)
{
	FILE *f = fopen(path, "rb");
	unsigned char b[8];
	types[0] = 0;
	*gama = 0;
	if (!f || fread(b, 1, 8, f) != 8) {
		if (f)
			fclose(f);
		return;
	}
	while (fread(b, 1, 8, f) == 8) {
		uint32_t len = (uint32_t)b[0] << 24 | b[1] << 16 | b[2] << 8 | b[3];
		if (strlen(types) + 6 < n) {
			strncat(types, (char *)b + 4, 4);
			strcat(types, " ");
		}
		if (!memcmp(b + 4, "gAMA", 4) && len == 4) {
			unsigned char g[4];
			if (fread(g, 1, 4, f) != 4)
				break;
			*gama = (uint32_t)g[0] << 24 | g[1] << 16 | g[2] << 8 | g[3];
			len = 0;
		}
		fseek(f, (long)len + 4, SEEK_CUR);
	}
	fclose(f);
}

static void test_chunks(void)
{
	struct nb_image *img = nb_image_new(3, 2, 0);
	struct nb_error err;
	char types[256];
	uint32_t gama;
	const char *p = tmp_path("chunks.png");
	struct nb_encoding def = nb_encoding_default();
	nb_image_write_png(img, p, 8, 0, &def, &err);
	chunk_list(p, types, sizeof types, &gama);
	tap_ok(gama == 45455 && strstr(types, "sRGB") && strstr(types, "sBIT"),
	       "default encoding: gAMA 45455, sRGB and sBIT as povray writes (%s)", types);
	tap_ok(!strstr(types, "tIME"), "no tIME chunk, so equal renders give equal bytes");
	struct nb_encoding pw = encoding(NB_GAMMA_POWER, 1.0, 1.8);
	nb_image_write_png(img, p, 16, 1, &pw, &err);
	chunk_list(p, types, sizeof types, &gama);
	tap_ok(gama == 55556 && !strstr(types, "sRGB"),
	       "File_Gamma 1.8: gAMA 55556 and no sRGB chunk, as povray writes (%u)", gama);
	unlink(p);
	nb_image_free(img);
}

static int pixel_is(const struct nb_image *img, int i, float r, float g, float b, float a)
{
	const float *p = img->rgba + 4 * i;
	return fabsf(p[0] - r) < 1e-6f && fabsf(p[1] - g) < 1e-6f && fabsf(p[2] - b) < 1e-6f &&
	       fabsf(p[3] - a) < 1e-6f;
}

/* The files written by make-kinds.py; their samples are listed there. */
static void test_read_kinds(void)
{
	struct nb_image *img = read_png(DATA "grey2.png");
	tap_ok(img && img->width == 4 && img->height == 2 && pixel_is(img, 1, 1 / 3.0f, 1 / 3.0f, 1 / 3.0f, 1) &&
	       pixel_is(img, 3, 1, 1, 1, 1) && pixel_is(img, 4, 1, 1, 1, 1) && pixel_is(img, 7, 0, 0, 0, 1),
	       "2-bit grey reads as v/3, alpha 1");
	nb_image_free(img);
	img = read_png(DATA "grey8.png");
	tap_ok(img && pixel_is(img, 2, 124 / 255.0f, 124 / 255.0f, 124 / 255.0f, 1) &&
	       img->rgba[4 * 7] == 128 / 255.0f, "8-bit grey reads as v/255 exactly");
	nb_image_free(img);
	img = read_png(DATA "greya16.png");
	tap_ok(img && pixel_is(img, 1, 1000 / 65535.0f, 1000 / 65535.0f, 1000 / 65535.0f, 32768 / 65535.0f) &&
	       pixel_is(img, 3, 12345 / 65535.0f, 12345 / 65535.0f, 12345 / 65535.0f, 1 / 65535.0f),
	       "16-bit grey+alpha");
	nb_image_free(img);
	img = read_png(DATA "palette.png");
	tap_ok(img && pixel_is(img, 0, 1, 0, 0, 1) && pixel_is(img, 1, 0, 1, 0, 128 / 255.0f) &&
	       pixel_is(img, 3, 10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 1),
	       "palette with tRNS");
	nb_image_free(img);
	img = read_png(DATA "rgb16.png");
	tap_ok(img && pixel_is(img, 1, 15000 / 65535.0f, 20000 / 65535.0f, 25000 / 65535.0f, 1) &&
	       pixel_is(img, 4, 1, 65528 / 65535.0f, 65521 / 65535.0f, 1),
	       "16-bit RGB (big-endian in the file)");
	nb_image_free(img);

	struct nb_error err;
	img = NULL;
	int st = nb_image_read_png(DATA "broken.png", &img, &err);
	tap_ok(st == NB_ERR_FORMAT && !img && err.message[0], "corrupt PNG: NB_ERR_FORMAT (%s)",
	       err.message);
	st = nb_image_read_png(DATA "no-such-file.png", &img, &err);
	tap_ok(st == NB_ERR_IO && !img, "missing PNG: NB_ERR_IO (%s)", err.message);
}

static void test_atomic(void)
{
	struct nb_image *img = nb_image_new(64, 64, 0);
	struct nb_error err;
	for (int i = 0; i < 64 * 64 * 4; i++)
		img->rgba[i] = (float)(((unsigned)i * 2654435761u >> 12) & 1023) / 1023.0f; /* noisy */

	int st = nb_image_write_png(img, "/proc/nimbus-test.png", 8, 0, NULL, &err);
	tap_ok(st == NB_ERR_IO && !exists("/proc/nimbus-test.png"),
	       "unwritable folder (/proc, even for root): NB_ERR_IO, no file (%s)", err.message);
	st = nb_image_write_png(img, tmp_path("missing/out.png"), 8, 0, NULL, &err);
	tap_ok(st == NB_ERR_IO && !exists(tmp_path("missing")), "missing folder: NB_ERR_IO (%s)",
	       err.message);

	/* A failing disk: the file size limit makes write() fail with EFBIG part-way. */
	char dir[512];
	snprintf(dir, sizeof dir, "%s/full", tmpdir);
	mkdir(dir, 0777);
	char target[600];
	snprintf(target, sizeof target, "%s/out.png", dir);
	st = nb_image_write_png(img, target, 8, 0, NULL, &err);
	FILE *f = fopen(target, "rb");
	long good_size = -1;
	if (f) {
		fseek(f, 0, SEEK_END);
		good_size = ftell(f);
		fclose(f);
	}
	tap_ok(st == NB_OK && good_size > 2000, "a first, good write (%ld bytes)", good_size);

	struct rlimit old, lim;
	getrlimit(RLIMIT_FSIZE, &old);
	lim = old;
	lim.rlim_cur = 1000;
	signal(SIGXFSZ, SIG_IGN);
	setrlimit(RLIMIT_FSIZE, &lim);
	st = nb_image_write_png(img, target, 16, 1, NULL, &err);
	setrlimit(RLIMIT_FSIZE, &old);
	f = fopen(target, "rb");
	long size = -1;
	if (f) {
		fseek(f, 0, SEEK_END);
		size = ftell(f);
		fclose(f);
	}
	tap_ok(st == NB_ERR_IO, "disk error during the write: NB_ERR_IO (%s)", err.message);
	tap_ok(size == good_size, "the old target is untouched (%ld bytes)", size);
	tap_ok(count_entries(dir) == 1, "no temporary left behind (%d entries)", count_entries(dir));
	unlink(target);
	tap_ok(count_entries(dir) == 0, "folder empty after removing the target");
	rmdir(dir);
	nb_image_free(img);
}

static void test_dispatch(void)
{
	struct nb_image *img = nb_image_new(4, 4, 0);
	struct nb_error err;
	const char *p = tmp_path("UPPER.PNG");
	tap_ok(nb_image_write(img, p, 0, 0, NULL, &err) == NB_OK && exists(p),
	       ".PNG (any case) writes a PNG, 8 bits by default");
	struct nb_image *back = read_png(p);
	tap_ok(back && back->width == 4, "and it reads back");
	nb_image_free(back);
	unlink(p);
	p = tmp_path("out.jpg");
	tap_ok(nb_image_write(img, p, 8, 0, NULL, &err) == NB_ERR_INVALID && !exists(p),
	       "unknown extension: NB_ERR_INVALID, no file (%s)", err.message);
	tap_ok(nb_image_write_png(img, tmp_path("x.png"), 12, 0, NULL, &err) == NB_ERR_INVALID,
	       "12-bit PNG refused");
	nb_image_free(img);
	tap_ok(nb_image_new(0, 5, 0) == NULL && nb_image_new(5, -1, 1) == NULL,
	       "nb_image_new refuses empty sizes");
	img = nb_image_new(3, 2, 1);
	tap_ok(img && img->depth && img->depth[5] == 0 && img->rgba[23] == 0,
	       "nb_image_new clears colour and depth");
	nb_image_free(img);
}

/* What the reader says of a file's values, and decoding them to linear light. */
static void test_linearize(void)
{
	struct nb_image *img = nb_image_new(2, 1, 0);
	tap_ok(img && img->values == NB_VALUES_LINEAR && img->has_alpha && img->bits == 0,
	       "images made in memory are linear, with alpha");
	if (!img)
		return;
	float v[8] = {0.5f, 0.04f, 1.0f, 1.0f, 0.5f, 0.5f, 0.5f, 0.5f};
	memcpy(img->rgba, v, sizeof v);
	img->values = NB_VALUES_SRGB;
	nb_image_linearize(img);
	double half = pow((0.5 + 0.055) / 1.055, 2.4);
	tap_ok(img->values == NB_VALUES_LINEAR && fabs(img->rgba[0] - half) < 1e-7 &&
		       fabs(img->rgba[1] - 0.04 / 12.92) < 1e-9 && img->rgba[2] == 1.0f &&
		       img->rgba[3] == 1.0f,
	       "sRGB: 0.5 -> %.6f, 0.04 -> 0.04/12.92 (the linear toe), 1 -> 1", half);
	tap_ok(fabs(img->rgba[4] - 0.5 * half) < 1e-7 && img->rgba[7] == 0.5f,
	       "decoded colour is premultiplied by the straight alpha, alpha kept");
	memcpy(img->rgba, v, sizeof v);
	img->values = NB_VALUES_GAMMA;
	img->decode_gamma = 1.8;
	nb_image_linearize(img);
	tap_ok(fabs(img->rgba[0] - pow(0.5, 1.8)) < 1e-7 && fabs(img->rgba[4] - 0.5 * pow(0.5, 1.8)) < 1e-7,
	       "a power curve: 0.5^1.8");
	float keep = img->rgba[0];
	nb_image_linearize(img);
	tap_ok(img->rgba[0] == keep, "a linear image is left as it is");
	nb_image_free(img);

	/* The reader's account of povray's files (tests/data/io/README). */
	struct { const char *file; enum nb_values values; double gamma; int bits, alpha; } f[] = {
		{"ramp16.png", NB_VALUES_SRGB, 0, 16, 0},
		{"ramp8.png", NB_VALUES_SRGB, 0, 8, 0},
		{"ramp16_fg18_ag22.png", NB_VALUES_GAMMA, 100000.0 / 55556.0, 16, 0},
		{"alpha16_bt1.png", NB_VALUES_SRGB, 0, 16, 1},
		{"grey2.png", NB_VALUES_SRGB, 0, 2, 0},
	};
	for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
		char path[512];
		snprintf(path, sizeof path, "%s%s", DATA, f[i].file);
		struct nb_image *im = read_png(path);
		tap_ok(im && im->values == f[i].values && fabs(im->decode_gamma - f[i].gamma) < 1e-9 &&
			       im->bits == f[i].bits && im->has_alpha == f[i].alpha,
		       "%s: values %d, decode gamma %g, %d bits, alpha %d", f[i].file,
		       im ? (int)im->values : -1, im ? im->decode_gamma : -1, im ? im->bits : -1,
		       im ? im->has_alpha : -1);
		nb_image_free(im);
	}
}

int main(void)
{
	const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
	snprintf(tmpdir, sizeof tmpdir, "%s/test_png.XXXXXX", base);
	if (!mkdtemp(tmpdir)) {
		printf("Bail out! cannot create a temporary folder\n");
		return 1;
	}
	test_measured_constants();
	test_ramps();
	test_alpha_vs_povray();
	test_alpha_boost();
	test_round_trips();
	test_chunks();
	test_read_kinds();
	test_atomic();
	test_dispatch();
	test_linearize();
	rmdir(tmpdir);
	return tap_done();
}
