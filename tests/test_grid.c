/* test_grid.c: volume data sets (grid.c): df3 round trips and errors, POV-Ray's three
 * interpolations at points worked out by hand, filters on known grids, bounds. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nimbus/density.h"
#include "tap.h"

static uint64_t rng_state = 0x9e1d5u;

static double uniform(void)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	z ^= z >> 31;
	return (double)(z >> 11) * 0x1.0p-53;
}

static char dir[256];

/* Writes a df3 file: header nx ny nz, then raw[i] in `bytes` bytes big-endian, plus `extra`
 * garbage bytes (negative: cut that many). */
static const char *write_df3(const char *name, int nx, int ny, int nz, int bytes,
			     const uint32_t *raw, long extra)
{
	static char path[512];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	size_t count = (size_t)nx * ny * nz, len = 6 + count * (size_t)bytes;
	unsigned char *buf = calloc(1, len + (extra > 0 ? (size_t)extra : 0));
	buf[0] = (unsigned char)(nx >> 8), buf[1] = (unsigned char)nx;
	buf[2] = (unsigned char)(ny >> 8), buf[3] = (unsigned char)ny;
	buf[4] = (unsigned char)(nz >> 8), buf[5] = (unsigned char)nz;
	for (size_t i = 0; i < count; i++)
		for (int b = 0; b < bytes; b++)
			buf[6 + i * bytes + b] = (unsigned char)(raw[i] >> (8 * (bytes - 1 - b)));
	FILE *f = fopen(path, "wb");
	fwrite(buf, 1, (size_t)((long)len + extra), f);
	fclose(f);
	free(buf);
	return path;
}

static void test_df3(void)
{
	struct nb_density_pool *pool = nb_density_pool_new();
	struct nb_error err;
	enum { NX = 4, NY = 3, NZ = 5, N = NX * NY * NZ };
	uint32_t raw[N];
	static const int bytes[3] = {1, 2, 4};
	for (int b = 0; b < 3; b++) {
		double full = bytes[b] == 4 ? 4294967295.0 : (double)((1u << (8 * bytes[b])) - 1);
		for (int i = 0; i < N; i++)
			raw[i] = (uint32_t)floor(uniform() * full);
		raw[7] = (uint32_t)full; /* the largest value reads as 1 */
		char name[32];
		snprintf(name, sizeof name, "rt%d.df3", 8 * bytes[b]);
		const char *path = write_df3(name, NX, NY, NZ, bytes[b], raw, 0);
		struct nb_grid *g = NULL;
		int st = nb_grid_read_df3(pool, path, &g, &err);
		int nx = 0, ny = 0, nz = 0, bits = 0;
		if (g)
			nb_grid_size(g, &nx, &ny, &nz, &bits);
		tap_ok(st == NB_OK && nx == NX && ny == NY && nz == NZ && bits == 8 * bytes[b],
		       "df3 %d-bit: read %dx%dx%d, %d bits", 8 * bytes[b], nx, ny, nz, bits);
		int ok = g != NULL;
		for (int k = 0; k < NZ && g; k++)
			for (int j = 0; j < NY; j++)
				for (int i = 0; i < NX; i++)
					if (nb_grid_voxel(g, i, j, k) != raw[(k * NY + j) * NX + i] / full)
						ok = 0;
		tap_ok(ok, "df3 %d-bit: every voxel is raw / (2^bits - 1)", 8 * bytes[b]);
		tap_ok(g && nb_grid_voxel(g, 7 - NX, 1 - NY, NZ) == 1.0 && nb_grid_voxel(g, 3, 1, 0) == 1.0,
		       "df3 %d-bit: full scale is 1, indices cyclic", 8 * bytes[b]);
	}
	/* errors */
	struct nb_grid *g = NULL;
	const char *path = write_df3("odd.df3", NX, NY, NZ, 1, raw, N * 2); /* 3 bytes per voxel */
	int st = nb_grid_read_df3(pool, path, &g, &err);
	tap_ok(st == NB_ERR_FORMAT && g == NULL && strstr(err.message, "odd.df3") &&
		       strstr(err.message, "4x3x5") && strstr(err.message, "186"),
	       "size mismatch: NB_ERR_FORMAT naming file, sizes and length (%s)", err.message);
	path = write_df3("cut.df3", NX, NY, NZ, 2, raw, -1);
	st = nb_grid_read_df3(pool, path, &g, &err);
	tap_ok(st == NB_ERR_FORMAT && strstr(err.message, "125"), "one byte short: NB_ERR_FORMAT (%s)",
	       err.message);
	path = write_df3("short.df3", NX, NY, NZ, 1, raw, -(6 + N - 4));
	st = nb_grid_read_df3(pool, path, &g, &err);
	tap_ok(st == NB_ERR_FORMAT && strstr(err.message, "header"), "4-byte file: NB_ERR_FORMAT (%s)",
	       err.message);
	path = write_df3("zero.df3", 0, 3, 5, 1, raw, 0);
	st = nb_grid_read_df3(pool, path, &g, &err);
	tap_ok(st == NB_ERR_FORMAT && strstr(err.message, "zero"), "zero size: NB_ERR_FORMAT (%s)",
	       err.message);
	st = nb_grid_read_df3(pool, "/nonexistent/x.df3", &g, &err);
	tap_ok(st == NB_ERR_IO && strstr(err.message, "/nonexistent/x.df3"), "missing file: NB_ERR_IO");
	uint8_t one = 1;
	tap_ok(nb_grid_from_data(pool, 1, 1, 1, 12, &one, &g, &err) == NB_ERR_INVALID,
	       "from_data refuses 12 bits");
	tap_ok(nb_grid_from_data(pool, 0, 1, 1, 8, &one, &g, &err) == NB_ERR_INVALID,
	       "from_data refuses size 0");
	nb_density_pool_free(pool);
}

