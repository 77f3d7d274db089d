/* parse_object.c: objects (POV-Ray's Parse_Object and Parse_Object_Mods): the grammar's
 * object record (made, deep copied, transformed), the object modifiers (transforms,
 * texture, pigment, normal, finish, interior, material, hollow, no_shadow and the other
 * flags, inverse, clipped_by and bounded_by), `object { }`, and where each object keyword
 * is read: parse_primitive.c's shapes, parse_csg.c's CSG, parse_light.c's lights.
 *
 * Objects are built the way POV-Ray builds them: a transform is pushed at once into the
 * object (a CSG passes it to every child) and into the texture attached so far; a CSG keeps
 * its own texture until the object reaches the top level, where it goes to every child
 * without one (nb_object_inherit, scene/object.c). Declared objects are kept in that unfinished
 * state and deep copied on every use, so later modifiers never reach the declaration.
 */
#include <string.h>

#include "sdl/grammar.h"

/* Bounds the recursion of nested objects and pigments on hostile input. */
#define MAX_DEPTH 500

/* Object keywords of POV-Ray 3.7 that nimbus does not implement yet (none now; POV-Ray's
 * keyword for its POLYNOM_TOKEN is `polynomial`, parse_primitive.c's). */
static const char *const object_unsupported[] = {
	NULL
};

/* Object modifiers of POV-Ray 3.7 that nimbus does not implement yet. */
static const char *const modifier_unsupported[] = {
	"cutaway_textures",
	"normal", "photons", "radiosity", "uv_mapping", NULL
};

/* ---- object storage ---- */

/* Arrays in the arena grow by doubling: their capacity is implied by the count (8, then
 * the next power of two), so none is stored. Returns an array with room for index n. */
static void *grow_array(struct nb_parser *p, void *old, int n, size_t elem)
{
	if (n != 0 && (n < 8 || (n & (n - 1)) != 0))
		return old;
	size_t cap = n == 0 ? 8 : 2 * (size_t)n;
	void *a = nb_arena_alloc(p->arena, cap * elem);
	if (a && n)
		memcpy(a, old, (size_t)n * elem);
	return a;
}

static size_t array_cap(int n)
{
	size_t cap = 8;
	while (cap < (size_t)n)
		cap *= 2;
	return cap;
}

int nb_grammar_push_object(struct nb_parser *p, struct nb_object ***arr, int *n, struct nb_object *o)
{
	struct nb_object **a = grow_array(p, *arr, *n, sizeof *a);
	if (!a)
		return nb_grammar_nomem(p);
	a[(*n)++] = o;
	*arr = a;
	return NB_OK;
}

int nb_grammar_push_light(struct nb_parser *p, struct nb_light ***arr, int *n, struct nb_light *l)
{
	struct nb_light **a = grow_array(p, *arr, *n, sizeof *a);
	if (!a)
		return nb_grammar_nomem(p);
	a[(*n)++] = l;
	*arr = a;
	return NB_OK;
}

struct nb_grammar_object *nb_grammar_object_new(struct nb_parser *p, enum nb_shape_kind kind)
{
	struct nb_grammar_object *o = nb_arena_alloc(p->arena, sizeof *o);
	if (o) {
		o->obj.kind = kind;
		o->obj.scene = p->scene;
		o->split_union = 1;
	}
	return o;
}

/* Deep copies of a list of clip or bound objects, with room to grow. */
static struct nb_object **copy_list(struct nb_parser *p, struct nb_object *const *src, int n, int *rc)
{
	struct nb_object **a = nb_arena_alloc(p->arena, array_cap(n) * sizeof *a);
	if (!a) {
		*rc = nb_grammar_nomem(p);
		return NULL;
	}
	for (int i = 0; i < n; i++) {
		struct nb_grammar_object *c = nb_grammar_object_copy(p, nb_grammar_object_of(src[i]), rc);
		if (!c)
			return NULL;
		a[i] = &c->obj;
	}
	return a;
}

/* The copy's clip and bound lists, shared again when the original's were linked
 * (`clipped_by { bounded_by }`). */
