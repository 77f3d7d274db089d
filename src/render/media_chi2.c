/* media_chi2.c: the inverse of the chi-square distribution's upper tail (POV-Ray's chdtri,
 * which its media methods 1 and 2 use for their confidence thresholds), computed from the
 * regularised incomplete gamma function: P(chi2_k > x) = Q(k/2, x/2). */
#include "render/media.h"

#include <math.h>

/* Regularised lower incomplete gamma P(a, x) by its series (x < a + 1) and the upper one
 * Q(a, x) by its continued fraction (modified Lentz) otherwise; returns Q. */
static double gamma_q(double a, double x)
{
	if (x <= 0.0)
		return 1.0;
	double lg = lgamma(a);
	if (x < a + 1.0) {
		double sum = 1.0 / a, term = sum;
		for (int n = 1; n < 10000; n++) {
			term *= x / (a + n);
			sum += term;
			if (fabs(term) < fabs(sum) * 1e-17)
				break;
		}
		return 1.0 - sum * exp(-x + a * log(x) - lg);
	}
	const double tiny = 1e-300;
	double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
	for (int i = 1; i < 10000; i++) {
		double an = -i * (i - a);
		b += 2.0;
		d = an * d + b;
		if (fabs(d) < tiny)
			d = tiny;
		c = b + an / c;
		if (fabs(c) < tiny)
			c = tiny;
		d = 1.0 / d;
		double del = d * c;
		h *= del;
		if (fabs(del - 1.0) < 1e-17)
			break;
	}
	return exp(-x + a * log(x) - lg) * h;
}

double nb_media_chi2_inverse(double k, double p)
{
	if (!(k > 0.0) || !(p > 0.0) || !(p < 1.0))
		return 0.0;
	/* P(chi2_k > x) = Q(k/2, x/2) falls from 1 to 0 as x grows: bracket, then bisect. */
	double lo = 0.0, hi = k + 10.0;
	while (gamma_q(0.5 * k, 0.5 * hi) > p && hi < 1e300)
		hi *= 2.0;
	for (int i = 0; i < 200 && hi - lo > 1e-13 * fmax(1.0, hi); i++) {
		double mid = 0.5 * (lo + hi);
		if (gamma_q(0.5 * k, 0.5 * mid) > p)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}
