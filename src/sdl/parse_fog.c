/* parse_fog.c: `fog { }` (POV-Ray 3.7's Parse_Fog) into scene->fogs, and fog identifiers.
 *
 * What POV-Ray 3.7.0 does, measured where it is not obvious:
 * - a fog without `distance` (or distance 0) is accepted silently and has no effect;
 * - `fog_type` other than 1 or 2 warns "Unknown fog type." and renders as constant fog;
 * - a bare float is the distance, with the warning "Should use distance keyword.";
 * - rotate, scale, matrix and transform turn only the ground fog's `up` (as a direction);
 *   `translate` warns "A fog's up vector can't be translated." and does nothing; up is
 *   normalised at the end of the block;
 * - turbulence, octaves, omega and lambda each create the fog's turbulence (octaves clamped
 *   to 1..10), turbulence <0,0,0> by default.
 * Several fogs all apply; render/fog.c says why their order does not matter.
 */
#include <string.h>

#include "sdl/grammar.h"

static void fog_default(struct nb_fog *f)
{
	memset(f, 0, sizeof *f);
	f->type = NB_FOG_CONSTANT;
	f->up = nb_v3(0, 1, 0);
	f->turb_depth = 0.5;
	nb_turbulence_init(&f->turb_params);
}

static int is_fog_ident(const struct nb_token *t)
{
	return t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_FOG;
}

/* Any of turbulence/octaves/omega/lambda switches the fog's turbulence on. */
static int turb_mod(struct nb_parser *p, const struct nb_token *t, struct nb_fog *f, int *hit)
{
	double v;
	int rc;
	*hit = 1;
	if (nb_tok_is_kw(t, "turbulence")) {
		rc = nb_expr_vector(p, &f->turb);
	} else if (nb_tok_is_kw(t, "octaves")) {
		if (!(rc = nb_expr_float(p, &v))) {
			/* (int) truncation, then POV-Ray's clamp against domain errors */
			int o = v < 1.0 ? 1 : v > 10.0 ? 10 : (int)v;
			f->turb_params.octaves = o;
		}
	} else if (nb_tok_is_kw(t, "omega")) {
		if (!(rc = nb_expr_float(p, &v)))
			f->turb_params.omega = (float)v;
	} else if (nb_tok_is_kw(t, "lambda")) {
		if (!(rc = nb_expr_float(p, &v)))
			f->turb_params.lambda = (float)v;
	} else {
		*hit = 0;
		return NB_OK;
	}
	f->has_turb = 1;
	return rc;
}

/* The scalar keywords and `up`. */
static int value_mod(struct nb_parser *p, const struct nb_token *t, struct nb_fog *f, int *hit)
{
	double v;
	int rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "distance")) {
		rc = nb_expr_float(p, &f->distance);
	} else if (nb_tok_is_kw(t, "fog_type")) {
		struct nb_token at;
		if ((rc = nb_parser_peek(p, &at)) || (rc = nb_expr_float(p, &v)))
			return rc;
		f->type = (int)v;
		if (f->type < NB_FOG_CONSTANT || f->type > NB_FOG_GROUND)
			nb_parser_warning(p, &at, "Unknown fog type.");
	} else if (nb_tok_is_kw(t, "fog_alt")) {
		rc = nb_expr_float(p, &f->alt);
	} else if (nb_tok_is_kw(t, "fog_offset")) {
		rc = nb_expr_float(p, &f->offset);
	} else if (nb_tok_is_kw(t, "turb_depth")) {
		rc = nb_expr_float(p, &f->turb_depth);
	} else if (nb_tok_is_kw(t, "up")) {
		rc = nb_expr_vector(p, &f->up);
	} else {
		*hit = 0;
	}
	return rc;
}

