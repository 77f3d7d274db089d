/* test_parse_texture.c: the SDL grammar of patterns, maps, pigments, normals, textures,
 * #default and sky_sphere (src/sdl/parse_texture.c, parse_pattern.c, parse_surface.c,
 * parse_image.c), through nb_scene_load_string: the structs the renderer will read.
 *
 * Expected values are POV-Ray 3.7's defaults and rules as documented and as checked with
 * povray 3.7.0.10 where noted. */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "scene/scene.h"
#include "tap.h"

#include "scene_text.h"

#define PLANE "#version 3.7;\nplane { y, 0 "

/* The first object's top texture layer, or NULL. */
static const struct nb_texture *tex0(const struct nb_scene *s)
{
	return s && s->n_objects > 0 ? s->objects[0]->texture : NULL;
}

static const struct nb_pigment *pig0(const struct nb_scene *s)
{
	const struct nb_texture *t = tex0(s);
	return t ? t->pigment : NULL;
}

static int color_is(struct nb_color c, double r, double g, double b, double f, double t)
{
	return fabs(c.r - r) < 1e-6 && fabs(c.g - g) < 1e-6 && fabs(c.b - b) < 1e-6 &&
	       fabs(c.f - f) < 1e-6 && fabs(c.t - t) < 1e-6;
}

static void test_bozo_defaults(void)
{
	struct nb_scene *s = ok_scene(PLANE "pigment { bozo } }", "bozo");
	const struct nb_pigment *pg = pig0(s);
	if (tap_ok(pg && pg->kind == NB_PIGMENT_PATTERN, "bozo is a pattern pigment")) {
		tap_ok(pg->pattern.kind == NB_PAT_BOZO, "kind bozo");
		tap_ok(pg->map == NULL, "no map: the default map");
		tap_near(pg->pattern.frequency, 1, 0, "frequency 1");
		tap_near(pg->pattern.phase, 0, 0, "phase 0");
		tap_ok(pg->pattern.wave == NB_WAVE_RAMP, "ramp wave");
		tap_ok(pg->pattern.noise_generator == 2, "noise generator 2 at #version 3.7");
		tap_ok(pg->pattern.turb_params.octaves == 6 && pg->pattern.turb_params.omega == 0.5f &&
		       pg->pattern.turb_params.lambda == 2.0f, "turbulence defaults 6, 0.5, 2");
		tap_ok(!pg->pattern.has_turb && pg->pattern.n_warps == 0, "no turbulence, no warps");
	}
	nb_scene_free(s);
}


/* The transform a single transform warp holds, applied inverse (world -> pattern). */
static nb_vec3 warp_inv(const struct nb_warp *w, nb_vec3 p)
{
	return nb_transform_inv_point(&w->u.trans, p);
}

static int near3(nb_vec3 a, nb_vec3 b, double tol)
{
	return fabs(a.x - b.x) <= tol && fabs(a.y - b.y) <= tol && fabs(a.z - b.z) <= tol;
}

static void test_modifiers(void)
{
	struct nb_scene *s = ok_scene(PLANE "pigment { bozo turbulence 0.5 octaves 3 omega 0.6 "
				      "lambda 2.5 frequency 2 phase 0.1 sine_wave noise_generator 3 } }",
				      "bozo with modifiers");
	const struct nb_pigment *pg = pig0(s);
	if (pg) {
		const struct nb_pattern *pt = &pg->pattern;
		tap_ok(pt->has_turb && near3(pt->turb, nb_v3(0.5, 0.5, 0.5), 0), "turbulence 0.5 is <.5,.5,.5>");
		tap_ok(pt->turb_params.octaves == 3 && pt->turb_params.omega == 0.6f &&
		       pt->turb_params.lambda == 2.5f, "octaves 3 omega 0.6 lambda 2.5");
		tap_ok(pt->frequency == 2.0f && pt->phase == 0.1f, "frequency 2, phase 0.1 (floats)");
		tap_ok(pt->wave == NB_WAVE_SINE, "sine_wave");
		tap_ok(pt->noise_generator == 3, "noise_generator 3");
	}
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { bozo poly_wave 3 poly_wave octaves 20 } }", "poly_wave");
	if ((pg = pig0(s))) {
		tap_ok(pg->pattern.wave == NB_WAVE_POLY && pg->pattern.exponent == 3.0f,
		       "poly_wave without a value keeps exponent 3");
		tap_ok(pg->pattern.turb_params.octaves == 10, "octaves clamped to 10 as POV-Ray");
	}
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { marble } }", "marble");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.kind == NB_PAT_MARBLE && pg->pattern.wave == NB_WAVE_TRIANGLE,
	       "marble defaults to the triangle wave");
	nb_scene_free(s);
}

