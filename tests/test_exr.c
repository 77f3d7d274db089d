/* test_exr.c: OpenEXR round trips (half and float, alpha and Z), binding channels by name,
 * atomic writes and errors (src/io/exr.c). Without OpenEXR, checks the stubs instead. */
#include "config.h"
#include "nimbus/image.h"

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

#ifdef HAVE_OPENEXR
#include <openexr.h>

/* A deterministic spread of values: signs, tiny, huge, fractions. */
static float sample(size_t i, int c)
{
	uint32_t h = (uint32_t)(i * 4 + (size_t)c) * 2654435761u;
	float v = (float)(h >> 8) / (float)(1 << 24); /* [0,1) */
	switch (h % 5) {
	case 0: return v;
	case 1: return -v * 3.0f;
	case 2: return v * 1000.0f;
	case 3: return v * 1e-3f;
	default: return (float)(h % 2048) / 1024.0f; /* exact in half */
	}
}

static struct nb_image *make_image(int w, int h, int depth)
{
	struct nb_image *img = nb_image_new(w, h, depth);
	size_t n = (size_t)w * h;
	for (size_t i = 0; i < n; i++) {
		for (int c = 0; c < 4; c++)
			img->rgba[4 * i + c] = sample(i, c);
		if (depth)
			img->depth[i] = i % 7 == 0 ? INFINITY : sample(i, 5) * 100.0f;
	}
	return img;
}

static struct nb_image *write_read(const struct nb_image *img, int use_float, const char *name)
{
	struct nb_error err;
	struct nb_image *back = NULL;
	const char *p = tmp_path(name);
	if (nb_image_write_exr(img, p, use_float, &err) != NB_OK) {
		printf("# write: %s\n", err.message);
		return NULL;
	}
	if (nb_image_read_exr(p, &back, &err) != NB_OK)
		printf("# read: %s\n", err.message);
	return back;
}

/* Largest error relative to max(|want|, 2^-14) (half's smallest normal). */
static double worst_error(const struct nb_image *a, const struct nb_image *b, int depth)
{
	size_t n = (size_t)a->width * a->height;
	double worst = 0;
	for (size_t i = 0; i < n * 4; i++) {
		double want = a->rgba[i], got = b->rgba[i];
		double d = fabs(got - want) / fmax(fabs(want), 6.103515625e-05);
		worst = d > worst ? d : worst;
	}
	for (size_t i = 0; depth && i < n; i++) {
		if (isinf(a->depth[i]) != isinf(b->depth[i]))
			return INFINITY;
		if (!isinf(a->depth[i]) && a->depth[i] != b->depth[i])
			return INFINITY; /* Z is float in the file: exact */
	}
	return worst;
}

static void test_round_trips(void)
{
	struct nb_image *img = make_image(53, 41, 1); /* not a multiple of the 16-line chunk */
	struct nb_image *back = write_read(img, 1, "float.exr");
	tap_ok(back && back->width == 53 && back->height == 41 && back->depth &&
	       memcmp(back->rgba, img->rgba, 53 * 41 * 16) == 0 && worst_error(img, back, 1) == 0,
	       "float RGBA + Z round trip is bit-exact (incl. Z = +inf)");
	nb_image_free(back);

	back = write_read(img, 0, "half.exr");
	double e = back ? worst_error(img, back, 1) : INFINITY;
	tap_ok(back && back->depth && e <= 1.0 / 2048, "half round trip within half precision "
	       "(worst relative error %.3g, bound 2^-11), Z exact", e);
	size_t n_exact = 0, n_bad = 0;
	for (size_t i = 0; back && i < 53 * 41; i++)
		for (int c = 0; c < 4; c++) {
			uint32_t h = (uint32_t)(i * 4 + (size_t)c) * 2654435761u;
			if (h % 5 == 4) {
				n_exact++;
				n_bad += back->rgba[4 * i + c] != img->rgba[4 * i + c];
			}
		}
	tap_ok(back && n_exact > 1000 && n_bad == 0,
	       "values exact in half come back exactly (%zu checked)", n_exact);
	nb_image_free(back);
	nb_image_free(img);

	img = make_image(7, 3, 0);
	back = write_read(img, 1, "nodepth.exr");
	tap_ok(back && !back->depth && memcmp(back->rgba, img->rgba, 7 * 3 * 16) == 0,
	       "without depth: no Z channel, RGBA exact");
	nb_image_free(back);
	nb_image_free(img);
}

/* The channel list of a file, as the file stores it. */
static void channel_names(const char *path, char *out, size_t n, int *types)
{
	exr_context_t ctx;
	exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
	const exr_attr_chlist_t *list;
	out[0] = 0;
	*types = 0;
	if (exr_start_read(&ctx, path, &init) != EXR_ERR_SUCCESS)
		return;
	if (exr_get_channels(ctx, 0, &list) == EXR_ERR_SUCCESS)
		for (int i = 0; i < list->num_channels; i++) {
			if (strlen(out) + 4 < n)
				strcat(out, list->entries[i].name.str);
			*types |= 1 << list->entries[i].pixel_type;
		}
	exr_compression_t comp;
	if (exr_get_compression(ctx, 0, &comp) == EXR_ERR_SUCCESS && comp == EXR_COMPRESSION_ZIP)
		*types |= 1 << 8;
	exr_finish(&ctx);
}