static int copy_clip_bound(struct nb_parser *p, struct nb_grammar_object *o,
			   const struct nb_grammar_object *src)
{
	int rc = NB_OK;
	if (src->obj.n_clip && !(o->obj.clip = copy_list(p, src->obj.clip, src->obj.n_clip, &rc)))
		return rc;
	if (src->obj.n_bound && src->obj.bound == src->obj.clip)
		o->obj.bound = o->obj.clip;
	else if (src->obj.n_bound &&
		 !(o->obj.bound = copy_list(p, src->obj.bound, src->obj.n_bound, &rc)))
		return rc;
	return NB_OK;
}

struct nb_grammar_object *nb_grammar_object_copy(struct nb_parser *p, const struct nb_grammar_object *src,
						 int *rc)
{
	struct nb_grammar_object *o = nb_arena_dup(p->arena, src, sizeof *src);
	if (!o)
		goto nomem;
	*rc = NB_OK;
	/* POV-Ray gives no max_gradient warning for copies of an isosurface. */
	if (o->obj.kind == NB_SHAPE_ISOSURFACE)
		o->obj.u.iso.copy = 1;
	if (src->obj.texture && !(o->obj.texture = nb_grammar_texture_copy(p, src->obj.texture, rc)))
		return NULL;
	if (src->obj.interior_texture &&
	    !(o->obj.interior_texture = nb_grammar_texture_copy(p, src->obj.interior_texture, rc)))
		return NULL;
	if (src->obj.interior && !(o->obj.interior = nb_grammar_interior_copy(p, src->obj.interior, rc)))
		return NULL;
	if (src->obj.kind == NB_SHAPE_BLOB && (*rc = nb_grammar_blob_copy(p, &o->obj)))
		return NULL;
	if (nb_object_is_csg(&src->obj)) {
		int n = src->obj.u.csg.n;
		o->obj.u.csg.children = nb_arena_alloc(p->arena, array_cap(n) * sizeof(struct nb_object *));
		if (!o->obj.u.csg.children)
			goto nomem;
		for (int i = 0; i < n; i++) {
			struct nb_object *child = src->obj.u.csg.children[i];
			struct nb_grammar_object *c = nb_grammar_object_copy(p, nb_grammar_object_of(child), rc);
			if (!c)
				return NULL;
			o->obj.u.csg.children[i] = &c->obj;
		}
	}
	if ((*rc = copy_clip_bound(p, o, src)))
		return NULL;
	if (src->obj.kind == NB_SHAPE_MESH && src->obj.u.mesh.n_textures) {
		/* The geometry is shared; the textures are the copy's own, as in POV-Ray. */
		int n = src->obj.u.mesh.n_textures;
		o->obj.u.mesh.textures = nb_arena_alloc(p->arena, array_cap(n) * sizeof(struct nb_texture *));
		if (!o->obj.u.mesh.textures)
			goto nomem;
		for (int i = 0; i < n; i++)
			if (!(o->obj.u.mesh.textures[i] = nb_grammar_texture_copy(p, src->obj.u.mesh.textures[i], rc)))
				return NULL;
	}
	if (src->n_lights) {
		o->lights = nb_arena_alloc(p->arena, array_cap(src->n_lights) * sizeof *o->lights);
		if (!o->lights)
			goto nomem;
		for (int i = 0; i < src->n_lights; i++)
			if (!(o->lights[i] = nb_grammar_light_copy(p, src->lights[i])))
				goto nomem;
	}
	if ((*rc = nb_grammar_light_group_copied(p, o)))
		return NULL;
	return o;
nomem:
	*rc = nb_grammar_nomem(p);
	return NULL;
}

/* What moves with an object besides its shape (nb_object_move moves shapes): the lights
 * among a CSG's children, its interior's media and the texture it has so far. */