static const struct nb_grid *grid8(struct nb_density_pool *pool, int nx, int ny, int nz,
				   const uint8_t *v)
{
	struct nb_grid *g = NULL;
	struct nb_error err;
	nb_grid_from_data(pool, nx, ny, nz, 8, v, &g, &err);
	return g;
}

static void test_interpolation(void)
{
	struct nb_density_pool *pool = nb_density_pool_new();
	/* a row of 4: 0.2 0.4 0.6 1.0 (in 255ths: 51 102 153 255) */
	static const uint8_t row[4] = {51, 102, 153, 255};
	const struct nb_grid *g = grid8(pool, 4, 1, 1, row);
	const struct nb_density *d0 = nb_density_grid(pool, g, 0);
	const struct nb_density *d1 = nb_density_grid(pool, g, 1);
	const struct nb_density *d2 = nb_density_grid(pool, g, 2);
	tap_near(nb_density_eval(d0, 0.3, 0.5, 0.5), 0.4, 1e-15, "nearest: x = 0.3 is voxel 1");
	tap_near(nb_density_eval(d0, 0.0, 0.0, 0.0), 0.2, 1e-15, "nearest: the origin is voxel 0");
	tap_near(nb_density_eval(d0, 0.99, 0.5, 0.5), 1.0, 1e-15, "nearest: x = 0.99 is voxel 3");
	tap_near(nb_density_eval(d0, 1.0, 0.5, 0.5), 0.0, 0, "nearest: x = 1.0 is outside");
	tap_near(nb_density_eval(d0, -1e-9, 0.5, 0.5), 0.0, 0, "nearest: x < 0 is outside");
	tap_near(nb_density_eval(d0, 0.5, 0.5, 1.0), 0.0, 0, "nearest: z = 1.0 is outside");
	tap_near(nb_density_eval(d1, 0.25, 0.5, 0.5), 0.4, 1e-15, "trilinear: x = 1/4 sits on voxel 1");
	tap_near(nb_density_eval(d1, 0.375, 0.7, 0.1), 0.5, 1e-15, "trilinear: halfway 1..2 = 0.5");
	tap_near(nb_density_eval(d1, 0.99, 0.5, 0.5), 0.04 * 1.0 + 0.96 * 0.2, 1e-12,
		 "trilinear: x = 0.99 mixes voxel 3 (4%) with voxel 0 (96%)");
	tap_near(nb_density_eval(d2, 0.25, 0.5, 0.5), 0.4, 1e-7, "tricubic: on voxel 1");
	/* t = 1/2 between voxels 1 and 2: (-f0 + 9 f1 + 9 f2 - f3) / 16 */
	tap_near(nb_density_eval(d2, 0.375, 0.3, 0.6), (-0.2 + 9 * 0.4 + 9 * 0.6 - 1.0) / 16, 1e-7,
		 "tricubic: halfway 1..2 = (-f0 + 9f1 + 9f2 - f3)/16");
	/* at x = 0.99: i = 3, t = 0.96, stencil voxels 2 3 0 1 (cyclic) */
	double t = 0.96, f0 = 0.6, f1 = 1.0, f2 = 0.2, f3 = 0.4;
	double cr = f1 + t * (f2 - f0) / 2 + t * t * (f0 - 2.5 * f1 + 2 * f2 - 0.5 * f3) +
		    t * t * t * (-0.5 * f0 + 1.5 * f1 - 1.5 * f2 + 0.5 * f3);
	tap_near(nb_density_eval(d2, 0.99, 0.5, 0.5), cr, 2e-7, "tricubic: x = 0.99 wraps (voxels 2 3 0 1)");
	/* POV-Ray's unsigned index: below voxel 0 of a row of 5 it reads (2^64 - 1) % 5 = 0,
	 * voxel 0 itself, not voxel 4 */
	static const uint8_t row5[5] = {51, 102, 153, 204, 255};
	const struct nb_density *d5 = nb_density_grid(pool, grid8(pool, 5, 1, 1, row5), 2);
	tap_near(nb_density_eval(d5, 0.1, 0.5, 0.5), (-0.2 + 9 * 0.2 + 9 * 0.4 - 0.6) / 16, 1e-7,
		 "tricubic below voxel 0 of 5: POV-Ray reads voxel 0 ((size_t)-1 %% 5)");
	static const uint8_t row4b[4] = {51, 102, 153, 255};
	const struct nb_density *d4 = nb_density_grid(pool, grid8(pool, 4, 1, 1, row4b), 2);
	tap_near(nb_density_eval(d4, 0.125, 0.5, 0.5), (-1.0 + 9 * 0.2 + 9 * 0.4 - 0.6) / 16, 1e-7,
		 "tricubic below voxel 0 of 4: voxel 3 ((size_t)-1 %% 4)");
	static const uint8_t dip[4] = {255, 0, 0, 255};
	const struct nb_density *dd = nb_density_grid(pool, grid8(pool, 4, 1, 1, dip), 2);
	tap_near(nb_density_eval(dd, 0.375, 0.5, 0.5), 0.0, 0,
		 "tricubic: undershoot (-0.125) clamped to 0");
	tap_near(nb_density_eval(nb_density_grid(pool, g, 12), 0.375, 0.3, 0.6),
		 nb_density_eval(d2, 0.375, 0.3, 0.6), 0, "interpolate 12 = 2 (taken mod 10)");
	tap_near(nb_density_eval(nb_density_grid(pool, g, 11), 0.99, 0.5, 0.5),
		 nb_density_eval(d1, 0.99, 0.5, 0.5), 0, "interpolate 11 = 1");

	/* 3D trilinear on a 2x2x2 grid: at (1/4, 1/4, 1/4) u = v = w = 1/2 between voxel 0 and
	 * voxel 1; at (3/4, ...) between voxel 1 and voxel 0 (wrapped): the mean either way */
	static const uint8_t cube[8] = {0, 10, 20, 30, 40, 50, 60, 70};
	const struct nb_density *c1 = nb_density_grid(pool, grid8(pool, 2, 2, 2, cube), 1);
	tap_near(nb_density_eval(c1, 0.25, 0.25, 0.25), 35.0 / 255, 1e-15, "trilinear 3D: mean of 8");
	tap_near(nb_density_eval(c1, 0.75, 0.75, 0.75), 35.0 / 255, 1e-15, "trilinear 3D: wrapped mean");
	tap_near(nb_density_eval(c1, 0.5, 0.0, 0.25), (50.0 + 10.0) / 2 / 255, 1e-15,
		 "trilinear 3D: on voxel (1,0,.) halfway in z");
	nb_density_pool_free(pool);
}

