/* build.c: building a scene in C (the builder half of nimbus/scene.h): camera, lights,
 * shapes and CSG, surfaces, containers with media, background. It makes the same plain
 * structures the grammar makes, through the same rules where POV-Ray has them
 * (scene/object.c, scene/camera.c), so a scene built here renders as the same scene
 * written in the scene language does. */
#include "scene/scene.h"

#include <string.h>

#include "core/error.h"
#include "math/transform.h"
#include "scene/camera.h"

/* POV-Ray's EPSILON for degenerate shapes. */
#define BUILD_EPSILON 1e-10

/* Appends p to an arena array of pointers, copying it one longer (arrays stay short). */
static int push(struct nb_scene *s, void ***arr, int *n, void *p)
{
	void **a = nb_arena_alloc(&s->arena, (size_t)(*n + 1) * sizeof *a);
	if (!a)
		return NB_ERR_NOMEM;
	if (*n)
		memcpy(a, *arr, (size_t)*n * sizeof *a);
	a[(*n)++] = p;
	*arr = a;
	return NB_OK;
}

/* Every change to a scene asks for nb_scene_prepare again before it is rendered. */
static struct nb_scene *changed(struct nb_scene *s)
{
	s->prepared = 0;
	return s;
}

static int nomem(struct nb_error *err)
{
	return nb_error_set(err, NB_ERR_NOMEM, "out of memory building the scene");
}

struct nb_density_pool *nb_scene_density_pool(struct nb_scene *scene)
{
	if (!scene->density_pool)
		scene->density_pool = nb_density_pool_new();
	return scene->density_pool;
}

/* ---- camera, background, settings ---- */

void nb_camera_desc_init(struct nb_camera_desc *c)
{
	*c = (struct nb_camera_desc){0};
	c->kind = NB_CAMERA_PERSPECTIVE;
	c->look_at = nb_v3(0, 0, 1);
	c->sky = nb_v3(0, 1, 0);
	c->aspect = 1.33;
}

int nb_scene_set_camera(struct nb_scene *scene, const struct nb_camera_desc *c,
			struct nb_error *err)
{
	if (c->kind != NB_CAMERA_PERSPECTIVE && c->kind != NB_CAMERA_ORTHOGRAPHIC)
		return nb_error_set(err, NB_ERR_INVALID, "unknown camera kind %d", (int)c->kind);
	if (!(c->angle >= 0 && c->angle < 180))
		return nb_error_set(err, NB_ERR_INVALID, "camera angle %g: 0 (the default) or "
				    "between 0 and 180 degrees expected", c->angle);
	if (!(c->aspect > 0))
		return nb_error_set(err, NB_ERR_INVALID, "camera aspect %g: positive expected",
				    c->aspect);
	/* The scene language's order: right, angle, look_at, then the orthographic resize
	 * (parse_camera.c's camera_modern). */
	struct nb_camera cam;
	int degenerate;
	nb_camera_default(&cam);
	cam.kind = c->kind;
	cam.location = c->location;
	cam.right = nb_v3(c->aspect, 0, 0);
	if (c->angle > 0 && c->kind == NB_CAMERA_PERSPECTIVE)
		nb_camera_angle(&cam, c->angle);
	if (nb_camera_look_at(&cam, c->sky, c->look_at, &degenerate) != NB_OK)
		return nb_error_set(err, NB_ERR_INVALID, "camera location and look_at point must "
				    "be different");
	if (c->kind == NB_CAMERA_ORTHOGRAPHIC)
		nb_camera_ortho_resize(&cam, c->look_at);
	changed(scene)->camera = cam;
	return NB_OK;
}

void nb_scene_set_background(struct nb_scene *scene, struct nb_color c)
{
	changed(scene);
	scene->background = c;
}

void nb_scene_set_ambient_light(struct nb_scene *scene, struct nb_rgb c)
{
	changed(scene);
	scene->global.ambient_light = c;
}

/* ---- lights ---- */

