/* test_parse.c: the SDL scene grammar (src/sdl/parse_*.c), through nb_scene_load_string.
 *
 * Camera vectors below were computed from POV-Ray 3.7's Parse_Camera rules and checked
 * against povray 3.7.0.10 renders: a small sphere at a known point lands on the pixel the
 * vectors predict, within 0.05 px at 320x240, for every camera block tested here. */
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"
#include "tap.h"

#include "scene_text.h"

static int near3(nb_vec3 a, nb_vec3 b, double tol)
{
	return fabs(a.x - b.x) <= tol && fabs(a.y - b.y) <= tol && fabs(a.z - b.z) <= tol;
}

static void vec_is(nb_vec3 got, nb_vec3 want, double tol, const char *what)
{
	if (!tap_ok(near3(got, want, tol), "%s", what))
		printf("# got <%.9g, %.9g, %.9g>, want <%.9g, %.9g, %.9g>\n", got.x, got.y, got.z, want.x,
		       want.y, want.z);
}

static nb_vec3 image(const struct nb_object *o, nb_vec3 p)
{
	return o->trans ? nb_transform_point(o->trans, p) : p;
}

/* World point -> pattern space of a pigment. */
static nb_vec3 pattern_point(const struct nb_pigment *pig, nb_vec3 p)
{
	return nb_pattern_warp(&pig->pattern, p);
}

#define V nb_v3

static void test_shapes(void)
{
	struct nb_scene *s = ok_scene(
		"sphere { <1,2,3>, 0.5 }\n"
		"box { <1,-1,3>, <-1,2,-3> }\n"
		"plane { <0,2,0>, 1.5 }\n"
		"cylinder { 0, y*2, 0.25 open }\n"
		"cone { <0,0,0>, 1, <0,1,0>, 0.5 }\n"
		"cone { 0, 0.5, x, 0.5 open }\n"
		"disc { <0,1,0>, <0,0,3>, 2, 0.5 }\n"
		"torus { 2, 0.5 sturm }\n", "primitives");
	if (!s)
		return;
	tap_ok(s->n_objects == 8, "eight objects (got %d)", s->n_objects);
	struct nb_object **o = s->objects;
	tap_ok(o[0]->kind == NB_SHAPE_SPHERE && o[0]->trans == NULL, "sphere, untransformed");
	vec_is(o[0]->u.sphere.center, V(1, 2, 3), 0, "sphere centre");
	tap_near(o[0]->u.sphere.radius, 0.5, 0, "sphere radius");
	vec_is(o[1]->u.box.lo, V(-1, -1, -3), 0, "box corners sorted (lo)");
	vec_is(o[1]->u.box.hi, V(1, 2, 3), 0, "box corners sorted (hi)");
	vec_is(o[2]->u.plane.normal, V(0, 1, 0), 0, "plane normal normalised");
	tap_near(o[2]->u.plane.distance, 1.5, 0, "plane distance kept as written");
	tap_ok(o[3]->kind == NB_SHAPE_CYLINDER && o[3]->u.cylinder.open, "open cylinder");
	vec_is(o[3]->u.cylinder.cap, V(0, 2, 0), 0, "cylinder cap");
	tap_ok(o[4]->kind == NB_SHAPE_CONE && !o[4]->u.cone.open, "closed cone");
	tap_near(o[4]->u.cone.base_radius, 1, 0, "cone base radius");
	tap_near(o[4]->u.cone.cap_radius, 0.5, 0, "cone cap radius");
	tap_ok(o[5]->kind == NB_SHAPE_CYLINDER && o[5]->u.cylinder.open, "cone with equal radii is a cylinder");
	tap_near(o[5]->u.cylinder.radius, 0.5, 0, "its radius");
	vec_is(o[6]->u.disc.normal, V(0, 0, 1), 0, "disc normal normalised");
	tap_near(o[6]->u.disc.hole_radius, 0.5, 0, "disc hole");
	tap_ok(o[7]->kind == NB_SHAPE_TORUS && o[7]->u.torus.sturm, "torus with sturm");
	tap_near(o[7]->u.torus.major, 2, 0, "torus major radius");
	for (int i = 0; i < s->n_objects; i++)
		if (o[i]->texture || o[i]->interior)
			tap_ok(0, "object %d has no texture or interior of its own", i);
	nb_scene_free(s);
}

static void test_transforms(void)
{
	struct nb_scene *s = ok_scene(
		"sphere { 0, 1 translate x scale 2 }\n"
		"sphere { 0, 1 scale 2 translate x }\n"
		"sphere { 0, 1 rotate z*90 translate <1,0,0> }\n"
		"#declare T = transform { translate y scale 3 }\n"
		"sphere { 0, 1 transform T }\n"
		"sphere { 0, 1 transform { T inverse } }\n"
		"sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 4,5,6> }\n"
		"sphere { 0, 1 scale <2,0,1> }\n", "transforms");
	if (!s)
		return;
	struct nb_object **o = s->objects;
	vec_is(image(o[0], V(0, 0, 0)), V(2, 0, 0), 1e-12, "translate then scale");
	vec_is(image(o[1], V(0, 0, 0)), V(1, 0, 0), 1e-12, "scale then translate");
	vec_is(image(o[2], V(1, 0, 0)), V(1, 1, 0), 1e-12, "rotate z*90 maps x to y, then translate");
	vec_is(image(o[3], V(0, 0, 0)), V(0, 3, 0), 1e-12, "transform identifier");
	vec_is(image(o[4], V(0, 3, 0)), V(0, 0, 0), 1e-12, "inverse transform block");
	vec_is(image(o[5], V(1, 1, 1)), V(5, 6, 7), 1e-12, "matrix (last row translates)");
	vec_is(image(o[6], V(1, 1, 1)), V(2, 1, 1), 1e-12, "zero scale factor becomes 1");
	tap_ok(strstr(messages, "Scale Y by 0.0") != NULL, "zero scale warns");
	nb_scene_free(s);
}

