/* parse_pattern.c: patterns, their modifiers and warps, and blend maps (POV-Ray 3.7's
 * Parse_Pattern, Parse_Warp, Parse_Colour_Map, Parse_Blend_Map and Parse_Blend_List), shared
 * by pigments, normals and textures (parse_texture.c) and by `pattern { }` in functions.
 *
 * Warps are kept in declaration order; a transform written right after another transform
 * is merged into it, as POV-Ray's Transform_Tpattern does, so the renderer sees one matrix
 * per run of transforms. Map entries (pigments, normals, textures) are never transformed by
 * the pattern that holds them: POV-Ray evaluates them at the point its warps produced
 * (Compute_Pigment's TPoint), so their own transforms stay relative to that point and maps
 * can be shared between copies.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sdl/grammar.h"

/* POV-Ray's limit on blend map entries (MAX_BLEND_MAP_ENTRIES). */
#define MAX_MAP_ENTRIES 256

/* Pattern keywords of POV-Ray 3.7 that nimbus does not evaluate yet. */
static const char *const pattern_unsupported[] = {
	NULL
};

/* ---- the pattern record ---- */

int nb_grammar_noise_generator(struct nb_parser *p)
{
	struct nb_grammar_state *g = nb_grammar_state_of(p);
	if (g && g->noise_generator_set)
		return p->scene->global.noise_generator;
	return nb_parser_version(p) < 3.5 ? 1 : 2;
}

/* The kind-specific defaults (POV-Ray's Init_TPat_Fields and the pattern keyword cases). */
static void set_kind(struct nb_pattern *pat, enum nb_pattern_kind kind)
{
	memset(&pat->u, 0, sizeof pat->u);
	pat->kind = kind;
	pat->frequency = nb_grammar_pattern_blocks(kind) ? 0.0f : 1.0f;
	switch (kind) {
	case NB_PAT_MARBLE: case NB_PAT_WOOD: case NB_PAT_SPIRAL1: case NB_PAT_SPIRAL2:
		pat->wave = NB_WAVE_TRIANGLE;
		break;
	default:
		pat->wave = NB_WAVE_RAMP;
		break;
	}
	switch (kind) {
	case NB_PAT_AGATE: pat->u.agate_turb = 1.0; break;
	case NB_PAT_CRACKLE:
		pat->u.crackle.form = nb_v3(-1, 1, 0);
		pat->u.crackle.metric = 2;
		break;
	case NB_PAT_BRICK:
		pat->u.brick.size = nb_v3(8, 3, 4.5);
		pat->u.brick.mortar = 0.5;
		break;
	case NB_PAT_QUILTED: pat->u.quilted.c0 = pat->u.quilted.c1 = 1.0f; break;
	case NB_PAT_MANDEL: case NB_PAT_JULIA: case NB_PAT_MAGNET:
		pat->u.fractal.exponent = 2;
		pat->u.fractal.exterior_type = 1;
		pat->u.fractal.interior_factor = pat->u.fractal.exterior_factor = 1;
		break;
	case NB_PAT_GRADIENT: pat->u.gradient = nb_v3(1, 0, 0); break;
	case NB_PAT_PAVEMENT:
		pat->u.pavement.sides = 3;
		pat->u.pavement.tiles = pat->u.pavement.pattern = 1;
		break;
	case NB_PAT_RIPPLES: case NB_PAT_WAVES:
		pat->u.number_of_waves = 10; /* global_settings { number_of_waves } default */
		break;
	default: break;
	}
}

/* The number of list entries of a block pattern (pattern.h's nb_pattern_blocks, which the
 * grammar needs without linking the pattern engine). */
int nb_grammar_pattern_blocks(enum nb_pattern_kind kind)
{
	switch (kind) {
	case NB_PAT_CHECKER: case NB_PAT_BRICK: case NB_PAT_OBJECT: return 2;
	case NB_PAT_HEXAGON: return 3;
	case NB_PAT_SQUARE: return 4;
	case NB_PAT_CUBIC: case NB_PAT_TRIANGULAR: return 6;
	default: return 0;
	}
}

void nb_grammar_pattern_init(struct nb_parser *p, struct nb_pattern *pat, enum nb_pattern_kind kind)
{
	(void)p;
	/* 0: global_settings' generator, which may still change later in the file (POV-Ray
	 * reads it when rendering); nb_grammar_surfaces_finish resolves it. */
	memset(pat, 0, sizeof *pat);
	pat->exponent = 1.0f;
	nb_turbulence_init(&pat->turb_params);
	set_kind(pat, kind);
}

int nb_grammar_pattern_copy(struct nb_parser *p, struct nb_pattern *dst, const struct nb_pattern *src)
{
	*dst = *src;
	if (src->n_warps == 0) {
		dst->warps = NULL;
		return NB_OK;
	}
	dst->warps = nb_arena_dup(p->arena, src->warps, (size_t)src->n_warps * sizeof *src->warps);
	return dst->warps ? NB_OK : nb_grammar_nomem(p);
}

