/* parse_object.c: objects, CSG and object modifiers (POV-Ray's Parse_Object,
 * Parse_Object_Mods, Parse_CSG, Post_Process, Link_To_Frame) and the grammar's entry points
 * (nb_grammar_statement, nb_grammar_declare_value, nb_grammar_finish).
 *
 * Objects are built the way POV-Ray builds them: a transform is pushed at once into the
 * object (a CSG passes it to every child) and into the texture attached so far; a CSG keeps
 * its own texture until the object reaches the top level, where it goes to every child
 * without one (post_process). Declared objects are kept in that unfinished state and deep
 * copied on every use, so later modifiers never reach the declaration.
 */
#include <string.h>

#include "sdl/grammar.h"

/* Bounds the recursion of nested objects and pigments on hostile input. */
#define MAX_DEPTH 500

/* Object keywords of POV-Ray 3.7 that nimbus does not implement yet. */
static const char *const object_unsupported[] = {
	"bicubic_patch", "blob", "cubic", "height_field", "isosurface", "julia_fractal",
	"lathe", "light_group", "mesh", "mesh2", "ovus", "parametric", "poly", "polygon",
	"polynom", "prism", "quadric", "quartic", "smooth_triangle", "sor", "sphere_sweep",
	"superellipsoid", "text", "triangle", NULL
};

/* Scene-level statements of POV-Ray 3.7 that nimbus does not implement yet. */
static const char *const statement_unsupported[] = {
	"default", "fog", "media", "rainbow", "sky_sphere", NULL
};

/* Object modifiers of POV-Ray 3.7 that nimbus does not implement yet. */
static const char *const modifier_unsupported[] = {
	"bounded_by", "clipped_by", "cutaway_textures", "double_illuminate", "interior_texture",
	"material", "normal", "photons", "radiosity", "uv_mapping", NULL
};

/* Declarable values that nimbus does not implement yet. */
static const char *const declare_unsupported[] = {
	"array", "color_map", "colour_map", "density", "density_map", "fog", "function",
	"material", "media", "normal", "normal_map", "pigment_map", "rainbow", "sky_sphere",
	"slope_map", "spline", "texture_map", NULL
};

/* A parsed object statement: an object or a light source (never both). */
struct item {
	struct nb_grammar_object *obj;
	struct nb_light *light;
};

static int parse_item(struct nb_parser *p, const struct nb_token *t, struct item *out, int *hit,
		      int depth);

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

static int push_object(struct nb_parser *p, struct nb_object ***arr, int *n, struct nb_object *o)
{
	struct nb_object **a = grow_array(p, *arr, *n, sizeof *a);
	if (!a)
		return nb_grammar_nomem(p);
	a[(*n)++] = o;
	*arr = a;
	return NB_OK;
}

static int push_light(struct nb_parser *p, struct nb_light ***arr, int *n, struct nb_light *l)
{
	struct nb_light **a = grow_array(p, *arr, *n, sizeof *a);
	if (!a)
		return nb_grammar_nomem(p);
	a[(*n)++] = l;
	*arr = a;
	return NB_OK;
}

static struct nb_grammar_object *gobj(struct nb_object *o)
{
	return (struct nb_grammar_object *)o; /* obj is the first member */
}

static int is_csg(const struct nb_object *o)
{
	return o->kind == NB_SHAPE_UNION || o->kind == NB_SHAPE_MERGE ||
	       o->kind == NB_SHAPE_INTERSECTION;
}

static struct nb_grammar_object *object_new(struct nb_parser *p, enum nb_shape_kind kind)
{
	struct nb_grammar_object *o = nb_arena_alloc(p->arena, sizeof *o);
	if (o) {
		o->obj.kind = kind;
		o->split_union = 1;
	}
	return o;
}

