/* polysolve.c: POV-Ray's polynomial root finding (see polysolve.h), written from its
 * mathematics: a quadratic formula, the trigonometric cubic, the resolvent-cubic quartic
 * (Descartes/Vieta), and a Sturm-sequence solver that isolates roots by bisection and
 * polishes them by regula falsi. Constants and special cases are POV-Ray's, quirks
 * included, because they decide which marginal roots survive. */
#include "scene/polysolve.h"

#include <math.h>

#define SMALL_ENOUGH 1.0e-10 /* a coefficient or value this small counts as zero */
#define RELERROR 1.0e-12     /* relative width at which bisection stops */
#define MAX_ITERATIONS 50
#define MAX_DISTANCE 1.0e7
#define FUDGE_FACTOR1 1.0e12 /* coefficient spread that sends quartics to Sturm */
#define TWO_PI_3 2.0943951023931954923084
#define FOUR_PI_3 4.1887902047863909846168

/* Ascending powers: c[0] + c[1] x + ... + c[ord] x^ord. */
struct poly {
	int ord;
	double c[NB_POLYSOLVE_MAX_ORDER + 1];
};

static double eval(double x, int n, const double *c)
{
	double v = c[n];
	for (int i = n - 1; i >= 0; i--)
		v = v * x + c[i];
	return v;
}

/* x[0] t^2 + x[1] t + x[2] = 0. */
static int quadratic(const double *x, double *y)
{
	double a = x[0], b = -x[1], c = x[2];
	if (a == 0.0) {
		if (b == 0.0)
			return 0;
		y[0] = c / b;
		return 1;
	}
	b /= a;
	c /= a;
	double d = b * b - 4.0 * c;
	/* A discriminant near zero is a double root. */
	if (d > -SMALL_ENOUGH && d < SMALL_ENOUGH) {
		y[0] = 0.5 * b;
		return 1;
	}
	if (d < 0.0)
		return 0;
	d = sqrt(d);
	y[0] = 0.5 * (b + d);
	y[1] = 0.5 * (b - d);
	return 2;
}

/* x[0] t^3 + ... + x[3] = 0, three real roots by the trigonometric method or one by
 * Cardano's. */
static int cubic(const double *x, double *y)
{
	if (x[0] == 0.0)
		return quadratic(x + 1, y);
	double a1 = x[1], a2 = x[2], a3 = x[3];
	if (x[0] != 1.0) {
		a1 /= x[0];
		a2 /= x[0];
		a3 /= x[0];
	}
	double a1sq = a1 * a1;
	double q = (a1sq - 3.0 * a2) / 9.0;
	double r = (a1 * (a1sq - 4.5 * a2) + 13.5 * a3) / 27.0;
	double q3 = q * q * q, r2 = r * r;
	double shift = a1 / 3.0;
	if (q3 - r2 >= 0.0) {
		/* Rounding can push the cosine a hair past 1, and q3 = 0 is a triple root; POV-Ray
		 * would produce NaN there, which no caller could use. */
		double c = q3 > 0.0 ? r / sqrt(q3) : 1.0;
		c = c > 1.0 ? 1.0 : c < -1.0 ? -1.0 : c;
		double theta = acos(c) / 3.0;
		double s = -2.0 * sqrt(q);
		y[0] = s * cos(theta) - shift;
		y[1] = s * cos(theta + TWO_PI_3) - shift;
		y[2] = s * cos(theta + FOUR_PI_3) - shift;
		return 3;
	}
	double s = pow(sqrt(r2 - q3) + fabs(r), 1.0 / 3.0);
	y[0] = (r < 0 ? 1.0 : -1.0) * (s + q / s) - shift;
	return 1;
}

/* x[0] t^4 + ... + x[4] = 0: depress the quartic, take the first root z of its resolvent
 * cubic, and split it into two quadratics. */
static int quartic(const double *x, double *out)
{
	double c1 = x[1], c2 = x[2], c3 = x[3], c4 = x[4];
	if (x[0] != 1.0) {
		c1 /= x[0];
		c2 /= x[0];
		c3 /= x[0];
		c4 /= x[0];
	}
	double c12 = c1 * c1;
	double p = -0.375 * c12 + c2;
	double q = 0.125 * c12 * c1 - 0.5 * c1 * c2 + c3;
	double r = -0.01171875 * c12 * c12 + 0.0625 * c12 * c2 - 0.25 * c1 * c3 + c4;
	double res[4] = {1.0, -0.5 * p, -r, 0.5 * r * p - 0.125 * q * q}, roots[3];
	if (cubic(res, roots) == 0)
		return 0;
	double z = roots[0];
	double d1 = 2.0 * z - p, d2;
	if (d1 < 0.0) {
		if (d1 <= -SMALL_ENOUGH)
			return 0;
		d1 = 0.0;
	}
	if (d1 < SMALL_ENOUGH) {
		d2 = z * z - r;
		if (d2 < 0.0)
			return 0;
		d2 = sqrt(d2);
	} else {
		d1 = sqrt(d1);
		d2 = 0.5 * q / d1;
	}
	double q1 = d1 * d1, q2 = -0.25 * c1;
	int n = 0;
	p = q1 - 4.0 * (z - d2);
	if (p == 0) {
		/* POV-Ray's double-root branch subtracts the shift where the general branch adds
		 * it; kept, as it decides what POV-Ray renders. */
		out[n++] = -0.5 * d1 - q2;
	} else if (p > 0) {
		p = sqrt(p);
		out[n++] = -0.5 * (d1 + p) + q2;
		out[n++] = -0.5 * (d1 - p) + q2;
	}
	p = q1 - 4.0 * (z + d2);
	if (p == 0) {
		out[n++] = 0.5 * d1 - q2;
	} else if (p > 0) {
		p = sqrt(p);
		out[n++] = 0.5 * (d1 + p) + q2;
		out[n++] = 0.5 * (d1 - p) + q2;
	}
	return n;
}

