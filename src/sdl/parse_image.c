/* parse_image.c: image_map { } and bump_map { } (POV-Ray's Parse_Image_Map and
 * Parse_Bump_Map): the file, found on the #include search path (nb_parser_find_file), read
 * once into the scene arena, and the mapping options.
 *
 * PNG, GIF, JPEG, Targa, PPM, PGM, OpenEXR and Radiance HDR are read (src/io); TIFF, IFF,
 * BMP and sys fail with "X is not supported yet" rather than render something else. A
 * palette image (PNG, GIF, colour-mapped Targa) keeps its indices, so `filter N, f` and
 * `transmit N, t` give palette entry N its own filter and transmit, as in POV-Ray.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "io/jpeg.h"
#include "io/readers.h"
#include "sdl/grammar.h"

static const char *const bitmap_types[] = {
	"exr", "gif", "hdr", "iff", "jpeg", "pgm", "png", "ppm", "sys", "tga", "tiff", NULL
};

/* A copy of `n` bytes of src in the arena (n may be 0); NULL src gives NULL. */
static void *dup_or_null(struct nb_parser *p, const void *src, size_t n, int *ok)
{
	if (!src)
		return NULL;
	void *d = nb_arena_dup(p->arena, src, n ? n : 1);
	if (!d)
		*ok = 0;
	return d;
}

/* The image file types nimbus reads, by POV-Ray's type keyword. */
static const struct {
	const char *keyword, *label;
	int (*read)(const char *path, struct nb_image **out, struct nb_error *err);
} readers[] = {
	{"png", "PNG", nb_image_read_png},   {"gif", "GIF", nb_image_read_gif},
	{"jpeg", "JPEG", nb_image_read_jpeg}, {"tga", "Targa", nb_image_read_tga},
	{"ppm", "PPM", nb_image_read_pnm},   {"pgm", "PGM", nb_image_read_pnm},
	{"exr", "EXR", nb_image_read_exr_rgba},   {"hdr", "HDR", nb_image_read_hdr},
};

/* The type keyword POV-Ray infers from a file name's extension (InferFileTypeFromExt,
 * case-insensitive), or NULL. */
static const char *type_of_name(const char *name)
{
	static const char *const ext[][2] = {
		{"tga", "tga"}, {"png", "png"}, {"ppm", "ppm"}, {"pgm", "pgm"}, {"gif", "gif"},
		{"iff", "iff"}, {"jpg", "jpeg"}, {"jpeg", "jpeg"}, {"tif", "tiff"},
		{"tiff", "tiff"}, {"bmp", "bmp"}, {"exr", "exr"}, {"hdr", "hdr"},
	};
	const char *dot = strrchr(name, '.');
	if (!dot)
		return NULL;
	for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++)
		if (strcasecmp(dot + 1, ext[i][0]) == 0)
			return ext[i][1];
	return NULL;
}

/* Reads the file of type `type` (a keyword of readers[]) into an image that lives in the
 * scene arena, a palette image with its indices and palette. */
static int load_image(struct nb_parser *p, const struct nb_token *at, const char *type,
		      const char *name, const struct nb_image **out)
{
	char path[4096];
	struct nb_image *img = NULL, *copy;
	struct nb_error err;
	size_t px, r = 0;
	int ok = 1;

	while (strcmp(readers[r].keyword, type) != 0)
		r++;
	/* Found the way #include files are, so -L folders hold images too. */
	if (!nb_parser_find_file(p, name, path, sizeof path))
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Cannot open %s file %s.",
					readers[r].label, name);
	memset(&err, 0, sizeof err);
	if (readers[r].read(path, &img, &err) != NB_OK)
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Cannot read %s file %s: %s",
					readers[r].label, name, err.message);
	px = (size_t)img->width * (size_t)img->height;
	copy = nb_arena_alloc(p->arena, sizeof *copy);
	if (copy) {
		memset(copy, 0, sizeof *copy);
		copy->width = img->width;
		copy->height = img->height;
		copy->rgba = dup_or_null(p, img->rgba, px * 4 * sizeof *img->rgba, &ok);
		copy->index = dup_or_null(p, img->index, px, &ok);
		copy->palette = dup_or_null(p, img->palette,
					    (size_t)img->n_palette * 4 * sizeof *img->palette, &ok);
		copy->n_palette = img->n_palette;
		copy->has_alpha = img->has_alpha;
		copy->values = img->values;
		copy->decode_gamma = img->decode_gamma;
		copy->bits = img->bits;
		copy->grey = img->grey;
	}
	nb_image_free(img);
	if (!copy || !ok)
		return nb_grammar_nomem(p);
	*out = copy;
	return NB_OK;
}

