/* test_build.c: scenes built in C through the public API (nimbus/scene.h, src/scene/build.c)
 * against the same scenes written in the scene language: camera, lights, every shape, CSG
 * with transforms, solid and pattern pigments, finishes, a container of scattering and
 * emitting media with a patterned density, atmospheric media, background - each pair
 * rendered with nb_render and compared value for value (the images must be identical) -
 * and the builder's refusals. */
#include <math.h>
#include <string.h>

#include "nimbus/render.h"
#include "nimbus/scene.h"
#include "nimbus/transfer.h"
#include "scene_text.h"
#include "tap.h"

enum { W = 48, H = 36 };

static struct nb_image *render(const struct nb_scene *s)
{
	struct nb_render_options o;
	struct nb_error err;
	struct nb_image *img = NULL;
	nb_render_options_init(&o);
	o.width = W;
	o.height = H;
	o.threads = 2;
	if (nb_render(s, &o, &img, NULL, &err) != NB_OK)
		printf("# render: %s\n", err.message);
	return img;
}

/* Renders the built scene (prepared here) and the scene text; both must be identical. */
static void same_image(struct nb_scene *built, const char *text, const char *what)
{
	struct nb_error err;
	nb_error_clear(&err);
	int st = nb_scene_prepare(built, &err);
	struct nb_scene *ref = load(text, &err);
	if (st || !ref)
		printf("# %s: %s\n", what, err.message);
	struct nb_image *a = st ? NULL : render(built), *b = ref ? render(ref) : NULL;
	int same = a && b, lit = 0;
	double worst = 0;
	for (int i = 0; same && i < W * H * 4; i++) {
		double d = fabs((double)a->rgba[i] - (double)b->rgba[i]);
		worst = d > worst ? d : worst;
		lit |= a->rgba[i] != 0 && i % 4 != 3;
	}
	if (!tap_ok(same && worst == 0 && lit, "%s: the built scene renders as its text", what))
		printf("# largest difference %g, image %s\n", worst, lit ? "lit" : "black");
	nb_image_free(a);
	nb_image_free(b);
	nb_scene_free(ref);
	nb_scene_free(built);
}

static struct nb_color rgb(double r, double g, double b)
{
	return (struct nb_color){r, g, b, 0, 0};
}

static nb_vec3 v(double x, double y, double z)
{
	return (nb_vec3){x, y, z};
}

static void camera(struct nb_scene *s, nb_vec3 loc, nb_vec3 at, double angle)
{
	struct nb_camera_desc c;
	nb_camera_desc_init(&c);
	c.location = loc;
	c.look_at = at;
	c.angle = angle;
	nb_scene_set_camera(s, &c, NULL);
}

static void point_light(struct nb_scene *s, nb_vec3 at, double k)
{
	struct nb_light_desc l;
	nb_light_desc_init(&l, NB_LIGHT_POINT);
	l.location = at;
	l.color = (struct nb_rgb){k, k, k};
	nb_scene_add_light(s, &l, NULL);
}

static struct nb_object *add(struct nb_scene *s, struct nb_object *o, struct nb_color c)
{
	nb_object_set_color(o, c, NULL);
	nb_scene_add_object(s, o, NULL);
	return o;
}

