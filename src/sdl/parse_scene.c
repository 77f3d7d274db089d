/* parse_scene.c: the grammar's entry points (nb_grammar_statement, nb_grammar_declare_value,
 * nb_grammar_finish): top-level statements, the scene values #declare takes (every kind the
 * grammar builds, and copies of their identifiers), and how an object reaches the scene
 * (POV-Ray's Post_Process and Link_To_Frame: a CSG's texture goes to children without one,
 * a top-level union is split into its children, lights join the scene's list).
 */
#include <string.h>

#include "sdl/grammar.h"

/* Scene-level statements of POV-Ray 3.7 that nimbus does not implement yet. */
static const char *const statement_unsupported[] = {
	"default", "media", NULL
};

/* Declarable values that nimbus does not implement yet. */
static const char *const declare_unsupported[] = {
	"array", "color_map", "colour_map", "density", "density_map", "function",
	"media", "normal", "normal_map", "pigment_map",
	"slope_map", "spline", "texture_map", NULL
};

/* ---- reaching the scene ---- */

/* Whether Link_To_Frame drops a top-level object's bounding test: POV-Ray keeps it only
 * for CSG (and poly, text, and quadrics whose bounds it could not compute, which here
 * means the unclipped ones). */
static int bound_removable(const struct nb_object *o)
{
	if (nb_object_is_csg(o))
		return 0;
	if (o->kind == NB_SHAPE_POLY)
		return 0;
	return o->kind != NB_SHAPE_QUADRIC || o->n_clip > 0;
}

/* POV-Ray's Link_To_Frame: a top-level union is replaced by its children (recursively)
 * unless `split_union off`, or it is clipped or bounded (POV-Ray's Split_Unions option is
 * off by default); a union left whole casts no shadow when no child does. A primitive's
 * bounding test is dropped, its bounding box kept. */
static int link_object(struct nb_parser *p, struct nb_grammar_object *o)
{
	struct nb_object *ob = &o->obj;
	if (ob->n_bound > 0 && bound_removable(ob)) {
		ob->bound_bbox_only = 1;
		nb_parser_warning(p, NULL, "Unnecessary bounding object removed.");
	}
	if (ob->kind == NB_SHAPE_UNION) {
		int all_no_shadow = 1;
		for (int i = 0; i < ob->u.csg.n; i++)
			all_no_shadow &= ob->u.csg.children[i]->no_shadow != 0;
		if (all_no_shadow)
			ob->no_shadow = 1;
		if (ob->n_bound > 0 && ob->n_clip == 0 && o->split_union)
			nb_parser_warning(p, NULL, "CSG union unnecessarily bounded.");
		if (o->split_union && ob->n_clip == 0 && ob->n_bound == 0) {
			for (int i = 0; i < ob->u.csg.n; i++) {
				int rc = link_object(p, nb_grammar_object_of(ob->u.csg.children[i]));
				if (rc)
					return rc;
			}
			return NB_OK;
		}
	}
	if (nb_object_is_csg(ob) && ob->u.csg.n == 0)
		return NB_OK; /* nothing to render */
	return nb_grammar_push_object(p, &p->scene->objects, &p->scene->n_objects, ob);
}

/* A light joins the scene; its looks_like object joins the objects, moved to the light
 * (a copy: copies of a declared light share the parsed one). */
static int add_light(struct nb_parser *p, struct nb_light *l)
{
	struct nb_scene *s = p->scene;
	int rc = nb_grammar_push_light(p, &s->lights, &s->n_lights, l);
	if (rc || !l->looks_like)
		return rc;
	struct nb_grammar_object *o = nb_grammar_object_copy(p, nb_grammar_object_of(l->looks_like), &rc);
	if (!o || (rc = nb_grammar_object_transform(p, o, &l->looks_like_trans)))
		return rc;
	nb_object_inherit(&o->obj, NULL);
	return link_object(p, o);
}

/* A light_group's light: kept for nb_scene_prepare (it lights only the group's objects);
 * its looks_like object joins the objects, lit by the group's lights as well. */
