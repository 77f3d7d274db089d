/* parse_density_tree.c: nimbus's density trees, written inside `#ifdef (nimbus_version)`:
 * the arithmetic nodes (add, subtract, multiply, divide, min, max, pow, clamp, abs) over
 * operands that are nodes or float constants, emitter {} (spheres, ellipsoids, cylinders
 * and point sets), pattern {} and function {} leaves, and density_file df3 with its
 * interpolation and filters (mean, gaussian, laplace), each file read once per scene.
 * Nodes are made in the scene's density pool; parse_density.c puts a tree or df3 file in
 * a density {} block's pattern position.
 */
#include <string.h>

#include "sdl/grammar.h"
#include "volume/procedural.h"

/* Sources of one emitter {} block. */
#define MAX_SOURCES 65536

/* nimbus's words are not POV-Ray keywords (add, emitter, ...) or are float functions
 * (min, max, pow, abs): a keyword or an undeclared identifier spelled w. */
static int is_word(const struct nb_token *t, const char *w)
{
	return (t->kind == NB_TOK_KEYWORD || (t->kind == NB_TOK_IDENT && !t->value)) &&
	       strcmp(t->text, w) == 0;
}

/* ---- df3 files ---- */

/* After `density_file`: df3 "name", read once per scene (cached by resolved path). Errors
 * are reported at the file name. */
int nb_grammar_read_df3(struct nb_parser *p, const struct nb_grid **out)
{
	struct nb_grammar_media *ms = nb_grammar_media_of(p);
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	struct nb_token at;
	struct nb_error err;
	struct nb_grid *g;
	const char *name;
	char path[4096];
	int rc;

	if (!ms || !pool)
		return nb_grammar_nomem(p);
	if ((rc = nb_parser_expect_kw(p, "df3")) || (rc = nb_parser_peek(p, &at)) ||
	    (rc = nb_expr_string(p, &name)))
		return rc;
	if (!nb_parser_find_file(p, name, path, sizeof path))
		return nb_grammar_error(p, &at, NB_ERR_PARSE, "Cannot read media density file '%s'.", name);
	for (int i = 0; i < ms->n_df3; i++) {
		if (strcmp(ms->df3_paths[i], path) == 0) {
			*out = ms->df3_grids[i];
			return NB_OK;
		}
	}
	nb_error_clear(&err);
	if (nb_grid_read_df3(pool, path, &g, &err))
		return nb_grammar_pool_error(p, &at, &err);
	const char *saved = nb_arena_strdup(p->arena, path);
	int n = ms->n_df3;
	if (!saved || nb_grammar_push_ptr(p, (void ***)&ms->df3_paths, &n, (void *)saved) ||
	    nb_grammar_push_ptr(p, (void ***)&ms->df3_grids, &ms->n_df3, g))
		return nb_grammar_nomem(p);
	*out = g;
	return NB_OK;
}

/* `filter mean w | gaussian s | laplace s` (nimbus), the word `filter` read: a filtered
 * copy of *g. */
int nb_grammar_grid_filter(struct nb_parser *p, const struct nb_token *kw, const struct nb_grid **g)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	enum nb_grid_filter kind;
	struct nb_token t;
	struct nb_error err;
	struct nb_grid *out;
	double v;
	int rc;
	if (!pool)
		return nb_grammar_nomem(p);
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (is_word(&t, "mean"))
		kind = NB_GRID_MEAN;
	else if (is_word(&t, "gaussian"))
		kind = NB_GRID_GAUSSIAN;
	else if (is_word(&t, "laplace"))
		kind = NB_GRID_LAPLACE;
	else
		return nb_parser_expected(p, &t, "mean, gaussian or laplace");
	if ((rc = nb_expr_float(p, &v)))
		return rc;
	nb_error_clear(&err);
	if (nb_grid_filter(pool, *g, kind, v, &out, &err))
		return nb_grammar_pool_error(p, kw, &err);
	*g = out;
	return NB_OK;
}

/* ---- trees ---- */

struct op_word {
	const char *word;
	enum nb_density_kind kind;
	int arity; /* 2, 1 (abs), 3 (clamp: one tree, two floats) */
};

