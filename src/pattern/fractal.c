/* fractal.c: the fractal patterns - mandel and julia with exponents 2 to 33, and the magnet
 * fractals (`magnet 1|2 mandel N`, `magnet 1|2 julia <c>, N`) - and their interior and
 * exterior colourings, iterated step for step as POV-Ray 3.7 iterates them
 * (docs/povray-behaviour.md, "Fractal patterns"), so the escape iteration, and with it the
 * value, is the same to the last bit. */
#include <math.h>
#include <pthread.h>

#include "pattern/pattern_int.h"

#define MAX_EXPONENT 33
/* The magnet fractals stop when |z|^2 exceeds this or z comes this close (squared) to 1. */
#define MAGNET_BAILOUT 10000.0

/* ---- colourings ---- */

static double exterior(const struct nb_pattern *pat, int iters, double a, double b)
{
	double f = pat->u.fractal.exterior_factor;
	unsigned m;
	switch (pat->u.fractal.exterior_type) {
	case 0:
		return f;
	case 1:
		return (double)iters / (double)pat->u.fractal.iterations;
	case 2:
		return a * f;
	case 3:
		return b * f;
	case 4:
		return a * a * f;
	case 5:
		return b * b * f;
	case 6:
		return sqrt(a * a + b * b) * f;
	case 7:
	case 8:
		/* The iteration count modulo the factor (type 8: factor + 1), over the factor;
		 * a modulus or a factor of 0 would divide by zero in POV-Ray: 0 here. */
		m = pat->u.fractal.exterior_type == 7 ? (unsigned)f : (unsigned)(1 + f);
		return m && f != 0.0 ? (double)((unsigned)iters % m) / f : 0.0;
	}
	return 0.0;
}

static double interior(const struct nb_pattern *pat, double a, double b, double mindist2)
{
	double f = pat->u.fractal.interior_factor;
	switch (pat->u.fractal.interior_type) {
	case 0:
		return f;
	case 1:
		return sqrt(mindist2) * f;
	case 2:
		return a * f;
	case 3:
		return b * f;
	case 4:
		return a * a * f;
	case 5:
		return b * b * f;
	case 6:
		return a * a + b * b * f; /* sic: POV-Ray scales only b^2 */
	}
	return 0.0;
}

/* ---- z^n + c ---- */

/* Row n of the binomial coefficients at n(n+1)/2, with the sign of i^k folded into the
 * k-th: the real part of (a + bi)^n is the sum over even k of row[k] a^(n-k) b^k, the
 * imaginary part the same sum over odd k. */
static int binomial[(MAX_EXPONENT + 1) * (MAX_EXPONENT + 2) / 2];
static pthread_once_t binomial_once = PTHREAD_ONCE_INIT;

static void build_binomial(void)
{
	for (int n = 0; n <= MAX_EXPONENT; n++) {
		int *row = binomial + n * (n + 1) / 2;
		row[0] = row[n] = 1;
		for (int k = 1; k < n; k++)
			row[k] = binomial[(n - 1) * n / 2 + k - 1] + binomial[(n - 1) * n / 2 + k];
	}
	for (int n = 1; n <= MAX_EXPONENT; n++)
		for (int k = 1; k <= n; k++)
			if (k & 2)
				binomial[n * (n + 1) / 2 + k] = -binomial[n * (n + 1) / 2 + k];
}

/* One step z <- z^n + c; a2 and b2 are a^2 and b^2. Exponents 2, 3 and 4 have POV-Ray's
 * closed forms, the others its binomial sums of pow() terms. */
static void power_step(int n, double *a, double *b, double a2, double b2, double cr, double ci)
{
	double na, nb;
	switch (n) {
	case 2:
		nb = 2.0 * *a * *b + ci;
		na = a2 - b2 + cr;
		break;
	case 3:
		nb = 3.0 * a2 * *b - b2 * *b + ci;
		na = a2 * *a - 3.0 * *a * b2 + cr;
		break;
	case 4:
		nb = 4.0 * (a2 * *a * *b - *a * b2 * *b) + ci;
		na = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr;
		break;
	default: {
		/* pow(x, 0) is 1 by the C standard, and pow(x, 1) is x (glibc's pow is within
		 * 0.52 ulp, and no other double is that close to x: checked on 2e7 values), so
		 * only the powers 2 to n are called for, once each, as the sums use them. */
		const int *c = binomial + (n + 1) * n / 2;
		double pa[MAX_EXPONENT + 1], pb[MAX_EXPONENT + 1];
		pa[0] = 1.0;
		pa[1] = *a;
		pb[1] = *b;
		for (int k = 2; k <= n; k++) {
			pa[k] = pow(*a, k);
			pb[k] = pow(*b, k);
		}
		na = pa[n];
		for (int k = 2; k <= n; k += 2)
			na += c[k] * pa[n - k] * pb[k];
		nb = 0.0;
		for (int k = 1; k <= n; k += 2)
			nb += c[k] * pa[n - k] * pb[k];
		na += cr;
		nb += ci;
		break;
	}
	}
	*a = na;
	*b = nb;
}