static void test_kind_params(void)
{
	struct nb_scene *s = ok_scene(PLANE "pigment { gradient <0,2,0> } }", "gradient");
	const struct nb_pigment *pg = pig0(s);
	tap_ok(pg && pg->pattern.kind == NB_PAT_GRADIENT && near3(pg->pattern.u.gradient, nb_v3(0, 2, 0), 0),
	       "gradient vector kept as written");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { crackle form <1,0,0> metric 1 offset 0.5 solid } }", "crackle");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.kind == NB_PAT_CRACKLE && near3(pg->pattern.u.crackle.form, nb_v3(1, 0, 0), 0) &&
	       pg->pattern.u.crackle.metric == 1 && pg->pattern.u.crackle.offset == 0.5 &&
	       pg->pattern.u.crackle.solid, "crackle form, metric, offset, solid");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { crackle } }", "crackle defaults");
	pg = pig0(s);
	tap_ok(pg && near3(pg->pattern.u.crackle.form, nb_v3(-1, 1, 0), 0) && pg->pattern.u.crackle.metric == 2 &&
	       pg->pattern.u.crackle.offset == 0 && !pg->pattern.u.crackle.solid,
	       "crackle defaults <-1,1,0>, 2, 0");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { brick color rgb 1 color rgb 0 brick_size <2,1,1> mortar 0.1 } }", "brick");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.kind == NB_PAT_BRICK && near3(pg->pattern.u.brick.size, nb_v3(2, 1, 1), 0) &&
	       pg->pattern.u.brick.mortar == 0.1 && pg->pattern.frequency == 0,
	       "brick size, mortar, frequency 0");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { spiral1 5 } }", "spiral1");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.u.arms == 5 && pg->pattern.wave == NB_WAVE_TRIANGLE, "spiral1 5 arms, triangle wave");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { mandel 25 exponent 3 exterior 2, 0.5 interior 1, 2 } }", "mandel");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.u.fractal.iterations == 25 && pg->pattern.u.fractal.exponent == 3 &&
	       pg->pattern.u.fractal.exterior_type == 2 && pg->pattern.u.fractal.exterior_factor == 0.5 &&
	       pg->pattern.u.fractal.interior_type == 1 && pg->pattern.u.fractal.interior_factor == 2,
	       "mandel iterations, exponent, exterior, interior");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { mandel 25 exponent 40 } }", "mandel exponent 40");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.u.fractal.exponent == 2 && strstr(messages, "Using default exponent 2"),
	       "mandel exponent 40 warns and uses 2, as povray 3.7.0");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { julia <0.3, -0.5>, 30 } }", "julia");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.u.fractal.complex_re == 0.3 && pg->pattern.u.fractal.complex_im == -0.5 &&
	       pg->pattern.u.fractal.iterations == 30 && pg->pattern.u.fractal.exterior_type == 1,
	       "julia complex, iterations, exterior default 1");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { quilted control0 0.2 control1 0.7 } }", "quilted");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.u.quilted.c0 == 0.2f && pg->pattern.u.quilted.c1 == 0.7f, "quilted controls");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { agate agate_turb 0.4 } }", "agate");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.u.agate_turb == 0.4, "agate_turb");
	nb_scene_free(s);
}

static void test_warps(void)
{
	struct nb_scene *s = ok_scene(PLANE "pigment { bozo scale 2 translate x warp { turbulence 0.3 "
				      "octaves 2 } rotate 90*y scale 3 warp { repeat 2*x offset y flip z } "
				      "warp { black_hole <1,2,3>, 4 strength 2 inverse } "
				      "warp { toroidal orientation y dist_exp 1 major_radius 2 } warp { planar z, 1 } } }",
				      "warps");
	const struct nb_pigment *pg = pig0(s);
	if (pg && tap_ok(pg->pattern.n_warps == 7, "7 warps (transform runs merged)")) {
		const struct nb_warp *w = pg->pattern.warps;
		tap_ok(w[0].kind == NB_WARP_TRANSFORM && w[1].kind == NB_WARP_TURBULENCE &&
		       w[2].kind == NB_WARP_TRANSFORM && w[3].kind == NB_WARP_REPEAT &&
		       w[4].kind == NB_WARP_BLACK_HOLE && w[5].kind == NB_WARP_TOROIDAL &&
		       w[6].kind == NB_WARP_PLANAR, "warps in declaration order");
		/* scale 2 then translate x: world (3,0,0) is pattern (1,0,0). */
		tap_ok(near3(warp_inv(&w[0], nb_v3(3, 0, 0)), nb_v3(1, 0, 0), 1e-12), "scale 2 translate x merged");
		/* rotate 90 y then scale 3: world (0,0,-3) -> (0,0,-1) -> rotate back. */
		tap_ok(near3(warp_inv(&w[2], nb_v3(3, 0, 0)), nb_v3(0, 0, -1), 1e-12) ||
		       near3(warp_inv(&w[2], nb_v3(3, 0, 0)), nb_v3(0, 0, 1), 1e-12), "rotate 90*y scale 3 merged");
		tap_ok(near3(w[1].u.turb.amount, nb_v3(0.3, 0.3, 0.3), 0) && w[1].u.turb.t.octaves == 2 &&
		       w[1].u.turb.t.omega == 0.5f, "warp turbulence amount and octaves");
		tap_ok(w[3].u.repeat.axis == 0 && w[3].u.repeat.width == 2 &&
		       near3(w[3].u.repeat.offset, nb_v3(0, 1, 0), 0) && near3(w[3].u.repeat.flip, nb_v3(0, 0, 1), 0),
		       "repeat axis, width, offset, flip");
		tap_ok(near3(w[4].u.black_hole.center, nb_v3(1, 2, 3), 0) && w[4].u.black_hole.radius == 4 &&
		       w[4].u.black_hole.strength == 2 && w[4].u.black_hole.falloff == 2 && w[4].u.black_hole.inverse,
		       "black_hole centre, radius, strength, falloff default 2, inverse");
		tap_ok(near3(w[5].u.mapping.orientation, nb_v3(0, 1, 0), 0) && w[5].u.mapping.dist_exp == 1 &&
		       w[5].u.mapping.major_radius == 2, "toroidal orientation, dist_exp, major_radius");
		tap_ok(near3(w[6].u.mapping.orientation, nb_v3(0, 0, 1), 0) && w[6].u.mapping.offset == 1,
		       "planar orientation and offset");
	}
	nb_scene_free(s);

	/* An object transform after the texture reaches the pattern as one more warp. */
	s = ok_scene(PLANE "pigment { bozo scale 2 } translate y }", "object transform");
	pg = pig0(s);
	if (tap_ok(pg && pg->pattern.n_warps == 1, "object translate merged with the scale"))
		tap_ok(near3(warp_inv(&pg->pattern.warps[0], nb_v3(2, 1, 0)), nb_v3(1, 0, 0), 1e-12),
		       "scale 2 then translate y");
	nb_scene_free(s);

	fails(PLANE "pigment { bozo warp { repeat <1,1,0> } } }", NB_ERR_PARSE, 2, 0,
	      "Can only repeat along 1 axis.");
	fails(PLANE "pigment { bozo warp { foo } } }", NB_ERR_PARSE, 2, 36,
	      "Expected 'warp type', undeclared identifier 'foo' found instead");
	fails(PLANE "pigment { bozo noise_generator 4 } }", NB_ERR_PARSE, 2, 0,
	      "Value for noise_generator must be 0, 1, 2, or 3.");
}