static struct nb_grammar_object *object_copy(struct nb_parser *p, const struct nb_grammar_object *src,
					     int *rc)
{
	struct nb_grammar_object *o = nb_arena_dup(p->arena, src, sizeof *src);
	if (!o)
		goto nomem;
	*rc = NB_OK;
	if (src->obj.texture && !(o->obj.texture = nb_grammar_texture_copy(p, src->obj.texture, rc)))
		return NULL;
	if (src->obj.interior && !(o->obj.interior = nb_grammar_interior_copy(p, src->obj.interior, rc)))
		return NULL;
	if (is_csg(&src->obj)) {
		int n = src->obj.u.csg.n;
		o->obj.u.csg.children = nb_arena_alloc(p->arena, array_cap(n) * sizeof(struct nb_object *));
		if (!o->obj.u.csg.children)
			goto nomem;
		for (int i = 0; i < n; i++) {
			struct nb_grammar_object *c = object_copy(p, gobj(src->obj.u.csg.children[i]), rc);
			if (!c)
				return NULL;
			o->obj.u.csg.children[i] = &c->obj;
		}
	}
	if (src->n_lights) {
		o->lights = nb_arena_alloc(p->arena, array_cap(src->n_lights) * sizeof *o->lights);
		if (!o->lights)
			goto nomem;
		for (int i = 0; i < src->n_lights; i++)
			if (!(o->lights[i] = nb_grammar_light_copy(p, src->lights[i])))
				goto nomem;
	}
	return o;
nomem:
	*rc = nb_grammar_nomem(p);
	return NULL;
}

/* POV-Ray's Transform_Object: a CSG passes the transform to its children; every object
 * passes it to the texture it has so far. */
static int object_transform(struct nb_parser *p, struct nb_grammar_object *o, const struct nb_transform *t)
{
	int rc;
	if (is_csg(&o->obj)) {
		for (int i = 0; i < o->obj.u.csg.n; i++)
			if ((rc = object_transform(p, gobj(o->obj.u.csg.children[i]), t)))
				return rc;
		for (int i = 0; i < o->n_lights; i++)
			nb_grammar_light_transform(o->lights[i], t);
	} else if (!(o->obj.trans = nb_grammar_compose(p, o->obj.trans, t))) {
		return nb_grammar_nomem(p);
	}
	return o->obj.texture ? nb_grammar_texture_transform(p, o->obj.texture, t) : NB_OK;
}

/* POV-Ray inverts a CSG by De Morgan: every child is inverted, a union (or merge) becomes
 * an intersection and an intersection a merge. The node's own flag stays clear, so that
 * inside tests follow from the children alone. */
static void object_invert(struct nb_grammar_object *o)
{
	if (!is_csg(&o->obj)) {
		o->obj.inverse = !o->obj.inverse;
		return;
	}
	for (int i = 0; i < o->obj.u.csg.n; i++)
		object_invert(gobj(o->obj.u.csg.children[i]));
	o->obj.kind = o->obj.kind == NB_SHAPE_INTERSECTION ? NB_SHAPE_MERGE : NB_SHAPE_INTERSECTION;
}

/* POV-Ray's Set_CSG_Children_Flag for `hollow`: children that did not set it themselves
 * take the CSG's value; CSG children pass it on without taking it. */
static void set_children_hollow(struct nb_grammar_object *o, int hollow)
{
	for (int i = 0; i < o->obj.u.csg.n; i++) {
		struct nb_grammar_object *c = gobj(o->obj.u.csg.children[i]);
		if (c->hollow_set)
			continue;
		if (is_csg(&c->obj))
			set_children_hollow(c, hollow);
		else
			c->obj.hollow = hollow;
	}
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

static int parse_flag_mod(struct nb_parser *p, const struct nb_token *t, struct nb_grammar_object *o,
			  int *hit)
{
	double v;
	int rc = NB_OK;
	*hit = 1;
	if (nb_tok_is_kw(t, "hollow")) {
		if ((rc = nb_grammar_allow_float(p, 1, &v)))
			return rc;
		o->obj.hollow = v > 0;
		o->hollow_set = 1;
		if (is_csg(&o->obj))
			set_children_hollow(o, o->obj.hollow);
	} else if (nb_tok_is_kw(t, "no_shadow")) {
		o->obj.no_shadow = 1; /* takes no boolean in POV-Ray */
	} else if (nb_tok_is_kw(t, "no_image") || nb_tok_is_kw(t, "no_reflection")) {
		/* The renderer does not honour these flags yet: refuse rather than ignore them. */
		if (!(rc = nb_grammar_allow_float(p, 1, &v)) && v > 0)
			rc = nb_grammar_unsupported(p, t);
	} else if (nb_tok_is_kw(t, "no_radiosity")) {
		rc = nb_grammar_allow_float(p, 1, &v); /* no radiosity in nimbus: nothing to skip */
	} else if (nb_tok_is_kw(t, "sturm")) {
		if (o->obj.kind != NB_SHAPE_TORUS)
			return nb_grammar_error(p, t, NB_ERR_PARSE,
						"Keyword 'sturm' cannot be used with this object.");
		if (!(rc = nb_grammar_allow_float(p, 1, &v)))
			o->obj.u.torus.sturm = v > 0;
	} else if (nb_tok_is_kw(t, "hierarchy")) {
		return nb_grammar_error(p, t, NB_ERR_PARSE,
					"Keyword 'hierarchy' cannot be used with this object.");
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
	} else if (nb_tok_is_kw(t, "finish")) {
		if (!(rc = ensure_texture(p, o, &fresh)))
			rc = nb_grammar_parse_finish(p, t, &o->obj.texture->finish);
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

/* Modifiers up to and including the closing '}' of kw's block. */
static int parse_object_mods(struct nb_parser *p, const struct nb_token *kw, struct nb_grammar_object *o)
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
			if ((rc = object_transform(p, o, &tr)))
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
			object_invert(o);
			continue;
		}
		if (nb_tok_is_kw(&t, "light_source"))
			return nb_grammar_error(p, &t, NB_ERR_PARSE, "Light source must be defined using new syntax.");
		if (nb_grammar_kw_in(&t, modifier_unsupported))
			return nb_grammar_unsupported(p, &t);
		return nb_grammar_end_error(p, kw, &t);
	}
}