/* Warp arrays are copied on every append: patterns hold few warps, and a copy keeps every
 * pattern that shared the old array (a declared pigment's copies) unchanged. */
static struct nb_warp *push_warp(struct nb_parser *p, struct nb_pattern *pat)
{
	struct nb_warp *w = nb_arena_alloc(p->arena, (size_t)(pat->n_warps + 1) * sizeof *w);
	if (!w)
		return NULL;
	if (pat->n_warps)
		memcpy(w, pat->warps, (size_t)pat->n_warps * sizeof *w);
	pat->warps = w;
	return &w[pat->n_warps++];
}

int nb_grammar_pattern_transform(struct nb_parser *p, struct nb_pattern *pat, const struct nb_transform *t)
{
	struct nb_warp *last = pat->n_warps ? &pat->warps[pat->n_warps - 1] : NULL;
	if (last && last->kind == NB_WARP_TRANSFORM) {
		struct nb_warp *w = nb_arena_dup(p->arena, pat->warps, (size_t)pat->n_warps * sizeof *w);
		if (!w)
			return nb_grammar_nomem(p);
		pat->warps = w;
		last = &w[pat->n_warps - 1];
		nb_transform_compose(&last->u.trans, &last->u.trans, t);
		return NB_OK;
	}
	if (!(last = push_warp(p, pat)))
		return nb_grammar_nomem(p);
	last->kind = NB_WARP_TRANSFORM;
	last->u.trans = *t;
	return NB_OK;
}

/* ---- pattern keywords ---- */

static int parse_julia(struct nb_parser *p, struct nb_pattern *pat)
{
	double c[2];
	int rc = nb_expr_vector_n(p, 2, c);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_int(p, &pat->u.fractal.iterations)))
		return rc;
	pat->u.fractal.complex_re = c[0];
	pat->u.fractal.complex_im = c[1];
	return NB_OK;
}

/* `magnet 1|2 mandel N` or `magnet 1|2 julia <c>, N` (POV-Ray's magnet fractals). */
static int parse_magnet(struct nb_parser *p, struct nb_pattern *pat)
{
	struct nb_token t;
	int type, rc = nb_expr_int(p, &type);
	if (rc || (rc = nb_parser_next(p, &t)))
		return rc;
	int julia = nb_tok_is_kw(&t, "julia");
	if (!julia && !nb_tok_is_kw(&t, "mandel"))
		return nb_grammar_error(p, &t, NB_ERR_PARSE, "Invalid magnet pattern found. Valid "
					"types are 'mandel' and 'julia'.");
	if (type != 1 && type != 2)
		return nb_grammar_error(p, &t, NB_ERR_PARSE, "Invalid magnet-%s pattern type found. "
					"Valid types are 1 and 2.", t.text);
	pat->u.fractal.magnet_type = type;
	pat->u.fractal.magnet_julia = julia;
	if (julia)
		return parse_julia(p, pat);
	return nb_expr_int(p, &pat->u.fractal.iterations);
}

/* `tiling N`: POV-Ray keeps N as an unsigned char and wants 1 to 27. */
static int parse_tiling(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat)
{
	double v;
	int rc = nb_expr_float(p, &v);
	if (rc)
		return rc;
	int n = (int)(unsigned char)(int)v;
	if (n < 1 || n > 27)
		return nb_grammar_error(p, t, NB_ERR_PARSE, "Tiling number must be between 1 and 27.");
	if (!nb_pattern_tiling_supported(n))
		return nb_grammar_error(p, t, NB_ERR_UNSUPPORTED, "tiling %d is not supported yet", n);
	pat->u.tiling = n;
	return NB_OK;
}

static int kind_of(const struct nb_token *t, enum nb_pattern_kind *kind)
{
	return t->kind == NB_TOK_KEYWORD && nb_pattern_kind_of(t->text, kind) == NB_OK;
}

/* `function { }` as a pattern (in pattern { }, texture { }, ...): the function's value at
 * the point, through the pattern's wave like any other pattern. */
static int function_pattern(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat,
			    int *hit)
{
	struct nb_sdl_function *fn;
	struct nb_pattern tmp;
	int rc = nb_function_parse(p, t, &fn);
	if (rc)
		return rc;
	nb_function_as_pattern(fn, &tmp);
	set_kind(pat, tmp.kind);
	pat->u = tmp.u;
	*hit = 1;
	return NB_OK;
}