static void test_noise_generator(void)
{
	struct nb_scene *s = ok_scene("#version 3.7;\nglobal_settings { noise_generator 1 }\n"
				      "plane { y, 0 pigment { bozo } }", "global noise_generator 1");
	const struct nb_pigment *pg = pig0(s);
	tap_ok(pg && pg->pattern.noise_generator == 1, "the global noise_generator reaches the pattern");
	nb_scene_free(s);
	s = ok_scene("#version 3.7;\n#declare P = pigment { bozo }\n"
		     "plane { y, 0 pigment { P } normal { bumps } }\n"
		     "global_settings { noise_generator 3 }", "global_settings after the patterns");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.noise_generator == 3 && tex0(s)->normal &&
	       tex0(s)->normal->pattern.noise_generator == 3,
	       "a later global_settings reaches earlier patterns (POV-Ray reads it when rendering)");
	nb_scene_free(s);
	s = ok_scene("#version 3.1;\nplane { y, 0 pigment { bozo } }", "#version 3.1");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.noise_generator == 1, "noise generator 1 before #version 3.5");
	nb_scene_free(s);
	s = ok_scene("#version 3.7;\nglobal_settings { noise_generator 3 }\n"
		     "plane { y, 0 pigment { bozo noise_generator 0 } }", "noise_generator 0");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.noise_generator == 3, "noise_generator 0 means the global one");
	nb_scene_free(s);
	/* number_of_waves has no upper limit (it was clamped to 256 without a word). */
	s = ok_scene("#version 3.7;\nglobal_settings { number_of_waves 1000 }\n"
		     "plane { y, 0 pigment { waves } }", "number_of_waves 1000");
	pg = pig0(s);
	tap_ok(pg && pg->pattern.u.number_of_waves == 1000, "number_of_waves 1000 reaches the pattern");
	nb_scene_free(s);
	fails("#version 3.7;\nglobal_settings { number_of_waves 1e10 }\n", NB_ERR_PARSE, 2, 19,
	      "number_of_waves 1e+10 is too large");
}

static void test_color_map(void)
{
	struct nb_scene *s = ok_scene(PLANE "pigment { bozo color_map { [0 color rgb <1,0,0>] [0.3 rgbf <0,1,0,0.5>]"
				      " [0.5, 0.7 color rgbt <0,0,1,0.25> color rgbft <1,1,1,0.1,0.2>] [1 rgb 0.5] } } }",
				      "color_map");
	const struct nb_pigment *pg = pig0(s);
	if (pg && tap_ok(pg->map && pg->map->kind == NB_MAP_COLOR && pg->map->n == 5, "five entries")) {
		const struct nb_map_entry *e = pg->map->entries;
		tap_ok(e[0].value == 0 && color_is(e[0].color, 1, 0, 0, 0, 0), "[0 color rgb <1,0,0>]");
		tap_ok(e[1].value == 0.3f && color_is(e[1].color, 0, 1, 0, 0.5, 0), "[0.3 rgbf]");
		tap_ok(e[2].value == 0.5f && color_is(e[2].color, 0, 0, 1, 0, 0.25), "old form: first entry");
		tap_ok(e[3].value == 0.7f && color_is(e[3].color, 1, 1, 1, 0.1, 0.2), "old form: second entry");
		tap_ok(e[4].value == 1 && color_is(e[4].color, 0.5, 0.5, 0.5, 0, 0), "[1 rgb 0.5]");
		tap_ok(!pg->map->is_list, "a map blends");
	}
	nb_scene_free(s);

	s = ok_scene("#version 3.7;\n#declare M = colour_map { [0 rgb 1] [1 rgb 0] }\n"
		     "#declare N = M\n"
		     "plane { y, 0 pigment { wood color_map { N } } }", "declared map");
	pg = pig0(s);
	if (tap_ok(pg && pg->map != NULL, "map from an identifier"))
		tap_ok(pg->map->n == 2 && color_is(pg->map->entries[1].color, 0, 0, 0, 0, 0), "entries of M");
	nb_scene_free(s);

	fails(PLANE "pigment { bozo color_map { } } }", NB_ERR_PARSE, 2, 0,
	      "Must have at least one color in color map.");
	fails(PLANE "pigment { bozo color_map { [0.2, 0.7 rgb 0 rgb 1] } } }", NB_ERR_PARSE, 2, 0,
	      "Expected 'color', color keyword 'rgb' found instead");
}

