/* test_levoy: the density gradient (gradient.c) and Levoy's transfers (transfer_levoy.c)
 * against analytic answers: central differences of linear and emitter fields, the
 * isosurface tent and region-boundary ramps over fields of known gradient, Phong shading
 * of a planar field at known angles, RGB channels, composition inside GENERAL and MAPPED
 * transfers and media, and eval_n against eval bit for bit. */
#include <stdlib.h>
#include <string.h>

#include "nimbus/material.h"
#include "nimbus/transfer.h"
#include "tap.h"

#define NPTS 150 /* over two batches, the second partial */

static struct nb_density_pool *pool;

/* Custom leaves: the coordinates x, y and z. */
static double coord_eval(const struct nb_density *d, double x, double y, double z)
{
	const int axis = *(const int *)d->data;
	return axis == 0 ? x : axis == 1 ? y : z;
}

static void coord_eval_n(const struct nb_density *d, size_t n, const double *x, const double *y,
			 const double *z, double *out)
{
	for (size_t i = 0; i < n; i++)
		out[i] = coord_eval(d, x[i], y[i], z[i]);
}

static void coord_bounds(const struct nb_density *d, const double lo[3], const double hi[3],
			 double *vmin, double *vmax)
{
	const int axis = *(const int *)d->data;
	*vmin = lo[axis];
	*vmax = hi[axis];
}

static const struct nb_density_ops coord_ops = {coord_eval, coord_eval_n, coord_bounds, NULL};
static const int axes[3] = {0, 1, 2};

static const struct nb_density *coord(int axis)
{
	return nb_density_custom(pool, &coord_ops, &axes[axis]);
}

/* f = a.p + b through arithmetic nodes. */
static const struct nb_density *linear(const double a[3], double b)
{
	const struct nb_density *f = nb_density_constant(pool, b);
	for (int k = 0; k < 3; k++)
		f = nb_density_binary(pool, NB_DENSITY_ADD, f,
				      nb_density_binary(pool, NB_DENSITY_MULTIPLY,
							nb_density_constant(pool, a[k]), coord(k)));
	return f;
}

static double urand(double lo, double hi)
{
	return lo + (hi - lo) * ((double)rand() / RAND_MAX);
}

