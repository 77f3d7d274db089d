/* parse_lathe.c: `lathe { [linear_spline | quadratic_spline | cubic_spline | bezier_spline]
 * n, <p1>, ... }` and `sor { n, <p1>, ... [open] }` as POV-Ray 3.7's Parse_Lathe and
 * Parse_Sor read them, with their checks and messages (`sturm` is an object modifier,
 * parse_object.c). Points are 2-D: x the radius, y the height.
 */
#include "scene/shape.h"
#include "sdl/grammar.h"

/* The count and n points (a comma allowed before each) into the arena. */
static int read_points(struct nb_parser *p, int n, double (**out)[2])
{
	double (*pts)[2] = nb_arena_alloc(p->arena, (size_t)(n > 0 ? n : 1) * sizeof *pts);
	if (!pts)
		return nb_grammar_nomem(p);
	for (int i = 0; i < n; i++) {
		int rc = nb_grammar_comma(p);
		if (rc || (rc = nb_expr_vector_n(p, 2, pts[i])))
			return rc;
	}
	*out = pts;
	return NB_OK;
}

static int point_count(struct nb_parser *p, int *n)
{
	double v;
	int rc = nb_expr_float(p, &v);
	if (rc == NB_OK)
		*n = v > 1e6 ? 1000000 : v < -1e6 ? -1000000 : (int)v;
	return rc;
}

int nb_grammar_lathe_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	static const char *const splines[] = {"linear_spline", "quadratic_spline", "cubic_spline",
					      "bezier_spline"};
	/* POV-Ray 3.7's messages, including its cubic one that names the prism. */
	static const char *const too_few[] = {
		"Lathe with linear splines must have at least two points.",
		"Lathe with quadratic splines must have at least three points.",
		"Prism with cubic splines must have at least four points."};
	static const int min_points[] = {2, 3, 4};
	struct nb_token t;
	int n, rc;
	for (;;) {
		int hit = 0;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		for (int i = 0; i < 4; i++)
			if (nb_tok_is_kw(&t, splines[i])) {
				o->u.lathe.spline = i;
				hit = 1;
			}
		if (!hit) {
			nb_parser_unget(p, &t);
			break;
		}
	}
	if ((rc = point_count(p, &n)))
		return rc;
	int sp = o->u.lathe.spline;
	if (sp < 3 && n < min_points[sp])
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "%s", too_few[sp]);
	if (sp == 3 && ((n & 3) != 0 || n <= 0))
		return nb_grammar_error(p, kw, NB_ERR_PARSE,
					"Lathe with Bezier splines must have four points per segment.");
	double (*pts)[2] = NULL;
	if ((rc = read_points(p, n, &pts)))
		return rc;
	for (int i = 1; i < n - 1; i++)
		if (pts[i][0] < 0.0)
			return nb_grammar_error(p, kw, NB_ERR_PARSE, "Incorrect point in lathe.");
	if (nb_lathe_setup(o, p->arena, (const double (*)[2])pts, n) != 0)
		return nb_grammar_nomem(p);
	return NB_OK;
}

int nb_grammar_sor_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	static const char *const bad = "Incorrect point in surface of revolution.";
	int n, rc = point_count(p, &n);
	if (rc)
		return rc;
	if (n < 4)
		return nb_grammar_error(p, kw, NB_ERR_PARSE,
					"Surface of revolution must have at least four points.");
	double (*pts)[2] = NULL;
	if ((rc = read_points(p, n, &pts)))
		return rc;
	for (int i = 0; i < n; i++)
		if (pts[i][0] < 0.0 || (i > 1 && i < n - 1 && pts[i][1] <= pts[i - 1][1]))
			return nb_grammar_error(p, kw, NB_ERR_PARSE, "%s", bad);
	struct nb_token t;
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (nb_tok_is_kw(&t, "open"))
		o->u.sor.open = 1;
	else
		nb_parser_unget(p, &t);
	rc = nb_sor_setup(o, p->arena, (const double (*)[2])pts, n);
	if (rc == -1)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "%s", bad);
	return rc ? nb_grammar_nomem(p) : NB_OK;
}
