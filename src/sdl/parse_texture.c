/* parse_texture.c: texture, pigment, finish and interior blocks (POV-Ray's Parse_Texture,
 * Parse_Pigment/Parse_Pattern, Parse_Finish, Parse_Interior), with their copies and
 * transforms. The token and error helpers all grammar files use are grammar_util.c's.
 *
 * Pigment transforms are warps of the pigment's own pattern, never pushed into its map
 * entries: POV-Ray evaluates an entry at the point its parent has already warped.
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "sdl/grammar.h"

/* Bounds checker-in-checker recursion on hostile input. */
#define MAX_PIGMENT_DEPTH 100

static const char *const texture_unsupported[] = {
	NULL
};

static const char *const finish_unsupported[] = {
	"caustics", "fresnel", "ior", "reflection_exponent", "refraction", "subsurface",
	NULL
};

static const char *const interior_unsupported[] = {
	"media", NULL
};

static const struct nb_texture *default_texture(struct nb_parser *p)
{
	return p->scene->default_texture;
}

struct nb_pigment *nb_grammar_pigment_new(struct nb_parser *p)
{
	const struct nb_texture *d = default_texture(p);
	struct nb_pigment *pig;
	/* Later pigments start from #default's pigment, as POV-Ray's Copy_Pigment of the
	 * default texture's. */
	if (d && d->pigment)
		return nb_grammar_pigment_copy(p, d->pigment, NULL);
	if ((pig = nb_arena_alloc(p->arena, sizeof *pig)))
		pig->kind = NB_PIGMENT_SOLID; /* black, filter and transmit 0 */
	return pig;
}

struct nb_finish *nb_grammar_finish_new(struct nb_parser *p)
{
	const struct nb_texture *d = default_texture(p);
	struct nb_finish *f;
	if (d && d->finish)
		return nb_arena_dup(p->arena, d->finish, sizeof *f);
	if ((f = nb_arena_alloc(p->arena, sizeof *f)))
		nb_finish_init(f);
	return f;
}

struct nb_interior *nb_grammar_interior_new(struct nb_parser *p)
{
	struct nb_interior *in = nb_arena_alloc(p->arena, sizeof *in);
	if (in) {
		nb_interior_init(in);
		/* POV-Ray's Interior starts with IOR 0, "use the atmosphere's" (1), filled in when
		 * the object is finished; `ior 0` written by the user behaves the same way. */
		in->ior = 0;
	}
	return in;
}

struct nb_texture *nb_grammar_texture_new(struct nb_parser *p)
{
	const struct nb_texture *d = default_texture(p);
	struct nb_texture *t = nb_arena_alloc(p->arena, sizeof *t);
	int rc = NB_OK;
	if (!t)
		return NULL;
	t->pigment = nb_grammar_pigment_new(p);
	t->finish = nb_grammar_finish_new(p);
	if (d && d->normal && !(t->normal = nb_grammar_normal_copy(p, d->normal, &rc)))
		return NULL;
	return t->pigment && t->finish ? t : NULL;
}

struct nb_pigment *nb_grammar_pigment_copy(struct nb_parser *p, const struct nb_pigment *src, int *rc)
{
	if (!src)
		return NULL;
	struct nb_pigment *pig = nb_arena_dup(p->arena, src, sizeof *src);
	if (!pig)
		goto nomem;
	/* Maps are shared (immutable); the warps are transformed in place later, so they
	 * are copied. */
	if (src->pattern.n_warps &&
	    !(pig->pattern.warps = nb_arena_dup(p->arena, src->pattern.warps,
						(size_t)src->pattern.n_warps * sizeof *src->pattern.warps)))
		goto nomem;
	return pig;
nomem:
	if (rc)
		*rc = nb_grammar_nomem(p);
	return NULL;
}

static struct nb_pattern *pattern_dup(struct nb_parser *p, const struct nb_pattern *src)
{
	struct nb_pattern *pat = nb_arena_alloc(p->arena, sizeof *pat);
	if (!pat || nb_grammar_pattern_copy(p, pat, src))
		return NULL;
	return pat;
}

