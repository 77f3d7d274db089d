/* parse_bicubic.c: `bicubic_patch { ... }` as POV-Ray 3.7 reads it (Parse_Bicubic_Patch):
 * in any order type, flatness, u_steps, v_steps (floats truncated to int) and accuracy;
 * `uv_vectors <a>, <b>, <c>, <d>` ends the list; a bare float instead starts the old
 * positional form `type [flatness] u_steps v_steps` (flatness only for types 2 and 3, else
 * 0.1), which also ends it. A type above 1 becomes 1 with a warning, a negative or missing
 * type is an error. Then an optional comma and the 16 control points, row by row (the first
 * index is u), commas optional. The object modifiers follow (parse_object.c).
 */
#include "scene/bicubic.h"
#include "sdl/grammar.h"

static int parse_uv_vectors(struct nb_parser *p, struct nb_bicubic *b)
{
	int rc = NB_OK;
	for (int k = 0; k < 4 && !rc; k++) {
		if (k && (rc = nb_grammar_comma(p)))
			break;
		rc = nb_expr_vector_n(p, 2, b->st[k]);
	}
	return rc;
}

/* POV-Ray's positional parameters, after its warning. */
static int parse_positional(struct nb_parser *p, const struct nb_token *kw, struct nb_bicubic *b)
{
	nb_parser_warning(p, kw, "Should use keywords for bicubic parameters.");
	int rc = nb_expr_int(p, &b->type);
	if (rc)
		return rc;
	if (b->type == 2 || b->type == 3)
		rc = nb_expr_float(p, &b->flatness);
	else
		b->flatness = 0.1;
	if (rc || (rc = nb_expr_int(p, &b->u_steps)))
		return rc;
	return nb_expr_int(p, &b->v_steps);
}

/* The settings before the control points. */
static int parse_settings(struct nb_parser *p, const struct nb_token *kw, struct nb_bicubic *b)
{
	for (;;) {
		struct nb_token t;
		int rc, yes;
		if ((rc = nb_grammar_peek_float(p, &yes)))
			return rc;
		if (yes)
			return parse_positional(p, kw, b);
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_kw(&t, "type"))
			rc = nb_expr_int(p, &b->type);
		else if (nb_tok_is_kw(&t, "flatness"))
			rc = nb_expr_float(p, &b->flatness);
		else if (nb_tok_is_kw(&t, "u_steps"))
			rc = nb_expr_int(p, &b->u_steps);
		else if (nb_tok_is_kw(&t, "v_steps"))
			rc = nb_expr_int(p, &b->v_steps);
		else if (nb_tok_is_kw(&t, "accuracy"))
			rc = nb_expr_float(p, &b->accuracy);
		else if (nb_tok_is_kw(&t, "uv_vectors"))
			return parse_uv_vectors(p, b);
		else {
			nb_parser_unget(p, &t);
			return NB_OK;
		}
		if (rc)
			return rc;
	}
}

int nb_grammar_bicubic_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct nb_bicubic *b = nb_arena_alloc(p->arena, sizeof *b);
	if (!b)
		return nb_grammar_nomem(p);
	nb_bicubic_init(b);
	int rc = parse_settings(p, kw, b);
	if (rc)
		return rc;
	if (b->type > 1) {
		b->type = 1;
		nb_parser_warning(p, kw, "Patch type no longer supported. Using type 1.");
	}
	if (b->type < 0)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Undefined bicubic patch type.");
	if ((rc = nb_grammar_comma(p)))
		return rc;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			if ((rc = nb_expr_vector(p, &b->cp[i][j])))
				return rc;
			if ((i < 3 || j < 3) && (rc = nb_grammar_comma(p)))
				return rc;
		}
	o->u.bicubic.data = b; /* subdivided when the scene is prepared */
	return NB_OK;
}