static void test_pigment_order(void)
{
	struct nb_scene *s = ok_scene(
		"sphere { 0, 1 pigment { checker } scale 2 }\n"
		"sphere { 0, 1 scale 2 pigment { checker } }\n"
		"sphere { 0, 1 pigment { checker rgb 1, rgb 0.5 scale 3 } translate x }\n"
		"sphere { 0, 1 pigment { checker pigment { rgb 1 } pigment { checker scale 2 } scale 5 } }\n"
		"sphere { 0, 1 texture { pigment { rgb <1,0,0> } finish { phong 1 } scale 4 } }\n",
		"pigment transforms");
	if (!s)
		return;
	struct nb_object **o = s->objects;
	const struct nb_pigment *p0 = o[0]->texture->pigment, *p1 = o[1]->texture->pigment;
	tap_ok(p0->kind == NB_PIGMENT_PATTERN && p0->pattern.kind == NB_PAT_CHECKER && p0->map &&
	       p0->map->is_list && p0->map->n == 2 && p0->map->kind == NB_MAP_COLOR, "checker pigment: a list of two colours");
	const struct nb_map_entry *e = p0->map ? p0->map->entries : NULL;
	tap_ok(e && e[0].color.r == 0 && e[0].color.g == 0 && e[0].color.b == 1, "default checker colours: blue first");
	tap_ok(e && e[1].color.r == 0 && e[1].color.g == 1 && e[1].color.b == 0, "then green");
	vec_is(pattern_point(p0, V(2, 2, 2)), V(1, 1, 1), 1e-12, "pigment then scale: pattern scaled");
	tap_ok(p1->pattern.n_warps == 0, "scale then pigment: pattern not scaled");
	const struct nb_pigment *p2 = o[2]->texture->pigment;
	e = p2->map ? p2->map->entries : NULL;
	tap_ok(e && p2->map->n == 2 && e[0].color.r == 1 && e[1].color.r == 0.5, "checker colours as given");
	vec_is(pattern_point(p2, V(4, 0, 0)), V(1, 0, 0), 1e-12, "pigment scale then object translate");
	const struct nb_pigment *p3 = o[3]->texture->pigment;
	e = p3->map ? p3->map->entries : NULL;
	if (tap_ok(e && p3->map->kind == NB_MAP_PIGMENT && p3->map->n == 2 && e[0].pigment && e[1].pigment &&
		   e[1].pigment->pattern.kind == NB_PAT_CHECKER, "checker of two pigments, the second a checker")) {
		/* Entries are evaluated at the point the parent has warped: the parent's
		 * scale 5 is not pushed into them. */
		vec_is(pattern_point(p3, V(10, 10, 10)), V(2, 2, 2), 1e-12, "outer checker: its scale 5");
		vec_is(pattern_point(e[1].pigment, V(2, 2, 2)), V(1, 1, 1), 1e-12,
		       "block pigment: only its own scale 2, at the parent's point");
		const struct nb_map *m = e[1].pigment->map;
		tap_ok(m && m->kind == NB_MAP_COLOR && m->n == 2 && m->entries[0].color.b == 1,
		       "nested checker: default blocks, blue first");
	}
	const struct nb_texture *t4 = o[4]->texture;
	vec_is(pattern_point(t4->pigment, V(4, 4, 4)), V(1, 1, 1), 1e-12, "texture transform reaches pigment");
	tap_near(t4->finish->phong, 1, 0, "texture finish");
	nb_scene_free(s);
}

static void test_csg(void)
{
	struct nb_scene *s = ok_scene(
		"merge { sphere { 0, 1 } sphere { x, 1 pigment { rgb <1,0,0> } } pigment { rgb <0,0,1> } "
		"translate y no_shadow }\n"
		"difference { box { -1, 1 } sphere { 0, 1.2 } cylinder { -2*x, 2*x, 0.5 } }\n"
		"intersection { union { sphere { 0, 1 } sphere { x, 1 } } plane { y, 0 } inverse }\n"
		"union { sphere { 0, 1 } sphere { 2*x, 1 } pigment { rgb 1 } scale 2 }\n", "CSG");
	if (!s)
		return;
	tap_ok(s->n_objects == 5, "merge, difference, intersection, and the union split in two (got %d)",
	       s->n_objects);
	if (s->n_objects != 5)
		goto out;
	struct nb_object *m = s->objects[0];
	tap_ok(m->kind == NB_SHAPE_MERGE && m->u.csg.n == 2, "merge kept whole with two children");
	struct nb_object *a = m->u.csg.children[0], *b = m->u.csg.children[1];
	tap_ok(a->texture && a->texture->pigment->color.b == 1, "CSG texture goes to a child without one");
	tap_ok(b->texture && b->texture->pigment->color.r == 1, "a child keeps its own texture");
	vec_is(image(b, V(0, 0, 0)), V(0, 1, 0), 1e-12, "CSG translate composed into the child");
	tap_ok(m->trans == NULL, "CSG node itself has no transform");
	tap_ok(a->no_shadow && b->no_shadow, "no_shadow reaches the children");

	struct nb_object *d = s->objects[1];
	tap_ok(d->kind == NB_SHAPE_INTERSECTION && d->u.csg.n == 3, "difference stored as intersection");
	tap_ok(!d->u.csg.children[0]->inverse && d->u.csg.children[1]->inverse &&
	       d->u.csg.children[2]->inverse, "second and later children inverted");

	struct nb_object *x = s->objects[2];
	tap_ok(x->kind == NB_SHAPE_MERGE, "inverse intersection becomes a merge (De Morgan)");
	struct nb_object *u = x->u.csg.children[0];
	tap_ok(u->kind == NB_SHAPE_INTERSECTION && u->u.csg.children[0]->inverse &&
	       u->u.csg.children[1]->inverse, "inverted union becomes intersection of inverted children");
	tap_ok(x->u.csg.children[1]->inverse, "inverted plane");

	struct nb_object *s1 = s->objects[3], *s2 = s->objects[4];
	tap_ok(s1->kind == NB_SHAPE_SPHERE && s2->kind == NB_SHAPE_SPHERE, "top-level union split into children");
	vec_is(image(s2, s2->u.sphere.center), V(4, 0, 0), 1e-12, "union scale applied to each child");
	vec_is(pattern_point(s2->texture->pigment, V(2, 2, 2)), V(1, 1, 1), 1e-12,
	       "union texture given before scale is scaled");
	tap_ok(s1->texture == s2->texture, "children share the union's texture");
out:
	nb_scene_free(s);
}