static void test_filters(void)
{
	struct nb_density_pool *pool = nb_density_pool_new();
	struct nb_error err;
	enum { S = 7 };
	uint8_t hot[S * S * S] = {0};
	hot[(3 * S + 3) * S + 3] = 255;
	const struct nb_grid *g = grid8(pool, S, S, S, hot);
	struct nb_grid *f = NULL;
	int st = nb_grid_filter(pool, g, NB_GRID_MEAN, 1, &f, &err);
	int ok = st == NB_OK;
	for (int k = 0; k < S && f; k++)
		for (int j = 0; j < S; j++)
			for (int i = 0; i < S; i++) {
				int in = abs(i - 3) <= 1 && abs(j - 3) <= 1 && abs(k - 3) <= 1;
				/* 255 / 27 = 9.44 rounds to 9 in 8 bits */
				if (nb_grid_voxel(f, i, j, k) != (in ? 9.0 / 255 : 0.0))
					ok = 0;
			}
	tap_ok(ok, "mean width 1 of a hot voxel: 9/255 over its 3x3x3, 0 elsewhere");

	/* Gaussian on a 32-bit 21^3 grid: the sum is preserved away from the edges */
	enum { G = 21 };
	static uint32_t hot32[G * G * G];
	hot32[(10 * G + 10) * G + 10] = 4294967295u;
	struct nb_grid *g32 = NULL;
	nb_grid_from_data(pool, G, G, G, 32, hot32, &g32, &err);
	st = nb_grid_filter(pool, g32, NB_GRID_GAUSSIAN, 1.5, &f, &err);
	double sum = 0.0, centre = 0.0, side = 0.0;
	for (int k = 0; k < G && st == NB_OK; k++)
		for (int j = 0; j < G; j++)
			for (int i = 0; i < G; i++)
				sum += nb_grid_voxel(f, i, j, k);
	if (st == NB_OK) {
		centre = nb_grid_voxel(f, 10, 10, 10);
		side = nb_grid_voxel(f, 11, 10, 10);
	}
	tap_near(sum, 1.0, 1e-6, "gaussian sigma 1.5: the sum stays 1");
	tap_near(side / centre, exp(-1.0 / (2 * 1.5 * 1.5)), 1e-6, "gaussian: neighbour / centre = e^(-1/2s^2)");
	st = nb_grid_filter(pool, g32, NB_GRID_GAUSSIAN, 0.0, &f, &err);
	tap_ok(st == NB_ERR_INVALID, "gaussian sigma 0 refused");

	uint16_t flat[5 * 4 * 3];
	for (int i = 0; i < 60; i++)
		flat[i] = 31000;
	struct nb_grid *g16 = NULL;
	nb_grid_from_data(pool, 5, 4, 3, 16, flat, &g16, &err);
	st = nb_grid_filter(pool, g16, NB_GRID_LAPLACE, 0.7, &f, &err);
	ok = st == NB_OK;
	for (int i = 0; i < 60 && ok; i++)
		if (nb_grid_voxel(f, i % 5, i / 5 % 4, i / 20) != 31000.0 / 65535)
			ok = 0;
	tap_ok(ok, "laplace of a constant grid: unchanged");
	uint8_t mid[S * S * S] = {0};
	mid[(3 * S + 3) * S + 3] = 100;
	st = nb_grid_filter(pool, grid8(pool, S, S, S, mid), NB_GRID_LAPLACE, 0.1, &f, &err);
	tap_near(nb_grid_voxel(f, 3, 3, 3), floor(100 * 1.6 + 0.5) / 255, 1e-15,
		 "laplace 0.1 of a lone voxel v: v + 0.6 v");
	tap_near(nb_grid_voxel(f, 4, 3, 3), 0.0, 0, "laplace: its neighbours go below 0, clamped");
	nb_density_pool_free(pool);
}

