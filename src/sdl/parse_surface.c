/* parse_surface.c: normals (POV-Ray's Parse_Tnormal), `#default { }` (Parse_Default),
 * sky_sphere (Parse_Skysphere) and the surface values of #declare (maps and normals).
 *
 * Normals share the pattern record and maps of parse_pattern.c. The default texture is
 * replaced, never changed in place, so a texture already copied from it keeps what it had.
 */
#include <string.h>

#include "scene/blob.h"
#include "sdl/grammar.h"
#include "texture/pattern_source.h"

/* Bounds normal-in-normal_map recursion on hostile input. */
#define MAX_NORMAL_DEPTH 100

/* ---- normals ---- */

static struct nb_normal *normal_fresh(struct nb_parser *p)
{
	struct nb_normal *n = nb_arena_alloc(p->arena, sizeof *n);
	if (!n)
		return NULL;
	nb_grammar_pattern_init(p, &n->pattern, NB_PAT_NONE);
	n->amount = 0.5;
	n->accuracy = 0.02f;
	return n;
}

struct nb_normal *nb_grammar_normal_new(struct nb_parser *p)
{
	const struct nb_texture *d = p->scene->default_texture;
	if (d && d->normal)
		return nb_grammar_normal_copy(p, d->normal, NULL);
	return normal_fresh(p);
}

struct nb_normal *nb_grammar_normal_copy(struct nb_parser *p, const struct nb_normal *src, int *rc)
{
	struct nb_normal *n;
	if (!src)
		return NULL;
	/* Maps and images are shared (immutable); the warps are copied. */
	if (!(n = nb_arena_dup(p->arena, src, sizeof *src)) ||
	    nb_grammar_pattern_copy(p, &n->pattern, &src->pattern)) {
		if (rc)
			*rc = nb_grammar_nomem(p);
		return NULL;
	}
	return n;
}

int nb_grammar_normal_transform(struct nb_parser *p, struct nb_normal *n, const struct nb_transform *t)
{
	return nb_grammar_pattern_transform(p, &n->pattern, t);
}

/* The pattern part of Parse_Tnormal: a pattern keyword (its list for block patterns) and
 * the optional amount, bump_map, function or average. */
static int normal_pattern(struct nb_parser *p, const struct nb_token *t, struct nb_normal *n, int *hit)
{
	int rc;
	double size;
	*hit = 1;
	if (nb_tok_is_kw(t, "bump_map")) {
		struct nb_image_map *im;
		size = n->amount;
		if ((rc = nb_grammar_parse_image_map(p, t, &im, &n->bump_use_index, &size)))
			return rc;
		n->is_bump_map = 1;
		n->image = im;
		n->amount = size;
		n->pattern.kind = NB_PAT_NONE;
		n->pattern.frequency = 0;
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "average")) {
		n->pattern.kind = NB_PAT_AVERAGE;
		n->map = NULL;
		return NB_OK;
	}
	/* function { } is a pattern keyword too */
	if ((rc = nb_grammar_pattern_keyword(p, t, &n->pattern, hit)) || !*hit)
		return rc;
	n->is_bump_map = 0;
	n->map = NULL;
	if (nb_grammar_pattern_blocks(n->pattern.kind) &&
	    (rc = nb_grammar_parse_list(p, n->pattern.kind, NB_MAP_NORMAL, &n->map)))
		return rc;
	/* `bumps 0.5`, `gradient x, 0.5`: the amount may follow the pattern. */
	if ((rc = nb_grammar_comma(p)))
		return rc;
	return nb_grammar_allow_float(p, n->amount, &n->amount);
}

static int normal_map(struct nb_parser *p, const struct nb_token *t, struct nb_normal *n, int *hit)
{
	enum nb_map_kind kind;
	const struct nb_map *m;
	int rc;
	if (!(*hit = nb_grammar_map_kind_of(t, &kind)))
		return NB_OK;
	if (kind != NB_MAP_NORMAL && kind != NB_MAP_SLOPE)
		return nb_grammar_error(p, t, NB_ERR_PARSE, "%s not allowed in a normal.", t->text);
	if ((rc = nb_grammar_parse_map_for(p, t, kind, n->pattern.kind, &m)))
		return rc;
	n->map = m;
	return NB_OK;
}