static void test_declare_copy(void)
{
	struct nb_scene *s = ok_scene(
		"#declare A = union { sphere { 0, 1 } sphere { x, 1 } pigment { checker } split_union off }\n"
		"object { A scale 2 pigment { scale 3 } }\n"
		"object { A }\n"
		"#declare B = A\n"
		"object { B translate z }\n"
		"A\n", "declared objects");
	if (!s)
		return;
	tap_ok(s->n_objects == 4, "four unions (got %d)", s->n_objects);
	if (s->n_objects != 4)
		goto out;
	struct nb_object *u0 = s->objects[0], *u1 = s->objects[1], *u2 = s->objects[2];
	tap_ok(u0->kind == NB_SHAPE_UNION, "split_union off keeps the union");
	vec_is(image(u0->u.csg.children[1], V(1, 0, 0)), V(2, 0, 0), 1e-12, "modified copy is scaled");
	tap_ok(u1->u.csg.children[1]->trans == NULL, "a later copy is not: the declaration is untouched");
	vec_is(pattern_point(u0->u.csg.children[0]->texture->pigment, V(6, 6, 6)), V(1, 1, 1), 1e-12,
	       "pigment modified on the copy only (scale 2 then 3)");
	tap_ok(u1->u.csg.children[0]->texture->pigment->pattern.n_warps == 0, "declared pigment untransformed");
	vec_is(image(u2->u.csg.children[0], V(0, 0, 0)), V(0, 0, 1), 1e-12, "#declare B = A copies");
out:
	nb_scene_free(s);
}

/* POV-Ray's Parse_Object_Id: any object block may start with an object identifier, and a
 * declared light is an object too. */
static void test_identifiers(void)
{
	struct nb_scene *s = ok_scene(
		"#declare B = box { -1, 1 }\n"
		"#declare L = light_source { <0,5,0>, rgb 1 spotlight point_at 0 }\n"
		"sphere { B translate x }\n"
		"object { L translate <1,0,0> }\n"
		"light_source { L rotate z*90 }\n"
		"L\n"
		"union { object { B } L scale 2 }\n", "identifiers as objects");
	if (!s)
		return;
	tap_ok(s->n_objects == 2 && s->n_lights == 4, "two objects, four lights (got %d, %d)", s->n_objects,
	       s->n_lights);
	if (s->n_objects == 2 && s->n_lights == 4) {
		tap_ok(s->objects[0]->kind == NB_SHAPE_BOX, "sphere { B ... } is a copy of the box B");
		vec_is(image(s->objects[0], V(0, 0, 0)), V(1, 0, 0), 1e-12, "modified by what follows");
		vec_is(s->lights[0]->location, V(1, 5, 0), 1e-12, "object { L translate x }");
		vec_is(s->lights[0]->point_at, V(1, 0, 0), 1e-12, "point_at moves with it");
		vec_is(s->lights[1]->location, V(-5, 0, 0), 1e-12, "light_source { L rotate z*90 }");
		vec_is(s->lights[2]->location, V(0, 5, 0), 1e-12, "bare L is a copy, unmodified");
		vec_is(s->lights[3]->location, V(0, 10, 0), 1e-12, "L in a union scaled with it");
		tap_ok(s->lights[3]->kind == NB_LIGHT_SPOT, "copies keep the spotlight");
	}
	nb_scene_free(s);
}

static void test_flags(void)
{
	struct nb_scene *s = ok_scene(
		"merge { sphere { 0, 1 hollow off } sphere { x, 1 } union { sphere { 0, 1 } sphere { y, 1 } } hollow }\n"
		"sphere { 0, 1 hollow no_image off no_reflection off }\n"
		"sphere { 0, 1 interior { ior 1.5 fade_distance 2 } interior { fade_power 3 } }\n"
		"sphere { 0, 1 interior { } }\n"
		"union { sphere { 0, 1 } sphere { x, 1 double_illuminate off } no_image no_reflection\n"
		"  double_illuminate pigment { rgb 1 } interior_texture { pigment { rgb x } } }\n"
		"sphere { 0, 1 no_image 0 no_reflection 1 double_illuminate 0 }\n", "flags");
	if (!s)
		return;
	struct nb_object *m = s->objects[0];
	tap_ok(m->hollow, "hollow merge");
	tap_ok(!m->u.csg.children[0]->hollow, "child with its own `hollow off` keeps it");
	tap_ok(m->u.csg.children[1]->hollow, "child without one takes the CSG's");
	struct nb_object *inner = m->u.csg.children[2];
	tap_ok(!inner->hollow && inner->u.csg.children[0]->hollow && inner->u.csg.children[1]->hollow,
	       "nested CSG passes hollow on to its children");
	struct nb_object *o1 = s->objects[1];
	tap_ok(o1->hollow && !o1->no_image && !o1->no_reflection, "hollow, no_image off, no_reflection off");
	struct nb_interior *in = s->objects[2]->interior;
	tap_ok(in && in->ior == 1.5 && in->fade_distance == 2 && in->fade_power == 3,
	       "second interior block modifies the first");
	tap_near(s->objects[3]->interior->ior, 1, 0, "interior ior defaults to 1");
	tap_ok(s->n_objects == 7, "the union is split into its children");
	struct nb_object *c0 = s->objects[4], *c1 = s->objects[5];
	tap_ok(c0->no_image && c0->no_reflection && c0->double_illuminate && c0->interior_texture,
	       "a union's children take its no_image, no_reflection, interior_texture");
	tap_ok(c1->no_image && c1->double_illuminate && c1->interior_texture == c0->interior_texture,
	       "double_illuminate is set on the whole tree at once, over a child's own");
	struct nb_object *o5 = s->n_objects == 7 ? s->objects[6] : c1;
	tap_ok(!o5->no_image && o5->no_reflection && !o5->double_illuminate,
	       "the flags take an optional boolean");
	nb_scene_free(s);
}