struct nb_texture *nb_grammar_texture_copy(struct nb_parser *p, const struct nb_texture *src, int *rc)
{
	struct nb_texture *head = NULL, **tail = &head;
	for (; src; src = src->next) {
		struct nb_texture *t = nb_arena_dup(p->arena, src, sizeof *src);
		if (!t)
			goto nomem;
		t->next = NULL;
		if (src->pigment && !(t->pigment = nb_grammar_pigment_copy(p, src->pigment, rc)))
			return NULL;
		if (src->normal && !(t->normal = nb_grammar_normal_copy(p, src->normal, rc)))
			return NULL;
		if (src->finish && !(t->finish = nb_arena_dup(p->arena, src->finish, sizeof *src->finish)))
			goto nomem;
		if (src->pattern && !(t->pattern = pattern_dup(p, src->pattern)))
			goto nomem;
		*tail = t;
		tail = &t->next;
	}
	return head;
nomem:
	if (rc)
		*rc = nb_grammar_nomem(p);
	return NULL;
}

struct nb_interior *nb_grammar_interior_copy(struct nb_parser *p, const struct nb_interior *src, int *rc)
{
	if (!src)
		return NULL;
	struct nb_interior *in = nb_arena_dup(p->arena, src, sizeof *src);
	if (!in && rc)
		*rc = nb_grammar_nomem(p);
	if (in && in->n_media && nb_grammar_interior_copy_media(p, in)) {
		if (rc)
			*rc = NB_ERR_NOMEM;
		return NULL;
	}
	return in;
}

void nb_grammar_texture_link(struct nb_texture **old, struct nb_texture *top)
{
	struct nb_texture *last = top;
	while (last->next)
		last = last->next;
	last->next = *old;
	*old = top;
}

/* ---- transforms ---- */

/* A transform reaches the pattern's warps, not the map entries: those are evaluated at
 * the point the warps give. */
int nb_grammar_pigment_transform(struct nb_parser *p, struct nb_pigment *pig, const struct nb_transform *t)
{
	return nb_grammar_pattern_transform(p, &pig->pattern, t);
}

int nb_grammar_texture_transform(struct nb_parser *p, struct nb_texture *tex, const struct nb_transform *t)
{
	for (; tex; tex = tex->next) {
		int rc = tex->pigment ? nb_grammar_pigment_transform(p, tex->pigment, t) : NB_OK;
		if (!rc && tex->normal)
			rc = nb_grammar_normal_transform(p, tex->normal, t);
		if (!rc && tex->pattern)
			rc = nb_grammar_pattern_transform(p, tex->pattern, t);
		if (rc)
			return rc;
	}
	return NB_OK;
}

/* ---- small readers ---- */

static int read_rgb(struct nb_parser *p, struct nb_rgb *out)
{
	struct nb_color c;
	int rc = nb_expr_color(p, &c);
	if (rc == NB_OK)
		*out = nb_rgb_make(c.r, c.g, c.b);
	return rc;
}

static int ident_of(const struct nb_token *t, enum nb_value_kind kind)
{
	return t->kind == NB_TOK_IDENT && t->value && t->value->kind == kind;
}

/* ---- pigment ---- */

/* A pattern keyword, a colour, image_map or function: the first part of Parse_Pigment. */
static int pigment_pattern(struct nb_parser *p, const struct nb_token *t, struct nb_pigment *pig,
			   int *hit)
{
	int rc;
	*hit = 1;
	if (nb_grammar_is_color_start(t)) {
		nb_parser_unget(p, t);
		pig->kind = NB_PIGMENT_SOLID;
		pig->map = NULL;
		return nb_expr_color(p, &pig->color);
	}
	if (pig->kind == NB_PIGMENT_SOLID) {
		/* A plain pigment has no pattern fields yet, but keeps the transforms it was
		 * given (POV-Ray transforms a plain pigment's pattern too). */
		struct nb_warp *w = pig->pattern.warps;
		int n = pig->pattern.n_warps;
		nb_grammar_pattern_init(p, &pig->pattern, NB_PAT_NONE);
		pig->pattern.warps = w;
		pig->pattern.n_warps = n;
	}
	if (nb_tok_is_kw(t, "image_map")) {
		struct nb_image_map *im;
		if ((rc = nb_grammar_parse_image_map(p, t, &im, NULL, NULL)))
			return rc;
		pig->kind = NB_PIGMENT_IMAGE;
		pig->image = im;
		pig->pattern.kind = NB_PAT_NONE;
		pig->pattern.frequency = 0;
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "average")) {
		pig->kind = NB_PIGMENT_PATTERN;
		pig->pattern.kind = NB_PAT_AVERAGE;
		pig->map = NULL;
		return NB_OK;
	}
	if ((rc = nb_grammar_pattern_keyword(p, t, &pig->pattern, hit)) || !*hit)
		return rc;
	pig->kind = NB_PIGMENT_PATTERN;
	pig->map = NULL;
	if (nb_grammar_pattern_blocks(pig->pattern.kind))
		return nb_grammar_parse_list(p, pig->pattern.kind, NB_MAP_PIGMENT, &pig->map);
	return NB_OK;
}

