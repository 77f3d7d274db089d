/* test_texture.c: pigments, normals, textures and sky_sphere as the renderer evaluates them
 * (src/texture/pigment.c, image_map.c, normal.c, texture.c, and render/trace.c's sky), built
 * directly from the scene structures: blending at and between colour map entries, the
 * default maps on the whole pigment path (the map search itself is test_map's), average,
 * pigment_map entries evaluated at the parent's warped point, image_map coordinates on a tiny in-memory
 * image, normal perturbation against analytic answers, texture-map leaves and the
 * sky_sphere layering measured with povray. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "math/transform.h"
#include "texture/texture.h"
#include "render/render_int.h"
#include "scene/scene.h"
#include "tap.h"

static struct nb_color rgb(double r, double g, double b) { return (struct nb_color){r, g, b, 0, 0}; }

static int color_near(struct nb_color got, struct nb_color want, double tol, const char *what)
{
	int ok = fabs(got.r - want.r) <= tol && fabs(got.g - want.g) <= tol &&
		 fabs(got.b - want.b) <= tol && fabs(got.f - want.f) <= tol &&
		 fabs(got.t - want.t) <= tol;
	if (!tap_ok(ok, "%s", what))
		printf("# got <%.6g,%.6g,%.6g,%.6g,%.6g>, want <%.6g,%.6g,%.6g,%.6g,%.6g>\n", got.r,
		       got.g, got.b, got.f, got.t, want.r, want.g, want.b, want.f, want.t);
	return ok;
}

static int vec_near(nb_vec3 got, nb_vec3 want, double tol, const char *what)
{
	int ok = fabs(got.x - want.x) <= tol && fabs(got.y - want.y) <= tol &&
		 fabs(got.z - want.z) <= tol;
	if (!tap_ok(ok, "%s", what))
		printf("# got <%.9g,%.9g,%.9g>, want <%.9g,%.9g,%.9g>\n", got.x, got.y, got.z,
		       want.x, want.y, want.z);
	return ok;
}

/* ---- pattern pigments ---- */

static struct nb_pigment gradient_pigment(const struct nb_map *map)
{
	struct nb_pigment pg = {0};
	pg.kind = NB_PIGMENT_PATTERN;
	nb_pattern_init(&pg.pattern, NB_PAT_GRADIENT, 2);
	pg.pattern.u.gradient = nb_v3(1, 0, 0);
	pg.map = map;
	return pg;
}

static void test_color_map(void)
{
	struct nb_map_entry e[3] = {{.value = 0.2f, .color = {1, 0, 0, 0, 0}},
				    {.value = 0.6f, .color = {0, 0, 1, 0.5, 0}},
				    {.value = 0.6f, .color = {0, 1, 0, 0, 0.25}}};
	struct nb_map map = {NB_MAP_COLOR, 3, e, 0};
	struct nb_pigment pg = gradient_pigment(&map);
	color_near(nb_pigment_eval(&pg, nb_v3(0.1, 5, 7)), rgb(1, 0, 0), 1e-12,
		   "color_map: below the first entry");
	double w = (0.5 - (double)0.2f) / ((double)0.6f - (double)0.2f);
	color_near(nb_pigment_eval(&pg, nb_v3(0.5, 0, 0)),
		   (struct nb_color){1 - w, 0, w, 0.5 * w, 0}, 1e-12,
		   "color_map: filter blends with the colour between entries");
	color_near(nb_pigment_eval(&pg, nb_v3(0.8, 0, 0)), (struct nb_color){0, 1, 0, 0, 0.25},
		   1e-12, "color_map: above a hard step, the last entry");
	/* gradient x wraps: x = 1.3 reads 0.3 */
	w = (0.3 - (double)0.2f) / ((double)0.6f - (double)0.2f);
	color_near(nb_pigment_eval(&pg, nb_v3(1.3, 0, 0)), (struct nb_color){1 - w, 0, w, 0.5 * w, 0},
		   1e-9, "color_map: the pattern's value wraps before the lookup");
}

