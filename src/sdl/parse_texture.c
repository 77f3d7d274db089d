/* parse_texture.c: texture, pigment, finish and interior blocks (POV-Ray's Parse_Texture,
 * Parse_Pigment/Parse_Pattern, Parse_Finish, Parse_Interior), with their copies and
 * transforms; also the token and error helpers all grammar files use (POV-Ray's Parse_Begin,
 * Parse_End, Parse_Comma, Allow_Float and its "found instead" wording).
 *
 * Pigment transforms are stored absolute: a sub-pigment of a checker carries its own
 * transform followed by every transform of the pigments around it, because POV-Ray
 * evaluates a sub-pigment at the point its parent has already warped.
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "sdl/grammar.h"

/* Bounds checker-in-checker recursion on hostile input. */
#define MAX_PIGMENT_DEPTH 100

/* Patterns POV-Ray accepts in a pigment (or texture) besides colours and checker. */
static const char *const pattern_keywords[] = {
	"agate", "aoi", "average", "boxed", "brick", "bozo", "bump_map", "bumps", "cells",
	"crackle", "cubic", "cylindrical", "density_file", "dents", "facets", "function",
	"gradient", "granite", "hexagon", "image_map", "image_pattern", "julia", "leopard",
	"magnet", "mandel", "marble", "object", "onion", "pavement", "pigment_pattern",
	"planar", "quilted", "radial", "ripples", "slope", "spherical", "spiral1", "spiral2",
	"spotted", "square", "tiling", "triangular", "uv_mapping", "waves", "wood", "wrinkles",
	NULL
};

/* Pattern modifiers POV-Ray accepts that nimbus does not implement. */
static const char *const pattern_modifiers[] = {
	"accuracy", "agate_turb", "brick_size", "bump_size", "color_map", "colour_map",
	"control0", "control1", "coords", "cubic_wave", "density_map", "exponent", "exterior",
	"form", "frequency", "interior", "interpolate", "lambda", "metric", "mortar",
	"noise_generator", "normal_map", "number_of_sides", "number_of_tiles", "octaves",
	"offset", "omega", "pattern", "phase", "pigment_map", "poly_wave", "ramp_wave",
	"repeat", "scallop_wave", "sine_wave", "size", "slope_map", "solid", "texture_map",
	"triangle_wave", "turbulence", "warp", NULL
};

static const char *const texture_unsupported[] = {
	"normal", "tiles", "material_map", "texture_map", NULL
};

static const char *const finish_unsupported[] = {
	"caustics", "fresnel", "ior", "irid", "reflection_exponent", "refraction", "subsurface",
	NULL
};

static const char *const interior_unsupported[] = {
	"caustics", "dispersion", "dispersion_samples", "media", NULL
};

static const char *const color_keywords[] = {
	"blue", "color", "colour", "filter", "green", "red", "rgb", "rgbf", "rgbft", "rgbt",
	"srgb", "srgbf", "srgbft", "srgbt", "transmit", NULL
};

/* Keywords POV-Ray calls "float function" or "vector function" in its messages. */
static const char *const float_functions[] = {
	"abs", "acos", "acosh", "asc", "asin", "asinh", "atan", "atan2", "atanh", "ceil",
	"clock", "clock_delta", "clock_on", "cos", "cosh", "defined", "degrees", "div", "exp",
	"false", "final_clock", "final_frame", "floor", "frame_number", "image_height",
	"image_width", "initial_clock", "initial_frame", "int", "ln", "log", "max", "min", "mod",
	"no", "off", "on", "pi", "pow", "radians", "rand", "seed", "select", "sin", "sinh",
	"sqrt", "strcmp", "strlen", "tan", "tanh", "true", "val", "vdot", "version", "vlength",
	"yes", NULL
};
static const char *const vector_functions[] = {
	"max_extent", "min_extent", "t", "trace", "u", "v", "vaxis_rotate", "vcross",
	"vnormalize", "vrotate", "vturbulence", "x", "y", "z", NULL
};

