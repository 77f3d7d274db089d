/* parse_light_group.c: `light_group { objects light_sources [global_lights B] transforms }`
 * (POV-Ray 3.7's Parse_Light_Group and Promote_Local_Lights, docs/povray-behaviour.md).
 *
 * A light group is a union whose own light sources (its direct children) light only the
 * objects inside it: each primitive gets the group's lights as its local lights
 * (nb_object.local_lights) and, unless the group says `global_lights on`, no light from the
 * scene's lights. Light sources deeper down, inside a plain union of the group, are global
 * lights as anywhere else and move up to the scene as parse_csg.c moves them.
 *
 * POV-Ray's rules, kept exactly: a primitive (or CSG) that already has local lights (it
 * is in a group that is itself a child of this group) keeps them and this group's lights
 * are added to its own list only - so the primitives of a nested group are lit by the
 * inner group's lights alone; every copy of an object forgets its local lights, and a
 * copied group hands its (copied) lights to its children again.
 */
#include <string.h>

#include "sdl/grammar.h"

/* Bounds the walks on hostile input (parse_object.c bounds nesting at 500 too). */
#define MAX_DEPTH 500

/* An arena copy of a ++ b. */
static struct nb_light *const *concat(struct nb_parser *p, struct nb_light *const *a, int na,
				      struct nb_light *const *b, int nb)
{
	struct nb_light **v = nb_arena_alloc(p->arena, (size_t)(na + nb) * sizeof *v);
	if (!v)
		return NULL;
	if (na)
		memcpy(v, a, (size_t)na * sizeof *v);
	memcpy(v + na, b, (size_t)nb * sizeof *v);
	return v;
}

/* POV-Ray's Promote_Local_Lights_Recursive: every child of csg takes `lights`; a child with
 * local lights of its own adds them to its own list only, a CSG child passes them on. */
static int promote(struct nb_parser *p, struct nb_object *csg, struct nb_light *const *lights, int n,
		   int depth)
{
	if (depth > MAX_DEPTH)
		return NB_OK;
	for (int i = 0; i < csg->u.csg.n; i++) {
		struct nb_object *c = csg->u.csg.children[i];
		if (c->n_local_lights > 0) {
			struct nb_light *const *v = concat(p, c->local_lights, c->n_local_lights, lights, n);
			if (!v)
				return nb_grammar_nomem(p);
			c->local_lights = v;
			c->n_local_lights += n;
			continue;
		}
		c->local_lights = lights;
		c->n_local_lights = n;
		if (nb_object_is_csg(c)) {
			int rc = promote(p, c, lights, n, depth + 1);
			if (rc)
				return rc;
		}
	}
	return NB_OK;
}

/* POV-Ray's Promote_Local_Lights: nothing happens to a group without lights or without
 * objects (it is a plain union). Returns whether the lights were handed down. */
static int promote_group(struct nb_parser *p, struct nb_grammar_object *g, int *done)
{
	*done = 0;
	if (g->n_group_lights == 0 || g->obj.u.csg.n == 0)
		return NB_OK;
	*done = 1;
	return promote(p, &g->obj, g->group_lights, g->n_group_lights, 0);
}

/* POV-Ray's Set_CSG_Children_Flag for the group's global_lights: every primitive below
 * takes it (an outer group's setting, made later, wins over an inner one's). */
static void set_no_global(struct nb_object *o, int off, int depth)
{
	if (depth > MAX_DEPTH)
		return;
	if (!nb_object_is_csg(o)) {
		o->no_global_lights = off;
		return;
	}
	for (int i = 0; i < o->u.csg.n; i++)
		set_no_global(o->u.csg.children[i], off, depth + 1);
}

/* A child object joins the group; lights it carries from plain unions stay global and move
 * up with the group (as parse_csg.c's csg_add does). */
static int add_child(struct nb_parser *p, struct nb_grammar_object *g, struct nb_grammar_object *c)
{
	int rc = nb_grammar_push_object(p, &g->obj.u.csg.children, &g->obj.u.csg.n, &c->obj);
	for (int i = 0; rc == NB_OK && i < c->n_lights; i++)
		rc = nb_grammar_push_light(p, &g->lights, &g->n_lights, c->lights[i]);
	c->lights = NULL;
	c->n_lights = 0;
	return rc;
}

/* The modifiers POV-Ray allows a group (transforms, global_lights, photons), up to and
 * including kw's '}'; anything else is "No matching }". */