static void test_default_maps(void)
{
	/* The whole path: a checker pigment without a list uses the default colours. */
	struct nb_pigment pg = {0};
	pg.kind = NB_PIGMENT_PATTERN;
	nb_pattern_init(&pg.pattern, NB_PAT_CHECKER, 2);
	color_near(nb_pigment_eval(&pg, nb_v3(0.5, 0.5, 0.5)), rgb(0, 0, 1), 0,
		   "checker pigment without colours: blue at the origin's block");
	color_near(nb_pigment_eval(&pg, nb_v3(1.5, 0.5, 0.5)), rgb(0, 1, 0), 0,
		   "checker pigment without colours: green next to it");
}

static struct nb_pigment solid(struct nb_color c)
{
	struct nb_pigment pg = {0};
	pg.kind = NB_PIGMENT_SOLID;
	pg.color = c;
	return pg;
}

static void test_pigment_map_and_average(void)
{
	/* pigment { gradient x pigment_map { [0 gradient x] [1 rgb 1] } scale 2 }: the
	 * entry sees the parent's warped point (x/2), as in POV-Ray. */
	struct nb_pigment inner = gradient_pigment(NULL);
	struct nb_pigment white = solid(rgb(1, 1, 1));
	struct nb_map_entry e[2] = {{.value = 0, .pigment = &inner}, {.value = 1, .pigment = &white}};
	struct nb_map map = {NB_MAP_PIGMENT, 2, e, 0};
	struct nb_pigment pg = gradient_pigment(&map);
	struct nb_warp scale = {.kind = NB_WARP_TRANSFORM};
	nb_transform_scale(&scale.u.trans, nb_v3(2, 2, 2));
	pg.pattern.warps = &scale;
	pg.pattern.n_warps = 1;
	/* x = 0.5: parent value 0.25; inner at 0.25 gives 0.25 grey; blend 0.75*0.25 + 0.25 */
	double want = 0.75 * 0.25 + 0.25;
	color_near(nb_pigment_eval(&pg, nb_v3(0.5, 0, 0)), rgb(want, want, want), 1e-12,
		   "pigment_map: entries evaluated at the parent's warped point, blended");

	struct nb_pigment red = solid(rgb(1, 0, 0)), blue = solid((struct nb_color){0, 0, 1, 0, 1});
	struct nb_map_entry ae[2] = {{.value = 1, .pigment = &red}, {.value = 3, .pigment = &blue}};
	struct nb_map amap = {NB_MAP_PIGMENT, 2, ae, 1};
	struct nb_pigment avg = {0};
	avg.kind = NB_PIGMENT_PATTERN;
	nb_pattern_init(&avg.pattern, NB_PAT_AVERAGE, 2);
	avg.map = &amap;
	color_near(nb_pigment_eval(&avg, nb_v3(3, 4, 5)), (struct nb_color){0.25, 0, 0.75, 0, 0.75},
		   1e-12, "average: entries weighted by their values");

	struct nb_map_entry le[2] = {{.value = 0, .pigment = &red}, {.value = 1, .pigment = &blue}};
	struct nb_map lmap = {NB_MAP_PIGMENT, 2, le, 1};
	struct nb_pigment chk = {0};
	chk.kind = NB_PIGMENT_PATTERN;
	nb_pattern_init(&chk.pattern, NB_PAT_CHECKER, 2);
	chk.map = &lmap;
	color_near(nb_pigment_eval(&chk, nb_v3(-0.5, 0.5, 0.5)), blue.color, 0,
		   "checker pigment list: second block");
}

/* ---- image_map ---- */

