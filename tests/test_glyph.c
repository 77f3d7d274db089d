/* test_glyph.c: glyph.c (one character of `text`) against analytic cases: the even-odd
 * inside test of a square with a square hole and of a contour with a quadratic curve,
 * hits on the front face (z = 0), the back face (z = depth) and the walls with their
 * normals, rays along z through a hole, and the bounds; then a real glyph, cyrvetic.ttf's
 * 'I' (the rectangle x 79..178, y 0..728 of a 1000-unit em), read through `text`, and
 * the error for a missing font. */
#include <math.h>
#include <string.h>

#include "nimbus/scene.h"
#include "scene/glyph.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_glyph_segment segs[64];

/* A 1x1 square at the origin with a 0.5 square hole in its middle (TrueType order:
 * outer contour clockwise, inner anticlockwise). */
static void square_glyph(struct nb_glyph *g)
{
	static const double ox[] = {0, 0, 1, 1}, oy[] = {0, 1, 1, 0};
	static const double ix[] = {0.25, 0.75, 0.75, 0.25}, iy[] = {0.25, 0.25, 0.75, 0.75};
	static const unsigned char on[] = {1, 1, 1, 1};
	memset(g, 0, sizeof *g);
	g->seg = segs;
	g->units_per_em = 1000;
	g->xmin = 0;
	g->ymin = 0;
	g->xmax = 1000;
	g->ymax = 1000;
	nb_glyph_add_contour(g, ox, oy, on, 4);
	nb_glyph_add_contour(g, ix, iy, on, 4);
}

static struct nb_object glyph_object(const struct nb_glyph *g, double depth)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_GLYPH;
	o.u.glyph.g = g;
	o.u.glyph.depth = depth;
	return o;
}

/* The hits' depths along (p, d), sorted, up to 8. */
static int hits(const struct nb_object *o, nb_vec3 p, nb_vec3 d, double *t, struct nb_isect *h)
{
	struct nb_isect_stack st;
	nb_isect_stack_init(&st);
	struct nb_ray r = {p, d};
	nb_object_intersect(o, &r, INFINITY, &st);
	int n = st.n < 8 ? st.n : 8;
	for (int i = 0; i < n; i++) {
		h[i] = st.v[i];
		t[i] = st.v[i].t;
	}
	for (int i = 1; i < n; i++)
		for (int j = i; j > 0 && t[j] < t[j - 1]; j--) {
			double s = t[j];
			t[j] = t[j - 1];
			t[j - 1] = s;
			struct nb_isect x = h[j];
			h[j] = h[j - 1];
			h[j - 1] = x;
		}
	nb_isect_stack_release(&st);
	return n;
}

static void test_square(void)
{
	struct nb_glyph g;
	square_glyph(&g);
	tap_ok(g.n_seg == 8, "two square contours give 8 line segments");
	tap_ok(nb_glyph_contains(&g, 0.1, 0.5), "inside the outer square, outside the hole");
	tap_ok(!nb_glyph_contains(&g, 0.5, 0.5), "in the hole: outside");
	tap_ok(!nb_glyph_contains(&g, 1.2, 0.5), "right of the square: outside");
	tap_ok(!nb_glyph_contains(&g, 0.5, -0.1), "below the square: outside");
	struct nb_object o = glyph_object(&g, 0.5);
	tap_ok(nb_object_inside(&o, nb_v3(0.1, 0.1, 0.25)), "a point of the solid is inside");
	tap_ok(!nb_object_inside(&o, nb_v3(0.1, 0.1, 0.6)), "beyond z = depth: outside");
	tap_ok(!nb_object_inside(&o, nb_v3(0.1, 0.1, -0.1)), "before z = 0: outside");
	o.inverse = 1;
	tap_ok(!nb_object_inside(&o, nb_v3(0.1, 0.1, 0.25)), "inverse: the solid is outside");
	o.inverse = 0;

	double t[8];
	struct nb_isect h[8];
	int n = hits(&o, nb_v3(0.1, 0.1, -2), nb_v3(0, 0, 1), t, h);
	tap_ok(n == 2, "a ray along +z through the solid hits twice (%d)", n);
	tap_near(t[0], 2.0, 1e-12, "front face at z = 0");
	tap_near(t[1], 2.5, 1e-12, "back face at z = depth");
	nb_vec3 n0 = nb_object_normal(&h[0]), n1 = nb_object_normal(&h[1]);
	tap_near(n0.z, -1.0, 1e-12, "front face normal -z");
	tap_near(n1.z, 1.0, 1e-12, "back face normal +z");
	tap_ok(hits(&o, nb_v3(0.5, 0.5, -2), nb_v3(0, 0, 1), t, h) == 0, "through the hole: miss");

	n = hits(&o, nb_v3(-1, 0.5, 0.25), nb_v3(1, 0, 0), t, h);
	tap_ok(n == 4, "a ray along +x at y 0.5 crosses four walls (%d)", n);
	tap_near(t[0], 1.0, 1e-12, "outer wall at x = 0");
	tap_near(t[1], 1.25, 1e-12, "hole wall at x = 0.25");
	tap_near(t[2], 1.75, 1e-12, "hole wall at x = 0.75");
	tap_near(t[3], 2.0, 1e-12, "outer wall at x = 1");
	nb_vec3 w = nb_object_normal(&h[0]);
	tap_near(fabs(w.x), 1.0, 1e-12, "the wall at x = 0 has an x normal");
	tap_ok(hits(&o, nb_v3(-1, 0.5, 0.75), nb_v3(1, 0, 0), t, h) == 0,
	       "a ray along +x beyond the depth misses");

	struct nb_bbox b = nb_glyph_bbox(&o);
	tap_near(b.lo.z, -1e-6, 1e-15, "bounds start 1e-6 before z = 0");
	tap_near(b.hi.x, 1.0, 1e-15, "bounds from the font-unit box over units per em");
}

