/* parse_pattern_surface.c: the pattern keywords slope, aoi, object, facets and density_file
 * (POV-Ray 3.7's SLOPE_TOKEN, AOI_TOKEN, OBJECT_TOKEN, FACETS_TOKEN and DENSITY_FILE_TOKEN
 * cases of Parse_Pattern), with facets' `coords`, `size` and `metric` and density_file's
 * `interpolate`. The values are pattern/pattern_surface.h's (slope, aoi, facets), the
 * object's inside test (object) and the df3 grid (density_file). */
#include <string.h>

#include "pattern/pattern_surface.h"
#include "scene/shape.h"
#include "sdl/grammar.h"

/* The value of a density_file pattern: the grid's density (volume/, the media's own). */
struct df3_source {
	const struct nb_grid *grid;
	const struct nb_density *density;
};

static double df3_value(const void *data, nb_vec3 q)
{
	const struct df3_source *d = data;
	return nb_density_eval(d->density, q.x, q.y, q.z);
}

static double object_value(const void *data, nb_vec3 q)
{
	return nb_object_inside(data, q) ? 1.0 : 0.0;
}

/* The kind with its generic defaults, warps and turbulence kept (parse_pattern.c's
 * set_kind, whose kinds are the pattern engine's named ones). */
static void surface_kind(struct nb_pattern *pat, enum nb_pattern_kind kind, float frequency)
{
	memset(&pat->u, 0, sizeof pat->u);
	pat->kind = kind;
	pat->frequency = frequency;
	pat->wave = NB_WAVE_RAMP;
}

/* `[, lo [, hi]]` after a slope or altitude vector (POV-Ray's Parse_Comma and Allow_Float). */
static int low_high(struct nb_parser *p, double *lo, double *hi)
{
	int rc;
	if ((rc = nb_grammar_comma(p)) || (rc = nb_grammar_allow_float(p, 0.0, lo)) ||
	    (rc = nb_grammar_comma(p)))
		return rc;
	return nb_grammar_allow_float(p, 0.0, hi);
}

/* slope <v> | slope { [point_at] <v> [, lo, hi] [altitude <a> [, lo, hi]] } */
static int parse_slope(struct nb_parser *p, const struct nb_token *kw, struct nb_pattern *pat)
{
	nb_vec3 dir = {0, 0, 0}, alt = {0, 0, 0};
	double s_lo = 0, s_hi = 0, a_lo = 0, a_hi = 0;
	int point_at = 0, rc, empty_s, empty_a;
	struct nb_token t;

	if ((rc = nb_parser_peek(p, &t)))
		return rc;
	if (!nb_tok_is_punct(&t, '{')) {
		if ((rc = nb_expr_vector(p, &dir)))
			return rc;
	} else {
		if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_kw(&t, "point_at"))
			point_at = 1;
		else
			nb_parser_unget(p, &t);
		if ((rc = nb_expr_vector(p, &dir)) || (rc = low_high(p, &s_lo, &s_hi)) ||
		    (rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_kw(&t, "altitude")) {
			if (point_at)
				return nb_grammar_error(p, &t, NB_ERR_PARSE, "Keyword 'altitude' cannot "
							"be used with 'point_at' in slope pattern.");
			if ((rc = nb_expr_vector(p, &alt)) || (rc = low_high(p, &a_lo, &a_hi)))
				return rc;
		} else {
			nb_parser_unget(p, &t);
		}
		if ((rc = nb_grammar_end(p, kw)))
			return rc;
	}
	surface_kind(pat, NB_PAT_SLOPE, 1.0f);
	if (nb_pattern_slope_setup(pat, dir, s_lo, s_hi, alt, a_lo, a_hi, point_at, &empty_s, &empty_a))
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Zero length for both slope and gradient.");
	if (empty_s)
		nb_parser_warning(p, kw, "Zero slope range, ignoring.");
	if (empty_a)
		nb_parser_warning(p, kw, "Zero gradient range, ignoring.");
	return NB_OK;
}