static int normal_mods(struct nb_parser *p, const struct nb_token *kw, struct nb_normal *n, int term)
{
	for (;;) {
		struct nb_token t;
		double v;
		int hit, rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_punct(&t, term))
			return NB_OK;
		if (nb_tok_is_kw(&t, "bump_size")) {
			rc = nb_expr_float(p, &n->amount);
		} else if (nb_tok_is_kw(&t, "accuracy")) {
			if (!(rc = nb_expr_float(p, &v)))
				n->accuracy = (float)v;
		} else if (nb_tok_is_kw(&t, "no_bump_scale")) {
			n->no_bump_scale = 1;
		} else {
			if ((rc = normal_map(p, &t, n, &hit)))
				return rc;
			if (hit)
				continue;
			if ((rc = nb_grammar_pattern_modifier(p, &t, &n->pattern, &hit)))
				return rc;
			if (hit)
				continue;
			if (term == ']')
				return nb_parser_expected(p, &t, "]");
			return nb_grammar_end_error(p, kw, &t);
		}
		if (rc)
			return rc;
	}
}

static int normal_body(struct nb_parser *p, const struct nb_token *kw, struct nb_normal **n, int term)
{
	struct nb_grammar_state *g = nb_grammar_state_of(p);
	struct nb_token t;
	int rc, hit;

	if (!g)
		return nb_grammar_nomem(p);
	if (g->surface_depth > MAX_NORMAL_DEPTH)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Normals nested too deeply.");
	if (!*n && !(*n = nb_grammar_normal_new(p)))
		return nb_grammar_nomem(p);
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (t.kind == NB_TOK_IDENT && t.value && t.value->kind == NB_VAL_NORMAL) {
		if (!(*n = nb_grammar_normal_copy(p, t.value->ptr, &rc)))
			return rc ? rc : nb_grammar_nomem(p);
		if ((rc = nb_parser_next(p, &t)))
			return rc;
	}
	g->surface_depth++;
	if (nb_tok_is_kw(&t, "uv_mapping")) {
		/* The rest of the block is the normal used at the hit's uv point. */
		struct nb_normal *inner = NULL;
		rc = normal_body(p, kw, &inner, term);
		(*n)->uv = inner;
		g->surface_depth--;
		return rc;
	}
	if (!(rc = normal_pattern(p, &t, *n, &hit))) {
		if (!hit)
			nb_parser_unget(p, &t);
		rc = normal_mods(p, kw, *n, term);
	}
	g->surface_depth--;
	return rc;
}

int nb_grammar_normal_body(struct nb_parser *p, const struct nb_token *kw, struct nb_normal **n, int term)
{
	return normal_body(p, kw, n, term);
}

int nb_grammar_parse_normal(struct nb_parser *p, const struct nb_token *kw, struct nb_normal **n)
{
	int rc = nb_grammar_begin(p, kw);
	return rc ? rc : normal_body(p, kw, n, '}');
}

/* ---- #default ---- */

static int default_item(struct nb_parser *p, const struct nb_token *kw, const struct nb_token *t,
			struct nb_texture *d)
{
	int rc;
	if (nb_tok_is_kw(t, "texture")) {
		struct nb_texture *tex;
		if ((rc = nb_grammar_parse_texture(p, t, &tex)))
			return rc;
		if (tex->pattern || tex->next)
			return nb_grammar_error(p, t, NB_ERR_PARSE,
						"Default texture cannot be material map or layered.");
		*d = *tex;
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "pigment")) {
		struct nb_pigment *pig = nb_grammar_pigment_copy(p, d->pigment, &rc);
		if (!pig)
			return rc ? rc : nb_grammar_nomem(p);
		if ((rc = nb_grammar_parse_pigment(p, t, &pig, 0)))
			return rc;
		d->pigment = pig;
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "normal")) {
		struct nb_normal *n = d->normal ? nb_grammar_normal_copy(p, d->normal, &rc) : NULL;
		if (d->normal && !n)
			return rc ? rc : nb_grammar_nomem(p);
		if ((rc = nb_grammar_parse_normal(p, t, &n)))
			return rc;
		d->normal = n;
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "finish")) {
		struct nb_finish *f = nb_arena_dup(p->arena, d->finish, sizeof *f);
		if (!f)
			return nb_grammar_nomem(p);
		if ((rc = nb_grammar_parse_finish(p, t, &f)))
			return rc;
		d->finish = f;
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "camera")) {
		/* The camera statements after this one start from this camera (and so do
		 * declared cameras); a scene without a camera statement keeps the built-in one. */
		struct nb_grammar_state *g = nb_grammar_state_of(p);
		struct nb_camera_decl *c = g ? nb_arena_alloc(p->arena, sizeof *c) : NULL;
		if (!c)
			return nb_grammar_nomem(p);
		nb_grammar_camera_start(p, c);
		if ((rc = nb_grammar_parse_camera(p, t, c)))
			return rc;
		g->default_camera = c;
		return NB_OK;
	}
	/* POV-Ray 3.7's #default knows nothing else (not media, interior or light_source): it
	 * then looks for the block's closing brace. */
	return nb_grammar_end_error(p, kw, t);
}

