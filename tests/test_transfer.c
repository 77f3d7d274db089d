/* test_transfer: transfer functions (nimbus/transfer.h) against the pigment code they must
 * agree with bit for bit (src/texture/pigment.c), and against hand-computed values. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nimbus/transfer.h"
#include "texture/pigment.h"
#include "tap.h"
#include "volume/density_int.h"
#include "volume/procedural.h"
#include "volume/transfer_int.h"

#define NPTS 200

static struct nb_density_pool *pool;

/* A pattern whose raw value is the point's x: with frequency 0 and the ramp wave the map
 * is looked up with exactly x (x >= 0), so a pigment over it shows a map's colour at x. */
static double value_x(const void *data, nb_vec3 p)
{
	(void)data;
	return p.x;
}

static int same_floats(const float *a, const float *b, size_t n)
{
	return memcmp(a, b, n * sizeof *a) == 0;
}

static int near3(const float got[3], double r, double g, double b, double tol)
{
	return fabs(got[0] - r) <= tol && fabs(got[1] - g) <= tol && fabs(got[2] - b) <= tol;
}

/* The float colour a pigment gives at p. */
static void pigment_rgb(const struct nb_pigment *pg, nb_vec3 p, float rgb[3])
{
	struct nb_color c = nb_pigment_eval(pg, p);
	rgb[0] = (float)c.r;
	rgb[1] = (float)c.g;
	rgb[2] = (float)c.b;
}

/* Every pattern kind's default transfer against its pigment default map at 50 values (and
 * at each entry's own value, where the steps are). */
static void test_defaults(void)
{
	struct nb_pattern pat;
	nb_pattern_init(&pat, NB_PAT_CALLBACK, 2);
	pat.u.callback.fn = value_x;
	pat.u.callback.fn_n = NULL;
	pat.u.callback.data = NULL;
	pat.u.callback.rules = NB_CALLBACK_PLAIN;
	pat.frequency = 0.0f;
	pat.wave = NB_WAVE_RAMP;
	for (int k = NB_PAT_NONE; k <= NB_PAT_AVERAGE; k++) {
		const struct nb_map *map = nb_map_pov_default((enum nb_pattern_kind)k);
		const struct nb_transfer *tf = nb_transfer_pov_default_kind(pool, (enum nb_pattern_kind)k);
		struct nb_pigment pg = {.kind = NB_PIGMENT_PATTERN, .pattern = pat, .map = map};
		int bad = 0, count = 0;
		for (int i = 0; i < 50 + map->n; i++) {
			double v = i < 50 ? (map->is_list ? 3.5 : 1.2) * i / 49.0 :
					    (double)map->entries[i - 50].value;
			float want[3], got[3];
			pigment_rgb(&pg, nb_v3(v, 0, 0), want);
			nb_transfer_eval(tf, v, 0, 0, 0, got);
			if (!same_floats(got, want, 3)) {
				if (!bad)
					printf("# kind %d at %.9g: got %g %g %g, pigment %g %g %g\n", k,
					       v, got[0], got[1], got[2], want[0], want[1], want[2]);
				bad++;
			}
			count++;
		}
		tap_ok(tf && tf->kind == NB_TRANSFER_COLOR_MAP && tf->n == map->n &&
			       tf->is_list == map->is_list && bad == 0,
		       "pattern kind %d: default transfer = pigment default map at %d values "
		       "(%d differ)", k, count, bad);
	}
	/* Names reach the kinds' maps. */
	static const struct {
		const char *name;
		enum nb_pattern_kind kind;
	} names[] = {{"bozo", NB_PAT_BOZO}, {"wood", NB_PAT_WOOD}, {"marble", NB_PAT_MARBLE},
		     {"agate", NB_PAT_AGATE}, {"radial", NB_PAT_RADIAL}, {"mandel", NB_PAT_MANDEL},
		     {"checker", NB_PAT_CHECKER}, {"brick", NB_PAT_BRICK},
		     {"hexagon", NB_PAT_HEXAGON}, {"granite", NB_PAT_GRANITE},
		     {"spotted", NB_PAT_SPOTTED}, {"no_such_pattern", NB_PAT_NONE}};
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
		const struct nb_transfer *a = nb_transfer_pov_default(pool, names[i].name);
		const struct nb_map *m = nb_map_pov_default(names[i].kind);
		int ok = a && a->n == m->n && a->is_list == m->is_list;
		for (int j = 0; ok && j < m->n; j++)
			ok = a->entries[j].value == m->entries[j].value &&
			     a->entries[j].rgb[0] == (float)m->entries[j].color.r &&
			     a->entries[j].rgb[1] == (float)m->entries[j].color.g &&
			     a->entries[j].rgb[2] == (float)m->entries[j].color.b;
		tap_ok(ok, "nb_transfer_pov_default(\"%s\") has the %s map", names[i].name,
		       names[i].kind == NB_PAT_NONE ? "grey" : names[i].name);
	}
	float c[3];
	nb_transfer_eval(nb_transfer_pov_default(pool, "bozo"), 0.515, 0, 0, 0, c);
	tap_ok(near3(c, 0, 1, 0, 0), "default bozo at 0.515 is pure green (docs/povray-media.md 4.2)");
	nb_transfer_eval(nb_transfer_pov_default(pool, "gradient"), 0.3, 0, 0, 0, c);
	tap_ok(c[0] == (float)0.3 && c[1] == c[0] && c[2] == c[0], "default gradient: rgb v");
}

