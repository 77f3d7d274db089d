/* test_fractal.c: the fractal patterns (src/pattern/fractal.c) on cases known in closed
 * form: z^n + c against complex arithmetic for every exponent 2..33, escape counts,
 * the interior and exterior colourings, and the magnet maps at their fixed points. Values
 * against POV-Ray itself: tests/pov/pat_magnet.pov. */
#include <complex.h>
#include <math.h>

#include "tap.h"
#include "pattern/pattern.h"
#include "pattern/pattern_int.h"

static double raw(const struct nb_pattern *p, double x, double y)
{
	return nb_pattern_raw(p, nb_v3(x, y, 0.0));
}

static void fractal_init(struct nb_pattern *p, enum nb_pattern_kind kind, int iterations)
{
	nb_pattern_init(p, kind, 2);
	p->u.fractal.iterations = iterations;
}

/* One step of z^n + c from z = c = (1.1, 0.7) escapes at once; exterior type 2 (and 3)
 * give the real (imaginary) part of that first value times the factor. */
static void check_powers(void)
{
	struct nb_pattern p;
	int bad = 0;
	double worst = 0.0;
	fractal_init(&p, NB_PAT_MANDEL, 10);
	for (int n = 2; n <= 33; n++) {
		double complex z = 1.1 + 0.7 * I, w = z;
		for (int k = 1; k < n; k++)
			w *= z;
		w += z;
		p.u.fractal.exponent = n;
		p.u.fractal.exterior_type = 2;
		p.u.fractal.exterior_factor = 1.0;
		double re = raw(&p, 1.1, 0.7);
		p.u.fractal.exterior_type = 3;
		double im = raw(&p, 1.1, 0.7);
		double e = fmax(fabs(re - creal(w)), fabs(im - cimag(w))) / cabs(w);
		worst = fmax(worst, e);
		bad += e > 1e-11;
	}
	tap_ok(bad == 0, "z^n + c matches complex arithmetic for n = 2..33 (worst relative %.1e)",
	       worst);
}

static void check_mandel(void)
{
	struct nb_pattern p;
	fractal_init(&p, NB_PAT_MANDEL, 20);
	tap_near(raw(&p, 0, 0), 1.0, 0, "mandel: the origin is inside, interior 0 gives factor 1");
	tap_near(raw(&p, 3, 0), 0.0, 0, "mandel: (3, 0) escapes at iteration 0");
	/* c = 1: z = 1, 2, 5: |z|^2 > 4 first at the second step (iteration 1) */
	tap_near(raw(&p, 1, 0), 1.0 / 20.0, 1e-15, "mandel: c = 1 escapes at iteration 1");
	p.u.fractal.exterior_type = 6;
	p.u.fractal.exterior_factor = 0.5;
	tap_near(raw(&p, 1, 0), 2.5, 1e-15, "mandel exterior 6: |z| times the factor");
	p.u.fractal.exterior_type = 4;
	tap_near(raw(&p, 1, 0), 12.5, 1e-15, "mandel exterior 4: a^2 times the factor");
	p.u.fractal.exterior_type = 7;
	p.u.fractal.exterior_factor = 4;
	tap_near(raw(&p, 1, 0), 0.25, 1e-15, "mandel exterior 7: iterations mod f over f");
	p.u.fractal.exterior_type = 8;
	p.u.fractal.exterior_factor = 0;
	tap_near(raw(&p, 1, 0), 0.0, 0, "mandel exterior 8 with factor 0 (0/0 in POV-Ray): 0");
	p.u.fractal.exterior_type = 7;
	tap_near(raw(&p, 1, 0), 0.0, 0, "mandel exterior 7 with factor 0: 0");
	/* c = -1: z starts at c and cycles -1, 0, -1, 0; after 20 steps z = -1, the nearest
	 * approach 0 */
	p.u.fractal.interior_type = 1;
	p.u.fractal.interior_factor = 3;
	tap_near(raw(&p, -1, 0), 0.0, 0, "mandel interior 1: the nearest approach (0) times f");
	p.u.fractal.interior_type = 6;
	p.u.fractal.interior_factor = 2;
	tap_near(raw(&p, -1, 0), 1.0, 0, "mandel interior 6: a^2 + b^2 f (POV-Ray's, b = 0)");
	p.u.fractal.interior_type = 2;
	tap_near(raw(&p, -1, 0), -2.0, 0, "mandel interior 2: a times f");
}