static void check_bounds(const struct nb_density *d, int boxes, double size, const char *what)
{
	int ok = 1;
	double x[300], y[300], z[300], t[300];
	for (int b = 0; b < boxes; b++) {
		double lo[3], hi[3], vmin, vmax;
		for (int a = 0; a < 3; a++) {
			lo[a] = -0.2 + 1.3 * uniform();
			hi[a] = lo[a] + size * uniform();
		}
		nb_density_bounds(d, lo, hi, &vmin, &vmax);
		for (int i = 0; i < 300; i++) {
			x[i] = lo[0] + (hi[0] - lo[0]) * uniform();
			y[i] = lo[1] + (hi[1] - lo[1]) * uniform();
			z[i] = lo[2] + (hi[2] - lo[2]) * uniform();
		}
		nb_density_eval_n(d, 300, x, y, z, t);
		for (int i = 0; i < 300; i++)
			if (!(t[i] >= vmin && t[i] <= vmax)) {
				if (ok)
					printf("# %.9g outside [%.9g, %.9g]\n", t[i], vmin, vmax);
				ok = 0;
			}
		for (int i = 0; i < 300; i++) {
			double v = nb_density_eval(d, x[i], y[i], z[i]);
			if (memcmp(&v, &t[i], sizeof v))
				ok = 0;
		}
	}
	tap_ok(ok, "%s: bounds hold and eval_n == eval on %d boxes", what, boxes);
}

