/* parse_image.c: image_map { } and bump_map { } (POV-Ray's Parse_Image_Map and
 * Parse_Bump_Map): the file, found on the #include search path (nb_parser_find_file), read
 * once into the scene arena, and the mapping options.
 *
 * Only PNG is read: other formats fail with "X is not supported yet" rather than render
 * something else.
 */
#include <stdio.h>
#include <string.h>

#include "sdl/grammar.h"

static const char *const bitmap_types[] = {
	"exr", "gif", "hdr", "iff", "jpeg", "pgm", "png", "ppm", "sys", "tga", "tiff", NULL
};

/* Reads the PNG into an image that lives in the scene arena. */
static int load_png(struct nb_parser *p, const struct nb_token *at, const char *name,
		    const struct nb_image **out)
{
	char path[4096];
	struct nb_image *img = NULL, *copy;
	struct nb_error err;
	size_t bytes;

	/* Found the way #include files are, so -L folders hold images too. */
	if (!nb_parser_find_file(p, name, path, sizeof path))
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Cannot open PNG file %s.", name);
	memset(&err, 0, sizeof err);
	if (nb_image_read_png(path, &img, &err) != NB_OK)
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Cannot read PNG file %s: %s", name,
					err.message);
	bytes = (size_t)img->width * (size_t)img->height * 4 * sizeof *img->rgba;
	copy = nb_arena_alloc(p->arena, sizeof *copy);
	if (copy && (copy->rgba = nb_arena_dup(p->arena, img->rgba, bytes))) {
		copy->width = img->width;
		copy->height = img->height;
		copy->depth = NULL;
	} else {
		copy = NULL;
	}
	nb_image_free(img);
	if (!copy)
		return nb_grammar_nomem(p);
	*out = copy;
	return NB_OK;
}

static int has_suffix(const char *s, const char *suffix)
{
	size_t n = strlen(s), m = strlen(suffix);
	return n >= m && strcasecmp(s + n - m, suffix) == 0;
}

/* [type] "file": the type keyword, or the file's extension when none is given. */
static int image_file(struct nb_parser *p, struct nb_image_map *im)
{
	struct nb_token t;
	const char *name;
	int rc = nb_parser_next(p, &t), typed = 0;
	if (rc)
		return rc;
	if (nb_grammar_kw_in(&t, bitmap_types)) {
		if (!nb_tok_is_kw(&t, "png"))
			return nb_grammar_unsupported(p, &t);
		typed = 1;
	} else {
		nb_parser_unget(p, &t);
	}
	if ((rc = nb_parser_peek(p, &t)) || (rc = nb_expr_string(p, &name)))
		return rc;
	if (!typed && !has_suffix(name, ".png")) {
		const char *dot = strrchr(name, '.');
		return nb_grammar_error(p, &t, NB_ERR_UNSUPPORTED, "%s images are not supported yet",
					dot ? dot + 1 : name);
	}
	return load_png(p, &t, name, &im->image);
}

/* `filter all f`, `transmit all t`; a palette index instead of `all` is refused: the
 * PNG reader gives colours, not palette indices. */
static int image_all(struct nb_parser *p, const struct nb_token *kw, float *out)
{
	struct nb_token t;
	double v;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (!nb_tok_is_kw(&t, "all"))
		return nb_grammar_error(p, &t, NB_ERR_UNSUPPORTED,
					"%s of a palette index is not supported yet", kw->text);
	if (!(rc = nb_expr_float(p, &v)))
		*out = (float)v;
	return rc;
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
	} else if (!bump_size && nb_tok_is_kw(t, "filter")) {
		rc = image_all(p, t, &im->filter_all);
	} else if (!bump_size && nb_tok_is_kw(t, "transmit")) {
		rc = image_all(p, t, &im->transmit_all);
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
	*out = im;
	return NB_OK;
}