static void test_lists(void)
{
	struct nb_scene *s = ok_scene(PLANE "pigment { checker color rgb <1,0,0> color rgb <0,0,1> scale 2 } }",
				      "checker colours");
	const struct nb_pigment *pg = pig0(s);
	if (pg && tap_ok(pg->map && pg->map->is_list && pg->map->kind == NB_MAP_COLOR && pg->map->n == 2,
			 "checker list of two colours")) {
		tap_ok(pg->pattern.kind == NB_PAT_CHECKER && pg->pattern.frequency == 0, "checker, frequency 0");
		tap_ok(color_is(pg->map->entries[0].color, 1, 0, 0, 0, 0) &&
		       color_is(pg->map->entries[1].color, 0, 0, 1, 0, 0), "entries in order");
		tap_ok(pg->kind == NB_PIGMENT_PATTERN &&
		       near3(nb_pattern_warp(&pg->pattern, nb_v3(2, 4, 6)), nb_v3(1, 2, 3), 1e-12),
		       "a pattern pigment, its scale in the warps");
	}
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { hexagon color rgb 1 } }", "hexagon with one colour");
	pg = pig0(s);
	if (tap_ok(pg && pg->map && pg->map->n == 3, "hexagon has three entries"))
		tap_ok(color_is(pg->map->entries[0].color, 1, 1, 1, 0, 0) &&
		       color_is(pg->map->entries[1].color, 0, 1, 0, 0, 0) &&
		       color_is(pg->map->entries[2].color, 1, 0, 0, 0, 0), "missing hexagon colours: green, red");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { brick } }", "brick defaults");
	pg = pig0(s);
	tap_ok(pg && pg->map && color_is(pg->map->entries[0].color, 0.5, 0.5, 0.5, 0, 0) &&
	       color_is(pg->map->entries[1].color, 0.6, 0.15, 0.15, 0, 0),
	       "brick default mortar 0.5 and brick <0.6,0.15,0.15> (measured)");
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { checker pigment { bozo scale 3 } pigment { rgb 1 } translate x } }",
		     "checker of pigments");
	pg = pig0(s);
	if (tap_ok(pg && pg->map && pg->map->kind == NB_MAP_PIGMENT, "pigment list")) {
		const struct nb_pigment *a = pg->map->entries[0].pigment;
		tap_ok(pg->kind == NB_PIGMENT_PATTERN, "a list with a bozo is not a legacy checker");
		tap_ok(a && a->pattern.kind == NB_PAT_BOZO && a->pattern.n_warps == 1 &&
		       near3(warp_inv(&a->pattern.warps[0], nb_v3(3, 0, 0)), nb_v3(1, 0, 0), 1e-12),
		       "entry keeps its own transform only (relative to the parent's warped point)");
		tap_ok(pg->pattern.n_warps == 1, "the translate is the checker's warp");
	}
	nb_scene_free(s);
}

static void test_pigment_map(void)
{
	struct nb_scene *s = ok_scene("#version 3.7;\n#declare P = pigment { granite }\n"
				      "plane { y, 0 pigment { gradient y pigment_map { [0.1 rgb 1] [0.5 P scale 2] "
				      "[0.9 checker rgb 0 rgb 1] } } }", "pigment_map");
	const struct nb_pigment *pg = pig0(s);
	if (pg && tap_ok(pg->map && pg->map->kind == NB_MAP_PIGMENT && pg->map->n == 3, "three pigments")) {
		const struct nb_map_entry *e = pg->map->entries;
		tap_ok(e[0].pigment->kind == NB_PIGMENT_SOLID && e[0].value == 0.1f, "solid entry");
		tap_ok(e[1].pigment->pattern.kind == NB_PAT_GRANITE && e[1].pigment->pattern.n_warps == 1,
		       "identifier entry with a modifier");
		tap_ok(e[2].pigment->pattern.kind == NB_PAT_CHECKER, "pattern entry");
	}
	nb_scene_free(s);

	s = ok_scene(PLANE "pigment { average pigment_map { [1 rgb 1] [3 rgb 0] } } }", "average");
	pg = pig0(s);
	if (tap_ok(pg && pg->map != NULL, "average has a map"))
		tap_ok(pg->pattern.kind == NB_PAT_AVERAGE && pg->map->is_list && pg->map->entries[1].value == 3,
		       "average: weights are the entry values, no blending");
	nb_scene_free(s);
}