static void test_bounds(void)
{
	struct nb_density_pool *pool = nb_density_pool_new();
	struct nb_error err;
	enum { B = 40 };
	static uint16_t v[B * B * B];
	for (int i = 0; i < B * B * B; i++) /* smooth blobs plus noise, so bricks differ */
		v[i] = (uint16_t)(65535 * (0.5 + 0.3 * sin(0.3 * (i % B)) * cos(0.2 * (i / B % B)) +
					   0.2 * (uniform() - 0.5) * ((i / (B * B)) % 3 == 0)));
	struct nb_grid *g = NULL;
	nb_grid_from_data(pool, B, B, B, 16, v, &g, &err);
	for (int m = 0; m < 3; m++) {
		char what[64];
		const struct nb_density *d = nb_density_grid(pool, g, m);
		snprintf(what, sizeof what, "40^3 16-bit, interpolate %d, small boxes", m);
		check_bounds(d, 200, 0.1, what);
		snprintf(what, sizeof what, "40^3 16-bit, interpolate %d, large boxes (bricks)", m);
		check_bounds(d, 100, 0.8, what);
	}
	const struct nb_density *d0 = nb_density_grid(pool, g, 0);
	double lo[3] = {0.101, 0.201, 0.301}, hi[3] = {0.102, 0.202, 0.302}, vmin, vmax;
	nb_density_bounds(d0, lo, hi, &vmin, &vmax);
	double want = nb_grid_voxel(g, 4, 8, 12);
	tap_ok(vmin == want && vmax == want, "nearest: a box inside one voxel gives its value exactly");
	double olo[3] = {1.5, 0, 0}, ohi[3] = {2, 1, 1};
	nb_density_bounds(d0, olo, ohi, &vmin, &vmax);
	tap_ok(vmin == 0.0 && vmax == 0.0, "a box outside the unit cube: [0, 0]");

	/* The tricubic overshoot bound: on a 4^3 grid that is 1 where an even number of the
	 * indices are outer (0 or 3), 0 elsewhere, the value at t = 1/2 on every axis is
	 * 8 ((9/16)^3 + 3 (9/16)(1/16)^2) = 1.4765625: more than 1.25 max, within the bound. */
	uint8_t w[64];
	for (int k = 0; k < 4; k++)
		for (int j = 0; j < 4; j++)
			for (int i = 0; i < 4; i++) {
				int outer = (i == 0 || i == 3) + (j == 0 || j == 3) + (k == 0 || k == 3);
				w[(k * 4 + j) * 4 + i] = outer % 2 == 0 ? 255 : 0;
			}
	const struct nb_density *d2 = nb_density_grid(pool, grid8(pool, 4, 4, 4, w), 2);
	double p = 0.375, val = nb_density_eval(d2, p, p, p);
	double blo[3] = {p, p, p}, bhi[3] = {p, p, p};
	nb_density_bounds(d2, blo, bhi, &vmin, &vmax);
	tap_near(val, 1.4765625, 1e-6, "tricubic worst case overshoot: 1.4765625");
	tap_ok(val > 1.25 && vmax >= val && vmax < 1.4766 + 1e-4,
	       "its bound %.9g holds it (1.25 max would not)", vmax);
	check_bounds(d2, 200, 0.5, "tricubic worst-case grid");
	nb_density_pool_free(pool);
}