/* Modifiers of a light source used as an object (`object { L ... }`): only transforms
 * change a light; the rest of POV-Ray's object modifiers do nothing useful on one. */
static int parse_light_mods(struct nb_parser *p, const struct nb_token *kw, struct nb_light *l)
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
		if (!hit)
			return nb_grammar_end_error(p, kw, &t);
		nb_grammar_light_transform(l, &tr);
	}
}

static int item_mods(struct nb_parser *p, const struct nb_token *kw, struct item *it)
{
	return it->light ? parse_light_mods(p, kw, it->light) : parse_object_mods(p, kw, it->obj);
}

/* POV-Ray's Parse_Object_Id: any object block may start with an object identifier, which
 * is then copied and modified (whatever the block's keyword). */
static int parse_object_id(struct nb_parser *p, const struct nb_token *kw, struct item *it, int *hit)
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
	} else if (!(it->obj = object_copy(p, gobj(t.value->ptr), &rc))) {
		return rc;
	}
	return item_mods(p, kw, it);
}

/* ---- primitives ---- */

static int parse_open(struct nb_parser *p, int *open)
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	if (rc == NB_OK) {
		if (nb_tok_is_kw(&t, "open"))
			*open = 1;
		else
			nb_parser_unget(p, &t);
	}
	return rc;
}

static int sphere_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	int rc = nb_expr_vector(p, &o->u.sphere.center);
	if (!rc && !(rc = nb_grammar_comma(p)))
		rc = nb_expr_float(p, &o->u.sphere.radius);
	return rc;
}

static int box_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	nb_vec3 a, b;
	int rc = nb_expr_vector(p, &a);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &b)))
		return rc;
	o->u.box.lo = nb_v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
	o->u.box.hi = nb_v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
	return NB_OK;
}

static int plane_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	nb_vec3 n;
	int rc = nb_expr_vector(p, &n);
	if (rc || (rc = nb_grammar_comma(p)))
		return rc;
	double len = nb_v3_len(n);
	if (len < NB_GRAMMAR_EPSILON)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Degenerate plane normal.");
	/* POV-Ray normalises the normal but keeps the distance as written. */
	o->u.plane.normal = nb_v3_scale(n, 1.0 / len);
	return nb_expr_float(p, &o->u.plane.distance);
}

static int cylinder_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	int rc = nb_expr_vector(p, &o->u.cylinder.base);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &o->u.cylinder.cap)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &o->u.cylinder.radius)) ||
	    (rc = parse_open(p, &o->u.cylinder.open)))
		return rc;
	if (nb_v3_len(nb_v3_sub(o->u.cylinder.cap, o->u.cylinder.base)) < NB_GRAMMAR_EPSILON)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Degenerate cylinder, base point = apex point.");
	return NB_OK;
}