static int add_group_light(struct nb_parser *p, struct nb_light *l, const struct nb_object *group)
{
	struct nb_scene *s = p->scene;
	int rc = nb_grammar_push_light(p, &s->group_lights, &s->n_group_lights, l);
	if (rc || !l->looks_like)
		return rc;
	struct nb_grammar_object *o = nb_grammar_object_copy(p, nb_grammar_object_of(l->looks_like), &rc);
	if (!o || (rc = nb_grammar_object_transform(p, o, &l->looks_like_trans)) ||
	    (rc = nb_grammar_light_group_looks_like(p, &o->obj, group)))
		return rc;
	nb_object_inherit(&o->obj, NULL);
	return link_object(p, o);
}

static int add_item(struct nb_parser *p, struct nb_grammar_item *it)
{
	int rc = NB_OK;
	if (it->light)
		return add_light(p, it->light);
	nb_object_inherit(&it->obj->obj, NULL);
	for (int i = 0; rc == NB_OK && i < it->obj->n_lights; i++)
		rc = add_light(p, it->obj->lights[i]);
	if (rc == NB_OK)
		rc = nb_grammar_light_group_collect(p, &it->obj->obj, add_group_light);
	return rc ? rc : link_object(p, it->obj);
}

/* ---- entry points ---- */

struct nb_grammar_state *nb_grammar_state_of(struct nb_parser *p)
{
	if (!p->grammar)
		p->grammar = nb_arena_alloc(p->arena, sizeof(struct nb_grammar_state));
	return p->grammar;
}

void nb_grammar_camera_start(struct nb_parser *p, struct nb_camera_decl *c)
{
	const struct nb_grammar_state *g = nb_grammar_state_of(p);
	if (g && g->default_camera)
		*c = *g->default_camera;
	else
		nb_grammar_camera_default(c);
}

static int parse_camera_statement(struct nb_parser *p, const struct nb_token *kw)
{
	struct nb_grammar_state *g = nb_grammar_state_of(p);
	struct nb_camera_decl c;
	int rc;
	if (!g)
		return nb_grammar_nomem(p);
	/* Since 3.5 each camera statement starts again from the default camera, and POV-Ray
	 * warns from the second such statement on (povray 3.7.0: also for `camera { }` twice;
	 * a camera read under #version 3.1 is not counted). */
	nb_grammar_camera_start(p, &c);
	if (nb_parser_version(p) < 3.5) {
		c.cam = p->scene->camera;
	} else {
		if (g->camera_seen)
			nb_parser_warning(p, kw, "More than one camera in scene. Ignoring previous camera(s).");
		g->camera_seen = 1;
	}
	if ((rc = nb_grammar_parse_camera(p, kw, &c)))
		return rc;
	p->scene->camera = c.cam;
	return NB_OK;
}

int nb_grammar_statement(struct nb_parser *p, const struct nb_token *t)
{
	struct nb_grammar_item it;
	int hit, rc;

	if (nb_tok_is_kw(t, "camera"))
		return parse_camera_statement(p, t);
	if (nb_tok_is_kw(t, "global_settings"))
		return nb_grammar_parse_global_settings(p, t);
	if (nb_tok_is_kw(t, "background"))
		return nb_grammar_parse_background(p, t);
	if (nb_tok_is_kw(t, "max_trace_level"))
		return nb_grammar_parse_max_trace_level(p, t);
	if (nb_tok_is_kw(t, "max_intersections")) {
		double v;
		if (!(rc = nb_expr_float(p, &v)))
			nb_parser_warning(p, t, "'max_intersections' is no longer needed and has no effect "
					  "in POV-Ray 3.7 or later.");
		return rc;
	}
	if (nb_tok_is_kw(t, "sky_sphere"))
		return nb_grammar_parse_sky_sphere(p, t);
	if (nb_tok_is_kw(t, "fog"))
		return nb_grammar_parse_fog(p, t);
	if (nb_tok_is_kw(t, "media"))
		return nb_grammar_scene_media(p, t);
	if (nb_tok_is_kw(t, "rainbow"))
		return nb_grammar_parse_rainbow(p, t);
	if (nb_grammar_kw_in(t, statement_unsupported))
		return nb_grammar_skip_unsupported(p, t, 0);
	if ((rc = nb_grammar_parse_item(p, t, &it, &hit, 0)))
		return rc;
	if (!hit)
		return nb_parser_expected(p, t, "object or directive");
	return add_item(p, &it);
}