static const struct op_word op_words[] = {
	{"add", NB_DENSITY_ADD, 2}, {"subtract", NB_DENSITY_SUBTRACT, 2},
	{"multiply", NB_DENSITY_MULTIPLY, 2}, {"divide", NB_DENSITY_DIVIDE, 2},
	{"min", NB_DENSITY_MIN, 2}, {"max", NB_DENSITY_MAX, 2}, {"pow", NB_DENSITY_POW, 2},
	{"clamp", NB_DENSITY_CLAMP, 3}, {"abs", NB_DENSITY_ABS, 1}, {NULL, NB_DENSITY_CUSTOM, 0}
};

static const struct op_word *op_of(const struct nb_token *t)
{
	for (const struct op_word *o = op_words; o->word; o++)
		if (is_word(t, o->word))
			return o;
	return NULL;
}

/* Words that start a tree node where a density pattern is expected. */
int nb_grammar_starts_tree(const struct nb_token *t)
{
	return op_of(t) || is_word(t, "emitter");
}

static int node_result(struct nb_parser *p, const struct nb_density *n, const struct nb_density **out)
{
	if (!n)
		return nb_grammar_nomem(p);
	*out = n;
	return NB_OK;
}

/* One operand: a node, or a float expression (a constant). `min(a, b)` and friends stay
 * float expressions: a node word is one only when '{' follows. */
static int parse_operand(struct nb_parser *p, int depth, const struct nb_density **out)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	struct nb_token t, u;
	double v;
	int rc;
	if (!pool)
		return nb_grammar_nomem(p);
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (nb_grammar_starts_tree(&t) || is_word(&t, "pattern") || is_word(&t, "function") ||
	    is_word(&t, "density_file")) {
		if (is_word(&t, "density_file"))
			return nb_grammar_parse_tree(p, &t, depth, out);
		if ((rc = nb_parser_peek(p, &u)))
			return rc;
		if (nb_tok_is_punct(&u, '{'))
			return nb_grammar_parse_tree(p, &t, depth, out);
	}
	nb_parser_unget(p, &t);
	if ((rc = nb_expr_float(p, &v)))
		return rc;
	return node_result(p, nb_density_constant(pool, v), out);
}

/* `pattern { P modifiers }`: the value after warps and wave, as in function { pattern {} }.
 * The noise generator is resolved when parsing ends, as for every pattern. */
static int pattern_leaf(struct nb_parser *p, const struct nb_token *kw, const struct nb_density **out)
{
	struct nb_grammar_media *ms = nb_grammar_media_of(p);
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	struct nb_pattern *pat = nb_arena_alloc(p->arena, sizeof *pat);
	struct nb_token t;
	int rc, hit;
	if (!ms || !pool || !pat)
		return nb_grammar_nomem(p);
	nb_grammar_pattern_init(p, pat, NB_PAT_NONE);
	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)) ||
	    (rc = nb_grammar_pattern_keyword(p, &t, pat, &hit)))
		return rc;
	if (!hit)
		nb_parser_unget(p, &t);
	for (;;) {
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			break;
		if ((rc = nb_grammar_pattern_modifier(p, &t, pat, &hit)))
			return rc;
		if (!hit)
			return nb_grammar_end_error(p, kw, &t);
	}
	if (nb_grammar_push_ptr(p, (void ***)&ms->leaves, &ms->n_leaves, pat))
		return nb_grammar_nomem(p);
	return node_result(p, nb_density_pattern(pool, pat), out);
}

/* `function { expr }`: the raw value at (x, y, z). */
static int function_leaf(struct nb_parser *p, const struct nb_token *kw, const struct nb_density **out)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	struct nb_sdl_function *fn;
	struct nb_pattern tmp;
	int rc;
	if (!pool)
		return nb_grammar_nomem(p);
	if ((rc = nb_function_parse(p, kw, &fn)))
		return rc;
	/* The pattern form carries the compiled function (struct nb_function). */
	nb_function_as_pattern(fn, &tmp);
	return node_result(p, nb_density_function(pool, tmp.u.callback.data), out);
}

