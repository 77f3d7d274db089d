/* gradient.c: the gradient of any density by central differences (nimbus/density.h).
 *
 * g = ((f(x+h) - f(x-h)) / 2h, ...) per axis, in the density's own space. The batch form
 * evaluates the six neighbours of every point through one eval_n per batch and does the
 * same arithmetic, so it gives the scalar form's values bit for bit (eval_n equals eval
 * bit for bit by the density contract).
 */
#include "nimbus/density.h"

#define BATCH NB_DENSITY_BATCH

static double difference(double plus, double minus, double h)
{
	return (plus - minus) / (2.0 * h);
}

void nb_density_gradient(const struct nb_density *d, double x, double y, double z, double h,
			 double g[3])
{
	g[0] = difference(nb_density_eval(d, x + h, y, z), nb_density_eval(d, x - h, y, z), h);
	g[1] = difference(nb_density_eval(d, x, y + h, z), nb_density_eval(d, x, y - h, z), h);
	g[2] = difference(nb_density_eval(d, x, y, z + h), nb_density_eval(d, x, y, z - h), h);
}

/* m <= BATCH points: the six neighbours laid out axis by axis, +h then -h. */
static void gradient_batch(const struct nb_density *d, size_t m, const double *x,
			   const double *y, const double *z, double h, double *g)
{
	double px[6 * BATCH], py[6 * BATCH], pz[6 * BATCH], f[6 * BATCH];
	for (int k = 0; k < 6; k++) {
		const int axis = k / 2;
		const double s = k % 2 ? -h : h;
		for (size_t j = 0; j < m; j++) {
			size_t i = (size_t)k * m + j;
			px[i] = axis == 0 ? x[j] + s : x[j];
			py[i] = axis == 1 ? y[j] + s : y[j];
			pz[i] = axis == 2 ? z[j] + s : z[j];
		}
	}
	nb_density_eval_n(d, 6 * m, px, py, pz, f);
	for (int axis = 0; axis < 3; axis++) {
		const double *plus = f + (size_t)(2 * axis) * m, *minus = plus + m;
		for (size_t j = 0; j < m; j++)
			g[3 * j + (size_t)axis] = difference(plus[j], minus[j], h);
	}
}

void nb_density_gradient_n(const struct nb_density *d, size_t n, const double *x,
			   const double *y, const double *z, double h, double *g)
{
	for (size_t off = 0; off < n; off += BATCH) {
		size_t m = n - off < BATCH ? n - off : BATCH;
		gradient_batch(d, m, x + off, y + off, z + off, h, g + 3 * off);
	}
}