static void check_julia(void)
{
	struct nb_pattern p;
	fractal_init(&p, NB_PAT_JULIA, 10);
	p.u.fractal.complex_re = 0.0;
	p.u.fractal.complex_im = 0.0;
	p.u.fractal.exponent = 7;
	p.u.fractal.interior_type = 1;
	/* c = 0: z = z0^(7^k); inside the unit disc it goes to 0, outside it escapes */
	tap_near(raw(&p, 0.5, 0.0), 0.0, 1e-300, "julia 7, c = 0: |z| < 1 falls to 0");
	tap_near(raw(&p, 0.6, 0.8), 1.0, 1e-6, "julia 7, c = 0: |z| = 1 stays on the circle");
	/* z0 = 1.2: 1.2^7 = 3.58 escapes at iteration 0 */
	tap_near(raw(&p, 1.2, 0.0), 0.0, 0, "julia 7, c = 0: |z| = 1.2 escapes at once");
}

static void check_magnet(void)
{
	struct nb_pattern p;
	fractal_init(&p, NB_PAT_MAGNET, 30);
	p.u.fractal.magnet_type = 1;
	p.u.fractal.interior_type = 1;
	/* type 1 mandel at c = 3: z = ((z^2 + 2) / (2z + 1))^2 from 0 goes to 4 and stays
	 * (4 is a fixed point): the nearest approach |z|^2 is 16, interior 1 gives 4 */
	tap_near(raw(&p, 3, 0), 4.0, 1e-15, "magnet 1 mandel: c = 3 settles at z = 4");
	/* c = 1: z = 0 stays 0 */
	tap_near(raw(&p, 1, 0), 0.0, 0, "magnet 1 mandel: c = 1 stays at 0");
	/* type 1 julia with c = 3 from z0 = 4: the same fixed point, interior 2 gives a */
	p.u.fractal.magnet_julia = 1;
	p.u.fractal.complex_re = 3;
	p.u.fractal.complex_im = 0;
	p.u.fractal.interior_type = 2;
	tap_near(raw(&p, 4, 0), 4.0, 1e-14, "magnet 1 julia: z0 = 4 is a fixed point for c = 3");
	/* z0 close to 1 with c = 0: (z^2 - 1)/(2z - 2) = (z + 1)/2, squared: 1.0001 gives
	 * 1.00010000 - within 1e-2 of 1 at once: escapes at iteration 0 */
	p.u.fractal.complex_re = 0;
	p.u.fractal.exterior_type = 1;
	tap_near(raw(&p, 1.0001, 0), 0.0, 0, "magnet 1 julia: z near 1 counts as escaped");
	/* type 2 julia: at z = 1 the map has a fixed point for any c; z0 = 1 + 0.001 escapes
	 * at once, z0 = 200 (|z|^2 > 10000 after one step) too */
	p.u.fractal.magnet_type = 2;
	p.u.fractal.complex_re = 0.3;
	p.u.fractal.complex_im = 0.2;
	tap_near(raw(&p, 1.001, 0), 0.0, 0, "magnet 2 julia: z near 1 escapes at iteration 0");
	p.u.fractal.exterior_type = 6;
	p.u.fractal.exterior_factor = 1;
	double v = raw(&p, 400, 0);
	tap_ok(v > 100.0, "magnet 2 julia: a far point escapes with |z| > 100 (%g)", v);
}

/* The interior shortcut (fractal.c's trap) changes nothing: with interior type 0 (where it
 * applies) a point escapes exactly when it does with interior type 3 (where it does not),
 * for mandel and julia, n = 2..33, on a grid that crosses the sets' boundaries. */
static void check_trap(void)
{
	struct nb_pattern p;
	int bad = 0, inside = 0;
	for (int julia = 0; julia <= 1; julia++) {
		fractal_init(&p, julia ? NB_PAT_JULIA : NB_PAT_MANDEL, 60);
		p.u.fractal.exterior_type = 0;
		p.u.fractal.exterior_factor = 0.75;
		p.u.fractal.complex_re = 0.05;
		p.u.fractal.complex_im = -0.1;
		for (int n = 2; n <= 33; n++) {
			p.u.fractal.exponent = n;
			for (int i = 0; i < 1600; i++) {
				double x = -1.3 + 2.6 * (i % 40) / 39.0, y = -1.3 + 2.6 * (i / 40) / 39.0;
				p.u.fractal.interior_type = 0;
				p.u.fractal.interior_factor = 0.25;
				double v0 = raw(&p, x, y);
				p.u.fractal.interior_type = 3;
				p.u.fractal.interior_factor = 1e-300;
				double v3 = raw(&p, x, y);
				inside += v0 == 0.25;
				bad += (v0 == 0.75) != (v3 == 0.75) || (v0 != 0.75 && v0 != 0.25);
			}
		}
	}
	tap_ok(bad == 0 && inside > 10000, "interior 0 and its shortcut: the same points escape "
	       "(%d inside, %d different)", inside, bad);
}

int main(void)
{
	check_trap();
	check_powers();
	check_mandel();
	check_julia();
	check_magnet();
	return tap_done();
}