static void test_shapes(void)
{
	struct nb_scene *s = nb_scene_new();
	camera(s, v(0, 2, -6), v(0, 0.5, 0), 60);
	point_light(s, v(5, 8, -6), 1);
	nb_scene_set_background(s, rgb(0.1, 0.2, 0.3));
	add(s, nb_object_plane(s, v(0, 2, 0), -1, NULL), rgb(0.8, 0.8, 0.8));
	add(s, nb_object_sphere(s, v(-2, 0.5, 0), 0.7, NULL), rgb(1, 0.2, 0.2));
	add(s, nb_object_box(s, v(-0.5, -0.5, -0.5), v(0.3, 0.6, 0.4), NULL), rgb(0.2, 1, 0.2));
	add(s, nb_object_cylinder(s, v(1.5, -1, 0), v(1.5, 1, 0.5), 0.4, 0, NULL), rgb(0.2, 0.2, 1));
	add(s, nb_object_cone(s, v(2.8, -1, 0), 0.6, v(2.8, 1, 0), 0.1, 1, NULL), rgb(1, 1, 0.2));
	add(s, nb_object_disc(s, v(0, 1.5, 1), v(0, 0.3, -1), 0.8, 0.3, NULL), rgb(1, 0.5, 0));
	struct nb_object *t = nb_object_torus(s, 0.6, 0.15, NULL);
	struct nb_transform rot, mv, place;
	nb_transform_rotate(&rot, v(70, 0, 20));
	nb_transform_translate(&mv, v(-1.2, 1.6, 0.5));
	nb_transform_compose(&place, &rot, &mv);
	nb_object_transform(t, &place, NULL);
	add(s, t, rgb(0.6, 0.2, 1));
	same_image(s,
		   "#version 3.7;\n"
		   "camera { location <0,2,-6> look_at <0,0.5,0> angle 60 }\n"
		   "light_source { <5,8,-6> rgb 1 }\n"
		   "background { rgb <0.1,0.2,0.3> }\n"
		   "plane { <0,2,0>, -1 pigment { rgb 0.8 } }\n"
		   "sphere { <-2,0.5,0>, 0.7 pigment { rgb <1,0.2,0.2> } }\n"
		   "box { <-0.5,-0.5,-0.5>, <0.3,0.6,0.4> pigment { rgb <0.2,1,0.2> } }\n"
		   "cylinder { <1.5,-1,0>, <1.5,1,0.5>, 0.4 pigment { rgb <0.2,0.2,1> } }\n"
		   "cone { <2.8,-1,0>, 0.6, <2.8,1,0>, 0.1 open pigment { rgb <1,1,0.2> } }\n"
		   "disc { <0,1.5,1>, <0,0.3,-1>, 0.8, 0.3 pigment { rgb <1,0.5,0> } }\n"
		   "torus { 0.6, 0.15 rotate <70,0,20> translate <-1.2,1.6,0.5> "
		   "pigment { rgb <0.6,0.2,1> } }\n",
		   "camera, light, background and every shape");
}