/* Writes a file with the given channels (each filled with its value) with the library
 * directly, as another program would. */
static int write_custom(const char *path, int w, int h, const char *const *names,
			const float *values, int n)
{
	exr_context_t ctx;
	exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
	int part;
	float *planes = malloc(sizeof(float) * (size_t)(w * h * n));
	for (int c = 0; c < n; c++)
		for (int i = 0; i < w * h; i++)
			planes[c * w * h + i] = values[c] + (float)i / 1024.0f;
	exr_result_t r = exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init);
	if (r == EXR_ERR_SUCCESS)
		r = exr_add_part(ctx, "custom", EXR_STORAGE_SCANLINE, &part);
	if (r == EXR_ERR_SUCCESS)
		r = exr_initialize_required_attr_simple(ctx, part, w, h, EXR_COMPRESSION_PIZ);
	for (int c = 0; c < n && r == EXR_ERR_SUCCESS; c++)
		r = exr_add_channel(ctx, part, names[c], EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LINEAR, 1, 1);
	if (r == EXR_ERR_SUCCESS)
		r = exr_write_header(ctx);
	int32_t lines = 1;
	if (r == EXR_ERR_SUCCESS)
		r = exr_get_scanlines_per_chunk(ctx, part, &lines);
	exr_encode_pipeline_t enc;
	memset(&enc, 0, sizeof enc);
	for (int y = 0; y < h && r == EXR_ERR_SUCCESS; y += lines) {
		exr_chunk_info_t ci;
		r = exr_write_scanline_chunk_info(ctx, part, y, &ci);
		if (r == EXR_ERR_SUCCESS)
			r = y == 0 ? exr_encoding_initialize(ctx, part, &ci, &enc)
				   : exr_encoding_update(ctx, part, &ci, &enc);
		for (int c = 0; c < enc.channel_count && r == EXR_ERR_SUCCESS; c++) {
			int k = 0;
			while (k < n && strcmp(names[k], enc.channels[c].channel_name))
				k++;
			enc.channels[c].user_data_type = EXR_PIXEL_FLOAT;
			enc.channels[c].user_bytes_per_element = 4;
			enc.channels[c].user_pixel_stride = 4;
			enc.channels[c].user_line_stride = 4 * w;
			enc.channels[c].encode_from_ptr = (const uint8_t *)(planes + k * w * h + y * w);
		}
		if (r == EXR_ERR_SUCCESS && y == 0)
			r = exr_encoding_choose_default_routines(ctx, part, &enc);
		if (r == EXR_ERR_SUCCESS)
			r = exr_encoding_run(ctx, part, &enc);
	}
	exr_encoding_destroy(ctx, &enc);
	exr_finish(&ctx);
	free(planes);
	return r == EXR_ERR_SUCCESS;
}

static void test_binding(void)
{
	struct nb_image *img = nb_image_new(5, 4, 1);
	for (int i = 0; i < 20; i++) {
		img->rgba[4 * i + 0] = 0.125f;
		img->rgba[4 * i + 1] = 0.25f;
		img->rgba[4 * i + 2] = 0.5f;
		img->rgba[4 * i + 3] = 0.75f;
		img->depth[i] = 7.0f;
	}
	char names[64];
	int types;
	struct nb_image *back = write_read(img, 0, "bind.exr");
	channel_names(tmp_path("bind.exr"), names, sizeof names, &types);
	tap_ok(strcmp(names, "ABGRZ") == 0, "file stores channels sorted by name (%s)", names);
	tap_ok(types == (1 << EXR_PIXEL_HALF | 1 << EXR_PIXEL_FLOAT | 1 << 8),
	       "half RGBA, float Z, ZIP compression");
	tap_ok(back && back->rgba[0] == 0.125f && back->rgba[1] == 0.25f && back->rgba[2] == 0.5f &&
	       back->rgba[3] == 0.75f && back->depth[19] == 7.0f,
	       "reading binds R G B A Z by name, not by position");
	nb_image_free(back);
	nb_image_free(img);

	/* Another program's file: channels in odd order, one missing, one foreign. */
	const char *odd[] = { "Z", "R", "zz.extra", "B" };
	const float vals[] = { 40.0f, 0.5f, 9.0f, 0.25f };
	const char *p = tmp_path("odd.exr");
	struct nb_error err;
	back = NULL;
	int st = write_custom(p, 6, 3, odd, vals, 4) ? nb_image_read_exr(p, &back, &err) : -1;
	tap_ok(st == NB_OK && back && back->depth && back->rgba[4 * 5] == 0.5f + 5 / 1024.0f &&
	       back->rgba[4 * 5 + 1] == 0.0f && back->rgba[4 * 5 + 2] == 0.25f + 5 / 1024.0f &&
	       back->rgba[4 * 5 + 3] == 1.0f && back->depth[17] == 40.0f + 17 / 1024.0f,
	       "foreign file: R B Z by name, G absent = 0, A absent = 1, extra channel ignored");
	nb_image_free(back);

	const char *grey[] = { "Y" };
	const float gv[] = { 0.375f };
	back = NULL;
	st = write_custom(p, 2, 2, grey, gv, 1) ? nb_image_read_exr(p, &back, &err) : -1;
	tap_ok(st == NB_OK && back && !back->depth && back->rgba[4] == 0.375f + 1 / 1024.0f &&
	       back->rgba[5] == back->rgba[4] && back->rgba[6] == back->rgba[4] && back->rgba[7] == 1.0f,
	       "luminance-only file: Y goes to R, G and B");
	nb_image_free(back);
	unlink(p);
}