static const struct nb_transfer *color_map(const float (*e)[4], int n, int list)
{
	struct nb_transfer_entry ent[8];
	for (int i = 0; i < n; i++)
		ent[i] = (struct nb_transfer_entry){.value = e[i][0],
						    .rgb = {e[i][1], e[i][2], e[i][3]}};
	return nb_transfer_new(pool, NB_TRANSFER_COLOR_MAP, ent, n, list, NULL);
}

static void test_color_maps(void)
{
	/* red to 0.5, a step to blue, blue to green at 1. */
	static const float steps[][4] = {{0, 1, 0, 0}, {0.5f, 1, 0, 0}, {0.5f, 0, 0, 1}, {1, 0, 1, 0}};
	const struct nb_transfer *tf = color_map(steps, 4, 0);
	float c[3];
	tap_ok(tf != NULL, "colour map with a step builds");
	nb_transfer_eval(tf, -1.0, 0, 0, 0, c);
	tap_ok(near3(c, 1, 0, 0, 0), "below the first entry: the first colour");
	nb_transfer_eval(tf, 0.25, 0, 0, 0, c);
	tap_ok(near3(c, 1, 0, 0, 0), "0.25: red");
	nb_transfer_eval(tf, 0.5, 0, 0, 0, c);
	tap_ok(near3(c, 1, 0, 0, 0), "at the step's value 0.5: the lower side (red), as nb_map_search");
	nb_transfer_eval(tf, 0.5000001, 0, 0, 0, c);
	tap_ok(near3(c, 0, 2e-7, 1, 2e-7), "just above the step: blue");
	nb_transfer_eval(tf, 0.75, 0, 0, 0, c);
	tap_ok(near3(c, 0, 0.5, 0.5, 0), "0.75: half blue, half green");
	nb_transfer_eval(tf, 1.0, 0, 0, 0, c);
	tap_ok(near3(c, 0, 1, 0, 0), "at the last entry: the last colour");
	nb_transfer_eval(tf, 7.0, 0, 0, 0, c);
	tap_ok(near3(c, 0, 1, 0, 0), "above the last entry: the last colour");

	/* A list: block selection by floor(v), clamped. */
	static const float blocks[][4] = {{0, 1, 0, 0}, {1, 0, 1, 0}, {2, 0, 0, 1}};
	const struct nb_transfer *list = color_map(blocks, 3, 1);
	static const struct {
		double v;
		int block;
	} sel[] = {{-0.5, 0}, {0.0, 0}, {0.99, 0}, {1.0, 1}, {1.5, 1}, {2.0, 2}, {2.7, 2}, {10, 2}};
	int ok = list && list->is_list;
	for (size_t i = 0; ok && i < sizeof sel / sizeof sel[0]; i++) {
		nb_transfer_eval(list, sel[i].v, 0, 0, 0, c);
		ok = same_floats(c, list->entries[sel[i].block].rgb, 3);
		if (!ok)
			printf("# list at %g: got %g %g %g\n", sel[i].v, c[0], c[1], c[2]);
	}
	tap_ok(ok, "list: clamp(floor(v)) selects the block, no blending (8 values)");

	float k[3] = {0.25f, 0.5f, 0.75f};
	const struct nb_transfer *cst = nb_transfer_constant(pool, k);
	nb_transfer_eval(cst, 123.0, 1, 2, 3, c);
	tap_ok(cst && same_floats(c, k, 3), "constant: its colour whatever v is");
}