/* ---- errors and token helpers ---- */

int nb_grammar_error(struct nb_parser *p, const struct nb_token *at, int status, const char *fmt, ...)
{
	char buf[1024];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	nb_parser_error(p, at, status, "%s", buf);
	return status;
}

int nb_grammar_unsupported(struct nb_parser *p, const struct nb_token *t)
{
	return nb_grammar_error(p, t, NB_ERR_UNSUPPORTED, "%s is not supported yet", t->text);
}

int nb_grammar_nomem(struct nb_parser *p)
{
	return nb_grammar_error(p, NULL, NB_ERR_NOMEM, "out of memory");
}

static int in_list(const char *s, const char *const *list)
{
	for (; *list; list++)
		if (strcmp(s, *list) == 0)
			return 1;
	return 0;
}

int nb_grammar_kw_in(const struct nb_token *t, const char *const *list)
{
	return t->kind == NB_TOK_KEYWORD && in_list(t->text, list);
}

static const char *value_name(const struct nb_value *v)
{
	switch (v->kind) {
	case NB_VAL_FLOAT: return "float function 'float identifier'";
	case NB_VAL_VECTOR: return "vector function 'vector identifier'";
	case NB_VAL_COLOR: return "colour identifier";
	case NB_VAL_STRING: return "string identifier";
	case NB_VAL_OBJECT: case NB_VAL_LIGHT: return "object identifier";
	case NB_VAL_TEXTURE: return "texture identifier";
	case NB_VAL_PIGMENT: return "pigment identifier";
	case NB_VAL_FINISH: return "finish identifier";
	case NB_VAL_INTERIOR: return "interior identifier";
	case NB_VAL_CAMERA: return "camera identifier";
	case NB_VAL_TRANSFORM: return "transform identifier";
	case NB_VAL_MACRO: return "macro identifier";
	case NB_VAL_ARRAY: return "array identifier";
	case NB_VAL_NORMAL: return "normal identifier";
	case NB_VAL_MAP: return "map identifier";
	case NB_VAL_MATERIAL: return "material identifier";
	case NB_VAL_FUNCTION: return "function identifier";
	case NB_VAL_SPLINE: return "spline identifier";
	case NB_VAL_FILE: return "file identifier";
	}
	return "identifier";
}

void nb_grammar_describe(const struct nb_token *t, char *buf, size_t n)
{
	switch (t->kind) {
	case NB_TOK_EOF: snprintf(buf, n, "End of File"); break;
	case NB_TOK_NUMBER: snprintf(buf, n, "float function 'float constant'"); break;
	case NB_TOK_STRING: snprintf(buf, n, "string literal"); break;
	case NB_TOK_IDENT:
		if (t->value)
			snprintf(buf, n, "%s", value_name(t->value));
		else
			snprintf(buf, n, "undeclared identifier '%s'", t->text);
		break;
	case NB_TOK_KEYWORD:
		if (in_list(t->text, color_keywords))
			snprintf(buf, n, "color keyword '%s'", t->text);
		else if (in_list(t->text, float_functions))
			snprintf(buf, n, "float function '%s'", t->text);
		else if (in_list(t->text, vector_functions))
			snprintf(buf, n, "vector function '%s'", t->text);
		else
			snprintf(buf, n, "%s", t->text);
		break;
	case NB_TOK_PUNCT:
		if (t->punct == NB_PUNCT_LE)
			snprintf(buf, n, "<=");
		else if (t->punct == NB_PUNCT_GE)
			snprintf(buf, n, ">=");
		else if (t->punct == NB_PUNCT_NE)
			snprintf(buf, n, "!=");
		else if (t->punct == ',')
			snprintf(buf, n, ", "); /* POV-Ray's own spelling */
		else if (t->punct == '.')
			snprintf(buf, n, ". (period)");
		else
			snprintf(buf, n, "%c", t->punct);
		break;
	}
}