int nb_grammar_pattern_keyword(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat,
			       int *hit)
{
	enum nb_pattern_kind kind;
	double v;
	int rc = NB_OK;

	*hit = 0;
	if (nb_grammar_kw_in(t, pattern_unsupported))
		return nb_grammar_unsupported(p, t);
	if (nb_tok_is_kw(t, "function"))
		return function_pattern(p, t, pat, hit);
	if ((rc = nb_grammar_pattern_source(p, t, pat, hit)) || *hit)
		return rc;
	if ((rc = nb_grammar_surface_pattern(p, t, pat, hit)) || *hit)
		return rc;
	if (!kind_of(t, &kind))
		return NB_OK;
	*hit = 1;
	set_kind(pat, kind);
	switch (kind) {
	case NB_PAT_GRADIENT:
		rc = nb_expr_vector(p, &pat->u.gradient);
		break;
	case NB_PAT_SPIRAL1: case NB_PAT_SPIRAL2:
		if (!(rc = nb_expr_float(p, &v)))
			pat->u.arms = (int)fmax(fmin(v, 1e6), -1e6);
		break;
	case NB_PAT_MANDEL:
		rc = nb_expr_int(p, &pat->u.fractal.iterations);
		break;
	case NB_PAT_JULIA:
		rc = parse_julia(p, pat);
		break;
	case NB_PAT_MAGNET:
		rc = parse_magnet(p, pat);
		break;
	case NB_PAT_TILING:
		rc = parse_tiling(p, t, pat);
		break;
	default:
		break;
	}
	return rc;
}

/* ---- warps ---- */

static int read_turb_params(struct nb_parser *p, const struct nb_token *t, struct nb_turbulence *tb,
			    int *hit)
{
	double v;
	int rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "octaves")) {
		int n;
		if (!(rc = nb_expr_int(p, &n)))
			tb->octaves = n < 1 ? 1 : n > 10 ? 10 : n; /* POV-Ray clamps to 1..10 */
	} else if (nb_tok_is_kw(t, "omega")) {
		if (!(rc = nb_expr_float(p, &v)))
			tb->omega = (float)v;
	} else if (nb_tok_is_kw(t, "lambda")) {
		if (!(rc = nb_expr_float(p, &v)))
			tb->lambda = (float)v;
	} else {
		*hit = 0;
	}
	return rc;
}

/* Which single axis a repeat direction names; POV-Ray requires exactly one. */
static int repeat_axis(struct nb_parser *p, const struct nb_token *at, struct nb_warp *w)
{
	nb_vec3 d = w->u.repeat.dir;
	double c[3] = { d.x, d.y, d.z };
	int axis = -1, n = 0;
	for (int i = 0; i < 3; i++)
		if (c[i] != 0) {
			axis = i;
			n++;
		}
	if (n != 1)
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Can only repeat along 1 axis.");
	w->u.repeat.axis = axis;
	w->u.repeat.width = c[axis];
	return NB_OK;
}

static int warp_item(struct nb_parser *p, const struct nb_token *t, struct nb_warp *w, int *hit)
{
	int rc = NB_OK;
	*hit = 1;
	switch (w->kind) {
	case NB_WARP_TURBULENCE:
		return read_turb_params(p, t, &w->u.turb.t, hit);
	case NB_WARP_REPEAT:
		if (nb_tok_is_kw(t, "offset"))
			rc = nb_expr_vector(p, &w->u.repeat.offset);
		else if (nb_tok_is_kw(t, "flip"))
			rc = nb_expr_vector(p, &w->u.repeat.flip);
		else
			*hit = 0;
		return rc;
	case NB_WARP_BLACK_HOLE:
		if (nb_tok_is_kw(t, "strength"))
			rc = nb_expr_float(p, &w->u.black_hole.strength);
		else if (nb_tok_is_kw(t, "falloff"))
			rc = nb_expr_float(p, &w->u.black_hole.falloff);
		else if (nb_tok_is_kw(t, "inverse"))
			w->u.black_hole.inverse = 1;
		else if (nb_tok_is_kw(t, "repeat")) {
			w->u.black_hole.repeat = 1;
			rc = nb_expr_vector(p, &w->u.black_hole.repeat_dir);
		} else if (nb_tok_is_kw(t, "turbulence")) {
			w->u.black_hole.has_turb = 1;
			rc = nb_expr_vector(p, &w->u.black_hole.turb);
		} else
			*hit = 0;
		return rc;
	case NB_WARP_CYLINDRICAL: case NB_WARP_SPHERICAL: case NB_WARP_TOROIDAL:
		if (nb_tok_is_kw(t, "orientation"))
			rc = nb_expr_vector(p, &w->u.mapping.orientation);
		else if (nb_tok_is_kw(t, "dist_exp"))
			rc = nb_expr_float(p, &w->u.mapping.dist_exp);
		else if (w->kind == NB_WARP_TOROIDAL && nb_tok_is_kw(t, "major_radius"))
			rc = nb_expr_float(p, &w->u.mapping.major_radius);
		else
			*hit = 0;
		return rc;
	default:
		*hit = 0;
		return NB_OK;
	}
}