static void test_finish(void)
{
	struct nb_scene *s = ok_scene(
		"sphere { 0, 1 pigment { rgb 1 } }\n"
		"sphere { 0, 1 finish { ambient 0.2 diffuse 0.7 brilliance 2 phong 0.5 phong_size 20 specular 0.3 "
		"roughness 0.01 metallic crand 0 emission <0.1,0.2,0.3> conserve_energy } }\n"
		"sphere { 0, 1 finish { reflection 0.3 } }\n"
		"sphere { 0, 1 finish { reflection { 0.1, 0.6 falloff 2 metallic 0.5 } } }\n"
		"sphere { 0, 1 finish { reflection { 0.6 fresnel } } }\n"
		"#declare F = finish { phong 1 }\n"
		"sphere { 0, 1 finish { F specular 1 } }\n", "finishes");
	if (!s)
		return;
	const struct nb_finish *f0 = s->objects[0]->texture->finish;
	tap_ok(f0->ambient.r == 0.1 && f0->diffuse == 0.6 && f0->brilliance == 1 && f0->phong == 0 &&
	       f0->phong_size == 40 && f0->specular == 0 && f0->roughness == 0.05 && f0->reflection_falloff == 1 &&
	       f0->reflection_max.r == 0 && f0->emission.r == 0 && f0->metallic == 0,
	       "POV-Ray 3.7 finish defaults");
	tap_ok(s->objects[0]->texture->pigment->color.r == 1, "pigment colour");
	const struct nb_finish *f1 = s->objects[1]->texture->finish;
	tap_ok(f1->ambient.g == 0.2 && f1->diffuse == 0.7 && f1->brilliance == 2 && f1->phong == 0.5 &&
	       f1->phong_size == 20 && f1->specular == 0.3 && f1->roughness == 0.01 && f1->metallic == 1 &&
	       f1->crand == 0 && f1->emission.b == 0.3 && f1->conserve_energy, "finish values");
	const struct nb_finish *f2 = s->objects[2]->texture->finish;
	tap_ok(f2->reflection_min.r == 0.3 && f2->reflection_max.g == 0.3, "reflection f sets min and max");
	const struct nb_finish *f3 = s->objects[3]->texture->finish;
	tap_ok(f3->reflection_min.r == 0.1 && f3->reflection_max.r == 0.6 && f3->reflection_falloff == 2 &&
	       f3->reflection_metallic == 0.5, "reflection block");
	const struct nb_finish *f4 = s->objects[4]->texture->finish;
	tap_ok(f4->reflection_fresnel && f4->reflection_min.r == 0 && f4->reflection_max.r == 0.6,
	       "fresnel without a second colour starts from 0");
	const struct nb_finish *f5 = s->objects[5]->texture->finish;
	tap_ok(f5->phong == 1 && f5->specular == 1, "finish identifier then modifiers");
	nb_scene_free(s);
}

static void test_camera(void)
{
	struct nb_scene *s = ok_scene("sphere { 0, 1 }\n", "no camera");
	if (s) {
		tap_ok(s->camera.kind == NB_CAMERA_PERSPECTIVE, "default camera perspective");
		vec_is(s->camera.right, V(1.33, 0, 0), 0, "default right is 1.33 whatever the aspect");
		vec_is(s->camera.direction, V(0, 0, 1), 0, "default direction");
		nb_scene_free(s);
	}
	s = ok_scene("camera { location <0,2,-5> look_at <0,1,0> angle 60 }", "camera with angle");
	if (s) {
		vec_is(s->camera.direction, V(0, -0.225889268, 1.129446342), 1e-9, "angle then look_at: direction");
		vec_is(s->camera.up, V(0, 0.980580676, 0.196116135), 1e-9, "up");
		vec_is(s->camera.right, V(1.33, 0, 0), 1e-9, "right");
		vec_is(s->camera.location, V(0, 2, -5), 0, "location");
		nb_scene_free(s);
	}
	s = ok_scene("camera { angle 60 look_at <1,1,0> location <0,2,-5> }", "modifier order");
	if (s) {
		vec_is(s->camera.direction, V(0.221666667, -0.221666667, 1.108333333), 1e-9,
		       "order does not matter since 3.5: direction");
		vec_is(s->camera.right, V(1.304172299, 0, -0.260834460), 1e-9, "right");
		nb_scene_free(s);
	}
	s = ok_scene("camera { location <3,4,-6> sky <0.3,1,0> look_at <0,0.5,0> right x*1.5 up y*0.8 }",
		     "sky, right, up");
	if (s) {
		vec_is(s->camera.direction, V(-0.396491160, -0.462573020, 0.792982321), 1e-9, "direction");
		vec_is(s->camera.up, V(0.064060545, 0.674448759, 0.425458715), 1e-9, "up keeps its length");
		vec_is(s->camera.right, V(1.371809371, -0.411542811, 0.445838046), 1e-9, "right keeps its length");
		nb_scene_free(s);
	}
	s = ok_scene("camera { orthographic location <0,0,-10> look_at 0 }", "orthographic");
	if (s) {
		tap_ok(s->camera.kind == NB_CAMERA_ORTHOGRAPHIC, "orthographic kind");
		vec_is(s->camera.right, V(13.3, 0, 0), 1e-9, "right scaled by the look_at distance");
		vec_is(s->camera.up, V(0, 10, 0), 1e-9, "up scaled too");
		nb_scene_free(s);
	}
	s = ok_scene("camera { orthographic location <1,2,-10> look_at <0,1,0> angle 40 }", "orthographic angle");
	if (s) {
		vec_is(s->camera.right, V(7.315352581, 0, 0.731535258), 1e-9, "orthographic angle: right");
		vec_is(s->camera.up, V(-0.054460740, 5.500534713, 0.544607397), 1e-9, "up");
		nb_scene_free(s);
	}
	s = ok_scene("camera { location <0,0,-5> right -1.33*x look_at <1,0,0> }", "left-handed right");
	if (s) {
		vec_is(s->camera.right, V(-1.304172299, 0, 0.260834460), 1e-9, "look_at keeps right's handedness");
		nb_scene_free(s);
	}
	s = ok_scene("camera { right x*image_width/image_height location <0,0,-5> look_at 0 rotate y*90 }",
		     "image aspect and rotate");
	if (s) {
		vec_is(s->camera.location, V(-5, 0, 0), 1e-12, "rotate y*90 moves the location");
		vec_is(s->camera.direction, V(1, 0, 0), 1e-12, "and turns the direction");
		vec_is(s->camera.right, V(0, 0, -4.0 / 3.0), 1e-12, "right from image_width/image_height, rotated");
		nb_scene_free(s);
	}
	s = ok_scene("#version 3.1;\ncamera { look_at <1,0,0> location <0,0,-5> }", "legacy camera");
	if (s) {
		vec_is(s->camera.direction, V(1, 0, 0), 1e-12, "before 3.5 look_at acts where it stands");
		nb_scene_free(s);
	}
	s = ok_scene("#declare C = camera { location <0,0,-5> look_at 0 }\ncamera { C translate y }", "declared camera");
	if (s) {
		vec_is(s->camera.location, V(0, 1, -5), 1e-12, "camera identifier with a transform");
		vec_is(s->camera.direction, V(0, 0, 1), 1e-12, "direction unchanged by translate");
		nb_scene_free(s);
	}
	/* #default { camera } (povray 3.7.0 renders these three scenes' images identically). */
	s = ok_scene("#default { camera { location <0,1,-5> angle 60 } }\ncamera { look_at 0 }", "#default camera");
	if (s) {
		vec_is(s->camera.location, V(0, 1, -5), 0, "a camera statement starts from #default's");
		vec_is(s->camera.direction, V(0, -0.225889268, 1.129446342), 1e-9, "with its angle");
		nb_scene_free(s);
	}
	s = ok_scene("#default { camera { location <0,1,-5> } }\nsphere { 0, 1 }", "#default camera, no statement");
	if (s) {
		vec_is(s->camera.location, V(0, 0, 0), 0, "without a camera statement the built-in camera stays");
		nb_scene_free(s);
	}
	s = ok_scene("#default { camera { location <0,1,-5> } }\n#declare C = camera { }\ncamera { C }",
		     "#default camera, declared");
	if (s) {
		vec_is(s->camera.location, V(0, 1, -5), 0, "a declared camera starts from #default's too");
		nb_scene_free(s);
	}
}

