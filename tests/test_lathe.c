/* test_lathe.c: lathe.c, sor.c and bcyl.c against analytic cases: a linear lathe of a
 * capped cylinder's profile and a sor of a cone frustum (r^2 is then exactly a cubic in
 * y) hit by many rays, compared with ray-cylinder and ray-cone solutions; their normals,
 * inside tests and bounds; the spline types of the lathe reproduce their points. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/arena.h"
#include "scene/scene.h"
#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_arena arena;
static struct nb_isect_stack st;

static struct nb_object lathe(int spline, const double (*p)[2], int n)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_LATHE;
	o.u.lathe.spline = spline;
	if (nb_lathe_setup(&o, &arena, p, n) != 0)
		abort();
	nb_object_update_bbox(&o);
	return o;
}

static struct nb_object sor(const double (*p)[2], int n, int open)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_SOR;
	o.u.sor.open = open;
	if (nb_sor_setup(&o, &arena, p, n) != 0)
		abort();
	nb_object_update_bbox(&o);
	return o;
}

static double urand(unsigned *s, double lo, double hi)
{
	*s = *s * 1103515245u + 12345u;
	return lo + (hi - lo) * ((*s >> 8) & 0xffffff) / (double)0x1000000;
}

/* Nearest hit of the ray with object o, or INFINITY; *n its normal. */
static double nearest(const struct nb_object *o, struct nb_ray *r, nb_vec3 *n)
{
	st.n = 0;
	if (nb_object_intersect(o, r, INFINITY, &st) < 0)
		abort();
	double best = INFINITY;
	for (int i = 0; i < st.n; i++)
		if (st.v[i].t < best) {
			best = st.v[i].t;
			*n = nb_object_normal(&st.v[i]);
		}
	return best;
}

/* A surface of revolution given by r(y) = r0 + s y on y in [0, h] with caps: nearest
 * analytic hit (s = 0: a cylinder). */
static double analytic(nb_vec3 p, nb_vec3 d, double r0, double s, double h, nb_vec3 *n)
{
	double best = INFINITY;
	/* (px + k dx)^2 + (pz + k dz)^2 - (r0 + s (py + k dy))^2 = 0 */
	double e = r0 + s * p.y, f = s * d.y;
	double a = d.x * d.x + d.z * d.z - f * f;
	double b = 2.0 * (p.x * d.x + p.z * d.z - e * f);
	double c = p.x * p.x + p.z * p.z - e * e;
	double disc = b * b - 4.0 * a * c;
	if (disc >= 0.0 && fabs(a) > 1e-12) {
		double q = sqrt(disc), ks[2] = {(-b - q) / (2.0 * a), (-b + q) / (2.0 * a)};
		for (int i = 0; i < 2; i++) {
			double k = ks[i], y = p.y + k * d.y;
			if (k > 1e-4 && y >= 0.0 && y <= h && r0 + s * y >= 0.0 && k < best) {
				best = k;
				nb_vec3 q3 = nb_v3(p.x + k * d.x, 0.0, p.z + k * d.z);
				double rr = sqrt(q3.x * q3.x + q3.z * q3.z);
				*n = nb_v3_norm(nb_v3(q3.x / rr, -s, q3.z / rr));
			}
		}
	}
	double hs[2] = {0.0, h};
	for (int i = 0; i < 2 && fabs(d.y) > 1e-12; i++) {
		double k = (hs[i] - p.y) / d.y, rad = r0 + s * hs[i];
		double x = p.x + k * d.x, z = p.z + k * d.z;
		if (k > 1e-4 && x * x + z * z <= rad * rad && k < best) {
			best = k;
			*n = nb_v3(0.0, i ? 1.0 : -1.0, 0.0);
		}
	}
	return best;
}

static void rays_against(const struct nb_object *o, double r0, double s, double h,
			 const char *what)
{
	unsigned seed = 7;
	int agree = 0, normals = 0, rays = 4000, hits = 0;
	for (int i = 0; i < rays; i++) {
		nb_vec3 p = nb_v3(urand(&seed, -4, 4), urand(&seed, -3, 5), urand(&seed, -4, 4));
		nb_vec3 t = nb_v3(urand(&seed, -1, 1), urand(&seed, 0, h), urand(&seed, -1, 1));
		struct nb_ray r = {p, nb_v3_norm(nb_v3_sub(t, p))};
		nb_vec3 n1 = nb_v3(0, 0, 0), n2 = nb_v3(0, 0, 0);
		double k1 = nearest(o, &r, &n1), k2 = analytic(r.o, r.d, r0, s, h, &n2);
		if ((isinf(k1) && isinf(k2)) || fabs(k1 - k2) < 1e-6) {
			agree++;
			if (!isinf(k1)) {
				hits++;
				normals += nb_v3_dot(n1, n2) > 1.0 - 1e-6;
			}
		}
	}
	tap_ok(agree >= rays - 2, "%s: %d of %d rays hit where the analytic surface is", what,
	       agree, rays);
	tap_ok(hits > rays / 4 && normals >= hits - 2, "%s: %d of %d normals agree", what,
	       normals, hits);
}