void nb_light_desc_init(struct nb_light_desc *l, enum nb_light_kind kind)
{
	*l = (struct nb_light_desc){0};
	l->kind = kind;
	l->point_at = nb_v3(0, 0, 1);
	l->color = nb_rgb_make(1, 1, 1);
	if (kind == NB_LIGHT_SPOT) {
		l->radius = 30;
		l->falloff = 45;
	} else if (kind == NB_LIGHT_CYLINDER) {
		l->radius = 0.75;
		l->falloff = 1;
	}
	l->media_interaction = 1;
	l->axis1 = nb_v3(0, 0, 1);
	l->axis2 = nb_v3(0, 1, 0);
	l->adaptive = 100;
}

int nb_scene_add_light(struct nb_scene *scene, const struct nb_light_desc *d,
		       struct nb_error *err)
{
	if (d->kind < NB_LIGHT_POINT || d->kind > NB_LIGHT_CYLINDER)
		return nb_error_set(err, NB_ERR_INVALID, "unknown light kind %d", (int)d->kind);
	if (d->shadowless && d->kind != NB_LIGHT_POINT)
		return nb_error_set(err, NB_ERR_INVALID, "a shadowless light is a point light in "
				    "POV-Ray (it replaces spotlight, cylinder and parallel)");
	if (d->size1 < 0 || d->size2 < 0 || (d->size1 > 0) != (d->size2 > 0))
		return nb_error_set(err, NB_ERR_INVALID, "area light sizes %d x %d: both 0 (a point "
				    "light) or both at least 1 expected", d->size1, d->size2);
	if (d->circular && d->size1 > 0 && (d->size1 <= 1 || d->size2 <= 1))
		return nb_error_set(err, NB_ERR_INVALID, "a circular area light needs more than 1 "
				    "point per axis");
	struct nb_light *l = nb_arena_alloc(&scene->arena, sizeof *l);
	if (!l)
		return nomem(err);
	l->kind = d->kind;
	l->location = d->location;
	l->point_at = d->point_at;
	l->color = d->color;
	l->radius = d->radius;
	l->falloff = d->falloff;
	l->tightness = d->tightness;
	l->parallel = d->kind == NB_LIGHT_CYLINDER; /* a cylinder light is always parallel */
	l->shadowless = d->shadowless != 0;
	l->fade_distance = d->fade_distance;
	l->fade_power = d->fade_power;
	l->media_interaction = d->media_interaction != 0;
	l->media_attenuation = d->media_attenuation != 0;
	l->area = d->size1 > 0;
	l->axis1 = d->axis1;
	l->axis2 = d->axis2;
	l->size1 = d->size1;
	l->size2 = d->size2;
	l->adaptive = d->adaptive;
	l->circular = d->circular != 0;
	l->orient = d->orient != 0;
	nb_transform_identity(&l->looks_like_trans);
	nb_transform_identity(&l->projected_through_trans);
	if (push(changed(scene), (void ***)&scene->lights, &scene->n_lights, l))
		return nomem(err);
	return NB_OK;
}

/* ---- shapes ---- */

static struct nb_object *object_new(struct nb_scene *scene, enum nb_shape_kind kind,
				    struct nb_error *err)
{
	struct nb_object *o = nb_arena_alloc(&scene->arena, sizeof *o);
	if (!o) {
		nomem(err);
		return NULL;
	}
	o->kind = kind;
	o->scene = changed(scene);
	return o;
}

static struct nb_object *degenerate(struct nb_error *err, const char *what)
{
	nb_error_set(err, NB_ERR_INVALID, "degenerate %s", what);
	return NULL;
}

struct nb_object *nb_object_sphere(struct nb_scene *scene, nb_vec3 center, double radius,
				   struct nb_error *err)
{
	if (!(radius > 0))
		return degenerate(err, "sphere: the radius must be positive");
	struct nb_object *o = object_new(scene, NB_SHAPE_SPHERE, err);
	if (o) {
		o->u.sphere.center = center;
		o->u.sphere.radius = radius;
	}
	return o;
}

struct nb_object *nb_object_box(struct nb_scene *scene, nb_vec3 a, nb_vec3 b,
				struct nb_error *err)
{
	struct nb_object *o = object_new(scene, NB_SHAPE_BOX, err);
	if (o) {
		o->u.box.lo = nb_v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
		o->u.box.hi = nb_v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
	}
	return o;
}