/* A map given to a pigment: color_map or pigment_map (average takes either). */
static int pigment_map(struct nb_parser *p, const struct nb_token *t, struct nb_pigment *pig, int *hit)
{
	enum nb_map_kind kind;
	int rc;
	*hit = nb_grammar_map_kind_of(t, &kind);
	if (!*hit)
		return NB_OK;
	if (kind != NB_MAP_COLOR && kind != NB_MAP_PIGMENT)
		return nb_grammar_error(p, t, NB_ERR_PARSE, "%s not allowed in a pigment.", t->text);
	const struct nb_map *m;
	if ((rc = nb_grammar_parse_map_for(p, t, kind,
					   pig->kind == NB_PIGMENT_SOLID ? NB_PAT_NONE : pig->pattern.kind,
					   &m)))
		return rc;
	if (pig->kind == NB_PIGMENT_SOLID) {
		/* POV-Ray keeps a map given to a plain colour, which stays plain. */
		return NB_OK;
	}
	pig->map = m;
	return NB_OK;
}

static int pigment_mods(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment *pig, int term)
{
	for (;;) {
		struct nb_token t;
		struct nb_transform tr;
		int hit, rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_punct(&t, term))
			return NB_OK;
		if ((rc = nb_grammar_transform_mod(p, &t, &tr, &hit)))
			return rc;
		if (hit) {
			if ((rc = nb_grammar_pigment_transform(p, pig, &tr)))
				return rc;
			continue;
		}
		if (nb_tok_is_kw(&t, "quick_color") || nb_tok_is_kw(&t, "quick_colour")) {
			/* Used by the renderer at render quality +Q5 and below. */
			if ((rc = nb_expr_color(p, &pig->quick_color)))
				return rc;
			pig->has_quick_color = 1;
			continue;
		}
		if ((rc = pigment_map(p, &t, pig, &hit)))
			return rc;
		if (hit)
			continue;
		if (pig->kind != NB_PIGMENT_SOLID) {
			if ((rc = nb_grammar_pattern_modifier(p, &t, &pig->pattern, &hit)))
				return rc;
			if (hit)
				continue;
		}
		if (term == ']')
			return nb_parser_expected(p, &t, "]");
		return nb_grammar_end_error(p, kw, &t);
	}
}

static int pigment_inner(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment **pig,
			 int fresh, int term);

/* `uv_mapping` first in a pigment: the rest of the block is a pigment of its own, evaluated
 * at the hit's uv point (POV-Ray's UV_MAP_PATTERN and Parse_Item_Into_Blend_List). */
static int uv_pigment(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment *pig, int term)
{
	struct nb_pigment *sub = nb_grammar_pigment_new(p);
	if (!sub)
		return nb_grammar_nomem(p);
	int rc = pigment_inner(p, kw, &sub, 1, term);
	if (rc)
		return rc;
	pig->kind = NB_PIGMENT_UV;
	pig->uv = sub;
	pig->map = NULL;
	return NB_OK;
}

static int pigment_inner(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment **pig,
			 int fresh, int term)
{
	struct nb_token t;
	int rc, hit, had_pattern = 0;

	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (ident_of(&t, NB_VAL_PIGMENT)) {
		if (!(*pig = nb_grammar_pigment_copy(p, t.value->ptr, &rc)))
			return rc ? rc : nb_grammar_nomem(p);
		had_pattern = 1;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
	}
	if (nb_tok_is_kw(&t, "uv_mapping"))
		return uv_pigment(p, kw, *pig, term);
	if ((rc = pigment_pattern(p, &t, *pig, &hit)))
		return rc;
	if (hit)
		had_pattern = 1;
	else
		nb_parser_unget(p, &t);
	if (fresh && !had_pattern && term == '}')
		nb_parser_warning(p, kw, "Pigment type unspecified or not 1st item.");
	return pigment_mods(p, kw, *pig, term);
}

