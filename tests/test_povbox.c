/* test_povbox.c: POV-Ray's single-precision object box (scene/povbox.c) and what it decides
 * for prisms: the rays of interior/atten2.pov's orthographic camera that lie in a prism's
 * face plane (pixel columns 39 and 75 there). What POV-Ray keeps was measured with povray
 * 3.7 on tests/pov/prism_face_rays.pov (see docs/povray-behaviour.md, "The object box test
 * and ties"): as a top-level object the prism is not hit at all on those columns; as a
 * member of a union kept whole it is hit at the two back corners (roots w = 0 and w = 1),
 * and on the apex edge of the two hits at the same depth the back segment's (pushed last)
 * is the one seen.
 */
#include <math.h>
#include <string.h>

#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_isect_stack st;
static struct nb_arena arena;

static struct nb_ray ray(double ox, double oy, double oz, double dx, double dy, double dz)
{
	struct nb_ray r = {nb_v3(ox, oy, oz), nb_v3(dx, dy, dz)};
	return r;
}

/* The camera's ray through the centre of pixel column c at world height y, computed as
 * POV-Ray's orthographic camera does (u = (c + 0.5) / 160 - 0.5 times right 80 * 4/3). */
static struct nb_ray column_ray(int c, double y)
{
	double right = 80.0 * 4.0 / 3.0;
	double u = (c + 0.5) / 160.0 - 0.5;
	return ray(0.0 + u * right, y, -100, 0, 0, 1);
}

static void test_box_test(void)
{
	float lo[3] = {-27, 24, -3.6f}, len[3] = {24, 12, 7.2f};
	struct nb_ray r = ray(-27, 30, -100, 0, 0, 1);
	tap_ok(!nb_pov_box_hit(lo, len, &r), "origin on the low x face, direction x = 0: NaN, no test");
	r.d.x = -0.0;
	tap_ok(!nb_pov_box_hit(lo, len, &r), "the same with direction x = -0");
	r = ray(-3.0000000000000013, 30, -100, 0, 0, 1);
	tap_ok(!nb_pov_box_hit(lo, len, &r), "origin rounding to the high x face in floats: no test");
	r = ray(-26.99, 30, -100, 0, 0, 1);
	tap_ok(nb_pov_box_hit(lo, len, &r), "origin just inside the face: tested");
	r = ray(-27.01, 30, -100, 0, 0, 1);
	tap_ok(!nb_pov_box_hit(lo, len, &r), "origin just outside: missed");
	r = ray(-27, 30, -100, 1e-3, 0, sqrt(1 - 1e-6));
	tap_ok(nb_pov_box_hit(lo, len, &r), "on the face plane but not parallel to it: tested");
	r = ray(-15, 30, 10, 0, 0, 1);
	tap_ok(!nb_pov_box_hit(lo, len, &r), "box behind the origin: missed");
	r = ray(-15, 30, 3.59995, 0, 0, 1);
	tap_ok(!nb_pov_box_hit(lo, len, &r), "exit nearer than MIN_ISECT_DEPTH: missed");
}

/* atten2's prism: <-1, -0.3>, <1, 0>, <-1, 0.3> closed, heights -0.5 and 0.5, scale 12,
 * translate <-15, 30, 0>. */
static double tri[4][2] = {{-1, -0.3}, {1, 0}, {-1, 0.3}, {-1, -0.3}};
static struct nb_transform place;

static struct nb_object atten_prism(void)
{
	struct nb_object o;
	const char *msg;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_PRISM;
	o.u.prism.height1 = -0.5;
	o.u.prism.height2 = 0.5;
	o.u.prism.pts = tri;
	o.u.prism.n = 4;
	if (nb_prism_setup(&o, &arena, 0, &msg) != 0)
		tap_ok(0, "prism setup: %s", msg);
	struct nb_transform s, t;
	nb_transform_scale(&s, nb_v3(12, 12, 12));
	nb_transform_translate(&t, nb_v3(-15, 30, 0));
	nb_transform_compose(&place, &s, &t);
	o.trans = &place;
	nb_object_update_bbox(&o);
	return o;
}

static void test_prism_box(const struct nb_object *o)
{
	const float *lo = o->u.prism.pov_lo, *len = o->u.prism.pov_len;
	/* z: the float -0.3 and 0.6 taken through the scale, rounded again */
	tap_ok(lo[0] == -27.0f && lo[1] == 24.0f && lo[2] == -3.60000014f && len[0] == 24.0f &&
	       len[1] == 12.0f && len[2] == 7.20000029f,
	       "prism float box: corners through the transform, rounded to floats");
}