static int move_attached(struct nb_object *obj, const struct nb_transform *t, void *user)
{
	struct nb_parser *p = user;
	struct nb_grammar_object *o = nb_grammar_object_of(obj);
	int rc;
	if (nb_object_is_csg(obj)) {
		for (int i = 0; i < o->n_lights; i++)
			nb_grammar_light_transform(o->lights[i], t);
		nb_grammar_light_group_transform(o, t);
	}
	if (obj->interior && (rc = nb_grammar_interior_transform(p, obj->interior, t)))
		return rc;
	if (obj->kind == NB_SHAPE_BLOB && (rc = nb_grammar_blob_transform(p, obj, t)))
		return rc;
	/* POV-Ray's Transform_Object leaves the textures of a uv_mapping object alone. */
	if (obj->uv_mapping)
		return NB_OK;
	if (obj->kind == NB_SHAPE_MESH)
		for (int i = 0; i < obj->u.mesh.n_textures; i++)
			if ((rc = nb_grammar_texture_transform(p, obj->u.mesh.textures[i], t)))
				return rc;
	if (obj->interior_texture && (rc = nb_grammar_texture_transform(p, obj->interior_texture, t)))
		return rc;
	return obj->texture ? nb_grammar_texture_transform(p, obj->texture, t) : NB_OK;
}

/* POV-Ray's Transform_Object: a CSG passes the transform to its children; every object
 * passes it to the texture it has so far. */
int nb_grammar_object_transform(struct nb_parser *p, struct nb_grammar_object *o,
				const struct nb_transform *t)
{
	int rc = nb_object_move(&o->obj, t, move_attached, p);
	return rc == NB_ERR_NOMEM ? nb_grammar_nomem(p) : rc;
}

/* ---- object modifiers ---- */

static int ensure_texture(struct nb_parser *p, struct nb_grammar_object *o, int *fresh)
{
	*fresh = 0;
	if (!o->obj.texture) {
		if (!(o->obj.texture = nb_grammar_texture_new(p)))
			return nb_grammar_nomem(p);
		*fresh = 1;
	}
	return NB_OK;
}

static void set_double_illuminate(struct nb_object *obj, int on, int depth)
{
	obj->double_illuminate = on;
	if (nb_object_is_csg(obj) && depth < MAX_DEPTH)
		for (int i = 0; i < obj->u.csg.n; i++)
			set_double_illuminate(obj->u.csg.children[i], on, depth + 1);
}

static int parse_flag_mod(struct nb_parser *p, const struct nb_token *t, struct nb_grammar_object *o,
			  int *hit)
{
	double v;
	int rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "hollow")) {
		if ((rc = nb_grammar_allow_float(p, 1, &v)))
			return rc;
		nb_object_set_hollow(&o->obj, v > 0);
	} else if (nb_tok_is_kw(t, "no_shadow")) {
		o->obj.no_shadow = 1; /* takes no boolean in POV-Ray */
	} else if (nb_tok_is_kw(t, "no_image")) {
		if (!(rc = nb_grammar_allow_float(p, 1, &v)))
			o->obj.no_image = v > 0;
	} else if (nb_tok_is_kw(t, "no_reflection")) {
		if (!(rc = nb_grammar_allow_float(p, 1, &v)))
			o->obj.no_reflection = v > 0;
	} else if (nb_tok_is_kw(t, "double_illuminate")) {
		/* POV-Ray sets (or clears) it at once on a CSG's whole tree. */
		if (!(rc = nb_grammar_allow_float(p, 1, &v)))
			set_double_illuminate(&o->obj, v > 0, 0);
	} else if (nb_tok_is_kw(t, "no_radiosity")) {
		rc = nb_grammar_allow_float(p, 1, &v); /* no radiosity in nimbus: nothing to skip */
	} else if (nb_tok_is_kw(t, "sturm")) {
		if (o->obj.kind != NB_SHAPE_TORUS && o->obj.kind != NB_SHAPE_PRISM &&
		    o->obj.kind != NB_SHAPE_BLOB && o->obj.kind != NB_SHAPE_LATHE &&
		    o->obj.kind != NB_SHAPE_SOR && o->obj.kind != NB_SHAPE_POLY &&
		    o->obj.kind != NB_SHAPE_OVUS)
			return nb_grammar_error(p, t, NB_ERR_PARSE,
						"Keyword 'sturm' cannot be used with this object.");
		if ((rc = nb_grammar_allow_float(p, 1, &v)))
			return rc;
		if (o->obj.kind == NB_SHAPE_TORUS)
			o->obj.u.torus.sturm = v > 0;
		else if (o->obj.kind == NB_SHAPE_BLOB)
			o->obj.u.blob.sturm = v > 0;
		else if (o->obj.kind == NB_SHAPE_LATHE)
			o->obj.u.lathe.sturm = v > 0;
		else if (o->obj.kind == NB_SHAPE_SOR)
			o->obj.u.sor.sturm = v > 0;
		else if (o->obj.kind == NB_SHAPE_POLY)
			o->obj.u.poly.sturm = v > 0;
		else if (o->obj.kind == NB_SHAPE_OVUS)
			o->obj.u.ovus.sturm = v > 0;
		else
			o->obj.u.prism.sturm = v > 0;
	} else if (nb_tok_is_kw(t, "hierarchy") && o->obj.kind == NB_SHAPE_MESH) {
		rc = nb_grammar_allow_float(p, 1, &v); /* nimbus always builds the mesh's tree */
	} else if (nb_tok_is_kw(t, "uv_mapping")) {
		if (o->obj.texture)
			return nb_grammar_error(p, t, NB_ERR_PARSE, "uv_mapping must be specified before texture.");
		o->obj.uv_mapping = 1;
	} else if (nb_tok_is_kw(t, "hierarchy")) {
		if (o->obj.kind != NB_SHAPE_BLOB && o->obj.kind != NB_SHAPE_HFIELD)
			return nb_grammar_error(p, t, NB_ERR_PARSE,
						"Keyword 'hierarchy' cannot be used with this object.");
		if ((rc = nb_grammar_allow_float(p, 1, &v)))
			return rc;
		if (o->obj.kind == NB_SHAPE_HFIELD)
			o->obj.u.hfield.hierarchy = v > 0;
		else
			o->obj.u.blob.hierarchy = v > 0;
	} else if (nb_tok_is_kw(t, "split_union")) {
		if (o->obj.kind != NB_SHAPE_UNION)
			return nb_grammar_error(p, t, NB_ERR_PARSE, "split_union found in non-union object.");
		int on;
		if (!(rc = nb_expr_int(p, &on)))
			o->split_union = on != 0;
	} else {
		*hit = 0;
	}
	return rc;
}

