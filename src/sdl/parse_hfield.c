/* parse_hfield.c: `height_field { }` as POV-Ray 3.7 reads it (Parse_HField and the
 * height-field side of Parse_Image): a picture ([png] "file", found on the #include
 * search path) or `function W, H { ... }`, then `water_level` and `smooth` in any order,
 * then the object modifiers (`hierarchy` among them, parse_object.c).
 *
 * The picture becomes 16-bit heights the way POV-Ray's image_height_at maps each kind of
 * picture, never gamma-decoded: a palette picture gives index * 256; a grey one its value
 * scaled to 0..65535 in single precision; a 16-bit colour one its grey (0.297 r + 0.589 g
 * + 0.114 b) scaled; an 8-bit colour one red as the high byte and green as the low byte.
 * A function is sampled at x = column / (W - 1), y = row / (H - 1), z = 0 into a 16-bit
 * grey picture (a pigment function into a 16-bit RGBA one), stored by truncation; row 0
 * of a picture is its top, which the height field puts at z = 1.
 * docs/povray-behaviour.md ("Height fields") has how this was established.
 */
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "io/gif.h"
#include "io/jpeg.h"
#include "io/readers.h"
#include "pattern/function.h"
#include "scene/hfield.h"
#include "sdl/grammar.h"

static const char *const hf_types[] = {
	"exr", "gif", "hdr", "iff", "jpeg", "pgm", "png", "pot", "ppm", "sys", "tga", "tiff", NULL
};

/* A picture's heights as POV-Ray reads them, nx by nz with row z = 0 its bottom row. */
struct heights {
	int nx, nz;
	uint16_t *v; /* malloc'ed */
};

/* A float stored into an unsigned 16-bit pixel by a plain C++ conversion, as POV-Ray's
 * images store function values: truncated through a 32-bit integer on x86-64, so values
 * outside 0..1 wrap around rather than clip. */
static uint16_t store16(float f)
{
	if (!(f > -2147483648.0f && f < 2147483648.0f))
		return 0;
	return (uint16_t)(uint32_t)(int32_t)f;
}

/* The PNG's colour type from its IHDR chunk (always first, at byte 25); -1 if unreadable. */
static int png_colour_type(const char *path)
{
	unsigned char b[26];
	FILE *fp = fopen(path, "rb");
	if (!fp)
		return -1;
	size_t n = fread(b, 1, sizeof b, fp);
	fclose(fp);
	return n == sizeof b ? b[25] : -1;
}

/* Height of pixel i of a read PNG with colour type ct. */
static uint16_t png_height(const struct nb_image *img, int ct, size_t i)
{
	const float *c = img->rgba + 4 * i;
	if (img->index)
		return (uint16_t)(img->index[i] * 256);
	if (!(ct & 2) && img->bits > 8) { /* 16-bit grey, with or without alpha */
		float g = (float)(unsigned)(c[0] * 65535.0f + 0.5f) / 65535.0f;
		return (uint16_t)(g * 65535.0f);
	}
	if (!(ct & 2)) {
		/* POV-Ray reads grey of 8 bits or fewer as a palette of greys v / max that it
		 * stores into an 8-bit grey picture through its RGB-to-grey weights, in single
		 * precision and truncated. */
		float max = (float)((1u << img->bits) - 1u);
		float g = (float)(unsigned)(c[0] * max + 0.5f) / max;
		float grey = g * 0.297f + g * 0.589f + g * 0.114f;
		float stored = (float)(unsigned char)(grey * 255.0f) / 255.0f;
		return (uint16_t)(stored * 65535.0f);
	}
	if (img->bits > 8) {
		float r = (float)(unsigned)(c[0] * 65535.0f + 0.5f) / 65535.0f;
		float g = (float)(unsigned)(c[1] * 65535.0f + 0.5f) / 65535.0f;
		float b = (float)(unsigned)(c[2] * 65535.0f + 0.5f) / 65535.0f;
		return (uint16_t)((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0f);
	}
	float r = (float)(unsigned)(c[0] * 255.0f + 0.5f) / 255.0f;
	float g = (float)(unsigned)(c[1] * 255.0f + 0.5f) / 255.0f;
	return (uint16_t)(((double)r * 256.0 + (double)g) * 255.0);
}

/* A GIF file (`gif`: index * 256, as a palette picture) or a POT file (`pot`: a GIF twice
 * as wide whose right half holds the low bytes of 16-bit values, read as 16-bit grey). */
static int load_gif(struct nb_parser *p, const struct nb_token *at, const char *name, int pot,
		    struct heights *h)
{
	char path[4096];
	unsigned char *idx = NULL;
	struct nb_error err;
	int w, ht;
	if (!nb_parser_find_file(p, name, path, sizeof path))
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Cannot open %s file %s.",
					pot ? "POT" : "GIF", name);
	memset(&err, 0, sizeof err);
	if (nb_gif_read_indices(path, &w, &ht, &idx, &err) != NB_OK)
		return nb_grammar_error(p, at, NB_ERR_PARSE, "%s", err.message);
	if (pot && (w & 1)) {
		free(idx);
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Invalid width for POT file");
	}
	h->nx = pot ? w / 2 : w;
	h->nz = ht;
	if (!(h->v = malloc((size_t)h->nx * (size_t)h->nz * sizeof *h->v))) {
		free(idx);
		return nb_grammar_nomem(p);
	}
	for (int z = 0; z < h->nz; z++) {
		const unsigned char *row = idx + (size_t)(h->nz - 1 - z) * (size_t)w;
		for (int x = 0; x < h->nx; x++) {
			uint16_t v;
			if (pot) {
				float g = (float)(row[x] << 8 | row[x + h->nx]) / 65535.0f;
				v = (uint16_t)(g * 65535.0f);
			} else {
				v = (uint16_t)(row[x] * 256);
			}
			h->v[(size_t)z * h->nx + x] = v;
		}
	}
	free(idx);
	return NB_OK;
}