static void test_image_map(void)
{
	/* 2x2, row 0 at the top: red, green / blue, grey 0.5 with alpha 0.5, as
	 * nb_image_read_png returns file values (straight alpha, not decoded). */
	float px[16] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 0.5f, 0.5f, 0.5f, 0.5f};
	struct nb_image img = {.width = 2, .height = 2, .rgba = px, .values = NB_VALUES_SRGB};
	struct nb_image_map im = {.image = &img};
	struct nb_color c;
	nb_image_map_eval(&im, nb_v3(0.25, 0.25, 0), &c);
	color_near(c, rgb(0, 0, 1), 0, "planar: lower left of the unit square is the bottom row");
	nb_image_map_eval(&im, nb_v3(0.25, 0.75, 9), &c);
	color_near(c, rgb(1, 0, 0), 0, "planar: y up, z ignored (top left)");
	nb_image_map_eval(&im, nb_v3(0.75, 0.25, 0), &c);
	const double g = pow((0.5 + 0.055) / 1.055, 2.4); /* sRGB decoding of 0.5 */
	color_near(c, (struct nb_color){g, g, g, 0, 0.5}, 1e-7,
		   "alpha becomes transmit, colour decoded by the sRGB curve");
	im.gamma = 1.0f;
	nb_image_map_eval(&im, nb_v3(0.75, 0.25, 0), &c);
	color_near(c, (struct nb_color){0.5, 0.5, 0.5, 0, 0.5}, 1e-7, "gamma 1: the file values");
	{
		/* Every value an image can hold (v16 / 65535, 8-bit files as v8 * 257): decoded
		 * through the map, bit for bit what the curve gives, with gamma 1 and with the sRGB
		 * table of 8-bit values (the fast paths of image_map.c's decode). */
		float one[4] = {0, 0, 0, 1};
		struct nb_image img1 = {.width = 1, .height = 1, .rgba = one, .values = NB_VALUES_SRGB};
		struct nb_image_map m1 = {.image = &img1};
		int ok1 = 1, ok2 = 1;
		volatile double p1 = 1.0;
		for (int k = 0; k <= 65535; k++) {
			one[0] = (float)k / 65535.0f;
			double x = one[0];
			m1.gamma = 1.0f;
			nb_image_map_eval(&m1, nb_v3(0.5, 0.5, 0), &c);
			if (c.r != pow(x, p1))
				ok1 = 0;
			m1.gamma = 0.0f;
			nb_image_map_eval(&m1, nb_v3(0.5, 0.5, 0), &c);
			if (c.r != (x <= 0.04045 ? x / 12.92 : pow((x + 0.055) / 1.055, 2.4)))
				ok2 = 0;
		}
		tap_ok(ok1, "gamma 1 decodes all 65536 image values as pow(v, 1)");
		tap_ok(ok2, "the sRGB curve decodes all 65536 image values as the formula");
	}
	im.gamma = 0.0f;
	nb_image_map_eval(&im, nb_v3(1.75, -0.25, 0), &c);
	color_near(c, rgb(0, 1, 0), 0, "planar repeats");
	im.once = 1;
	int on = nb_image_map_eval(&im, nb_v3(1.75, 0.75, 0), &c);
	tap_ok(!on && c.t == 1.0, "once: off the square nothing (transmit 1)");
	im.once = 0;
	im.interpolate = 2;
	nb_image_map_eval(&im, nb_v3(0.5, 0.5, 0), &c);
	color_near(c, (struct nb_color){(1 + g) / 4, (1 + g) / 4, (1 + g) / 4, 0, 0.125}, 1e-6,
		   "interpolate 2 at the centre: mean of the four pixels");
	im.interpolate = 0;
	im.transmit_all = 0.25f;
	im.filter_all = 0.5f;
	nb_image_map_eval(&im, nb_v3(0.25, 0.25, 0), &c);
	color_near(c, (struct nb_color){0, 0, 1, 0.5, 0.25}, 1e-7, "filter all / transmit all add");
	im.transmit_all = im.filter_all = 0;
	im.map_type = 1;
	/* spherical: +x is u = 0, the equator v = 1/2; -z is u = 3/4 (right column) */
	nb_image_map_eval(&im, nb_v3(0, 0.3, -1), &c);
	color_near(c, rgb(0, 1, 0), 0, "spherical: upper half, u = 3/4 is the top right pixel");
}

/* ---- normals ---- */