static int parse_surface_mod(struct nb_parser *p, const struct nb_token *t, struct nb_grammar_object *o,
			     int *hit)
{
	int fresh, rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "texture")) {
		struct nb_texture *tex;
		if (!(rc = nb_grammar_parse_texture(p, t, &tex)))
			nb_grammar_texture_link(&o->obj.texture, tex);
	} else if (nb_tok_is_kw(t, "pigment")) {
		if (!(rc = ensure_texture(p, o, &fresh)))
			rc = nb_grammar_parse_pigment(p, t, &o->obj.texture->pigment, fresh);
	} else if (nb_tok_is_kw(t, "normal")) {
		if (!(rc = ensure_texture(p, o, &fresh)))
			rc = nb_grammar_parse_normal(p, t, &o->obj.texture->normal);
	} else if (nb_tok_is_kw(t, "finish")) {
		if (!(rc = ensure_texture(p, o, &fresh)))
			rc = nb_grammar_parse_finish(p, t, &o->obj.texture->finish);
	} else if (nb_tok_is_kw(t, "interior_texture")) {
		struct nb_texture *tex;
		if (!(rc = nb_grammar_parse_texture(p, t, &tex)))
			nb_grammar_texture_link(&o->obj.interior_texture, tex);
	} else if (nb_tok_is_kw(t, "interior")) {
		rc = nb_grammar_parse_interior(p, t, &o->obj.interior);
	} else if (nb_grammar_is_color_start(t)) {
		struct nb_color c;
		nb_parser_unget(p, t);
		if (!(rc = nb_expr_color(p, &c)))
			nb_parser_warning(p, t, "Quick color belongs in texture. Color ignored.");
	} else {
		*hit = 0;
	}
	return rc;
}

/* ---- materials ---- */

/* POV-Ray's Parse_Material: `material { [ID] texture {} interior {} transforms }` acting on
 * the texture and interior it is given (an object's own, for `material` in an object):
 * textures go on top as layers, an interior replaces the one so far, and transforms move
 * everything textured so far. */
