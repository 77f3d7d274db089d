/* parse_rainbow.c: `rainbow { }` (POV-Ray 3.7's Parse_Rainbow) into scene->rainbows, and
 * rainbow identifiers. docs/povray-behaviour.md "Rainbows" has the facts, read in POV-Ray's
 * source and measured:
 * - `direction` has no default: a rainbow without one is an error, as is a zero `up` or an
 *   up along the direction; both are normalised and up is made perpendicular to direction;
 * - angle and width are in degrees; the band runs from angle - width/2 to angle + width/2;
 * - arc_angle and falloff_angle (0 to 360) are halved; falloff_angle defaults to arc_angle
 *   when only arc_angle is given; without arc_angle POV-Ray keeps 180 unconverted;
 * - `colour_map` is the rainbow's pigment (gradient x); without one the rainbow does nothing;
 * - the end of the block converts angle and width even when they came from an identifier
 *   that was converted already (POV-Ray's copy carries the converted values).
 */
#include <math.h>
#include <string.h>

#include "sdl/grammar.h"

#define RAINBOW_EPSILON 1e-10       /* POV-Ray's EPSILON */
#define PI_OVER_180 0.01745329251994329576
#define PI_OVER_360 0.00872664625997164788

static void rainbow_default(struct nb_rainbow *r)
{
	memset(r, 0, sizeof *r);
	r->distance = 1e7;
	r->arc_angle = r->falloff_angle = 180.0;
	r->right = nb_v3(1, 0, 0);
	r->up = nb_v3(0, 1, 0);
}

static int is_rainbow_ident(const struct nb_token *t)
{
	return t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_RAINBOW;
}

/* falloff_angle or arc_angle: 0 to 360 degrees, kept as half the angle in radians. */
static int half_angle(struct nb_parser *p, const struct nb_token *kw, const char *what, double *out)
{
	int rc = nb_expr_float(p, out);
	if (rc)
		return rc;
	if (*out < 0.0 || *out > 360.0)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Illegal %s angle in rainbow (Use value "
					"from 0 to 360 degrees).", what);
	*out *= PI_OVER_360;
	return NB_OK;
}

/* One keyword of the block; *hit = 0 when t is none of them. */
static int rainbow_item(struct nb_parser *p, const struct nb_token *t, struct nb_rainbow *r,
			int *falloff_given, int *arc_given, int *hit)
{
	*hit = 1;
	if (nb_tok_is_kw(t, "angle"))
		return nb_expr_float(p, &r->angle);
	if (nb_tok_is_kw(t, "direction"))
		return nb_expr_vector(p, &r->antisolar);
	if (nb_tok_is_kw(t, "distance"))
		return nb_expr_float(p, &r->distance);
	if (nb_tok_is_kw(t, "jitter"))
		return nb_expr_float(p, &r->jitter);
	if (nb_tok_is_kw(t, "width"))
		return nb_expr_float(p, &r->width);
	if (nb_tok_is_kw(t, "up"))
		return nb_expr_vector(p, &r->up);
	if (nb_tok_is_kw(t, "falloff_angle")) {
		*falloff_given = 1;
		return half_angle(p, t, "falloff", &r->falloff_angle);
	}
	if (nb_tok_is_kw(t, "arc_angle")) {
		*arc_given = 1;
		return half_angle(p, t, "arc", &r->arc_angle);
	}
	if (nb_tok_is_kw(t, "color_map") || nb_tok_is_kw(t, "colour_map")) {
		const struct nb_map *m;
		int rc = nb_grammar_parse_map_for(p, t, NB_MAP_COLOR, NB_PAT_GRADIENT, &m);
		if (rc)
			return rc;
		struct nb_pigment *pig = nb_grammar_pigment_new(p);
		if (!pig)
			return nb_grammar_nomem(p);
		pig->kind = NB_PIGMENT_PATTERN;
		nb_grammar_pattern_init(p, &pig->pattern, NB_PAT_GRADIENT); /* gradient x */
		pig->map = m;
		r->pigment = pig;
		return NB_OK;
	}
	*hit = 0;
	return NB_OK;
}

