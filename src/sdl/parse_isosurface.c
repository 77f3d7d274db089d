/* parse_isosurface.c: `isosurface { function { } ... }` as POV-Ray 3.7 reads it
 * (Parse_Isosurface): the function first, then in any order and any number of times
 * contained_by { box { a, b } | sphere { c, r } }, threshold, accuracy, max_gradient,
 * max_trace, all_intersections, evaluate P0, P1, P2 and open, then the object modifiers
 * (after which these words are no longer read). 3.7 has no `polarity` (3.8 added it).
 * Out-of-range values get POV-Ray's warnings and defaults.
 *
 * nimbus also takes `density { TREE [transforms] }` in place of the function (keep it inside
 * `#ifdef (nimbus_version)`): a density tree (emitters, df3 files, arithmetic, patterns,
 * functions; parse_density_tree.c) whose value is the function's.
 */
#include "pattern/function.h"
#include "sdl/grammar.h"

#define ISO_MAX_TRACE 10

int nb_grammar_container(struct nb_parser *p, const struct nb_token *kw,
			 struct nb_grammar_container *c)
{
	struct nb_token t;
	int rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_parser_next(p, &t)))
		return rc;
	if (nb_tok_is_kw(&t, "box")) {
		nb_vec3 a, b;
		if ((rc = nb_grammar_begin(p, &t)) || (rc = nb_expr_vector(p, &a)) ||
		    (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &b)) ||
		    (rc = nb_grammar_end(p, &t)))
			return rc;
		c->sphere = 0;
		c->lo = nb_v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
		c->hi = nb_v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
	} else if (nb_tok_is_kw(&t, "sphere")) {
		if ((rc = nb_grammar_begin(p, &t)) || (rc = nb_expr_vector(p, &c->center)) ||
		    (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &c->radius)) ||
		    (rc = nb_grammar_end(p, &t)))
			return rc;
		c->sphere = 1;
	} else {
		/* `contained_by { }` keeps the container it had. */
		nb_parser_unget(p, &t);
	}
	return nb_grammar_end(p, kw);
}

static int container(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct nb_grammar_container c = {o->u.iso.sphere, o->u.iso.lo, o->u.iso.hi,
					 o->u.iso.center, o->u.iso.radius};
	int rc = nb_grammar_container(p, kw, &c);
	o->u.iso.sphere = c.sphere;
	o->u.iso.lo = c.lo;
	o->u.iso.hi = c.hi;
	o->u.iso.center = c.center;
	o->u.iso.radius = c.radius;
	return rc;
}

/* POV-Ray stores max_trace as a C short: the float is truncated. */
static int parse_max_trace(struct nb_parser *p, int *out)
{
	double v;
	int rc = nb_expr_float(p, &v);
	if (rc)
		return rc;
	*out = v > 32767.0 ? 32767 : v < -32768.0 ? -32768 : (int)v;
	return NB_OK;
}

/* The keywords between the function and the object modifiers; *hit 0 for any other. */
static int iso_keyword(struct nb_parser *p, const struct nb_token *t, struct nb_object *o,
		       int *hit)
{
	int rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "contained_by"))
		rc = container(p, t, o);
	else if (nb_tok_is_kw(t, "threshold"))
		rc = nb_expr_float(p, &o->u.iso.threshold);
	else if (nb_tok_is_kw(t, "accuracy"))
		rc = nb_expr_float(p, &o->u.iso.accuracy);
	else if (nb_tok_is_kw(t, "max_gradient"))
		rc = nb_expr_float(p, &o->u.iso.max_gradient);
	else if (nb_tok_is_kw(t, "max_trace"))
		rc = parse_max_trace(p, &o->u.iso.max_trace);
	else if (nb_tok_is_kw(t, "all_intersections"))
		o->u.iso.max_trace = ISO_MAX_TRACE;
	else if (nb_tok_is_kw(t, "open"))
		o->u.iso.closed = 0;
	else if (nb_tok_is_kw(t, "evaluate")) {
		o->u.iso.evaluate = 1;
		if (!(rc = nb_expr_float(p, &o->u.iso.eval[0])) && !(rc = nb_grammar_comma(p)) &&
		    !(rc = nb_expr_float(p, &o->u.iso.eval[1])) && !(rc = nb_grammar_comma(p)))
			rc = nb_expr_float(p, &o->u.iso.eval[2]);
	} else
		*hit = 0;
	return rc;
}