static double len3(const double v[3])
{
	return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

static void test_gradient_linear(void)
{
	const double a[3] = {2.0, -3.0, 0.5};
	const struct nb_density *f = linear(a, 0.25);
	double worst = 0.0;
	for (int i = 0; i < 200; i++) {
		double g[3], h = urand(1e-3, 0.5);
		nb_density_gradient(f, urand(-5, 5), urand(-5, 5), urand(-5, 5), h, g);
		for (int k = 0; k < 3; k++)
			worst = fmax(worst, fabs(g[k] - a[k]));
	}
	tap_ok(worst < 1e-11, "gradient of a linear field is exact at any step (worst %.3g)", worst);
}

static void test_gradient_emitter(void)
{
	const struct nb_emitter e = {.shape = NB_EMITTER_SPHERE, .center = {0.3, -0.2, 0.1},
				     .radius = {1.5, 0, 0}, .strength = 2.0};
	struct nb_error err;
	nb_error_clear(&err);
	const struct nb_density *f = nb_density_emitters(pool, &e, 1, &err);
	double worst = 0.0;
	for (int i = 0; i < 200; i++) {
		double p[3], d[3], g[3];
		for (int k = 0; k < 3; k++) {
			p[k] = urand(-1.5, 1.5);
			d[k] = p[k] - e.center[k];
		}
		double r2 = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / (1.5 * 1.5);
		if (r2 > 0.95)
			continue;
		nb_density_gradient(f, p[0], p[1], p[2], 1e-4, g);
		for (int k = 0; k < 3; k++) {
			/* d/dp of s (1 - r^2)^2 = -4 s (1 - r^2) (p - c) / R^2 */
			double exact = -4.0 * 2.0 * (1.0 - r2) * d[k] / (1.5 * 1.5);
			worst = fmax(worst, fabs(g[k] - exact));
		}
	}
	tap_ok(worst < 1e-7, "gradient of an emitter's falloff within 1e-7 of the exact one "
	       "(h = 1e-4, worst %.3g)", worst);
}

static void random_points(double *x, double *y, double *z, double lo, double hi)
{
	for (int i = 0; i < NPTS; i++) {
		x[i] = urand(lo, hi);
		y[i] = urand(lo, hi);
		z[i] = urand(lo, hi);
	}
}

static void test_gradient_batch(void)
{
	const struct nb_emitter e = {.shape = NB_EMITTER_SPHERE, .radius = {1, 0, 0}, .strength = 1};
	const struct nb_density *f = nb_density_emitters(pool, &e, 1, NULL);
	double x[NPTS], y[NPTS], z[NPTS], g[3 * NPTS];
	random_points(x, y, z, -1.2, 1.2);
	nb_density_gradient_n(f, NPTS, x, y, z, 0.01, g);
	int same = 1;
	for (int i = 0; i < NPTS; i++) {
		double one[3];
		nb_density_gradient(f, x[i], y[i], z[i], 0.01, one);
		same &= memcmp(one, g + 3 * i, sizeof one) == 0;
	}
	tap_ok(same, "nb_density_gradient_n equals nb_density_gradient bit for bit (%d points)",
	       NPTS);
}

static const float white[3] = {1, 1, 1};

static void test_isosurface(void)
{
	const double a[3] = {2.0, -3.0, 0.5}, la = len3(a);
	const double h = 0.5, r = 1.5, fv = 0.4, av = 0.8;
	const struct nb_density *f = linear(a, 0.25);
	const struct nb_transfer *tf = nb_transfer_isosurface(pool, f, h, fv, r, av, white, NULL);
	double worst = 0.0;
	int zero_out = 1;
	for (int i = 0; i <= 100; i++) {
		/* along the gradient: f - fv = t |a| for t over +-1.5 of the band r h */
		double t = (i - 50) / 50.0 * 1.5 * r * h;
		double p[3], rgb_v;
		float rgb[3];
		for (int k = 0; k < 3; k++)
			p[k] = 0.1 + t * a[k] / la;
		double v = nb_density_eval(f, p[0], p[1], p[2]);
		nb_transfer_eval(tf, v, p[0], p[1], p[2], rgb);
		rgb_v = rgb[0];
		double band = r * h * la, dist = fabs(fv - v);
		double want = dist <= band ? av * (1.0 - dist / band) : 0.0;
		if (dist > band * (1 + 1e-9))
			zero_out &= rgb_v == 0.0;
		worst = fmax(worst, fabs(rgb_v - want));
	}
	tap_ok(worst < 1e-6, "isosurface of a linear field: the tent a_v (1 - |f_v - f| / "
	       "(r h |grad f|)) (worst %.3g)", worst);
	tap_ok(zero_out, "isosurface: exactly 0 beyond r voxels of the iso-value");
	/* the peak, away from the point p: v = f_v exactly */
	float rgb[3];
	const float col[3] = {0.5f, 1.0f, 0.25f};
	const struct nb_transfer *tc = nb_transfer_isosurface(pool, f, h, fv, r, av, col, NULL);
	nb_transfer_eval(tc, fv, 3, 2, 1, rgb);
	tap_ok(rgb[0] == (float)(0.5 * av) && rgb[1] == (float)av && rgb[2] == (float)(0.25 * av),
	       "isosurface at f = f_v: colour times a_v");
	/* a constant field: |grad| = 0, opacity only at the value itself */
	const struct nb_transfer *tk =
		nb_transfer_isosurface(pool, nb_density_constant(pool, fv), h, fv, r, av, white, NULL);
	float at[3], off[3];
	nb_transfer_eval(tk, fv, 0, 0, 0, at);
	nb_transfer_eval(tk, fv + 1e-9, 0, 0, 0, off);
	tap_ok(at[0] == (float)av && off[0] == 0.0f, "isosurface where |grad f| = 0: a_v at "
	       "f = f_v, 0 elsewhere (%g, %g)", at[0], off[0]);
}

static void test_boundary(void)
{
	const double a[3] = {0.0, 0.0, 0.4}, h = 0.25;
	const double g = h * 0.4; /* per voxel */
	const struct nb_density *f = linear(a, 0.0);
	const struct nb_levoy_entry e[3] = {
		{0.2, 0.5, {1, 0, 0}}, {0.6, 1.0, {0, 1, 0}}, {1.0, 0.25, {0, 0, 1}}
	};
	const struct nb_transfer *tf = nb_transfer_boundary(pool, f, h, e, 3, NULL);
	static const double vs[] = {0.1, 0.2, 0.3, 0.6, 0.8, 1.0, 1.2};
	double worst = 0.0;
	for (size_t i = 0; i < sizeof vs / sizeof vs[0]; i++) {
		double v = vs[i], want[3] = {0, 0, 0};
		float rgb[3];
		for (int k = 0; k < 2; k++) {
			if (v >= e[k].value && v <= e[k + 1].value) {
				double t = (v - e[k].value) / (e[k + 1].value - e[k].value);
				double alpha = g * (e[k + 1].opacity * t + e[k].opacity * (1 - t));
				for (int c = 0; c < 3; c++)
					want[c] = alpha * (e[k + 1].rgb[c] * t + e[k].rgb[c] * (1 - t));
				break;
			}
		}
		nb_transfer_eval(tf, v, 1, 2, 3, rgb);
		for (int c = 0; c < 3; c++)
			worst = fmax(worst, fabs(rgb[c] - want[c]));
	}
	tap_ok(worst < 1e-7, "region boundaries: piecewise linear opacity and colour times "
	       "h |grad f| (worst %.3g)", worst);
	float mid[3];
	nb_transfer_eval(tf, 0.4, 0, 0, 0, mid); /* halfway 0.2..0.6: alpha 0.75 g */
	tap_near(mid[0] + mid[1], 0.75 * g, 1e-7, "region boundary halfway: opacity "
		 "(a_1 + a_2) / 2 times h |grad f|, colours half and half");
	float out[3];
	nb_transfer_eval(tf, 1.0000001, 0, 0, 0, out);
	tap_ok(out[0] == 0 && out[1] == 0 && out[2] == 0, "region boundary: 0 above f_N");
}

static const struct nb_transfer *shade(const struct nb_transfer *inner,
				       const struct nb_density *f, const double light[3])
{
	const struct nb_shade s = {.light = {light[0], light[1], light[2]}, .view = {0, 0, 1},
				   .ambient = 0.1, .diffuse = 0.6, .specular = 0.3,
				   .phong_size = 8};
	return nb_transfer_shade(pool, inner, f, 0.1, &s, NULL);
}

static void test_shade(void)
{
	/* f = -z: dense below, N = -grad / |grad| = +z, towards the viewer */
	const double a[3] = {0, 0, -1};
	const struct nb_density *f = linear(a, 0.0);
	const struct nb_transfer *inner = nb_transfer_constant(pool, white);
	float rgb[3];
	const double head[3] = {0, 0, 1};
	nb_transfer_eval(shade(inner, f, head), 0.5, 0.3, 0.2, 0.1, rgb);
	tap_near(rgb[0], 0.1 + 0.6 + 0.3, 1e-6, "shade lit head-on: k_a + k_d + k_s");
	const double s60[3] = {sin(M_PI / 3), 0, cos(M_PI / 3)};
	nb_transfer_eval(shade(inner, f, s60), 0.5, 0.3, 0.2, 0.1, rgb);
	tap_near(rgb[0], 0.1 + 0.6 * 0.5 + 0.3 * pow(cos(M_PI / 6), 8), 1e-6,
		 "shade lit at 60 degrees: k_a + k_d / 2 + k_s cos(30)^n");
	const double back[3] = {0, 0, -1};
	nb_transfer_eval(shade(inner, f, back), 0.5, 0.3, 0.2, 0.1, rgb);
	tap_near(rgb[0], 0.1 + 0.6, 1e-6, "shade lit from behind: two-sided |N.L|, no specular "
		 "(H = 0 when L = -V)");
	nb_transfer_eval(shade(inner, nb_density_constant(pool, 1), head), 0.5, 0, 0, 0, rgb);
	tap_near(rgb[0], 0.1, 1e-7, "shade where |grad f| = 0: ambient only");
	/* over a colour map: the map's colour at v, times the factor */
	const struct nb_transfer_entry ramp[2] = {{.value = 0, .rgb = {0, 0, 0}},
						  {.value = 1, .rgb = {1, 0.5f, 0.25f}}};
	const struct nb_transfer *cm = nb_transfer_new(pool, NB_TRANSFER_COLOR_MAP, ramp, 2, 0, NULL);
	nb_transfer_eval(shade(cm, f, head), 0.5, 0, 0, 0, rgb);
	tap_ok(fabs(rgb[0] - 0.5) < 1e-6 && fabs(rgb[1] - 0.25) < 1e-6 && fabs(rgb[2] - 0.125) < 1e-6,
	       "shade over a colour map: map colour times the factor (%g %g %g)", rgb[0], rgb[1],
	       rgb[2]);
}

static void test_channels(void)
{
	const double a[3] = {1, 0, 0}, b[3] = {0, 2, 0};
	const struct nb_density *d[3] = {linear(a, 0), linear(b, 0.5), nb_density_constant(pool, 0.125)};
	const struct nb_transfer *tf = nb_transfer_channels(pool, d, NULL);
	float rgb[3];
	nb_transfer_eval(tf, 123.0, 0.25, 0.5, 7, rgb);
	tap_ok(rgb[0] == 0.25f && rgb[1] == 1.5f && rgb[2] == 0.125f,
	       "channels: (d0, d1, d2) at the point, v unused (%g %g %g)", rgb[0], rgb[1], rgb[2]);
}

/* A MAPPED and a GENERAL transfer holding Levoy pairs, values checked against their
 * entries evaluated on their own. */
static void test_composition(void)
{
	const struct nb_emitter e = {.shape = NB_EMITTER_SPHERE, .radius = {1, 0, 0}, .strength = 1};
	const struct nb_density *f = nb_density_emitters(pool, &e, 1, NULL);
	const struct nb_transfer *iso = nb_transfer_isosurface(pool, f, 0.02, 0.5, 3, 1, white, NULL);
	const struct nb_levoy_entry be[2] = {{0.1, 1, {1, 0, 0}}, {0.9, 1, {0, 0, 1}}};
	const struct nb_transfer *bnd = nb_transfer_boundary(pool, f, 0.02, be, 2, NULL);
	const float grey[3] = {0.5f, 0.5f, 0.5f};
	struct nb_transfer_entry ge[2] = {
		{.value = 1, .pair = {f, iso}},
		{.value = 3, .pair = {NULL, nb_transfer_constant(pool, grey)}}
	};
	const struct nb_transfer *gen = nb_transfer_new(pool, NB_TRANSFER_GENERAL, ge, 2, 0, NULL);
	struct nb_transfer_entry me[2] = {{.value = 0, .pair = {f, iso}}, {.value = 1, .pair = {f, bnd}}};
	const struct nb_transfer *map = nb_transfer_new(pool, NB_TRANSFER_MAPPED, me, 2, 0, NULL);
	const double a[3] = {0.5, 0, 0};
	const struct nb_density *ramp = linear(a, 0.5); /* the MAPPED's value, 0..1 over x */
	double worst_g = 0, worst_m = 0;
	int lit = 0;
	for (int i = 0; i < 100; i++) {
		double x = urand(-1, 1), y = urand(-1, 1), z = urand(-0.2, 0.2);
		float c_iso[3], c_bnd[3], got[3];
		struct nb_density_rgb pi = {f, iso}, pb = {f, bnd}, pg = {f, gen}, pm = {ramp, map};
		nb_density_rgb_eval(&pi, x, y, z, c_iso);
		nb_density_rgb_eval(&pb, x, y, z, c_bnd);
		lit += c_iso[0] > 0.1f;
		nb_density_rgb_eval(&pg, x, y, z, got);
		for (int k = 0; k < 3; k++)
			worst_g = fmax(worst_g, fabs(got[k] - (c_iso[k] + 3 * grey[k]) / 4));
		double w = nb_density_eval(ramp, x, y, z);
		nb_density_rgb_eval(&pm, x, y, z, got);
		for (int k = 0; k < 3; k++)
			worst_m = fmax(worst_m, fabs(got[k] - (c_iso[k] * (1 - w) + c_bnd[k] * w)));
	}
	tap_ok(lit > 5 && worst_g < 1e-6, "an isosurface pair inside GENERAL (average): weighted "
	       "as any pair (%d points on the shell, worst %.3g)", lit, worst_g);
	tap_ok(worst_m < 1e-6, "isosurface and boundary pairs inside MAPPED: blended by the "
	       "parent's value (worst %.3g)", worst_m);
}

/* eval_n against eval bit for bit: every kind, shade over each, through RGB densities
 * and a prepared medium. */
static void test_batch(void)
{
	const struct nb_emitter e = {.shape = NB_EMITTER_SPHERE, .radius = {1, 0, 0}, .strength = 1};
	const struct nb_density *f = nb_density_emitters(pool, &e, 1, NULL);
	const struct nb_transfer *iso = nb_transfer_isosurface(pool, f, 0.05, 0.5, 2, 1, white, NULL);
	const struct nb_levoy_entry be[2] = {{0.1, 1, {1, 0, 0}}, {0.9, 0.5, {0, 0, 1}}};
	const struct nb_transfer *bnd = nb_transfer_boundary(pool, f, 0.05, be, 2, NULL);
	const struct nb_density *ch[3] = {f, nb_density_constant(pool, 0.3), f};
	const struct nb_transfer *chn = nb_transfer_channels(pool, ch, NULL);
	struct nb_transfer_entry me[2] = {{.value = 0, .pair = {f, iso}}, {.value = 1, .pair = {f, bnd}}};
	const struct nb_transfer *map = nb_transfer_new(pool, NB_TRANSFER_MAPPED, me, 2, 0, NULL);
	const double l[3] = {1, 2, -1};
	const struct nb_shade s = {.light = {1, 2, -1}, .view = {0, 0, -1}, .ambient = 0.2,
				   .diffuse = 0.7, .specular = 0.4, .phong_size = 20};
	const struct nb_transfer *kinds[] = {
		iso, bnd, chn, map, nb_transfer_shade(pool, iso, f, 0.05, &s, NULL),
		nb_transfer_shade(pool, bnd, f, 0.05, &s, NULL),
		nb_transfer_shade(pool, iso, f, 0.01, &s, NULL), /* its own gradient */
		nb_transfer_shade(pool, map, f, 0.05, &s, NULL), shade(NULL, f, l)
	};
	const int nk = (int)(sizeof kinds / sizeof kinds[0]);
	double x[NPTS], y[NPTS], z[NPTS];
	float one[3], many[3 * NPTS], med[3 * NPTS];
	random_points(x, y, z, -1.1, 1.1);
	int same = 1, same_med = 1, nonzero = 0;
	for (int k = 0; k < nk; k++) {
		struct nb_density_rgb pair = {f, kinds[k]};
		struct nb_medium m;
		nb_medium_init(&m, 3.7);
		m.densities = &pair;
		m.n_densities = 1;
		int ok = nb_medium_prepare(&m, NULL) == NB_OK;
		nb_density_rgb_eval_n(&pair, NPTS, x, y, z, many);
		nb_medium_density_n(&m, NPTS, x, y, z, med);
		nb_medium_release(&m);
		for (int i = 0; i < NPTS; i++) {
			nb_density_rgb_eval(&pair, x[i], y[i], z[i], one);
			same &= memcmp(one, many + 3 * i, sizeof one) == 0;
			same_med &= ok && memcmp(one, med + 3 * i, sizeof one) == 0;
			nonzero += one[0] != 0.0f || one[2] != 0.0f;
		}
	}
	tap_ok(same && nonzero > nk * NPTS / 10, "eval_n equals eval bit for bit: %d transfers "
	       "x %d points (%d non-zero)", nk, NPTS, nonzero);
	tap_ok(same_med, "a prepared medium's density equals the pair's eval bit for bit");
}

static void test_errors(void)
{
	const struct nb_density *f = nb_density_constant(pool, 1);
	struct nb_error err;
	nb_error_clear(&err);
	tap_ok(!nb_transfer_isosurface(pool, f, 0.1, 0.5, 0, 1, white, &err) &&
	       err.status == NB_ERR_INVALID && strstr(err.message, "width"),
	       "isosurface width 0 refused: %s", err.message);
	nb_error_clear(&err);
	tap_ok(!nb_transfer_isosurface(pool, f, -1, 0.5, 1, 1, white, &err) &&
	       strstr(err.message, "step"), "negative step refused: %s", err.message);
	const struct nb_levoy_entry bad[3] = {{0.2, 1, {1, 1, 1}}, {0.5, 1, {1, 1, 1}},
					      {0.5, 1, {1, 1, 1}}};
	nb_error_clear(&err);
	tap_ok(!nb_transfer_boundary(pool, f, 0.1, bad, 3, &err) && strstr(err.message, "entry 3"),
	       "boundary entries not increasing refused: %s", err.message);
	nb_error_clear(&err);
	tap_ok(!nb_transfer_boundary(pool, f, 0.1, bad, 1, &err), "one boundary entry refused: %s",
	       err.message);
	const struct nb_shade zero = {.view = {0, 0, 1}};
	nb_error_clear(&err);
	tap_ok(!nb_transfer_shade(pool, NULL, f, 0.1, &zero, &err), "zero light direction "
	       "refused: %s", err.message);
	const struct nb_density *none[3] = {f, NULL, f};
	tap_ok(!nb_transfer_channels(pool, none, NULL), "channels without three densities refused");
}

int main(void)
{
	srand(14);
	pool = nb_density_pool_new();
	test_gradient_linear();
	test_gradient_emitter();
	test_gradient_batch();
	test_isosurface();
	test_boundary();
	test_shade();
	test_channels();
	test_composition();
	test_batch();
	test_errors();
	nb_density_pool_free(pool);
	return tap_done();
}