int nb_grammar_parse_material(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_material *m)
{
	struct nb_token t;
	int rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_parser_next(p, &t)))
		return rc;
	if (t.kind == NB_TOK_IDENT && t.value && t.value->kind == NB_VAL_MATERIAL) {
		const struct nb_grammar_material *src = t.value->ptr;
		if (src->texture) {
			struct nb_texture *tex = nb_grammar_texture_copy(p, src->texture, &rc);
			if (!tex)
				return rc;
			nb_grammar_texture_link(&m->texture, tex);
		}
		if (src->interior && !(m->interior = nb_grammar_interior_copy(p, src->interior, &rc)))
			return rc;
	} else {
		nb_parser_unget(p, &t);
	}
	for (;;) {
		struct nb_transform tr;
		int hit;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}'))
			return NB_OK;
		if ((rc = nb_grammar_transform_mod(p, &t, &tr, &hit)))
			return rc;
		if (hit) {
			if (m->texture && (rc = nb_grammar_texture_transform(p, m->texture, &tr)))
				return rc;
			if (m->interior && (rc = nb_grammar_interior_transform(p, m->interior, &tr)))
				return rc;
			continue;
		}
		if (nb_tok_is_kw(&t, "texture")) {
			struct nb_texture *tex;
			if ((rc = nb_grammar_parse_texture(p, &t, &tex)))
				return rc;
			nb_grammar_texture_link(&m->texture, tex);
		} else if (nb_tok_is_kw(&t, "interior")) {
			if ((rc = nb_grammar_parse_interior(p, &t, &m->interior)))
				return rc;
		} else if (nb_tok_is_kw(&t, "interior_texture")) {
			return nb_grammar_unsupported(p, &t);
		} else {
			return nb_grammar_end_error(p, kw, &t);
		}
	}
}

static int parse_object_material(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_object *o)
{
	struct nb_grammar_material m = {o->obj.texture, o->obj.interior};
	int rc = nb_grammar_parse_material(p, kw, &m);
	o->obj.texture = m.texture;
	o->obj.interior = m.interior;
	return rc;
}

/* Modifiers up to and including the closing '}' of kw's block. */
int nb_grammar_object_mods(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_object *o)
{
	for (;;) {
		struct nb_token t;
		struct nb_transform tr;
		int hit, rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (nb_tok_is_punct(&t, '}')) {
			if (o->obj.interior_texture && !o->obj.texture)
				return nb_grammar_error(p, &t, NB_ERR_PARSE,
							"Interior texture requires an exterior texture.");
			return NB_OK;
		}
		if ((rc = nb_grammar_transform_mod(p, &t, &tr, &hit)))
			return rc;
		if (hit) {
			if ((rc = nb_grammar_object_transform(p, o, &tr)))
				return rc;
			continue;
		}
		if ((rc = parse_surface_mod(p, &t, o, &hit)))
			return rc;
		if (hit)
			continue;
		if ((rc = parse_flag_mod(p, &t, o, &hit)))
			return rc;
		if (hit)
			continue;
		if (nb_tok_is_kw(&t, "inverse")) {
			nb_object_invert(&o->obj);
			continue;
		}
		if ((rc = nb_grammar_clip_mod(p, &t, o, &hit)))
			return rc;
		if (hit)
			continue;
		if (nb_tok_is_kw(&t, "material")) {
			if ((rc = parse_object_material(p, &t, o)))
				return rc;
			continue;
		}
		if (nb_tok_is_kw(&t, "light_source"))
			return nb_grammar_error(p, &t, NB_ERR_PARSE, "Light source must be defined using new syntax.");
		if (nb_grammar_kw_in(&t, modifier_unsupported)) {
			if ((rc = nb_grammar_skip_unsupported(p, &t, nb_tok_is_kw(&t, "cutaway_textures"))))
				return rc;
			continue;
		}
		return nb_grammar_end_error(p, kw, &t);
	}
}

static int item_mods(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_item *it)
{
	return it->light ? nb_grammar_light_mods(p, kw, it->light) : nb_grammar_object_mods(p, kw, it->obj);
}

/* POV-Ray's Parse_Object_Id: any object block may start with an object identifier, which
 * is then copied and modified (whatever the block's keyword). */