/* A palette image's per-entry filter and transmit, as POV-Ray starts them: filter 0,
 * transmit 1 - the entry's alpha. */
static int palette_init(struct nb_parser *p, struct nb_image_map *im)
{
	const struct nb_image *img = im->image;
	if (!img->index)
		return NB_OK;
	int n = img->n_palette > 0 ? img->n_palette : 1;
	if (!(im->palette_ft = nb_arena_alloc(p->arena, (size_t)n * 2 * sizeof *im->palette_ft)))
		return nb_grammar_nomem(p);
	for (int i = 0; i < img->n_palette; i++) {
		im->palette_ft[2 * i] = 0.0f;
		im->palette_ft[2 * i + 1] = 1.0f - img->palette[4 * i + 3];
	}
	return NB_OK;
}

static int readable(const char *type)
{
	for (size_t i = 0; i < sizeof readers / sizeof readers[0]; i++)
		if (strcmp(readers[i].keyword, type) == 0)
			return 1;
	return 0;
}

/* [type] "file": the type keyword, or the file's extension when none is given. */
static int image_file(struct nb_parser *p, struct nb_image_map *im)
{
	struct nb_token t;
	const char *name, *type = NULL;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (nb_grammar_kw_in(&t, bitmap_types)) {
		for (size_t i = 0; bitmap_types[i]; i++)
			if (nb_tok_is_kw(&t, bitmap_types[i]))
				type = bitmap_types[i];
		if (!readable(type))
			return nb_grammar_unsupported(p, &t);
	} else {
		nb_parser_unget(p, &t);
	}
	if ((rc = nb_parser_peek(p, &t)) || (rc = nb_expr_string(p, &name)))
		return rc;
	if (!type && !(type = type_of_name(name)))
		return nb_grammar_error(p, &t, NB_ERR_PARSE,
					"Could not determine valid image file type from extension.");
	if (!readable(type))
		return nb_grammar_error(p, &t, NB_ERR_UNSUPPORTED, "%s images are not supported yet",
					type);
	if ((rc = load_image(p, &t, type, name, &im->image)))
		return rc;
	/* POV-Ray's PNG reader stores 8-bit greys as a palette written into a grey picture. */
	const struct nb_image *img = im->image;
	im->grey_store8 = strcmp(type, "png") == 0 && img->grey == 1 && img->bits <= 8 &&
			  !img->index;
	return palette_init(p, im);
}

/* `filter all f` / `transmit all t`, or `filter N, f` / `transmit N, t` for palette entry N
 * (POV-Ray's register (int)(N + 0.01)). On a palette image `all` sets every entry; on
 * others only the `all` form is allowed, and the amount is added to every pixel. */
static int image_ft(struct nb_parser *p, const struct nb_token *kw, struct nb_image_map *im)
{
	const int which = nb_tok_is_kw(kw, "filter") ? 0 : 1;
	const int n = im->image->index ? im->image->n_palette : 0;
	struct nb_token t;
	double v, reg;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (nb_tok_is_kw(&t, "all")) {
		if ((rc = nb_expr_float(p, &v)))
			return rc;
		*(which ? &im->transmit_all : &im->filter_all) = (float)v;
		for (int i = 0; im->palette_ft && i < n; i++)
			im->palette_ft[2 * i + which] = (float)v;
		return NB_OK;
	}
	nb_parser_unget(p, &t);
	if ((rc = nb_expr_float(p, &reg)))
		return rc;
	if (!im->palette_ft)
		return nb_grammar_error(p, &t, NB_ERR_PARSE,
					"Keyword '%s' cannot be used with non color-mapped image.",
					kw->text);
	/* POV-Ray truncates toward zero, so -1 is entry 0 (measured) */
	double r = reg + 0.01;
	if (!(r > -1.0 && r < (double)n))
		return nb_grammar_error(p, &t, NB_ERR_PARSE, "%s color register value out of range.",
					which ? "TRANSMIT" : "FILTER");
	if ((rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &v)))
		return rc;
	im->palette_ft[2 * (int)r + which] = (float)v;
	return NB_OK;
}