static void test_errors(void)
{
	struct nb_image *img = make_image(64, 64, 1), *back = NULL;
	struct nb_error err;
	int st = nb_image_write_exr(img, "/proc/nimbus-test.exr", 0, &err);
	tap_ok(st == NB_ERR_IO && !exists("/proc/nimbus-test.exr"),
	       "unwritable folder: NB_ERR_IO, no file (%s)", err.message);

	struct rlimit old, lim;
	getrlimit(RLIMIT_FSIZE, &old);
	lim = old;
	lim.rlim_cur = 2000;
	signal(SIGXFSZ, SIG_IGN);
	setrlimit(RLIMIT_FSIZE, &lim);
	st = nb_image_write_exr(img, tmp_path("big.exr"), 1, &err);
	setrlimit(RLIMIT_FSIZE, &old);
	tap_ok(st == NB_ERR_IO && !exists(tmp_path("big.exr")),
	       "disk error during the write: NB_ERR_IO, no file (%s)", err.message);

	FILE *f = fopen(tmp_path("junk.exr"), "wb");
	fputs("not an OpenEXR file at all, just some text that is long enough", f);
	fclose(f);
	st = nb_image_read_exr(tmp_path("junk.exr"), &back, &err);
	tap_ok(st == NB_ERR_FORMAT && !back, "junk file: NB_ERR_FORMAT (%s)", err.message);
	unlink(tmp_path("junk.exr"));
	st = nb_image_read_exr(tmp_path("none.exr"), &back, &err);
	tap_ok(st == NB_ERR_IO && !back, "missing file: NB_ERR_IO (%s)", err.message);

	st = nb_image_write(img, tmp_path("disp.EXR"), 32, 0, NULL, &err);
	char names[64];
	int types = 0;
	channel_names(tmp_path("disp.EXR"), names, sizeof names, &types);
	tap_ok(st == NB_OK && types == (1 << EXR_PIXEL_FLOAT | 1 << 8),
	       "nb_image_write: .EXR with 32 bits writes float channels");
	unlink(tmp_path("disp.EXR"));
	tap_ok(nb_image_write(img, tmp_path("x.exr"), 8, 0, NULL, &err) == NB_ERR_INVALID,
	       "8-bit EXR refused (%s)", err.message);
	nb_image_free(img);
}

#endif /* HAVE_OPENEXR */

static void cleanup(void)
{
	const char *names[] = { "float.exr", "half.exr", "nodepth.exr", "bind.exr", "odd.exr" };
	for (size_t i = 0; i < sizeof names / sizeof *names; i++)
		unlink(tmp_path(names[i]));
}

int main(void)
{
	const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
	snprintf(tmpdir, sizeof tmpdir, "%s/test_exr.XXXXXX", base);
	if (!mkdtemp(tmpdir)) {
		printf("Bail out! cannot create a temporary folder\n");
		return 1;
	}
#ifdef HAVE_OPENEXR
	test_round_trips();
	test_binding();
	test_errors();
#else
	struct nb_image *img = nb_image_new(2, 2, 0), *back = NULL;
	struct nb_error err;
	tap_ok(nb_image_write_exr(img, tmp_path("a.exr"), 0, &err) == NB_ERR_UNSUPPORTED &&
	       !exists(tmp_path("a.exr")), "built without OpenEXR: writing is NB_ERR_UNSUPPORTED");
	tap_ok(nb_image_read_exr(tmp_path("a.exr"), &back, &err) == NB_ERR_UNSUPPORTED && !back,
	       "built without OpenEXR: reading is NB_ERR_UNSUPPORTED");
	nb_image_free(img);
#endif
	cleanup();
	int left = rmdir(tmpdir);
	tap_ok(left == 0, "no file or temporary left in the test folder");
	return tap_done();
}
