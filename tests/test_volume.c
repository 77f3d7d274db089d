/* test_volume.c: volumes (volume.c, volume_density.c, io/vdb.cpp): OpenVDB files written by
 * tests/mkvdb with known values - voxel centres, the three interpolations against fields
 * they reproduce exactly, world placement through an affine map, background, value types,
 * grids by name -, bounds at random points in random boxes, eval_n against eval, filters
 * against a direct computation, dense volumes, and the errors; the block table
 * (volume_table.c) against the tree, bit for bit. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nimbus/volume.h"
#include "tap.h"
#include "volume/volume_int.h"

static uint64_t rng_state = 0x5eedu;

static double uniform(void)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	z ^= z >> 31;
	return (double)(z >> 11) * 0x1.0p-53;
}

static char dir[256];

static const char *file(const char *name)
{
	static char path[4][512];
	static int n;
	char *p = path[n++ % 4];
	snprintf(p, 512, "%s/%s", dir, name);
	return p;
}

static struct nb_volume *read_vdb(struct nb_density_pool *pool, const char *name, const char *grid,
				  const struct nb_volume_filter *f, int nf)
{
	struct nb_volume_options opt = {.grid = grid, .filters = f, .n_filters = nf};
	struct nb_volume *v = NULL;
	struct nb_error err = {0};
	if (nb_volume_read_vdb(pool, file(name), &opt, &v, &err))
		printf("# %s: %s\n", name, err.message);
	return v;
}

static double lin(double i, double j, double k) { return 1 + i / 4 + j / 2 - k / 8; }

static void test_linear(struct nb_density_pool *pool)
{
	struct nb_volume *v = read_vdb(pool, "linear.vdb", NULL, NULL, 0);
	tap_ok(v != NULL, "linear.vdb reads");
	if (!v)
		return;
	struct nb_volume_info in;
	nb_volume_get_info(v, &in);
	tap_ok(in.type == NB_VOLUME_FLOAT && strcmp(in.name, "density") == 0 && in.active_voxels == 24 * 24 * 24,
	       "info: float grid 'density', 24^3 active voxels (%zu)", in.active_voxels);
	tap_ok(in.index_min[0] == -4 && in.index_max[2] == 19 && in.voxel_size[1] == 0.5 &&
		       in.m[3] == 1 && in.m[7] == 2 && in.m[11] == 3 && in.background == 0,
	       "info: index box, voxel size 0.5, offset (1, 2, 3), background 0");
	tap_near(in.value_min, lin(-4, -4, 19), 0, "info: value_min");
	tap_near(in.value_max, lin(19, 19, -4), 0, "info: value_max");
	tap_near(nb_volume_voxel(v, 3, -2, 7, 0), lin(3, -2, 7), 0, "voxel (3, -2, 7)");
	tap_near(nb_volume_voxel(v, 30, 0, 0, 0), 0, 0, "voxel outside the active ones: background");
	struct nb_density *d[3];
	for (int m = 0; m < 3; m++)
		d[m] = nb_density_volume(pool, v, m, 0);
	tap_near(nb_density_volume_step(d[1]), 0.5, 0, "volume step is the voxel size");
	tap_ok(nb_density_volume_of(d[2]) == v && d[0]->kind == NB_DENSITY_VOLUME, "volume_of, kind");
	/* voxel centres: world = 0.5 ijk + (1, 2, 3) */
	double worst[3] = {0};
	for (int n = 0; n < 2000; n++) {
		double i = -2 + 19 * uniform(), j = -2 + 19 * uniform(), k = -2 + 19 * uniform();
		double x = 0.5 * i + 1, y = 0.5 * j + 2, z = 0.5 * k + 3;
		double ri = floor(i + 0.5), rj = floor(j + 0.5), rk = floor(k + 0.5);
		/* the map rounds: compare nearest away from half-way points only */
		if (fabs(i - ri) < 0.49 && fabs(j - rj) < 0.49 && fabs(k - rk) < 0.49)
			worst[0] = fmax(worst[0], fabs(nb_density_eval(d[0], x, y, z) - lin(ri, rj, rk)));
		worst[1] = fmax(worst[1], fabs(nb_density_eval(d[1], x, y, z) - lin(i, j, k)));
		worst[2] = fmax(worst[2], fabs(nb_density_eval(d[2], x, y, z) - lin(i, j, k)));
	}
	tap_ok(worst[0] == 0, "nearest gives the voxel rounded to (err %g)", worst[0]);
	tap_ok(worst[1] < 1e-12, "trilinear reproduces a linear field (err %g)", worst[1]);
	tap_ok(worst[2] < 1e-12, "tricubic reproduces a linear field (err %g)", worst[2]);
	tap_near(nb_density_eval(d[1], 0.5 * 40 + 1, 2, 3), 0, 0, "background outside the data");
	tap_near(nb_density_eval(d[1], 0.5 * 19.5 + 1, 2, 3), lin(19, 0, 0) / 2, 1e-12,
		 "half a voxel beyond the edge: halfway to the background");
}