typedef int picture_reader(const char *path, struct nb_image **out, struct nb_error *err);

/* Finds (into path, n bytes) and reads picture `name` of `kind` with `read`, and sizes h's
 * grid for it (to be filled from the picture's rows, bottom first). */
static int open_picture(struct nb_parser *p, const struct nb_token *at, const char *name,
			const char *kind, picture_reader *read, struct nb_image **img,
			struct heights *h, char *path, size_t n)
{
	struct nb_error err;
	*img = NULL;
	if (!nb_parser_find_file(p, name, path, n))
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Cannot open %s file %s.", kind, name);
	memset(&err, 0, sizeof err);
	if (read(path, img, &err) != NB_OK)
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Cannot read %s file %s: %s", kind, name,
					err.message);
	h->nx = (*img)->width;
	h->nz = (*img)->height;
	if (!(h->v = malloc((size_t)h->nx * (size_t)h->nz * sizeof *h->v))) {
		nb_image_free(*img);
		*img = NULL;
		return nb_grammar_nomem(p);
	}
	return NB_OK;
}

/* A PNG, or (jpeg) a JPEG, whose 8-bit RGB or grey values POV-Ray takes as it takes an
 * 8-bit PNG's of the same colour type. */
static int load_png(struct nb_parser *p, const struct nb_token *at, const char *name, int jpeg,
		    struct heights *h)
{
	struct nb_image *img;
	char path[4096];
	int rc = open_picture(p, at, name, jpeg ? "JPEG" : "PNG",
			      jpeg ? nb_image_read_jpeg : nb_image_read_png, &img, h, path, sizeof path);
	if (rc)
		return rc;
	int ct = jpeg ? (img->grey ? 0 : 2) : png_colour_type(path);
	for (int z = 0; z < h->nz; z++)
		for (int x = 0; x < h->nx; x++)
			h->v[(size_t)z * h->nx + x] =
				png_height(img, ct, (size_t)(h->nz - 1 - z) * h->nx + x);
	nb_image_free(img);
	return NB_OK;
}

/* A Targa, PPM or PGM picture (src/io/readers.h) as POV-Ray's image_height_at takes its
 * container: a colour-mapped Targa's index * 256, a PGM's grey value scaled to 0..65535, a
 * 16-bit PPM's grey, an 8-bit colour picture's red as high and green as low byte. */
static int load_other(struct nb_parser *p, const struct nb_token *at, const char *name, int tga,
		      struct heights *h)
{
	struct nb_image *img;
	char path[4096];
	int rc = open_picture(p, at, name, tga ? "Targa" : "PPM/PGM",
			      tga ? nb_image_read_tga : nb_image_read_pnm, &img, h, path, sizeof path);
	if (rc)
		return rc;
	for (int z = 0; z < h->nz; z++)
		for (int x = 0; x < h->nx; x++) {
			size_t i = (size_t)(h->nz - 1 - z) * h->nx + x;
			h->v[(size_t)z * h->nx + x] = img->grey && !img->index
				? (uint16_t)(img->rgba[4 * i] * 65535.0f) : png_height(img, 2, i);
		}
	nb_image_free(img);
	return NB_OK;
}

