/* volume_bench.c: what a sparse volume costs against the same data held densely (not a test;
 * bench/volume.sh runs it): reads an OpenVDB file (default scenes/data/plume.vdb, grid
 * "density"), prints the bytes the volume holds (nb_volume_get_info) beside the dense float32
 * and 16-bit df3 equivalents of its active box, then density evaluations per second at
 * points uniform in the active box's world bounds: the volume (nearest, trilinear,
 * tricubic, point by point and batched through a compiled program) and the box as a 16-bit
 * df3 grid (nb_grid_from_data) at the same places.
 * Usage: volume_bench [FILE.vdb [GRID [seconds per case, default 0.3]]]. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "nimbus/density.h"
#include "nimbus/volume.h"
#include "../tests/bench_clock.h"

enum { NPTS = 4096 };

static uint64_t rng = 0x5eedu;

static double now(void) { return bench_now(); }
static double uniform(void) { return bench_uniform(&rng); }

static double xs[NPTS], ys[NPTS], zs[NPTS], out[NPTS];
static volatile double sink;

/* Evaluations per second of d at the points, point by point and batched (64). */
static void rates(const struct nb_density *d, double secs, double *single, double *batched)
{
	struct nb_density_program *prog;
	struct nb_error err;
	*single = *batched = 0.0;
	if (nb_density_program_new(d, &prog, &err) != NB_OK)
		return;
	double s = 0.0, t0 = now(), t;
	long n = 0;
	do {
		for (int i = 0; i < NPTS; i++)
			s += nb_density_eval(d, xs[i], ys[i], zs[i]);
		n += NPTS;
	} while ((t = now()) - t0 < secs);
	*single = (double)n / (t - t0);
	n = 0;
	t0 = now();
	do {
		for (int i = 0; i < NPTS; i += 64)
			nb_density_program_eval_n(prog, 64, xs + i, ys + i, zs + i, out + i);
		s += out[NPTS / 2];
		n += NPTS;
	} while ((t = now()) - t0 < secs);
	*batched = (double)n / (t - t0);
	sink = s;
	nb_density_program_free(prog);
}

int main(int argc, char **argv)
{
	const char *path = argc > 1 ? argv[1] : "scenes/data/plume.vdb";
	const char *grid = argc > 2 ? argv[2] : "density";
	double secs = argc > 3 ? atof(argv[3]) : 0.3;
	struct nb_density_pool *pool = nb_density_pool_new();
	struct nb_volume_options opt = {.grid = grid};
	struct nb_volume *v;
	struct nb_error err;
	if (!pool || nb_volume_read_vdb(pool, path, &opt, &v, &err) != NB_OK) {
		fprintf(stderr, "volume_bench: %s\n", pool ? err.message : "out of memory");
		return 1;
	}
	struct nb_volume_info in;
	nb_volume_get_info(v, &in);
	int n[3];
	double box = 1.0;
	for (int c = 0; c < 3; c++) {
		n[c] = in.index_max[c] - in.index_min[c] + 1;
		box *= n[c] > 0 ? n[c] : 0;
	}
	if (!(box > 0.0) || box > 1e9) {
		fprintf(stderr, "volume_bench: %s: active box of %g voxels\n", path, box);
		return 1;
	}
	printf("%s, grid '%s': %zu active voxels in an active box of %d x %d x %d (%.1f%% of it)\n",
	       path, in.name, in.active_voxels, n[0], n[1], n[2], 100.0 * (double)in.active_voxels / box);
	double dense32 = 4.0 * box, df3 = 2.0 * box + 6.0;
	printf("memory: volume (NanoVDB grid and block table) %.1f KiB; dense float32 box %.1f KiB (%.2fx); "
	       "16-bit df3 box %.1f KiB (%.2fx)\n",
	       (double)in.bytes / 1024, dense32 / 1024, dense32 / (double)in.bytes, df3 / 1024,
	       df3 / (double)in.bytes);

	/* the box as a 16-bit grid, values scaled as df3 files hold them */
	uint16_t *vox = malloc((size_t)box * sizeof *vox);
	if (!vox)
		return 1;
	double scale = in.value_max > 1.0 ? in.value_max : 1.0;
	size_t q = 0;
	for (int k = 0; k < n[2]; k++)
		for (int j = 0; j < n[1]; j++)
			for (int i = 0; i < n[0]; i++) {
				double x = nb_volume_voxel(v, in.index_min[0] + i, in.index_min[1] + j,
							   in.index_min[2] + k, 0) / scale;
				vox[q++] = (uint16_t)(x <= 0.0 ? 0.0 : x >= 1.0 ? 65535.0 : x * 65535.0 + 0.5);
			}
	struct nb_grid *g = NULL;
	if (nb_grid_from_data(pool, n[0], n[1], n[2], 16, vox, &g, &err) != NB_OK) {
		fprintf(stderr, "volume_bench: %s\n", err.message);
		return 1;
	}
	free(vox);

	/* points uniform in the box, first in index space, then in world space for the volume
	 * and in the unit cube for the grid */
	static double ip[NPTS][3];
	for (int i = 0; i < NPTS; i++)
		for (int c = 0; c < 3; c++)
			ip[i][c] = in.index_min[c] - 0.5 + n[c] * uniform();
	printf("%-34s %12s %12s\n", "evaluations per second (M)", "single", "batched");
	const char *mode[3] = {"nearest", "trilinear", "tricubic"};
	for (int m = 0; m < 3; m++) {
		for (int i = 0; i < NPTS; i++) {
			double *p = ip[i];
			xs[i] = in.m[0] * p[0] + in.m[1] * p[1] + in.m[2] * p[2] + in.m[3];
			ys[i] = in.m[4] * p[0] + in.m[5] * p[1] + in.m[6] * p[2] + in.m[7];
			zs[i] = in.m[8] * p[0] + in.m[9] * p[1] + in.m[10] * p[2] + in.m[11];
		}
		double s, b;
		rates(nb_density_volume(pool, v, m, -1), secs, &s, &b);
		printf("  volume %-25s %12.1f %12.1f\n", mode[m], s * 1e-6, b * 1e-6);
		for (int i = 0; i < NPTS; i++) {
			xs[i] = (ip[i][0] - in.index_min[0] + 0.5) / n[0];
			ys[i] = (ip[i][1] - in.index_min[1] + 0.5) / n[1];
			zs[i] = (ip[i][2] - in.index_min[2] + 0.5) / n[2];
		}
		rates(nb_density_grid(pool, g, m), secs, &s, &b);
		printf("  16-bit df3 grid %-16s %12.1f %12.1f\n", mode[m], s * 1e-6, b * 1e-6);
	}
	nb_density_pool_free(pool);
	return 0;
}