/* A pigment and a density with the same pattern and colour map: bit for bit the same
 * colours at 100 points. */
static void compare_pigment(struct nb_pattern *pat, const struct nb_map *map, const char *what)
{
	struct nb_pigment pg = {.kind = NB_PIGMENT_PATTERN, .pattern = *pat, .map = map};
	struct nb_density_rgb d;
	d.density = nb_density_pattern(pool, pat);
	d.transfer = map ? nb_transfer_from_map(pool, map, NULL) :
			   nb_transfer_pov_default_kind(pool, pat->kind);
	if (!tap_ok(d.density && d.transfer, "%s: density and transfer built", what))
		return;
	int bad = 0;
	for (int i = 0; i < 100; i++) {
		nb_vec3 p = nb_v3(-3.0 + 0.0613 * i, 1.7 - 0.0291 * i, 0.37 * sin(0.7 * i));
		float want[3], got[3];
		pigment_rgb(&pg, p, want);
		nb_density_rgb_eval(&d, p.x, p.y, p.z, got);
		if (!same_floats(got, want, 3)) {
			if (!bad)
				printf("# %s at %d: got %.9g %.9g %.9g, pigment %.9g %.9g %.9g\n", what,
				       i, got[0], got[1], got[2], want[0], want[1], want[2]);
			bad++;
		}
	}
	tap_ok(bad == 0, "%s: transfer(density) = pigment at 100 points bit for bit (%d differ)",
	       what, bad);
}

#define E(v, r, g, b) {.value = (v), .color = {(r), (g), (b), 0, 0}}

static void test_pigment_agreement(void)
{
	/* Colours chosen as floats (POV-Ray's colours are floats; the pigment code keeps
	 * doubles, so a colour like 0.3 is where the two could differ). */
	static struct nb_map_entry entries[] = {
		E(0.1f, 0.25f, 0.125f, 1.0f), E(0.35f, 0.75f, 0.5f, 0.0f), E(0.35f, 0.1f, 0.9f, 0.3f),
		E(0.6f, 0.2f, 0.4f, 0.6f), E(0.85f, 1.0f, 1.0f, 0.05f)
	};
	static const struct nb_map map = {NB_MAP_COLOR, 5, entries, 0};
	static struct nb_pattern granite, bozo, checker, marble, grad;
	nb_pattern_init(&granite, NB_PAT_GRANITE, 2);
	compare_pigment(&granite, &map, "granite with a 5-entry colour map");
	nb_pattern_init(&bozo, NB_PAT_BOZO, 2);
	bozo.has_turb = 1;
	bozo.turb = nb_v3(0.5, 0.5, 0.5);
	compare_pigment(&bozo, NULL, "bozo with turbulence, default map");
	nb_pattern_init(&checker, NB_PAT_CHECKER, 2);
	compare_pigment(&checker, NULL, "checker, default block list");
	nb_pattern_init(&marble, NB_PAT_MARBLE, 1);
	compare_pigment(&marble, NULL, "marble, default map");
	nb_pattern_init(&grad, NB_PAT_GRADIENT, 2);
	grad.u.gradient = nb_v3(1, 1, 0);
	grad.frequency = 3.0f;
	compare_pigment(&grad, &map, "gradient <1,1,0> frequency 3 with the colour map");
}

/* Only for the gradient warp below, which must outlive the pool (it does: main's end). */
static struct nb_warp shift_warp;