/* ---- Sturm sequences ---- */

/* r = remainder of u / v, where v's leading coefficient is +1 or -1; returns r's order
 * after dropping near-zero top coefficients (0 when r is a constant). */
static int remainder_of(const struct poly *u, const struct poly *v, struct poly *r)
{
	int du = u->ord, dv = v->ord;
	/* Only the live coefficients: the struct has room for POV-Ray's order 35. */
	r->ord = du;
	for (int i = 0; i <= du; i++)
		r->c[i] = u->c[i];
	if (v->c[dv] < 0.0) {
		for (int k = du - dv - 1; k >= 0; k -= 2)
			r->c[k] = -r->c[k];
		for (int k = du - dv; k >= 0; k--)
			for (int j = dv + k - 1; j >= k; j--)
				r->c[j] = -r->c[j] - r->c[dv + k] * v->c[j - k];
	} else {
		for (int k = du - dv; k >= 0; k--)
			for (int j = dv + k - 1; j >= k; j--)
				r->c[j] -= r->c[dv + k] * v->c[j - k];
	}
	int k = dv - 1;
	while (k >= 0 && fabs(r->c[k]) < SMALL_ENOUGH) {
		r->c[k] = 0.0;
		k--;
	}
	r->ord = k < 0 ? 0 : k;
	return r->ord;
}

/* Fills s[1..] from s[0] (monic); returns the index of the last member. */
static int build_sturm(int ord, struct poly *s)
{
	s[0].ord = ord;
	s[1].ord = ord - 1;
	double f = fabs(s[0].c[ord] * ord);
	for (int i = 1; i <= ord; i++)
		s[1].c[i - 1] = s[0].c[i] * i / f;
	struct poly *p = s + 2;
	while (remainder_of(p - 2, p - 1, p)) {
		double g = -fabs(p->c[p->ord]);
		for (int i = p->ord; i >= 0; i--)
			p->c[i] /= g;
		p++;
	}
	p->c[0] = -p->c[0];
	return (int)(p - s);
}

static int sign_changes(int np, const struct poly *s, double a)
{
	int n = 0;
	double lf = eval(a, s[0].ord, s[0].c);
	for (int i = 1; i <= np; i++) {
		double f = eval(a, s[i].ord, s[i].c);
		if (lf == 0.0 || lf * f < 0)
			n++;
		lf = f;
	}
	return n;
}

/* Sign changes of the leading and of the constant coefficients: roots in (0, inf). */
static int positive_roots(int np, const struct poly *s)
{
	int at_inf = 0, at_zero = 0;
	double lf = s[0].c[s[0].ord];
	for (int i = 1; i <= np; i++) {
		double f = s[i].c[s[i].ord];
		if (lf == 0.0 || lf * f < 0)
			at_inf++;
		lf = f;
	}
	lf = s[0].c[0];
	for (int i = 1; i <= np; i++) {
		double f = s[i].c[0];
		if (lf == 0.0 || lf * f < 0)
			at_zero++;
		lf = f;
	}
	return at_zero - at_inf;
}

/* One root of c in [a, b] by regula falsi with the Illinois halving. */
static int regula_falsi(int ord, const double *c, double a, double b, double *val)
{
	double fa = eval(a, ord, c), fb = eval(b, ord, c);
	if (fa * fb > 0.0)
		return 0;
	if (fabs(fa) < SMALL_ENOUGH) {
		*val = a;
		return 1;
	}
	if (fabs(fb) < SMALL_ENOUGH) {
		*val = b;
		return 1;
	}
	double lfx = fa;
	for (int it = 0; it < MAX_ITERATIONS; it++) {
		double x = (fb * a - fa * b) / (fb - fa);
		double fx = eval(x, ord, c);
		if (fabs(x) > RELERROR) {
			if (fabs(fx / x) < RELERROR) {
				*val = x;
				return 1;
			}
		} else if (fabs(fx) < RELERROR) {
			*val = x;
			return 1;
		}
		/* Replace the end with fx's sign; halve the other end's value when the same end
		 * moves twice in a row. */
		if ((fa < 0) == (fx < 0)) {
			a = x;
			fa = fx;
			if (lfx * fx > 0)
				fb /= 2;
		} else {
			b = x;
			fb = fx;
			if (lfx * fx > 0)
				fa /= 2;
		}
		if (fabs(b - a) < RELERROR) {
			*val = x;
			return 1;
		}
		lfx = fx;
	}
	return 0;
}