struct nb_object *nb_object_plane(struct nb_scene *scene, nb_vec3 normal, double distance,
				  struct nb_error *err)
{
	double len = nb_v3_len(normal);
	if (!(len >= BUILD_EPSILON))
		return degenerate(err, "plane normal");
	struct nb_object *o = object_new(scene, NB_SHAPE_PLANE, err);
	if (o) {
		o->u.plane.normal = nb_v3_scale(normal, 1.0 / len);
		o->u.plane.distance = distance;
	}
	return o;
}

struct nb_object *nb_object_cylinder(struct nb_scene *scene, nb_vec3 base, nb_vec3 cap,
				     double radius, int open, struct nb_error *err)
{
	if (!(nb_v3_len(nb_v3_sub(cap, base)) >= BUILD_EPSILON))
		return degenerate(err, "cylinder: base point = cap point");
	if (!(radius > 0))
		return degenerate(err, "cylinder: the radius must be positive");
	struct nb_object *o = object_new(scene, NB_SHAPE_CYLINDER, err);
	if (o) {
		o->u.cylinder.base = base;
		o->u.cylinder.cap = cap;
		o->u.cylinder.radius = radius;
		o->u.cylinder.open = open != 0;
	}
	return o;
}

/* POV-Ray's Compute_Cone_Data turns a cone whose radii (nearly) agree into a cylinder, as
 * the grammar does (parse_primitive.c). */
struct nb_object *nb_object_cone(struct nb_scene *scene, nb_vec3 base, double base_radius,
				 nb_vec3 cap, double cap_radius, int open, struct nb_error *err)
{
	if (!(nb_v3_len(nb_v3_sub(cap, base)) >= BUILD_EPSILON))
		return degenerate(err, "cone: base point = cap point");
	if (!(base_radius >= 0 && cap_radius >= 0 && base_radius + cap_radius > 0))
		return degenerate(err, "cone: radii must not be negative, nor both 0");
	double big = fmax(base_radius, cap_radius), small = fmin(base_radius, cap_radius);
	if (fabs(base_radius - cap_radius) < BUILD_EPSILON ||
	    (big - small) * (big - small) / big < BUILD_EPSILON) {
		struct nb_object *o = nb_object_cylinder(scene, base, cap,
							 fabs(base_radius - cap_radius) < BUILD_EPSILON
								 ? base_radius : big,
							 open, err);
		return o;
	}
	struct nb_object *o = object_new(scene, NB_SHAPE_CONE, err);
	if (o) {
		o->u.cone.base = base;
		o->u.cone.base_radius = base_radius;
		o->u.cone.cap = cap;
		o->u.cone.cap_radius = cap_radius;
		o->u.cone.open = open != 0;
	}
	return o;
}

struct nb_object *nb_object_disc(struct nb_scene *scene, nb_vec3 center, nb_vec3 normal,
				 double radius, double hole_radius, struct nb_error *err)
{
	if (!(nb_v3_len(normal) >= BUILD_EPSILON))
		return degenerate(err, "disc normal");
	if (!(radius > 0) || !(hole_radius >= 0))
		return degenerate(err, "disc: the radius must be positive, the hole's not negative");
	struct nb_object *o = object_new(scene, NB_SHAPE_DISC, err);
	if (o) {
		o->u.disc.center = center;
		o->u.disc.normal = nb_v3_norm(normal);
		o->u.disc.radius = radius;
		o->u.disc.hole_radius = hole_radius;
	}
	return o;
}

struct nb_object *nb_object_torus(struct nb_scene *scene, double major, double minor,
				  struct nb_error *err)
{
	if (!(minor > 0) || !(major > 0))
		return degenerate(err, "torus: both radii must be positive");
	struct nb_object *o = object_new(scene, NB_SHAPE_TORUS, err);
	if (o) {
		o->u.torus.major = major;
		o->u.torus.minor = minor;
	}
	return o;
}