/* An object without a texture, and its CSG children without one, get `d` (the clip and
 * bound objects' own textures are never seen). */
static void pin_default(struct nb_object *o, const struct nb_texture *d, int depth)
{
	if (!o || depth > 4 * MAX_NORMAL_DEPTH)
		return;
	if (!o->texture)
		o->texture = (struct nb_texture *)d;
	if (o->kind == NB_SHAPE_UNION || o->kind == NB_SHAPE_MERGE || o->kind == NB_SHAPE_INTERSECTION)
		for (int i = 0; i < o->u.csg.n; i++)
			pin_default(o->u.csg.children[i], d, depth + 1);
}

/* POV-Ray gives an object without a texture the default texture as it is when the object
 * joins the scene (measured: `#default` after a sphere does not change it). Objects keep a
 * NULL texture, which the renderer reads as the scene's (final) default, until the default
 * is about to change; then the objects added since the last change take the current one. */
static void pin_defaults(struct nb_parser *p)
{
	struct nb_grammar_state *g = nb_grammar_state_of(p);
	struct nb_scene *s = p->scene;
	if (!g)
		return;
	for (; g->default_pinned < s->n_objects; g->default_pinned++)
		pin_default(s->objects[g->default_pinned], s->default_texture, 0);
}

int nb_grammar_default(struct nb_parser *p, const struct nb_token *kw)
{
	struct nb_token t;
	int rc;
	if ((rc = nb_grammar_begin(p, kw)))
		return rc;
	if (!nb_grammar_state_of(p))
		return nb_grammar_nomem(p);
	pin_defaults(p);
	for (;;) {
		struct nb_texture *d;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		/* A new record each time: objects keep the default they pointed to. */
		if (!(d = nb_arena_dup(p->arena, p->scene->default_texture, sizeof *d)))
			return nb_grammar_nomem(p);
		if ((rc = default_item(p, kw, &t, d)))
			return rc;
		p->scene->default_texture = d;
	}
}

/* ---- sky_sphere ---- */

static int sky_emission(struct nb_parser *p, const struct nb_token *kw)
{
	struct nb_color c;
	int rc = nb_expr_color(p, &c);
	if (rc)
		return rc;
	/* POV-Ray 3.7.0 reads the emission; anything but 1 would change the sky. */
	if (c.r != 1 || c.g != 1 || c.b != 1)
		return nb_grammar_error(p, kw, NB_ERR_UNSUPPORTED,
					"sky_sphere emission is not supported yet");
	return NB_OK;
}

static int sky_push(struct nb_parser *p, struct nb_grammar_sky *sky, struct nb_pigment *pig)
{
	struct nb_pigment **a = nb_arena_alloc(p->arena, (size_t)(sky->n + 1) * sizeof *a);
	if (!a)
		return nb_grammar_nomem(p);
	if (sky->n)
		memcpy(a, sky->pigments, (size_t)sky->n * sizeof *a);
	a[sky->n++] = pig;
	sky->pigments = a;
	return NB_OK;
}

static int sky_item(struct nb_parser *p, const struct nb_token *kw, const struct nb_token *t,
		    struct nb_grammar_sky *sky)
{
	struct nb_transform tr;
	int hit, rc;
	if (nb_tok_is_kw(t, "pigment")) {
		/* Sky pigments start from POV-Ray's Create_Pigment, not #default's. */
		struct nb_pigment *pig = nb_arena_alloc(p->arena, sizeof *pig);
		if (!pig)
			return nb_grammar_nomem(p);
		if ((rc = nb_grammar_parse_pigment(p, t, &pig, 1)))
			return rc;
		return sky_push(p, sky, pig);
	}
	if (nb_tok_is_kw(t, "emission"))
		return sky_emission(p, t);
	if ((rc = nb_grammar_transform_mod(p, t, &tr, &hit)))
		return rc;
	if (!hit)
		return nb_grammar_end_error(p, kw, t);
	/* One transform for the whole sphere, as POV-Ray keeps it: a pigment written after a
	 * scale is scaled too (measured). */
	nb_transform_compose(&sky->tr, &sky->tr, &tr);
	sky->has_tr = 1;
	return NB_OK;
}