/* ---- the interpolations against a plain scalar reference ---- */

/* POV-Ray's Catmull-Rom, written as grid.c's comments describe it. */
static float ref_cr(float t, float f0, float f1, float f2, float f3)
{
	float m1 = (float)((f2 - f0) * 0.5), m2 = (float)((f3 - f1) * 0.5);
	float c3 = (float)(2.0 * (f1 - f2) + m1 + m2);
	float c2 = (float)(-3.0 * (f1 - f2) - 2.0 * m1 - m2);
	return ((c3 * t + c2) * t + m1) * t + f1;
}

/* The stencil index i of an axis of n voxels, in size_t as POV-Ray has it. */
static int ref_cyc(int i, int n)
{
	return (int)((size_t)(ptrdiff_t)i % (size_t)n);
}

/* The density at (x, y, z), computed the straightforward way from nb_grid_voxel. */
static double ref_value(const struct nb_grid *g, int mode, double x, double y, double z)
{
	if (!(x >= 0.0 && x < 1.0 && y >= 0.0 && y < 1.0 && z >= 0.0 && z < 1.0))
		return 0.0;
	int nx, ny, nz;
	nb_grid_size(g, &nx, &ny, &nz, NULL);
	if (mode == 0) {
		int i = (int)(x * nx), j = (int)(y * ny), k = (int)(z * nz);
		return i >= nx || j >= ny || k >= nz ? 0.0 : nb_grid_voxel(g, i, j, k);
	}
	double u = x * nx, v = y * ny, w = z * nz;
	int i = (int)u, j = (int)v, k = (int)w;
	i = i >= nx ? nx - 1 : i, j = j >= ny ? ny - 1 : j, k = k >= nz ? nz - 1 : k;
	u -= floor(u), v -= floor(v), w -= floor(w);
	if (mode == 1) {
		int i2 = (i + 1) % nx, j2 = (j + 1) % ny, k2 = (k + 1) % nz;
		double ui = 1.0 - u, vi = 1.0 - v;
		double a = (nb_grid_voxel(g, i, j, k) * ui + nb_grid_voxel(g, i2, j, k) * u) * vi +
			   (nb_grid_voxel(g, i, j2, k) * ui + nb_grid_voxel(g, i2, j2, k) * u) * v;
		double b = (nb_grid_voxel(g, i, j, k2) * ui + nb_grid_voxel(g, i2, j, k2) * u) * vi +
			   (nb_grid_voxel(g, i, j2, k2) * ui + nb_grid_voxel(g, i2, j2, k2) * u) * v;
		return a * (1.0 - w) + b * w;
	}
	float fz[4][4], fy[4];
	for (int a = 0; a < 4; a++)
		for (int b = 0; b < 4; b++) {
			int xi = ref_cyc(i + a - 1, nx), yj = ref_cyc(j + b - 1, ny);
			float f[4];
			for (int c = 0; c < 4; c++)
				f[c] = (float)nb_grid_voxel(g, xi, yj, ref_cyc(k + c - 1, nz));
			fz[a][b] = ref_cr((float)w, f[0], f[1], f[2], f[3]);
		}
	for (int a = 0; a < 4; a++)
		fy[a] = ref_cr((float)v, fz[a][0], fz[a][1], fz[a][2], fz[a][3]);
	double d = ref_cr((float)u, fy[0], fy[1], fy[2], fy[3]);
	return d < 0.0 ? 0.0 : d;
}