/* `#declare T = texture { A } texture { B }` stacks layers, B on top, as POV-Ray does
 * (its include files have many such declarations). The look-ahead for another `texture`
 * must not carry out a directive: POV-Ray holds the next #declare back until this one is
 * done, so `#declare T = texture { } #declare U = T` sees T. A directive between two
 * textures therefore ends the declaration. */
static int declare_texture(struct nb_parser *p, const struct nb_token *kw, struct nb_value *out)
{
	struct nb_texture *tex = NULL, *layer;
	struct nb_token t = *kw;
	int rc;
	out->kind = NB_VAL_TEXTURE;
	for (;;) {
		if ((rc = nb_grammar_parse_texture(p, &t, &layer)))
			return rc;
		nb_grammar_texture_link(&tex, layer);
		out->ptr = tex;
		if ((rc = nb_parser_peek_raw(p, &t)))
			return rc;
		if (!nb_tok_is_kw(&t, "texture"))
			return NB_OK;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
	}
}

static int declare_keyword(struct nb_parser *p, const struct nb_token *t, struct nb_value *out, int *hit)
{
	int rc = NB_OK;
	if ((rc = nb_grammar_declare_surface(p, t, out, hit)) || *hit)
		return rc;
	if ((rc = nb_grammar_declare_fog(p, t, out, hit)) || *hit)
		return rc;
	if ((rc = nb_grammar_declare_media(p, t, out, hit)) || *hit)
		return rc;
	if ((rc = nb_grammar_declare_rainbow(p, t, out, hit)) || *hit)
		return rc;
	*hit = 1;
	if (nb_tok_is_kw(t, "pigment")) {
		struct nb_pigment *pig = nb_grammar_pigment_new(p);
		out->kind = NB_VAL_PIGMENT;
		if (!pig)
			return nb_grammar_nomem(p);
		rc = nb_grammar_parse_pigment(p, t, &pig, 1);
		out->ptr = pig;
	} else if (nb_tok_is_kw(t, "finish")) {
		struct nb_finish *f = nb_grammar_finish_new(p);
		out->kind = NB_VAL_FINISH;
		if (!f)
			return nb_grammar_nomem(p);
		rc = nb_grammar_parse_finish(p, t, &f);
		out->ptr = f;
	} else if (nb_tok_is_kw(t, "texture")) {
		rc = declare_texture(p, t, out);
	} else if (nb_tok_is_kw(t, "interior")) {
		struct nb_interior *in = NULL;
		out->kind = NB_VAL_INTERIOR;
		rc = nb_grammar_parse_interior(p, t, &in);
		out->ptr = in;
	} else if (nb_tok_is_kw(t, "camera")) {
		struct nb_camera_decl *c = nb_arena_alloc(p->arena, sizeof *c);
		out->kind = NB_VAL_CAMERA;
		if (!c)
			return nb_grammar_nomem(p);
		nb_grammar_camera_start(p, c);
		rc = nb_grammar_parse_camera(p, t, c);
		out->ptr = c;
	} else if (nb_tok_is_kw(t, "transform")) {
		struct nb_transform *tr = nb_arena_alloc(p->arena, sizeof *tr);
		out->kind = NB_VAL_TRANSFORM;
		if (!tr)
			return nb_grammar_nomem(p);
		rc = nb_grammar_parse_transform(p, t, tr);
		out->ptr = tr;
	} else if (nb_tok_is_kw(t, "material")) {
		struct nb_grammar_material *m = nb_arena_alloc(p->arena, sizeof *m);
		out->kind = NB_VAL_MATERIAL;
		if (!m)
			return nb_grammar_nomem(p);
		rc = nb_grammar_parse_material(p, t, m);
		out->ptr = m;
	} else if (nb_tok_is_kw(t, "function")) { /* user functions: parse_function.c */
		out->kind = NB_VAL_FUNCTION;
		rc = nb_function_parse(p, t, (struct nb_sdl_function **)&out->ptr);
	} else if (nb_grammar_kw_in(t, declare_unsupported)) {
		return nb_grammar_unsupported(p, t);
	} else {
		*hit = 0;
	}
	return rc;
}