static void test_quadratic(struct nb_density_pool *pool)
{
	struct nb_volume *v = read_vdb(pool, "quad.vdb", NULL, NULL, 0);
	tap_ok(v != NULL, "quad.vdb reads");
	if (!v)
		return;
	struct nb_density *d = nb_density_volume(pool, v, 2, 0);
	struct nb_density *t = nb_density_volume(pool, v, 1, 0);
	double worst = 0, lin_err = 0;
	for (int n = 0; n < 1000; n++) {
		double x = -4 + 22 * uniform(), q = (x - 3) * (x - 3) / 4;
		worst = fmax(worst, fabs(nb_density_eval(d, x, 1, -2) - q));
		lin_err = fmax(lin_err, fabs(nb_density_eval(t, x, 1, -2) - q));
	}
	tap_ok(worst < 1e-12, "tricubic reproduces a quadratic along x (err %g)", worst);
	tap_ok(lin_err > 0.03, "trilinear does not (err %g): the test can tell", lin_err);
}

static const double affine_m[12] = {0.4, -0.6, 0.1, 10.0, 0.3, 0.8, -0.2, -5.0, 0.05, 0.1, 1.5, 3.0};

static void test_affine(struct nb_density_pool *pool)
{
	struct nb_volume *v = read_vdb(pool, "affine.vdb", NULL, NULL, 0);
	tap_ok(v != NULL, "affine.vdb reads");
	if (!v)
		return;
	struct nb_volume_info in;
	nb_volume_get_info(v, &in);
	double e = 0;
	for (int i = 0; i < 12; i++)
		e = fmax(e, fabs(in.m[i] - affine_m[i]));
	tap_ok(e < 1e-12, "the file's affine map comes through (err %g)", e);
	struct nb_density *d = nb_density_volume(pool, v, 0, 0);
	double ijk[3] = {2, 3, 4}, w[3];
	for (int r = 0; r < 3; r++)
		w[r] = affine_m[4 * r] * ijk[0] + affine_m[4 * r + 1] * ijk[1] + affine_m[4 * r + 2] * ijk[2] +
		       affine_m[4 * r + 3];
	tap_near(nb_density_eval(d, w[0], w[1], w[2]), 7, 0, "voxel (2, 3, 4) where the map puts it");
	/* one index step along i moves by the map's first column */
	tap_near(nb_density_eval(d, w[0] + affine_m[0], w[1] + affine_m[4], w[2] + affine_m[8]), 0, 0,
		 "voxel (3, 3, 4) is background");
	tap_near(nb_density_eval(d, w[0] + 0.4 * affine_m[2], w[1] + 0.4 * affine_m[6], w[2] + 0.4 * affine_m[10]),
		 7, 0, "0.4 of a step along k still rounds to the voxel");
	struct nb_density *t = nb_density_volume(pool, v, 1, 0);
	tap_near(nb_density_eval(t, w[0] + 0.25 * affine_m[1], w[1] + 0.25 * affine_m[5],
				 w[2] + 0.25 * affine_m[9]), 7 * 0.75, 1e-9, "trilinear a quarter step along j");
}