int nb_grammar_begin(struct nb_parser *p, const struct nb_token *kw)
{
	struct nb_token t;
	char found[128];
	int rc = nb_parser_next(p, &t);
	if (rc || nb_tok_is_punct(&t, '{'))
		return rc;
	nb_grammar_describe(&t, found, sizeof found);
	return nb_grammar_error(p, &t, NB_ERR_PARSE, "Missing { after '%s', %s found instead",
				kw->text, found);
}

int nb_grammar_end_error(struct nb_parser *p, const struct nb_token *kw, const struct nb_token *found)
{
	char what[128];
	nb_grammar_describe(found, what, sizeof what);
	return nb_grammar_error(p, found, NB_ERR_PARSE, "No matching } in '%s', %s found instead",
				kw->text, what);
}

int nb_grammar_end(struct nb_parser *p, const struct nb_token *kw)
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	if (rc || nb_tok_is_punct(&t, '}'))
		return rc;
	return nb_grammar_end_error(p, kw, &t);
}

int nb_grammar_comma(struct nb_parser *p)
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	if (rc == NB_OK && !nb_tok_is_punct(&t, ','))
		nb_parser_unget(p, &t);
	return rc;
}

int nb_grammar_is_color_start(const struct nb_token *t)
{
	if (t->kind == NB_TOK_IDENT)
		return t->value && t->value->kind == NB_VAL_COLOR;
	return nb_grammar_kw_in(t, color_keywords);
}

int nb_grammar_peek_expr(struct nb_parser *p, int *yes)
{
	struct nb_token t;
	int rc = nb_parser_peek(p, &t);
	if (rc == NB_OK)
		*yes = nb_tok_starts_expr(p, &t) || nb_grammar_is_color_start(&t);
	return rc;
}

int nb_grammar_peek_float(struct nb_parser *p, int *yes)
{
	struct nb_token t;
	int rc = nb_parser_peek(p, &t);
	if (rc)
		return rc;
	*yes = nb_tok_starts_expr(p, &t) && !nb_tok_is_punct(&t, '<') &&
	       !nb_grammar_is_color_start(&t) && !nb_grammar_kw_in(&t, vector_functions) &&
	       !(t.kind == NB_TOK_IDENT && t.value && t.value->kind != NB_VAL_FLOAT);
	return NB_OK;
}

int nb_grammar_allow_float(struct nb_parser *p, double def, double *out)
{
	int yes, rc = nb_grammar_peek_float(p, &yes);
	if (rc)
		return rc;
	if (yes)
		return nb_expr_float(p, out);
	*out = def;
	return NB_OK;
}

/* ---- creation and copies ---- */

struct nb_pigment *nb_grammar_pigment_new(struct nb_parser *p)
{
	struct nb_pigment *pig = nb_arena_alloc(p->arena, sizeof *pig);
	if (pig)
		pig->kind = NB_PIGMENT_SOLID; /* black, filter and transmit 0 */
	return pig;
}

struct nb_finish *nb_grammar_finish_new(struct nb_parser *p)
{
	struct nb_finish *f = nb_arena_alloc(p->arena, sizeof *f);
	if (f)
		nb_finish_init(f);
	return f;
}

struct nb_interior *nb_grammar_interior_new(struct nb_parser *p)
{
	struct nb_interior *in = nb_arena_alloc(p->arena, sizeof *in);
	if (in) {
		nb_interior_init(in);
		/* POV-Ray's Interior starts with IOR 0, "use the atmosphere's" (1), filled in when
		 * the object is finished; `ior 0` written by the user behaves the same way. */
		in->ior = 0;
	}
	return in;
}

struct nb_texture *nb_grammar_texture_new(struct nb_parser *p)
{
	struct nb_texture *t = nb_arena_alloc(p->arena, sizeof *t);
	if (!t)
		return NULL;
	t->pigment = nb_grammar_pigment_new(p);
	t->finish = nb_grammar_finish_new(p);
	return t->pigment && t->finish ? t : NULL;
}

