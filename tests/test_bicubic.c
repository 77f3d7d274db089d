/* test_bicubic.c: bicubic.c against cases known without it. A patch whose control points
 * are a regular grid on a plane is that plane over the square: rays hit it exactly where
 * the plane is, inside the square only, with the plane's normal and (u, v) the grid
 * position; the surface passes through its four corner points; a curved patch subdivided
 * finely agrees with a dense tessellation of the exact surface; on-the-fly subdivision
 * (POV-Ray's type 0) gives the very hits of the tree; moving a patch moves its hits; and
 * the grammar reads the keywords, the old positional form and its errors. */
#include <math.h>
#include <string.h>

#include "core/arena.h"
#include "scene/bicubic.h"
#include "scene/scene.h"
#include "scene/shape.h"
#include "tap.h"

#include "scene_text.h"

static struct nb_arena arena;

/* The plane z = A x + B y + C over [0, 3] x [0, 3], cp[i][j] at x = i, y = j. */
#define A 0.5
#define B (-0.25)
#define C 1.0

static double plane_z(double x, double y) { return A * x + B * y + C; }

static struct nb_bicubic *flat_patch(int steps, double flatness)
{
	struct nb_bicubic *b = nb_arena_alloc(&arena, sizeof *b);
	nb_bicubic_init(b);
	b->type = 1;
	b->u_steps = b->v_steps = steps;
	b->flatness = flatness;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			b->cp[i][j] = nb_v3(i, j, plane_z(i, j));
	nb_bicubic_setup(b, &arena);
	return b;
}

/* A curved patch: a saddle with raised corners. */
static struct nb_bicubic *curved_patch(int steps, double flatness)
{
	struct nb_bicubic *b = nb_arena_alloc(&arena, sizeof *b);
	nb_bicubic_init(b);
	b->type = 1;
	b->u_steps = b->v_steps = steps;
	b->flatness = flatness;
	static const double z[4][4] = {{2, 0, 0, -2}, {0, 3, 0, 0}, {0, 0, -3, 0}, {2, 0, 0, -2}};
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			b->cp[i][j] = nb_v3(i, j, z[i][j]);
	nb_bicubic_setup(b, &arena);
	return b;
}

/* The nearest hit of a ray, or t = -1. */
struct nearest {
	struct nb_bicubic_hit h;
	int n;
};

static int keep_nearest(void *user, const struct nb_bicubic_hit *h)
{
	struct nearest *s = user;
	if (s->n++ == 0 || h->t < s->h.t)
		s->h = *h;
	return 0;
}

static struct nearest trace(const struct nb_bicubic *b, nb_vec3 o, nb_vec3 d)
{
	struct nearest s = {{-1, {0, 0, 0}, {0, 0}}, 0};
	nb_bicubic_trace(b, o, nb_v3_norm(d), keep_nearest, &s);
	return s;
}

/* Deterministic points in [0, 1). */
static double halton(int i, int base)
{
	double f = 1, r = 0;
	for (; i > 0; i /= base) {
		f /= base;
		r += f * (i % base);
	}
	return r;
}