static void test_mapped_general(void)
{
	/* Outer: gradient y translated by <0.25, 0, 0> (its map point is p - <0.25,0,0>).
	 * Entries: 0 -> constant red; 1 -> gradient x through the grey ramp, evaluated at the
	 * outer pattern's warped point. */
	static struct nb_pattern outer, inner;
	nb_pattern_init(&outer, NB_PAT_GRADIENT, 2);
	outer.u.gradient = nb_v3(0, 1, 0);
	shift_warp.kind = NB_WARP_TRANSFORM;
	nb_transform_translate(&shift_warp.u.trans, nb_v3(0.25, 0, 0));
	outer.warps = &shift_warp;
	outer.n_warps = 1;
	nb_pattern_init(&inner, NB_PAT_GRADIENT, 2);
	inner.u.gradient = nb_v3(1, 0, 0);
	float red[3] = {1, 0, 0};
	struct nb_transfer_entry e[2] = {
		{.value = 0.0f, .pair = {NULL, nb_transfer_constant(pool, red)}},
		{.value = 1.0f, .pair = {nb_density_pattern(pool, &inner),
					  nb_transfer_pov_default_kind(pool, NB_PAT_GRADIENT)}},
	};
	struct nb_error err;
	const struct nb_transfer *mapped = nb_transfer_new(pool, NB_TRANSFER_MAPPED, e, 2, 0, &err);
	struct nb_density_rgb d = {nb_density_pattern(pool, &outer), mapped};
	int bad = 0;
	for (int i = 0; i < 40; i++) {
		double x = 0.3 + 0.015 * i, y = 0.02 + 0.024 * i, z = 0.1 * i;
		double w = y, g = x - 0.25;
		float c[3];
		nb_density_rgb_eval(&d, x, y, z, c);
		if (!near3(c, (1 - w) + w * g, w * g, w * g, 1e-6)) {
			if (!bad)
				printf("# mapped at %g %g: got %g %g %g\n", x, y, c[0], c[1], c[2]);
			bad++;
		}
	}
	tap_ok(mapped && bad == 0, "mapped: constant and gradient pairs blended by the outer "
	       "value, nested gradient at the warped point (40 points)");

	/* The same as a pigment_map: the same colours to float rounding (the pigment blends
	 * the nested grey in double, the transfer after its float rounding). */
	static struct nb_pigment solid_red = {.kind = NB_PIGMENT_SOLID, .color = {1, 0, 0, 0, 0}};
	static struct nb_pigment grey_x;
	grey_x = (struct nb_pigment){.kind = NB_PIGMENT_PATTERN, .pattern = inner};
	static struct nb_map_entry pe[2];
	pe[0] = (struct nb_map_entry){.value = 0.0f, .pigment = &solid_red};
	pe[1] = (struct nb_map_entry){.value = 1.0f, .pigment = &grey_x};
	struct nb_map pmap = {NB_MAP_PIGMENT, 2, pe, 0};
	struct nb_pigment pg = {.kind = NB_PIGMENT_PATTERN, .pattern = outer, .map = &pmap};
	double worst = 0;
	for (int i = 0; i < 40; i++) {
		double x = 0.3 + 0.015 * i, y = 0.02 + 0.024 * i, z = 0.1 * i;
		float c[3];
		nb_density_rgb_eval(&d, x, y, z, c);
		struct nb_color p = nb_pigment_eval(&pg, nb_v3(x, y, z));
		worst = fmax(worst, fmax(fabs(c[0] - p.r), fmax(fabs(c[1] - p.g), fabs(c[2] - p.b))));
	}
	tap_ok(worst < 1e-6, "mapped = the same pigment_map within 1e-6 (worst %.2g)", worst);

	/* GENERAL: weights 1 and 3, red and a gradient pair. */
	float blue[3] = {0, 0, 1};
	struct nb_transfer_entry g[3] = {
		{.value = 1.0f, .pair = {NULL, nb_transfer_constant(pool, red)}},
		{.value = 3.0f, .pair = {NULL, nb_transfer_constant(pool, blue)}},
		{.value = 0.0f, .pair = {nb_density_pattern(pool, &inner), NULL}},
	};
	const struct nb_transfer *avg = nb_transfer_new(pool, NB_TRANSFER_GENERAL, g, 3, 0, &err);
	float c[3];
	nb_transfer_eval(avg, 0.9, 0.5, 0, 0, c);
	tap_ok(avg && near3(c, 0.25, 0, 0.75, 0), "general: (1 red + 3 blue + 0 grey) / 4");
	g[2].value = 4.0f;
	avg = nb_transfer_new(pool, NB_TRANSFER_GENERAL, g, 3, 0, &err);
	nb_transfer_eval(avg, 0.9, 0.5, 0, 0, c);
	tap_ok(avg && near3(c, 0.125 + 0.25, 0.25, 0.375 + 0.25, 1e-7),
	       "general: the nested gradient (0.5 at x = .5) weighted 4 of 8");
	/* A general sum in a mapped entry in a colour map's place: kinds compose. */
	struct nb_transfer_entry nest[2] = {
		{.value = 0.0f, .pair = {NULL, avg}},
		{.value = 1.0f, .pair = {NULL, nb_transfer_constant(pool, blue)}},
	};
	const struct nb_transfer *deep = nb_transfer_new(pool, NB_TRANSFER_MAPPED, nest, 2, 0, &err);
	nb_transfer_eval(deep, 0.5, 0.5, 0, 0, c);
	tap_ok(deep && near3(c, 0.1875, 0.125, 0.8125, 1e-7),
	       "mapped over a general entry: half of each");

	/* eval_n == eval for every kind, over several batches. */
	const struct nb_transfer *all[] = {mapped, avg, deep, nb_transfer_pov_default(pool, "bozo"),
					   nb_transfer_pov_default(pool, "checker")};
	static double vs[NPTS], xs[NPTS], ys[NPTS], zs[NPTS];
	static float one[3 * NPTS], many[3 * NPTS];
	for (int i = 0; i < NPTS; i++) {
		vs[i] = -0.2 + 0.0173 * i;
		xs[i] = 0.1 + 0.004 * i;
		ys[i] = 0.9 - 0.0041 * i;
		zs[i] = 0.01 * i;
	}
	for (size_t t = 0; t < sizeof all / sizeof all[0]; t++) {
		for (int i = 0; i < NPTS; i++)
			nb_transfer_eval(all[t], vs[i], xs[i], ys[i], zs[i], one + 3 * i);
		nb_transfer_eval_n(all[t], NPTS, vs, xs, ys, zs, many);
		tap_ok(same_floats(one, many, 3 * NPTS), "transfer %zu: eval_n = eval bit for bit "
		       "(%d points)", t, NPTS);
	}
	/* And through the RGB density (values, then map points). */
	for (int i = 0; i < NPTS; i++)
		nb_density_rgb_eval(&d, xs[i], ys[i], zs[i], one + 3 * i);
	nb_density_rgb_eval_n(&d, NPTS, xs, ys, zs, many);
	tap_ok(same_floats(one, many, 3 * NPTS), "mapped RGB density: eval_n = eval bit for bit");
	struct nb_density_rgb none = {NULL, nb_transfer_pov_default(pool, "bozo")};
	nb_density_rgb_eval(&none, 1, 2, 3, c);
	tap_ok(near3(c, 1, 1, 1, 0), "no density: value 0 (bozo's white)");
}