struct nb_pigment *nb_grammar_pigment_copy(struct nb_parser *p, const struct nb_pigment *src, int *rc)
{
	if (!src)
		return NULL;
	struct nb_pigment *pig = nb_arena_dup(p->arena, src, sizeof *src);
	if (!pig)
		goto nomem;
	for (int i = 0; i < 2; i++) {
		if (src->sub[i] && !(pig->sub[i] = nb_grammar_pigment_copy(p, src->sub[i], rc)))
			return NULL;
	}
	return pig;
nomem:
	if (rc)
		*rc = nb_grammar_nomem(p);
	return NULL;
}

struct nb_texture *nb_grammar_texture_copy(struct nb_parser *p, const struct nb_texture *src, int *rc)
{
	struct nb_texture *head = NULL, **tail = &head;
	for (; src; src = src->next) {
		struct nb_texture *t = nb_arena_dup(p->arena, src, sizeof *src);
		if (!t)
			goto nomem;
		t->next = NULL;
		if (src->pigment && !(t->pigment = nb_grammar_pigment_copy(p, src->pigment, rc)))
			return NULL;
		if (src->finish && !(t->finish = nb_arena_dup(p->arena, src->finish, sizeof *src->finish)))
			goto nomem;
		*tail = t;
		tail = &t->next;
	}
	return head;
nomem:
	if (rc)
		*rc = nb_grammar_nomem(p);
	return NULL;
}

struct nb_interior *nb_grammar_interior_copy(struct nb_parser *p, const struct nb_interior *src, int *rc)
{
	if (!src)
		return NULL;
	struct nb_interior *in = nb_arena_dup(p->arena, src, sizeof *src);
	if (!in && rc)
		*rc = nb_grammar_nomem(p);
	return in;
}

void nb_grammar_texture_link(struct nb_texture **old, struct nb_texture *top)
{
	struct nb_texture *last = top;
	while (last->next)
		last = last->next;
	last->next = *old;
	*old = top;
}

/* ---- transforms ---- */

int nb_grammar_pigment_transform(struct nb_parser *p, struct nb_pigment *pig, const struct nb_transform *t)
{
	if (!(pig->trans = nb_grammar_compose(p, pig->trans, t)))
		return nb_grammar_nomem(p);
	for (int i = 0; i < 2; i++) {
		int rc = pig->sub[i] ? nb_grammar_pigment_transform(p, pig->sub[i], t) : NB_OK;
		if (rc)
			return rc;
	}
	return NB_OK;
}

int nb_grammar_texture_transform(struct nb_parser *p, struct nb_texture *tex, const struct nb_transform *t)
{
	for (; tex; tex = tex->next) {
		int rc = tex->pigment ? nb_grammar_pigment_transform(p, tex->pigment, t) : NB_OK;
		if (rc)
			return rc;
	}
	return NB_OK;
}

/* ---- small readers ---- */

static int read_rgb(struct nb_parser *p, struct nb_rgb *out)
{
	struct nb_color c;
	int rc = nb_expr_color(p, &c);
	if (rc == NB_OK)
		*out = nb_rgb_make(c.r, c.g, c.b);
	return rc;
}

static int ident_of(const struct nb_token *t, enum nb_value_kind kind)
{
	return t->kind == NB_TOK_IDENT && t->value && t->value->kind == kind;
}

/* ---- pigment ---- */

/* `checker` list: up to two colours (any expression) or two `pigment { }` blocks, missing
 * ones taken from POV-Ray's defaults (blue then green; the default pigment). */
static int parse_pigment(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment **pig,
			 int fresh, int depth);

