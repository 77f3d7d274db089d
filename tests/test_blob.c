/* test_blob.c: blobs (src/scene/blob.c, blob_ray.c, src/sdl/parse_blob.c) against analytic
 * cases: one sphere component's surface at r sqrt(1 - sqrt(T/s)) from any direction, the
 * sum of two components at their midpoint, a cylinder component's field across its axis
 * and along it into its hemispherical ends, negative strengths, the inside test, normals
 * along the gradient, first hits versus every hit (a CSG child), sturm against the closed
 * form, hierarchy on and off, per-component transforms and the texture weights, and a blob
 * parsed from SDL. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene/blob.h"
#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

#include "scene_text.h"

static struct nb_arena arena;
static struct nb_isect_stack st;

static struct nb_blob_component sphere_c(nb_vec3 c, double r, double s)
{
	struct nb_blob_component k;
	memset(&k, 0, sizeof k);
	k.center = c;
	k.radius2 = r * r;
	k.strength = s;
	return k;
}

static struct nb_blob_component cylinder_c(nb_vec3 a, nb_vec3 b, double r, double s)
{
	struct nb_blob_component k = sphere_c(nb_v3(0, 0, 0), r, s);
	nb_blob_component_cylinder(&k, a, b, &arena);
	return k;
}

static struct nb_object blob(double threshold, const struct nb_blob_component *c, int n)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_BLOB;
	o.u.blob.data = nb_blob_new(&arena, threshold, c, n);
	o.u.blob.hierarchy = 1;
	nb_object_update_bbox(&o);
	return o;
}

/* The nearest hit along a unit ray, or -1. */
static double first(const struct nb_object *o, nb_vec3 from, nb_vec3 dir, int flip, int *count)
{
	struct nb_ray r = {from, nb_v3_norm(dir)};
	st.n = 0;
	int n = nb_object_intersect_flip(o, &r, INFINITY, flip, &st);
	double best = -1;
	for (int i = 0; i < n; i++)
		if (best < 0 || st.v[i].t < best)
			best = st.v[i].t;
	if (count)
		*count = n;
	return best;
}

static void test_one_sphere(void)
{
	const double r = 1.5, s = 2.0, T = 0.7;
	const double R = r * sqrt(1.0 - sqrt(T / s)); /* where s (1 - (R/r)^2)^2 = T */
	struct nb_blob_component c = sphere_c(nb_v3(0.3, -0.2, 0.1), r, s);
	struct nb_object o = blob(T, &c, 1);
	const struct nb_blob *b = o.u.blob.data;
	tap_near(nb_blob_field(b, nb_v3(0.3 + R, -0.2, 0.1), 1), T, 1e-12, "field at the surface radius is T");
	tap_near(nb_blob_field(b, nb_v3(0.3, -0.2, 0.1), 1), s, 1e-12, "field at the centre is the strength");
	tap_near(nb_blob_field(b, nb_v3(0.3, -0.2 + r, 0.1), 1), 0, 1e-12, "field at the radius is 0");
	tap_near(nb_blob_field(b, nb_v3(0.3, 2, 0.1), 1), 0, 0, "field outside the radius is 0");
	int worst = 0;
	for (int i = 0; i < 64; i++) {
		double th = 0.37 * i, ph = 0.11 * i - 3.0;
		nb_vec3 d = nb_v3(cos(th) * cos(ph), sin(ph), sin(th) * cos(ph));
		nb_vec3 from = nb_v3_madd(c.center, d, 7.0);
		double t = first(&o, from, nb_v3_neg(d), 0, NULL);
		if (!(fabs(t - (7.0 - R)) < 1e-9))
			worst++;
	}
	tap_ok(worst == 0, "64 rays towards the centre hit at 7 - r sqrt(1 - sqrt(T/s)) (%d off)", worst);
	int n;
	double t = first(&o, nb_v3(0.3, -0.2, -5), nb_v3(0, 0, 1), NB_FLIP_CHILD, &n);
	tap_ok(n == 2, "a CSG child gets both hits (%d)", n);
	tap_near(t, 5.1 - R, 1e-9, "the first of them");
	/* Two far apart: a top-level blob keeps the first stretch's roots only. */
	struct nb_blob_component two[2] = {c, sphere_c(nb_v3(0.3, -0.2, 6), r, s)};
	struct nb_object o2 = blob(T, two, 2);
	first(&o2, nb_v3(0.3, -0.2, -5), nb_v3(0, 0, 1), NB_FLIP_CHILD, &n);
	tap_ok(n == 4, "a CSG child gets all four hits of two separate components (%d)", n);
	t = first(&o2, nb_v3(0.3, -0.2, -5), nb_v3(0, 0, 1), 0, &n);
	tap_ok(n == 2 && fabs(t - (5.1 - R)) < 1e-9, "a top-level blob stops after the first (%d)", n);
	/* From the centre outwards: the exit only. */
	t = first(&o, c.center, nb_v3(1, 0, 0), 0, &n);
	tap_near(t, R, 1e-9, "from the centre the ray leaves at R");
	tap_ok(nb_object_inside(&o, c.center), "the centre is inside");
	tap_ok(!nb_object_inside(&o, nb_v3(0.3 + R + 1e-3, -0.2, 0.1)), "just beyond R is outside");
	struct nb_isect h = {0};
	h.obj = &o;
	h.p = nb_v3(0.3, -0.2 + R, 0.1);
	nb_vec3 nn = nb_object_normal(&h);
	tap_ok(fabs(nn.y - 1) < 1e-12, "the normal points away from the centre");
	o.inverse = 1;
	tap_ok(!nb_object_inside(&o, c.center), "inverse: the centre is outside");
	o.inverse = 0;
	struct nb_bbox bb = o.bbox;
	tap_ok(bb.lo.x <= 0.3 - r && bb.hi.x >= 0.3 + r && bb.hi.x < 0.3 + r + 1e-6,
	       "the bounds are the component's sphere");
}