static void test_normals(void)
{
	struct nb_normal nm = {0};
	nb_pattern_init(&nm.pattern, NB_PAT_BUMPS, 2);
	nm.amount = 0.0;
	nm.accuracy = 0.02f;
	nb_vec3 n = nb_v3_norm(nb_v3(0.3, -0.2, -1));
	vec_near(nb_normal_perturb(&nm, n, nb_v3(0.37, 1.2, -3.1)), n, 1e-15,
		 "bumps with amount 0: the normal unchanged");
	nm.amount = 0.5;
	nb_vec3 b = nb_normal_perturb(&nm, n, nb_v3(0.37, 1.2, -3.1));
	tap_ok(fabs(nb_v3_len(b) - 1.0) < 1e-12 && nb_v3_dot(b, n) < 1.0 - 1e-6,
	       "bumps 0.5: a different unit normal");

	/* gradient x slope: the four tetrahedron samples give exactly -amount*0.1333 along x
	 * (sum of v v^T over the tetrahedron is 4/3 I), whatever the accuracy. */
	nb_pattern_init(&nm.pattern, NB_PAT_GRADIENT, 2);
	nm.pattern.u.gradient = nb_v3(1, 0, 0);
	nm.amount = 0.5;
	nb_vec3 z = nb_v3(0, 0, -1);
	nb_vec3 want = nb_v3_norm(nb_v3(-0.5 * 5.0 * 0.02 * 4.0 / 3.0, 0, -1));
	vec_near(nb_normal_perturb(&nm, z, nb_v3(0.4, 0.1, 0)), want, 1e-7,
		 "gradient x normal tilts against the gradient, analytic size");
	nm.accuracy = 0.05f;
	vec_near(nb_normal_perturb(&nm, z, nb_v3(0.4, 0.1, 0)), want, 1e-7,
		 "the slope normal does not depend on accuracy for a linear pattern");
	nm.accuracy = 0.02f;
	/* scale 2: POV-Ray scales bumps with the pattern (the tilt relative to the normal stays);
	 * with no_bump_scale the raw sum goes back through the transform and the tilt halves. */
	struct nb_warp scale = {.kind = NB_WARP_TRANSFORM};
	nb_transform_scale(&scale.u.trans, nb_v3(2, 2, 2));
	nm.pattern.warps = &scale;
	nm.pattern.n_warps = 1;
	vec_near(nb_normal_perturb(&nm, z, nb_v3(0.4, 0.1, 0)), want, 1e-7,
		 "scale 2: bumps scale with the pattern, the same tilt");
	nm.no_bump_scale = 1;
	vec_near(nb_normal_perturb(&nm, z, nb_v3(0.4, 0.1, 0)),
		 nb_v3(-0.5 * 0.1333333333333333 / 2.0, 0, -1), 1e-7,
		 "no_bump_scale: the tilt halves under scale 2");
	nm.no_bump_scale = 0;
	nm.pattern.n_warps = 0;
	/* slope_map { [0 <0.5, 0>] [1 <0.5, 0>] }: constant height, no tilt */
	struct nb_map_entry se[2] = {{.value = 0, .slope = {0.5, 0}}, {.value = 1, .slope = {0.5, 0}}};
	struct nb_map smap = {NB_MAP_SLOPE, 2, se, 0};
	nm.map = &smap;
	vec_near(nb_normal_perturb(&nm, z, nb_v3(0.4, 0.1, 0)), z, 1e-8,
		 "slope_map of constant height: no perturbation");
	nm.map = NULL;
	/* normal_map: [0 gradient x] [1 gradient x] gives the same tilt */
	struct nb_normal sub = nm;
	struct nb_map_entry ne[2] = {{.value = 0, .normal = &sub}, {.value = 1, .normal = &sub}};
	struct nb_map nmap = {NB_MAP_NORMAL, 2, ne, 0};
	struct nb_normal parent = nm;
	nb_pattern_init(&parent.pattern, NB_PAT_GRADIENT, 2);
	parent.pattern.u.gradient = nb_v3(0, 1, 0);
	parent.map = &nmap;
	want = nb_v3_norm(nb_v3(-0.5 * 0.1333333333333333, 0, -1));
	vec_near(nb_normal_perturb(&parent, z, nb_v3(0.4, 0.3, 0)), want, 1e-7,
		 "normal_map with equal entries: the entries' perturbation");
}