/* The warp's keyword and its required arguments. */
static int warp_head(struct nb_parser *p, const struct nb_token *t, struct nb_warp *w)
{
	int yes, rc = NB_OK;
	memset(w, 0, sizeof *w);
	if (nb_tok_is_kw(t, "turbulence")) {
		w->kind = NB_WARP_TURBULENCE;
		nb_turbulence_init(&w->u.turb.t);
		return nb_expr_vector(p, &w->u.turb.amount);
	}
	if (nb_tok_is_kw(t, "repeat")) {
		w->kind = NB_WARP_REPEAT;
		if (!(rc = nb_expr_vector(p, &w->u.repeat.dir)))
			rc = repeat_axis(p, t, w);
		return rc;
	}
	if (nb_tok_is_kw(t, "black_hole")) {
		w->kind = NB_WARP_BLACK_HOLE;
		w->u.black_hole.strength = 1;
		w->u.black_hole.falloff = 2;
		if ((rc = nb_expr_vector(p, &w->u.black_hole.center)) || (rc = nb_grammar_comma(p)))
			return rc;
		return nb_expr_float(p, &w->u.black_hole.radius);
	}
	w->u.mapping.orientation = nb_v3(0, 0, 1);
	w->u.mapping.major_radius = 1;
	if (nb_tok_is_kw(t, "cylindrical")) {
		w->kind = NB_WARP_CYLINDRICAL;
	} else if (nb_tok_is_kw(t, "spherical")) {
		w->kind = NB_WARP_SPHERICAL;
	} else if (nb_tok_is_kw(t, "toroidal")) {
		w->kind = NB_WARP_TOROIDAL;
	} else if (nb_tok_is_kw(t, "planar")) {
		w->kind = NB_WARP_PLANAR;
		if ((rc = nb_grammar_peek_expr(p, &yes)) || !yes)
			return rc;
		if ((rc = nb_expr_vector(p, &w->u.mapping.orientation)) || (rc = nb_grammar_comma(p)))
			return rc;
		return nb_expr_float(p, &w->u.mapping.offset);
	} else {
		char found[128];
		nb_grammar_describe(t, found, sizeof found);
		return nb_grammar_error(p, t, NB_ERR_PARSE, "Expected 'warp type', %s found instead", found);
	}
	return rc;
}

/* After `warp`: { kind args modifiers }. */
static int parse_warp(struct nb_parser *p, const struct nb_token *kw, struct nb_pattern *pat)
{
	struct nb_token t;
	struct nb_warp w, *slot;
	int rc, hit;

	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)) || (rc = warp_head(p, &t, &w)))
		return rc;
	for (;;) {
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			break;
		if ((rc = warp_item(p, &t, &w, &hit)))
			return rc;
		if (!hit)
			return nb_grammar_end_error(p, kw, &t);
	}
	if (!(slot = push_warp(p, pat)))
		return nb_grammar_nomem(p);
	*slot = w;
	return NB_OK;
}

/* ---- modifiers ---- */

static int wave_mod(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat, int *hit)
{
	static const struct { const char *kw; enum nb_wave_kind wave; } waves[] = {
		{"ramp_wave", NB_WAVE_RAMP}, {"sine_wave", NB_WAVE_SINE},
		{"triangle_wave", NB_WAVE_TRIANGLE}, {"scallop_wave", NB_WAVE_SCALLOP},
		{"cubic_wave", NB_WAVE_CUBIC}, {"poly_wave", NB_WAVE_POLY},
	};
	*hit = 0;
	for (size_t i = 0; i < sizeof waves / sizeof waves[0]; i++) {
		if (!nb_tok_is_kw(t, waves[i].kw))
			continue;
		*hit = 1;
		pat->wave = waves[i].wave;
		if (pat->wave == NB_WAVE_POLY) {
			/* Allow_Float: without a value the previous exponent stays. */
			double e;
			int rc = nb_grammar_allow_float(p, pat->exponent, &e);
			if (!rc)
				pat->exponent = (float)e;
			return rc;
		}
		return NB_OK;
	}
	return NB_OK;
}

/* `interior n, f` / `exterior n, f` of mandel and julia. */
static int fractal_type(struct nb_parser *p, int *type, double *factor)
{
	int rc = nb_expr_int(p, type);
	if (rc || (rc = nb_grammar_comma(p)))
		return rc;
	return nb_expr_float(p, factor);
}