static void test_lights(void)
{
	struct nb_scene *s = ok_scene(
		"light_source { <1,2,3>, rgb <1,0.5,0.25> }\n"
		"light_source { 0 color rgb 1 spotlight point_at <0,-1,0> translate y*5 }\n"
		"light_source { 0, 1 spotlight radius 10 falloff 20 tightness 5 shadowless fade_distance 2 fade_power 1 "
		"media_interaction off media_attenuation }\n"
		"light_source { <0,10,0>, 1 parallel point_at 0 rotate z*90 }\n"
		"union { light_source { <1,0,0>, 1 } sphere { 0, 1 } scale 2 }\n", "lights");
	if (!s)
		return;
	tap_ok(s->n_lights == 5, "five lights, one from inside a CSG (got %d)", s->n_lights);
	if (s->n_lights != 5)
		goto out;
	struct nb_light **l = s->lights;
	tap_ok(l[0]->kind == NB_LIGHT_POINT && l[0]->color.g == 0.5, "point light colour");
	vec_is(l[0]->point_at, V(0, 0, 1), 0, "default point_at");
	tap_ok(l[0]->media_interaction && !l[0]->media_attenuation && !l[0]->shadowless &&
	       l[0]->fade_distance == 0 && l[0]->fade_power == 0, "point light defaults");
	tap_ok(l[1]->kind == NB_LIGHT_SPOT && l[1]->radius == 30 && l[1]->falloff == 45 && l[1]->tightness == 0,
	       "spotlight defaults 30, 45, 0");
	vec_is(l[1]->point_at, V(0, 4, 0), 1e-12, "point_at moves with the light");
	vec_is(l[1]->location, V(0, 5, 0), 1e-12, "light translated");
	tap_ok(l[2]->radius == 10 && l[2]->falloff == 20 && l[2]->tightness == 5 && l[2]->shadowless &&
	       l[2]->fade_distance == 2 && l[2]->fade_power == 1 && !l[2]->media_interaction &&
	       l[2]->media_attenuation, "spotlight settings");
	tap_ok(l[3]->kind == NB_LIGHT_PARALLEL, "parallel light");
	vec_is(l[3]->location, V(-10, 0, 0), 1e-12, "rotated parallel light");
	vec_is(l[4]->location, V(2, 0, 0), 1e-12, "light inside a CSG is transformed with it");
	tap_ok(s->n_objects == 1, "the CSG's sphere is the only object");
out:
	nb_scene_free(s);
}

static void test_settings(void)
{
	struct nb_scene *s = ok_scene(
		"global_settings { assumed_gamma 2.2 max_trace_level 300 ambient_light rgb <0.5,0.5,1> "
		"adc_bailout 0.01 noise_generator 3 }\nbackground { rgbt <0.1,0.2,0.3,0.5> }\n", "settings");
	if (s) {
		struct nb_global_settings *g = &s->global;
		tap_ok(g->have_assumed_gamma && g->assumed_gamma == 2.2, "assumed_gamma recorded");
		tap_ok(g->max_trace_level == 256, "max_trace_level capped at 256");
		tap_ok(g->ambient_light.b == 1 && g->adc_bailout == 0.01 && g->noise_generator == 3, "other settings");
		tap_ok(s->background.g == 0.2 && s->background.t == 0.5, "background keeps transmit in 3.7");
		nb_scene_free(s);
	}
	s = ok_scene("#version 3.1;\nbackground { rgbt <0.1,0.2,0.3,0.5> }\n", "old settings");
	if (s) {
		tap_ok(!s->global.have_assumed_gamma && s->global.max_trace_level == 5, "defaults");
		tap_ok(s->global.noise_generator == 1, "noise_generator defaults to 1 before 3.5");
		tap_ok(s->background.t == 0, "background transmit dropped before 3.7");
		nb_scene_free(s);
	}
	s = ok_scene("#version 3.6;\nsphere { 0, 1 }\n", "3.6 scene");
	if (s) {
		tap_ok(s->global.noise_generator == 2, "noise_generator defaults to 2 from 3.5");
		nb_scene_free(s);
	}
	/* Out-of-range integers truncate as POV-Ray's x86 build does (INT_MIN, so level 1);
	 * the fuzzer found these as undefined float-to-int casts, which UBSan now checks. */
	s = ok_scene("global_settings { max_trace_level 1e10 }\n"
		     "union { sphere { 0, 1 } sphere { 1, 1 } split_union -1e400 }\n"
		     "sphere { 0, 1 finish { reflection { fresnel 1e300 } } }\n", "huge integers");
	if (s) {
		tap_ok(s->global.max_trace_level == 1, "max_trace_level 1e10 behaves as 1, as in POV-Ray");
		nb_scene_free(s);
	}
	fails("global_settings { noise_generator 1e400 }\n", NB_ERR_PARSE, 1, 19,
	      "must be 1, 2, or 3");
	/* Flags and finishes the renderer does not honour yet are refused, never ignored. */
	fails("sphere { 0, 1 cutaway_textures }\n", NB_ERR_UNSUPPORTED, 1, 15,
	      "cutaway_textures is not supported yet");
	fails("sphere { 0, 1 finish { subsurface { translucency 0.3 } } }\n", NB_ERR_UNSUPPORTED, 1, 24,
	      "subsurface is not supported yet");
}

