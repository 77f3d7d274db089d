/* parse_blob.c: `blob { }` as POV-Ray 3.7's Parse_Blob reads it: `threshold`, sphere and
 * cylinder components with their optional `strength` keyword, the old `component s, r,
 * <c>`, each component's own transforms and texture, then the object modifiers (with
 * `sturm` and `hierarchy`, parse_object.c). What a component's transforms do is
 * scene/blob.c's; component textures move with the blob (nb_grammar_blob_transform) and are
 * copied with it (nb_grammar_blob_copy).
 */
#include <string.h>

#include "scene/blob.h"
#include "sdl/grammar.h"

/* Components as written, and their textures, growing in the arena. */
struct components {
	struct nb_blob_component *c;
	struct nb_texture **tex;
	int n, cap, textured;
};

static int grow(struct nb_parser *p, struct components *cs)
{
	if (cs->n < cs->cap)
		return NB_OK;
	int cap = cs->cap ? 2 * cs->cap : 8;
	struct nb_blob_component *c = nb_arena_alloc(p->arena, (size_t)cap * sizeof *c);
	struct nb_texture **tex = nb_arena_alloc(p->arena, (size_t)cap * sizeof *tex);
	if (!c || !tex)
		return nb_grammar_nomem(p);
	if (cs->n) {
		memcpy(c, cs->c, (size_t)cs->n * sizeof *c);
		memcpy(tex, cs->tex, (size_t)cs->n * sizeof *tex);
	}
	cs->c = c;
	cs->tex = tex;
	cs->cap = cap;
	return NB_OK;
}

/* POV-Ray's Parse_Blob_Element_Mods: pigment, normal and finish go into the component's
 * texture, made from the default texture when it has none (or has a patterned one). */
static int surface_mod(struct nb_parser *p, const struct nb_token *t, struct nb_texture **tex)
{
	int fresh = 0, rc;
	if (nb_tok_is_kw(t, "texture")) {
		struct nb_texture *top;
		if (!(rc = nb_grammar_parse_texture(p, t, &top)))
			nb_grammar_texture_link(tex, top);
		return rc;
	}
	if (!*tex || !nb_texture_is_plain(*tex)) {
		struct nb_texture *top = nb_grammar_texture_new(p);
		if (!top)
			return nb_grammar_nomem(p);
		nb_grammar_texture_link(tex, top);
		fresh = 1;
	}
	if (nb_tok_is_kw(t, "pigment"))
		return nb_grammar_parse_pigment(p, t, &(*tex)->pigment, fresh);
	if (nb_tok_is_kw(t, "normal"))
		return nb_grammar_parse_normal(p, t, &(*tex)->normal);
	return nb_grammar_parse_finish(p, t, &(*tex)->finish);
}

/* A component's modifiers up to its closing '}'. */
static int component_mods(struct nb_parser *p, const struct nb_token *kw,
			  struct nb_blob_component *c, struct nb_texture **tex)
{
	for (;;) {
		struct nb_token t;
		struct nb_transform tr;
		int hit, rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if ((rc = nb_grammar_transform_mod(p, &t, &tr, &hit)))
			return rc;
		if (hit) {
			const char *what = nb_tok_is_kw(&t, "translate") ? "translate"
					   : nb_tok_is_kw(&t, "rotate") ? "rotate"
					   : nb_tok_is_kw(&t, "scale")  ? "scale"
									: "matrix";
			if (nb_blob_component_move(c, what, &tr, p->arena) != 0)
				return nb_grammar_nomem(p);
			if (*tex && (rc = nb_grammar_texture_transform(p, *tex, &tr)))
				return rc;
			continue;
		}
		if (nb_tok_is_kw(&t, "texture") || nb_tok_is_kw(&t, "pigment") ||
		    nb_tok_is_kw(&t, "normal") || nb_tok_is_kw(&t, "finish")) {
			if ((rc = surface_mod(p, &t, tex)))
				return rc;
			continue;
		}
		return nb_grammar_end_error(p, kw, &t);
	}
}

/* `strength` may precede the strength. */
static int strength(struct nb_parser *p, double *s)
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (!nb_tok_is_kw(&t, "strength"))
		nb_parser_unget(p, &t);
	return nb_expr_float(p, s);
}

/* sphere { <c>, r, [strength] s modifiers } */
static int sphere_component(struct nb_parser *p, const struct nb_token *kw,
			    struct nb_blob_component *c, struct nb_texture **tex)
{
	double r;
	int rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_expr_vector(p, &c->center)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_float(p, &r)) || (rc = nb_grammar_comma(p)) ||
	    (rc = strength(p, &c->strength)))
		return rc;
	c->radius2 = r * r;
	return component_mods(p, kw, c, tex);
}