static int parse_checker(struct nb_parser *p, struct nb_pigment *pig, int depth)
{
	static const struct nb_color defaults[2] = { {0, 0, 1, 0, 0}, {0, 1, 0, 0, 0} };
	struct nb_token t;
	int rc, n = 0, use_pigments;
	struct nb_pigment *sub[2] = { NULL, NULL };

	if ((rc = nb_parser_peek(p, &t)))
		return rc;
	use_pigments = nb_tok_is_kw(&t, "pigment");
	while (n < 2) {
		if (use_pigments) {
			if ((rc = nb_parser_next(p, &t)))
				return rc;
			if (!nb_tok_is_kw(&t, "pigment")) {
				nb_parser_unget(p, &t);
				break;
			}
			if (!(sub[n] = nb_grammar_pigment_new(p)))
				return nb_grammar_nomem(p);
			if ((rc = parse_pigment(p, &t, &sub[n], 1, depth + 1)))
				return rc;
		} else {
			int yes;
			if ((rc = nb_grammar_peek_expr(p, &yes)))
				return rc;
			if (!yes)
				break;
			if (!(sub[n] = nb_grammar_pigment_new(p)))
				return nb_grammar_nomem(p);
			if ((rc = nb_expr_color(p, &sub[n]->color)))
				return rc;
		}
		n++;
		if ((rc = nb_grammar_comma(p)))
			return rc;
	}
	for (; n < 2; n++) {
		if (!(sub[n] = nb_grammar_pigment_new(p)))
			return nb_grammar_nomem(p);
		if (!use_pigments)
			sub[n]->color = defaults[n];
	}
	pig->kind = NB_PIGMENT_CHECKER;
	for (int i = 0; i < 2; i++) {
		/* The new blocks live in the pattern space of a pigment that may already be
		 * transformed (`object { O pigment { checker ... } }`). */
		if (pig->trans && (rc = nb_grammar_pigment_transform(p, sub[i], pig->trans)))
			return rc;
		pig->sub[i] = sub[i];
	}
	return NB_OK;
}

/* The pattern part of Parse_Pattern: at most one pattern keyword or colour. */
static int parse_pattern(struct nb_parser *p, struct nb_pigment *pig, int *had_pattern, int depth)
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (nb_grammar_is_color_start(&t)) {
		nb_parser_unget(p, &t);
		pig->kind = NB_PIGMENT_SOLID;
		pig->sub[0] = pig->sub[1] = NULL;
		*had_pattern = 1;
		return nb_expr_color(p, &pig->color);
	}
	if (nb_tok_is_kw(&t, "checker")) {
		*had_pattern = 1;
		return parse_checker(p, pig, depth);
	}
	if (nb_grammar_kw_in(&t, pattern_keywords))
		return nb_grammar_unsupported(p, &t);
	nb_parser_unget(p, &t);
	return NB_OK;
}

static int parse_pigment_mods(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment *pig)
{
	for (;;) {
		struct nb_token t;
		struct nb_transform tr;
		int hit, rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if ((rc = nb_grammar_transform_mod(p, &t, &tr, &hit)))
			return rc;
		if (hit) {
			if ((rc = nb_grammar_pigment_transform(p, pig, &tr)))
				return rc;
		} else if (nb_tok_is_kw(&t, "quick_color") || nb_tok_is_kw(&t, "quick_colour")) {
			/* Only used by POV-Ray at render quality below 6; read and drop it. */
			struct nb_color c;
			if ((rc = nb_expr_color(p, &c)))
				return rc;
		} else if (nb_grammar_kw_in(&t, pattern_modifiers)) {
			return nb_grammar_unsupported(p, &t);
		} else {
			return nb_grammar_end_error(p, kw, &t);
		}
	}
}