/* POV-Ray's Compute_Cone_Data turns a cone whose radii (nearly) agree into a cylinder. */
static int cone_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	nb_vec3 a, b;
	double ra, rb;
	int open = 0;
	int rc = nb_expr_vector(p, &a);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &ra)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &b)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_float(p, &rb)) || (rc = parse_open(p, &open)))
		return rc;
	if (nb_v3_len(nb_v3_sub(b, a)) < NB_GRAMMAR_EPSILON)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Degenerate cone/cylinder.");
	double big = fmax(ra, rb), small = fmin(ra, rb);
	if (fabs(ra - rb) < NB_GRAMMAR_EPSILON || (big - small) * (big - small) / big < NB_GRAMMAR_EPSILON) {
		o->kind = NB_SHAPE_CYLINDER;
		o->u.cylinder.base = a;
		o->u.cylinder.cap = b;
		o->u.cylinder.radius = fabs(ra - rb) < NB_GRAMMAR_EPSILON ? ra : big;
		o->u.cylinder.open = open;
		return NB_OK;
	}
	o->u.cone.base = a;
	o->u.cone.base_radius = ra;
	o->u.cone.cap = b;
	o->u.cone.cap_radius = rb;
	o->u.cone.open = open;
	return NB_OK;
}

static int disc_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	int yes, rc = nb_expr_vector(p, &o->u.disc.center);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &o->u.disc.normal)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &o->u.disc.radius)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_grammar_peek_float(p, &yes)))
		return rc;
	o->u.disc.normal = nb_v3_norm(o->u.disc.normal);
	return yes ? nb_expr_float(p, &o->u.disc.hole_radius) : NB_OK;
}

static int torus_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	/* Stored as written: POV-Ray 3.7.0 accepts negative radii without comment. */
	int rc = nb_expr_float(p, &o->u.torus.major);
	if (!rc && !(rc = nb_grammar_comma(p)))
		rc = nb_expr_float(p, &o->u.torus.minor);
	return rc;
}

typedef int (*params_fn)(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o);

static int parse_primitive(struct nb_parser *p, const struct nb_token *kw, enum nb_shape_kind kind,
			   params_fn params, struct item *it)
{
	struct nb_grammar_object *o;
	int hit, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = parse_object_id(p, kw, it, &hit)) || hit)
		return rc;
	if (!(o = object_new(p, kind)))
		return nb_grammar_nomem(p);
	if ((rc = params(p, kw, &o->obj)) || (rc = parse_object_mods(p, kw, o)))
		return rc;
	it->obj = o;
	it->light = NULL;
	return NB_OK;
}

/* ---- CSG, object { }, light_source ---- */

static int csg_add(struct nb_parser *p, struct nb_grammar_object *csg, struct nb_grammar_object *child)
{
	int rc = push_object(p, &csg->obj.u.csg.children, &csg->obj.u.csg.n, &child->obj);
	/* Lights deeper down move up so the outermost object carries them all. */
	for (int i = 0; rc == NB_OK && i < child->n_lights; i++)
		rc = push_light(p, &csg->lights, &csg->n_lights, child->lights[i]);
	child->lights = NULL;
	child->n_lights = 0;
	return rc;
}

static int parse_csg(struct nb_parser *p, const struct nb_token *kw, enum nb_shape_kind kind, int difference,
		     struct item *it, int depth)
{
	struct nb_grammar_object *o;
	int hit, count = 0, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = parse_object_id(p, kw, it, &hit)) || hit)
		return rc;
	if (!(o = object_new(p, kind)))
		return nb_grammar_nomem(p);
	for (;;) {
		struct nb_token t;
		struct item child;
		if ((rc = nb_parser_next(p, &t)) || (rc = parse_item(p, &t, &child, &hit, depth + 1)))
			return rc;
		if (!hit) {
			nb_parser_unget(p, &t);
			break;
		}
		count++; /* light sources count too, as in POV-Ray */
		if (child.light) {
			rc = push_light(p, &o->lights, &o->n_lights, child.light);
		} else {
			if (difference && count > 1)
				object_invert(child.obj);
			rc = csg_add(p, o, child.obj);
		}
		if (rc)
			return rc;
	}
	if (count < 2)
		nb_parser_warning(p, kw, "Should have at least 2 objects in csg.");
	if ((rc = parse_object_mods(p, kw, o)))
		return rc;
	it->obj = o;
	it->light = NULL;
	return NB_OK;
}

