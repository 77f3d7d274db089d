/* test_fog.c: fog { } parsing (src/sdl/parse_fog.c) and rendering (src/render/fog.c).
 *
 * Rendered values come from a 4x4 orthographic view of an ambient-only plane, compared with
 * POV-Ray 3.7's formulas (Trace::ComputeFog): each was also rendered by povray 3.7.0.10 with
 * +FN16 File_Gamma=1.0, which agreed to its 16-bit precision (see the comments). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nimbus/render.h"
#include "scene/scene.h"
#include "tap.h"

#include "scene_text.h"

/* A fog scene that must fail with a parse error at line:column. */
static void fails_parse(const char *text, int line, int column, const char *msg)
{
	fails(text, NB_ERR_PARSE, line, column, msg);
}

static int near(double a, double b, double tol) { return fabs(a - b) <= tol; }

static void num_is(double got, double want, double tol, const char *what)
{
	if (!tap_ok(near(got, want, tol), "%s", what))
		printf("# got %.9g, want %.9g\n", got, want);
}

#define HEAD "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"

/* ---- parsing ---- */

static void test_defaults(void)
{
	struct nb_scene *s = ok_scene(HEAD "fog { distance 3 }\n", "plain fog");
	if (!s)
		return;
	tap_ok(s->n_fogs == 1, "one fog");
	const struct nb_fog *f = &s->fogs[0];
	tap_ok(f->type == NB_FOG_CONSTANT && f->distance == 3.0, "type 1, distance 3");
	tap_ok(f->color.r == 0 && f->color.g == 0 && f->color.b == 0 && f->color.f == 0 &&
		       f->color.t == 0, "colour defaults to black");
	tap_ok(f->up.x == 0 && f->up.y == 1 && f->up.z == 0, "up defaults to y");
	tap_ok(f->offset == 0 && f->alt == 0 && f->turb_depth == 0.5 && !f->has_turb,
	       "offset 0, alt 0, turb_depth 0.5, no turbulence");
	tap_ok(f->turb_params.octaves == 6 && f->turb_params.omega == 0.5f &&
		       f->turb_params.lambda == 2.0f, "turbulence defaults 6, 0.5, 2");
	nb_scene_free(s);
}

static void test_keywords(void)
{
	struct nb_scene *s = ok_scene(HEAD
		"fog { fog_type 2 distance 5 colour rgbft <0.1, 0.2, 0.3, 0.4, 0.5>\n"
		"      fog_offset 1.5 fog_alt 0.25 turb_depth 0.3 up <0, 2, 0>\n"
		"      octaves 20 omega 0.7 lambda 3 }\n"
		"fog { 7 color red 1 turbulence 0.5 octaves 0 rotate <0, 0, 90> scale <1, 2, 1> }\n",
		"fog keywords");
	if (!s)
		return;
	tap_ok(s->n_fogs == 2, "two fogs, both kept");
	const struct nb_fog *f = &s->fogs[0];
	tap_ok(f->type == NB_FOG_GROUND && f->distance == 5 && f->offset == 1.5 && f->alt == 0.25 &&
		       f->turb_depth == 0.3, "ground fog values");
	tap_ok(near(f->color.f, 0.4, 1e-6) && near(f->color.t, 0.5, 1e-6) && near(f->color.b, 0.3, 1e-6),
	       "colour with filter and transmit");
	tap_ok(f->up.y == 1.0, "up is normalised");
	tap_ok(f->has_turb && f->turb_params.octaves == 10 && f->turb_params.omega == 0.7f &&
		       f->turb_params.lambda == 3.0f, "octaves clamped to 10; omega, lambda; turbulence on");
	f = &s->fogs[1];
	tap_ok(f->distance == 7 && f->color.r == 1, "bare float is the distance");
	tap_ok(f->has_turb && f->turb.x == 0.5 && f->turb.y == 0.5 && f->turb_params.octaves == 1,
	       "turbulence <0.5,0.5,0.5>, octaves clamped to 1");
	/* rotate z 90 takes y to -x; scale <1,2,1> leaves -x; normalised */
	tap_ok(near(f->up.x, -1, 1e-12) && near(f->up.y, 0, 1e-12) && near(f->up.z, 0, 1e-12),
	       "rotate turns up");
	tap_ok(strstr(messages, "Should use distance keyword.") != NULL, "bare float warns");
	nb_scene_free(s);
}