static int parse_pigment(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment **pig,
			 int fresh, int depth)
{
	struct nb_token t;
	int rc, had_pattern = 0;

	if (depth > MAX_PIGMENT_DEPTH)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Pigments nested too deeply.");
	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (ident_of(&t, NB_VAL_PIGMENT)) {
		if (!(*pig = nb_grammar_pigment_copy(p, t.value->ptr, &rc)))
			return rc ? rc : nb_grammar_nomem(p);
		had_pattern = 1;
	} else {
		nb_parser_unget(p, &t);
	}
	if ((rc = parse_pattern(p, *pig, &had_pattern, depth)))
		return rc;
	if (fresh && !had_pattern)
		nb_parser_warning(p, kw, "Pigment type unspecified or not 1st item.");
	return parse_pigment_mods(p, kw, *pig);
}

int nb_grammar_parse_pigment(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment **pig,
			     int fresh)
{
	return parse_pigment(p, kw, pig, fresh, 0);
}

/* ---- finish ---- */

/* `reflection`: the old single colour, or { min [, max] fresnel falloff metallic }. */
static int parse_reflection(struct nb_parser *p, const struct nb_token *kw, struct nb_finish *f)
{
	struct nb_token t;
	int yes, rc = nb_grammar_peek_expr(p, &yes);
	if (rc)
		return rc;
	if (yes) {
		if ((rc = read_rgb(p, &f->reflection_max)))
			return rc;
		f->reflection_min = f->reflection_max;
		f->reflection_falloff = 1;
		f->reflection_fresnel = 0;
		return NB_OK;
	}
	if ((rc = nb_parser_peek(p, &t)))
		return rc;
	if (!nb_tok_is_punct(&t, '{'))
		return NB_OK; /* POV-Ray leaves the finish unchanged */
	if ((rc = nb_grammar_begin(p, kw)) || (rc = read_rgb(p, &f->reflection_min)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_grammar_peek_expr(p, &yes)))
		return rc;
	int second = yes;
	if (second) {
		if ((rc = read_rgb(p, &f->reflection_max)))
			return rc;
	} else {
		f->reflection_max = f->reflection_min;
	}
	for (;;) {
		double v;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if (nb_tok_is_kw(&t, "fresnel")) {
			if ((rc = nb_grammar_allow_float(p, 1, &v)))
				return rc;
			/* (int)v != 0 without the undefined cast: NaN and huge values are on. */
			f->reflection_fresnel = !(fabs(v) < 1.0);
			/* Without an explicit second colour, fresnel reflection starts from 0. */
			if (!second && f->reflection_fresnel)
				f->reflection_min = nb_rgb_make(0, 0, 0);
		} else if (nb_tok_is_kw(&t, "falloff")) {
			if ((rc = nb_expr_float(p, &f->reflection_falloff)))
				return rc;
		} else if (nb_tok_is_kw(&t, "metallic")) {
			if ((rc = nb_grammar_allow_float(p, 1, &f->reflection_metallic)))
				return rc;
		} else if (nb_tok_is_kw(&t, "exponent")) {
			return nb_grammar_unsupported(p, &t);
		} else {
			return nb_grammar_end_error(p, kw, &t);
		}
	}
}

/* `diffuse` may carry `albedo` and a second (backside) value. */
static int parse_diffuse(struct nb_parser *p, struct nb_finish *f)
{
	struct nb_token t;
	int yes, rc = nb_parser_peek(p, &t);
	if (rc)
		return rc;
	if (nb_tok_is_kw(&t, "albedo"))
		return nb_grammar_unsupported(p, &t);
	if ((rc = nb_expr_float(p, &f->diffuse)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_grammar_peek_float(p, &yes)))
		return rc;
	if (yes) {
		double back;
		if ((rc = nb_parser_peek(p, &t)) || (rc = nb_expr_float(p, &back)))
			return rc;
		if (back != 0)
			return nb_grammar_error(p, &t, NB_ERR_UNSUPPORTED,
						"diffuse backside illumination is not supported yet");
	}
	return NB_OK;
}