/* A coordinate in cell c of n, with the fraction 0, an ulp above, random, or just below 1
 * (or, rarely, just outside [0, 1)). */
static double cell_point(int c, int n)
{
	double r = uniform();
	double f = r < 0.1 ? 0.0 : r < 0.15 ? 1e-12 : r < 0.2 ? 1.0 - 1e-12 : uniform();
	double x = (c + f) / n;
	if (r > 0.995)
		x = r > 0.9975 ? -1e-17 : 1.0;
	return x < 1.0 || r > 0.995 ? x : nextafter(1.0, 0.0);
}

/* A cell index of an axis of n: the first two, the last three, or any. */
static int pick_cell(int n)
{
	int r = (int)(uniform() * 6);
	int c = r == 0 ? 0 : r == 1 ? 1 : r == 2 ? n - 3 : r == 3 ? n - 2 : r == 4 ? n - 1
										 : (int)(uniform() * n);
	return c < 0 ? 0 : c >= n ? n - 1 : c;
}

/* Every mode and precision, on grids with and without interior cells: eval and eval_n give
 * the reference's bits at points in cells next to every face, edge and corner and inside. */
static void test_reference(void)
{
	static const int sizes[][3] = {{9, 7, 6}, {4, 3, 5}, {3, 4, 2}, {1, 5, 8}, {2, 2, 7},
				       {12, 4, 4}, {5, 6, 1}, {20, 17, 11}};
	enum { POINTS = 4000 };
	static double x[POINTS], y[POINTS], z[POINTS], t[POINTS];
	struct nb_density_pool *pool = nb_density_pool_new();
	struct nb_error err;
	for (int bits = 8; bits <= 32; bits *= 2) {
		int bad[3] = {0, 0, 0}, count = 0;
		for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
			int nx = sizes[s][0], ny = sizes[s][1], nz = sizes[s][2], n = nx * ny * nz;
			uint32_t *v32 = malloc((size_t)n * 4);
			uint16_t *v16 = malloc((size_t)n * 2);
			uint8_t *v8 = malloc((size_t)n);
			for (int i = 0; i < n; i++) {
				double r = uniform();
				/* zero and full scale often, for the clamp below 0 and the largest values */
				v32[i] = r < 0.1 ? 0 : r < 0.2 ? 0xffffffffu : (uint32_t)(uniform() * 4294967295.0);
				v16[i] = (uint16_t)(v32[i] >> 16);
				v8[i] = (uint8_t)(v32[i] >> 24);
			}
			const void *data = bits == 8 ? (const void *)v8 : bits == 16 ? (const void *)v16
										   : (const void *)v32;
			struct nb_grid *g = NULL;
			nb_grid_from_data(pool, nx, ny, nz, bits, data, &g, &err);
			free(v32), free(v16), free(v8);
			for (int i = 0; i < POINTS; i++) {
				x[i] = cell_point(pick_cell(nx), nx);
				y[i] = cell_point(pick_cell(ny), ny);
				z[i] = cell_point(pick_cell(nz), nz);
			}
			for (int m = 0; m < 3; m++) {
				const struct nb_density *d = nb_density_grid(pool, g, m);
				nb_density_eval_n(d, POINTS, x, y, z, t);
				for (int i = 0; i < POINTS; i++) {
					double want = ref_value(g, m, x[i], y[i], z[i]);
					double one = nb_density_eval(d, x[i], y[i], z[i]);
					if (memcmp(&want, &t[i], sizeof want) || memcmp(&want, &one, sizeof want)) {
						if (!bad[m])
							printf("# %d-bit %dx%dx%d mode %d at (%.17g, %.17g, %.17g): "
							       "%.9g, want %.9g\n", bits, nx, ny, nz, m, x[i], y[i],
							       z[i], t[i], want);
						bad[m]++;
					}
				}
			}
			count += POINTS;
		}
		for (int m = 0; m < 3; m++)
			tap_ok(!bad[m], "%d-bit, interpolate %d: %d points in border and inner cells of "
			       "8 grids, the reference's bits (%d differ)", bits, m, count, bad[m]);
	}
	nb_density_pool_free(pool);
}

