/* test_light_group.c: light_group (src/sdl/parse_light_group.c) as the grammar builds it:
 * which lights light which primitive (nb_object.local_lights, no_global_lights), by POV-Ray
 * 3.7's Promote_Local_Lights rules (docs/povray-behaviour.md, "light_group"). */
#include "scene/scene.h"
#include "tap.h"

#include "scene_text.h"

/* The scene's object whose sphere has centre x = cx (NULL when none). */
static const struct nb_object *sphere_at(const struct nb_scene *s, double cx)
{
	for (int i = 0; i < s->n_objects; i++)
		if (s->objects[i]->kind == NB_SHAPE_SPHERE && s->objects[i]->u.sphere.center.x == cx)
			return s->objects[i];
	return NULL;
}

static int lit_by(const struct nb_object *o, const struct nb_light *l)
{
	for (int i = 0; i < o->n_local_lights; i++)
		if (o->local_lights[i] == l)
			return 1;
	return 0;
}

static void test_basic(void)
{
	struct nb_scene *s = ok_scene(
		"light_source { <0, 9, 0>, 1 }\n"
		"light_group { sphere { <1, 0, 0>, 1 } light_source { <0, 1, 0>, 1 } translate z }\n"
		"light_group { sphere { <2, 0, 0>, 1 } light_source { <0, 2, 0>, 1 } global_lights on }\n"
		"sphere { <3, 0, 0>, 1 }\n", "two groups");
	if (!s)
		return;
	tap_ok(s->n_lights == 1 && s->n_group_lights == 2, "one scene light, two group lights (got %d, %d)",
	       s->n_lights, s->n_group_lights);
	const struct nb_object *a = sphere_at(s, 1), *b = sphere_at(s, 2), *c = sphere_at(s, 3);
	if (!tap_ok(a && b && c && s->n_group_lights == 2, "the three spheres"))
		goto out;
	tap_ok(a->n_local_lights == 1 && a->local_lights[0] == s->group_lights[0] && a->no_global_lights,
	       "a group's sphere: its light only (global_lights off by default)");
	tap_ok(b->n_local_lights == 1 && b->local_lights[0] == s->group_lights[1] && !b->no_global_lights,
	       "global_lights on: its light and the scene's");
	tap_ok(c->n_local_lights == 0 && !c->no_global_lights, "outside any group: the scene's lights");
	tap_ok(s->group_lights[0]->location.z == 1 && s->group_lights[0]->location.y == 1,
	       "the group's transform moves its light");
out:
	nb_scene_free(s);
}

static void test_nesting(void)
{
	struct nb_scene *s = ok_scene(
		"#declare Inner = light_group { sphere { <1, 0, 0>, 1 } light_source { <0, 1, 0>, 1 } }\n"
		"light_group {\n"
		"  light_group { sphere { <2, 0, 0>, 1 } light_source { <0, 2, 0>, 1 } global_lights on }\n"
		"  object { Inner }\n"
		"  union { sphere { <3, 0, 0>, 1 } light_source { <0, 3, 0>, 1 } }\n"
		"  light_source { <0, 4, 0>, 1 }\n"
		"}\n", "nested groups");
	if (!s)
		return;
	/* group lights in tree order: the outer group's first, then the nested ones' */
	tap_ok(s->n_lights == 1 && s->n_group_lights == 3, "the union's light is a scene light (got %d, %d)",
	       s->n_lights, s->n_group_lights);
	const struct nb_object *a = sphere_at(s, 1), *b = sphere_at(s, 2), *c = sphere_at(s, 3);
	if (!tap_ok(a && b && c && s->n_group_lights == 3 && s->n_lights == 1, "the three spheres"))
		goto out;
	const struct nb_light *outer = NULL, *l1 = NULL, *l2 = NULL;
	for (int i = 0; i < 3; i++) {
		double y = s->group_lights[i]->location.y;
		if (y == 4)
			outer = s->group_lights[i];
		else if (y == 1)
			l1 = s->group_lights[i];
		else if (y == 2)
			l2 = s->group_lights[i];
	}
	if (!tap_ok(outer && l1 && l2, "the three group lights"))
		goto out;
	tap_ok(b->n_local_lights == 1 && lit_by(b, l2),
	       "a nested group's sphere: the inner light only (the outer group adds to the group's list)");
	tap_ok(a->n_local_lights == 2 && lit_by(a, l1) && lit_by(a, outer),
	       "a copied group's sphere: both (the copy forgot its own list)");
	tap_ok(c->n_local_lights == 1 && lit_by(c, outer), "a plain union's sphere: the outer light");
	tap_ok(a->no_global_lights && b->no_global_lights && c->no_global_lights,
	       "the outer group's global_lights off wins over the inner's on");
	tap_ok(s->objects[0] != NULL && s->lights[0]->location.y == 3, "the union's light in the scene");
out:
	nb_scene_free(s);
}

static void test_errors(void)
{
	fails("light_group { sphere { 0, 1 } light_source { 0, 1 } hollow }\n", NB_ERR_PARSE, 1, 53,
	      "No matching } in 'light_group', hollow found instead");
	fails("light_group { sphere { 0, 1 } photons { target } }\n", NB_ERR_UNSUPPORTED, 1, 31,
	      "photons is not supported yet");
}

int main(void)
{
	test_basic();
	test_nesting();
	test_errors();
	return tap_done();
}