/* The checks and conversions at the end of the block (`end` is its closing brace). */
static int rainbow_finish(struct nb_parser *p, const struct nb_token *end, struct nb_rainbow *r,
			  int falloff_given, int arc_given)
{
	if (arc_given && !falloff_given)
		r->falloff_angle = r->arc_angle;
	if (r->arc_angle < r->falloff_angle)
		return nb_grammar_error(p, end, NB_ERR_PARSE,
					"Arc angle is smaller than falloff angle in rainbow.");
	r->falloff_width = r->arc_angle - r->falloff_angle;
	if (fabs(nb_v3_dot(r->antisolar, r->antisolar)) < RAINBOW_EPSILON)
		return nb_grammar_error(p, end, NB_ERR_PARSE, "Rainbow's direction vector is zero.");
	if (fabs(nb_v3_dot(r->up, r->up)) < RAINBOW_EPSILON)
		return nb_grammar_error(p, end, NB_ERR_PARSE, "Rainbow's up vector is zero.");
	r->antisolar = nb_v3_norm(r->antisolar);
	r->up = nb_v3_norm(r->up);
	if (fabs(1.0 - fabs(nb_v3_dot(r->up, r->antisolar))) < RAINBOW_EPSILON)
		return nb_grammar_error(p, end, NB_ERR_PARSE,
					"Rainbow's up and direction vector are co-linear.");
	/* up is made perpendicular to the direction through the right vector */
	r->right = nb_v3_cross(r->up, r->antisolar);
	r->up = nb_v3_norm(nb_v3_cross(r->antisolar, r->right));
	r->right = nb_v3_norm(r->right);
	r->angle -= 0.5 * r->width;
	r->angle *= PI_OVER_180;
	r->width *= PI_OVER_180;
	return NB_OK;
}

static int parse_rainbow_block(struct nb_parser *p, const struct nb_token *kw, struct nb_rainbow *out)
{
	struct nb_token t;
	int rc, falloff_given = 0, arc_given = 0;

	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (is_rainbow_ident(&t)) {
		*out = *(const struct nb_rainbow *)t.value->ptr;
	} else {
		rainbow_default(out);
		nb_parser_unget(p, &t);
	}
	for (;;) {
		int hit;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			break;
		if ((rc = rainbow_item(p, &t, out, &falloff_given, &arc_given, &hit)))
			return rc;
		if (!hit)
			return nb_grammar_end_error(p, kw, &t);
	}
	return rainbow_finish(p, &t, out, falloff_given, arc_given);
}

int nb_grammar_parse_rainbow(struct nb_parser *p, const struct nb_token *kw)
{
	struct nb_scene *s = p->scene;
	struct nb_rainbow r;
	int rc = parse_rainbow_block(p, kw, &r);
	if (rc)
		return rc;
	/* Few rainbows: the array is copied on every addition (the arena frees nothing). */
	struct nb_rainbow *a = nb_arena_alloc(p->arena, (size_t)(s->n_rainbows + 1) * sizeof *a);
	if (!a)
		return nb_grammar_nomem(p);
	if (s->n_rainbows)
		memcpy(a, s->rainbows, (size_t)s->n_rainbows * sizeof *a);
	a[s->n_rainbows] = r;
	s->rainbows = a;
	s->n_rainbows++;
	return NB_OK;
}

int nb_grammar_declare_rainbow(struct nb_parser *p, const struct nb_token *t, struct nb_value *out,
			       int *hit)
{
	*hit = 0;
	if (is_rainbow_ident(t)) {
		out->ptr = nb_arena_dup(p->arena, t->value->ptr, sizeof(struct nb_rainbow));
	} else if (nb_tok_is_kw(t, "rainbow")) {
		struct nb_rainbow *r = nb_arena_alloc(p->arena, sizeof *r);
		int rc;
		if (!r)
			return nb_grammar_nomem(p);
		*hit = 1;
		if ((rc = parse_rainbow_block(p, t, r)))
			return rc;
		out->ptr = r;
	} else {
		return NB_OK;
	}
	*hit = 1;
	out->kind = NB_VAL_RAINBOW;
	return out->ptr ? NB_OK : nb_grammar_nomem(p);
}