static void test_two_spheres(void)
{
	const double r = 1.0, s = 1.0, d = 0.6; /* half the distance between the centres */
	struct nb_blob_component c[2] = {sphere_c(nb_v3(-d, 0, 0), r, s), sphere_c(nb_v3(d, 0, 0), r, s)};
	double one = s * pow(1 - d * d / (r * r), 2);
	struct nb_object o = blob(0.5, c, 2);
	tap_near(nb_blob_field(o.u.blob.data, nb_v3(0, 0, 0), 1), 2 * one, 1e-12,
		 "two components sum at their midpoint");
	/* Across the waist, along y: 2 s (1 - (d^2 + y^2)/r^2)^2 = T. */
	double y = sqrt(r * r * (1 - sqrt(0.5 / (2 * s))) - d * d);
	tap_near(first(&o, nb_v3(0, 5, 0), nb_v3(0, -1, 0), 0, NULL), 5 - y, 1e-9,
		 "the waist between them at the analytic height");
	/* A threshold above the midpoint's sum splits them: the ray along y misses. */
	struct nb_object apart = blob(2 * one + 0.01, c, 2);
	tap_ok(first(&apart, nb_v3(0, 5, 0), nb_v3(0, -1, 0), 0, NULL) < 0, "above the sum they part");
	tap_ok(!nb_object_inside(&apart, nb_v3(0, 0, 0)), "and the midpoint is outside");
	/* A negative component at the midpoint takes the waist away. */
	struct nb_blob_component c3[3] = {c[0], c[1], sphere_c(nb_v3(0, 0, 0), 0.5, -2)};
	struct nb_object bitten = blob(0.5, c3, 3);
	tap_near(nb_blob_field(bitten.u.blob.data, nb_v3(0, 0, 0), 1), 2 * one - 2, 1e-12,
		 "a negative strength subtracts");
	tap_ok(first(&bitten, nb_v3(0, 5, 0), nb_v3(0, -1, 0), 0, NULL) < 0, "the bitten waist is gone");
	/* Sturm and the closed form agree, and so do hierarchy on and off. */
	int off = 0;
	struct nb_object q = blob(0.5, c3, 3);
	for (int i = 0; i < 200; i++) {
		nb_vec3 from = nb_v3(-3 + 0.03 * i, 0.4 - 0.004 * i, -4);
		nb_vec3 dir = nb_v3(0.1, 0.01 * (i % 7), 1);
		q.u.blob.sturm = 0;
		q.u.blob.hierarchy = 1;
		double a = first(&q, from, dir, 0, NULL);
		q.u.blob.sturm = 1;
		double b = first(&q, from, dir, 0, NULL);
		q.u.blob.sturm = 0;
		q.u.blob.hierarchy = 0;
		double e = first(&q, from, dir, 0, NULL);
		if ((a < 0) != (b < 0) || fabs(a - b) > 1e-7 || a != e)
			off++;
	}
	tap_ok(off == 0, "sturm and hierarchy off find the same hits (%d of 200 differ)", off);
}