static struct nb_grammar_material *material_copy(struct nb_parser *p, const struct nb_grammar_material *src,
						 int *rc)
{
	struct nb_grammar_material *m = nb_arena_alloc(p->arena, sizeof *m);
	*rc = NB_OK;
	if (!m)
		return NULL;
	if (src->texture && !(m->texture = nb_grammar_texture_copy(p, src->texture, rc)))
		return NULL;
	if (src->interior && !(m->interior = nb_grammar_interior_copy(p, src->interior, rc)))
		return NULL;
	return m;
}

/* `#declare B = A` copies A, whatever kind of scene value it holds. */
static int declare_copy(struct nb_parser *p, const struct nb_value *v, struct nb_value *out, int *hit)
{
	int rc = NB_OK;
	*hit = 1;
	out->kind = v->kind;
	switch (v->kind) {
	case NB_VAL_OBJECT: {
		struct nb_grammar_object *o = nb_grammar_object_copy(p, nb_grammar_object_of(v->ptr), &rc);
		out->ptr = o ? &o->obj : NULL;
		return rc;
	}
	case NB_VAL_LIGHT: out->ptr = nb_grammar_light_copy(p, v->ptr); break;
	case NB_VAL_TEXTURE: out->ptr = nb_grammar_texture_copy(p, v->ptr, &rc); break;
	case NB_VAL_PIGMENT: out->ptr = nb_grammar_pigment_copy(p, v->ptr, &rc); break;
	case NB_VAL_FINISH: out->ptr = nb_arena_dup(p->arena, v->ptr, sizeof(struct nb_finish)); break;
	case NB_VAL_INTERIOR: out->ptr = nb_grammar_interior_copy(p, v->ptr, &rc); break;
	case NB_VAL_CAMERA: out->ptr = nb_arena_dup(p->arena, v->ptr, sizeof(struct nb_camera_decl)); break;
	case NB_VAL_TRANSFORM: out->ptr = nb_arena_dup(p->arena, v->ptr, sizeof(struct nb_transform)); break;
	case NB_VAL_MATERIAL: out->ptr = material_copy(p, v->ptr, &rc); break;
	default: *hit = 0; return NB_OK;
	}
	if (rc)
		return rc;
	return out->ptr ? NB_OK : nb_grammar_nomem(p);
}

int nb_grammar_declare_value(struct nb_parser *p, const struct nb_token *t, struct nb_value *out)
{
	struct nb_grammar_item it;
	int hit, rc;

	memset(out, 0, sizeof *out);
	if (t->kind == NB_TOK_IDENT && t->value) {
		if ((rc = declare_copy(p, t->value, out, &hit)) || hit)
			return rc;
	}
	if ((rc = declare_keyword(p, t, out, &hit)) || hit)
		return rc;
	if ((rc = nb_grammar_parse_item(p, t, &it, &hit, 0)))
		return rc;
	if (!hit)
		return nb_parser_expected(p, t, "RValue to declare");
	if (it.light) {
		out->kind = NB_VAL_LIGHT;
		out->ptr = it.light;
	} else {
		out->kind = NB_VAL_OBJECT;
		out->ptr = &it.obj->obj;
	}
	return NB_OK;
}

int nb_grammar_finish(struct nb_parser *p)
{
	nb_grammar_settings_finish(p);
	nb_grammar_surfaces_finish(p);
	int rc = nb_grammar_media_finish(p);
	if (rc)
		return rc;
	if (p->scene->n_objects == 0 && p->scene->n_lights == 0)
		nb_parser_warning(p, NULL, "No objects in scene.");
	return NB_OK;
}
