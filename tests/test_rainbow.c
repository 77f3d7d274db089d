/* test_rainbow.c: rainbows (src/sdl/parse_rainbow.c, src/render/rainbow.c) against angles
 * worked out by hand. A rainbow of angle A and width W colours the directions at angles
 * A - W/2 to A + W/2 from its antisolar direction with its colour map at the fraction of
 * the way across the band; the colour maps here run linearly from black to red, so a
 * colour's red is its index. arc_angle a and falloff_angle b (halved, a/2 and b/2 from
 * `up` around the antisolar direction) cut the band and fade it: at angle p from up, with
 * s = (p - b/2) / (a/2 - b/2), the fade is 3 s^2 - 2 s^3. The colour is mixed in as
 * POV-Ray's ComputeRainbow does (see render/rainbow.h). */
#include <math.h>

#include "render/rainbow.h"
#include "scene/scene.h"
#include "tap.h"

#include "scene_text.h"

#define RAD (M_PI / 180.0)
#define RED_MAP "colour_map { [0 rgb 0] [1 rgb <1, 0, 0>] }"

/* The unit direction at angle `from` (degrees) to +z, turned by `around` degrees from +y
 * towards +x (the default up and right of a rainbow looking along z). */
static nb_vec3 dir(double from, double around)
{
	double s = sin(from * RAD);
	return nb_v3(s * sin(around * RAD), s * cos(around * RAD), cos(from * RAD));
}

static void near(double got, double want, double tol, const char *what)
{
	tap_ok(fabs(got - want) <= tol, "%s (got %.12g, want %.12g)", what, got, want);
}

static void test_band(void)
{
	struct nb_scene *s = ok_scene("rainbow { angle 40 width 10 direction <0, 0, 3> " RED_MAP " }\n",
				      "a rainbow");
	if (!s)
		return;
	const struct nb_rainbow *r = &s->rainbows[0];
	tap_ok(s->n_rainbows == 1, "one rainbow");
	near(r->angle, 35 * RAD, 1e-15, "angle kept as the band's inner edge, in radians");
	near(r->width, 10 * RAD, 1e-15, "width in radians");
	tap_ok(r->arc_angle == 180.0 && r->falloff_angle == 180.0 && r->falloff_width == 0.0,
	       "arc_angle and falloff_angle keep POV-Ray's raw 180");
	tap_ok(r->antisolar.z == 1.0 && r->up.y == 1.0 && r->right.x == 1.0 && r->distance == 1e7,
	       "direction normalised, up y, right = up x direction, distance 1e7");
	double index, fade;
	struct nb_color c;
	tap_ok(nb_rainbow_lookup(r, dir(37.5, 0), 0, 9, &index, &fade, &c), "37.5 degrees is coloured");
	near(index, 0.25, 1e-12, "a quarter of the way across the band");
	near(c.r, 0.25, 1e-6, "colour map read at the index");
	tap_ok(fade == 0.0, "no fade without arc_angle");
	tap_ok(nb_rainbow_lookup(r, dir(44.9, 123), 0, 9, &index, &fade, &c) && fabs(index - 0.99) < 1e-9,
	       "44.9 degrees, in any turn around the direction, is 0.99 across");
	tap_ok(!nb_rainbow_lookup(r, dir(34.9, 0), 0, 9, &index, &fade, &c), "34.9 degrees is inside the band");
	tap_ok(!nb_rainbow_lookup(r, dir(45.1, 0), 0, 9, &index, &fade, &c), "45.1 degrees is outside it");
	tap_ok(!nb_rainbow_lookup(r, dir(135, 0), 0, 9, &index, &fade, &c), "the sun's half is never coloured");
	nb_scene_free(s);
}