static void test_cylinder(void)
{
	const double r = 0.8, s = 1.5, T = 0.5, len = 3.0;
	const double R = r * sqrt(1 - sqrt(T / s));
	struct nb_blob_component c = cylinder_c(nb_v3(0, 0, 0), nb_v3(len, 0, 0), r, s);
	struct nb_object o = blob(T, &c, 1);
	const struct nb_blob *b = o.u.blob.data;
	tap_ok(b->n == 3, "a cylinder is three elements (%d)", b->n);
	tap_near(nb_blob_field(b, nb_v3(1.0, 0.3, 0.2), 1), s * pow(1 - 0.13 / (r * r), 2), 1e-12,
		 "the field across the axis");
	tap_near(nb_blob_field(b, nb_v3(len + 0.3, 0.2, 0), 1), s * pow(1 - 0.13 / (r * r), 2), 1e-12,
		 "the field in the apex hemisphere");
	tap_near(nb_blob_field(b, nb_v3(-0.2, 0, 0.3), 1), s * pow(1 - 0.13 / (r * r), 2), 1e-12,
		 "the field in the base hemisphere");
	tap_near(first(&o, nb_v3(1.7, 4, 0), nb_v3(0, -1, 0), 0, NULL), 4 - R, 1e-9,
		 "a ray across the axis meets the surface at R");
	tap_near(first(&o, nb_v3(len + 5, 0, 0), nb_v3(-1, 0, 0), 0, NULL), 5 - R, 1e-9,
		 "a ray along the axis meets the rounded end at len + R");
	tap_near(first(&o, nb_v3(-5, 0, 0), nb_v3(1, 0, 0), 0, NULL), 5 - R, 1e-9,
		 "and the other end at -R");
	/* A slanted cylinder: the same distance across its axis. */
	nb_vec3 a = nb_v3(0.2, -0.5, 0.3), e = nb_v3(1.5, 1.0, -0.4), ax = nb_v3_norm(nb_v3_sub(e, a));
	struct nb_blob_component sc = cylinder_c(a, e, r, s);
	struct nb_object so = blob(T, &sc, 1);
	nb_vec3 mid = nb_v3_scale(nb_v3_add(a, e), 0.5);
	nb_vec3 across = nb_v3_norm(nb_v3_cross(ax, nb_v3(0, 0, 1)));
	tap_near(first(&so, nb_v3_madd(mid, across, 4), nb_v3_neg(across), 0, NULL), 4 - R, 1e-9,
		 "a slanted cylinder across its axis");
	struct nb_isect h = {0};
	h.obj = &so;
	h.p = nb_v3_madd(mid, across, R);
	nb_vec3 n = nb_object_normal(&h);
	tap_ok(nb_v3_dot(n, across) > 1 - 1e-12, "its normal points straight out of the axis");
}

static void test_moved_components(void)
{
	/* A sphere scaled by 2 along x is an ellipsoid: the surface at 2 R along x, R along y. */
	const double r = 1.0, s = 1.0, T = 0.25, R = r * sqrt(1 - sqrt(T / s));
	struct nb_blob_component c = sphere_c(nb_v3(0, 0, 0), r, s);
	struct nb_transform t;
	nb_transform_scale(&t, nb_v3(2, 1, 1));
	nb_blob_component_move(&c, "scale", &t, &arena);
	nb_transform_translate(&t, nb_v3(0, 1, 0));
	nb_blob_component_move(&c, "translate", &t, &arena);
	struct nb_object o = blob(T, &c, 1);
	tap_ok(o.u.blob.data->e[0].kind == NB_BLOB_ELLIPSOID, "an uneven scale makes an ellipsoid");
	tap_near(first(&o, nb_v3(5, 1, 0), nb_v3(-1, 0, 0), 0, NULL), 5 - 2 * R, 1e-9, "its long axis");
	tap_near(first(&o, nb_v3(0, 5, 0), nb_v3(0, -1, 0), 0, NULL), 4 - R, 1e-9, "its short axis, moved");
	/* Uniform scale and rotation keep a sphere a sphere. */
	struct nb_blob_component k = sphere_c(nb_v3(1, 0, 0), 0.5, s);
	nb_transform_scale(&t, nb_v3(2, 2, 2));
	nb_blob_component_move(&k, "scale", &t, &arena);
	nb_transform_rotate(&t, nb_v3(0, 0, 90));
	nb_blob_component_move(&k, "rotate", &t, &arena);
	tap_ok(!k.trans && fabs(k.radius2 - 1) < 1e-15 && fabs(k.center.y - 2) < 1e-12 &&
	       fabs(k.center.x) < 1e-12, "uniform scale and rotate move the centre and radius");
}