static int parse_pigment(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment **pig,
			 int fresh, int term)
{
	struct nb_grammar_state *g = nb_grammar_state_of(p);
	int rc;
	if (!g)
		return nb_grammar_nomem(p);
	if (g->surface_depth > MAX_PIGMENT_DEPTH)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Pigments nested too deeply.");
	g->surface_depth++;
	rc = pigment_inner(p, kw, pig, fresh, term);
	g->surface_depth--;
	return rc;
}

int nb_grammar_pigment_body(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment **pig,
			    int term)
{
	return parse_pigment(p, kw, pig, 0, term);
}

int nb_grammar_parse_pigment(struct nb_parser *p, const struct nb_token *kw, struct nb_pigment **pig,
			     int fresh)
{
	int rc = nb_grammar_begin(p, kw);
	return rc ? rc : parse_pigment(p, kw, pig, fresh, '}');
}

/* ---- finish ---- */

/* `reflection`: the old single colour, or { min [, max] fresnel falloff metallic }. */
static int parse_reflection(struct nb_parser *p, const struct nb_token *kw, struct nb_finish *f)
{
	struct nb_token t;
	int yes, rc = nb_grammar_peek_expr(p, &yes);
	if (rc)
		return rc;
	if (yes) {
		if ((rc = read_rgb(p, &f->reflection_max)))
			return rc;
		f->reflection_min = f->reflection_max;
		f->reflection_falloff = 1;
		f->reflection_fresnel = 0;
		return NB_OK;
	}
	if ((rc = nb_parser_peek(p, &t)))
		return rc;
	if (!nb_tok_is_punct(&t, '{'))
		return NB_OK; /* POV-Ray leaves the finish unchanged */
	if ((rc = nb_grammar_begin(p, kw)) || (rc = read_rgb(p, &f->reflection_min)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_grammar_peek_expr(p, &yes)))
		return rc;
	int second = yes;
	if (second) {
		if ((rc = read_rgb(p, &f->reflection_max)))
			return rc;
	} else {
		f->reflection_max = f->reflection_min;
	}
	for (;;) {
		double v;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if (nb_tok_is_kw(&t, "fresnel")) {
			if ((rc = nb_grammar_allow_float(p, 1, &v)))
				return rc;
			/* (int)v != 0 without the undefined cast: NaN and huge values are on. */
			f->reflection_fresnel = !(fabs(v) < 1.0);
			/* Without an explicit second colour, fresnel reflection starts from 0. */
			if (!second && f->reflection_fresnel)
				f->reflection_min = nb_rgb_make(0, 0, 0);
		} else if (nb_tok_is_kw(&t, "falloff")) {
			if ((rc = nb_expr_float(p, &f->reflection_falloff)))
				return rc;
		} else if (nb_tok_is_kw(&t, "metallic")) {
			if ((rc = nb_grammar_allow_float(p, 1, &f->reflection_metallic)))
				return rc;
		} else if (nb_tok_is_kw(&t, "exponent")) {
			return nb_grammar_unsupported(p, &t);
		} else {
			return nb_grammar_end_error(p, kw, &t);
		}
	}
}

/* `diffuse` may carry `albedo` and a second (backside) value. */
static int parse_diffuse(struct nb_parser *p, struct nb_finish *f)
{
	struct nb_token t;
	int yes, rc = nb_parser_peek(p, &t);
	if (rc)
		return rc;
	if (nb_tok_is_kw(&t, "albedo"))
		return nb_grammar_unsupported(p, &t);
	if ((rc = nb_expr_float(p, &f->diffuse)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_grammar_peek_float(p, &yes)))
		return rc;
	if (yes) {
		double back;
		if ((rc = nb_parser_peek(p, &t)) || (rc = nb_expr_float(p, &back)))
			return rc;
		if (back != 0)
			return nb_grammar_error(p, &t, NB_ERR_UNSUPPORTED,
						"diffuse backside illumination is not supported yet");
	}
	return NB_OK;
}

/* `phong` and `specular` accept `albedo`, which rescales them: not implemented. */
static int parse_albedo_float(struct nb_parser *p, double *out)
{
	struct nb_token t;
	int rc = nb_parser_peek(p, &t);
	if (rc)
		return rc;
	if (nb_tok_is_kw(&t, "albedo"))
		return nb_grammar_unsupported(p, &t);
	return nb_expr_float(p, out);
}