/* The block after `sky_sphere` into a fresh record: `{ [ID] items }`. A sky_sphere
 * identifier may only come first; its pigments are shared, since using a record copies
 * them (sky_apply). */
static int sky_parse(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_sky *sky)
{
	struct nb_token t;
	int rc;
	memset(sky, 0, sizeof *sky);
	nb_transform_identity(&sky->tr);
	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_parser_next(p, &t)))
		return rc;
	if (t.kind == NB_TOK_IDENT && t.value && t.value->kind == NB_VAL_SKY_SPHERE) {
		*sky = *(const struct nb_grammar_sky *)t.value->ptr;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
	}
	while (!nb_tok_is_punct(&t, '}')) {
		if ((rc = sky_item(p, kw, &t, sky)) || (rc = nb_parser_next(p, &t)))
			return rc;
	}
	return NB_OK;
}

/* The scene's sky from a record: copies of its pigments with the sphere's transform. */
static int sky_apply(struct nb_parser *p, const struct nb_grammar_sky *sky)
{
	struct nb_pigment **a = NULL;
	int rc = NB_OK;
	if (sky->n && !(a = nb_arena_alloc(p->arena, (size_t)sky->n * sizeof *a)))
		return nb_grammar_nomem(p);
	for (int i = 0; i < sky->n; i++) {
		if (!(a[i] = nb_grammar_pigment_copy(p, sky->pigments[i], &rc)))
			return rc ? rc : nb_grammar_nomem(p);
		if (sky->has_tr && (rc = nb_grammar_pigment_transform(p, a[i], &sky->tr)))
			return rc;
	}
	p->scene->sky = a;
	p->scene->n_sky = sky->n;
	return NB_OK;
}

int nb_grammar_parse_sky_sphere(struct nb_parser *p, const struct nb_token *kw)
{
	struct nb_grammar_sky sky;
	int rc = sky_parse(p, kw, &sky);
	return rc ? rc : sky_apply(p, &sky);
}

/* ---- #declare ---- */

int nb_grammar_declare_surface(struct nb_parser *p, const struct nb_token *t, struct nb_value *out,
			       int *hit)
{
	enum nb_map_kind kind;
	int rc = NB_OK;
	*hit = 1;
	if (t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_MAP) {
		out->kind = NB_VAL_MAP;
		out->ptr = t->value->ptr; /* immutable: shared */
		return NB_OK;
	}
	if (t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_NORMAL) {
		out->kind = NB_VAL_NORMAL;
		out->ptr = nb_grammar_normal_copy(p, t->value->ptr, &rc);
		return out->ptr ? NB_OK : rc ? rc : nb_grammar_nomem(p);
	}
	if (nb_grammar_map_kind_of(t, &kind)) {
		const struct nb_map *m = NULL;
		out->kind = NB_VAL_MAP;
		rc = nb_grammar_parse_map(p, t, kind, &m);
		out->ptr = (void *)m;
		return rc;
	}
	if (t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_SKY_SPHERE) {
		out->kind = NB_VAL_SKY_SPHERE;
		out->ptr = t->value->ptr; /* never changed once declared: shared */
		return NB_OK;
	}
	if (nb_tok_is_kw(t, "sky_sphere")) {
		struct nb_grammar_sky *sky = nb_arena_alloc(p->arena, sizeof *sky);
		out->kind = NB_VAL_SKY_SPHERE;
		if (!sky)
			return nb_grammar_nomem(p);
		out->ptr = sky;
		return sky_parse(p, t, sky);
	}
	if (nb_tok_is_kw(t, "normal")) {
		struct nb_normal *n = nb_grammar_normal_new(p);
		out->kind = NB_VAL_NORMAL;
		if (!n)
			return nb_grammar_nomem(p);
		rc = nb_grammar_parse_normal(p, t, &n);
		out->ptr = n;
		return rc;
	}
	*hit = 0;
	return NB_OK;
}

/* ---- global_settings' noise generator and number_of_waves, once the whole file is read ---- */

static void finish_texture(const struct nb_texture *t, const struct nb_global_settings *g, int depth);