/* pavement's modifiers, each a float POV-Ray keeps as an unsigned char. */
static int pavement_mod(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat,
			int *hit)
{
	static const char *const kw[] = {
		"number_of_sides", "number_of_tiles", "pattern", "exterior", "interior", "form"
	};
	int *field[] = {
		&pat->u.pavement.sides, &pat->u.pavement.tiles, &pat->u.pavement.pattern,
		&pat->u.pavement.exterior, &pat->u.pavement.interior, &pat->u.pavement.form
	};
	*hit = 0;
	for (int i = 0; i < 6; i++) {
		if (!nb_tok_is_kw(t, kw[i]))
			continue;
		double v;
		int rc = nb_expr_float(p, &v);
		*hit = 1;
		if (rc)
			return rc;
		*field[i] = (int)(unsigned char)(int)fmax(fmin(v, 1e9), -1e9);
		if (i == 0 && *field[i] != 3 && *field[i] != 4 && *field[i] != 6)
			return nb_grammar_error(p, t, NB_ERR_PARSE,
						"number_of_sides of pavement must be 3, 4 or 6.");
		if (i == 0 && !nb_pattern_pavement_supported(*field[i]))
			return nb_grammar_error(p, t, NB_ERR_UNSUPPORTED,
						"pavement with number_of_sides %d is not supported yet",
						*field[i]);
		return NB_OK;
	}
	return NB_OK;
}

/* Modifiers that only mean something for one pattern kind. POV-Ray reads them for any
 * pattern; the value is dropped when the kind does not use it. */
static int kind_mod(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat, int *hit)
{
	double v, dummy;
	nb_vec3 vec;
	int n, rc = NB_OK;
	enum nb_pattern_kind k = pat->kind;
	int fractal = k == NB_PAT_MANDEL || k == NB_PAT_JULIA || k == NB_PAT_MAGNET;
	*hit = 1;
	if (k == NB_PAT_PAVEMENT) {
		if ((rc = pavement_mod(p, t, pat, hit)) || *hit)
			return rc;
		*hit = 1;
	}
	if (nb_tok_is_kw(t, "agate_turb")) {
		if (!(rc = nb_expr_float(p, &v)) && k == NB_PAT_AGATE)
			pat->u.agate_turb = v;
	} else if (nb_tok_is_kw(t, "form")) {
		if (!(rc = nb_expr_vector(p, &vec)) && k == NB_PAT_CRACKLE)
			pat->u.crackle.form = vec;
	} else if (nb_tok_is_kw(t, "metric")) {
		if (!(rc = nb_expr_float(p, &v)) && k == NB_PAT_CRACKLE)
			pat->u.crackle.metric = v;
	} else if (nb_tok_is_kw(t, "offset")) {
		if (!(rc = nb_expr_float(p, &v)) && k == NB_PAT_CRACKLE)
			pat->u.crackle.offset = v;
	} else if (nb_tok_is_kw(t, "solid")) {
		if (k == NB_PAT_CRACKLE)
			pat->u.crackle.solid = 1;
	} else if (nb_tok_is_kw(t, "brick_size")) {
		if (!(rc = nb_expr_vector(p, &vec)) && k == NB_PAT_BRICK)
			pat->u.brick.size = vec;
	} else if (nb_tok_is_kw(t, "mortar")) {
		if (!(rc = nb_expr_float(p, &v)) && k == NB_PAT_BRICK)
			pat->u.brick.mortar = v;
	} else if (nb_tok_is_kw(t, "control0") || nb_tok_is_kw(t, "control1")) {
		if (!(rc = nb_expr_float(p, &v)) && k == NB_PAT_QUILTED) {
			if (t->text[7] == '0')
				pat->u.quilted.c0 = (float)v;
			else
				pat->u.quilted.c1 = (float)v;
		}
	} else if (nb_tok_is_kw(t, "exponent") && fractal && k != NB_PAT_MAGNET) {
		if (!(rc = nb_expr_int(p, &n))) {
			if (n < 2 || n > 33) {
				nb_parser_warning(p, t, "Invalid %s pattern exponent found. Supported "
						  "exponents are 2 to 33. Using default exponent 2.",
						  k == NB_PAT_MANDEL ? "mandel" : "julia");
				n = 2;
			}
			pat->u.fractal.exponent = n;
		}
	} else if (nb_tok_is_kw(t, "interior") && fractal) {
		rc = fractal_type(p, &pat->u.fractal.interior_type, &pat->u.fractal.interior_factor);
	} else if (nb_tok_is_kw(t, "exterior") && fractal) {
		rc = fractal_type(p, &pat->u.fractal.exterior_type, &pat->u.fractal.exterior_factor);
	} else if (nb_tok_is_kw(t, "exponent")) {
		rc = nb_expr_float(p, &dummy);
	} else {
		*hit = 0;
	}
	return rc;
}

