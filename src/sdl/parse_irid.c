/* parse_irid.c: `irid { amount [thickness t] [turbulence <u>] }` in a finish (POV-Ray 3.7's
 * Parse_Finish, IRID_TOKEN): the amount first, then the two settings in any order, each as
 * often as wanted (the last counts). Turbulence is read as a vector of which only x is kept.
 * POV-Ray stores all three as floats; they are rounded the same way here, so the renderer
 * (render/irid.c) computes with POV-Ray's values. */
#include "sdl/grammar.h"

int nb_grammar_parse_irid(struct nb_parser *p, const struct nb_token *kw, struct nb_finish *f)
{
	double v;
	int rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_expr_float(p, &v)))
		return rc;
	f->irid = (float)v;
	for (;;) {
		struct nb_token t;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_kw(&t, "thickness")) {
			if ((rc = nb_expr_float(p, &v)))
				return rc;
			f->irid_thickness = (float)v;
		} else if (nb_tok_is_kw(&t, "turbulence")) {
			nb_vec3 u;
			if ((rc = nb_expr_vector(p, &u)))
				return rc;
			f->irid_turbulence = (float)u.x;
		} else {
			nb_parser_unget(p, &t);
			return nb_grammar_end(p, kw);
		}
	}
}