static void test_types(struct nb_density_pool *pool)
{
	/* the default: the float grid named density (named.vdb lists color_b before it, as
	 * Blender's caches do), else the first float or double grid in the file's order */
	char **names = NULL;
	int count = 0;
	struct nb_error err;
	nb_volume_vdb_grids(file("named.vdb"), &names, &count, &err);
	tap_ok(count == 3 && strcmp(names[0], "color_b") == 0, "named.vdb lists 'color_b' first (%s)",
	       count ? names[0] : "none");
	free(names);
	struct nb_volume_info in;
	struct nb_volume *v = read_vdb(pool, "named.vdb", NULL, NULL, 0);
	if (v)
		nb_volume_get_info(v, &in);
	tap_ok(v && strcmp(in.name, "density") == 0 && nb_volume_voxel(v, 1, 1, 1, 0) == 1,
	       "default grid: 'density', not the first float grid (%s)", v ? in.name : "none");
	v = read_vdb(pool, "nodensity.vdb", NULL, NULL, 0);
	if (v)
		nb_volume_get_info(v, &in);
	tap_ok(v && strcmp(in.name, "heat") == 0 && nb_volume_voxel(v, 1, 1, 1, 0) == 2,
	       "without 'density': the first float or double grid, 'heat' (%s)", v ? in.name : "none");
	v = read_vdb(pool, "types.vdb", "temperature", NULL, 0);
	tap_ok(v && fabs(nb_volume_voxel(v, 5, 1, 2, 0) - 2.5) < 1e-7, "double grid 'temperature' converted to float");
	v = read_vdb(pool, "types.vdb", "flame", NULL, 0);
	tap_ok(v && fabs(nb_volume_voxel(v, 1, 2, 3, 0) - 0.75) == 0, "half grid 'flame'");
	v = read_vdb(pool, "types.vdb", "density", NULL, 0);
	tap_ok(v && nb_volume_voxel(v, 1, 2, 3, 0) == 6, "grid by name: 'density'");
	v = read_vdb(pool, "types.vdb", "velocity", NULL, 0);
	tap_ok(v != NULL, "vec3s grid 'velocity'");
	if (v) {
		nb_volume_get_info(v, &in);
		tap_ok(in.type == NB_VOLUME_VEC3 && in.value_min == -7 && in.value_max == 14,
		       "vec3 info: components in [-7, 14] (%g, %g)", in.value_min, in.value_max);
		struct nb_density *c1 = nb_density_volume(pool, v, 0, 1), *len = nb_density_volume(pool, v, 0, -1);
		tap_near(nb_density_eval(c1, 3, 4, 5), -4, 0, "vec3 component 1");
		tap_near(nb_density_eval(len, 3, 4, 5), sqrt(9 + 16 + 100), 1e-12, "vec3 length");
		double lo, hi, blo[3] = {0, 0, 0}, bhi[3] = {7, 7, 7};
		nb_density_bounds(len, blo, bhi, &lo, &hi);
		tap_ok(lo <= 0 + 1e-9 && hi >= sqrt(49 + 49 + 196) && hi < 20, "vec3 length bounds [%g, %g]", lo, hi);
	}
	v = read_vdb(pool, "types.vdb", "veld", NULL, 0);
	tap_ok(v && nb_volume_voxel(v, 1, 2, 3, 2) == 3, "vec3d grid converted to vec3f");
}

