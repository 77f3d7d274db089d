/* parse_sweep.c: `sphere_sweep { linear_spline | cubic_spline | b_spline [,] n, <c1>, r1,
 * ... [tolerance t] }` and `ovus { bottom, top }` as POV-Ray 3.7's Parse_Sphere_Sweep and
 * Parse_Ovus read them, with their checks and messages (the object modifiers after them,
 * `sturm` for the ovus included, are parse_object.c's).
 */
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