static void test_flat(int steps, double flatness)
{
	struct nb_bicubic *b = flat_patch(steps, flatness);
	/* The plane's unit normal, up to sign. */
	nb_vec3 pn = nb_v3_norm(nb_v3(-A, -B, 1));
	int bad_t = 0, bad_n = 0, bad_uv = 0, misses = 0, outside_hits = 0;
	double worst = 0;
	for (int k = 1; k <= 400; k++) {
		double x = 0.01 + 2.98 * halton(k, 2), y = 0.01 + 2.98 * halton(k, 3);
		nb_vec3 target = nb_v3(x, y, plane_z(x, y));
		nb_vec3 o = nb_v3(x - 2 + 4 * halton(k, 5), y - 1, -10);
		nb_vec3 d = nb_v3_sub(target, o);
		struct nearest s = trace(b, o, d);
		if (s.n == 0) {
			misses++;
			continue;
		}
		double err = fabs(s.h.t - nb_v3_len(d));
		worst = fmax(worst, err);
		bad_t += err > 1e-9;
		bad_n += fabs(fabs(nb_v3_dot(s.h.n, pn)) - 1) > 1e-12;
		/* Texture u follows the patch's v (y / 3), texture v its u (x / 3). */
		bad_uv += fabs(s.h.uv[0] - y / 3) > 1e-9 || fabs(s.h.uv[1] - x / 3) > 1e-9;
		/* The same ray direction beside the square misses. */
		nb_vec3 off = nb_v3(x < 1.5 ? -3.2 : 3.2, 0, 0);
		outside_hits += trace(b, nb_v3_add(o, off), d).n != 0;
	}
	tap_ok(misses == 0, "flat, steps %d, flatness %g: 400 rays into the square hit (%d missed)",
	       steps, flatness, misses);
	tap_ok(bad_t == 0, "... each at the plane's depth (%d off; worst %.3g)", bad_t, worst);
	tap_ok(bad_n == 0, "... with the plane's normal (%d off)", bad_n);
	tap_ok(bad_uv == 0, "... and (u, v) = (y / 3, x / 3) (%d off)", bad_uv);
	tap_ok(outside_hits == 0, "... and rays beside the square miss (%d hit)", outside_hits);
	/* A flat patch with a flatness is one piece whatever the steps. */
	if (flatness > 0)
		tap_ok(b->n_nodes == 1 && b->n_tris == 2, "a flat patch is not split (%d nodes)",
		       b->n_nodes);
}

static void test_corners(void)
{
	struct nb_bicubic *b = curved_patch(4, 0);
	const double uv[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
	for (int k = 0; k < 4; k++) {
		nb_vec3 p, n;
		nb_bicubic_eval(b->cp, uv[k][0], uv[k][1], &p, &n);
		int i = uv[k][0] ? 3 : 0, j = uv[k][1] ? 3 : 0;
		tap_ok(nb_v3_len(nb_v3_sub(p, b->cp[i][j])) < 1e-15,
		       "the surface at (%g, %g) is control point [%d][%d]", uv[k][0], uv[k][1], i, j);
		/* The corner's normal is the cross product of the two edge tangents there. */
		nb_vec3 tu = nb_v3_sub(b->cp[i ? 2 : 1][j], b->cp[i][j]);
		nb_vec3 tv = nb_v3_sub(b->cp[i][j ? 2 : 1], b->cp[i][j]);
		nb_vec3 want = nb_v3_norm(nb_v3_cross(tu, tv));
		tap_ok(fabs(fabs(nb_v3_dot(n, want)) - 1) < 1e-12, "... with its tangents' normal");
		/* A ray aimed at the corner point, from straight above it, hits it. */
		nb_vec3 o = nb_v3_add(b->cp[i][j], nb_v3(i ? -1e-9 : 1e-9, j ? -1e-9 : 1e-9, -20));
		struct nearest s = trace(b, o, nb_v3(0, 0, 1));
		tap_ok(s.n > 0 && fabs(s.h.t - 20) < 1e-6, "a ray at corner [%d][%d] hits it", i, j);
	}
}

/* The exact surface's first hit along a ray, from a tessellation at (n+1)^2 points. */
static double reference_hit(const struct nb_bicubic *b, nb_vec3 o, nb_vec3 d, int n)
{
	static nb_vec3 grid[257][257];
	static const struct nb_bicubic *cached;
	if (cached != b) {
		for (int i = 0; i <= n; i++)
			for (int j = 0; j <= n; j++) {
				nb_vec3 nn;
				nb_bicubic_eval(b->cp, (double)i / n, (double)j / n, &grid[i][j], &nn);
			}
		cached = b;
	}
	double best = -1;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			const nb_vec3 *t[2][3] = {{&grid[i][j], &grid[i][j + 1], &grid[i + 1][j + 1]},
						  {&grid[i][j], &grid[i + 1][j + 1], &grid[i + 1][j]}};
			for (int k = 0; k < 2; k++) {
				/* Moller-Trumbore. */
				nb_vec3 e1 = nb_v3_sub(*t[k][1], *t[k][0]), e2 = nb_v3_sub(*t[k][2], *t[k][0]);
				nb_vec3 pv = nb_v3_cross(d, e2);
				double det = nb_v3_dot(e1, pv);
				if (fabs(det) < 1e-14)
					continue;
				nb_vec3 tv = nb_v3_sub(o, *t[k][0]);
				double u = nb_v3_dot(tv, pv) / det;
				nb_vec3 qv = nb_v3_cross(tv, e1);
				double v = nb_v3_dot(d, qv) / det;
				double tt = nb_v3_dot(e2, qv) / det;
				if (u < 0 || v < 0 || u + v > 1 || tt <= 0)
					continue;
				if (best < 0 || tt < best)
					best = tt;
			}
		}
	return best;
}