struct nb_object *nb_object_csg(struct nb_scene *scene, enum nb_csg_kind kind,
				struct nb_object *const *children, int n, struct nb_error *err)
{
	static const enum nb_shape_kind shapes[] = {NB_SHAPE_UNION, NB_SHAPE_MERGE,
						    NB_SHAPE_INTERSECTION, NB_SHAPE_INTERSECTION};
	if (kind < NB_CSG_UNION || kind > NB_CSG_DIFFERENCE) {
		nb_error_set(err, NB_ERR_INVALID, "unknown CSG kind %d", (int)kind);
		return NULL;
	}
	if (n < 1 || !children) {
		nb_error_set(err, NB_ERR_INVALID, "a CSG needs at least one child");
		return NULL;
	}
	for (int i = 0; i < n; i++) {
		if (!children[i] || children[i]->scene != scene || children[i]->placed) {
			nb_error_set(err, NB_ERR_INVALID, "CSG child %d is %s", i,
				     !children[i] ? "NULL" : children[i]->scene != scene
				     ? "of another scene" : "already placed");
			return NULL;
		}
		for (int j = 0; j < i; j++)
			if (children[j] == children[i]) {
				nb_error_set(err, NB_ERR_INVALID, "CSG child %d is child %d again", i, j);
				return NULL;
			}
	}
	struct nb_object *o = object_new(scene, shapes[kind], err);
	struct nb_object **c = o ? nb_arena_alloc(&scene->arena, (size_t)n * sizeof *c) : NULL;
	if (!c) {
		nomem(err);
		return NULL;
	}
	for (int i = 0; i < n; i++) {
		c[i] = children[i];
		c[i]->placed = 1;
		/* A difference is the intersection of the first with the others inverted. */
		if (kind == NB_CSG_DIFFERENCE && i > 0)
			nb_object_invert(c[i]);
	}
	o->u.csg.children = c;
	o->u.csg.n = n;
	return o;
}

int nb_object_transform(struct nb_object *obj, const struct nb_transform *t,
			struct nb_error *err)
{
	changed(obj->scene);
	if (nb_object_move(obj, t, NULL, NULL) != NB_OK)
		return nomem(err);
	return NB_OK;
}

/* ---- surfaces ---- */

/* The object's own texture, made from the scene's default texture the first time (POV-Ray's
 * default: black, opaque, the default finish). */
static struct nb_texture *own_texture(struct nb_object *obj)
{
	struct nb_scene *s = changed(obj->scene);
	if (obj->texture)
		return obj->texture;
	struct nb_texture *t = nb_arena_dup(&s->arena, s->default_texture, sizeof *t);
	struct nb_pigment *p = t ? nb_arena_dup(&s->arena, t->pigment, sizeof *p) : NULL;
	struct nb_finish *f = p ? nb_arena_dup(&s->arena, t->finish, sizeof *f) : NULL;
	if (!f)
		return NULL;
	t->pigment = p;
	t->finish = f;
	t->next = NULL;
	return obj->texture = t;
}

int nb_object_set_color(struct nb_object *obj, struct nb_color c, struct nb_error *err)
{
	struct nb_texture *t = own_texture(obj);
	if (!t)
		return nomem(err);
	*t->pigment = (struct nb_pigment){.kind = NB_PIGMENT_SOLID, .color = c};
	return NB_OK;
}

int nb_object_set_pigment(struct nb_object *obj, const struct nb_pattern *pat,
			  const struct nb_color_entry *map, int n, struct nb_error *err)
{
	if (!pat || n < 0 || (n > 0 && !map))
		return nb_error_set(err, NB_ERR_INVALID, "a pattern pigment needs a pattern and "
				    "n >= 0 map entries");
	struct nb_scene *s = obj->scene;
	struct nb_map *m = NULL;
	if (n > 0) {
		m = nb_arena_alloc(&s->arena, sizeof *m);
		struct nb_map_entry *e = m ? nb_arena_alloc(&s->arena, (size_t)n * sizeof *e) : NULL;
		if (!e)
			return nomem(err);
		for (int i = 0; i < n; i++)
			e[i] = (struct nb_map_entry){.value = (float)map[i].value, .color = map[i].color};
		*m = (struct nb_map){.kind = NB_MAP_COLOR, .n = n, .entries = e};
	}
	struct nb_texture *t = own_texture(obj);
	if (!t)
		return nomem(err);
	*t->pigment = (struct nb_pigment){.kind = NB_PIGMENT_PATTERN, .pattern = *pat, .map = m};
	return NB_OK;
}