/* Sampling a function over the picture, rows shared out among threads (a 2048 by 2048
 * field is four million evaluations; the functions are thread-safe). */
struct sampler {
	const struct nb_function *f;
	struct heights *h;
	int first, step; /* the rows first, first + step, ... */
};

/* One row of the picture (row 0 its top) into heights row nz - 1 - row. */
static void sample_row(const struct nb_function *f, struct heights *h, int row, double *buf)
{
	uint16_t *dst = h->v + (size_t)(h->nz - 1 - row) * h->nx;
	double *xs = buf, *ys = buf + h->nx, *zs = buf + 2 * (size_t)h->nx, *out = buf + 3 * (size_t)h->nx;
	for (int col = 0; col < h->nx; col++) {
		xs[col] = (double)col / (h->nx - 1.0);
		ys[col] = (double)row / (h->nz - 1.0);
		zs[col] = 0.0;
	}
	if (f->dim == 1 && f->n_params == 3) {
		const double *const args[3] = {xs, ys, zs};
		nb_function_eval_n(f, (size_t)h->nx, args, out);
		for (int col = 0; col < h->nx; col++) {
			float g = (float)store16((float)out[col] * 65535.0f) / 65535.0f;
			dst[col] = (uint16_t)(g * 65535.0f);
		}
		return;
	}
	for (int col = 0; col < h->nx; col++) {
		double args[3] = {xs[col], ys[col], 0.0}, v[5];
		nb_function_eval_vector(f, args, v);
		if (f->dim == 1) {
			float g = (float)store16((float)v[0] * 65535.0f) / 65535.0f;
			dst[col] = (uint16_t)(g * 65535.0f);
			continue;
		}
		float c[3];
		for (int k = 0; k < 3; k++)
			c[k] = (float)store16((float)v[k] * 65535.0f) / 65535.0f;
		dst[col] = (uint16_t)((0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2]) * 65535.0f);
	}
}

static void *sample_rows(void *arg)
{
	struct sampler *s = arg;
	double *buf = malloc(4 * (size_t)s->h->nx * sizeof *buf);
	if (!buf)
		return s; /* non-NULL: failed */
	for (int row = s->first; row < s->h->nz; row += s->step)
		sample_row(s->f, s->h, row, buf);
	free(buf);
	return NULL;
}

/* Returns 0, or -1 when out of memory. */
static int sample(const struct nb_function *f, struct heights *h)
{
	enum { MAX_THREADS = 8 };
	long cores = sysconf(_SC_NPROCESSORS_ONLN);
	int n = cores < 1 ? 1 : cores > MAX_THREADS ? MAX_THREADS : (int)cores;
	if ((size_t)h->nx * (size_t)h->nz < 65536)
		n = 1;
	struct sampler s[MAX_THREADS];
	pthread_t tid[MAX_THREADS];
	int started[MAX_THREADS] = {0}, failed = 0;
	for (int i = 0; i < n; i++) {
		s[i] = (struct sampler){f, h, i, n};
		if (i > 0)
			started[i] = pthread_create(&tid[i], NULL, sample_rows, &s[i]) == 0;
	}
	/* Rows of threads that could not start are sampled here. */
	for (int i = 0; i < n; i++)
		if (i == 0 || !started[i])
			failed |= sample_rows(&s[i]) != NULL;
	for (int i = 1; i < n; i++) {
		void *r = NULL;
		if (started[i] && pthread_join(tid[i], &r) == 0)
			failed |= r != NULL;
	}
	return failed ? -1 : 0;
}

/* `function W, H { body }`: the body sampled over the W by H picture. */
static int load_function(struct nb_parser *p, const struct nb_token *kw, struct heights *h)
{
	double w, ht;
	struct nb_sdl_function *fn;
	struct nb_token t;
	int rc;
	if ((rc = nb_expr_float(p, &w)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_float(p, &ht)) || (rc = nb_parser_peek(p, &t)))
		return rc;
	if (!nb_tok_is_punct(&t, '{'))
		return nb_grammar_error(p, &t, NB_ERR_PARSE, "Missing { after expression");
	if ((rc = nb_function_parse(p, kw, &fn)))
		return rc;
	const struct nb_function *f = nb_function_of(fn);
	if (f->dim != 1 && f->dim != 5)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Unsupported function type in function image.");
	/* A pigment body is sampled now, so its patterns take the noise generator now. */
	if (f->dim == 5 && f->vector && f->vector_data)
		nb_grammar_pigment_finish_now(p, (struct nb_pigment *)f->vector_data);
	h->nx = (int)(w + 0.5);
	h->nz = (int)(ht + 0.5);
	if (h->nx < 2 || h->nz < 2 || h->nx > 65536 || h->nz > 65536)
		return nb_grammar_error(p, kw, NB_ERR_PARSE,
					"height_field function size %d, %d is not supported (2 to 65536)",
					h->nx, h->nz);
	h->v = malloc((size_t)h->nx * (size_t)h->nz * sizeof *h->v);
	if (!h->v || sample(f, h) != 0)
		return nb_grammar_nomem(p);
	return NB_OK;
}

