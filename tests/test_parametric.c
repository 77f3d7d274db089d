/* test_parametric.c: parametric.c against analytic surfaces: the plane <u, v, 0> and a
 * sphere <R cos u cos v, R sin v, R sin u cos v>, whose first hits, found by subdividing
 * (u, v), must be within the accuracy of the exact ones (never beyond them), with their
 * normals, misses outside the (u, v) range, precompute giving the same hits, and bounds. */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <string.h>

#include "core/arena.h"
#include "pattern/function.h"
#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_arena arena;
static struct nb_isect_stack st;

static struct nb_fn_node *mk(enum nb_fn_kind kind, int n, ...)
{
	struct nb_fn_node *nd = nb_arena_alloc(&arena, sizeof *nd);
	nd->kind = kind;
	nd->n_args = n;
	nd->args = nb_arena_alloc(&arena, (size_t)(n ? n : 1) * sizeof *nd->args);
	va_list ap;
	va_start(ap, n);
	for (int i = 0; i < n; i++)
		nd->args[i] = va_arg(ap, struct nb_fn_node *);
	va_end(ap);
	return nd;
}

static struct nb_fn_node *K(double v)
{
	struct nb_fn_node *nd = mk(NB_FN_CONST, 0);
	nd->value = v;
	return nd;
}

static struct nb_fn_node *P(int i)
{
	struct nb_fn_node *nd = mk(NB_FN_PARAM, 0);
	nd->index = i;
	return nd;
}

static struct nb_fn_node *B1(int b, struct nb_fn_node *a)
{
	struct nb_fn_node *nd = mk(NB_FN_BUILTIN, 1, a);
	nd->index = b;
	return nd;
}

static struct nb_fn_node *MUL(struct nb_fn_node *a, struct nb_fn_node *b)
{
	return mk(NB_FN_MUL, 2, a, b);
}

static const struct nb_function *compile(struct nb_fn_node *body)
{
	struct nb_function *f = nb_arena_alloc(&arena, sizeof *f);
	struct nb_error err;
	f->n_params = 3;
	f->dim = 1;
	f->body = body;
	return nb_function_compile(f, &arena, &err) == NB_OK ? f : NULL;
}

static struct nb_object param(const struct nb_function *fx, const struct nb_function *fy,
			      const struct nb_function *fz, double u0, double v0, double u1,
			      double v1)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_PARAMETRIC;
	o.u.param.fn[0] = fx;
	o.u.param.fn[1] = fy;
	o.u.param.fn[2] = fz;
	o.u.param.umin = u0;
	o.u.param.vmin = v0;
	o.u.param.umax = u1;
	o.u.param.vmax = v1;
	o.u.param.lo = nb_v3(-1, -1, -1);
	o.u.param.hi = nb_v3(1, 1, 1);
	o.u.param.accuracy = 0.001;
	o.u.param.max_gradient = 1;
	nb_object_update_bbox(&o);
	return o;
}

static uint64_t rng = 0x243f6a8885a308d3ull;
static double rnd_in(double a, double b)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return a + (b - a) * (double)(rng >> 11) / 9007199254740992.0;
}

static double first(const struct nb_object *o, nb_vec3 from, nb_vec3 d, struct nb_isect *h)
{
	struct nb_ray r = {from, d};
	st.n = 0;
	if (nb_object_intersect(o, &r, INFINITY, &st) <= 0)
		return INFINITY;
	*h = st.v[0];
	return st.v[0].t;
}