/* For |c| at most R - R^n (R = n^(-1/(n-1)), where that is largest) an orbit that is ever
 * within R of 0 stays there: |z^n + c| <= R^n + |c| <= R. Such an orbit never escapes, so
 * with interior type 0 (the value is the factor, whatever the orbit) the iteration can
 * stop. The bound is shrunk by a thousandth so that rounding cannot carry an orbit out;
 * a point it accepts has the value the full iteration gives. Squared radii, per exponent. */
static double trap_r2[MAX_EXPONENT + 1], trap_c2[MAX_EXPONENT + 1];
/* R, R^2 and R - R^n per exponent, for the trap around the orbit (see orbit_trapped) */
static double trap_rr[MAX_EXPONENT + 1], trap_rr2[MAX_EXPONENT + 1], trap_k[MAX_EXPONENT + 1];
static pthread_once_t trap_once = PTHREAD_ONCE_INIT;

static void build_trap(void)
{
	for (int n = 2; n <= MAX_EXPONENT; n++) {
		double r = pow((double)n, -1.0 / (double)(n - 1)), c = (r - pow(r, n)) * 0.999;
		trap_r2[n] = r * r * 0.999;
		trap_c2[n] = c * c;
		trap_rr[n] = r;
		trap_rr2[n] = r * r;
		trap_k[n] = r - pow(r, n);
	}
}

/* Whether the orbit is caught by an attracting fixed point: with z the current point, at
 * distance r = |z| < R from 0, and d = |z^n + c - z| the step just taken, the disk of radius
 * p = R - r around z maps into itself when d + (r + p)^n - r^n <= p, because
 * |f(z + w) - z| <= d + (r + |w|)^n - r^n; that is d <= R - R^n - r + r^n. The disk lies
 * within |z| < R < 2, so an orbit that enters it never escapes. The margin of 1e-6 is far
 * larger than the rounding of a step with |z| < 1 (under 1e-9 even at exponent 33), so the
 * computed orbit stays in the disk too, and the value is the one the full iteration gives. */
static int orbit_trapped(int n, double r2, double da, double db)
{
	if (r2 >= trap_rr2[n])
		return 0;
	double r = sqrt(r2), rn = r;
	for (int k = 1; k < n; k++)
		rn *= r;
	return sqrt(da * da + db * db) + 1e-6 <= trap_k[n] - r + rn;
}

static double ipow(double x, int n)
{
	double y = x;
	for (int k = 1; k < n; k++)
		y *= x;
	return y;
}

/* w <- w^n + c by repeated complex multiplication (a bound, not the orbit's own step) */
static void cstep(int n, double *wr, double *wi, double cr, double ci)
{
	double pr = *wr, pi = *wi;
	for (int k = 1; k < n; k++) {
		double t = pr * *wr - pi * *wi;
		pi = pr * *wi + pi * *wr;
		pr = t;
	}
	*wr = pr + cr;
	*wi = pi + ci;
}

#define CYCLE_MAX 6
/* A step of the orbit, for |z| <= 1, rounds by less than this (each term of the binomial
 * sum is at most (|a| + |b|)^n <= 2^16.5 and rounds by a few ulp), and so does cstep. */
#define STEP_ERR 1e-8

/* Whether the orbit, now at z, is caught by an attracting cycle of period p <= CYCLE_MAX.
 * For each p a centre w0 near a point of the cycle is taken (one Newton step on
 * f^p(z) - z from z) and the images of the disk D of radius rho around it followed:
 * if |x - w_j| <= s_j then |f(x) - w_{j+1}| <= (|w_j| + s_j)^n - |w_j|^n + rounding,
 * with w_{j+1} = f(w_j). When every image lies in the unit disk (no escape, small rounding)
 * and the p-th is within rho less a margin of w0, D is mapped into itself by p steps of the
 * computed orbit too; z lies in D, so the orbit never escapes. */
