/* study_pattern.c: the scenes of a pattern study (study.h).
 *
 * A pattern cell is two renders of scene text written here:
 * - the slice: the plane z = 0 seen through an orthographic camera, x from -aspect to
 *   aspect and y from -1 to 1, with the pattern as a pigment through the grey map
 *   [0 rgb 0] [1 rgb 1] and finish { ambient 1 diffuse 0 } in a linear working space
 *   (assumed_gamma 1), so each pixel's red value is the pattern's raw value there (no
 *   anti-aliasing unless asked for); study.c maps it through the colour map and counts
 *   the histogram;
 * - the swatch: the same values as the density of a medium filling the cube -0.5..0.5
 *   (the density scaled by 0.5, so the cube's middle section is the slice's -1..1):
 *   isotropic scattering 4 and absorption 0.5 per unit at density 1, method 3 with 8
 *   samples, lit by a parallel sun from the upper left through shadow rays, over a dark
 *   checkered floor under a sky_sphere gradient. (Weaker scattering over a light floor
 *   left the structure of a medium whose values stay between 0.2 and 0.7, granite's, as a
 *   uniform haze; this shows its self-shadowed surface.)
 *
 * Presets (textures/clouds.inc, fire.inc, smoke.inc) are studied through their own
 * identifiers, declared for each cell as a scene study declares them: the slice shows
 * Name_Density() through the grey map over the preset's container, and the swatch is the
 * object Name() itself.
 */
#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "nimbus/pattern.h"

#include "cli/heatmap.h"
#include "cli/study.h"

enum family { NOISE, GEOMETRIC, CELLULAR, FRACTAL, BLOCK };

struct pattern_info {
	const char *name;
	enum family family;
	const char *args; /* what the pattern needs after its name */
};

static const struct pattern_info PATTERNS[] = {
	{"bozo", NOISE, " scale 0.35"},
	{"spotted", NOISE, " scale 0.35"},
	{"bumps", NOISE, " scale 0.35"},
	{"dents", NOISE, " scale 0.35"},
	{"granite", NOISE, ""},
	{"wrinkles", NOISE, ""},
	{"agate", NOISE, ""},
	{"marble", NOISE, ""},
	{"wood", NOISE, ""},
	{"leopard", NOISE, " scale 0.25"},
	{"onion", GEOMETRIC, ""},
	{"gradient", GEOMETRIC, " <1, 1, 0>"},
	{"spherical", GEOMETRIC, ""},
	{"cylindrical", GEOMETRIC, ""},
	{"planar", GEOMETRIC, ""},
	{"boxed", GEOMETRIC, ""},
	{"radial", GEOMETRIC, " frequency 6"},
	{"spiral1", GEOMETRIC, " 4"},
	{"spiral2", GEOMETRIC, " 4"},
	{"ripples", GEOMETRIC, ""},
	{"waves", GEOMETRIC, ""},
	{"quilted", GEOMETRIC, " control0 1 control1 1 scale 0.5"},
	{"cells", CELLULAR, " scale 0.25"},
	{"crackle", CELLULAR, " scale 0.5"},
	{"mandel", FRACTAL, " 40 scale 1.2 translate -0.6 * x"},
	{"julia", FRACTAL, " <0.353, 0.288>, 40"},
	{"checker", BLOCK, " scale 0.5"},
	{"brick", BLOCK, " brick_size <0.6, 0.25, 0.3> mortar 0.05"},
	{"hexagon", BLOCK, " scale 0.3 rotate 90 * x"},
};

/* Presets: the include file, the macro prefix, and the default sheet. */
struct preset_info {
	const char *name; /* as given to --pattern (case-insensitive) */
	const char *file;
	const char *prefix;
	const char *vary[2];
};

static const struct preset_info PRESETS[] = {
#include "cli/study_presets.def"
	{NULL, NULL, NULL, {NULL, NULL}}};

static const struct pattern_info *find_pattern(const char *name)
{
	for (size_t i = 0; i < sizeof PATTERNS / sizeof PATTERNS[0]; i++)
		if (!strcmp(PATTERNS[i].name, name))
			return &PATTERNS[i];
	return NULL;
}

static const struct preset_info *find_preset(const char *name)
{
	for (size_t i = 0; PRESETS[i].name; i++)
		if (!strcasecmp(PRESETS[i].name, name) || !strcmp(PRESETS[i].prefix, name))
			return &PRESETS[i];
	return NULL;
}

int nb_study_pattern_is_preset(const char *pattern)
{
	return pattern && find_preset(pattern) != NULL;
}

static const char *const PARAMS[] = {"turbulence", "octaves",         "omega",
				     "lambda",     "noise_generator", "scale",
				     "frequency",  "phase",           "wave"};