/* POV-Ray's checks after the keywords, each with its warning. */
static void check_values(struct nb_parser *p, struct nb_object *o)
{
	if (o->u.iso.accuracy <= 0.0) {
		nb_parser_warning(p, NULL, "Isosurface 'accuracy' is not positive. Using 0.001 (default).");
		o->u.iso.accuracy = 0.001;
	}
	if (o->u.iso.max_gradient <= 0.0) {
		nb_parser_warning(p, NULL, "Isosurface 'max_gradient' is not positive. Using 1.1 (default).");
		o->u.iso.max_gradient = 1.1;
	}
	if (o->u.iso.max_trace > ISO_MAX_TRACE) {
		nb_parser_warning(p, NULL, "Isosurface 'max_trace' exceeds maximum of %d. Using maximum.",
				  ISO_MAX_TRACE);
		o->u.iso.max_trace = ISO_MAX_TRACE;
	}
	if (o->u.iso.max_trace < 1) {
		nb_parser_warning(p, NULL, "Isosurface 'max_trace' is not positive. Using 1 (default).");
		o->u.iso.max_trace = 1;
	}
}

/* `density { TREE [transforms] }` after `isosurface {`: kw is `density`. */
static int density_function(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct nb_token t;
	const struct nb_density *d;
	struct nb_transform all;
	int moved = 0, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_parser_next(p, &t)))
		return rc;
	if (!nb_grammar_starts_tree(&t))
		return nb_parser_expected(p, &t, "density tree (emitter, pattern, function, "
					  "density_file or an arithmetic node)");
	if ((rc = nb_grammar_parse_tree(p, &t, 0, &d)))
		return rc;
	nb_transform_identity(&all);
	for (;;) {
		struct nb_transform tr;
		int hit;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			break;
		if ((rc = nb_grammar_transform_mod(p, &t, &tr, &hit)))
			return rc;
		if (!hit)
			return nb_grammar_end_error(p, kw, &t);
		nb_transform_compose(&all, &all, &tr);
		moved = 1;
	}
	if (moved) {
		struct nb_density_pool *pool = nb_grammar_density_pool(p);
		if (!pool || !(d = nb_density_transform(pool, d, &all)))
			return nb_grammar_nomem(p);
	}
	o->u.iso.density = d;
	return NB_OK;
}

int nb_grammar_isosurface_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct nb_token t;
	struct nb_sdl_function *sf;
	int rc, hit;
	o->u.iso.lo = nb_v3(-1, -1, -1);
	o->u.iso.hi = nb_v3(1, 1, 1);
	o->u.iso.accuracy = 0.001;
	o->u.iso.max_gradient = 1.1;
	o->u.iso.max_trace = 1;
	o->u.iso.closed = 1;
	o->u.iso.index = p->scene->n_isosurfaces++;
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	o->u.iso.file = t.pos.file ? nb_arena_strdup(p->arena, t.pos.file) : NULL;
	o->u.iso.line = t.pos.line;
	if (nb_tok_is_kw(&t, "density")) {
		if ((rc = density_function(p, &t, o)))
			return rc;
	} else if (!nb_tok_is_kw(&t, "function")) {
		return nb_parser_expected(p, &t, "function");
	} else {
		if ((rc = nb_function_parse(p, &t, &sf)))
			return rc;
		const struct nb_function *fn = nb_function_of(sf);
		if (fn->dim != 1)
			return nb_grammar_error(p, &t, NB_ERR_PARSE, "Float function expected, not a "
						"vector function, in isosurface.");
		o->u.iso.fn = fn;
	}
	for (;;) {
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if ((rc = iso_keyword(p, &t, o, &hit)))
			return rc;
		if (!hit) {
			nb_parser_unget(p, &t);
			break;
		}
	}
	check_values(p, o);
	return NB_OK;
}