/* `phong` and `specular` accept `albedo`, which rescales them: not implemented. */
static int parse_albedo_float(struct nb_parser *p, double *out)
{
	struct nb_token t;
	int rc = nb_parser_peek(p, &t);
	if (rc)
		return rc;
	if (nb_tok_is_kw(&t, "albedo"))
		return nb_grammar_unsupported(p, &t);
	return nb_expr_float(p, out);
}

static int parse_finish_item(struct nb_parser *p, const struct nb_token *t, struct nb_finish *f, int *hit)
{
	int yes, rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "ambient")) {
		rc = read_rgb(p, &f->ambient);
	} else if (nb_tok_is_kw(t, "emission")) {
		rc = read_rgb(p, &f->emission);
	} else if (nb_tok_is_kw(t, "diffuse")) {
		rc = parse_diffuse(p, f);
	} else if (nb_tok_is_kw(t, "brilliance")) {
		rc = nb_expr_float(p, &f->brilliance);
	} else if (nb_tok_is_kw(t, "phong")) {
		rc = parse_albedo_float(p, &f->phong);
	} else if (nb_tok_is_kw(t, "phong_size")) {
		rc = nb_expr_float(p, &f->phong_size);
	} else if (nb_tok_is_kw(t, "specular")) {
		rc = parse_albedo_float(p, &f->specular);
	} else if (nb_tok_is_kw(t, "roughness")) {
		/* Stored as written; POV-Ray keeps 1/roughness internally. */
		if (!(rc = nb_expr_float(p, &f->roughness)) && f->roughness == 0)
			nb_parser_warning(p, t, "Zero roughness used.");
	} else if (nb_tok_is_kw(t, "metallic")) {
		f->metallic = 1;
		if (!(rc = nb_grammar_peek_float(p, &yes)) && yes)
			rc = nb_expr_float(p, &f->metallic);
	} else if (nb_tok_is_kw(t, "reflection")) {
		rc = parse_reflection(p, t, f);
	} else if (nb_tok_is_kw(t, "conserve_energy")) {
		f->conserve_energy = 1;
	} else if (nb_tok_is_kw(t, "crand")) {
		/* crand's random grain is not rendered yet: only crand 0 is accepted. */
		if (!(rc = nb_expr_float(p, &f->crand)) && f->crand != 0)
			rc = nb_grammar_unsupported(p, t);
	} else {
		*hit = 0;
	}
	return rc;
}

int nb_grammar_parse_finish(struct nb_parser *p, const struct nb_token *kw, struct nb_finish **f)
{
	struct nb_token t;
	int rc;

	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (ident_of(&t, NB_VAL_FINISH)) {
		if (!(*f = nb_arena_dup(p->arena, t.value->ptr, sizeof **f)))
			return nb_grammar_nomem(p);
	} else {
		nb_parser_unget(p, &t);
	}
	for (;;) {
		int hit;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if ((rc = parse_finish_item(p, &t, *f, &hit)))
			return rc;
		if (hit)
			continue;
		if (nb_grammar_kw_in(&t, finish_unsupported))
			return nb_grammar_unsupported(p, &t);
		return nb_grammar_end_error(p, kw, &t);
	}
}

/* ---- texture ---- */

/* POV-Ray's [pnf_ids]: pigment and finish identifiers replacing the texture's parts. */
static int parse_texture_ids(struct nb_parser *p, struct nb_texture *tex, int *modified)
{
	for (;;) {
		struct nb_token t;
		int rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (ident_of(&t, NB_VAL_PIGMENT)) {
			if (!(tex->pigment = nb_grammar_pigment_copy(p, t.value->ptr, &rc)))
				return rc ? rc : nb_grammar_nomem(p);
		} else if (ident_of(&t, NB_VAL_FINISH)) {
			if (!(tex->finish = nb_arena_dup(p->arena, t.value->ptr, sizeof *tex->finish)))
				return nb_grammar_nomem(p);
		} else {
			nb_parser_unget(p, &t);
			return NB_OK;
		}
		*modified = 1;
	}
}