static void test_warnings(void)
{
	struct nb_scene *s = ok_scene(HEAD "fog { fog_type 3 distance 2 translate 1 }\nfog { rgb 1 }\n",
				      "unknown type, translate, no distance");
	if (!s)
		return;
	tap_ok(strstr(messages, "line 3: Unknown fog type.") != NULL, "unknown fog type warns at it");
	tap_ok(strstr(messages, "A fog's up vector can't be translated.") != NULL, "translate warns");
	tap_ok(s->fogs[0].up.y == 1 && s->fogs[0].type == 3, "translate leaves up; type kept");
	/* povray 3.7.0.10 accepts a fog without distance silently; it has no effect. */
	tap_ok(s->n_fogs == 2 && s->fogs[1].distance == 0, "fog without distance accepted");
	nb_scene_free(s);
}

static void test_identifiers(void)
{
	struct nb_scene *s = ok_scene(HEAD
		"#declare F = fog { fog_type 2 distance 4 color rgb 0.5 fog_alt 2 }\n"
		"#declare G = F\n"
		"fog { F distance 9 }\nfog { G }\nfog { F rotate x*90 }\n",
		"fog identifiers");
	if (!s)
		return;
	tap_ok(s->n_fogs == 3, "three fogs from identifiers");
	tap_ok(s->fogs[0].type == 2 && s->fogs[0].distance == 9 && s->fogs[0].alt == 2,
	       "identifier then modified");
	tap_ok(s->fogs[1].distance == 4 && s->fogs[1].color.g == 0.5f, "copy of an identifier");
	tap_ok(near(s->fogs[2].up.z, 1, 1e-12) && s->fogs[2].distance == 4,
	       "rotate on a declared fog; the declaration unchanged by earlier use");
	nb_scene_free(s);
}

static void test_errors(void)
{
	fails_parse(HEAD "fog { distance 2 sphere }\n", 3, 18, "No matching } in 'fog'");
	fails_parse(HEAD "fog distance 2\n", 3, 5, "Missing {");
	fails_parse(HEAD "#declare P = pigment { rgb 1 }\nfog { P }\n", 4, 7, "No matching } in 'fog'");
}

/* ---- rendering ---- */

/* The pixel value (linear) at the centre of a 4x4 orthographic view along +z from z = 0 of
 * a plane at z = depth with ambient colour c (or the background when depth <= 0). The
 * plane's inside is beyond it: a camera inside a solid plane would see no fog at all. */
static int render_one(const char *fogs, double depth, const char *plane_rgb, int alpha, float out[4])
{
	char text[2048];
	struct nb_error err;
	struct nb_image *img = NULL;
	struct nb_render_options o;
	snprintf(text, sizeof text,
		 HEAD "camera { orthographic location <0, 0, 0> direction z up y right x }\n"
		      "background { rgbt <0.2, 0.4, 0.6, 0.25> }\n%s\n"
		      "%s plane { -z, %g pigment { rgb %s } finish { ambient 1 diffuse 0 } }\n",
		 fogs, depth > 0 ? "" : "//", -depth, plane_rgb);
	struct nb_scene *s = load(text, &err);
	if (!s) {
		printf("# %d:%d: %s\n", err.line, err.column, err.message);
		return 0;
	}
	nb_render_options_init(&o);
	o.width = o.height = 4;
	o.threads = 1;
	o.alpha = alpha;
	int rc = nb_render(s, &o, &img, NULL, &err);
	nb_scene_free(s);
	if (rc != NB_OK)
		return 0;
	memcpy(out, img->rgba + 4 * (2 * 4 + 2), 4 * sizeof *out);
	nb_image_free(img);
	return 1;
}