/* `density_file df3 "f" [interpolate n] [filter kind v] ...` in a tree. */
static int df3_node(struct nb_parser *p, const struct nb_density **out)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	const struct nb_grid *g;
	int rc, interp = 0;
	if (!pool)
		return nb_grammar_nomem(p);
	if (nb_grammar_volume_next(p))
		return nb_grammar_parse_volume_file(p, out);
	if ((rc = nb_grammar_read_df3(p, &g)))
		return rc;
	for (;;) {
		struct nb_token t;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_kw(&t, "interpolate")) {
			if ((rc = nb_expr_int(p, &interp)))
				return rc;
		} else if (nb_tok_is_kw(&t, "filter")) {
			if ((rc = nb_grammar_grid_filter(p, &t, &g)))
				return rc;
		} else {
			nb_parser_unget(p, &t);
			break;
		}
	}
	return node_result(p, nb_density_grid(pool, g, interp), out);
}

/* One source of an emitter {}: sphere, ellipsoid or cylinder (into *e) or points (a node
 * of its own, into *set). */
static int emitter_source(struct nb_parser *p, const struct nb_token *kw, struct nb_emitter *e,
			  const struct nb_density **set)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	nb_vec3 a, b;
	double r;
	int rc;
	memset(e, 0, sizeof *e);
	e->strength = 1;
	*set = NULL;
	if (!pool)
		return nb_grammar_nomem(p);
	if ((rc = nb_grammar_begin(p, kw)))
		return rc;
	if (is_word(kw, "points")) {
		double *xyz = NULL, radius = 0, strength = 1;
		int n = 0, cap = 0, have_radius = 0;
		for (;;) {
			struct nb_token t;
			if ((rc = nb_parser_next(p, &t)))
				return rc;
			if (nb_tok_is_punct(&t, '}'))
				break;
			if (nb_tok_is_kw(&t, "radius")) {
				if ((rc = nb_expr_float(p, &radius)))
					return rc;
				have_radius = 1;
				continue;
			}
			if (nb_tok_is_kw(&t, "strength")) {
				if ((rc = nb_expr_float(p, &strength)))
					return rc;
				continue;
			}
			nb_parser_unget(p, &t);
			if (n >= MAX_SOURCES)
				return nb_grammar_error(p, &t, NB_ERR_PARSE, "Too many points in emitter.");
			if (n == cap) {
				double *grown = nb_arena_alloc(p->arena, (size_t)(cap ? 2 * cap : 16) * 3 * sizeof *grown);
				if (!grown)
					return nb_grammar_nomem(p);
				if (n)
					memcpy(grown, xyz, (size_t)n * 3 * sizeof *xyz);
				xyz = grown;
				cap = cap ? 2 * cap : 16;
			}
			if ((rc = nb_expr_vector(p, &a)) || (rc = nb_grammar_comma(p)))
				return rc;
			xyz[3 * n] = a.x;
			xyz[3 * n + 1] = a.y;
			xyz[3 * n + 2] = a.z;
			n++;
		}
		if (!have_radius)
			return nb_grammar_error(p, kw, NB_ERR_PARSE, "points {} needs a radius.");
		struct nb_error err;
		nb_error_clear(&err);
		if (!(*set = nb_density_point_set(pool, xyz, n, radius, strength, &err)))
			return nb_grammar_pool_error(p, kw, &err);
		return NB_OK;
	}
	if ((rc = nb_expr_vector(p, &a)) || (rc = nb_grammar_comma(p)))
		return rc;
	e->center[0] = a.x;
	e->center[1] = a.y;
	e->center[2] = a.z;
	if (nb_tok_is_kw(kw, "sphere")) {
		e->shape = NB_EMITTER_SPHERE;
		if ((rc = nb_expr_float(p, &r)))
			return rc;
		e->radius[0] = e->radius[1] = e->radius[2] = r;
	} else if (is_word(kw, "ellipsoid")) {
		e->shape = NB_EMITTER_ELLIPSOID;
		if ((rc = nb_expr_vector(p, &b)))
			return rc;
		e->radius[0] = b.x;
		e->radius[1] = b.y;
		e->radius[2] = b.z;
	} else {
		e->shape = NB_EMITTER_CYLINDER;
		if ((rc = nb_expr_vector(p, &b)) || (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &r)))
			return rc;
		e->end[0] = b.x;
		e->end[1] = b.y;
		e->end[2] = b.z;
		e->radius[0] = e->radius[1] = e->radius[2] = r;
	}
	for (;;) {
		struct nb_token t;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if (!nb_tok_is_kw(&t, "strength"))
			return nb_grammar_end_error(p, kw, &t);
		if ((rc = nb_expr_float(p, &e->strength)))
			return rc;
	}
}