/* Whether [lo, hi] has shrunk to RELERROR (relative to mid when mid is not tiny). */
static int narrow(double lo, double hi, double mid)
{
	if (fabs(mid) > RELERROR)
		return fabs((hi - lo) / mid) < RELERROR;
	return fabs(hi - lo) < RELERROR;
}

/* Roots in [lo, hi], where the sequence has at_lo and at_hi sign changes at the ends. */
static int bisect(int np, const struct poly *s, double lo, double hi, int at_lo, int at_hi,
		  double *roots)
{
	double mid = lo;
	if (at_lo - at_hi == 1) {
		if (regula_falsi(s[0].ord, s[0].c, lo, hi, roots))
			return 1;
		for (int it = 0; it < MAX_ITERATIONS; it++) {
			mid = 0.5 * (lo + hi);
			int at_mid = sign_changes(np, s, mid);
			/* Counts out of order mean rounding broke the sequence: give up. */
			if (at_mid < at_hi || at_mid > at_lo)
				return 0;
			if (narrow(lo, hi, mid)) {
				roots[0] = mid;
				return 1;
			}
			if (at_lo - at_mid == 0)
				lo = mid;
			else
				hi = mid;
		}
		roots[0] = mid;
		return 1;
	}
	for (int it = 0; it < MAX_ITERATIONS; it++) {
		mid = 0.5 * (lo + hi);
		int at_mid = sign_changes(np, s, mid);
		if (at_mid < at_hi || at_mid > at_lo)
			return 0;
		if (narrow(lo, hi, mid)) {
			roots[0] = mid;
			return 1;
		}
		int n1 = at_lo - at_mid, n2 = at_mid - at_hi;
		if (n1 != 0 && n2 != 0) {
			n1 = bisect(np, s, lo, mid, at_lo, at_mid, roots);
			n2 = bisect(np, s, mid, hi, at_mid, at_hi, roots + n1);
			return n1 + n2;
		}
		if (n1 == 0)
			lo = mid;
		else
			hi = mid;
	}
	roots[0] = mid;
	return 1;
}

static int sturm_roots(int ord, const double *c, double *roots)
{
	struct poly s[NB_POLYSOLVE_MAX_ORDER + 1];
	for (int i = 0; i <= ord; i++)
		s[0].c[ord - i] = c[i] / c[0];
	int np = build_sturm(ord, s);
	if (positive_roots(np, s) == 0)
		return 0;
	int at_lo = sign_changes(np, s, 0.0), at_hi = sign_changes(np, s, MAX_DISTANCE);
	if (at_lo - at_hi == 0)
		return 0;
	return bisect(np, s, 0.0, MAX_DISTANCE, at_lo, at_hi, roots);
}

/* POV-Ray's test for coefficients too spread out for the closed forms. Its running
 * maximum keeps the signed value, so after a negative maximum any later coefficient
 * replaces it; that is reproduced, as it picks the solver. */
static int difficult(int n, const double *x)
{
	double big = 0.0;
	for (int i = 0; i <= n; i++)
		if (fabs(x[i]) > big)
			big = x[i];
	if (big == 0.0)
		return 0;
	for (int i = 0; i <= n; i++)
		if (x[i] != 0.0 && fabs(big / x[i]) > FUDGE_FACTOR1)
			return 1;
	return 0;
}

/* Whether the root at zero may be dropped: the constant term is tiny next to the linear
 * one. */
static int zero_root(int n, const double *c, double epsilon)
{
	return epsilon > 0.0 && c[n - 1] != 0.0 && fabs(c[n] / c[n - 1]) < epsilon;
}

int nb_polysolve_roots(int n, const double *c0, double *r, int sturm, double epsilon)
{
	if (n < 1 || n > NB_POLYSOLVE_MAX_ORDER)
		return 0;
	int i = 0;
	while (i < n && fabs(c0[i]) < SMALL_ENOUGH)
		i++;
	n -= i;
	const double *c = c0 + i;
	switch (n) {
	case 0:
		return 0;
	case 1:
		if (c[0] == 0.0)
			return 0;
		r[0] = -c[1] / c[0];
		return 1;
	case 2:
		return quadratic(c, r);
	case 3:
		if (zero_root(3, c, epsilon))
			return quadratic(c, r);
		return sturm ? sturm_roots(3, c, r) : cubic(c, r);
	case 4:
		if (zero_root(4, c, epsilon))
			return sturm ? sturm_roots(3, c, r) : cubic(c, r);
		if (sturm || difficult(4, c))
			return sturm_roots(4, c, r);
		return quartic(c, r);
	default:
		if (zero_root(n, c, epsilon))
			return sturm_roots(n - 1, c, r);
		return sturm_roots(n, c, r);
	}
}