static int hits_of(const struct nb_object *o, struct nb_ray r, int flip)
{
	st.n = 0;
	return nb_object_intersect_flip(o, &r, INFINITY, flip, &st);
}

static void test_face_rays(const struct nb_object *o)
{
	struct nb_ray back = column_ray(39, 30), apex = column_ray(75, 30);
	tap_ok(back.o.x == -27.0 && apex.o.x == -3.0000000000000013,
	       "columns 39 and 75: x = -27 exactly, and 1.3e-15 beyond the apex at -3");
	tap_ok(hits_of(o, back, 0) == 0, "top level, column 39: no hits (the box test fails)");
	tap_ok(hits_of(o, apex, 0) == 0, "top level, column 75: no hits");
	int n = hits_of(o, back, NB_FLIP_CHILD);
	if (tap_ok(n == 2, "CSG member, column 39: the two back corners (%d hits)", n)) {
		double t0 = fmin(st.v[0].t, st.v[1].t), t1 = fmax(st.v[0].t, st.v[1].t);
		tap_near(t0, 100 - 3.6, 1e-12, "corner <-1, -0.3> (segment 0 at w = 0)");
		tap_near(t1, 100 + 3.6, 1e-12, "corner <-1, 0.3> (segment 1 at w = 1)");
	}
	n = hits_of(o, apex, NB_FLIP_CHILD);
	if (tap_ok(n == 2, "CSG member, column 75: both segments at the apex (%d hits)", n))
		tap_ok(st.v[0].t == st.v[1].t && fabs(st.v[0].t - 100) < 1e-13,
		       "the two apex hits are at exactly the same depth");
	struct nb_ray off = column_ray(40, 30);
	tap_ok(hits_of(o, off, 0) == 2, "top level, column 40 (inside): both sides hit");
}

/* A union (flattened by the BVH, its members asked as CSG children) holding the prism and
 * a sphere far to the left, so its box is not on the ray. */
static void test_tie(struct nb_object *o)
{
	struct nb_object ball, u;
	memset(&ball, 0, sizeof ball);
	ball.kind = NB_SHAPE_SPHERE;
	ball.u.sphere.center = nb_v3(-70, -35, 0);
	ball.u.sphere.radius = 1;
	nb_object_update_bbox(&ball);
	struct nb_object *kids[2] = {o, &ball};
	memset(&u, 0, sizeof u);
	u.kind = NB_SHAPE_UNION;
	u.u.csg.children = kids;
	u.u.csg.n = 2;
	nb_object_update_bbox(&u);
	struct nb_object *top[1] = {&u};
	struct nb_bvh *bvh = nb_bvh_build(top, 1);
	struct nb_isect h;
	struct nb_ray apex = column_ray(75, 30), back = column_ray(39, 30);
	if (tap_ok(bvh && nb_bvh_first_hit(bvh, &apex, INFINITY, 0, &h, &st) == 1,
		   "union member, column 75: hit")) {
		nb_vec3 n = nb_object_normal(&h);
		if (!tap_ok(fabs(h.t - 100) < 1e-13 && n.z > 0.9,
			    "of the two hits at the same depth the last pushed (segment 1, normal +z) wins"))
			printf("# t %.17g part %d normal %g %g %g\n", h.t, h.part, n.x, n.y, n.z);
	}
	if (tap_ok(bvh && nb_bvh_first_hit(bvh, &back, INFINITY, 0, &h, &st) == 1,
		   "union member, column 39: hit"))
		tap_near(h.t, 96.4, 1e-12, "the nearer back corner");
	nb_bvh_free(bvh);
	struct nb_object *alone[1] = {o};
	bvh = nb_bvh_build(alone, 1);
	tap_ok(bvh && nb_bvh_first_hit(bvh, &apex, INFINITY, 0, &h, &st) == 0 &&
		       nb_bvh_first_hit(bvh, &back, INFINITY, 0, &h, &st) == 0,
	       "the prism alone in the scene: columns 39 and 75 see through it");
	nb_bvh_free(bvh);
}

int main(void)
{
	nb_arena_init(&arena);
	test_box_test();
	struct nb_object o = atten_prism();
	test_prism_box(&o);
	test_face_rays(&o);
	test_tie(&o);
	nb_isect_stack_release(&st);
	nb_arena_release(&arena);
	return tap_done();
}