/* `emitter { source ... }`: every source adds. */
static int emitter_node(struct nb_parser *p, const struct nb_token *kw, const struct nb_density **out)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	struct nb_emitter *src = NULL;
	const struct nb_density *sum = NULL;
	int n = 0, cap = 0, rc;
	if (!pool)
		return nb_grammar_nomem(p);
	if ((rc = nb_grammar_begin(p, kw)))
		return rc;
	for (;;) {
		struct nb_token t;
		struct nb_emitter e;
		const struct nb_density *set;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			break;
		if (!nb_tok_is_kw(&t, "sphere") && !nb_tok_is_kw(&t, "cylinder") &&
		    !is_word(&t, "ellipsoid") && !is_word(&t, "points"))
			return nb_parser_expected(p, &t, "sphere, ellipsoid, cylinder or points");
		if ((rc = emitter_source(p, &t, &e, &set)))
			return rc;
		if (set) {
			sum = sum ? nb_density_binary(pool, NB_DENSITY_ADD, sum, set) : set;
			if (!sum)
				return nb_grammar_nomem(p);
			continue;
		}
		if (n >= MAX_SOURCES)
			return nb_grammar_error(p, &t, NB_ERR_PARSE, "Too many sources in emitter.");
		if (n == cap) {
			struct nb_emitter *grown = nb_arena_alloc(p->arena, (size_t)(cap ? 2 * cap : 8) * sizeof *grown);
			if (!grown)
				return nb_grammar_nomem(p);
			if (n)
				memcpy(grown, src, (size_t)n * sizeof *src);
			src = grown;
			cap = cap ? 2 * cap : 8;
		}
		src[n++] = e;
	}
	if (n) {
		struct nb_error err;
		const struct nb_density *em;
		nb_error_clear(&err);
		if (!(em = nb_density_emitters(pool, src, n, &err)))
			return nb_grammar_pool_error(p, kw, &err);
		/* The sources in the order written: spheres and friends, then point sets. */
		sum = sum ? nb_density_binary(pool, NB_DENSITY_ADD, em, sum) : em;
	} else if (!sum) {
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Empty emitter.");
	}
	return node_result(p, sum, out);
}

/* A node whose word kw was just read. */
int nb_grammar_parse_tree(struct nb_parser *p, const struct nb_token *kw, int depth,
		      const struct nb_density **out)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	const struct op_word *op = op_of(kw);
	const struct nb_density *a, *b;
	int rc;
	if (!pool)
		return nb_grammar_nomem(p);
	if (depth > NB_GRAMMAR_DENSITY_DEPTH)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Density tree nested too deeply.");
	if (is_word(kw, "emitter"))
		return emitter_node(p, kw, out);
	if (is_word(kw, "pattern"))
		return pattern_leaf(p, kw, out);
	if (is_word(kw, "function"))
		return function_leaf(p, kw, out);
	if (is_word(kw, "density_file"))
		return df3_node(p, out);
	if (!op)
		return nb_parser_expected(p, kw, "density tree");
	if ((rc = nb_grammar_begin(p, kw)) || (rc = parse_operand(p, depth + 1, &a)) ||
	    (rc = nb_grammar_comma(p)))
		return rc;
	if (op->arity == 1) {
		rc = node_result(p, nb_density_abs(pool, a), out);
	} else if (op->arity == 3) {
		double lo, hi;
		if ((rc = nb_expr_float(p, &lo)) || (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &hi)))
			return rc;
		rc = node_result(p, nb_density_clamp(pool, a, lo, hi), out);
	} else {
		if ((rc = parse_operand(p, depth + 1, &b)) || (rc = nb_grammar_comma(p)))
			return rc;
		rc = node_result(p, nb_density_binary(pool, op->kind, a, b), out);
	}
	return rc ? rc : nb_grammar_end(p, kw);
}