static int parse_finish_item(struct nb_parser *p, const struct nb_token *t, struct nb_finish *f, int *hit)
{
	int yes, rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "ambient")) {
		rc = read_rgb(p, &f->ambient);
	} else if (nb_tok_is_kw(t, "emission")) {
		rc = read_rgb(p, &f->emission);
	} else if (nb_tok_is_kw(t, "diffuse")) {
		rc = parse_diffuse(p, f);
	} else if (nb_tok_is_kw(t, "brilliance")) {
		rc = nb_expr_float(p, &f->brilliance);
	} else if (nb_tok_is_kw(t, "phong")) {
		rc = parse_albedo_float(p, &f->phong);
	} else if (nb_tok_is_kw(t, "phong_size")) {
		rc = nb_expr_float(p, &f->phong_size);
	} else if (nb_tok_is_kw(t, "specular")) {
		rc = parse_albedo_float(p, &f->specular);
	} else if (nb_tok_is_kw(t, "roughness")) {
		/* Stored as written; POV-Ray keeps 1/roughness internally. */
		if (!(rc = nb_expr_float(p, &f->roughness)) && f->roughness == 0)
			nb_parser_warning(p, t, "Zero roughness used.");
	} else if (nb_tok_is_kw(t, "metallic")) {
		f->metallic = 1;
		if (!(rc = nb_grammar_peek_float(p, &yes)) && yes)
			rc = nb_expr_float(p, &f->metallic);
	} else if (nb_tok_is_kw(t, "reflection")) {
		rc = parse_reflection(p, t, f);
	} else if (nb_tok_is_kw(t, "conserve_energy")) {
		f->conserve_energy = 1;
	} else if (nb_tok_is_kw(t, "irid")) {
		rc = nb_grammar_parse_irid(p, t, f);
	} else if (nb_tok_is_kw(t, "crand")) {
		/* Stored for the renderer (the include files' stones and textures use it). */
		rc = nb_expr_float(p, &f->crand);
	} else {
		*hit = 0;
	}
	return rc;
}

int nb_grammar_parse_finish(struct nb_parser *p, const struct nb_token *kw, struct nb_finish **f)
{
	struct nb_token t;
	int rc;

	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (ident_of(&t, NB_VAL_FINISH)) {
		if (!(*f = nb_arena_dup(p->arena, t.value->ptr, sizeof **f)))
			return nb_grammar_nomem(p);
	} else {
		nb_parser_unget(p, &t);
	}
	for (;;) {
		int hit;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if ((rc = parse_finish_item(p, &t, *f, &hit)))
			return rc;
		if (hit)
			continue;
		if (nb_grammar_kw_in(&t, finish_unsupported))
			return nb_grammar_unsupported(p, &t);
		return nb_grammar_end_error(p, kw, &t);
	}
}

/* ---- texture ---- */

static int texture_body(struct nb_parser *p, const struct nb_token *kw, struct nb_texture **out,
			int term);

/* POV-Ray's [pnf_ids]: pigment, normal and finish identifiers replacing the texture's parts. */
static int parse_texture_ids(struct nb_parser *p, struct nb_texture *tex, int *modified)
{
	for (;;) {
		struct nb_token t;
		int rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (ident_of(&t, NB_VAL_PIGMENT)) {
			if (!(tex->pigment = nb_grammar_pigment_copy(p, t.value->ptr, &rc)))
				return rc ? rc : nb_grammar_nomem(p);
		} else if (ident_of(&t, NB_VAL_NORMAL)) {
			if (!(tex->normal = nb_grammar_normal_copy(p, t.value->ptr, &rc)))
				return rc ? rc : nb_grammar_nomem(p);
		} else if (ident_of(&t, NB_VAL_FINISH)) {
			if (!(tex->finish = nb_arena_dup(p->arena, t.value->ptr, sizeof *tex->finish)))
				return nb_grammar_nomem(p);
		} else {
			nb_parser_unget(p, &t);
			return NB_OK;
		}
		*modified = 1;
	}
}

/* pigment, normal, finish and transforms modifying the (top layer of the) texture. */
static int parse_texture_body(struct nb_parser *p, struct nb_texture *tex, int *modified)
{
	for (;;) {
		struct nb_token t;
		struct nb_transform tr;
		int hit, rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_kw(&t, "pigment")) {
			rc = nb_grammar_parse_pigment(p, &t, &tex->pigment, 0);
		} else if (nb_tok_is_kw(&t, "finish")) {
			rc = nb_grammar_parse_finish(p, &t, &tex->finish);
		} else if (nb_tok_is_kw(&t, "normal")) {
			rc = nb_grammar_parse_normal(p, &t, &tex->normal);
		} else {
			if ((rc = nb_grammar_transform_mod(p, &t, &tr, &hit)))
				return rc;
			if (!hit) {
				nb_parser_unget(p, &t);
				return NB_OK;
			}
			rc = nb_grammar_texture_transform(p, tex, &tr);
		}
		if (rc)
			return rc;
		*modified = 1;
	}
}