int nb_grammar_pattern_modifier(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat,
				int *hit)
{
	struct nb_transform tr;
	double v;
	int rc;

	if ((rc = nb_grammar_transform_mod(p, t, &tr, hit)))
		return rc;
	if (*hit)
		return nb_grammar_pattern_transform(p, pat, &tr);
	if ((rc = read_turb_params(p, t, &pat->turb_params, hit)) || *hit)
		return rc;
	if ((rc = wave_mod(p, t, pat, hit)) || *hit)
		return rc;
	if ((rc = nb_grammar_surface_modifier(p, t, pat, hit)) || *hit)
		return rc;
	*hit = 1;
	if (nb_tok_is_kw(t, "turbulence")) {
		pat->has_turb = 1;
		return nb_expr_vector(p, &pat->turb);
	}
	if (nb_tok_is_kw(t, "frequency")) {
		if (!(rc = nb_expr_float(p, &v)))
			pat->frequency = (float)v;
		return rc;
	}
	if (nb_tok_is_kw(t, "phase")) {
		if (!(rc = nb_expr_float(p, &v)))
			pat->phase = (float)v;
		return rc;
	}
	if (nb_tok_is_kw(t, "noise_generator")) {
		int n;
		if ((rc = nb_expr_int(p, &n)))
			return rc;
		if (n < 0 || n > 3)
			return nb_grammar_error(p, t, NB_ERR_PARSE, "Value for noise_generator must be"
						" 0, 1, 2, or 3.");
		pat->noise_generator = n; /* 0: the global setting */
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "warp"))
		return parse_warp(p, t, pat);
	return kind_mod(p, t, pat, hit);
}

/* ---- maps ---- */

static const char *const map_keywords[] = {
	"color_map", "pigment_map", "normal_map", "slope_map", "texture_map", NULL
};

const char *nb_grammar_map_keyword(enum nb_map_kind kind)
{
	return map_keywords[kind];
}

int nb_grammar_map_kind_of(const struct nb_token *t, enum nb_map_kind *kind)
{
	if (nb_tok_is_kw(t, "colour_map")) {
		*kind = NB_MAP_COLOR;
		return 1;
	}
	for (int i = 0; map_keywords[i]; i++) {
		if (nb_tok_is_kw(t, map_keywords[i])) {
			*kind = (enum nb_map_kind)i;
			return 1;
		}
	}
	return 0;
}

struct map_builder {
	struct nb_map_entry *e;
	int n;
};

static struct nb_map_entry *builder_push(struct nb_parser *p, struct map_builder *b)
{
	if (b->n % 16 == 0) {
		struct nb_map_entry *e = nb_arena_alloc(p->arena, (size_t)(b->n + 16) * sizeof *e);
		if (!e)
			return NULL;
		if (b->n)
			memcpy(e, b->e, (size_t)b->n * sizeof *e);
		b->e = e;
	}
	return memset(&b->e[b->n++], 0, sizeof *b->e);
}

static int entry_body(struct nb_parser *p, const struct nb_token *kw, enum nb_map_kind kind,
		      struct nb_map_entry *e)
{
	int rc;
	switch (kind) {
	case NB_MAP_COLOR:
		if ((rc = nb_expr_color(p, &e->color)))
			return rc;
		return nb_parser_expect_punct(p, ']');
	case NB_MAP_SLOPE: {
		double v[2];
		if ((rc = nb_expr_vector_n(p, 2, v)))
			return rc;
		e->slope[0] = v[0];
		e->slope[1] = v[1];
		return nb_parser_expect_punct(p, ']');
	}
	case NB_MAP_PIGMENT:
		if (!(e->pigment = nb_grammar_pigment_new(p)))
			return nb_grammar_nomem(p);
		return nb_grammar_pigment_body(p, kw, &e->pigment, ']');
	case NB_MAP_NORMAL:
		if (!(e->normal = nb_grammar_normal_new(p)))
			return nb_grammar_nomem(p);
		return nb_grammar_normal_body(p, kw, &e->normal, ']');
	case NB_MAP_TEXTURE:
		return nb_grammar_texture_body(p, kw, &e->texture, ']');
	}
	return NB_OK;
}

/* `[v1, v2 color c1 color c2]`: the colour map form of POV-Ray 1 and 2. */
static int old_color_entry(struct nb_parser *p, struct map_builder *b, double v1)
{
	struct nb_map_entry *e1 = builder_push(p, b), *e2;
	double v2;
	int rc;
	if (!e1)
		return nb_grammar_nomem(p);
	e1->value = (float)v1;
	if ((rc = nb_expr_float(p, &v2)))
		return rc;
	if (!(e2 = builder_push(p, b)))
		return nb_grammar_nomem(p);
	e1 = &b->e[b->n - 2];
	e2->value = (float)v2;
	for (int i = 0; i < 2; i++) {
		struct nb_token t;
		if ((rc = nb_parser_peek(p, &t)))
			return rc;
		if (!nb_tok_is_kw(&t, "color") && !nb_tok_is_kw(&t, "colour"))
			return nb_parser_expected(p, &t, "color");
		if ((rc = nb_expr_color(p, i ? &e2->color : &e1->color)))
			return rc;
	}
	return nb_parser_expect_punct(p, ']');
}