static void test_errors(void)
{
	fails("sphere { 0, 1 }\nglobal_settings { photons { } }\n", NB_ERR_UNSUPPORTED, 2, 19,
	      "photons is not supported yet");
	fails("sphere { 0, 1\n  interior_texture { pigment { rgb 1 } } }\n", NB_ERR_PARSE, 2, 42,
	      "Interior texture requires an exterior texture.");
	fails("sphere { 0, 1 photons { } }\n", NB_ERR_UNSUPPORTED, 1, 15, "photons is not supported yet");
	fails("light_source { 0, 1 photons { } }\n", NB_ERR_UNSUPPORTED, 1, 21,
	      "photons is not supported yet");
	fails("global_settings { radiosity { } }\n", NB_ERR_UNSUPPORTED, 1, 19, "radiosity is not supported yet");
	fails("rainbow { angle 42 }\n", NB_ERR_PARSE, 1, 20, "Rainbow's direction vector is zero.");
	fails("union { sphere { 0, 1 } sphere { 0, 1 radiosity { } } }\n", NB_ERR_UNSUPPORTED, 1, 39,
	      "radiosity is not supported yet");
	fails("blob { threshold 1 }\n", NB_ERR_PARSE, 1, 20, "Need at least one component in a blob.");
	fails("blob { cylinder { 0, 0, 1, 1 } }\n", NB_ERR_PARSE, 1, 8,
	      "Degenerate cylindrical component in blob.");
	fails("sphere { 0, 1 hierarchy }\n", NB_ERR_PARSE, 1, 15,
	      "Keyword 'hierarchy' cannot be used with this object.");
	fails("#default { media { absorption 1 } }\n", NB_ERR_PARSE, 1, 12,
	      "No matching } in 'default', media found instead");
	fails("camera { mesh_camera { 0 0 } }\n", NB_ERR_PARSE, 1, 10, "Rays per pixel may not be 0");
	fails("camera { bokeh { pigment { rgb 1 } } }\n", NB_ERR_UNSUPPORTED, 1, 10, "bokeh is not supported yet");
	fails("camera { cylinder 5 }\n", NB_ERR_PARSE, 1, 10, "Invalid cylinder camera type, valid are types 1 to 4.");
	fails("cylinder { 0, 0, 1 }\n", NB_ERR_PARSE, 1, 0, "Degenerate cylinder, base point = apex point.");
	fails("cone { 0, 1, 0, 0.5 }\n", NB_ERR_PARSE, 1, 0, "Degenerate cone/cylinder.");
	fails("plane { 0, 1 }\n", NB_ERR_PARSE, 1, 0, "Degenerate plane normal.");
	fails("sphere { 0, 1 foo }\n", NB_ERR_PARSE, 1, 15,
	      "No matching } in 'sphere', undeclared identifier 'foo' found instead");
	fails("sphere 1\n", NB_ERR_PARSE, 1, 8, "Missing { after 'sphere', float function 'float constant' found instead");
	fails("foo\n", NB_ERR_PARSE, 1, 1, "Expected 'object or directive', undeclared identifier 'foo' found instead");
	fails("light_source { 0, 1 point_at x }\n", NB_ERR_PARSE, 1, 21,
	      "Keyword 'point_at' cannot be used with standard light source.");
	fails("camera { location 0 look_at 0 }\n", NB_ERR_PARSE, 1, 0,
	      "Camera location and look_at point must be different.");
	fails("camera { angle 190 }\n", NB_ERR_PARSE, 1, 0, "Viewing angle has to be smaller than 180 degrees.");
	fails("camera { location 0 orthographic }\n", NB_ERR_PARSE, 1, 21,
	      "Expected 'perspective camera modifier', orthographic found instead");
	fails("sphere { 0, 1 sturm }\n", NB_ERR_PARSE, 1, 15, "Keyword 'sturm' cannot be used with this object.");
	fails("sphere { 0, 1 pigment { checker rgb 1, rgb 0, rgb 0.5 } }\n", NB_ERR_PARSE, 1, 47,
	      "No matching } in 'pigment', color keyword 'rgb' found instead");
	fails("global_settings { noise_generator 4 }\n", NB_ERR_PARSE, 1, 19,
	      "Value for noise_generator in global_settings must be 1, 2, or 3.");
	fails("object { }\n", NB_ERR_PARSE, 1, 10, "Expected 'object', } found instead");
	/* povray 3.7.0 agrees: an identifier first in a CSG is the object being modified. */
	fails("#declare B = box { -1, 1 }\n#declare L = light_source { 0, 1 }\nunion { B L }\n", NB_ERR_PARSE, 3, 11,
	      "No matching } in 'union', object identifier found instead");
}

/* Declarations from an include file (tests/data/parse/objects.inc), used and modified. */
static void test_include(void)
{
	struct nb_parse_options o;
	struct nb_scene *s = NULL;
	struct nb_error err;
	nb_parse_options_init(&o);
	if (!tap_ok(nb_scene_load(NB_SRCDIR "/tests/data/parse/decl.pov", &o, &s, &err) == NB_OK,
		    "decl.pov loads"))
		printf("# %s:%d:%d: %s\n", err.file, err.line, err.column, err.message);
	if (!s)
		return;
	tap_ok(s->n_lights == 1 && s->n_objects == 3, "one light, three objects");
	vec_is(s->camera.location, V(0, 1, -4), 0, "declared camera used");
	if (s->n_objects == 3) {
		struct nb_object *a = s->objects[0], *c = s->objects[1], *b = s->objects[2];
		vec_is(image(a, V(0, 0, 0)), V(0, 1, 0), 1e-12, "transform identifier on a copy");
		/* POV-Ray's Link_Textures puts each new texture on top of the ones before, the
		 * checker texture Ball already had included. */
		const struct nb_texture *t = a->texture;
		tap_ok(t && t->next && t->next->next && !t->next->next->next, "three texture layers");
		if (t && t->next && t->next->next) {
			tap_ok(t->pigment->color.b == 1 && t->pigment->color.t == 0.5 && t->finish->phong == 0.9,
			       "top layer: the last texture given, with its finish");
			tap_ok(t->next->pigment->color.r == 1, "then the first one");
			tap_ok(t->next->next->pigment->kind == NB_PIGMENT_PATTERN &&
			       t->next->next->pigment->pattern.kind == NB_PAT_CHECKER, "then the object's own texture");
		}
		tap_ok(a->interior && a->interior->ior == 1.5, "declared interior");
		tap_ok(c->texture && c->texture->pigment->color.t == 0.5,
		       "a #declare right after a texture's sees the texture");
		tap_ok(b->kind == NB_SHAPE_SPHERE && b->texture->pigment->color.r == 1 &&
		       b->texture->finish->phong_size == 60, "sphere { Ball ... } copies and modifies Ball");
		vec_is(image(b, V(1, 0, 0)), V(2, 0, 0), 1e-12, "and scales it");
	}
	nb_scene_free(s);
}