/* On a voxel every Catmull-Rom pass returns f1, so the tricubic value there is the voxel
 * rounded to float: at inner voxels holding every 8-bit and every 16-bit value, that checks
 * the voxel-to-float conversion of the inner fast path for each value. Sizes are powers of
 * two so voxel coordinates are exact. */
static void test_voxel_values(void)
{
	struct nb_density_pool *pool = nb_density_pool_new();
	struct nb_error err;
	for (int bits = 8; bits <= 16; bits += 8) {
		int nx = bits == 8 ? 128 : 256, ny = bits == 8 ? 8 : 32, nz = bits == 8 ? 8 : 16;
		size_t n = (size_t)nx * ny * nz;
		uint16_t *v16 = malloc(n * 2);
		uint8_t *v8 = malloc(n);
		unsigned next = 0;
		for (int k = 0; k < nz; k++)
			for (int j = 0; j < ny; j++)
				for (int i = 0; i < nx; i++) {
					size_t q = ((size_t)k * ny + j) * nx + i;
					int inner = i >= 1 && i + 2 < nx && j >= 1 && j + 2 < ny && k >= 1 &&
						    k + 2 < nz;
					unsigned r = inner ? next++ : (unsigned)(uniform() * 65536);
					v16[q] = (uint16_t)r;
					v8[q] = (uint8_t)r;
				}
		struct nb_grid *g = NULL;
		nb_grid_from_data(pool, nx, ny, nz, bits, bits == 8 ? (void *)v8 : (void *)v16, &g, &err);
		free(v16), free(v8);
		const struct nb_density *d = nb_density_grid(pool, g, 2);
		int bad = 0;
		for (int k = 1; k + 2 < nz; k++)
			for (int j = 1; j + 2 < ny; j++)
				for (int i = 1; i + 2 < nx; i++) {
					double got = nb_density_eval(d, (double)i / nx, (double)j / ny,
								     (double)k / nz);
					double want = (double)(float)nb_grid_voxel(g, i, j, k);
					if (got != want && bad++ == 0)
						printf("# voxel %d %d %d: %.9g, want %.9g\n", i, j, k, got, want);
				}
		tap_ok(!bad && next >= (1u << bits), "%d-bit, interpolate 2: on each of %u inner voxels "
		       "(every raw value) the value is the voxel as float (%d differ)", bits, next, bad);
	}
	nb_density_pool_free(pool);
}

int main(void)
{
	const char *tmp = getenv("TMPDIR");
	snprintf(dir, sizeof dir, "%s/nb_test_grid_XXXXXX", tmp && *tmp ? tmp : "/tmp");
	if (!mkdtemp(dir)) {
		printf("1..0 # SKIP cannot make a temporary folder\n");
		return 0;
	}
	test_df3();
	test_interpolation();
	test_filters();
	test_bounds();
	test_reference();
	test_voxel_values();
	char cmd[300];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", dir);
	return tap_done();
}