static void visit(const struct nb_texture *tex, double w, void *user)
{
	double *sum = user;
	sum[tex == (const struct nb_texture *)&sum[4] ? 0 : tex == (const struct nb_texture *)&sum[5] ? 1 : 2] += w;
}

static void test_texture_weights(void)
{
	/* Weights are each component's |field| share; NULL textures fall back. Fake texture
	 * pointers identify the components (only compared, never read). */
	double sum[8] = {0};
	struct nb_texture *tex[3] = {(struct nb_texture *)&sum[4], (struct nb_texture *)&sum[5], NULL};
	struct nb_blob_component c[3] = {sphere_c(nb_v3(-0.5, 0, 0), 1, 1), sphere_c(nb_v3(0.5, 0, 0), 1, 2),
					 sphere_c(nb_v3(0, 0.5, 0), 1, -1)};
	struct nb_object o = blob(0.5, c, 3);
	o.u.blob.textures = tex;
	nb_vec3 p = nb_v3(0.1, 0.2, 0);
	double f0 = pow(1 - 0.36 - 0.04, 2), f1 = 2 * pow(1 - 0.16 - 0.04, 2), f2 = pow(1 - 0.01 - 0.09, 2);
	nb_blob_textures(&o, p, (struct nb_texture *)&sum[6], 1.0 / 255, visit, sum);
	double all = f0 + f1 + f2;
	tap_ok(fabs(sum[0] - f0 / all) < 1e-6 && fabs(sum[1] - f1 / all) < 1e-6 && fabs(sum[2] - f2 / all) < 1e-6,
	       "texture weights are |field| shares (%g %g %g)", sum[0], sum[1], sum[2]);
}

static void test_parse(void)
{
	struct nb_scene *sc = ok_scene(
		"blob { threshold 0.4\n"
		"  sphere { <1, 0, 0>, 1, strength 2 pigment { rgb 1 } }\n"
		"  cylinder { 0, y, 0.5, -1 scale 2 }\n"
		"  component 1, 2, <0, 0, 3>\n"
		"  sturm hierarchy off translate x }\n", "blob");
	if (!sc)
		return;
	const struct nb_object *o = sc->objects[0];
	const struct nb_blob *b = o->u.blob.data;
	tap_ok(o->kind == NB_SHAPE_BLOB && b->n_components == 3 && b->n == 5, "parsed: 3 components, 5 elements");
	tap_ok(o->u.blob.sturm && !o->u.blob.hierarchy, "sturm, hierarchy off");
	tap_ok(b->threshold == 0.4 && b->e[0].kind == NB_BLOB_SPHERE && b->e[0].c2 == 1 &&
	       b->e[0].rad2 == 4 && b->e[4].c2 == 2, "POV-Ray's order: last written first");
	tap_ok(b->e[1].kind == NB_BLOB_CYLINDER && b->e[2].kind == NB_BLOB_BASE &&
	       b->e[3].kind == NB_BLOB_APEX && b->e[1].c2 == -1, "a cylinder, then its base and apex");
	tap_ok(o->u.blob.textures && o->u.blob.textures[0] && !o->u.blob.textures[1] &&
	       !o->u.blob.textures[2], "the first component's own texture");
	/* The sphere at d^2 = 0.5 and the cylinder, scaled by 2, at radius^2 0.0625 of 0.25. */
	tap_near(nb_blob_field(b, nb_v3(0.5, 0.5, 0), 0), 2 * pow(1 - 0.5, 2) - pow(1 - 0.25, 2), 1e-12,
		 "the field of a sphere and a scaled negative cylinder, blob space");
	nb_scene_free(sc);
}

int main(void)
{
	nb_arena_init(&arena);
	nb_isect_stack_init(&st);
	test_one_sphere();
	test_two_spheres();
	test_cylinder();
	test_moved_components();
	test_texture_weights();
	test_parse();
	nb_isect_stack_release(&st);
	nb_arena_release(&arena);
	return tap_done();
}