static void test_errors(void)
{
	struct nb_error err;
	/* Entries out of order are POV-Ray's too: its search scans from the first entry to the
	 * first value at or above v (blending it with the one before), and anything at or above
	 * the last entry's value takes the last. */
	static const float disorder[][4] = {{0, 1, 0, 0}, {0.5f, 0, 1, 0}, {0.25f, 0, 0, 1}};
	struct nb_transfer_entry e[3];
	for (int i = 0; i < 3; i++) {
		e[i] = (struct nb_transfer_entry){.value = disorder[i][0]};
		memcpy(e[i].rgb, &disorder[i][1], sizeof e[i].rgb);
	}
	nb_error_clear(&err);
	const struct nb_transfer *tf = nb_transfer_new(pool, NB_TRANSFER_COLOR_MAP, e, 3, 0, &err);
	tap_ok(tf != NULL, "entries out of order are accepted, as in POV-Ray: \"%s\"", err.message);
	if (tf) {
		float c[3];
		nb_transfer_eval(tf, 0.2, 0, 0, 0, c);
		tap_ok(near3(c, 0.6, 0.4, 0, 1e-6), "out of order, 0.2: blends 0 and 0.5, skipping 0.25");
		nb_transfer_eval(tf, 0.1, 0, 0, 0, c);
		tap_ok(near3(c, 0.8, 0.2, 0, 1e-6), "0.1: 0 and 0.5 too");
		nb_transfer_eval(tf, 0.25, 0, 0, 0, c);
		tap_ok(near3(c, 0, 0, 1, 0), "0.25, the last entry's value: the last entry");
		nb_transfer_eval(tf, 0.4, 0, 0, 0, c);
		tap_ok(near3(c, 0, 0, 1, 0), "0.4, above the last entry's value: the last entry");
	}
	for (int i = 0; i < 3; i++)
		e[i].value = 0.0f;
	nb_error_clear(&err);
	tf = nb_transfer_new(pool, NB_TRANSFER_GENERAL, e, 3, 0, &err);
	tap_ok(!tf && err.status == NB_ERR_INVALID, "general with total weight 0: \"%s\"",
	       err.message);
	e[0].value = 2.0f;
	e[1].value = -2.0f;
	tf = nb_transfer_new(pool, NB_TRANSFER_GENERAL, e, 3, 0, &err);
	tap_ok(!tf, "general with weights 2 and -2 (sum 0) rejected");
	nb_error_clear(&err);
	tf = nb_transfer_new(pool, NB_TRANSFER_COLOR_MAP, e, 0, 0, &err);
	tap_ok(!tf && err.status == NB_ERR_INVALID, "no entries rejected");

	static struct nb_map_entry me[] = {E(0.6f, 1, 1, 1), E(0.2f, 0, 0, 0)};
	struct nb_map m = {NB_MAP_COLOR, 2, me, 0};
	nb_error_clear(&err);
	tf = nb_transfer_from_map(pool, &m, &err);
	tap_ok(tf != NULL, "a colour map out of order from the parser is kept: \"%s\"", err.message);
	if (tf) {
		float c[3];
		nb_transfer_eval(tf, 0.1, 0, 0, 0, c);
		tap_ok(near3(c, 1, 1, 1, 0), "below the first entry: the first");
		nb_transfer_eval(tf, 0.3, 0, 0, 0, c);
		tap_ok(near3(c, 0, 0, 0, 0), "at or above the last entry's value (0.2): the last");
	}
	m.kind = NB_MAP_PIGMENT;
	nb_error_clear(&err);
	tf = nb_transfer_from_map(pool, &m, &err);
	tap_ok(!tf && err.status == NB_ERR_INVALID, "a pigment map is not a colour map");
	/* A transfer built by hand without entries is black, not a crash. */
	struct nb_transfer hand = {.kind = NB_TRANSFER_COLOR_MAP, .entries = NULL, .n = 0};
	float c[3] = {5, 5, 5};
	nb_transfer_eval(&hand, 0.5, 0, 0, 0, c);
	tap_ok(c[0] == 0 && c[1] == 0 && c[2] == 0, "a hand-built map without entries: black");
	/* Equal values are allowed (a step). */
	static struct nb_map_entry eq[] = {E(0.5f, 1, 1, 1), E(0.5f, 0, 0, 0)};
	struct nb_map m2 = {NB_MAP_COLOR, 2, eq, 0};
	tap_ok(nb_transfer_from_map(pool, &m2, NULL) != NULL, "equal values make a step");
}

int main(void)
{
	pool = nb_density_pool_new();
	if (!pool)
		return 1;
	test_defaults();
	test_color_maps();
	test_pigment_agreement();
	test_mapped_general();
	test_errors();
	nb_density_pool_free(pool);
	return tap_done();
}