static const char *const WAVES[] = {"ramp_wave",    "sine_wave",  "triangle_wave",
				    "scallop_wave", "cubic_wave", "poly_wave"};

static int known_param(const char *p)
{
	for (size_t i = 0; i < sizeof PARAMS / sizeof PARAMS[0]; i++)
		if (!strcmp(PARAMS[i], p))
			return 1;
	return 0;
}

static int known_wave(const char *w)
{
	for (size_t i = 0; i < sizeof WAVES / sizeof WAVES[0]; i++)
		if (!strcmp(WAVES[i], w))
			return 1;
	return 0;
}

static void pattern_list(char *out, size_t n)
{
	size_t len = 0;
	for (size_t i = 0; i < sizeof PATTERNS / sizeof PATTERNS[0] && len < n; i++)
		len += (size_t)snprintf(out + len, n - len, "%s%s", i ? ", " : "",
					PATTERNS[i].name);
	for (size_t i = 0; PRESETS[i].name && len < n; i++)
		len += (size_t)snprintf(out + len, n - len, ", %s", PRESETS[i].name);
}

/* The default sheet of a family: what its look depends on most. */
static const char *const *family_defaults(enum family f)
{
	static const char *const noise[2] = {"octaves=1,2,4,6", "omega=0.3,0.5,0.7"};
	static const char *const geometric[2] = {
		"turbulence=0,0.25,0.5,1", "wave=ramp_wave,sine_wave,triangle_wave,scallop_wave,"
					   "cubic_wave"};
	static const char *const cellular[2] = {"turbulence=0,0.2,0.5", "scale=0.5,1,2"};
	static const char *const fractal[2] = {"turbulence=0,0.02,0.05", "frequency=1,2,4"};
	static const char *const block[2] = {"turbulence=0,0.1,0.3", "scale=0.5,1,2"};
	switch (f) {
	case NOISE: return noise;
	case GEOMETRIC: return geometric;
	case CELLULAR: return cellular;
	case FRACTAL: return fractal;
	default: return block;
	}
}

int nb_study_pattern_check(const char *pattern, struct nb_study_vary *vary, int *n_vary, char *msg,
			   size_t n)
{
	const struct pattern_info *pi = find_pattern(pattern);
	const struct preset_info *pr = pi ? NULL : find_preset(pattern);
	if (!pi && !pr) {
		char list[1200];
		pattern_list(list, sizeof list);
		return nb_study_fail(msg, n,
				     "--pattern %s: no such pattern or preset (patterns: %s)",
				     pattern, list);
	}
	if (*n_vary == 0) {
		const char *const *d = pr ? pr->vary : family_defaults(pi->family);
		for (int k = 0; k < 2; k++)
			if (nb_study_parse_vary(d[k], pi != NULL, &vary[k], msg, n))
				return -1;
		*n_vary = 2;
	}
	for (int k = 0; k < *n_vary && pi; k++) {
		const struct nb_study_vary *v = &vary[k];
		if (!known_param(v->name))
			return nb_study_fail(
				msg, n,
				"--vary %s: %s has no parameter '%s' (turbulence, octaves, "
				"omega, lambda, noise_generator, scale, frequency, phase, "
				"wave)",
				v->name, pattern, v->name);
		int is_wave = !strcmp(v->name, "wave");
		if (pi->family == BLOCK &&
		    (is_wave || !strcmp(v->name, "frequency") || !strcmp(v->name, "phase")))
			return nb_study_fail(msg, n,
					     "--vary %s: %s is a block pattern, without waves "
					     "(frequency, phase and wave do not change it)",
					     v->name, pattern);
		for (int i = 0; i < v->n; i++) {
			if (is_wave && !known_wave(v->value[i]))
				return nb_study_fail(
					msg, n,
					"--vary wave: '%s' is not a wave type (ramp_wave, "
					"sine_wave, triangle_wave, scallop_wave, cubic_wave, "
					"poly_wave)",
					v->value[i]);
			if (!is_wave && v->bare[i])
				return nb_study_fail(msg, n, "--vary %s: '%s' is not a number",
						     v->name, v->value[i]);
			if (!is_wave && v->value[i][0] == '"')
				return nb_study_fail(msg, n,
						     "--vary %s: %s takes numbers, not strings",
						     v->name, v->name);
		}
	}
	return 0;
}