static void test_curved(void)
{
	struct nb_bicubic *b = curved_patch(6, 0);
	int bad = 0, miss = 0, checked = 0;
	double worst = 0;
	for (int k = 1; k <= 120; k++) {
		nb_vec3 o = nb_v3(-2 + 7 * halton(k, 2), -2 + 7 * halton(k, 3), -12);
		nb_vec3 at = nb_v3(0.2 + 2.6 * halton(k, 5), 0.2 + 2.6 * halton(k, 7), 0);
		nb_vec3 d = nb_v3_norm(nb_v3_sub(at, o));
		double want = reference_hit(b, o, d, 256);
		struct nearest s = trace(b, o, d);
		if (want < 0 || s.n == 0) {
			miss += (want < 0) != (s.n == 0);
			continue;
		}
		checked++;
		double err = fabs(s.h.t - want);
		worst = fmax(worst, err);
		bad += err > 5e-3;
	}
	tap_ok(miss == 0 && checked > 100, "curved, steps 6: hits and misses agree with a dense "
	       "tessellation (%d differ, %d compared)", miss, checked);
	tap_ok(bad == 0, "... and depths within 5e-3 (worst %.3g)", worst);
}

/* The hits of both traversals, in order. */
struct all_hits {
	struct nb_bicubic_hit h[16];
	int n;
};

static int keep_all(void *user, const struct nb_bicubic_hit *h)
{
	struct all_hits *a = user;
	if (a->n < 16)
		a->h[a->n++] = *h;
	return 0;
}

static void test_type0(void)
{
	struct nb_bicubic *b = curved_patch(5, 0.05);
	struct nb_bicubic flyby = *b;
	flyby.nodes = NULL; /* subdivide per ray */
	int differ = 0, hits = 0;
	for (int k = 1; k <= 200; k++) {
		nb_vec3 o = nb_v3(-2 + 7 * halton(k, 2), -2 + 7 * halton(k, 3), -12);
		nb_vec3 d = nb_v3_norm(nb_v3_sub(nb_v3(3 * halton(k, 5), 3 * halton(k, 7), 0), o));
		struct all_hits x = {0}, y = {0};
		nb_bicubic_trace(b, o, d, keep_all, &x);
		nb_bicubic_trace(&flyby, o, d, keep_all, &y);
		hits += x.n;
		differ += x.n != y.n || memcmp(x.h, y.h, sizeof x.h[0] * x.n) != 0;
	}
	tap_ok(differ == 0 && hits > 100, "subdividing per ray gives the tree's hits bit for bit "
	       "(%d rays differ, %d hits)", differ, hits);
}