static int cycle_trapped(int n, double zr, double zi, double cr, double ci, const double *hr,
			 const double *hi, int col)
{
	for (int p = 1; p <= CYCLE_MAX && p <= col; p++) {
		/* only where the orbit came back near z after p steps */
		int h = (col - p) % (CYCLE_MAX + 1);
		double qr = hr[h] - zr, qi = hi[h] - zi;
		if (qr * qr + qi * qi > 1e-4)
			continue;
		double wr = zr, wi = zi, lr = 1.0, li = 0.0;
		for (int j = 0; j < p; j++) {
			/* l *= n w^(n-1) */
			double dr = n, di = 0.0;
			for (int k = 1; k < n; k++) {
				double t = dr * wr - di * wi;
				di = dr * wi + di * wr;
				dr = t;
			}
			double t = lr * dr - li * di;
			li = lr * di + li * dr;
			lr = t;
			cstep(n, &wr, &wi, cr, ci);
		}
		double fr = wr - zr, fi = wi - zi;
		if (fr * fr + fi * fi > 0.01)
			continue;
		/* Newton: w0 = z + (f^p(z) - z) / (1 - l) */
		double er = 1.0 - lr, ei = -li, e2 = er * er + ei * ei;
		if (e2 < 1e-6)
			continue;
		double w0r = zr + (fr * er + fi * ei) / e2, w0i = zi + (fi * er - fr * ei) / e2;
		/* the multiplier's size along the cycle from w0, and the cycle's residual */
		double ur = w0r, ui = w0i, lm = 1.0;
		for (int j = 0; j < p; j++) {
			lm *= n * ipow(sqrt(ur * ur + ui * ui), n - 1);
			cstep(n, &ur, &ui, cr, ci);
		}
		if (lm >= 0.95)
			continue;
		double res = sqrt((ur - w0r) * (ur - w0r) + (ui - w0i) * (ui - w0i));
		double off = sqrt((zr - w0r) * (zr - w0r) + (zi - w0i) * (zi - w0i));
		double rho = 2.0 * res / (1.0 - lm) + 1e-5;
		if (rho < off * 1.01 + 1e-7)
			rho = off * 1.01 + 1e-7;
		double sr = rho, vr = w0r, vi = w0i;
		int ok = 1;
		for (int j = 0; j < p && ok; j++) {
			double r = sqrt(vr * vr + vi * vi);
			if (r + sr > 1.0)
				ok = 0;
			sr = ipow(r + sr, n) - ipow(r, n) + 2 * STEP_ERR;
			cstep(n, &vr, &vi, cr, ci);
		}
		if (ok && res + sr + 1e-6 <= rho)
			return 1;
	}
	return 0;
}

static double power_fractal(const struct nb_pattern *pat, nb_vec3 p, int julia)
{
	int n = pat->u.fractal.exponent, it_max = pat->u.fractal.iterations;
	double a = p.x, b = p.y;
	double cr = julia ? pat->u.fractal.complex_re : p.x;
	double ci = julia ? pat->u.fractal.complex_im : p.y;
	if (n < 2 || n > MAX_EXPONENT)
		n = 2;
	if (n > 4)
		pthread_once(&binomial_once, build_binomial);
	double a2 = a * a, b2 = b * b, mindist2 = a2 + b2;
	/* the trap (see build_trap) only when the value does not depend on the orbit */
	double trap = -1.0;
	if (pat->u.fractal.interior_type == 0) {
		pthread_once(&trap_once, build_trap);
		if (cr * cr + ci * ci <= trap_c2[n])
			trap = trap_r2[n];
	}
	int fixed_trap = pat->u.fractal.interior_type == 0, cycle_trap = fixed_trap && n > 4;
	double hr[CYCLE_MAX + 1], hi[CYCLE_MAX + 1];
	for (int col = 0; col < it_max; col++) {
		double r2 = a2 + b2, oa = a, ob = b;
		if (r2 <= trap)
			return pat->u.fractal.interior_factor;
		power_step(n, &a, &b, a2, b2, cr, ci);
		a2 = a * a;
		b2 = b * b;
		double d2 = a2 + b2;
		if (d2 < mindist2)
			mindist2 = d2;
		if (d2 > 4.0)
			return exterior(pat, col, a, b);
		if (fixed_trap && orbit_trapped(n, r2, a - oa, b - ob))
			return pat->u.fractal.interior_factor;
		if (cycle_trap) {
			/* the orbit's last points, z after step col at col % (CYCLE_MAX + 1) */
			if (col >= 2 && cycle_trapped(n, a, b, cr, ci, hr, hi, col))
				return pat->u.fractal.interior_factor;
			hr[col % (CYCLE_MAX + 1)] = a;
			hi[col % (CYCLE_MAX + 1)] = b;
		}
	}
	return interior(pat, a, b, mindist2);
}