static void test_normals(void)
{
	struct nb_scene *s = ok_scene(PLANE "normal { bumps 0.4 scale 0.2 accuracy 0.01 } }", "normal");
	const struct nb_texture *t = tex0(s);
	if (t && tap_ok(t->normal != NULL, "object normal")) {
		tap_ok(t->normal->pattern.kind == NB_PAT_BUMPS && t->normal->amount == 0.4 &&
		       t->normal->accuracy == 0.01f && t->normal->pattern.n_warps == 1, "bumps 0.4 scale .2 accuracy");
		tap_ok(t->pigment && t->pigment->kind == NB_PIGMENT_SOLID, "default pigment kept");
	}
	nb_scene_free(s);

	s = ok_scene(PLANE "texture { normal { gradient x, 0.7 slope_map { [0 <0,1>] [1 <1,0>] } "
		     "bump_size 0.3 no_bump_scale } } }", "slope_map");
	t = tex0(s);
	if (tap_ok(t && t->normal && t->normal->map != NULL, "slope map")) {
		tap_ok(t->normal->map->kind == NB_MAP_SLOPE && t->normal->map->entries[0].slope[1] == 1,
		       "slope entries");
		tap_ok(t->normal->amount == 0.3 && t->normal->no_bump_scale, "bump_size after the amount wins");
	}
	nb_scene_free(s);

	s = ok_scene("#version 3.7;\n#declare N = normal { dents 0.9 }\n"
		     "plane { y, 0 normal { bozo normal_map { [0 N] [1 wrinkles 0.2] } } }", "normal_map");
	t = tex0(s);
	if (tap_ok(t && t->normal && t->normal->map && t->normal->map->kind == NB_MAP_NORMAL, "normal map"))
		tap_ok(t->normal->map->entries[0].normal->pattern.kind == NB_PAT_DENTS &&
		       t->normal->map->entries[0].normal->amount == 0.9 &&
		       t->normal->map->entries[1].normal->amount == 0.2, "normal entries");
	nb_scene_free(s);

	s = ok_scene(PLANE "normal { checker normal { bumps } normal { dents 0.1 } } }", "normal list");
	t = tex0(s);
	if (tap_ok(t && t->normal && t->normal->map != NULL, "normal list map"))
		tap_ok(t->normal->map->is_list && t->normal->map->entries[1].normal->pattern.kind == NB_PAT_DENTS,
		       "checker normal list");
	nb_scene_free(s);
}

static void test_textures(void)
{
	struct nb_scene *s = ok_scene(PLANE "texture { checker texture { pigment { rgb 1 } } "
				      "texture { pigment { rgb 0 } finish { phong 1 } } scale 2 } }", "checker texture");
	const struct nb_texture *t = tex0(s);
	if (t && tap_ok(t->pattern && t->map, "patterned texture")) {
		tap_ok(t->pattern->kind == NB_PAT_CHECKER && t->map->is_list && t->map->kind == NB_MAP_TEXTURE,
		       "checker texture list");
		tap_ok(t->map->entries[1].texture->finish->phong == 1, "entry texture finish");
		tap_ok(t->pattern->n_warps == 1, "the scale is the pattern's");
	}
	nb_scene_free(s);

	s = ok_scene("#version 3.7;\n#declare T = texture { pigment { rgb 1 } }\n"
		     "plane { y, 0 texture { gradient x texture_map { [0 T] [1 pigment { rgb 0 }] } } }",
		     "texture_map");
	t = tex0(s);
	if (tap_ok(t && t->pattern && t->map && t->map->n == 2, "texture_map"))
		tap_ok(t->map->entries[0].texture->pigment->color.r == 1 &&
		       t->map->entries[1].texture->pigment->color.r == 0, "texture_map entries");
	nb_scene_free(s);

	s = ok_scene(PLANE "texture { pigment { rgb 1 } } texture { pigment { rgbt <1,0,0,0.5> } } }", "layers");
	t = tex0(s);
	if (tap_ok(t && t->next != NULL, "two layers"))
		tap_ok(t->pigment->color.g == 0 && t->next->pigment->color.g == 1, "the last written is on top");
	nb_scene_free(s);
}