/* `average` maps may leave out an entry's weight (POV-Ray reads it with Allow_Float: when
 * the entry does not start with a float expression the weight is 1, so `[bumps]` and
 * `[function { x } color_map { ... }]` are entries of weight 1, measured). */
static int map_entries(struct nb_parser *p, const struct nb_token *kw, enum nb_map_kind kind,
		       int optional_weight, struct map_builder *b)
{
	for (;;) {
		struct nb_token t;
		double v;
		int yes, rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if (!nb_tok_is_punct(&t, '['))
			return nb_grammar_end_error(p, kw, &t);
		if (b->n >= MAX_MAP_ENTRIES)
			return nb_grammar_error(p, &t, NB_ERR_PARSE, "Blend_Map too long.");
		if (optional_weight) {
			if ((rc = nb_grammar_allow_float(p, 1.0, &v)) || (rc = nb_grammar_comma(p)))
				return rc;
		} else if ((rc = nb_expr_float(p, &v)) || (rc = nb_grammar_comma(p))) {
			return rc;
		}
		if (kind == NB_MAP_COLOR) {
			if ((rc = nb_grammar_peek_float(p, &yes)))
				return rc;
			if (yes) {
				if ((rc = old_color_entry(p, b, v)))
					return rc;
				continue;
			}
		}
		struct nb_map_entry *e = builder_push(p, b);
		if (!e)
			return nb_grammar_nomem(p);
		e->value = (float)v;
		if ((rc = entry_body(p, kw, kind, e)))
			return rc;
	}
}

static const char *const map_empty_error[] = {
	"Must have at least one color in color map.",
	"Must have at least one pigment in pigment map.",
	"Must have at least one normal in normal map.",
	"Must have at least one slope in slope map.",
	"Must have at least one texture in texture map."
};

static int parse_map(struct nb_parser *p, const struct nb_token *kw, enum nb_map_kind kind,
		     int average, const struct nb_map **out)
{
	struct map_builder b = { NULL, 0 };
	struct nb_token t;
	int rc;

	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (t.kind == NB_TOK_IDENT && t.value && t.value->kind == NB_VAL_MAP) {
		const struct nb_map *m = t.value->ptr;
		if (m->kind != kind) {
			char what[64];
			snprintf(what, sizeof what, "%s identifier", map_keywords[kind]);
			return nb_parser_expected(p, &t, what);
		}
		*out = m; /* maps are never changed once built, so sharing is safe */
		return nb_grammar_end(p, kw);
	}
	nb_parser_unget(p, &t);
	if ((rc = map_entries(p, kw, kind, average, &b)))
		return rc;
	if (b.n == 0)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "%s", map_empty_error[kind]);
	/* POV-Ray 3.7.0 keeps entries as written, without checking their order. */
	struct nb_map *m = nb_arena_alloc(p->arena, sizeof *m);
	if (!m)
		return nb_grammar_nomem(p);
	m->kind = kind;
	m->n = b.n;
	m->entries = b.e;
	*out = m;
	return NB_OK;
}

int nb_grammar_parse_map(struct nb_parser *p, const struct nb_token *kw, enum nb_map_kind kind,
			 const struct nb_map **out)
{
	return parse_map(p, kw, kind, 0, out);
}

int nb_grammar_parse_map_for(struct nb_parser *p, const struct nb_token *kw, enum nb_map_kind kind,
			     enum nb_pattern_kind pattern, const struct nb_map **out)
{
	const int average = pattern == NB_PAT_AVERAGE;
	int rc = parse_map(p, kw, kind, average, out);
	if (rc || !average)
		return rc;
	/* An average's entries are weights, never blended: a list (a declared map is shared,
	 * so the flag goes on a copy). */
	struct nb_map *avg = nb_arena_dup(p->arena, *out, sizeof **out);
	if (!avg)
		return nb_grammar_nomem(p);
	avg->is_list = 1;
	*out = avg;
	return NB_OK;
}

/* ---- block pattern lists ---- */

/* POV-Ray's default colours of the block patterns (Check_Default_Map, Brick_Default_Map,
 * Hex_Default_Map). */
static struct nb_color block_default(enum nb_pattern_kind kind, int i)
{
	static const struct nb_color checker[2] = { {0, 0, 1, 0, 0}, {0, 1, 0, 0, 0} };
	/* mortar, brick: measured with povray 3.7.0 (sRGB 188 and 203,108,108 at gamma 1) */
	static const struct nb_color brick[2] = { {0.5, 0.5, 0.5, 0, 0}, {0.6, 0.15, 0.15, 0, 0} };
	static const struct nb_color hexagon[3] = {
		{0, 0, 1, 0, 0}, {0, 1, 0, 0, 0}, {1, 0, 0, 0, 0}
	};
	/* Cubic_Default_Map; square takes its first 4, triangular all 6 */
	static const struct nb_color cubic[6] = {
		{1, 0, 0, 0, 0}, {0, 1, 0, 0, 0}, {0, 0, 1, 0, 0}, {1, 1, 0, 0, 0}, {0, 1, 1, 0, 0},
		{1, 0, 1, 0, 0}
	};
	switch (kind) {
	case NB_PAT_BRICK: return brick[i];
	case NB_PAT_HEXAGON: return hexagon[i];
	case NB_PAT_CUBIC: case NB_PAT_SQUARE: case NB_PAT_TRIANGULAR: return cubic[i];
	default: return checker[i];
	}
}