static int parse_object_block(struct nb_parser *p, const struct nb_token *kw, struct item *it, int depth)
{
	struct nb_token t;
	int hit, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_parser_next(p, &t)) || (rc = parse_item(p, &t, it, &hit, depth + 1)))
		return rc;
	if (!hit)
		return nb_parser_expected(p, &t, "object");
	return item_mods(p, kw, it);
}

static int parse_light_item(struct nb_parser *p, const struct nb_token *kw, struct item *it)
{
	int hit, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = parse_object_id(p, kw, it, &hit)) || hit)
		return rc;
	it->obj = NULL;
	return nb_grammar_parse_light_body(p, kw, &it->light);
}

static int parse_shape_kw(struct nb_parser *p, const struct nb_token *t, struct item *out, int *hit,
			  int depth)
{
	static const struct { const char *kw; enum nb_shape_kind kind; params_fn fn; } prims[] = {
		{ "sphere", NB_SHAPE_SPHERE, sphere_params },
		{ "box", NB_SHAPE_BOX, box_params },
		{ "plane", NB_SHAPE_PLANE, plane_params },
		{ "cylinder", NB_SHAPE_CYLINDER, cylinder_params },
		{ "cone", NB_SHAPE_CONE, cone_params },
		{ "disc", NB_SHAPE_DISC, disc_params },
		{ "torus", NB_SHAPE_TORUS, torus_params },
	};
	*hit = 1;
	for (size_t i = 0; i < sizeof prims / sizeof prims[0]; i++)
		if (nb_tok_is_kw(t, prims[i].kw))
			return parse_primitive(p, t, prims[i].kind, prims[i].fn, out);
	if (nb_tok_is_kw(t, "union"))
		return parse_csg(p, t, NB_SHAPE_UNION, 0, out, depth);
	if (nb_tok_is_kw(t, "composite")) {
		nb_parser_warning(p, t, "Use union instead of composite.");
		return parse_csg(p, t, NB_SHAPE_UNION, 0, out, depth);
	}
	if (nb_tok_is_kw(t, "merge"))
		return parse_csg(p, t, NB_SHAPE_MERGE, 0, out, depth);
	if (nb_tok_is_kw(t, "intersection"))
		return parse_csg(p, t, NB_SHAPE_INTERSECTION, 0, out, depth);
	if (nb_tok_is_kw(t, "difference"))
		return parse_csg(p, t, NB_SHAPE_INTERSECTION, 1, out, depth);
	if (nb_tok_is_kw(t, "object"))
		return parse_object_block(p, t, out, depth);
	if (nb_tok_is_kw(t, "light_source"))
		return parse_light_item(p, t, out);
	*hit = 0;
	return NB_OK;
}

/* Any object POV-Ray's Parse_Object accepts, starting with the consumed token t. *hit = 0
 * when t cannot start an object (the caller puts it back). */
static int parse_item(struct nb_parser *p, const struct nb_token *t, struct item *out, int *hit,
		      int depth)
{
	int rc;
	out->obj = NULL;
	out->light = NULL;
	if (depth > MAX_DEPTH)
		return nb_grammar_error(p, t, NB_ERR_PARSE, "Objects nested too deeply.");
	if (t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_OBJECT) {
		*hit = 1;
		return (out->obj = object_copy(p, gobj(t->value->ptr), &rc)) ? NB_OK : rc;
	}
	if (t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_LIGHT) {
		*hit = 1;
		return (out->light = nb_grammar_light_copy(p, t->value->ptr)) ? NB_OK : nb_grammar_nomem(p);
	}
	if (nb_grammar_kw_in(t, object_unsupported))
		return nb_grammar_unsupported(p, t);
	return parse_shape_kw(p, t, out, hit, depth);
}

/* ---- reaching the scene ---- */

/* POV-Ray's Post_Process: children inherit the texture, interior and ray flags of their
 * CSG when they have none of their own. */