static int group_mods(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_object *g,
		      int *global_lights)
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
			if ((rc = nb_grammar_object_transform(p, g, &tr)))
				return rc;
			continue;
		}
		if (nb_tok_is_kw(&t, "global_lights")) {
			double v;
			if ((rc = nb_grammar_allow_float(p, 1, &v)))
				return rc;
			*global_lights = v > 0.5;
			continue;
		}
		if (nb_tok_is_kw(&t, "photons")) {
			if ((rc = nb_grammar_skip_unsupported(p, &t, 0)))
				return rc;
			continue;
		}
		return nb_grammar_end_error(p, kw, &t);
	}
}

int nb_grammar_parse_light_group(struct nb_parser *p, const struct nb_token *kw,
				 struct nb_grammar_item *it, int depth)
{
	struct nb_grammar_object *g;
	int done, global_lights = 0, rc = nb_grammar_begin(p, kw);
	if (rc)
		return rc;
	if (!(g = nb_grammar_object_new(p, NB_SHAPE_UNION)))
		return nb_grammar_nomem(p);
	g->light_group = 1;
	for (;;) {
		struct nb_token t;
		struct nb_grammar_item child;
		int hit;
		if ((rc = nb_parser_next(p, &t)) || (rc = nb_grammar_parse_item(p, &t, &child, &hit, depth + 1)))
			return rc;
		if (!hit) {
			nb_parser_unget(p, &t);
			break;
		}
		rc = child.light ? nb_grammar_push_light(p, &g->group_lights, &g->n_group_lights, child.light)
				 : add_child(p, g, child.obj);
		if (rc)
			return rc;
	}
	if ((rc = promote_group(p, g, &done)))
		return rc;
	if (done) {
		/* The group's own list, for an outer group to add its lights to. */
		g->obj.local_lights = g->group_lights;
		g->obj.n_local_lights = g->n_group_lights;
	}
	if ((rc = group_mods(p, kw, g, &global_lights)))
		return rc;
	set_no_global(&g->obj, !global_lights, 0);
	it->obj = g;
	it->light = NULL;
	return NB_OK;
}

int nb_grammar_light_group_copied(struct nb_parser *p, struct nb_grammar_object *o)
{
	int done, rc;
	o->obj.local_lights = NULL;
	o->obj.n_local_lights = 0;
	if (!o->light_group || o->n_group_lights == 0)
		return NB_OK;
	struct nb_light **v = nb_arena_alloc(p->arena, (size_t)o->n_group_lights * sizeof *v);
	if (!v)
		return nb_grammar_nomem(p);
	for (int i = 0; i < o->n_group_lights; i++)
		if (!(v[i] = nb_grammar_light_copy(p, o->group_lights[i])))
			return nb_grammar_nomem(p);
	o->group_lights = v;
	/* The copy's own list stays empty (POV-Ray's Copy_Object clears it after the group's
	 * Copy handed the lights down): an outer group then reaches its primitives. */
	if ((rc = promote_group(p, o, &done)))
		return rc;
	return NB_OK;
}

void nb_grammar_light_group_transform(struct nb_grammar_object *o, const struct nb_transform *t)
{
	for (int i = 0; i < o->n_group_lights; i++)
		nb_grammar_light_transform(o->group_lights[i], t);
}

int nb_grammar_light_group_looks_like(struct nb_parser *p, struct nb_object *o,
				      const struct nb_object *group)
{
	const struct nb_grammar_object *g = nb_grammar_object_of((struct nb_object *)group);
	if (nb_object_is_csg(o))
		return promote(p, o, g->group_lights, g->n_group_lights, 0);
	o->local_lights = g->group_lights;
	o->n_local_lights = g->n_group_lights;
	return NB_OK;
}

int nb_grammar_light_group_collect(struct nb_parser *p, struct nb_object *o,
				   int (*add)(struct nb_parser *p, struct nb_light *l,
					      const struct nb_object *group))
{
	struct nb_grammar_object *g = nb_grammar_object_of(o);
	if (!nb_object_is_csg(o))
		return NB_OK;
	for (int i = 0; i < g->n_group_lights; i++) {
		int rc = add(p, g->group_lights[i], o);
		if (rc)
			return rc;
	}
	for (int i = 0; i < o->u.csg.n; i++) {
		int rc = nb_grammar_light_group_collect(p, o->u.csg.children[i], add);
		if (rc)
			return rc;
	}
	return NB_OK;
}