static const char *const list_item_kw[] = { "color", "pigment", "normal", "slope", "texture" };

/* One list item of `kind`; *got = 0 when the next token does not start one. */
static int list_item(struct nb_parser *p, enum nb_map_kind kind, int colors, struct nb_map_entry *e,
		     int *got)
{
	struct nb_token t;
	int yes, rc;
	*got = 0;
	if (colors) {
		if ((rc = nb_grammar_peek_expr(p, &yes)) || !yes)
			return rc;
		*got = 1;
		return nb_expr_color(p, &e->color);
	}
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (!nb_tok_is_kw(&t, list_item_kw[kind])) {
		nb_parser_unget(p, &t);
		return NB_OK;
	}
	*got = 1;
	switch (kind) {
	case NB_MAP_PIGMENT:
		if (!(e->pigment = nb_grammar_pigment_new(p)))
			return nb_grammar_nomem(p);
		return nb_grammar_parse_pigment(p, &t, &e->pigment, 1);
	case NB_MAP_NORMAL:
		if (!(e->normal = nb_grammar_normal_new(p)))
			return nb_grammar_nomem(p);
		return nb_grammar_parse_normal(p, &t, &e->normal);
	case NB_MAP_TEXTURE:
		return nb_grammar_parse_texture(p, &t, &e->texture);
	default:
		return NB_OK;
	}
}

int nb_grammar_parse_list(struct nb_parser *p, enum nb_pattern_kind pattern, enum nb_map_kind kind,
			  const struct nb_map **out)
{
	int n = nb_grammar_pattern_blocks(pattern), colors = 0, rc, got = 1, i;
	struct nb_map *m = nb_arena_alloc(p->arena, sizeof *m);
	struct nb_token t;

	if (!m || !(m->entries = nb_arena_alloc(p->arena, (size_t)n * sizeof *m->entries)))
		return nb_grammar_nomem(p);
	if ((rc = nb_parser_peek(p, &t)))
		return rc;
	if (kind == NB_MAP_PIGMENT && !nb_tok_is_kw(&t, "pigment")) {
		kind = NB_MAP_COLOR; /* `checker color A color B` */
		colors = 1;
	}
	m->kind = kind;
	m->n = n;
	m->is_list = 1;
	for (i = 0; i < n; i++) {
		struct nb_map_entry *e = &m->entries[i];
		e->value = (float)i;
		if (got && (rc = list_item(p, kind, colors, e, &got)))
			return rc;
		if (got) {
			if ((rc = nb_grammar_comma(p)))
				return rc;
			continue;
		}
		/* Missing items: POV-Ray's default block colours (or default pigments, normals,
		 * textures when the list started with that kind of block). */
		e->color = block_default(pattern, i);
		if (kind == NB_MAP_PIGMENT && !(e->pigment = nb_grammar_pigment_new(p)))
			return nb_grammar_nomem(p);
		if (kind == NB_MAP_NORMAL && !(e->normal = nb_grammar_normal_new(p)))
			return nb_grammar_nomem(p);
		if (kind == NB_MAP_TEXTURE && !(e->texture = nb_grammar_texture_new(p)))
			return nb_grammar_nomem(p);
	}
	*out = m;
	/* The object pattern's list is inside its block (parse_pattern_surface.c). */
	if (pattern == NB_PAT_OBJECT)
		return nb_parser_expect_punct(p, '}');
	return NB_OK;
}

/* ---- pattern { } ---- */

int nb_grammar_parse_pattern_block(struct nb_parser *p, const struct nb_token *kw,
				   struct nb_pattern *out)
{
	struct nb_token t;
	int rc, hit;

	nb_grammar_pattern_init(p, out, NB_PAT_NONE);
	/* A function's pattern may be evaluated while parsing: it takes the generator known
	 * so far (the function engine keeps its own copy, out of the final walk's reach). */
	out->noise_generator = nb_grammar_noise_generator(p);
	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if ((rc = nb_grammar_pattern_keyword(p, &t, out, &hit)))
		return rc;
	if (!hit)
		nb_parser_unget(p, &t);
	for (;;) {
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if ((rc = nb_grammar_pattern_modifier(p, &t, out, &hit)))
			return rc;
		if (!hit)
			return nb_grammar_end_error(p, kw, &t);
	}
}