static void test_object(void)
{
	struct nb_scene *s = ok_scene(
		"bicubic_patch { type 1 flatness 0 u_steps 2 v_steps 3 accuracy 0.5\n"
		"  uv_vectors <0,0>, <2,0>, <2,2>, <0,2>\n"
		"  <0,0,0>, <1,0,0>, <2,0,0>, <3,0,0>, <0,1,0>, <1,1,0>, <2,1,0>, <3,1,0>\n"
		"  <0,2,0>, <1,2,0>, <2,2,0>, <3,2,0>, <0,3,0>, <1,3,0>, <2,3,0>, <3,3,0>\n"
		"  translate <0, 0, 5> scale 2 inverse }\n",
		"a bicubic_patch with every keyword");
	if (!s)
		return;
	const struct nb_object *o = s->objects[0];
	const struct nb_bicubic *b = o->u.bicubic.data;
	tap_ok(o->kind == NB_SHAPE_BICUBIC && b->type == 1 && b->u_steps == 2 && b->v_steps == 3 &&
	       b->accuracy == 0.5 && b->st[2][0] == 2, "... read as written");
	tap_ok(b->cp[3][3].x == 6 && b->cp[3][3].y == 6 && b->cp[3][3].z == 10 && !o->trans,
	       "... its control points moved, no transform kept");
	tap_ok(b->n_nodes == 1 + 4 + 16 + 32 && b->n_tris == 64,
	       "... split twice both ways then once along v (%d nodes)", b->n_nodes);
	struct nb_isect_stack st;
	nb_isect_stack_init(&st);
	struct nb_ray r = {nb_v3(3.3, 1.8, 0), nb_v3(0, 0, 1)};
	int n = nb_object_intersect(o, &r, INFINITY, &st);
	tap_ok(n == 1 && fabs(st.v[0].t - 10) < 1e-12, "an inverted patch is hit as it is");
	if (n == 1) {
		/* Rows run along y here, so patch u = y / 6 = 0.3 and v = x / 6 = 0.55. */
		double uv[2];
		nb_object_hit_uv(&st.v[0], uv);
		tap_ok(fabs(uv[0] - 0.55 * 2) < 1e-12 && fabs(uv[1] - 0.3 * 2) < 1e-12,
		       "... with uv_vectors' (u, v) (%g, %g)", uv[0], uv[1]);
		nb_vec3 nn = nb_object_normal(&st.v[0]);
		tap_ok(fabs(fabs(nn.z) - 1) < 1e-12, "... and the plane's normal");
	}
	tap_ok(!nb_object_inside(o, nb_v3(3, 3, 9)) && !nb_object_inside(o, nb_v3(3, 3, 11)),
	       "a patch has no inside, inverted or not");
	nb_isect_stack_release(&st);
	nb_scene_free(s);

	s = ok_scene("bicubic_patch { 2 0.1 3 4, <0,0,0>, <1,0,0>, <2,0,0>, <3,0,0>,\n"
		     "<0,1,0>, <1,1,0>, <2,1,0>, <3,1,0>, <0,2,0>, <1,2,0>, <2,2,0>, <3,2,0>,\n"
		     "<0,3,0>, <1,3,0>, <2,3,0>, <3,3,1> }\n", "the positional form");
	if (s) {
		b = s->objects[0]->u.bicubic.data;
		tap_ok(b->type == 1 && b->flatness == 0.1 && b->u_steps == 3 && b->v_steps == 4,
		       "... type 2 becomes 1, with flatness and steps");
		tap_ok(strstr(messages, "Should use keywords for bicubic parameters.") &&
		       strstr(messages, "Patch type no longer supported. Using type 1."),
		       "... with POV-Ray's two warnings");
		nb_scene_free(s);
	}
	fails("bicubic_patch { flatness 0.1 <0,0,0> }", NB_ERR_PARSE, 1, 0,
	      "Undefined bicubic patch type.");
}

int main(void)
{
	nb_arena_init(&arena);
	test_flat(0, 0);
	test_flat(3, 0);
	test_flat(6, 0.01);
	test_corners();
	test_curved();
	test_type0();
	test_object();
	nb_arena_release(&arena);
	return tap_done();
}