static void test_warnings(void)
{
	struct nb_scene *s = ok_scene("union { sphere { 0, 1 } }\nsphere { 0, 1 pigment { } rgb 1 }\n", "warnings");
	tap_ok(strstr(messages, "Should have at least 2 objects in csg.") != NULL, "lonely CSG child warns");
	tap_ok(strstr(messages, "Pigment type unspecified or not 1st item.") != NULL, "empty pigment warns");
	tap_ok(strstr(messages, "Quick color belongs in texture. Color ignored.") != NULL, "quick colour warns");
	nb_scene_free(s);

	/* declare, default, include and version still work without '#' between statements in
	 * POV-Ray 3.7, with a warning; other directives do not (measured). */
	s = ok_scene("version 3.7;\ndeclare R = 0.5;\ninclude \"colors.inc\"\n"
		     "default { texture { pigment { rgb <1,0,0> } } }\nsphere { 0, R }\n",
		     "directives without '#'");
	if (s && tap_ok(s->n_objects == 1 && s->objects[0]->u.sphere.radius == 0.5,
			"declare without '#' declares"))
		tap_ok(strstr(messages, "Should have '#' before 'declare'.") != NULL &&
			       strstr(messages, "Should have '#' before 'default'.") != NULL,
		       "and warns as POV-Ray does");
	nb_scene_free(s);
}

/* `#declare T = texture { } texture { }` keeps every layer, the last one on top (POV-Ray's
 * Parse_RValue links each texture over the ones before). */
static void test_declare_layers(void)
{
	struct nb_scene *s = ok_scene(
		"#declare T = texture { pigment { rgb <1,0,0> } }\n"
		"  texture { pigment { rgbt <0,1,0,0.5> } }\n"
		"  texture { pigment { rgbt <0,0,1,0.75> } finish { phong 1 } }\n"
		"sphere { 0, 1 texture { T } }\n", "layered texture declaration");
	if (s && tap_ok(s->n_objects == 1, "one object")) {
		const struct nb_texture *t = s->objects[0]->texture;
		tap_ok(t && t->next && t->next->next && !t->next->next->next, "three layers kept");
		if (t && t->next && t->next->next) {
			tap_ok(t->pigment->color.b == 1 && t->pigment->color.t == 0.75 && t->finish->phong == 1,
			       "top layer: the last texture");
			tap_ok(t->next->pigment->color.g == 1, "then the second");
			tap_ok(t->next->next->pigment->color.r == 1 && t->next->next->finish->phong == 0,
			       "the first at the bottom");
		}
	}
	nb_scene_free(s);

	/* tests/pov/mirrors.pov: a texture declaration followed by another #declare. The
	 * look-ahead for a second `texture` must not run that #declare before Mirror exists. */
	s = ok_scene(
		"#declare Mirror = texture {\n  pigment { rgb 0.02 }\n  finish { reflection 0.92 }\n}\n"
		"#declare Wood = texture { Mirror pigment { rgb <0.45,0.25,0.12> } }\n"
		"#declare N = 2;\n"
		"box { -1, 1 texture { Mirror } }\n"
		"box { -1, 1 texture { Wood } }\n", "texture declaration followed by #declare");
	if (s && tap_ok(s->n_objects == 2, "two objects")) {
		const struct nb_texture *m = s->objects[0]->texture, *w = s->objects[1]->texture;
		tap_ok(m && !m->next && m->pigment->color.r == 0.02 && m->finish->reflection_max.r == 0.92,
		       "Mirror: one layer");
		tap_ok(w && !w->next && w->pigment->color.r == 0.45 && w->finish->reflection_max.r == 0.92,
		       "Wood sees Mirror: the next #declare ran after it");
	}
	nb_scene_free(s);

	/* Two layers, then a #declare that reads the layered texture and a float. */
	s = ok_scene(
		"#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <1,0,0,0.5> } }\n"
		"#declare U = T\n"
		"#declare K = 0.5;\n"
		"sphere { 0, 1 texture { U } scale K }\n", "layered texture then #declare");
	if (s && tap_ok(s->n_objects == 1, "one object")) {
		const struct nb_texture *t = s->objects[0]->texture;
		tap_ok(t && t->next && !t->next->next && t->pigment->color.t == 0.5 && t->next->pigment->color.g == 1,
		       "the copy has both layers, in order");
	}
	nb_scene_free(s);
	fails("#declare T = texture { pigment { rgb 1 } } texture { pigment { rgb 0 } bogus }\n", NB_ERR_PARSE, 1, 72,
	      "No matching } in 'texture', undeclared identifier 'bogus' found instead");
}

/* POV-Ray 3.7.0 warns from the second camera statement on, from #version 3.5 (checked
 * with povray: `camera { } camera { }` warns; a camera under #version 3.1 is not counted). */
static int count(const char *hay, const char *needle)
{
	int n = 0;
	for (const char *q = strstr(hay, needle); q; q = strstr(q + 1, needle))
		n++;
	return n;
}

static void test_camera_count(void)
{
	static const char warning[] = "More than one camera in scene. Ignoring previous camera(s).";
	static const struct {
		const char *text;
		int warnings;
	} cases[] = {
		{"camera { location <0,1,-3> }\n", 0},
		{"camera { }\ncamera { }\n", 1},
		{"camera { location <0,1,-3> }\ncamera { }\n", 1},
		{"camera { }\ncamera { location <0,1,-3> }\ncamera { location <0,2,-3> }\n", 2},
		{"#declare C = camera { location 1 }\ncamera { C }\n", 0},
		{"#version 3.1;\ncamera { }\ncamera { }\n", 0},
		{"#version 3.1;\ncamera { }\n#version 3.7;\ncamera { }\n", 0},
		{"camera { }\n#version 3.1;\ncamera { }\n#version 3.7;\ncamera { }\n", 1},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		struct nb_scene *s = ok_scene(cases[i].text, "cameras");
		int n = count(messages, warning);
		if (!tap_ok(s && n == cases[i].warnings, "%d camera warning(s) for case %zu", cases[i].warnings, i))
			printf("# got %d\n", n);
		nb_scene_free(s);
	}
	struct nb_scene *s = ok_scene("camera { location <0,1,-3> }\ncamera { location <0,2,-3> }\n", "two cameras");
	if (s)
		vec_is(s->camera.location, V(0, 2, -3), 0, "the last camera wins");
	nb_scene_free(s);
}