static void test_csg_and_surfaces(void)
{
	struct nb_error err;
	struct nb_scene *s = nb_scene_new();
	camera(s, v(1, 3, -5), v(0, 0, 0), 0);
	struct nb_light_desc spot;
	nb_light_desc_init(&spot, NB_LIGHT_SPOT);
	spot.location = v(-3, 6, -4);
	spot.point_at = v(0, 0, 0);
	spot.radius = 15;
	spot.falloff = 25;
	spot.tightness = 5;
	nb_scene_add_light(s, &spot, NULL);
	point_light(s, v(4, 2, -3), 0.4);

	/* difference { box sphere } under a union with a cylinder, the union turned */
	struct nb_object *kids[2] = {nb_object_box(s, v(-1, -1, -1), v(1, 1, 1), NULL),
				     nb_object_sphere(s, v(0, 0, 0), 1.3, NULL)};
	struct nb_object *diff = nb_object_csg(s, NB_CSG_DIFFERENCE, kids, 2, NULL);
	struct nb_object *bar = nb_object_cylinder(s, v(-2, 0, 0), v(2, 0, 0), 0.3, 0, NULL);
	nb_object_set_color(bar, rgb(0.9, 0.9, 0.2), NULL);
	struct nb_object *both[2] = {diff, bar};
	struct nb_object *u = nb_object_csg(s, NB_CSG_UNION, both, 2, NULL);
	struct nb_transform r;
	nb_transform_rotate(&r, v(0, 30, 10));
	nb_object_transform(u, &r, NULL);
	struct nb_finish f;
	nb_finish_init(&f);
	f.phong = 0.8;
	f.phong_size = 60;
	f.diffuse = 0.7;
	f.ambient = (struct nb_rgb){0.05, 0.05, 0.05};
	nb_object_set_color(u, rgb(0.3, 0.6, 1), NULL);
	nb_object_set_finish(u, &f, NULL);
	nb_scene_add_object(s, u, NULL);

	/* a floor with a checker pattern and a bozo sphere through a colour map */
	struct nb_density_pool *pool = nb_scene_density_pool(s);
	struct nb_pattern *ck = nb_pattern_new(pool, NB_PAT_CHECKER, &err);
	const struct nb_color_entry cmap[2] = {{0, rgb(1, 1, 1)}, {1, rgb(0.1, 0.1, 0.1)}};
	struct nb_object *floor = nb_object_plane(s, v(0, 1, 0), -1.5, NULL);
	nb_object_set_pigment(floor, ck, cmap, 2, NULL);
	nb_scene_add_object(s, floor, NULL);
	struct nb_pattern *bz = nb_pattern_new(pool, NB_PAT_BOZO, &err);
	struct nb_transform sc, mv;
	nb_transform_scale(&sc, v(0.3, 0.3, 0.3));
	nb_pattern_transform(bz, &sc, NULL);
	nb_pattern_set_turbulence(bz, v(0.5, 0.5, 0.5), NULL, NULL);
	const struct nb_color_entry bmap[3] = {{0, rgb(1, 0, 0)}, {0.5, rgb(1, 1, 0)},
					       {1, rgb(0, 0.4, 1)}};
	struct nb_object *ball = nb_object_sphere(s, v(0, 0, 0), 0.6, NULL);
	nb_transform_translate(&mv, v(-2.2, -0.9, 0.5));
	nb_object_transform(ball, &mv, NULL);
	nb_object_set_pigment(ball, bz, bmap, 3, NULL);
	nb_scene_add_object(s, ball, NULL);
	/* merge and intersection, with a default-map pattern and an inverted child */
	struct nb_object *m2[2] = {nb_object_sphere(s, v(2, -1, 0), 0.5, NULL),
				   nb_object_sphere(s, v(2.4, -1, 0), 0.5, NULL)};
	struct nb_object *merge = nb_object_csg(s, NB_CSG_MERGE, m2, 2, NULL);
	nb_object_set_pigment(merge, nb_pattern_new(pool, NB_PAT_WOOD, &err), NULL, 0, NULL);
	nb_scene_add_object(s, merge, NULL);
	struct nb_object *c2[2] = {nb_object_box(s, v(-0.5, 1, -0.5), v(0.5, 2, 0.5), NULL),
				   nb_object_sphere(s, v(0, 1.5, 0), 0.55, NULL)};
	nb_object_invert(c2[1]);
	struct nb_object *isect = nb_object_csg(s, NB_CSG_INTERSECTION, c2, 2, NULL);
	nb_object_set_color(isect, rgb(0.7, 0.3, 0.5), NULL);
	nb_scene_add_object(s, isect, NULL);

	same_image(s,
		   "#version 3.7;\n"
		   "camera { location <1,3,-5> look_at <0,0,0> }\n"
		   "light_source { <-3,6,-4> rgb 1 spotlight point_at <0,0,0> radius 15 "
		   "falloff 25 tightness 5 }\n"
		   "light_source { <4,2,-3> rgb 0.4 }\n"
		   "union {\n"
		   "  difference { box { -1, 1 } sphere { 0, 1.3 } }\n"
		   "  cylinder { <-2,0,0>, <2,0,0>, 0.3 pigment { rgb <0.9,0.9,0.2> } }\n"
		   "  rotate <0,30,10>\n"
		   "  pigment { rgb <0.3,0.6,1> }\n"
		   "  finish { phong 0.8 phong_size 60 diffuse 0.7 ambient 0.05 }\n"
		   "}\n"
		   "plane { y, -1.5 pigment { checker rgb 1, rgb 0.1 } }\n"
		   "sphere { 0, 0.6 translate <-2.2,-0.9,0.5>\n"
		   "  pigment { bozo scale 0.3 turbulence 0.5\n"
		   "    color_map { [0 rgb <1,0,0>] [0.5 rgb <1,1,0>] [1 rgb <0,0.4,1>] } } }\n"
		   "merge { sphere { <2,-1,0>, 0.5 } sphere { <2.4,-1,0>, 0.5 } pigment { wood } }\n"
		   "intersection { box { <-0.5,1,-0.5>, <0.5,2,0.5> } "
		   "sphere { <0,1.5,0>, 0.55 inverse } pigment { rgb <0.7,0.3,0.5> } }\n",
		   "CSG, transforms, a spotlight, finishes and pattern pigments");
}