static void test_default(void)
{
	struct nb_error err;
	struct nb_scene *s = load("#version 3.7;\n#default { pigment { rgb <1,0,0> } finish { ambient 0.3 } }\n"
				  "plane { y, 0 pigment { } }\nsphere { 0, 1 texture { finish { diffuse 0.2 } } }",
				  &err);
	if (tap_ok(s != NULL, "#default parses")) {
		const struct nb_texture *a = s->objects[0]->texture, *b = s->objects[1]->texture;
		tap_ok(a && a->pigment->color.r == 1 && fabs(a->finish->ambient.r - 0.3) < 1e-9,
		       "a later pigment starts from the default pigment and finish");
		tap_ok(b && b->pigment->color.r == 1 && b->finish->diffuse == 0.2 &&
		       fabs(b->finish->ambient.r - 0.3) < 1e-9, "a later texture starts from the default");
		tap_ok(s->default_texture->pigment->color.r == 1, "the scene's default texture");
	} else {
		printf("# %s:%d:%d: %s\n", err.file, err.line, err.column, err.message);
	}
	nb_scene_free(s);

	/* An object without a texture keeps the default of when it joined the scene: povray
	 * renders the first sphere and the union's children red with ambient 0.2, the second
	 * with ambient 0.5, none blue (tests/pov/default_order). */
	s = ok_scene("#version 3.7;\n#declare O = sphere { 0, 1 }\n"
		     "#default { pigment { rgb <1,0,0> } finish { ambient 0.2 } }\n"
		     "sphere { 0, 1 }\nunion { sphere { 0, 1 } sphere { x, 1 } split_union off }\n"
		     "#default { finish { ambient 0.5 } }\nobject { O }\n"
		     "#default { pigment { rgb <0,0,1> } }\nsphere { 0, 1 }\n", "#default between objects");
	if (s && tap_ok(s->n_objects == 4, "four objects")) {
		const struct nb_object *const *o = (const struct nb_object *const *)s->objects;
		const struct nb_texture *t0 = o[0]->texture, *t2 = o[2]->texture;
		tap_ok(t0 && t0->pigment->color.r == 1 && fabs(t0->finish->ambient.r - 0.2) < 1e-9,
		       "the first sphere keeps the red default with ambient 0.2");
		tap_ok(o[1]->kind == NB_SHAPE_UNION && o[1]->u.csg.children[1]->texture == o[1]->texture &&
		       o[1]->texture == t0, "so do the union and its children");
		tap_ok(t2 && t2->pigment->color.r == 1 && fabs(t2->finish->ambient.r - 0.5) < 1e-9,
		       "a declared object takes the default when it is used, not when declared");
		tap_ok(!o[3]->texture && s->default_texture->pigment->color.b == 1,
		       "the last object reads the scene's final default");
	}
	nb_scene_free(s);
}

static void test_sky_sphere(void)
{
	struct nb_scene *s = ok_scene("#version 3.7;\nsky_sphere { pigment { gradient y color_map { [0 rgb 1] "
				      "[1 rgb <0,0,1>] } } pigment { bozo } scale 2 }\n", "sky_sphere");
	if (s && tap_ok(s->n_sky == 2, "two sky pigments")) {
		tap_ok(s->sky[0]->pattern.kind == NB_PAT_GRADIENT && s->sky[1]->pattern.kind == NB_PAT_BOZO,
		       "in the order written");
		tap_ok(s->sky[0]->pattern.n_warps == 1 && s->sky[1]->pattern.n_warps == 1,
		       "the sky_sphere's scale reaches every pigment");
	}
	nb_scene_free(s);
	fails("#version 3.7;\nsky_sphere { pigment { rgb 1 } emission 0.5 }\n", NB_ERR_UNSUPPORTED, 2, 0,
	      "sky_sphere emission is not supported yet");

	/* One transform for the whole sphere (measured with povray: a gradient written after
	 * `scale 0.1` is scaled too), and a declared sky_sphere as the first item: its pigments
	 * first, its transform continued by the new modifiers. */
	s = ok_scene("#version 3.7;\n#declare S = sky_sphere { pigment { rgb 1 } scale 2 pigment { bozo } }\n"
		     "sky_sphere { S translate x pigment { agate } }\n#declare T = S\nsky_sphere { T }\n",
		     "declared sky_sphere");
	if (s && tap_ok(s->n_sky == 2, "the last sky_sphere { T } is the scene's: two pigments")) {
		const struct nb_pattern *b = &s->sky[1]->pattern;
		nb_vec3 q = b->n_warps == 1 ? nb_transform_inv_point(&b->warps[0].u.trans, (nb_vec3){4, 2, 2})
					    : (nb_vec3){0, 0, 0};
		tap_ok(b->kind == NB_PAT_BOZO && q.x == 2 && q.y == 1 && q.z == 1,
		       "the pigment written after `scale 2` is scaled (got %g %g %g)", q.x, q.y, q.z);
	}
	nb_scene_free(s);
	s = ok_scene("#version 3.7;\n#declare S = sky_sphere { pigment { rgb 1 } scale 2 pigment { bozo } }\n"
		     "sky_sphere { S translate x pigment { agate } }\n", "sky_sphere { S ... }");
	if (s && tap_ok(s->n_sky == 3, "S's two pigments and a third")) {
		const struct nb_pattern *a = &s->sky[2]->pattern;
		nb_vec3 q = a->n_warps == 1 ? nb_transform_inv_point(&a->warps[0].u.trans, (nb_vec3){5, 2, 2})
					    : (nb_vec3){0, 0, 0};
		tap_ok(a->kind == NB_PAT_AGATE && q.x == 2 && q.y == 1 && q.z == 1,
		       "S's scale, then the translate, reach the new pigment (got %g %g %g)", q.x, q.y, q.z);
		tap_ok(s->sky[0]->pattern.n_warps <= 1 && s->sky[1]->pattern.kind == NB_PAT_BOZO,
		       "S's pigments come first");
	}
	nb_scene_free(s);
	fails("#version 3.7;\n#declare S = sky_sphere { pigment { rgb 1 } }\nsky_sphere { pigment { rgb 0 } S }\n",
	      NB_ERR_PARSE, 3, 0, "sky_sphere identifier");
}