/* pigment, finish and transforms modifying the (top layer of the) texture. */
static int parse_texture_body(struct nb_parser *p, struct nb_texture *tex, int *modified)
{
	for (;;) {
		struct nb_token t;
		struct nb_transform tr;
		int hit, rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_kw(&t, "pigment")) {
			rc = nb_grammar_parse_pigment(p, &t, &tex->pigment, 0);
		} else if (nb_tok_is_kw(&t, "finish")) {
			rc = nb_grammar_parse_finish(p, &t, &tex->finish);
		} else if (nb_tok_is_kw(&t, "no_bump_scale")) {
			rc = NB_OK; /* only affects normals */
		} else if (nb_tok_is_kw(&t, "normal")) {
			return nb_grammar_unsupported(p, &t);
		} else {
			if ((rc = nb_grammar_transform_mod(p, &t, &tr, &hit)))
				return rc;
			if (!hit) {
				nb_parser_unget(p, &t);
				return NB_OK;
			}
			rc = nb_grammar_texture_transform(p, tex, &tr);
		}
		if (rc)
			return rc;
		*modified = 1;
	}
}

int nb_grammar_parse_texture(struct nb_parser *p, const struct nb_token *kw, struct nb_texture **out)
{
	struct nb_token t;
	struct nb_texture *tex;
	int rc, modified = 0;

	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (ident_of(&t, NB_VAL_TEXTURE)) {
		if (!(tex = nb_grammar_texture_copy(p, t.value->ptr, &rc)))
			return rc ? rc : nb_grammar_nomem(p);
		modified = 1;
	} else {
		nb_parser_unget(p, &t);
		if (!(tex = nb_grammar_texture_new(p)))
			return nb_grammar_nomem(p);
	}
	if ((rc = parse_texture_ids(p, tex, &modified)) || (rc = parse_texture_body(p, tex, &modified)))
		return rc;
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	/* A texture with no pigment, finish or identifier may be a patterned texture. */
	if (!modified && (nb_grammar_kw_in(&t, pattern_keywords) || nb_tok_is_kw(&t, "checker")))
		return nb_grammar_unsupported(p, &t);
	if (nb_tok_is_punct(&t, '}')) {
		*out = tex;
		return NB_OK;
	}
	if (nb_grammar_kw_in(&t, texture_unsupported) || nb_grammar_kw_in(&t, pattern_modifiers))
		return nb_grammar_unsupported(p, &t);
	return nb_grammar_end_error(p, kw, &t);
}

/* ---- interior ---- */

int nb_grammar_parse_interior(struct nb_parser *p, const struct nb_token *kw, struct nb_interior **in)
{
	struct nb_token t;
	int rc;

	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (ident_of(&t, NB_VAL_INTERIOR)) {
		if (!(*in = nb_grammar_interior_copy(p, t.value->ptr, &rc)))
			return rc ? rc : nb_grammar_nomem(p);
	} else {
		nb_parser_unget(p, &t);
	}
	if (!*in && !(*in = nb_grammar_interior_new(p)))
		return nb_grammar_nomem(p);
	for (;;) {
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if (nb_tok_is_kw(&t, "ior"))
			rc = nb_expr_float(p, &(*in)->ior);
		else if (nb_tok_is_kw(&t, "fade_distance"))
			rc = nb_expr_float(p, &(*in)->fade_distance);
		else if (nb_tok_is_kw(&t, "fade_power"))
			rc = nb_expr_float(p, &(*in)->fade_power);
		else if (nb_tok_is_kw(&t, "fade_color") || nb_tok_is_kw(&t, "fade_colour"))
			rc = read_rgb(p, &(*in)->fade_color);
		else if (nb_grammar_kw_in(&t, interior_unsupported))
			return nb_grammar_unsupported(p, &t);
		else
			return nb_grammar_end_error(p, kw, &t);
		if (rc)
			return rc;
	}
}