/* A colour map transfer of the scene's pool: (value, rgb) pairs. */
static const struct nb_transfer *color_map(struct nb_density_pool *pool, const float *vrgb, int n)
{
	struct nb_transfer_entry e[8];
	for (int i = 0; i < n; i++)
		e[i] = (struct nb_transfer_entry){.value = vrgb[4 * i],
						  .rgb = {vrgb[4 * i + 1], vrgb[4 * i + 2],
							  vrgb[4 * i + 3]}};
	return nb_transfer_new(pool, NB_TRANSFER_COLOR_MAP, e, n, 0, NULL);
}

static void test_media(void)
{
	struct nb_error err;
	struct nb_scene *s = nb_scene_new();
	struct nb_density_pool *pool = nb_scene_density_pool(s);
	camera(s, v(0, 0.5, -4), v(0, 0, 0), 50);
	point_light(s, v(3, 5, -3), 1);
	nb_scene_set_background(s, rgb(0.05, 0.05, 0.1));

	/* A cloud: scattering (Henyey-Greenstein) and a little emission, its density bozo
	 * with turbulence through a colour map, placed with the container. */
	struct nb_pattern *bz = nb_pattern_new(pool, NB_PAT_BOZO, &err);
	struct nb_transform sc, mv;
	nb_transform_scale(&sc, v(0.4, 0.4, 0.4));
	nb_transform_translate(&mv, v(0.3, 0, 0));
	nb_pattern_transform(bz, &sc, NULL);
	nb_pattern_set_turbulence(bz, v(0.6, 0.6, 0.6), NULL, NULL);
	nb_pattern_transform(bz, &mv, NULL);
	static const float map[] = {0, 0, 0, 0, 0.5, 0.2, 0.2, 0.2, 1, 1, 1, 1};
	struct nb_density_rgb dens = {nb_density_pattern(pool, bz), color_map(pool, map, 3)};
	struct nb_medium m;
	nb_medium_init(&m, 3.7);
	m.scattering[0] = m.scattering[1] = m.scattering[2] = 1.2f;
	m.scatters = 1;
	nb_phase_init(&m.phase, NB_PHASE_HENYEY_GREENSTEIN, 0.4, NULL);
	m.emission[0] = 0.1f;
	m.emission[1] = 0.05f;
	m.densities = &dens;
	m.n_densities = 1;
	m.sampling.intervals = 2;
	struct nb_object *ball = nb_object_sphere(s, v(0, 0, 0), 1, NULL);
	nb_transform_translate(&mv, v(0.3, 0, 0));
	nb_object_transform(ball, &mv, NULL);
	nb_object_set_color(ball, (struct nb_color){1, 1, 1, 0, 1}, NULL);
	nb_object_add_medium(ball, &m, NULL);
	nb_scene_add_object(s, ball, NULL);
	add(s, nb_object_plane(s, v(0, 1, 0), -1.2, NULL), rgb(0.6, 0.6, 0.6));

	/* A thin absorbing atmosphere. */
	struct nb_medium air;
	nb_medium_init(&air, 3.7);
	air.absorption[0] = air.absorption[1] = air.absorption[2] = 0.05f;
	nb_scene_add_medium(s, &air, NULL);

	same_image(s,
		   "#version 3.7;\n"
		   "camera { location <0,0.5,-4> look_at <0,0,0> angle 50 }\n"
		   "light_source { <3,5,-3> rgb 1 }\n"
		   "background { rgb <0.05,0.05,0.1> }\n"
		   "media { absorption 0.05 }\n"
		   "sphere { 0, 1 translate <0.3,0,0> pigment { rgbt <1,1,1,1> } hollow\n"
		   "  interior { media { scattering { 5, 1.2 eccentricity 0.4 } emission <0.1,0.05,0>\n"
		   "    intervals 2\n"
		   "    density { bozo scale 0.4 turbulence 0.6 translate <0.3,0,0>\n"
		   "      color_map { [0 rgb 0] [0.5 rgb 0.2] [1 rgb 1] } } } } }\n"
		   "plane { y, -1.2 pigment { rgb 0.6 } }\n",
		   "a scattering container, a patterned density and atmospheric media");
}