const char *nb_study_pattern_note(const char *pattern, const struct nb_study_vary *vary, int n_vary)
{
	if (!find_pattern(pattern))
		return "";
	int turb = 0, shape = 0;
	for (int k = 0; k < n_vary; k++) {
		turb |= !strcmp(vary[k].name, "turbulence");
		shape |= !strcmp(vary[k].name, "octaves") || !strcmp(vary[k].name, "omega") ||
			 !strcmp(vary[k].name, "lambda");
	}
	return shape && !turb ? "turbulence 0.3 (octaves, omega and lambda shape turbulence)" : "";
}

/* A growing string. */
struct text {
	char *s;
	size_t len, cap;
	int failed;
};

static void put(struct text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(struct text *t, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int need = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (t->failed || need < 0)
		return;
	if (t->len + (size_t)need + 1 > t->cap) {
		size_t cap = (t->cap ? t->cap * 2 : 4096) + (size_t)need;
		char *s = realloc(t->s, cap);
		if (!s) {
			t->failed = 1;
			return;
		}
		t->s = s;
		t->cap = cap;
	}
	va_start(ap, fmt);
	vsnprintf(t->s + t->len, t->cap - t->len, fmt, ap);
	va_end(ap);
	t->len += (size_t)need;
}

static const char *value_of(const char *param, const char *const *names, const char *const *values,
			    int n)
{
	for (int k = 0; k < n; k++)
		if (!strcmp(names[k], param))
			return values[k];
	return NULL;
}

static void block_entries(struct text *t, const struct pattern_info *pi, const char *kind);

/* The pattern and its modifiers, the body of a pigment or density before its map; a block
 * pattern's list of `kind` entries comes right after its name. */
static void pattern_body(struct text *t, const struct pattern_info *pi, const char *const *names,
			 const char *const *values, int n, const char *kind)
{
	put(t, "%s", pi->name);
	if (pi->family == BLOCK)
		block_entries(t, pi, kind);
	put(t, "%s", pi->args);
	const char *turb = value_of("turbulence", names, values, n);
	if (!turb && (value_of("octaves", names, values, n) ||
		      value_of("omega", names, values, n) || value_of("lambda", names, values, n)))
		turb = "0.3";
	if (turb)
		put(t, " turbulence %s", turb);
	static const char *const mods[] = {"octaves",         "omega",     "lambda",
					   "noise_generator", "frequency", "phase"};
	for (size_t i = 0; i < sizeof mods / sizeof mods[0]; i++) {
		const char *v = value_of(mods[i], names, values, n);
		if (v)
			put(t, " %s %s", mods[i], v);
	}
	const char *w = value_of("wave", names, values, n);
	if (w)
		put(t, " %s", w);
	const char *sc = value_of("scale", names, values, n);
	if (sc)
		put(t, " scale %s", sc);
}

static void block_entries(struct text *t, const struct pattern_info *pi, const char *kind)
{
	/* a block pattern's value is its block's index: 0 and 1 (hexagon: 0, 0.5, 1) */
	if (!strcmp(pi->name, "hexagon"))
		put(t, " %s { rgb 0 }, %s { rgb 0.5 }, %s { rgb 1 }", kind, kind, kind);
	else
		put(t, " %s { rgb 0 }, %s { rgb 1 }", kind, kind);
}

static void common_head(struct text *t)
{
	put(t, "// written by nimbus study\n#version 3.7;\n"
	       "global_settings { assumed_gamma 1.0 }\n");
}

static void slice_camera(struct text *t, double cx, double cy, double cz, double half)
{
	put(t,
	    "camera { orthographic location <%g, %g, %g> look_at <%g, %g, %g>\n"
	    "\tright x * %g * image_width / image_height up y * %g }\n",
	    cx, cy, cz - 10, cx, cy, cz, 2 * half, 2 * half);
}

static void swatch_setting(struct text *t, double floor_y)
{
	put(t,
	    "light_source { <-300, 500, -400> rgb 1.3 parallel point_at <0, 0, 0> }\n"
	    "sky_sphere { pigment { gradient y color_map { [0 rgb <0.82, 0.86, 0.92>]\n"
	    "\t[1 rgb <0.3, 0.45, 0.78>] } } }\n"
	    "plane { y, %g pigment { checker rgb 0.3, rgb 0.22 scale 0.25 }\n"
	    "\tfinish { ambient 0.25 diffuse 0.7 } }\n",
	    floor_y);
}

static char *preset_scene(const struct preset_info *pr, int kind)
{
	struct text t = {0};
	common_head(&t);
	put(&t,
	    "#include \"%s\"\n#declare Study_Object = object { %s() }\n"
	    "#declare Study_Lo = min_extent(Study_Object);\n"
	    "#declare Study_Hi = max_extent(Study_Object);\n"
	    "#declare Study_C = (Study_Lo + Study_Hi) / 2;\n"
	    "#declare Study_S = max(Study_Hi.x - Study_Lo.x, Study_Hi.y - Study_Lo.y) / 2;\n",
	    pr->file, pr->prefix);
	if (kind == 0) {
		put(&t,
		    "camera { orthographic location Study_C - 10 * Study_S * z look_at Study_C\n"
		    "\tright x * 2 * Study_S * image_width / image_height up y * 2 * Study_S }\n"
		    "plane { z, Study_C.z pigment { %s_Density() color_map { [0 rgb 0] [1 rgb 1] } "
		    "}\n"
		    "\tfinish { ambient 1 diffuse 0 } }\n",
		    pr->prefix);
	} else {
		put(&t, "camera { location Study_C + Study_S * <1.2, 0.9, -2.6>\n"
			"\tlook_at Study_C right x * image_width / image_height angle 50 }\n"
			"light_source { Study_C + <-300, 500, -400> rgb 1.3 parallel point_at "
			"Study_C }\n"
			"sky_sphere { pigment { gradient y color_map { [0 rgb <0.82, 0.86, 0.92>]\n"
			"\t[1 rgb <0.3, 0.45, 0.78>] } } }\n"
			"plane { y, Study_Lo.y - 0.001 pigment { checker rgb 0.3, rgb 0.22\n"
			"\tscale Study_S / 4 } finish { ambient 0.25 diffuse 0.7 } }\n"
			"object { Study_Object }\n");
	}
	return t.failed ? (free(t.s), NULL) : t.s;
}

char *nb_study_pattern_scene(const char *pattern, int kind, const char *const *names,
			     const char *const *values, const int *bare, int n)
{
	(void)bare;
	const struct pattern_info *pi = find_pattern(pattern);
	if (!pi) {
		const struct preset_info *pr = find_preset(pattern);
		return pr ? preset_scene(pr, kind) : NULL;
	}
	struct text t = {0};
	common_head(&t);
	if (kind == 0) {
		slice_camera(&t, 0, 0, 0, 1);
		put(&t, "plane { z, 0 pigment { ");
		pattern_body(&t, pi, names, values, n, "pigment");
		if (pi->family != BLOCK)
			put(&t, " color_map { [0 rgb 0] [1 rgb 1] }");
		put(&t, " }\n\tfinish { ambient 1 diffuse 0 } }\n");
	} else {
		put(&t, "camera { location <1.25, 1.05, -2.1> look_at <0, -0.08, 0>\n"
			"\tright x * image_width / image_height angle 42 }\n");
		swatch_setting(&t, -0.5);
		put(&t, "box { -0.5, 0.5 hollow pigment { rgbt 1 }\n"
			"\tinterior { media { method 3 intervals 1 samples 8\n"
			"\t\tscattering { 1, rgb 4 } absorption rgb 0.5\n\t\tdensity { ");
		pattern_body(&t, pi, names, values, n, "density");
		if (pi->family != BLOCK)
			put(&t, " color_map { [0 rgb 0] [1 rgb 1] }");
		put(&t, " scale 0.5 } } } }\n");
	}
	return t.failed ? (free(t.s), NULL) : t.s;
}

/* ---- colour maps ---- */

int nb_study_colormap_known(const char *name)
{
	return !strcmp(name, "grey") || !strcmp(name, "gray") || !strcmp(name, "fire") ||
	       !strcmp(name, "heat");
}

void nb_study_colormap(const char *name, double t, unsigned char rgb[3])
{
	t = t < 0 ? 0 : t > 1 ? 1 : t;
	if (!strcmp(name, "heat")) {
		nb_heat_color(t, rgb);
		return;
	}
	if (!strcmp(name, "fire")) {
		/* black, deep red, orange, yellow, white: a flame's colours by temperature */
		static const double stops[5][4] = {{0.0, 0, 0, 0},
						   {0.3, 0.55, 0.04, 0.0},
						   {0.6, 0.98, 0.45, 0.05},
						   {0.85, 1.0, 0.85, 0.3},
						   {1.0, 1.0, 1.0, 0.92}};
		int k = 0;
		while (k < 3 && t > stops[k + 1][0])
			k++;
		double f = (t - stops[k][0]) / (stops[k + 1][0] - stops[k][0]);
		for (int c = 0; c < 3; c++) {
			double v = stops[k][c + 1] + f * (stops[k + 1][c + 1] - stops[k][c + 1]);
			rgb[c] = (unsigned char)(v * 255 + 0.5);
		}
		return;
	}
	/* grey: the value itself as the display value, so equal steps look equal */
	rgb[0] = rgb[1] = rgb[2] = (unsigned char)(t * 255 + 0.5);
}