/* object { OBJECT list }: the object here, its two-entry list read by the caller's
 * nb_grammar_parse_list, which also closes the block (grammar.h). */
static int parse_object_pattern(struct nb_parser *p, const struct nb_token *kw, struct nb_pattern *pat)
{
	struct nb_grammar_item it;
	struct nb_token t;
	int rc, hit;
	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)) ||
	    (rc = nb_grammar_parse_item(p, &t, &it, &hit, 1)))
		return rc;
	if (!hit || it.light)
		return nb_grammar_error(p, &t, NB_ERR_PARSE, "object or object identifier expected.");
	if (it.obj->obj.texture)
		return nb_grammar_error(p, &t, NB_ERR_PARSE,
					"Illegal texture or patch in clip, bound or object pattern.");
	surface_kind(pat, NB_PAT_OBJECT, 0.0f);
	pat->u.callback.fn = object_value;
	pat->u.callback.data = &it.obj->obj;
	pat->u.callback.rules = NB_CALLBACK_PLAIN;
	return NB_OK;
}

static int df3_pattern(struct nb_parser *p, const struct nb_token *kw, struct nb_pattern *pat,
		       const struct nb_grid *g, int interpolate)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	struct df3_source *d = nb_arena_alloc(p->arena, sizeof *d);
	if (!pool || !d)
		return nb_grammar_nomem(p);
	d->grid = g;
	if (!(d->density = nb_density_grid(pool, g, interpolate)))
		return nb_grammar_nomem(p);
	pat->u.callback.fn = df3_value;
	pat->u.callback.fn_n = NULL;
	pat->u.callback.data = d;
	pat->u.callback.rules = NB_CALLBACK_PLAIN;
	return NB_OK;
}

int nb_grammar_surface_pattern(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat,
			       int *hit)
{
	*hit = 1;
	if (nb_tok_is_kw(t, "slope"))
		return parse_slope(p, t, pat);
	if (nb_tok_is_kw(t, "aoi")) {
		surface_kind(pat, NB_PAT_AOI, 1.0f);
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "object"))
		return parse_object_pattern(p, t, pat);
	if (nb_tok_is_kw(t, "facets")) {
		surface_kind(pat, NB_PAT_FACETS, 1.0f);
		pat->u.facets.size = 0.1;
		pat->u.facets.metric = 2.0;
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "density_file")) {
		const struct nb_grid *g;
		int rc = nb_grammar_read_df3(p, &g);
		if (rc)
			return rc;
		surface_kind(pat, NB_PAT_CALLBACK, 1.0f);
		return df3_pattern(p, t, pat, g, 0);
	}
	*hit = 0;
	return NB_OK;
}

int nb_grammar_surface_modifier(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat,
				int *hit)
{
	const int facets = pat->kind == NB_PAT_FACETS;
	double v;
	nb_vec3 m;
	int rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "interpolate")) {
		if ((rc = nb_expr_float(p, &v)))
			return rc;
		if (pat->kind != NB_PAT_CALLBACK || pat->u.callback.fn != df3_value)
			return nb_grammar_error(p, t, NB_ERR_PARSE,
						"Cannot use interpolate with non-density_file.");
		/* A new source: copies of a declared pattern share the old one. */
		const struct df3_source *d = pat->u.callback.data;
		return df3_pattern(p, t, pat, d->grid, (int)v);
	}
	if (nb_tok_is_kw(t, "coords") && facets) {
		rc = nb_expr_float(p, &pat->u.facets.coords);
	} else if (nb_tok_is_kw(t, "size") && facets) {
		rc = nb_expr_float(p, &pat->u.facets.size);
	} else if (nb_tok_is_kw(t, "metric") && facets) {
		/* A vector whose x is the metric, as POV-Ray reads it. */
		if (!(rc = nb_expr_vector(p, &m)))
			pat->u.facets.metric = m.x;
	} else {
		*hit = 0;
	}
	return rc;
}