/* An image named without its folder is found where #include files are: the command line's
 * include folders (-L) and $NIMBUS_INCLUDE; elsewhere it is missing. dir holds im.png. */
static void image_search(const char *dir)
{
	const char *text = PLANE "pigment { image_map { png \"im.png\" } } }";
	const char *dirs[] = {"/nonexistent", dir};
	struct nb_parse_options o;
	struct nb_scene *s = NULL;
	struct nb_error err;
	fails(text, NB_ERR_PARSE, 2, 0, "Cannot open PNG file im.png.");
	nb_parse_options_init(&o);
	o.include_dirs = dirs;
	o.n_include_dirs = 2;
	nb_error_clear(&err);
	int rc = nb_scene_load_string(text, "test.pov", &o, &s, &err);
	const struct nb_pigment *pg = rc == NB_OK ? pig0(s) : NULL;
	if (!tap_ok(pg && pg->image && pg->image->image->width == 4, "im.png found in the second include folder"))
		printf("# %s\n", err.message);
	nb_scene_free(s);
	setenv("NIMBUS_INCLUDE", dir, 1);
	s = ok_scene(text, "im.png found through $NIMBUS_INCLUDE");
	unsetenv("NIMBUS_INCLUDE");
	nb_scene_free(s);
}

static void test_image_map(void)
{
	char dir[] = "/tmp/test_parse_texture.XXXXXX", path[512], text[1024];
	struct nb_error err;
	struct nb_encoding enc = { NB_GAMMA_NONE, 1.0, 1.0 };
	struct nb_image *img;
	if (!mkdtemp(dir) || !(img = nb_image_new(4, 2, 0))) {
		tap_ok(0, "temporary image");
		return;
	}
	for (int i = 0; i < 4 * 2 * 4; i++)
		img->rgba[i] = 1.0f;
	img->rgba[0] = 0.0f;
	snprintf(path, sizeof path, "%s/im.png", dir);
	tap_ok(nb_image_write_png(img, path, 8, 0, &enc, &err) == NB_OK, "test PNG written");
	nb_image_free(img);
	snprintf(text, sizeof text, PLANE "pigment { image_map { png \"%s\" map_type 1 once interpolate 2 "
		 "filter all 0.5 transmit all 0.25 } rotate x } }", path);
	struct nb_scene *s = ok_scene(text, "image_map");
	const struct nb_pigment *pg = pig0(s);
	if (pg && tap_ok(pg->kind == NB_PIGMENT_IMAGE && pg->image, "image pigment")) {
		const struct nb_image_map *im = pg->image;
		tap_ok(im->image->width == 4 && im->image->height == 2 && im->image->rgba[0] == 0 &&
		       im->image->rgba[1] == 1, "pixels read");
		tap_ok(im->map_type == 1 && im->once && im->interpolate == 2 && im->filter_all == 0.5f &&
		       im->transmit_all == 0.25f, "image_map options");
		tap_ok(pg->pattern.n_warps == 1, "the rotate places the image");
	}
	nb_scene_free(s);
	snprintf(text, sizeof text, PLANE "normal { bump_map { \"%s\" use_index bump_size 2 } } }", path);
	s = ok_scene(text, "bump_map");
	const struct nb_texture *t = tex0(s);
	tap_ok(t && t->normal && t->normal->is_bump_map && t->normal->image && t->normal->bump_use_index &&
	       t->normal->amount == 2, "bump_map options");
	nb_scene_free(s);
	image_search(dir);
	unlink(path);
	rmdir(dir);
	fails(PLANE "pigment { image_map { tiff \"a.tif\" } } }", NB_ERR_UNSUPPORTED, 2, 36, "tiff is not supported yet");
	fails(PLANE "pigment { image_map { \"a.tif\" } } }", NB_ERR_UNSUPPORTED, 2, 36,
	      "tiff images are not supported yet");
	fails(PLANE "pigment { image_map { \"a.xyz\" } } }", NB_ERR_PARSE, 2, 36,
	      "Could not determine valid image file type from extension.");
}

static void test_function_pigment(void)
{
	struct nb_scene *s = ok_scene("#version 3.7;\n#declare F = function { pattern { bozo scale 0.5 } }\n"
				      "plane { y, 0 pigment { function { F(x, y, z) * 0.5 } color_map { [0 rgb 0] "
				      "[1 rgb 1] } scale 2 quick_color rgb 1 } }", "function pigment");
	const struct nb_pigment *pg = pig0(s);
	tap_ok(pg && pg->kind == NB_PIGMENT_PATTERN && pg->pattern.kind == NB_PAT_CALLBACK &&
	       pg->pattern.u.callback.fn && pg->pattern.n_warps == 1 && pg->map && pg->has_quick_color &&
	       pg->quick_color.r == 1 && pg->quick_color.g == 1 && pg->quick_color.b == 1,
	       "function { } as a callback pattern with its map, warps and quick_color");
	nb_scene_free(s);
}