/* ---- magnet ---- */

/* The numerator (*nr, *ni) and denominator (*dr, *di) of the magnet map before it is
 * squared: type 1 is (z^2 + c - 1) / (2z + c - 2), type 2 is
 * (z^3 + 3(c - 1)z + (c - 1)(c - 2)) / (3z^2 + 3(c - 2)z + (c - 1)(c - 2) + 1). */
struct magnet_c {
	double cr, ci;
	double c1r, c2r, c12r, c12i; /* type 2: Re(c) - 1, Re(c) - 2 and (c - 1)(c - 2) */
};

static void magnet_parts(int type, const struct magnet_c *c, double a, double b, double a2,
			 double b2, double *nr, double *ni, double *dr, double *di)
{
	if (type == 1) {
		*nr = a2 - b2 + c->cr - 1;
		*ni = 2 * a * b + c->ci;
		*dr = 2 * a + c->cr - 2;
		*di = 2 * b + c->ci;
		return;
	}
	double y = c->ci;
	*nr = a2 * a - 3 * a * b2 + 3 * (a * c->c1r - b * y) + c->c12r;
	*ni = 3 * a2 * b - b2 * b + 3 * (a * y + b * c->c1r) + c->c12i;
	*dr = 3 * (a2 - b2) + 3 * (a * c->c2r - b * y) + c->c12r + 1;
	*di = 6 * a * b + 3 * (a * y + b * c->c2r) + c->c12i;
}

static double magnet(const struct nb_pattern *pat, nb_vec3 p)
{
	const int type = pat->u.fractal.magnet_type, julia = pat->u.fractal.magnet_julia;
	const int it_max = pat->u.fractal.iterations;
	struct magnet_c c;
	double a, b, a2, b2, mindist2;
	c.cr = julia ? pat->u.fractal.complex_re : p.x;
	c.ci = julia ? pat->u.fractal.complex_im : p.y;
	c.c1r = c.cr - 1;
	c.c2r = c.cr - 2;
	c.c12r = c.c1r * c.c2r - c.ci * c.ci;
	c.c12i = (c.c1r + c.c2r) * c.ci;
	if (julia) {
		/* z starts at the point */
		a = p.x;
		b = p.y;
		a2 = a * a;
		b2 = b * b;
		mindist2 = a2 + b2;
	} else {
		/* z starts at 0, and the nearest approach starts at the bailout */
		a = b = a2 = b2 = 0.0;
		mindist2 = MAGNET_BAILOUT;
	}
	for (int col = 0; col < it_max; col++) {
		double nr, ni, dr, di;
		magnet_parts(type, &c, a, b, a2, b2, &nr, &ni, &dr, &di);
		double den = dr * dr + di * di;
		double qa = (nr * dr + ni * di) / den, qb = (ni * dr - nr * di) / den;
		/* z <- q^2 */
		double qb2 = qb * qb;
		b = 2 * qa * qb;
		a = qa * qa - qb2;
		a2 = a * a;
		b2 = b * b;
		double d2 = a2 + b2;
		if (d2 < mindist2)
			mindist2 = d2;
		double am1 = a - 1;
		if (d2 > MAGNET_BAILOUT || am1 * am1 + b2 < 1 / MAGNET_BAILOUT)
			return exterior(pat, col, a, b);
	}
	return interior(pat, a, b, mindist2);
}

double nb_pattern_fractal(const struct nb_pattern *pat, nb_vec3 q)
{
	switch (pat->kind) {
	case NB_PAT_MANDEL:
		return power_fractal(pat, q, 0);
	case NB_PAT_JULIA:
		return power_fractal(pat, q, 1);
	case NB_PAT_MAGNET:
		return magnet(pat, q);
	default:
		return 0.0;
	}
}