int nb_object_set_finish(struct nb_object *obj, const struct nb_finish *f, struct nb_error *err)
{
	struct nb_texture *t = own_texture(obj);
	if (!t)
		return nomem(err);
	*t->finish = *f;
	return NB_OK;
}

void nb_object_set_no_shadow(struct nb_object *obj, int on)
{
	changed(obj->scene);
	obj->no_shadow = on != 0;
}

/* ---- interiors and media ---- */

static struct nb_interior *own_interior(struct nb_object *obj)
{
	changed(obj->scene);
	if (!obj->interior && (obj->interior = nb_arena_alloc(&obj->scene->arena,
							      sizeof *obj->interior)))
		nb_interior_init(obj->interior);
	return obj->interior;
}

/* A copy of m (and of its list of densities) in the scene, registered for prepare. */
static struct nb_medium *medium_copy(struct nb_scene *s, const struct nb_medium *m,
				     struct nb_error *err)
{
	if (m->n_densities < 0 || (m->n_densities > 0 && !m->densities)) {
		nb_error_set(err, NB_ERR_INVALID, "media: %d densities without a list",
			     m->n_densities);
		return NULL;
	}
	struct nb_medium *c = nb_arena_dup(&changed(s)->arena, m, sizeof *c);
	struct nb_density_rgb *d = NULL;
	if (c && m->n_densities > 0)
		d = nb_arena_dup(&s->arena, m->densities, (size_t)m->n_densities * sizeof *d);
	if (!c || (m->n_densities > 0 && !d) ||
	    push(s, (void ***)&s->all_media, &s->n_all_media, c)) {
		nomem(err);
		return NULL;
	}
	c->densities = d;
	c->programs = NULL; /* nb_scene_prepare compiles the copy's own */
	return c;
}

int nb_object_add_medium(struct nb_object *obj, const struct nb_medium *m, struct nb_error *err)
{
	struct nb_interior *in = own_interior(obj);
	if (!in)
		return nomem(err);
	struct nb_medium *c = medium_copy(obj->scene, m, err);
	if (!c)
		return err ? err->status : NB_ERR_INVALID;
	if (push(obj->scene, (void ***)&in->media, &in->n_media, c))
		return nomem(err);
	nb_object_set_hollow(obj, 1);
	return NB_OK;
}

int nb_object_set_ior(struct nb_object *obj, double ior, struct nb_error *err)
{
	if (!(ior > 0))
		return nb_error_set(err, NB_ERR_INVALID, "ior %g: positive expected", ior);
	struct nb_interior *in = own_interior(obj);
	if (!in)
		return nomem(err);
	in->ior = ior;
	return NB_OK;
}

int nb_scene_add_medium(struct nb_scene *scene, const struct nb_medium *m, struct nb_error *err)
{
	struct nb_medium *c = medium_copy(scene, m, err);
	if (!c)
		return err ? err->status : NB_ERR_INVALID;
	if (push(scene, (void ***)&scene->media, &scene->n_media, c))
		return nomem(err);
	return NB_OK;
}

/* ---- reaching the scene ---- */

/* POV-Ray's Link_To_Frame for a built object: a union is replaced by its children (POV-Ray
 * splits top-level unions that are not clipped or bounded, and built ones never are). */
static int link(struct nb_scene *scene, struct nb_object *o)
{
	if (o->kind == NB_SHAPE_UNION) {
		for (int i = 0; i < o->u.csg.n; i++) {
			int rc = link(scene, o->u.csg.children[i]);
			if (rc)
				return rc;
		}
		return NB_OK;
	}
	return push(scene, (void ***)&scene->objects, &scene->n_objects, o);
}

int nb_scene_add_object(struct nb_scene *scene, struct nb_object *obj, struct nb_error *err)
{
	if (!obj || obj->scene != scene || obj->placed)
		return nb_error_set(err, NB_ERR_INVALID, "the object is %s", !obj ? "NULL" :
				    obj->scene != scene ? "of another scene" : "already placed");
	nb_object_inherit(obj, NULL);
	int rc = link(changed(scene), obj);
	if (rc)
		return nomem(err);
	obj->placed = 1;
	return NB_OK;
}