static void finish_pigment(struct nb_pigment *pig, const struct nb_global_settings *g, int depth);

static void finish_pattern(struct nb_pattern *pat, const struct nb_global_settings *g)
{
	if (pat->noise_generator == 0)
		pat->noise_generator = g->noise_generator;
	if (pat->kind == NB_PAT_RIPPLES || pat->kind == NB_PAT_WAVES)
		pat->u.number_of_waves = g->number_of_waves;
	/* pigment_pattern's pigment (built by this grammar, so not really const). The
	 * pigment's own nesting was bounded when it was parsed. */
	if (pat->kind == NB_PAT_CALLBACK && pat->u.callback.fn == nb_pigment_pattern_value)
		finish_pigment((struct nb_pigment *)pat->u.callback.data, g, 0);
}

/* Maps are shared and reached more than once: resolving is idempotent. Depth bounds the
 * walk like the parse that built it. */
static void finish_pigment(struct nb_pigment *pig, const struct nb_global_settings *g, int depth);
static void finish_normal(struct nb_normal *n, const struct nb_global_settings *g, int depth);

static void finish_map(const struct nb_map *m, const struct nb_global_settings *g, int depth)
{
	if (!m || depth > 4 * MAX_NORMAL_DEPTH)
		return;
	for (int i = 0; i < m->n; i++) {
		const struct nb_map_entry *e = &m->entries[i];
		if (e->pigment)
			finish_pigment(e->pigment, g, depth + 1);
		if (e->normal)
			finish_normal(e->normal, g, depth + 1);
		if (e->texture)
			finish_texture(e->texture, g, depth + 1);
	}
}

static void finish_pigment(struct nb_pigment *pig, const struct nb_global_settings *g, int depth)
{
	if (!pig)
		return;
	finish_pattern(&pig->pattern, g);
	finish_map(pig->map, g, depth);
}

static void finish_normal(struct nb_normal *n, const struct nb_global_settings *g, int depth)
{
	if (!n)
		return;
	finish_pattern(&n->pattern, g);
	finish_map(n->map, g, depth);
	if (n->uv)
		finish_normal(n->uv, g, depth + 1);
}

static void finish_texture(const struct nb_texture *t, const struct nb_global_settings *g, int depth)
{
	for (; t; t = t->next) {
		finish_pigment(t->pigment, g, depth);
		finish_normal(t->normal, g, depth);
		if (t->pattern)
			finish_pattern(t->pattern, g);
		finish_map(t->map, g, depth);
		if (t->uv)
			finish_texture(t->uv, g, depth + 1);
	}
}

static void finish_object(const struct nb_object *o, const struct nb_global_settings *g, int depth)
{
	if (!o || depth > 4 * MAX_NORMAL_DEPTH)
		return;
	finish_texture(o->texture, g, 0);
	finish_texture(o->interior_texture, g, 0);
	if (o->kind == NB_SHAPE_BLOB && o->u.blob.textures)
		for (int i = 0; i < o->u.blob.data->n_components; i++)
			finish_texture(o->u.blob.textures[i], g, 0);
	if (o->kind == NB_SHAPE_UNION || o->kind == NB_SHAPE_MERGE || o->kind == NB_SHAPE_INTERSECTION)
		for (int i = 0; i < o->u.csg.n; i++)
			finish_object(o->u.csg.children[i], g, depth + 1);
	for (int i = 0; i < o->n_clip; i++)
		finish_object(o->clip[i], g, depth + 1);
	for (int i = 0; i < o->n_bound; i++)
		finish_object(o->bound[i], g, depth + 1);
}

void nb_grammar_pigment_finish_now(struct nb_parser *p, struct nb_pigment *pig)
{
	struct nb_global_settings g = p->scene->global;
	g.noise_generator = nb_grammar_noise_generator(p);
	finish_pigment(pig, &g, 0);
}

void nb_grammar_surfaces_finish(struct nb_parser *p)
{
	struct nb_scene *s = p->scene;
	const struct nb_global_settings *g = &s->global;
	for (int i = 0; i < s->n_objects; i++)
		finish_object(s->objects[i], g, 0);
	for (int i = 0; i < s->n_lights; i++) {
		finish_object(s->lights[i]->looks_like, g, 0);
		finish_object(s->lights[i]->projected_through, g, 0);
	}
	for (int i = 0; i < s->n_sky; i++)
		finish_pigment(s->sky[i], g, 0);
	finish_texture(s->default_texture, g, 0);
}