/* rotate, scale, matrix, transform: act on `up` alone; translate only warns. */
static int up_transform(struct nb_parser *p, const struct nb_token *t, struct nb_fog *f, int *hit)
{
	struct nb_transform tr;
	int rc;
	if (nb_tok_is_kw(t, "translate")) {
		nb_vec3 v;
		*hit = 1;
		if ((rc = nb_expr_vector(p, &v)))
			return rc;
		nb_parser_warning(p, t, "A fog's up vector can't be translated.");
		return NB_OK;
	}
	if ((rc = nb_grammar_transform_mod(p, t, &tr, hit)) || !*hit)
		return rc;
	f->up = nb_transform_direction(&tr, f->up);
	return NB_OK;
}

int nb_grammar_parse_fog_block(struct nb_parser *p, const struct nb_token *kw, struct nb_fog *out)
{
	struct nb_token t;
	int rc;

	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (is_fog_ident(&t)) {
		*out = *(const struct nb_fog *)t.value->ptr;
	} else {
		fog_default(out);
		nb_parser_unget(p, &t);
	}
	for (;;) {
		int hit, yes;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			break;
		if (nb_grammar_is_color_start(&t)) {
			nb_parser_unget(p, &t);
			if ((rc = nb_expr_color(p, &out->color)))
				return rc;
			continue;
		}
		if ((rc = value_mod(p, &t, out, &hit)))
			return rc;
		if (hit)
			continue;
		nb_parser_unget(p, &t);
		if ((rc = nb_grammar_peek_float(p, &yes)))
			return rc;
		if (yes) {
			if ((rc = nb_expr_float(p, &out->distance)))
				return rc;
			nb_parser_warning(p, &t, "Should use distance keyword.");
			continue;
		}
		if ((rc = nb_parser_next(p, &t)) || (rc = turb_mod(p, &t, out, &hit)))
			return rc;
		if (hit)
			continue;
		if ((rc = up_transform(p, &t, out, &hit)))
			return rc;
		if (!hit)
			return nb_grammar_end_error(p, kw, &t);
	}
	/* POV-Ray's VNormalize: a zero up stays zero instead of becoming NaN. */
	double len = nb_v3_len(out->up);
	if (len > 0.0)
		out->up = nb_v3_scale(out->up, 1.0 / len);
	return NB_OK;
}

int nb_grammar_parse_fog(struct nb_parser *p, const struct nb_token *kw)
{
	struct nb_scene *s = p->scene;
	struct nb_fog f;
	int rc = nb_grammar_parse_fog_block(p, kw, &f);
	if (rc)
		return rc;
	/* Fogs are few: the array is copied on every addition rather than kept with spare
	 * room (the arena frees nothing). */
	struct nb_fog *a = nb_arena_alloc(p->arena, (size_t)(s->n_fogs + 1) * sizeof *a);
	if (!a)
		return nb_grammar_nomem(p);
	if (s->n_fogs)
		memcpy(a, s->fogs, (size_t)s->n_fogs * sizeof *a);
	a[s->n_fogs] = f;
	s->fogs = a;
	s->n_fogs++;
	return NB_OK;
}

int nb_grammar_declare_fog(struct nb_parser *p, const struct nb_token *t, struct nb_value *out,
			   int *hit)
{
	*hit = 0;
	if (is_fog_ident(t)) {
		out->kind = NB_VAL_FOG;
		out->ptr = nb_arena_dup(p->arena, t->value->ptr, sizeof(struct nb_fog));
	} else if (nb_tok_is_kw(t, "fog")) {
		struct nb_fog *f = nb_arena_alloc(p->arena, sizeof *f);
		int rc;
		if (!f)
			return nb_grammar_nomem(p);
		*hit = 1;
		if ((rc = nb_grammar_parse_fog_block(p, t, f)))
			return rc;
		out->kind = NB_VAL_FOG;
		out->ptr = f;
	} else {
		return NB_OK;
	}
	*hit = 1;
	return out->ptr ? NB_OK : nb_grammar_nomem(p);
}
