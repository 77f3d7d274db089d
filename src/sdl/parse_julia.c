/* parse_julia.c: `julia_fractal { <c> ... }` as POV-Ray 3.7 reads it (Parse_Julia_Fractal):
 * the 4-D parameter first, then in any order max_iteration (floored, at least 1), slice
 * <4-D normal>, distance (normalised; a zero normal or t component is an error), precision
 * (at least 1, stored as its inverse), quaternion or hypercomplex, and the function: sqr,
 * cube, reciprocal, pwr(x, y) or one of exp, ln, sin, asin, cos, acos, tan, atan, sinh,
 * asinh, cosh, acosh, tanh, atanh. Quaternions take only sqr and cube. The object
 * modifiers follow (parse_object.c).
 */
#include <math.h>

#include "scene/julia.h"
#include "sdl/grammar.h"

/* POV-Ray's EPSILON, below which a slice vector or its t component counts as zero. */
#define SLICE_EPSILON 1e-10
/* nimbus's cap on max_iteration (POV-Ray has none; the orbit is kept per ray). */
#define MAX_ITERATIONS 1000000

static const char *const func_names[] = {
	"exp", "ln", "sin", "asin", "cos", "acos", "tan", "atan", "sinh", "asinh", "cosh",
	"acosh", "tanh", "atanh", "pwr", "sqr", "cube", "reciprocal", NULL
};

static int parse_slice(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	double *s = o->u.julia.slice;
	int rc = nb_expr_vector_n(p, 4, s);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &o->u.julia.slice_dist)))
		return rc;
	double l2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3];
	if (fabs(l2) < SLICE_EPSILON)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Slice vector is zero.");
	if (fabs(s[3]) < SLICE_EPSILON)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Slice t component is zero.");
	double l = sqrt(l2);
	for (int i = 0; i < 4; i++)
		s[i] /= l;
	return NB_OK;
}

/* `pwr (x, y)`: the complex exponent. */
static int parse_pwr(struct nb_parser *p, struct nb_object *o)
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (!nb_tok_is_punct(&t, '('))
		return nb_parser_expected(p, &t, "(");
	if ((rc = nb_expr_float(p, &o->u.julia.exponent[0])) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_float(p, &o->u.julia.exponent[1])) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (!nb_tok_is_punct(&t, ')'))
		return nb_parser_expected(p, &t, ")");
	return NB_OK;
}

/* One keyword after the parameter; *hit 0 for any other token. */
static int julia_keyword(struct nb_parser *p, const struct nb_token *t, struct nb_object *o,
			 int *hit)
{
	double v;
	int rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "max_iteration")) {
		if (!(rc = nb_expr_float(p, &v))) {
			v = floor(v);
			o->u.julia.iterations = v <= 0 ? 1 : v > MAX_ITERATIONS ? MAX_ITERATIONS : (int)v;
		}
	} else if (nb_tok_is_kw(t, "slice")) {
		rc = parse_slice(p, t, o);
	} else if (nb_tok_is_kw(t, "precision")) {
		if (!(rc = nb_expr_float(p, &v)))
			o->u.julia.precision = 1.0 / (v < 1.0 ? 1.0 : v);
	} else if (nb_tok_is_kw(t, "quaternion")) {
		o->u.julia.hypercomplex = 0;
	} else if (nb_tok_is_kw(t, "hypercomplex")) {
		o->u.julia.hypercomplex = 1;
	} else {
		for (int i = 0; func_names[i]; i++)
			if (nb_tok_is_kw(t, func_names[i])) {
				o->u.julia.func = i;
				return i == NB_JULIA_PWR ? parse_pwr(p, o) : NB_OK;
			}
		*hit = 0;
	}
	return rc;
}

int nb_grammar_julia_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct nb_token t;
	int rc, hit;
	double *s = o->u.julia.slice;
	s[0] = s[1] = s[2] = 0.0;
	s[3] = 1.0;
	o->u.julia.slice_dist = 0.0;
	o->u.julia.iterations = 20;
	o->u.julia.precision = 1.0 / 20.0;
	o->u.julia.hypercomplex = 0;
	o->u.julia.func = NB_JULIA_SQR;
	o->u.julia.exponent[0] = o->u.julia.exponent[1] = 0.0;
	if ((rc = nb_expr_vector_n(p, 4, o->u.julia.c)))
		return rc;
	for (;;) {
		if ((rc = nb_parser_next(p, &t)) || (rc = julia_keyword(p, &t, o, &hit)))
			return rc;
		if (!hit) {
			nb_parser_unget(p, &t);
			break;
		}
	}
	if (!o->u.julia.hypercomplex && o->u.julia.func != NB_JULIA_SQR &&
	    o->u.julia.func != NB_JULIA_CUBE)
		return nb_grammar_error(p, kw, NB_ERR_PARSE,
					"Illegal function: quaternion only supports sqr and cube");
	nb_julia_setup(o);
	return NB_OK;
}
