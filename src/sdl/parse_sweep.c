/* parse_sweep.c: `sphere_sweep { linear_spline | cubic_spline | b_spline [,] n, <c1>, r1,
 * ... [tolerance t] }`, `ovus { bottom, top }` and `parametric { function { } function { }
 * function { } <u1, v1>, <u2, v2> [accuracy a] [max_gradient g] [precompute d, x, y, z]
 * [contained_by { box | sphere }] }` as POV-Ray 3.7's Parse_Sphere_Sweep, Parse_Ovus and
 * Parse_Parametric read them, with their checks and messages (the object modifiers after
 * them, `sturm` for the ovus included, are parse_object.c's).
 */
#include "pattern/function.h"
#include "scene/shape.h"
#include "sdl/grammar.h"

int nb_grammar_sphere_sweep_params(struct nb_parser *p, const struct nb_token *kw,
				   struct nb_object *o)
{
	static const char *const splines[] = {"linear_spline", "cubic_spline", "b_spline"};
	struct nb_token t;
	int rc = nb_parser_next(p, &t), spline = -1;
	if (rc)
		return rc;
	for (int i = 0; i < 3; i++)
		if (nb_tok_is_kw(&t, splines[i]))
			spline = i;
	if (spline < 0)
		return nb_grammar_error(p, &t, NB_ERR_PARSE, "Invalid type of interpolation.");
	double v;
	if ((rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &v)))
		return rc;
	int n = v > 1e6 ? 1000000 : v < -1e6 ? -1000000 : (int)v;
	if (n < 2 || (spline != 0 && n < 4))
		return nb_grammar_error(p, kw, NB_ERR_PARSE,
					"Too few modeling spheres for interpolation type.");
	struct nb_sweep_sphere *s = nb_arena_alloc(p->arena, (size_t)n * sizeof *s);
	if (!s)
		return nb_grammar_nomem(p);
	for (int i = 0; i < n; i++)
		if ((rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &s[i].center)) ||
		    (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &s[i].radius)))
			return rc;
	o->u.sweep.spline = spline;
	o->u.sweep.tolerance = 1e-6;
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (nb_tok_is_kw(&t, "tolerance")) {
		if ((rc = nb_expr_float(p, &o->u.sweep.tolerance)))
			return rc;
	} else {
		nb_parser_unget(p, &t);
	}
	return nb_sphere_sweep_setup(o, p->arena, s, n) ? nb_grammar_nomem(p) : NB_OK;
}

int nb_grammar_ovus_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	double bottom, top;
	int rc = nb_expr_float(p, &bottom);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &top)))
		return rc;
	if (top < 0 || bottom < 0)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Both Ovus radii must be positive");
	if (top >= 2.0 * bottom) {
		/* POV-Ray's substitute: the top sphere alone. */
		nb_parser_warning(p, NULL, "Ovus second radius should be less than twice first radius\n"
				  "Substituing a sphere to ovus as it would be identical & simpler");
		o->kind = NB_SHAPE_SPHERE;
		o->u.sphere.center = nb_v3(0, bottom, 0);
		o->u.sphere.radius = top;
		return NB_OK;
	}
	o->u.ovus.bottom = bottom;
	o->u.ovus.top = top;
	nb_ovus_setup(o);
	return NB_OK;
}

/* `contained_by { box { a, b } | sphere { c, r } }` (an empty block keeps the default). */
static int param_container(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct nb_grammar_container c = {o->u.param.sphere, o->u.param.lo, o->u.param.hi,
					 o->u.param.center, o->u.param.radius};
	int rc = nb_grammar_container(p, kw, &c);
	o->u.param.sphere = c.sphere;
	o->u.param.lo = c.lo;
	o->u.param.hi = c.hi;
	o->u.param.center = c.center;
	o->u.param.radius = c.radius;
	return rc;
}

/* `precompute depth [,] [x] [,] [y] [,] [z]`: *axes gets the bits 1 x, 2 y, 4 z. */
static int param_precompute(struct nb_parser *p, int *depth, int *axes)
{
	static const char *const names[] = {"x", "y", "z"};
	double v;
	int rc = nb_expr_float(p, &v);
	if (rc)
		return rc;
	*depth = v > 1e6 ? 1000000 : v < -1e6 ? -1000000 : (int)v;
	for (int k = 0; k < 3; k++) {
		struct nb_token t;
		if ((rc = nb_grammar_comma(p)) || (rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_kw(&t, names[k]))
			*axes |= 1 << k;
		else
			nb_parser_unget(p, &t);
	}
	return NB_OK;
}

static int param_function(struct nb_parser *p, struct nb_object *o, int k)
{
	struct nb_token t;
	struct nb_sdl_function *sf;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (!nb_tok_is_kw(&t, "function"))
		return nb_parser_expected(p, &t, "function");
	if ((rc = nb_function_parse(p, &t, &sf)))
		return rc;
	const struct nb_function *fn = nb_function_of(sf);
	if (fn->dim != 1)
		return nb_grammar_error(p, &t, NB_ERR_PARSE, "Float function expected, not a "
					"vector function, in parametric.");
	o->u.param.fn[k] = fn;
	return NB_OK;
}

int nb_grammar_parametric_params(struct nb_parser *p, const struct nb_token *kw,
				 struct nb_object *o)
{
	double a[2], b[2];
	int rc, depth = 1, axes = 0;
	o->u.param.lo = nb_v3(-1, -1, -1);
	o->u.param.hi = nb_v3(1, 1, 1);
	o->u.param.accuracy = 0.001;
	o->u.param.max_gradient = 1.0;
	for (int k = 0; k < 3; k++)
		if ((k > 0 && (rc = nb_grammar_comma(p))) || (rc = param_function(p, o, k)))
			return rc;
	if ((rc = nb_expr_vector_n(p, 2, a)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_vector_n(p, 2, b)))
		return rc;
	o->u.param.umin = fmin(a[0], b[0]);
	o->u.param.umax = fmax(a[0], b[0]);
	o->u.param.vmin = fmin(a[1], b[1]);
	o->u.param.vmax = fmax(a[1], b[1]);
	for (;;) {
		struct nb_token t;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_kw(&t, "accuracy"))
			rc = nb_expr_float(p, &o->u.param.accuracy);
		else if (nb_tok_is_kw(&t, "max_gradient"))
			rc = nb_expr_float(p, &o->u.param.max_gradient);
		else if (nb_tok_is_kw(&t, "precompute"))
			rc = param_precompute(p, &depth, &axes);
		else if (nb_tok_is_kw(&t, "contained_by"))
			rc = param_container(p, &t, o);
		else {
			nb_parser_unget(p, &t);
			break;
		}
		if (rc)
			return rc;
		if (nb_tok_is_kw(&t, "precompute") && (depth < 1 || depth > 20))
			return nb_grammar_error(p, &t, NB_ERR_PARSE, "Precompute: invalid depth");
	}
	if (axes && nb_parametric_precompute(o, p->arena, axes, depth) != 0)
		return nb_grammar_nomem(p);
	return NB_OK;
}