static void test_bump_map(void)
{
	/* A flat image gives the unperturbed normal; a ramp along x tilts it against the ramp. */
	float px[4 * 9];
	for (int i = 0; i < 9; i++) {
		px[4 * i] = px[4 * i + 1] = px[4 * i + 2] = 0.25f;
		px[4 * i + 3] = 1.0f;
	}
	struct nb_image img = {.width = 3, .height = 3, .rgba = px, .values = NB_VALUES_SRGB};
	struct nb_image_map im = {.image = &img};
	struct nb_normal nm = {0};
	nb_pattern_init(&nm.pattern, NB_PAT_NONE, 2);
	nm.is_bump_map = 1;
	nm.image = &im;
	nm.amount = 2.0;
	nb_vec3 n = nb_v3_norm(nb_v3(0.2, 0.9, -0.3));
	vec_near(nb_normal_perturb(&nm, n, nb_v3(0.5, 0.5, 0)), n, 1e-12,
		 "bump_map of a flat image: the normal unchanged");
	for (int i = 0; i < 9; i++)
		px[4 * i] = px[4 * i + 1] = px[4 * i + 2] = (float)(i % 3) / 2.0f;
	nb_vec3 up = nb_v3(0, 0, -1);
	nb_vec3 b = nb_normal_perturb(&nm, up, nb_v3(0.5, 0.5, 0));
	tap_ok(fabs(nb_v3_len(b) - 1.0) < 1e-12 && fabs(b.x) > 0.1,
	       "bump_map of a ramp along x tilts the normal in x (%g, %g, %g)", b.x, b.y, b.z);
}

/* ---- patterned textures ---- */

/* nb_texture_leaves' visitor for the tests: keeps the first 4 leaves, counts them all and
 * sums their weights and depths. */
struct leaves_seen {
	struct nb_texture_leaf first[4];
	int n, deepest;
	double weight;
};

static void see_leaf(const struct nb_texture_leaf *leaf, void *user)
{
	struct leaves_seen *ls = user;
	if (ls->n < 4)
		ls->first[ls->n] = *leaf;
	ls->n++;
	ls->weight += leaf->weight;
	int depth = 0;
	for (const struct nb_texture_parent *pa = leaf->parents; pa; pa = pa->up)
		depth++;
	if (depth != leaf->n_parents)
		ls->deepest = -1000000;
	else if (depth > ls->deepest)
		ls->deepest = depth;
}

static struct leaves_seen leaves_of(const struct nb_texture *tex)
{
	struct leaves_seen ls = {.n = 0};
	nb_texture_leaves(tex, nb_v3(0.3, 0, 0), see_leaf, &ls);
	return ls;
}