static void test_refusals(void)
{
	struct nb_error err;
	struct nb_scene *s = nb_scene_new();
	nb_error_clear(&err);
	tap_ok(!nb_object_sphere(s, v(0, 0, 0), 0, &err) && err.status == NB_ERR_INVALID,
	       "a sphere of radius 0: \"%s\"", err.message);
	nb_error_clear(&err);
	tap_ok(!nb_object_cylinder(s, v(1, 1, 1), v(1, 1, 1), 1, 0, &err),
	       "a cylinder of length 0: \"%s\"", err.message);
	nb_error_clear(&err);
	tap_ok(!nb_object_plane(s, v(0, 0, 0), 1, &err), "a plane without a normal: \"%s\"",
	       err.message);
	struct nb_object *a = nb_object_sphere(s, v(0, 0, 0), 1, NULL);
	struct nb_object *twice[2] = {a, a};
	nb_error_clear(&err);
	tap_ok(!nb_object_csg(s, NB_CSG_UNION, twice, 2, &err) && strstr(err.message, "again"),
	       "a CSG with one child twice: \"%s\"", err.message);
	tap_ok(nb_scene_add_object(s, a, NULL) == NB_OK, "an object joins the scene");
	nb_error_clear(&err);
	tap_ok(nb_scene_add_object(s, a, &err) == NB_ERR_INVALID &&
		       strstr(err.message, "already placed"),
	       "and only once: \"%s\"", err.message);
	struct nb_object *one[1] = {a};
	nb_error_clear(&err);
	tap_ok(!nb_object_csg(s, NB_CSG_UNION, one, 1, &err), "nor then in a CSG: \"%s\"",
	       err.message);
	struct nb_scene *other = nb_scene_new();
	struct nb_object *b = nb_object_sphere(other, v(0, 0, 0), 1, NULL);
	nb_error_clear(&err);
	tap_ok(nb_scene_add_object(s, b, &err) == NB_ERR_INVALID &&
		       strstr(err.message, "another scene"),
	       "an object of another scene: \"%s\"", err.message);
	nb_scene_free(other);
	struct nb_camera_desc c;
	nb_camera_desc_init(&c);
	c.look_at = c.location;
	nb_error_clear(&err);
	tap_ok(nb_scene_set_camera(s, &c, &err) == NB_ERR_INVALID, "look_at at the camera: \"%s\"",
	       err.message);
	nb_camera_desc_init(&c);
	c.angle = 180;
	nb_error_clear(&err);
	tap_ok(nb_scene_set_camera(s, &c, &err) == NB_ERR_INVALID, "an angle of 180: \"%s\"",
	       err.message);
	struct nb_light_desc l;
	nb_light_desc_init(&l, NB_LIGHT_SPOT);
	l.shadowless = 1;
	nb_error_clear(&err);
	tap_ok(nb_scene_add_light(s, &l, &err) == NB_ERR_INVALID, "a shadowless spotlight: \"%s\"",
	       err.message);
	struct nb_medium m;
	nb_medium_init(&m, 3.7);
	m.sampling.intervals = 0;
	struct nb_object *box = nb_object_box(s, v(0, 0, 0), v(1, 1, 1), NULL);
	nb_object_add_medium(box, &m, NULL);
	nb_scene_add_object(s, box, NULL);
	nb_error_clear(&err);
	tap_ok(nb_scene_prepare(s, &err) == NB_ERR_INVALID && strstr(err.message, "intervals"),
	       "a medium with 0 intervals is refused when prepared: \"%s\"", err.message);
	const struct nb_color_entry disorder[2] = {{0.5, rgb(1, 1, 1)}, {0.2, rgb(0, 0, 0)}};
	nb_error_clear(&err);
	tap_ok(nb_object_set_pigment(box, nb_pattern_new(nb_scene_density_pool(s), NB_PAT_BOZO,
							 NULL),
				     disorder, 2, &err) == NB_OK,
	       "a colour map out of order is accepted, as in POV-Ray: \"%s\"", err.message);
	struct nb_render_options o;
	nb_render_options_init(&o);
	struct nb_image *img = NULL;
	struct nb_scene *unprepared = nb_scene_new();
	nb_error_clear(&err);
	tap_ok(nb_render(unprepared, &o, &img, NULL, &err) == NB_ERR_INVALID && !img &&
		       strstr(err.message, "nb_scene_prepare"),
	       "an unprepared scene is not rendered: \"%s\"", err.message);
	nb_scene_free(unprepared);
	nb_scene_free(s);
}

int main(void)
{
	test_shapes();
	test_csg_and_surfaces();
	test_media();
	test_refusals();
	return tap_done();
}