static void test_cylinder_lathe(void)
{
	static const double p[4][2] = {{0, 0}, {1, 0}, {1, 2}, {0, 2}};
	struct nb_object o = lathe(0, p, 4);
	rays_against(&o, 1.0, 0.0, 2.0, "linear lathe cylinder");
	tap_ok(nb_object_inside(&o, nb_v3(0.3, 1.0, 0.5)), "lathe: a point inside the cylinder");
	tap_ok(!nb_object_inside(&o, nb_v3(0.9, 1.0, 0.9)), "lathe: a point outside it");
	tap_ok(!nb_object_inside(&o, nb_v3(0.0, 2.5, 0.0)), "lathe: a point above it");
	tap_near(o.bbox.hi.x, 1.0, 1e-6, "lathe bbox radius");
	tap_near(o.bbox.hi.y, 2.0, 1e-6, "lathe bbox height");
}

static void test_cone_sor(void)
{
	/* r = 2 - y / 2: every chord slope is -1/2, so r^2 is reproduced exactly. */
	static const double p[5][2] = {{2.1, -0.2}, {2, 0}, {1.5, 1}, {1, 2}, {0.9, 2.2}};
	struct nb_object o = sor(p, 5, 0);
	rays_against(&o, 2.0, -0.5, 2.0, "sor cone frustum");
	tap_ok(nb_object_inside(&o, nb_v3(1.2, 0.5, 0.0)), "sor: a point inside the frustum");
	tap_ok(!nb_object_inside(&o, nb_v3(1.2, 1.8, 0.0)), "sor: a point outside it");
	tap_near(o.bbox.hi.x, 2.0, 1e-6, "sor bbox radius");
	/* open: a ray down the axis passes through */
	struct nb_object op = sor(p, 5, 1);
	struct nb_ray r = {nb_v3(0, 5, 0), nb_v3(0, -1, 0)};
	nb_vec3 n;
	tap_ok(isinf(nearest(&op, &r, &n)), "open sor: no caps");
	tap_near(nearest(&o, &r, &n), 3.0, 1e-9, "closed sor: the cap at y = 2");
}

/* Each spline passes through its (non-control) points: a ray slightly tilted from -x aimed
 * at a point meets the lathe there. (A ray level in y at a knot's height would meet a
 * double root, which the solvers find only to about 1e-6, as in POV-Ray.) */
static void test_splines(void)
{
	static const double q[7][2] = {{0, -0.5}, {0, 0}, {1, 0.3}, {0.4, 1.2}, {0.9, 2}, {0.5, 2.6}, {0, 3}};
	static const double b[4][2] = {{0, 0}, {1.5, 0}, {1.5, 1}, {0.5, 1.5}};
	static const char *const names[] = {"linear", "quadratic", "cubic", "bezier"};
	for (int sp = 0; sp < 4; sp++) {
		const double (*p)[2] = sp == 3 ? b : q;
		int n = sp == 3 ? 4 : 7;
		struct nb_object o = lathe(sp, p, n);
		int i = 3;
		nb_vec3 target = nb_v3(p[i][0], p[i][1], 0.0), from = nb_v3(5.0, p[i][1] + 0.3, 0.2);
		nb_vec3 d = nb_v3_sub(target, from);
		struct nb_ray r = {from, nb_v3_norm(d)};
		nb_vec3 nn;
		double t = nearest(&o, &r, &nn);
		tap_ok(fabs(t - nb_v3_len(d)) < 1e-9, "%s spline passes through its point %d (%g)",
		       names[sp], i, t - nb_v3_len(d));
	}
}

int main(void)
{
	nb_arena_init(&arena);
	nb_isect_stack_init(&st);
	test_cylinder_lathe();
	test_cone_sor();
	test_splines();
	nb_isect_stack_release(&st);
	nb_arena_release(&arena);
	return tap_done();
}