/* A D shape: a straight side from (0,0) to (0,1), then a quadratic Bezier through the
 * control point (1,0.5)... written as on (0,0), on (0,1), off (1,1), off (1,0): the
 * implied on-curve midpoint (1,0.5) splits it into two quadratics. */
static void test_curve(void)
{
	static const double x[] = {0, 0, 1, 1}, y[] = {0, 1, 1, 0};
	static const unsigned char on[] = {1, 1, 0, 0};
	struct nb_glyph g;
	memset(&g, 0, sizeof g);
	g.seg = segs;
	g.units_per_em = 1;
	g.xmax = g.ymax = 1;
	nb_glyph_add_contour(&g, x, y, on, 4);
	tap_ok(g.n_seg == 3, "one line and two curves (%d)", g.n_seg);
	/* Upper curve: (0,1) -> control (1,1) -> (1,0.5): x(s) = 2s - s^2, y(s) = 1 - s^2/2. */
	tap_ok(nb_glyph_contains(&g, 0.5, 0.5), "the middle is inside");
	tap_ok(nb_glyph_contains(&g, 0.9, 0.5), "near the bulge's tip: inside");
	tap_ok(!nb_glyph_contains(&g, 0.9, 0.95), "beyond the curve near a corner: outside");
	struct nb_object o = glyph_object(&g, 1.0);
	double t[8];
	struct nb_isect h[8];
	/* At y = 0.875: s = 0.5, x = 0.75, tangent (1, -0.5), normal (-0.5, -1) as POV-Ray
	 * orients it (dy/ds, -dx/ds). */
	int n = hits(&o, nb_v3(-1, 0.875, 0.5), nb_v3(1, 0, 0), t, h);
	tap_ok(n == 2, "a ray along +x hits the line and the curve (%d)", n);
	tap_near(t[1], 1.75, 1e-12, "curve hit at x = 0.75");
	nb_vec3 nn = nb_object_normal(&h[1]);
	tap_near(nn.x, -0.5 / sqrt(1.25), 1e-9, "curve normal x");
	tap_near(nn.y, -1.0 / sqrt(1.25), 1e-9, "curve normal y");
}

/* cyrvetic.ttf's 'I' through the grammar: the first glyph starts at x = 0. */
static void test_font(void)
{
	struct nb_scene *s = NULL;
	struct nb_error err;
	memset(&err, 0, sizeof err);
	int rc = nb_scene_load_string("#version 3.7;\n"
				      "text { ttf \"cyrvetic.ttf\" \"I\" 0.5, 0 }\n",
				      "glyph.pov", NULL, &s, &err);
	if (!tap_ok(rc == 0 && s && s->n_objects == 1, "text in cyrvetic.ttf parses (%s)", err.message))
		return;
	const struct nb_object *u = s->objects[0];
	/* The scene splits a top-level union into its children, as POV-Ray does. */
	if (u->kind == NB_SHAPE_UNION && u->u.csg.n == 1)
		u = u->u.csg.children[0];
	if (!tap_ok(u->kind == NB_SHAPE_GLYPH, "one glyph (kind %d)", (int)u->kind))
		return;
	tap_ok(nb_object_inside(u, nb_v3(0.05, 0.4, 0.25)), "inside the I's stem");
	tap_ok(nb_object_inside(u, nb_v3(0.005, 0.01, 0.25)), "near the I's lower left corner");
	tap_ok(!nb_object_inside(u, nb_v3(0.11, 0.4, 0.25)), "right of the stem (0.099 wide)");
	tap_ok(!nb_object_inside(u, nb_v3(0.05, 0.74, 0.25)), "above the stem (0.728 high)");
	tap_ok(!nb_object_inside(u, nb_v3(0.05, 0.4, 0.55)), "beyond the thickness");
	double t[8];
	struct nb_isect h[8];
	int n = hits(u, nb_v3(0.05, 0.4, -1), nb_v3(0, 0, 1), t, h);
	tap_ok(n == 2, "a ray along +z hits the front and back faces (%d)", n);
	/* The text is turned by 0.001 degrees about each axis, so depths move by ~1e-5. */
	tap_near(t[0], 1.0, 1e-4, "front face at z = 0");
	tap_near(t[1], 1.5, 1e-4, "back face at z = 0.5");
	nb_scene_free(s);

	rc = nb_scene_load_string("text { ttf \"nosuch\" \"I\" 1, 0 }\n", "glyph.pov", NULL, &s, &err);
	tap_ok(rc != 0 && strstr(err.message, "Cannot open font file."),
	       "a missing font is POV-Ray's error (%s)", err.message);
}

int main(void)
{
	test_square();
	test_curve();
	test_font();
	return tap_done();
}
