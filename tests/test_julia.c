/* test_julia.c: julia.c and julia_math.c against cases known without them: c = 0 in the
 * quaternions is the unit ball (points inside and outside, a ray's hit at the sphere and the
 * normal along the radius), and for other parameters the ray search's first hit against a
 * reference found by fine sampling of the in-set test and bisection. */
#include <math.h>
#include <string.h>

#include "scene/julia.h"
#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_isect_stack st;

static struct nb_object julia(double c0, double c1, double c2, double c3, int hyper, int func,
			      int iterations, double precision)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_JULIA;
	double c[4] = {c0, c1, c2, c3};
	memcpy(o.u.julia.c, c, sizeof c);
	o.u.julia.slice[3] = 1.0;
	o.u.julia.iterations = iterations;
	o.u.julia.precision = 1.0 / precision;
	o.u.julia.hypercomplex = hyper;
	o.u.julia.func = func;
	nb_julia_setup(&o);
	return o;
}

/* The first hit of o along from + t dir, or -1. */
static double first_hit(const struct nb_object *o, nb_vec3 from, nb_vec3 dir, nb_vec3 *n)
{
	struct nb_ray r = {from, dir};
	st.n = 0;
	if (nb_object_intersect(o, &r, INFINITY, &st) <= 0)
		return -1;
	*n = nb_object_normal(&st.v[0]);
	return st.v[0].t;
}

static void test_unit_ball(void)
{
	struct nb_object o = julia(0, 0, 0, 0, 0, NB_JULIA_SQR, 20, 20);
	tap_ok(nb_object_inside(&o, nb_v3(0.5, 0.2, -0.3)), "c = 0: (0.5, 0.2, -0.3) is inside");
	tap_ok(nb_object_inside(&o, nb_v3(0, 0, 0.99)), "c = 0: (0, 0, 0.99) is inside");
	tap_ok(!nb_object_inside(&o, nb_v3(0.8, 0.7, 0)), "c = 0: (0.8, 0.7, 0) is outside");
	tap_ok(!nb_object_inside(&o, nb_v3(0, 1.01, 0)), "c = 0: (0, 1.01, 0) is outside");
	nb_vec3 n;
	double t = first_hit(&o, nb_v3(-3, 0.3, 0.2), nb_v3(1, 0, 0), &n);
	double want = 3 - sqrt(1 - 0.3 * 0.3 - 0.2 * 0.2);
	/* 20 iterations blur the surface of the ball: |z| = 1 + e escapes after 20 squarings
	 * only when (1 + e)^(2^20) passes the exit value, so e ~ 1e-6. */
	tap_near(t, want, 2e-6, "c = 0: the hit is on the unit sphere");
	nb_vec3 p = nb_v3(-3 + t, 0.3, 0.2);
	tap_ok(nb_v3_dot(n, p) > 0.9999, "c = 0: the normal is radial (%g %g %g)", n.x, n.y, n.z);
	/* The cube has the same ball. */
	struct nb_object q = julia(0, 0, 0, 0, 0, NB_JULIA_CUBE, 20, 20);
	t = first_hit(&q, nb_v3(0.1, -4, 0.1), nb_v3(0, 1, 0), &n);
	tap_near(t, 4 - sqrt(1 - 0.02), 2e-6, "c = 0, cube: the hit is on the unit sphere");
	/* Transformed: scaled by 2 and moved, world t follows. */
	struct nb_transform tr, s;
	nb_transform_identity(&tr);
	nb_transform_scale(&tr, nb_v3(2, 2, 2));
	nb_transform_identity(&s);
	nb_transform_translate(&s, nb_v3(1, 0, 0));
	nb_transform_compose(&tr, &tr, &s);
	o.trans = &tr;
	t = first_hit(&o, nb_v3(-5, 0, 0), nb_v3(1, 0, 0), &n);
	tap_near(t, 4, 4e-6, "c = 0 scaled by 2 at x = 1: hit at x = -1");
	tap_ok(fabs(n.x + 1) < 1e-6, "the normal there points along -x");
}

/* The reference: the in-set test sampled every h from the bounding sphere's entry, the
 * first crossing bisected to 1e-10. */
static double reference(const struct nb_object *o, nb_vec3 p, nb_vec3 d, double h)
{
	double b = nb_v3_dot(p, d), c = nb_v3_dot(p, p) - o->u.julia.radius2;
	double disc = b * b - c;
	if (disc <= 0)
		return -1;
	double t0 = -b - sqrt(disc), t1 = -b + sqrt(disc);
	for (double t = t0; t < t1; t += h) {
		if (!nb_object_inside(o, nb_v3_madd(p, d, t + h)))
			continue;
		double lo = t, hi = t + h;
		while (hi - lo > 1e-10) {
			double m = 0.5 * (lo + hi);
			if (nb_object_inside(o, nb_v3_madd(p, d, m)))
				hi = m;
			else
				lo = m;
		}
		return hi;
	}
	return -1;
}

static void against_reference(const char *name, struct nb_object o)
{
	const nb_vec3 from[4] = {{-3, 0.1, 0.05}, {0.2, -3, -0.1}, {2.5, 1.5, -2}, {0, 0.05, -3}};
	int agree = 0, found = 0;
	for (int i = 0; i < 4; i++) {
		nb_vec3 d = nb_v3_norm(nb_v3_neg(from[i])), n;
		double t = first_hit(&o, from[i], d, &n), ref = reference(&o, from[i], d, 1e-4);
		if (ref < 0) {
			agree += t < 0;
			continue;
		}
		found++;
		/* The search's steps never fall below the precision and the estimate is a lower
		 * bound, so it finds the same crossing to its 1e-7 bisection. */
		agree += fabs(t - ref) < 1e-6;
		if (fabs(t - ref) >= 1e-6)
			tap_ok(0, "%s: ray %d hit %.9g, reference %.9g", name, i, t, ref);
	}
	tap_ok(agree == 4 && found > 0, "%s: 4 rays agree with the reference (%d hit)", name, found);
}

static void test_reference(void)
{
	against_reference("quaternion sqr", julia(-0.2, 0.6, 0.1, 0, 0, NB_JULIA_SQR, 8, 50));
	against_reference("quaternion cube", julia(-0.1, 0.3, 0.2, 0, 0, NB_JULIA_CUBE, 8, 50));
	against_reference("hypercomplex sqr", julia(-0.3, 0.2, 0.1, 0.1, 1, NB_JULIA_SQR, 8, 50));
}

int main(void)
{
	nb_isect_stack_init(&st);
	test_unit_ball();
	test_reference();
	nb_isect_stack_release(&st);
	return tap_done();
}