static void test_errors(struct nb_density_pool *pool)
{
	struct nb_volume *v = (struct nb_volume *)1;
	struct nb_error err = {0};
	int rc = nb_volume_read_vdb(pool, file("missing.vdb"), NULL, &v, &err);
	tap_ok(rc == NB_ERR_IO && v == NULL && strstr(err.message, "missing.vdb"),
	       "missing file: NB_ERR_IO naming it (%s)", err.message);
	struct nb_volume_options opt = {.grid = "fuel"};
	rc = nb_volume_read_vdb(pool, file("types.vdb"), &opt, &v, &err);
	tap_ok(rc == NB_ERR_INVALID && strstr(err.message, "'fuel'") && strstr(err.message, "'temperature'") &&
		       strstr(err.message, "'velocity'"),
	       "missing grid: NB_ERR_INVALID listing the grids (%s)", err.message);
	opt.grid = "count";
	rc = nb_volume_read_vdb(pool, file("types.vdb"), &opt, &v, &err);
	tap_ok(rc == NB_ERR_FORMAT && strstr(err.message, "int32"), "int32 grid: NB_ERR_FORMAT (%s)", err.message);
	opt.grid = "mask";
	rc = nb_volume_read_vdb(pool, file("types.vdb"), &opt, &v, &err);
	tap_ok(rc == NB_ERR_FORMAT && strstr(err.message, "bool"), "bool grid: NB_ERR_FORMAT (%s)", err.message);
	/* truncated: the first half of types.vdb */
	FILE *in = fopen(file("types.vdb"), "rb"), *out = fopen(file("cut.vdb"), "wb");
	char buf[4096];
	size_t n, total = 0, keep = 0;
	if (in) {
		fseek(in, 0, SEEK_END);
		keep = (size_t)ftell(in) / 2;
		fseek(in, 0, SEEK_SET);
	}
	while (in && out && total < keep && (n = fread(buf, 1, sizeof buf, in)) > 0) {
		size_t m = n < keep - total ? n : keep - total;
		fwrite(buf, 1, m, out);
		total += m;
	}
	if (in)
		fclose(in);
	if (out)
		fclose(out);
	opt.grid = "velocity";
	rc = nb_volume_read_vdb(pool, file("cut.vdb"), &opt, &v, &err);
	tap_ok(rc == NB_ERR_FORMAT && strstr(err.message, "cut.vdb"), "truncated file: NB_ERR_FORMAT (%s)", err.message);
	out = fopen(file("junk.vdb"), "wb");
	if (out) {
		fputs("not a vdb file at all", out);
		fclose(out);
	}
	rc = nb_volume_read_vdb(pool, file("junk.vdb"), NULL, &v, &err);
	tap_ok(rc == NB_ERR_FORMAT, "not a vdb file: NB_ERR_FORMAT (%s)", err.message);
	struct nb_volume_filter bad = {NB_GRID_GAUSSIAN, -1};
	struct nb_volume_options fo = {.filters = &bad, .n_filters = 1};
	rc = nb_volume_read_vdb(pool, file("linear.vdb"), &fo, &v, &err);
	tap_ok(rc == NB_ERR_INVALID, "bad filter: NB_ERR_INVALID (%s)", err.message);
	char **names;
	int count;
	rc = nb_volume_vdb_grids(file("types.vdb"), &names, &count, &err);
	int seen = 0;
	for (int i = 0; rc == NB_OK && i < count; i++)
		seen += !strcmp(names[i], "temperature") + !strcmp(names[i], "velocity") + !strcmp(names[i], "mask");
	tap_ok(rc == NB_OK && count == 7 && seen == 3, "grid names: %d", count);
	if (rc == NB_OK)
		free(names);
}

/* bounds hold at random points of random boxes, for every interpolation */
static void check_bounds(struct nb_density_pool *pool, struct nb_volume *v, const char *what,
			 const double c[3], double span)
{
	for (int m = 0; m < 3; m++) {
		struct nb_density *d = nb_density_volume(pool, v, m, 0);
		int bad = 0, boxes = 0;
		double width = 0;
		for (int b = 0; b < 200; b++) {
			double lo[3], hi[3], vmin, vmax;
			for (int k = 0; k < 3; k++) {
				double s = span * pow(uniform(), 2);
				lo[k] = c[k] + span * (uniform() - 0.5) * 1.5;
				hi[k] = lo[k] + s;
			}
			nb_density_bounds(d, lo, hi, &vmin, &vmax);
			boxes++;
			width += vmax - vmin;
			for (int n = 0; n < 50; n++) {
				double x = lo[0] + (hi[0] - lo[0]) * uniform(), y = lo[1] + (hi[1] - lo[1]) * uniform(),
				       z = lo[2] + (hi[2] - lo[2]) * uniform();
				double f = nb_density_eval(d, x, y, z);
				if (!(f >= vmin && f <= vmax)) {
					if (!bad)
						printf("# %s mode %d: %g outside [%g, %g]\n", what, m, f, vmin, vmax);
					bad++;
				}
			}
		}
		tap_ok(bad == 0, "%s, interpolate %d: bounds hold at 10000 points in %d boxes (mean width %.3g)",
		       what, m, boxes, width / boxes);
	}
}

