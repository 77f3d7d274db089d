/* object.c: what an object is beyond its shape, as POV-Ray's parser settles it - moving,
 * inverting, `hollow`, and what CSG children inherit - shared by the grammar and the C
 * builder so that both build the same scene. */
#include "scene/scene.h"

#include "math/transform.h"
#include "scene/shape.h"

int nb_object_is_csg(const struct nb_object *o)
{
	return o->kind == NB_SHAPE_UNION || o->kind == NB_SHAPE_MERGE ||
	       o->kind == NB_SHAPE_INTERSECTION;
}

int nb_object_move(struct nb_object *obj, const struct nb_transform *t,
		   int (*each)(struct nb_object *o, const struct nb_transform *t, void *user),
		   void *user)
{
	int rc;
	for (int i = 0; i < obj->n_bound; i++)
		if ((rc = nb_object_move(obj->bound[i], t, each, user)))
			return rc;
	if (obj->clip != obj->bound)
		for (int i = 0; i < obj->n_clip; i++)
			if ((rc = nb_object_move(obj->clip[i], t, each, user)))
				return rc;
	if (nb_object_is_csg(obj)) {
		for (int i = 0; i < obj->u.csg.n; i++)
			if ((rc = nb_object_move(obj->u.csg.children[i], t, each, user)))
				return rc;
	} else if (obj->kind == NB_SHAPE_TRIANGLE) {
		/* POV-Ray moves a triangle's vertices (triangle.c). */
		if ((rc = nb_triangle_move(obj, t)))
			return rc;
	} else if (obj->kind == NB_SHAPE_BICUBIC) {
		/* ... and a patch's control points (bicubic.c). */
		if ((rc = nb_bicubic_move(obj, t)))
			return rc;
	} else {
		struct nb_transform *r = nb_arena_alloc(&obj->scene->arena, sizeof *r);
		if (!r)
			return NB_ERR_NOMEM;
		if (obj->trans)
			nb_transform_compose(r, obj->trans, t);
		else
			*r = *t;
		obj->trans = r;
	}
	return each ? each(obj, t, user) : NB_OK;
}

/* POV-Ray inverts a CSG by De Morgan: every child is inverted, a union (or merge) becomes
 * an intersection and an intersection a merge. The node's own flag stays clear, so that
 * inside tests follow from the children alone. */
void nb_object_invert(struct nb_object *obj)
{
	if (obj->scene)
		obj->scene->prepared = 0;
	if (!nb_object_is_csg(obj)) {
		obj->inverse = !obj->inverse;
		return;
	}
	for (int i = 0; i < obj->u.csg.n; i++)
		nb_object_invert(obj->u.csg.children[i]);
	obj->kind = obj->kind == NB_SHAPE_INTERSECTION ? NB_SHAPE_MERGE : NB_SHAPE_INTERSECTION;
}

/* POV-Ray's Set_CSG_Children_Flag for `hollow`: children that did not set it themselves
 * take the CSG's value; CSG children pass it on without taking it. */
static void children_hollow(struct nb_object *obj, int hollow)
{
	for (int i = 0; i < obj->u.csg.n; i++) {
		struct nb_object *c = obj->u.csg.children[i];
		if (c->hollow_set)
			continue;
		if (nb_object_is_csg(c))
			children_hollow(c, hollow);
		else
			c->hollow = hollow;
	}
}

void nb_object_set_hollow(struct nb_object *obj, int on)
{
	if (obj->scene)
		obj->scene->prepared = 0;
	obj->hollow = on != 0;
	obj->hollow_set = 1;
	if (nb_object_is_csg(obj))
		children_hollow(obj, obj->hollow);
}

void nb_object_inherit(struct nb_object *obj, const struct nb_object *parent)
{
	if (parent) {
		if (!obj->texture)
			obj->texture = parent->texture;
		if (!obj->interior)
			obj->interior = parent->interior;
		obj->no_shadow |= parent->no_shadow;
		obj->no_image |= parent->no_image;
		obj->no_reflection |= parent->no_reflection;
		obj->double_illuminate |= parent->double_illuminate;
		if (!obj->interior_texture)
			obj->interior_texture = parent->interior_texture;
	}
	if (obj->interior && obj->interior->ior == 0)
		obj->interior->ior = 1; /* the atmosphere's index */
	if (nb_object_is_csg(obj))
		for (int i = 0; i < obj->u.csg.n; i++)
			nb_object_inherit(obj->u.csg.children[i], obj);
}