/* The standard include files as far as the texture grammar goes; what stops the others is
 * named (others' parts). */
static void test_includes(void)
{
	static const char *const files[] = {
		"textures.inc", "stones.inc", "stones1.inc", "stones2.inc", "woods.inc", "woodmaps.inc",
		"metals.inc", "golds.inc", "glass.inc", "skies.inc", NULL
	};
	struct stat st;
	if (stat("/usr/share/povray-3.7/include/colors.inc", &st) != 0) {
		for (int i = 0; files[i]; i++)
			tap_ok(1, "%s # SKIP POV-Ray's include folder is not installed", files[i]);
		return;
	}
	for (int i = 0; files[i]; i++) {
		char text[256];
		struct nb_error err;
		snprintf(text, sizeof text, "#version 3.7;\n#include \"colors.inc\"\n#include \"%s\"\n", files[i]);
		struct nb_scene *s = load(text, &err);
		if (!tap_ok(s != NULL, "%s parses", files[i]))
			printf("# %s:%d:%d: %s\n", err.file, err.line, err.column, err.message);
		nb_scene_free(s);
	}
}

/* pigment_pattern's value is the grey 0.297 r + 0.589 g + 0.114 b of its pigment at the
 * warped point; image_pattern has frequency 0 (POV-Ray's ParseImagePattern). */
static void test_pattern_sources(void)
{
	char dir[] = "/tmp/test_parse_texture.XXXXXX", path[512], text[2048];
	struct nb_error err;
	struct nb_encoding enc = { NB_GAMMA_NONE, 1.0, 1.0 };
	struct nb_image *img;
	if (!mkdtemp(dir) || !(img = nb_image_new(4, 2, 0))) {
		tap_ok(0, "temporary image");
		return;
	}
	for (int i = 0; i < 4 * 2 * 4; i++)
		img->rgba[i] = 1.0f;
	img->rgba[0] = 0.0f; /* the top left pixel is cyan */
	snprintf(path, sizeof path, "%s/ip.png", dir);
	tap_ok(nb_image_write_png(img, path, 8, 0, &enc, &err) == NB_OK, "test PNG written");
	nb_image_free(img);
	snprintf(text, sizeof text,
		 PLANE "pigment { pigment_pattern { checker rgb <1, 0, 0>, rgbt <0, 1, 0, 1> } scale 2 } }\n"
		 "global_settings { noise_generator 1 }\n"
		 "plane { y, 0 pigment { pigment_pattern { bozo } } }\n"
		 "plane { y, 0 pigment { image_pattern { png \"%s\" once } } }\n", path);
	struct nb_scene *s = ok_scene(text, "pigment_pattern and image_pattern");
	if (s) {
		const struct nb_pigment *pg = pig0(s);
		if (tap_ok(pg && pg->pattern.kind == NB_PAT_CALLBACK, "pigment_pattern is a callback pattern")) {
			tap_near(nb_pattern_eval(&pg->pattern, nb_v3(0.5, 0.5, 0.5)), 0.297, 1e-12,
				 "red square: 0.297");
			tap_near(nb_pattern_eval(&pg->pattern, nb_v3(2.5, 0.5, 0.5)), 0.589, 1e-12,
				 "green square through the pattern's scale: 0.589, transmit ignored");
			tap_near(pg->pattern.frequency, 1, 0, "pigment_pattern: frequency 1");
		}
		const struct nb_pigment *p1 = s->objects[1]->texture->pigment;
		const struct nb_pigment *inner = p1->pattern.u.callback.data;
		tap_ok(inner && inner->pattern.noise_generator == 1,
		       "the inner pigment takes the noise generator set later in the file");
		const struct nb_pigment *p2 = s->objects[2]->texture->pigment;
		tap_near(p2->pattern.frequency, 0, 0, "image_pattern: frequency 0");
		tap_near(nb_pattern_eval(&p2->pattern, nb_v3(0.1, 0.9, 0)), 0.703, 1e-6,
			 "image_pattern: the grey of the top left pixel");
		tap_near(nb_pattern_eval(&p2->pattern, nb_v3(0.9, 0.1, 0)), 1, 1e-6, "a white pixel: 1");
		tap_near(nb_pattern_eval(&p2->pattern, nb_v3(2, 2, 0)), 0, 0, "off a once image: 0");
		nb_scene_free(s);
	}
	snprintf(text, sizeof text, PLANE "pigment { image_pattern { png \"%s\" filter all 0.5 } } }", path);
	fails(text, NB_ERR_PARSE, 2, 0, "filter");
	unlink(path);
	rmdir(dir);
}

int main(void)
{
	test_bozo_defaults();
	test_modifiers();
	test_kind_params();
	test_warps();
	test_noise_generator();
	test_color_map();
	test_lists();
	test_pigment_map();
	test_normals();
	test_textures();
	test_default();
	test_sky_sphere();
	test_image_map();
	test_function_pigment();
	test_includes();
	test_pattern_sources();
	return tap_done();
}