/* The pattern of a patterned texture: keyword with its list, or average. *hit = 0 when
 * the next token is neither. */
static int texture_pattern(struct nb_parser *p, struct nb_texture *tex, int *hit)
{
	struct nb_token t;
	struct nb_pattern *pat = nb_arena_alloc(p->arena, sizeof *pat);
	int rc;
	if (!pat)
		return nb_grammar_nomem(p);
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	nb_grammar_pattern_init(p, pat, NB_PAT_NONE);
	if (nb_tok_is_kw(&t, "average")) {
		pat->kind = NB_PAT_AVERAGE;
		*hit = 1;
	} else if ((rc = nb_grammar_pattern_keyword(p, &t, pat, hit))) {
		return rc;
	}
	if (!*hit) {
		nb_parser_unget(p, &t);
		return NB_OK;
	}
	tex->pattern = pat;
	tex->pigment = NULL;
	tex->normal = NULL;
	tex->finish = NULL;
	tex->map = NULL;
	if (nb_grammar_pattern_blocks(pat->kind))
		return nb_grammar_parse_list(p, pat->kind, NB_MAP_TEXTURE, &tex->map);
	return NB_OK;
}

/* Modifiers of a patterned texture: texture_map, transforms (all layers), pattern ones. */
static int texture_pattern_mods(struct nb_parser *p, const struct nb_token *kw, struct nb_texture *tex,
				int term)
{
	for (;;) {
		struct nb_token t;
		struct nb_transform tr;
		enum nb_map_kind kind;
		int hit, rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_punct(&t, term))
			return NB_OK;
		if ((rc = nb_grammar_transform_mod(p, &t, &tr, &hit)))
			return rc;
		if (hit) {
			if ((rc = nb_grammar_texture_transform(p, tex, &tr)))
				return rc;
			continue;
		}
		if (nb_grammar_map_kind_of(&t, &kind)) {
			const struct nb_map *m;
			if (kind != NB_MAP_TEXTURE)
				return nb_grammar_error(p, &t, NB_ERR_PARSE, "%s not allowed in a texture.",
							t.text);
			if ((rc = nb_grammar_parse_map_for(p, &t, kind, tex->pattern->kind, &m)))
				return rc;
			tex->map = m;
			continue;
		}
		if ((rc = nb_grammar_pattern_modifier(p, &t, tex->pattern, &hit)))
			return rc;
		if (!hit)
			return term == ']' ? nb_parser_expected(p, &t, "]") : nb_grammar_end_error(p, kw, &t);
	}
}