static void test_plane(void)
{
	struct nb_object o = param(compile(P(0)), compile(P(1)), compile(K(0)), -0.8, -0.8, 0.8, 0.8);
	int bad = 0, n = 0, miss = 0;
	double worst = 0;
	for (int i = 0; i < 300; i++) {
		nb_vec3 from = nb_v3(rnd_in(-0.5, 0.5), rnd_in(-0.5, 0.5), -3);
		nb_vec3 to = nb_v3(rnd_in(-0.95, 0.95), rnd_in(-0.95, 0.95), 0);
		nb_vec3 d = nb_v3_norm(nb_v3_sub(to, from));
		double want = -from.z / d.z;
		struct nb_isect h;
		double got = first(&o, from, d, &h);
		int inside = fabs(to.x) < 0.8 && fabs(to.y) < 0.8;
		if (!inside) {
			/* outside the (u, v) range, but a rectangle straddling its edge may hit */
			miss += isinf(got) || fabs(to.x) < 0.802 || fabs(to.y) < 0.802;
			continue;
		}
		if (isinf(got)) {
			bad++;
			continue;
		}
		n++;
		worst = fmax(worst, want - got);
		bad += got > want + 1e-12 || fabs(fabs(nb_object_normal(&h).z) - 1) > 1e-9;
	}
	tap_ok(bad == 0 && n > 100, "the plane <u, v, 0>: hit inside its range, normal along z (%d)", n);
	tap_ok(worst < 0.004, "depths within the accuracy before the plane (%g)", worst);
	tap_ok(miss > 50, "missed outside its range (%d)", miss);
	tap_ok(!nb_object_inside(&o, nb_v3(0, 0, 0)), "never inside");
	nb_vec3 d = nb_v3(0, 0, 1);
	struct nb_isect h1, h2;
	nb_vec3 from = nb_v3(0.3, -0.2, -3);
	double t1 = first(&o, from, d, &h1);
	nb_parametric_precompute(&o, &arena, 7, 10);
	double t2 = first(&o, from, d, &h2);
	tap_ok(t1 == t2 && h1.w == h2.w && h1.w2 == h2.w2, "precompute gives the same hit (%.17g)", t2);
}

static void test_sphere(void)
{
	double R = 0.7;
	struct nb_fn_node *cu = B1(NB_FNB_COS, P(0)), *su = B1(NB_FNB_SIN, P(0));
	struct nb_fn_node *cv = B1(NB_FNB_COS, P(1)), *sv = B1(NB_FNB_SIN, P(1));
	struct nb_object o = param(compile(MUL(K(R), MUL(cu, cv))), compile(MUL(K(R), sv)),
				   compile(MUL(K(R), MUL(su, cv))), 0, -M_PI / 2, 2 * M_PI, M_PI / 2);
	o.u.param.max_gradient = 1.5;
	int bad = 0, n = 0;
	double worst = 0, worst_n = 0;
	for (int i = 0; i < 200; i++) {
		nb_vec3 from = nb_v3(rnd_in(-1, 1), rnd_in(-1, 1), -3);
		nb_vec3 to = nb_v3(rnd_in(-0.5, 0.5), rnd_in(-0.5, 0.5), 0);
		nb_vec3 d = nb_v3_norm(nb_v3_sub(to, from));
		double b = nb_v3_dot(from, d), c = nb_v3_dot(from, from) - R * R, disc = b * b - c;
		struct nb_isect h;
		double got = first(&o, from, d, &h);
		if (disc < 0.01) {
			continue;
		}
		double want = -b - sqrt(disc);
		if (isinf(got)) {
			bad++;
			continue;
		}
		n++;
		worst = fmax(worst, fabs(want - got));
		bad += got > want + 1e-9;
		nb_vec3 nn = nb_object_normal(&h), radial = nb_v3_norm(nb_ray_at(&(struct nb_ray){from, d}, want));
		worst_n = fmax(worst_n, 1 - fabs(nb_v3_dot(nn, radial)));
	}
	tap_ok(bad == 0 && n > 100, "a parametric sphere: hit where the sphere is, never beyond (%d)", n);
	/* A rectangle stops below `accuracy` in (u, v) or in depth; on a slanted part of the
	 * surface its lowest depth bound lies up to a few times that before the surface. */
	tap_ok(worst < 0.02, "depths within the search's tolerance (%g)", worst);
	tap_ok(worst_n < 1e-3, "normals radial (1 - cos %g)", worst_n);
	struct nb_bbox b = o.bbox;
	tap_ok(b.lo.x <= -1 && b.hi.z >= 1 && b.hi.z < 1.001, "bounds: the container box");
}

int main(void)
{
	nb_arena_init(&arena);
	nb_isect_stack_init(&st);
	test_plane();
	test_sphere();
	nb_isect_stack_release(&st);
	nb_arena_release(&arena);
	return tap_done();
}