/* An explicit noise_generator survives the version default, whatever the version. */
static void test_noise_generator(void)
{
	static const struct {
		const char *text;
		int want;
	} cases[] = {
		{"global_settings { noise_generator 1 }\n", 1},
		{"#version 3.1;\nglobal_settings { noise_generator 2 }\n", 2},
		{"#version 3.1;\nglobal_settings { noise_generator 3 }\n", 3},
		{"global_settings { noise_generator 3 }\nglobal_settings { noise_generator 1 }\n", 1},
		{"global_settings { noise_generator 1 }\nglobal_settings { max_trace_level 3 }\n", 1},
		{"global_settings { max_trace_level 3 }\n", 2},
		{"#version 3.1;\nglobal_settings { max_trace_level 3 }\n", 1},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		struct nb_scene *s = ok_scene(cases[i].text, "noise_generator");
		if (!tap_ok(s && s->global.noise_generator == cases[i].want, "noise_generator %d (case %zu)",
			    cases[i].want, i) && s)
			printf("# got %d\n", s->global.noise_generator);
		nb_scene_free(s);
	}
}

/* nb_scene_encoding: output gamma follows #version and assumed_gamma as in POV-Ray 3.7.
 * `code` is the 8-bit PNG value povray 3.7.0 writes for `background { rgb 0.5 }` in that
 * scene. */
static void test_encoding(void)
{
	static const struct {
		const char *text;
		enum nb_gamma_mode mode;
		double assumed_gamma;
		int code;
	} cases[] = {
		{"sphere { 0, 1 }\n", NB_GAMMA_NONE, 0, 128},
		{"#version 3.7;\nsphere { 0, 1 }\n", NB_GAMMA_SRGB, 1, 188},
		{"#version 3.6;\nsphere { 0, 1 }\n", NB_GAMMA_NONE, 0, 128},
		{"#version 3.1;\nsphere { 0, 1 }\n", NB_GAMMA_NONE, 0, 128},
		{"global_settings { assumed_gamma 2.2 }\nsphere { 0, 1 }\n", NB_GAMMA_SRGB, 2.2, 128},
		{"#version 3.6;\nglobal_settings { assumed_gamma 2.2 }\nsphere { 0, 1 }\n", NB_GAMMA_SRGB, 2.2, 128},
		{"#version 3.7;\nglobal_settings { assumed_gamma 2.2 }\nsphere { 0, 1 }\n", NB_GAMMA_SRGB, 2.2, 128},
		{"#version 3.7;\nglobal_settings { assumed_gamma 1 }\nsphere { 0, 1 }\n", NB_GAMMA_SRGB, 1, 188},
	};
	static const char *const names[] = {"none", "power", "srgb"};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		struct nb_scene *s = ok_scene(cases[i].text, "encoding");
		if (!s)
			continue;
		struct nb_encoding e = nb_scene_encoding(s);
		int ok = e.mode == cases[i].mode &&
			 (cases[i].mode == NB_GAMMA_NONE || e.assumed_gamma == cases[i].assumed_gamma);
		if (!tap_ok(ok, "encoding %s, assumed_gamma %g (case %zu)", names[cases[i].mode],
			    cases[i].assumed_gamma, i))
			printf("# got %s, assumed_gamma %g\n", names[e.mode], e.assumed_gamma);
		int code = (int)floor(nb_encoding_apply(&e, 0.5) * 255 + 0.5);
		tap_ok(code == cases[i].code, "rgb 0.5 written as %d, as povray (case %zu; got %d)",
		       cases[i].code, i, code);
		nb_scene_free(s);
	}
}

/* Macros, #for, #switch and arrays with the real grammar: the language layer hands it
 * tokens. */
static void test_language(void)
{
	struct nb_scene *s = ok_scene(
		"#version 3.7;\n"
		"#macro Ball(P, R) sphere { P, R pigment { rgb 1 } } #end\n"
		"#declare Rad = array[3] {0.5, 1, 1.5}\n"
		"#for (I, 0, 2)\n"
		"  #switch (I)\n"
		"    #case (1) object { Ball(<I, 0, 0>, Rad[I]) translate y } #break\n"
		"    #else Ball(<I, 0, 0>, Rad[I])\n"
		"  #end\n"
		"#end\n"
		"camera { location -5*z look_at 0 }\n",
		"macros, #for, #switch and arrays building objects");
	if (!s)
		return;
	int ok = s->n_objects == 3;
	for (int i = 0; ok && i < 3; i++) {
		const struct nb_object *o = s->objects[i];
		ok = o->kind == NB_SHAPE_SPHERE && o->u.sphere.radius == 0.5 * (i + 1);
		nb_vec3 c = image(o, o->u.sphere.center);
		ok = ok && near3(c, V(i, i == 1 ? 1 : 0, 0), 1e-12);
	}
	tap_ok(ok, "three spheres, radii from the array, the middle one moved up");
	nb_scene_free(s);

	/* The standard include files issue 3 names, read unmodified from POV-Ray's include
	 * folder. stones.inc and skies.inc use colors.inc's names without including it, as in
	 * POV-Ray, so colors.inc comes first. */
	static const char *const incs[] = {
		"colors.inc", "consts.inc", "strings.inc", "finish.inc", "textures.inc", "shapes.inc",
		"shapes_old.inc", "transforms.inc", "math.inc", "functions.inc", "stones.inc",
		"woods.inc", "metals.inc", "glass.inc", "skies.inc", "rand.inc", "arrays.inc",
		"golds.inc"
	};
	for (size_t i = 0; i < sizeof incs / sizeof incs[0]; i++) {
		char text[200], what[64];
		snprintf(text, sizeof text, "#version 3.7; #include \"colors.inc\" #include \"%s\"\n"
			 "camera { location -5*z look_at 0 }", incs[i]);
		snprintf(what, sizeof what, "POV-Ray's %s", incs[i]);
		nb_scene_free(ok_scene(text, what));
	}
}

int main(void)
{
	test_shapes();
	test_transforms();
	test_pigment_order();
	test_csg();
	test_declare_copy();
	test_declare_layers();
	test_identifiers();
	test_flags();
	test_finish();
	test_camera();
	test_camera_count();
	test_lights();
	test_settings();
	test_noise_generator();
	test_encoding();
	test_errors();
	test_include();
	test_warnings();
	test_language();
	return tap_done();
}