static int texture_body(struct nb_parser *p, const struct nb_token *kw, struct nb_texture **out,
			int term)
{
	struct nb_token t;
	struct nb_texture *tex;
	int rc, hit, modified = 0;

	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (ident_of(&t, NB_VAL_TEXTURE)) {
		if (!(tex = nb_grammar_texture_copy(p, t.value->ptr, &rc)))
			return rc ? rc : nb_grammar_nomem(p);
		modified = 1;
	} else if (nb_tok_is_kw(&t, "tiles") || nb_tok_is_kw(&t, "material_map")) {
		if (!(tex = nb_grammar_texture_new(p)))
			return nb_grammar_nomem(p);
		*out = tex;
		rc = t.text[0] == 't' ? nb_grammar_parse_tiles(p, &t, tex)
				      : nb_grammar_parse_material_map(p, &t, tex);
		if (rc)
			return rc;
		return texture_pattern_mods(p, kw, tex, term);
	} else if (nb_tok_is_kw(&t, "uv_mapping")) {
		/* The rest of the block is the texture used at the hit's uv point (POV-Ray's
		 * UV_MAP_PATTERN texture). */
		struct nb_texture *inner = NULL;
		struct nb_pattern *pat = nb_arena_alloc(p->arena, sizeof *pat);
		if (!pat || !(tex = nb_grammar_texture_new(p)))
			return nb_grammar_nomem(p);
		/* Its own pattern record only collects the transforms applied to it later
		 * (the object's): normals are perturbed through them, as POV-Ray's texture
		 * warps are. */
		nb_grammar_pattern_init(p, pat, NB_PAT_NONE);
		tex->pattern = pat;
		tex->pigment = NULL;
		tex->normal = NULL;
		tex->finish = NULL;
		tex->map = NULL;
		*out = tex;
		rc = texture_body(p, kw, &inner, term);
		tex->uv = inner;
		return rc;
	} else {
		if (nb_grammar_kw_in(&t, texture_unsupported))
			return nb_grammar_unsupported(p, &t);
		nb_parser_unget(p, &t);
		if (!(tex = nb_grammar_texture_new(p)))
			return nb_grammar_nomem(p);
	}
	*out = tex;
	if (!tex->pattern &&
	    ((rc = parse_texture_ids(p, tex, &modified)) || (rc = parse_texture_body(p, tex, &modified))))
		return rc;
	/* Without pigment, normal, finish or identifier it may be a patterned texture. */
	if (!modified && (rc = texture_pattern(p, tex, &hit)))
		return rc;
	if (tex->pattern)
		return texture_pattern_mods(p, kw, tex, term);
	if ((rc = nb_parser_next(p, &t)) || nb_tok_is_punct(&t, term))
		return rc;
	if (nb_grammar_kw_in(&t, texture_unsupported))
		return nb_grammar_unsupported(p, &t);
	return term == ']' ? nb_parser_expected(p, &t, "]") : nb_grammar_end_error(p, kw, &t);
}

int nb_grammar_texture_body(struct nb_parser *p, const struct nb_token *kw, struct nb_texture **tex,
			    int term)
{
	return texture_body(p, kw, tex, term);
}

int nb_grammar_parse_texture(struct nb_parser *p, const struct nb_token *kw, struct nb_texture **out)
{
	int rc = nb_grammar_begin(p, kw);
	return rc ? rc : texture_body(p, kw, out, '}');
}

/* ---- interior ---- */

/* glass.inc declares dispersive interiors: they are read, and rendered without the effect (a
 * warning says so) rather than stopping the include file. */
static int interior_unrendered(struct nb_parser *p, const struct nb_token *t)
{
	double v;
	int rc = nb_expr_float(p, &v);
	int inert = nb_tok_is_kw(t, "dispersion_samples") || (nb_tok_is_kw(t, "dispersion") ? v == 1 : v == 0);
	if (rc == NB_OK && !inert)
		nb_parser_warning(p, t, "%s is not supported yet; the interior is rendered without it.",
				  t->text);
	return rc;
}

int nb_grammar_parse_interior(struct nb_parser *p, const struct nb_token *kw, struct nb_interior **in)
{
	struct nb_token t;
	int rc;

	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (ident_of(&t, NB_VAL_INTERIOR)) {
		if (!(*in = nb_grammar_interior_copy(p, t.value->ptr, &rc)))
			return rc ? rc : nb_grammar_nomem(p);
	} else {
		nb_parser_unget(p, &t);
	}
	if (!*in && !(*in = nb_grammar_interior_new(p)))
		return nb_grammar_nomem(p);
	for (;;) {
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if (nb_tok_is_kw(&t, "ior"))
			rc = nb_expr_float(p, &(*in)->ior);
		else if (nb_tok_is_kw(&t, "fade_distance"))
			rc = nb_expr_float(p, &(*in)->fade_distance);
		else if (nb_tok_is_kw(&t, "fade_power"))
			rc = nb_expr_float(p, &(*in)->fade_power);
		else if (nb_tok_is_kw(&t, "fade_color") || nb_tok_is_kw(&t, "fade_colour"))
			rc = read_rgb(p, &(*in)->fade_color);
		else if (nb_tok_is_kw(&t, "caustics")) {
			rc = nb_expr_float(p, &(*in)->caustics);
			(*in)->caustics *= 45.0;
		} else if (nb_tok_is_kw(&t, "dispersion") || nb_tok_is_kw(&t, "dispersion_samples"))
			rc = interior_unrendered(p, &t);
		else if (nb_tok_is_kw(&t, "media"))
			rc = nb_grammar_interior_media(p, &t, *in);
		else if (nb_grammar_kw_in(&t, interior_unsupported))
			return nb_grammar_unsupported(p, &t);
		else
			return nb_grammar_end_error(p, kw, &t);
		if (rc)
			return rc;
	}
}