static int image_option(struct nb_parser *p, const struct nb_token *t, struct nb_image_map *im,
			int *use_index, double *bump_size, int *hit)
{
	double v;
	int n, rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "map_type")) {
		if (!(rc = nb_expr_int(p, &n))) {
			if (n != 0 && n != 1 && n != 2 && n != 5)
				return nb_grammar_error(p, t, NB_ERR_UNSUPPORTED,
							"map_type %d is not supported yet", n);
			im->map_type = n;
		}
	} else if (nb_tok_is_kw(t, "once")) {
		im->once = 1;
	} else if (nb_tok_is_kw(t, "interpolate")) {
		rc = nb_expr_int(p, &im->interpolate);
	} else if (nb_tok_is_kw(t, "gamma")) {
		if (!(rc = nb_expr_float(p, &v)))
			im->gamma = (float)v;
	} else if (!bump_size && (nb_tok_is_kw(t, "filter") || nb_tok_is_kw(t, "transmit"))) {
		rc = image_ft(p, t, im);
	} else if (nb_tok_is_kw(t, "use_alpha")) {
		im->use_alpha = 1;
	} else if (bump_size && (nb_tok_is_kw(t, "use_color") || nb_tok_is_kw(t, "use_colour"))) {
		*use_index = 0;
	} else if (bump_size && nb_tok_is_kw(t, "use_index")) {
		*use_index = 1;
	} else if (bump_size && nb_tok_is_kw(t, "bump_size")) {
		rc = nb_expr_float(p, bump_size);
	} else if (nb_tok_is_kw(t, "premultiplied")) {
		return nb_grammar_unsupported(p, t);
	} else {
		*hit = 0;
	}
	return rc;
}

int nb_grammar_parse_image_map(struct nb_parser *p, const struct nb_token *kw,
			       struct nb_image_map **out, int *bump_use_index, double *bump_size)
{
	struct nb_image_map *im = nb_arena_alloc(p->arena, sizeof *im);
	int rc;
	if (!im)
		return nb_grammar_nomem(p);
	if ((rc = nb_grammar_begin(p, kw)) || (rc = image_file(p, im)))
		return rc;
	for (;;) {
		struct nb_token t;
		int hit;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			break;
		if ((rc = image_option(p, &t, im, bump_use_index, bump_size, &hit)))
			return rc;
		if (!hit)
			return nb_grammar_end_error(p, kw, &t);
	}
	/* Before #version 3.7 POV-Ray takes the file's values as they are (measured with
	 * povray 3.7.0.10: palette value 85/255 renders as 1/3 under #version 3.6, whatever
	 * assumed_gamma says; 3.7 decodes it with the sRGB curve to 0.0908). */
	if (im->gamma == 0.0f && nb_parser_version(p) < 3.7)
		im->gamma = 1.0f;
	/* An image_map pigment (no bump_size: bump maps and image patterns are read without
	 * gamma correction) of a 3.7 scene is transcoded into the working space; POV-Ray takes
	 * a working gamma within 0.01 of 1 as linear (PowerLawGammaCurve::IsNeutral). */
	const struct nb_global_settings *g = &p->scene->global;
	if (!bump_size && nb_parser_version(p) >= 3.7 && g->have_assumed_gamma &&
	    fabs(1.0 - 1.0 / g->assumed_gamma) > 0.01)
		im->working_gamma = (float)g->assumed_gamma;
	*out = im;
	return NB_OK;
}

int nb_grammar_parse_image_head(struct nb_parser *p, struct nb_image_map *im)
{
	int use_index = 0, rc;
	memset(im, 0, sizeof *im);
	if ((rc = image_file(p, im)))
		return rc;
	for (;;) {
		struct nb_token t;
		int hit;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if ((rc = image_option(p, &t, im, &use_index, NULL, &hit)))
			return rc;
		if (!hit) {
			nb_parser_unget(p, &t);
			return NB_OK;
		}
	}
}
