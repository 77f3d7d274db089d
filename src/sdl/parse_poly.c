/* parse_poly.c: the parameters of POV-Ray 3.7's polynomial surfaces and superellipsoid:
 * `cubic { <20 coefficients> }`, `quartic { <35 coefficients> }`,
 * `poly { order, <(order+1)(order+2)(order+3)/6 coefficients> }` with order 2..35, and
 * `polynomial { order, xyz(i, j, k): c, ... }` (POV-Ray 3.7's Parse_Polynom: each entry
 * sets the coefficient of x^i y^j z^k, the others are 0), and
 * `superellipsoid { <e, n> }`. The object modifiers after them (`sturm` included) are
 * parse_object.c's.
 */
#include <math.h>

#include "scene/shape.h"
#include "sdl/grammar.h"

/* `< c0, c1, ... >`: exactly the order's number of floats (commas optional), as
 * POV-Ray's Parse_Coeffs reads them. */
static int coeffs(struct nb_parser *p, int order, struct nb_object *o)
{
	int n = nb_poly_term_count(order);
	double *c = nb_arena_alloc(p->arena, (size_t)n * sizeof *c);
	if (!c)
		return nb_grammar_nomem(p);
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (!nb_tok_is_punct(&t, '<'))
		return nb_parser_expected(p, &t, "<");
	for (int i = 0; i < n; i++)
		if ((i > 0 && (rc = nb_grammar_comma(p))) || (rc = nb_expr_float(p, &c[i])))
			return rc;
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (!nb_tok_is_punct(&t, '>'))
		return nb_parser_expected(p, &t, ">");
	o->u.poly.order = order;
	o->u.poly.coeffs = c;
	o->u.poly.sturm = 0;
	return NB_OK;
}

int nb_grammar_cubic_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	return coeffs(p, 3, o);
}

int nb_grammar_quartic_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	return coeffs(p, 4, o);
}

int nb_grammar_poly_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	int order, rc = nb_expr_int(p, &order);
	if (rc || (rc = nb_grammar_comma(p)))
		return rc;
	if (order < 2 || order > NB_POLY_MAX_ORDER)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Order of poly is out of range.");
	return coeffs(p, order, o);
}

/* The slot of x^i y^j z^k in POV-Ray's order (see scene.h), or -1 past the order. */
static int term_index(int order, double i, double j, double k)
{
	if (!(i >= 0 && j >= 0 && k >= 0) || i + j + k > order)
		return -1;
	int t = 0;
	for (int a = order; a >= 0; a--)
		for (int b = order - a; b >= 0; b--)
			for (int c = order - a - b; c >= 0; c--, t++)
				if (a == (int)i && b == (int)j && c == (int)k)
					return t;
	return -1;
}

int nb_grammar_polynomial_params(struct nb_parser *p, const struct nb_token *kw,
				 struct nb_object *o)
{
	int order, rc = nb_expr_int(p, &order);
	if (rc || (rc = nb_grammar_comma(p)))
		return rc;
	if (order < 2 || order > NB_POLY_MAX_ORDER)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Order of polynom is out of range.");
	int n = nb_poly_term_count(order);
	double *c = nb_arena_alloc(p->arena, (size_t)n * sizeof *c);
	if (!c)
		return nb_grammar_nomem(p);
	for (int i = 0; i < n; i++)
		c[i] = 0.0;
	for (;;) {
		struct nb_token t;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (!nb_tok_is_kw(&t, "xyz")) {
			nb_parser_unget(p, &t);
			break;
		}
		double e[3], v;
		if ((rc = nb_parser_expect_punct(p, '(')))
			return rc;
		for (int i = 0; i < 3; i++)
			if ((i > 0 && (rc = nb_grammar_comma(p))) ||
			    (rc = nb_expr_float(p, &e[i])))
				return rc;
		/* POV-Ray truncates the powers to unsigned integers. */
		for (int i = 0; i < 3; i++)
			e[i] = e[i] < 0 ? -1 : floor(e[i]);
		if ((rc = nb_parser_expect_punct(p, ')')) || (rc = nb_parser_expect_punct(p, ':')) ||
		    (rc = nb_expr_float(p, &v)))
			return rc;
		int slot = term_index(order, e[0], e[1], e[2]);
		if (slot < 0)
			return nb_grammar_error(p, &t, NB_ERR_PARSE,
						"Coefficient of polynom is out of range.");
		c[slot] = v;
		if ((rc = nb_grammar_comma(p)))
			return rc;
	}
	o->u.poly.order = order;
	o->u.poly.coeffs = c;
	o->u.poly.sturm = 0;
	return NB_OK;
}

int nb_grammar_superellipsoid_params(struct nb_parser *p, const struct nb_token *kw,
				     struct nb_object *o)
{
	double v[2];
	int rc = nb_expr_vector_n(p, 2, v);
	if (rc)
		return rc;
	/* POV-Ray stores 2/e, e/n and 2/n (a zero gives infinities, as there). */
	o->u.superellipsoid.power[0] = 2.0 / v[0];
	o->u.superellipsoid.power[1] = v[0] / v[1];
	o->u.superellipsoid.power[2] = 2.0 / v[1];
	return NB_OK;
}