/* cylinder { <a>, <b>, r, [strength] s modifiers } */
static int cylinder_component(struct nb_parser *p, const struct nb_token *kw,
			      struct nb_blob_component *c, struct nb_texture **tex)
{
	nb_vec3 a, b;
	double r;
	int rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_expr_vector(p, &a)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_vector(p, &b)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_float(p, &r)) || (rc = nb_grammar_comma(p)) ||
	    (rc = strength(p, &c->strength)))
		return rc;
	c->radius2 = r * r;
	if (nb_v3_len(nb_v3_sub(b, a)) < NB_GRAMMAR_EPSILON)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Degenerate cylindrical component in blob.");
	if (nb_blob_component_cylinder(c, a, b, p->arena) != 0)
		return nb_grammar_nomem(p);
	return component_mods(p, kw, c, tex);
}

/* component s, r, <c> */
static int old_component(struct nb_parser *p, struct nb_blob_component *c)
{
	double r;
	int rc = nb_expr_float(p, &c->strength);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &r)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &c->center)))
		return rc;
	c->radius2 = r * r;
	return NB_OK;
}

/* The components and the threshold, up to the first other token (put back). */
static int components(struct nb_parser *p, struct components *cs, double *threshold)
{
	for (;;) {
		struct nb_token t;
		int rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_kw(&t, "threshold")) {
			if ((rc = nb_expr_float(p, threshold)))
				return rc;
			continue;
		}
		int sphere = nb_tok_is_kw(&t, "sphere"), cyl = nb_tok_is_kw(&t, "cylinder");
		if (!sphere && !cyl && !nb_tok_is_kw(&t, "component")) {
			nb_parser_unget(p, &t);
			return NB_OK;
		}
		if ((rc = grow(p, cs)))
			return rc;
		struct nb_blob_component *c = &cs->c[cs->n];
		struct nb_texture **tex = &cs->tex[cs->n];
		memset(c, 0, sizeof *c);
		*tex = NULL;
		rc = sphere ? sphere_component(p, &t, c, tex)
		     : cyl  ? cylinder_component(p, &t, c, tex)
			    : old_component(p, c);
		if (rc)
			return rc;
		cs->textured |= *tex != NULL;
		cs->n++;
	}
}

int nb_grammar_parse_blob(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_item *it)
{
	struct nb_grammar_object *o;
	struct components cs = {0};
	struct nb_token t;
	double threshold = 1.0;
	int hit, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_grammar_object_id(p, kw, it, &hit)) || hit)
		return rc;
	if (!(o = nb_grammar_object_new(p, NB_SHAPE_BLOB)))
		return nb_grammar_nomem(p);
	if ((rc = components(p, &cs, &threshold)))
		return rc;
	if (cs.n == 0) {
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		return nb_grammar_error(p, &t, NB_ERR_PARSE, "Need at least one component in a blob.");
	}
	if (!(o->obj.u.blob.data = nb_blob_new(p->arena, threshold, cs.c, cs.n)))
		return nb_grammar_nomem(p);
	o->obj.u.blob.textures = cs.textured ? cs.tex : NULL;
	o->obj.u.blob.hierarchy = 1;
	if ((rc = nb_grammar_object_mods(p, kw, o)))
		return rc;
	it->obj = o;
	it->light = NULL;
	return NB_OK;
}

int nb_grammar_blob_copy(struct nb_parser *p, struct nb_object *o)
{
	struct nb_texture *const *src = o->u.blob.textures;
	int n = o->u.blob.data->n_components, rc = NB_OK;
	if (!src)
		return NB_OK;
	struct nb_texture **tex = nb_arena_alloc(p->arena, (size_t)n * sizeof *tex);
	if (!tex)
		return nb_grammar_nomem(p);
	for (int i = 0; i < n; i++) {
		tex[i] = NULL;
		if (src[i] && !(tex[i] = nb_grammar_texture_copy(p, src[i], &rc)))
			return rc;
	}
	o->u.blob.textures = tex;
	return NB_OK;
}

int nb_grammar_blob_transform(struct nb_parser *p, struct nb_object *o, const struct nb_transform *t)
{
	if (!o->u.blob.textures)
		return NB_OK;
	for (int i = 0; i < o->u.blob.data->n_components; i++) {
		int rc;
		if (o->u.blob.textures[i] &&
		    (rc = nb_grammar_texture_transform(p, o->u.blob.textures[i], t)))
			return rc;
	}
	return NB_OK;
}