static void test_bounds(struct nb_density_pool *pool)
{
	struct nb_volume *v = read_vdb(pool, "sparse.vdb", NULL, NULL, 0);
	tap_ok(v != NULL, "sparse.vdb reads");
	if (!v)
		return;
	double c0[3] = {12, 12, 12}, c1[3] = {-288, 62, 1012}, c2[3] = {4512, -8, 19}, ct[3] = {72, 72, 72};
	check_bounds(pool, v, "cluster at 0", c0, 30);
	check_bounds(pool, v, "cluster at (-300, 50, 1000)", c1, 30);
	check_bounds(pool, v, "cluster in another upper node", c2, 30);
	check_bounds(pool, v, "active tile", ct, 20);
	for (int m = 0; m < 3; m++) {
		struct nb_density *d = nb_density_volume(pool, v, m, 0);
		double lo[3] = {200, 200, 200}, hi[3] = {900, 800, 700}, a, b;
		nb_density_bounds(d, lo, hi, &a, &b);
		tap_ok(a == (double)0.1f && b == (double)0.1f, "interpolate %d: empty space gives [bg, bg] ([%g, %g])",
		       m, a, b);
		double tlo[3] = {66, 66, 66}, thi[3] = {77, 77, 77};
		nb_density_bounds(d, tlo, thi, &a, &b);
		tap_ok(a >= 1.5 - 1e-9 && b <= 1.5 + 1e-9, "interpolate %d: inside the active tile [%g, %g]", m, a, b);
		double wlo[3] = {-INFINITY, -INFINITY, -INFINITY}, whi[3] = {INFINITY, INFINITY, INFINITY};
		nb_density_bounds(d, wlo, whi, &a, &b);
		tap_ok(a <= 0.0 + 1e-3 && b >= 1.99 && isfinite(a) && isfinite(b), "interpolate %d: all space [%g, %g]", m, a, b);
	}
}

static void test_eval_n(struct nb_density_pool *pool)
{
	struct nb_volume *v = read_vdb(pool, "sparse.vdb", NULL, NULL, 0);
	if (!v)
		return;
	enum { N = 1000 };
	static double x[N], y[N], z[N], out[N];
	for (int i = 0; i < N; i++) {
		x[i] = -5 + 30 * uniform(), y[i] = -5 + 30 * uniform(), z[i] = -5 + 30 * uniform();
		if (i % 7 == 0)
			x[i] += 4500;
	}
	for (int m = 0; m < 3; m++) {
		struct nb_density *d = nb_density_volume(pool, v, m, 0);
		nb_density_eval_n(d, N, x, y, z, out);
		int same = 1;
		for (int i = 0; i < N; i++)
			same &= memcmp(&out[i], &(double){nb_density_eval(d, x[i], y[i], z[i])}, sizeof(double)) == 0;
		struct nb_density_program *prog;
		struct nb_error err;
		nb_density_program_new(d, &prog, &err);
		static double pout[N];
		nb_density_program_eval_n(prog, N, x, y, z, pout);
		same &= memcmp(out, pout, sizeof out) == 0;
		nb_density_program_free(prog);
		tap_ok(same, "interpolate %d: eval_n and programs equal eval bit for bit", m);
	}
}