static void test_texture_leaves(void)
{
	struct nb_texture a = {0}, b = {0};
	struct nb_pattern pat;
	nb_pattern_init(&pat, NB_PAT_GRADIENT, 2);
	pat.u.gradient = nb_v3(1, 0, 0);
	struct nb_map_entry e[2] = {{.value = 0, .texture = &a}, {.value = 1, .texture = &b}};
	struct nb_map map = {NB_MAP_TEXTURE, 2, e, 0};
	struct nb_texture tm = {.pattern = &pat, .map = &map};
	struct leaves_seen ls = leaves_of(&tm);
	tap_ok(ls.n == 2 && ls.first[0].tex == &b && fabs(ls.first[0].weight - 0.3) < 1e-12 &&
		       ls.first[1].tex == &a && fabs(ls.first[1].weight - 0.7) < 1e-12 &&
		       ls.first[0].n_parents == 1 && ls.first[0].parents->pattern == &pat,
	       "texture_map: both entries with weights 0.3 / 0.7");
	ls = leaves_of(&a);
	tap_ok(ls.n == 1 && ls.first[0].tex == &a && ls.first[0].weight == 1.0 &&
		       ls.first[0].n_parents == 0 && ls.first[0].parents == NULL,
	       "a plain texture is its own leaf");

	/* No limit on leaves or depth (there were 16 leaves and 8 levels, beyond which entries
	 * and their weight were lost): an average of two averages of two ..., 10 levels deep,
	 * resolves to 1024 leaves of weight 1/1024, each under 10 parents. */
	struct nb_pattern avg;
	nb_pattern_init(&avg, NB_PAT_AVERAGE, 2);
	struct nb_texture levels[11] = {{0}};
	struct nb_map_entry le[10][2];
	struct nb_map lm[10];
	for (int k = 1; k <= 10; k++) {
		le[k - 1][0] = (struct nb_map_entry){.value = 1, .texture = &levels[k - 1]};
		le[k - 1][1] = (struct nb_map_entry){.value = 1, .texture = &levels[k - 1]};
		lm[k - 1] = (struct nb_map){NB_MAP_TEXTURE, 2, le[k - 1], 0};
		levels[k] = (struct nb_texture){.pattern = &avg, .map = &lm[k - 1]};
	}
	ls = leaves_of(&levels[10]);
	tap_ok(ls.n == 1024 && fabs(ls.weight - 1.0) < 1e-12 && ls.deepest == 10 &&
		       ls.first[0].tex == &levels[0] && ls.first[0].weight == 1.0 / 1024,
	       "10 nested averages of 2: 1024 leaves of weight 1/1024, 10 parents each (%d leaves, "
	       "weight %g, depth %d)", ls.n, ls.weight, ls.deepest);
}

/* ---- sky_sphere ---- */

static void sky_color(struct nb_scene *sc, struct nb_rgb *col, double *transm)
{
	struct nb_tracer t;
	nb_tracer_init(&t, sc, 0);
	struct nb_path path = {0};
	path.ray.o = nb_v3(0, 0, 0);
	path.ray.d = nb_v3(0, 0, 1);
	nb_trace_ray(&t, &path, 1.0, 0, col, transm);
	nb_tracer_release(&t);
}

static void test_sky(void)
{
	struct nb_scene *sc = nb_scene_new();
	struct nb_pigment red = solid(rgb(1, 0, 0)), blue = solid((struct nb_color){0, 0, 1, 0, 0.5});
	struct nb_pigment *sky[2] = {&red, &blue};
	sc->sky = sky;
	sc->n_sky = 2;
	sc->language_version = 3.7;
	sc->background = rgb(0, 1, 0);
	struct nb_rgb c;
	double tr;
	sky_color(sc, &c, &tr);
	/* povray: sky_sphere { pigment { rgb red } pigment { rgbt <0,0,1,.5> } } */
	color_near((struct nb_color){c.r, c.g, c.b, 0, tr}, (struct nb_color){0.5, 0, 0.5, 0, 0},
		   1e-12, "sky_sphere: the last pigment on top, the first seen through it");
	struct nb_pigment b2 = solid((struct nb_color){0, 0, 1, 0, 0.5});
	sky[0] = &b2;
	sc->n_sky = 1;
	sc->background = (struct nb_color){0, 1, 0, 0, 0.5};
	sky_color(sc, &c, &tr);
	/* povray -UA: <0, .25, .5>; +UA alpha .75 */
	color_near((struct nb_color){c.r, c.g, c.b, 0, tr}, (struct nb_color){0, 0.25, 0.5, 0, 0.25},
		   1e-12, "sky_sphere over a transmitting background, alpha as povray writes it");
	sc->sky = NULL;
	sc->n_sky = 0;
	nb_scene_free(sc);
}

int main(void)
{
	test_color_map();
	test_default_maps();
	test_pigment_map_and_average();
	test_image_map();
	test_normals();
	test_bump_map();
	test_texture_leaves();
	test_sky();
	return tap_done();
}