int nb_grammar_object_id(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_item *it,
			 int *hit)
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	*hit = 0;
	if (rc)
		return rc;
	if (t.kind != NB_TOK_IDENT || !t.value ||
	    (t.value->kind != NB_VAL_OBJECT && t.value->kind != NB_VAL_LIGHT)) {
		nb_parser_unget(p, &t);
		return NB_OK;
	}
	*hit = 1;
	it->obj = NULL;
	it->light = NULL;
	if (t.value->kind == NB_VAL_LIGHT) {
		if (!(it->light = nb_grammar_light_copy(p, t.value->ptr)))
			return nb_grammar_nomem(p);
	} else if (!(it->obj = nb_grammar_object_copy(p, nb_grammar_object_of(t.value->ptr), &rc))) {
		return rc;
	}
	return item_mods(p, kw, it);
}

/* ---- object { } and what starts an object ---- */

static int parse_object_block(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_item *it,
			      int depth)
{
	struct nb_token t;
	int hit, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_parser_next(p, &t)) || (rc = nb_grammar_parse_item(p, &t, it, &hit, depth + 1)))
		return rc;
	if (!hit)
		return nb_parser_expected(p, &t, "object");
	return item_mods(p, kw, it);
}

static int parse_shape_kw(struct nb_parser *p, const struct nb_token *t, struct nb_grammar_item *out,
			  int *hit, int depth)
{
	int rc = nb_grammar_parse_primitive(p, t, out, hit);
	if (rc || *hit)
		return rc;
	*hit = 1;
	if (nb_tok_is_kw(t, "blob"))
		return nb_grammar_parse_blob(p, t, out);
	if (nb_tok_is_kw(t, "union"))
		return nb_grammar_parse_csg(p, t, NB_SHAPE_UNION, 0, out, depth);
	if (nb_tok_is_kw(t, "composite")) {
		nb_parser_warning(p, t, "Use union instead of composite.");
		return nb_grammar_parse_csg(p, t, NB_SHAPE_UNION, 0, out, depth);
	}
	if (nb_tok_is_kw(t, "merge"))
		return nb_grammar_parse_csg(p, t, NB_SHAPE_MERGE, 0, out, depth);
	if (nb_tok_is_kw(t, "intersection"))
		return nb_grammar_parse_csg(p, t, NB_SHAPE_INTERSECTION, 0, out, depth);
	if (nb_tok_is_kw(t, "difference"))
		return nb_grammar_parse_csg(p, t, NB_SHAPE_INTERSECTION, 1, out, depth);
	if (nb_tok_is_kw(t, "object"))
		return parse_object_block(p, t, out, depth);
	if (nb_tok_is_kw(t, "light_source"))
		return nb_grammar_parse_light_item(p, t, out);
	if (nb_tok_is_kw(t, "light_group"))
		return nb_grammar_parse_light_group(p, t, out, depth);
	*hit = 0;
	return NB_OK;
}

/* Any object POV-Ray's Parse_Object accepts, starting with the consumed token t. *hit = 0
 * when t cannot start an object (the caller puts it back). */
int nb_grammar_parse_item(struct nb_parser *p, const struct nb_token *t, struct nb_grammar_item *out,
			  int *hit, int depth)
{
	int rc;
	out->obj = NULL;
	out->light = NULL;
	if (depth > MAX_DEPTH)
		return nb_grammar_error(p, t, NB_ERR_PARSE, "Objects nested too deeply.");
	if (t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_OBJECT) {
		*hit = 1;
		out->obj = nb_grammar_object_copy(p, nb_grammar_object_of(t->value->ptr), &rc);
		return out->obj ? NB_OK : rc;
	}
	if (t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_LIGHT) {
		*hit = 1;
		return (out->light = nb_grammar_light_copy(p, t->value->ptr)) ? NB_OK : nb_grammar_nomem(p);
	}
	if (nb_grammar_kw_in(t, object_unsupported)) {
		/* --lenient: the object's block is skipped and an empty union stands in. */
		if ((rc = nb_grammar_skip_unsupported(p, t, 0)))
			return rc;
		*hit = 1;
		out->obj = nb_grammar_object_new(p, NB_SHAPE_UNION);
		return out->obj ? NB_OK : nb_grammar_nomem(p);
	}
	return parse_shape_kw(p, t, out, hit, depth);
}