/* The value filter f gives voxel (i, j, k) of v, worked out directly from its neighbours. */
static double direct(const struct nb_volume *v, const struct nb_volume_filter *f, int i, int j, int k,
		     const int *clamp_hi)
{
	int r = f->kind == NB_GRID_MEAN ? (int)f->param : f->kind == NB_GRID_GAUSSIAN ? (int)ceil(3 * f->param) : 1;
	double s = 0, wsum = 0;
#define CL(q, n) (clamp_hi ? ((q) < 0 ? 0 : (q) > clamp_hi[n] ? clamp_hi[n] : (q)) : (q))
	if (f->kind == NB_GRID_LAPLACE) {
		int d[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
		double c = nb_volume_voxel(v, i, j, k, 0);
		for (int t = 0; t < 6; t++)
			s += nb_volume_voxel(v, CL(i + d[t][0], 0), CL(j + d[t][1], 1), CL(k + d[t][2], 2), 0);
		return c - f->param * (s - 6 * c);
	}
	for (int a = -r; a <= r; a++)
		for (int b = -r; b <= r; b++)
			for (int c = -r; c <= r; c++) {
				double w = f->kind == NB_GRID_MEAN ? 1
								   : exp(-(a * a + b * b + c * c) / (2 * f->param * f->param));
				s += w * nb_volume_voxel(v, CL(i + a, 0), CL(j + b, 1), CL(k + c, 2), 0);
				wsum += w;
			}
#undef CL
	return s / wsum;
}

static void test_filters(struct nb_density_pool *pool)
{
	struct nb_volume_filter fs[3] = {{NB_GRID_MEAN, 1}, {NB_GRID_GAUSSIAN, 0.8}, {NB_GRID_LAPLACE, 0.3}};
	const char *names[3] = {"mean 1", "gaussian 0.8", "laplace 0.3"};
	struct nb_volume *v = read_vdb(pool, "sparse.vdb", NULL, NULL, 0);
	if (!v)
		return;
	for (int f = 0; f < 3; f++) {
		struct nb_volume *w = read_vdb(pool, "sparse.vdb", NULL, &fs[f], 1);
		double worst = 0;
		int unchanged = 1;
		for (int n = 0; n < 3000 && w; n++) {
			int i = (int)(30 * uniform()) - 3, j = (int)(30 * uniform()) - 3, k = (int)(30 * uniform()) - 3;
			double a = nb_volume_voxel(v, i, j, k, 0);
			if (a == (double)0.1f) {
				unchanged &= nb_volume_voxel(w, i, j, k, 0) == a;
				continue;
			}
			worst = fmax(worst, fabs(nb_volume_voxel(w, i, j, k, 0) - direct(v, &fs[f], i, j, k, NULL)));
		}
		tap_ok(w && worst < 1e-5, "vdb filter %s against a direct computation (err %g)", names[f], worst);
		tap_ok(w && unchanged, "vdb filter %s leaves inactive voxels at the background", names[f]);
	}
	/* dense: neighbours clamped into the data box */
	enum { NX = 9, NY = 7, NZ = 5 };
	static float data[NX * NY * NZ];
	for (int i = 0; i < NX * NY * NZ; i++)
		data[i] = (float)(0.2 + uniform());
	double m[12] = {0.5, 0, 0, -1, 0, 0.25, 0, 2, 0, 0, 2, 0};
	struct nb_volume *dv = NULL, *fv = NULL;
	struct nb_error err;
	int hi[3] = {NX - 1, NY - 1, NZ - 1};
	tap_ok(nb_volume_from_dense(pool, data, 1, NX, NY, NZ, m, 0, NULL, &dv, &err) == NB_OK, "dense volume");
	for (int f = 0; f < 3 && dv; f++) {
		struct nb_volume_options opt = {.filters = &fs[f], .n_filters = 1};
		if (nb_volume_from_dense(pool, data, 1, NX, NY, NZ, m, 0, &opt, &fv, &err))
			break;
		double worst = 0;
		for (int k = 0; k < NZ; k++)
			for (int j = 0; j < NY; j++)
				for (int i = 0; i < NX; i++)
					worst = fmax(worst, fabs(nb_volume_voxel(fv, i, j, k, 0) - direct(dv, &fs[f], i, j, k, hi)));
		tap_ok(worst < 1e-5, "dense filter %s, clamped to the box (err %g)", names[f], worst);
	}
	if (dv) {
		struct nb_density *d = nb_density_volume(pool, dv, 0, 0);
		tap_near(nb_density_eval(d, 0.5 * 3 - 1, 0.25 * 4 + 2, 2 * 1), data[(1 * NY + 4) * NX + 3], 0,
			 "dense voxel (3, 4, 1) at m (3, 4, 1)");
	}
	float vec[3 * 8] = {0};
	vec[3 * 5 + 1] = 2;
	double one[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
	struct nb_volume *vv = NULL;
	tap_ok(nb_volume_from_dense(pool, vec, 3, 2, 2, 2, one, 0, NULL, &vv, &err) == NB_OK && vv &&
		       nb_volume_voxel(vv, 1, 0, 1, 1) == 2,
	       "dense vec3 volume");
	if (vv) {
		struct nb_volume_info in;
		nb_volume_get_info(vv, &in);
		tap_ok(in.active_voxels == 1, "dense: voxels equal to the background are inactive (%zu active)",
		       in.active_voxels);
	}
	double sing[12] = {1, 0, 0, 0, 2, 0, 0, 0, 0, 0, 1, 0};
	tap_ok(nb_volume_from_dense(pool, data, 1, NX, NY, NZ, sing, 0, NULL, &dv, &err) == NB_ERR_INVALID,
	       "dense: a singular matrix is refused (%s)", err.message);
}

/* ---- the block table: what the density reads through it is what the tree holds ---- */

/* The density at index point p of v, from nb_volume_voxel (the tree) in volume_density.c's
 * order of operations. */
static double voxel_value(const struct nb_volume *v, int i, int j, int k, int comp)
{
	if (comp != -1)
		return nb_volume_voxel(v, i, j, k, comp);
	double x = nb_volume_voxel(v, i, j, k, 0), y = nb_volume_voxel(v, i, j, k, 1),
	       z = nb_volume_voxel(v, i, j, k, 2);
	return sqrt(x * x + y * y + z * z);
}

static double blend(double a, double b, double u) { return a + u * (b - a); }

static double reference(const struct nb_volume *v, int mode, int comp, const double q[3])
{
	double p[3];
	for (int r = 0; r < 3; r++)
		p[r] = v->inv[4 * r] * q[0] + v->inv[4 * r + 1] * q[1] + v->inv[4 * r + 2] * q[2] + v->inv[4 * r + 3];
	if (!(fabs(p[0]) < 1e9 && fabs(p[1]) < 1e9 && fabs(p[2]) < 1e9))
		return voxel_value(v, 1 << 30, 1 << 30, 1 << 30, comp);
	if (mode == 0)
		return voxel_value(v, (int)floor(p[0] + 0.5), (int)floor(p[1] + 0.5), (int)floor(p[2] + 0.5), comp);
	int i = (int)floor(p[0]), j = (int)floor(p[1]), k = (int)floor(p[2]);
	double u = p[0] - floor(p[0]), w = p[1] - floor(p[1]), t = p[2] - floor(p[2]);
	if (mode == 1) {
		double c[2];
		for (int dz = 0; dz < 2; dz++) {
			double a = blend(voxel_value(v, i, j, k + dz, comp), voxel_value(v, i + 1, j, k + dz, comp), u);
			double b = blend(voxel_value(v, i, j + 1, k + dz, comp),
					 voxel_value(v, i + 1, j + 1, k + dz, comp), u);
			c[dz] = blend(a, b, w);
		}
		return blend(c[0], c[1], t);
	}
	double wt[3][4], s = 0.0, base = voxel_value(v, i, j, k, comp), f[3] = {u, w, t};
	for (int a = 0; a < 3; a++) {
		double x = f[a];
		wt[a][0] = x * ((2.0 - x) * x - 1.0) * 0.5;
		wt[a][1] = (x * x * (3.0 * x - 5.0) + 2.0) * 0.5;
		wt[a][2] = x * ((4.0 - 3.0 * x) * x + 1.0) * 0.5;
		wt[a][3] = (x - 1.0) * x * x * 0.5;
	}
	for (int dz = 0; dz < 4; dz++) {
		double sz = 0.0;
		for (int dy = 0; dy < 4; dy++) {
			double sy = 0.0;
			for (int dx = 0; dx < 4; dx++)
				sy += wt[0][dx] * (voxel_value(v, i + dx - 1, j + dy - 1, k + dz - 1, comp) - base);
			sz += wt[1][dy] * sy;
		}
		s += wt[2][dz] * sz;
	}
	return base + s;
}

/* n points: random in the index box lo..hi, a quarter of them on whole or half index
 * coordinates (voxel centres, leaf borders, -0), mapped to world. */
static void points(const struct nb_volume *v, int n, double lo, double hi, double (*q)[3])
{
	for (int i = 0; i < n; i++) {
		double p[3];
		for (int c = 0; c < 3; c++) {
			p[c] = lo + (hi - lo) * uniform();
			if (i % 4 == 1)
				p[c] = floor(p[c] * 2) / 2;
		}
		if (i % 97 == 0)
			p[0] = -0.0;
		for (int r = 0; r < 3; r++)
			q[i][r] = v->m[4 * r] * p[0] + v->m[4 * r + 1] * p[1] + v->m[4 * r + 2] * p[2] + v->m[4 * r + 3];
	}
}

/* Every mode at n points of q: eval and eval_n equal the tree's values bit for bit. */
static void same_as_tree(struct nb_density_pool *pool, const struct nb_volume *v, int comp, int n,
			 double (*q)[3], const char *what)
{
	static double x[20000], y[20000], z[20000], out[20000];
	for (int i = 0; i < n; i++)
		x[i] = q[i][0], y[i] = q[i][1], z[i] = q[i][2];
	for (int m = 0; m < 3; m++) {
		struct nb_density *d = nb_density_volume(pool, v, m, comp);
		nb_density_eval_n(d, (size_t)n, x, y, z, out);
		int bad = 0, first = -1;
		for (int i = 0; i < n; i++) {
			double r = reference(v, m, comp, q[i]), e = nb_density_eval(d, x[i], y[i], z[i]);
			if (memcmp(&r, &e, sizeof r) != 0 || memcmp(&r, &out[i], sizeof r) != 0) {
				bad++;
				first = first < 0 ? i : first;
			}
		}
		tap_ok(bad == 0, "%s, interpolate %d: %d points equal the tree's values bit for bit (%d differ%s)",
		       what, m, n, bad, first >= 0 ? ", e.g. the first" : "");
		if (first >= 0)
			printf("# point %d: %.17g vs tree %.17g\n", first, nb_density_eval(d, x[first], y[first], z[first]),
			       reference(v, m, comp, q[first]));
	}
}

static void test_table(struct nb_density_pool *pool)
{
	enum { N = 20000 };
	static double q[N][3];
	struct nb_volume *t = read_vdb(pool, "tiles.vdb", "density", NULL, 0);
	struct nb_volume *vel = read_vdb(pool, "tiles.vdb", "velocity", NULL, 0);
	struct nb_volume *lin = read_vdb(pool, "linear.vdb", NULL, NULL, 0);
	struct nb_volume *aff = read_vdb(pool, "affine.vdb", NULL, NULL, 0);
	struct nb_volume *sp = read_vdb(pool, "sparse.vdb", NULL, NULL, 0);
	if (!t || !vel || !lin || !aff || !sp) {
		tap_ok(0, "tiles.vdb, linear.vdb, affine.vdb, sparse.vdb read");
		return;
	}
	tap_ok(t->table && vel->table && lin->table && aff->table, "compact volumes have a block table");
	tap_ok(!sp->table, "sparse.vdb (clusters 4800 voxels apart) has none: sampled through the tree");
	struct nb_volume_info in;
	nb_volume_get_info(t, &in);
	size_t blocks = (size_t)t->table_n[0] * (size_t)t->table_n[1] * (size_t)t->table_n[2];
	tap_ok(in.index_min[0] == -20 && in.index_max[0] == 255 && blocks == 37u * 37u * 37u,
	       "tiles.vdb: the box reaches the active 128^3 tile; 37^3 blocks with the margin (%zu)", blocks);
	points(t, N / 2, -24, 31, q);
	points(t, N / 4, 120, 136, q + N / 2);
	points(t, N / 4, -30, 262, q + 3 * N / 4);
	same_as_tree(pool, t, 0, N, q, "tiles.vdb density (leaves, tiles, border)");
	points(vel, N, -16, 26, q);
	for (int c = -1; c < 3; c++)
		same_as_tree(pool, vel, c, N / 4, q, c < 0 ? "tiles.vdb velocity length" : "tiles.vdb velocity component");
	points(lin, N, -7, 23, q);
	same_as_tree(pool, lin, 0, N, q, "linear.vdb (negative indices)");
	points(aff, N, -3, 9, q);
	same_as_tree(pool, aff, 0, N, q, "affine.vdb (rotated, sheared)");
	points(sp, N, -10, 35, q);
	same_as_tree(pool, sp, 0, N, q, "sparse.vdb through the tree");
}

int main(void)
{
	const char *tmp = getenv("TMPDIR"), *top = getenv("top_builddir");
	char cmd[1024];
	snprintf(dir, sizeof dir, "%s/nb_test_volume_XXXXXX", tmp && *tmp ? tmp : "/tmp");
	if (!mkdtemp(dir)) {
		printf("1..0 # SKIP cannot make a temporary folder\n");
		return 0;
	}
	snprintf(cmd, sizeof cmd, "'%s/tests/mkvdb' '%s'", top && *top ? top : ".", dir);
	if (system(cmd) != 0) {
		printf("Bail out! tests/mkvdb failed\n");
		return 1;
	}
	struct nb_density_pool *pool = nb_density_pool_new();
	test_linear(pool);
	test_quadratic(pool);
	test_affine(pool);
	test_types(pool);
	test_errors(pool);
	test_bounds(pool);
	test_eval_n(pool);
	test_filters(pool);
	test_table(pool);
	nb_density_pool_free(pool);
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", dir);
	return tap_done();
}