static void post_process(struct nb_grammar_object *o, const struct nb_grammar_object *parent)
{
	struct nb_object *ob = &o->obj;
	if (parent) {
		if (!ob->texture)
			ob->texture = parent->obj.texture;
		if (!ob->interior)
			ob->interior = parent->obj.interior;
		ob->no_shadow |= parent->obj.no_shadow;
		ob->no_image |= parent->obj.no_image;
		ob->no_reflection |= parent->obj.no_reflection;
	}
	if (ob->interior && ob->interior->ior == 0)
		ob->interior->ior = 1; /* the atmosphere's index */
	if (is_csg(ob))
		for (int i = 0; i < ob->u.csg.n; i++)
			post_process(gobj(ob->u.csg.children[i]), o);
}

/* POV-Ray's Link_To_Frame: a top-level union is replaced by its children (recursively)
 * unless `split_union off`; a union left whole casts no shadow when no child does. */
static int link_object(struct nb_parser *p, struct nb_grammar_object *o)
{
	struct nb_object *ob = &o->obj;
	if (ob->kind == NB_SHAPE_UNION) {
		int all_no_shadow = 1;
		for (int i = 0; i < ob->u.csg.n; i++)
			all_no_shadow &= ob->u.csg.children[i]->no_shadow != 0;
		if (all_no_shadow)
			ob->no_shadow = 1;
		if (o->split_union) {
			for (int i = 0; i < ob->u.csg.n; i++) {
				int rc = link_object(p, gobj(ob->u.csg.children[i]));
				if (rc)
					return rc;
			}
			return NB_OK;
		}
	}
	if (is_csg(ob) && ob->u.csg.n == 0)
		return NB_OK; /* nothing to render */
	return push_object(p, &p->scene->objects, &p->scene->n_objects, ob);
}

static int add_item(struct nb_parser *p, struct item *it)
{
	struct nb_scene *s = p->scene;
	int rc = NB_OK;
	if (it->light)
		return push_light(p, &s->lights, &s->n_lights, it->light);
	post_process(it->obj, NULL);
	for (int i = 0; rc == NB_OK && i < it->obj->n_lights; i++)
		rc = push_light(p, &s->lights, &s->n_lights, it->obj->lights[i]);
	return rc ? rc : link_object(p, it->obj);
}

/* ---- entry points ---- */

struct nb_grammar_state *nb_grammar_state_of(struct nb_parser *p)
{
	if (!p->grammar)
		p->grammar = nb_arena_alloc(p->arena, sizeof(struct nb_grammar_state));
	return p->grammar;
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
	nb_grammar_camera_default(&c);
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
	struct item it;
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
	if (nb_grammar_kw_in(t, statement_unsupported))
		return nb_grammar_unsupported(p, t);
	if ((rc = parse_item(p, t, &it, &hit, 0)))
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
		nb_grammar_camera_default(c);
		rc = nb_grammar_parse_camera(p, t, c);
		out->ptr = c;
	} else if (nb_tok_is_kw(t, "transform")) {
		struct nb_transform *tr = nb_arena_alloc(p->arena, sizeof *tr);
		out->kind = NB_VAL_TRANSFORM;
		if (!tr)
			return nb_grammar_nomem(p);
		rc = nb_grammar_parse_transform(p, t, tr);
		out->ptr = tr;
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

/* `#declare B = A` copies A, whatever kind of scene value it holds. */
static int declare_copy(struct nb_parser *p, const struct nb_value *v, struct nb_value *out, int *hit)
{
	int rc = NB_OK;
	*hit = 1;
	out->kind = v->kind;
	switch (v->kind) {
	case NB_VAL_OBJECT: {
		struct nb_grammar_object *o = object_copy(p, gobj(v->ptr), &rc);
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
	default: *hit = 0; return NB_OK;
	}
	if (rc)
		return rc;
	return out->ptr ? NB_OK : nb_grammar_nomem(p);
}

int nb_grammar_declare_value(struct nb_parser *p, const struct nb_token *t, struct nb_value *out)
{
	struct item it;
	int hit, rc;

	memset(out, 0, sizeof *out);
	if (t->kind == NB_TOK_IDENT && t->value) {
		if ((rc = declare_copy(p, t->value, out, &hit)) || hit)
			return rc;
	}
	if ((rc = declare_keyword(p, t, out, &hit)) || hit)
		return rc;
	if ((rc = parse_item(p, t, &it, &hit, 0)))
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
	if (p->scene->n_objects == 0 && p->scene->n_lights == 0)
		nb_parser_warning(p, NULL, "No objects in scene.");
	return NB_OK;
}