static void test_constant(void)
{
	float c[4];
	double a = exp(-3.0 / 2.0);
	if (render_one("fog { distance 2 color rgb <1, 0.5, 0> }", 3, "<0, 0, 1>", 0, c)) {
		num_is(c[0], 1 - a, 1e-6, "constant fog red: (1 - a) * fog");
		num_is(c[1], 0.5 * (1 - a), 1e-6, "constant fog green");
		num_is(c[2], a, 1e-6, "constant fog blue: a * surface");
	}
	/* filter 0.5: the surface is seen through a * (0.5 + 0.5 * fog colour) */
	if (render_one("fog { distance 2 color rgbf <1, 0.5, 0, 0.5> }", 3, "1", 0, c)) {
		num_is(c[1], 0.5 * (1 - a) + a * (0.5 + 0.25), 1e-6, "filter tints what is behind");
		num_is(c[2], a * 0.5, 1e-6, "filter with a zero channel");
	}
	/* transmit 0.6 > a: a is raised to 0.6 */
	if (render_one("fog { distance 2 color rgbt <1, 1, 1, 0.6> }", 3, "0", 0, c))
		num_is(c[0], 0.4, 1e-6, "transmit is the least attenuation");
	/* the background is fogged over 2e10: only the fog (here with its transmit) remains */
	if (render_one("fog { distance 2 color rgbt <1, 1, 1, 0.1> }", 0, "0", 0, c))
		num_is(c[2], 0.9 + 0.1 * 0.6 * 0.75, 1e-6, "background fogged as if at 2e10");
	/* two fogs: colours add unattenuated by each other, attenuations multiply */
	double b = exp(-3.0 / 6.0);
	if (render_one("fog { distance 2 color rgb <1, 0, 0> } fog { distance 6 color rgb <0, 1, 0> }",
		       3, "<0, 0, 1>", 0, c)) {
		num_is(c[0], 1 - a, 1e-6, "first fog's colour");
		num_is(c[1], 1 - b, 1e-6, "second fog's colour, not dimmed by the first");
		num_is(c[2], a * b, 1e-6, "attenuations multiply");
	}
	/* alpha: the background's transmittance 0.25 (its transmit; rgbt under +UA) times the
	 * greyscale of the fog's attenuation, here its transmit 0.4 */
	if (render_one("fog { distance 2 color rgbt <1, 1, 1, 0.4> }", 0, "0", 1, c))
		num_is(c[3], 1 - 0.25 * 0.4, 1e-6, "alpha of a fogged background");
}

/* The hollow rule: from inside a solid (not hollow) object, no fog. */
static void test_hollow(void)
{
	float c[4];
	if (render_one("fog { distance 2 color rgb 1 } sphere { 0, 100 pigment { rgbt 1 } }", 3, "0", 0, c))
		num_is(c[0], 0, 0, "no fog inside a solid sphere");
	if (render_one("fog { distance 2 color rgb 1 } sphere { 0, 100 pigment { rgbt 1 } hollow }", 3, "0",
		       0, c))
		num_is(c[0], 1 - exp(-1.5), 1e-6, "fog inside a hollow sphere");
}

static void test_ground(void)
{
	float c[4];
	/* camera at z = 0 along +z with up = z: heights 0..4 over fog_alt 2 from offset 0:
	 * mean density (atan(2) - atan(0)) / 2 */
	double dens = atan(2.0) / 2.0, a = exp(-4.0 * dens / 3.0);
	if (render_one("fog { fog_type 2 distance 3 fog_alt 2 up z color rgb 1 }", 4, "0", 0, c))
		num_is(c[0], 1 - a, 1e-6, "ground fog: mean of 1/(1+h^2)");
	/* offset 2: heights -2..2 in units of alt 2 give -1..1: (atan(1) + 1) / 2 */
	dens = (atan(1.0) + 1.0) / 2.0;
	a = exp(-4.0 * dens / 3.0);
	if (render_one("fog { fog_type 2 distance 3 fog_alt 2 fog_offset 2 up z color rgb 1 }", 4, "0",
		       0, c))
		num_is(c[0], 1 - a, 1e-6, "ground fog below its offset is dense 1");
	/* all below the offset: constant fog */
	a = exp(-4.0 / 3.0);
	if (render_one("fog { fog_type 2 distance 3 fog_alt 2 fog_offset 9 up z color rgb 1 }", 4, "0",
		       0, c))
		num_is(c[0], 1 - a, 1e-6, "ground fog entirely below the offset");
}

int main(void)
{
	test_defaults();
	test_keywords();
	test_warnings();
	test_identifiers();
	test_errors();
	test_constant();
	test_ground();
	test_hollow();
	return tap_done();
}