static int has_suffix(const char *s, const char *suffix)
{
	size_t n = strlen(s), m = strlen(suffix);
	return n >= m && strcasecmp(s + n - m, suffix) == 0;
}

/* The picture: `function W, H { }`, [type] "file". */
static int load_heights(struct nb_parser *p, struct heights *h)
{
	struct nb_token t;
	const char *name;
	int rc = nb_parser_next(p, &t), typed = 0;
	if (rc)
		return rc;
	if (nb_tok_is_kw(&t, "function"))
		return load_function(p, &t, h);
	if (nb_grammar_kw_in(&t, hf_types)) {
		if (!nb_tok_is_kw(&t, "png") && !nb_tok_is_kw(&t, "gif") && !nb_tok_is_kw(&t, "pot") &&
		    !nb_tok_is_kw(&t, "jpeg") && !nb_tok_is_kw(&t, "tga") && !nb_tok_is_kw(&t, "ppm") &&
		    !nb_tok_is_kw(&t, "pgm"))
			return nb_grammar_unsupported(p, &t);
		typed = nb_tok_is_kw(&t, "png") ? 1 : nb_tok_is_kw(&t, "gif") ? 2
			: nb_tok_is_kw(&t, "pot") ? 3 : nb_tok_is_kw(&t, "jpeg") ? 4
			: nb_tok_is_kw(&t, "tga") ? 5 : 6;
	} else {
		nb_parser_unget(p, &t);
	}
	if ((rc = nb_parser_peek(p, &t)) || (rc = nb_expr_string(p, &name)))
		return rc;
	if (!typed)
		typed = has_suffix(name, ".png") ? 1 : has_suffix(name, ".gif") ? 2 : has_suffix(name, ".pot") ? 3
			: has_suffix(name, ".jpg") || has_suffix(name, ".jpeg") ? 4
			: has_suffix(name, ".tga") ? 5 : has_suffix(name, ".ppm") || has_suffix(name, ".pgm") ? 6 : 0;
	if (typed >= 5)
		return load_other(p, &t, name, typed == 5, h);
	if (typed == 4)
		return load_png(p, &t, name, 1, h);
	if (typed >= 2)
		return load_gif(p, &t, name, typed == 3, h);
	if (!typed) {
		const char *dot = strrchr(name, '.');
		return nb_grammar_error(p, &t, NB_ERR_UNSUPPORTED, "%s images are not supported yet",
					dot ? dot + 1 : name);
	}
	return load_png(p, &t, name, 0, h);
}

int nb_grammar_hfield_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct heights h = {0, 0, NULL};
	double water = 0.0;
	int smooth = 0, rc = load_heights(p, &h);
	(void)kw;
	for (;;) {
		struct nb_token t;
		if (rc || (rc = nb_parser_next(p, &t)))
			break;
		if (nb_tok_is_kw(&t, "water_level")) {
			if ((rc = nb_expr_float(p, &water)))
				break;
			/* Before 2.0 the level was a fraction of 256. */
			if (nb_parser_version(p) < 2.0)
				water /= 256.0;
		} else if (nb_tok_is_kw(&t, "smooth")) {
			smooth = 1;
		} else {
			nb_parser_unget(p, &t);
			break;
		}
	}
	if (rc) {
		free(h.v);
		return rc;
	}
	if (h.nx < 2 || h.nz < 2) {
		free(h.v);
		return nb_grammar_error(p, kw, NB_ERR_PARSE,
					"height_field needs a picture at least 2 pixels wide and high");
	}
	struct nb_hfield *hf = nb_hfield_new(p->arena, h.nx, h.nz, h.v, water, smooth);
	free(h.v);
	if (!hf || nb_hfield_attach(o, p->arena, hf) != 0)
		return nb_grammar_nomem(p);
	return NB_OK;
}