static void test_arc(void)
{
	struct nb_scene *s = ok_scene("rainbow { angle 40 width 10 direction z up <0, 1, 1> "
				      "arc_angle 120 falloff_angle 60 " RED_MAP " }\n"
				      "rainbow { angle 40 width 10 direction z falloff_angle 60 jitter 0.1 "
				      RED_MAP " }\n", "two arcs");
	if (!s)
		return;
	const struct nb_rainbow *r = &s->rainbows[0];
	tap_ok(fabs(r->up.y - 1.0) < 1e-15 && fabs(r->up.z) < 1e-15, "up made perpendicular to the direction");
	near(r->arc_angle, 60 * RAD, 1e-15, "arc_angle halved");
	near(r->falloff_width, 30 * RAD, 1e-15, "falloff width = (arc_angle - falloff_angle) / 2");
	double index, fade;
	struct nb_color c;
	tap_ok(nb_rainbow_lookup(r, dir(40, 20), 0, 9, &index, &fade, &c) && fade == 0.0,
	       "20 degrees from up: no fade");
	tap_ok(nb_rainbow_lookup(r, dir(40, -45), 0, 9, &index, &fade, &c), "-45 degrees from up is coloured");
	near(fade, 0.5, 1e-12, "half-way through the falloff: fade 3/4 - 2/8 = 1/2");
	tap_ok(nb_rainbow_lookup(r, dir(40, 52.5), 0, 9, &index, &fade, &c), "52.5 degrees is coloured");
	near(fade, 3 * 0.5625 - 2 * 0.421875, 1e-12, "three quarters through: 3 s^2 - 2 s^3");
	tap_ok(!nb_rainbow_lookup(r, dir(40, 61), 0, 9, &index, &fade, &c), "61 degrees is past the arc");
	/* falloff_angle alone: the arc stays at the raw 180 */
	const struct nb_rainbow *q = &s->rainbows[1];
	tap_ok(q->arc_angle == 180.0, "falloff_angle alone leaves arc_angle at 180");
	tap_ok(nb_rainbow_lookup(q, dir(40, 90), 0.75, 9, &index, &fade, &c), "90 degrees from up is coloured");
	double sf = (90 * RAD - 30 * RAD) / (180.0 - 30 * RAD);
	near(fade, (3 - 2 * sf) * sf * sf, 1e-12, "and barely faded towards 180 radians");
	near(index, 0.5 + 0.05, 1e-12, "jitter 0.1 with u = 0.75 adds 0.05");
	tap_ok(nb_rainbow_lookup(q, dir(40, 90), 0.0, 9, &index, &fade, &c), "u = 0");
	near(index, 0.5 - 0.1, 1e-12, "subtracts the whole jitter");
	nb_scene_free(s);
}

/* The mixing of nb_rainbow_apply, along +z at 37.5 degrees (index 1/4 of two bands). */
static void test_mix(void)
{
	struct nb_scene *s = ok_scene("rainbow { angle 40 width 10 direction <0, 0, 1> distance 10 "
				      "colour_map { [0 rgbft <0.2, 0.4, 0.6, 0.5, 0.25>] "
				      "[1 rgbft <0.2, 0.4, 0.6, 0.5, 0.25>] } }\n"
				      "rainbow { angle 40 width 10 direction z "
				      "colour_map { [0 rgb 0] [1 rgb <1, 0, 0>] } }\n", "mixing");
	if (!s)
		return;
	struct nb_tracer t;
	nb_tracer_init(&t, s, 0);
	struct nb_interiors in = {0};
	struct nb_ray ray = {nb_v3(0, 0, 0), dir(37.5, 0)};
	struct nb_rgb col = {1, 1, 1};
	double transm = 1.0;
	nb_rainbow_apply(&t, &in, &ray, 5.0, &col, &transm);
	double k = exp(-0.5), ki = 1 - k, f = 0.5 * ki;
	double k2 = exp(-5.0 / 1e7);
	/* the second rainbow: colour <0.25, 0, 0>, no filter or transmit */
	near(col.r, (k * ((1 - f) + f * 0.2) + ki * 0.2 + k2 + (1 - k2) * 0.25) / 2, 1e-7,
	     "red: the mean of the two rainbows");
	near(col.g, (k * ((1 - f) + f * 0.4) + ki * 0.4 + k2) / 2, 1e-7, "green");
	near(transm, k * 0.25 * k2 * 0.0, 1e-12, "transmittance times every k T");
	/* the sky (2e10 away): k rises to the transmit */
	col = (struct nb_rgb){1, 1, 1};
	transm = 1.0;
	nb_rainbow_apply(&t, &in, &ray, 2e10, &col, &transm);
	near(col.b, (0.25 * ((1 - 0.375) + 0.375 * 0.6) + 0.75 * 0.6 + 0.0) / 2, 1e-7,
	     "sky: the transmit is the least weight of the incoming colour");
	col = (struct nb_rgb){1, 1, 1};
	t.quality = 8;
	nb_rainbow_apply(&t, &in, &ray, 5.0, &col, &transm);
	tap_ok(col.r == 1 && col.g == 1 && col.b == 1, "nothing below +Q9");
	nb_tracer_release(&t);
	nb_scene_free(s);
}

int main(void)
{
	test_band();
	test_arc();
	test_mix();
	fails("rainbow { angle 42 }\n", NB_ERR_PARSE, 1, 20, "Rainbow's direction vector is zero.");
	fails("rainbow { direction z up 0 }\n", NB_ERR_PARSE, 1, 0, "Rainbow's up vector is zero.");
	fails("rainbow { direction y }\n", NB_ERR_PARSE, 1, 0, "Rainbow's up and direction vector are co-linear.");
	fails("rainbow { direction z arc_angle 400 }\n", NB_ERR_PARSE, 1, 23,
	      "Illegal arc angle in rainbow (Use value from 0 to 360 degrees).");
	fails("rainbow { direction z arc_angle 20 falloff_angle 30 }\n", NB_ERR_PARSE, 1, 0,
	      "Arc angle is smaller than falloff angle in rainbow.");
	fails("rainbow { direction z foo }\n", NB_ERR_PARSE, 1, 0, "");
	return tap_done();
}
