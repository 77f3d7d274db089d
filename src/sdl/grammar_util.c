/* grammar_util.c: the token and error helpers every grammar file uses: POV-Ray's
 * Parse_Begin, Parse_End, Parse_Comma and Allow_Float, the peeks, and its "X found instead"
 * wording for what a token is (nb_grammar_describe).
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "sdl/grammar.h"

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
	case NB_VAL_SKY_SPHERE: return "sky_sphere identifier";
	case NB_VAL_FOG: return "fog identifier";
	case NB_VAL_MEDIA: return "media identifier";
	case NB_VAL_DENSITY: return "density identifier";
	case NB_VAL_RAINBOW: return "rainbow identifier";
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

