/* density_bench.c: density evaluations per second (not a test; run it by hand or from
 * make bench): a cloud of 20 sphere and ellipsoid emitters, a 200-point point set, and a
 * 64^3 df3-like grid with interpolate 1 and 2, each point by point (nb_density_eval) and
 * batched through a compiled program (nb_density_program_eval_n, 64 points a call).
 * Emitter points come in runs of 64 along rays, as an integrator's samples do (the batch
 * culls the sources away from the run); grid points are uniform in the unit cube. The same
 * grid as a volume (nb_volume_from_dense, NanoVDB) follows.
 * Usage: density_bench [seconds per case, default 0.3]. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "nimbus/density.h"
#include "nimbus/volume.h"
#include "bench_clock.h"

enum { NPTS = 4096 };

static uint64_t rng = 0x5eedu;

static double now(void) { return bench_now(); }
static double uniform(void) { return bench_uniform(&rng); }

static double xs[NPTS], ys[NPTS], zs[NPTS], out[NPTS];
static volatile double sink;

static void run(const char *name, const struct nb_density *d, double secs)
{
	struct nb_density_program *prog;
	struct nb_error err;
	if (nb_density_program_new(d, &prog, &err) != NB_OK) {
		printf("%s: %s\n", name, err.message);
		return;
	}
	double s = 0.0, t0 = now(), t;
	long n = 0;
	do {
		for (int i = 0; i < NPTS; i++)
			s += nb_density_eval(d, xs[i], ys[i], zs[i]);
		n += NPTS;
	} while ((t = now()) - t0 < secs);
	double single = (double)n / (t - t0);
	n = 0;
	t0 = now();
	do {
		for (int i = 0; i < NPTS; i += 64)
			nb_density_program_eval_n(prog, 64, xs + i, ys + i, zs + i, out + i);
		s += out[NPTS / 2];
		n += NPTS;
	} while ((t = now()) - t0 < secs);
	double batched = (double)n / (t - t0);
	sink = s;
	printf("%-32s %8.2f M/s single  %8.2f M/s batched (program, 64)\n", name, single * 1e-6,
	       batched * 1e-6);
	nb_density_program_free(prog);
}

int main(int argc, char **argv)
{
	double secs = argc > 1 ? atof(argv[1]) : 0.3;
	struct nb_density_pool *pool = nb_density_pool_new();
	struct nb_error err;

	/* points for the emitters as a media integrator asks for them: runs of 64 samples
	 * along random rays through [-1, 1]^3, 0.02 apart */
	for (int i = 0; i < NPTS; i += 64) {
		double o[3], dir[3], len = 0.0;
		for (int k = 0; k < 3; k++) {
			o[k] = 2 * uniform() - 1;
			dir[k] = 2 * uniform() - 1;
			len += dir[k] * dir[k];
		}
		len = sqrt(len);
		for (int j = 0; j < 64; j++) {
			xs[i + j] = o[0] + 0.02 * j * dir[0] / len;
			ys[i + j] = o[1] + 0.02 * j * dir[1] / len;
			zs[i + j] = o[2] + 0.02 * j * dir[2] / len;
		}
	}
	struct nb_emitter cloud[20];
	for (int i = 0; i < 20; i++) {
		cloud[i] = (struct nb_emitter){.shape = i % 4 ? NB_EMITTER_SPHERE : NB_EMITTER_ELLIPSOID,
					       .strength = 0.5 + 0.5 * uniform()};
		for (int k = 0; k < 3; k++) {
			cloud[i].center[k] = 1.4 * uniform() - 0.7;
			cloud[i].radius[k] = 0.2 + 0.3 * uniform();
		}
	}
	run("20 emitters", nb_density_emitters(pool, cloud, 20, &err), secs);
	double pts[3 * 200];
	for (int i = 0; i < 600; i++)
		pts[i] = 1.8 * uniform() - 0.9;
	run("point set of 200 (grid)", nb_density_point_set(pool, pts, 200, 0.15, 0.7, &err), secs);
	const struct nb_density *e = nb_density_emitters(pool, cloud, 20, &err);
	run("clamp(20 emitters * 1.5 - 0.2)",
	    nb_density_clamp(pool,
			     nb_density_binary(pool, NB_DENSITY_SUBTRACT,
					       nb_density_binary(pool, NB_DENSITY_MULTIPLY, e,
								 nb_density_constant(pool, 1.5)),
					       nb_density_constant(pool, 0.2)),
			     0.0, 1.0),
	    secs);

	/* a 64^3 8-bit grid, points in the unit cube */
	enum { G = 64 };
	static uint8_t vox[G * G * G];
	for (int i = 0; i < G * G * G; i++)
		vox[i] = (uint8_t)(255 * uniform());
	struct nb_grid *g;
	nb_grid_from_data(pool, G, G, G, 8, vox, &g, &err);
	for (int i = 0; i < NPTS; i++)
		xs[i] = uniform(), ys[i] = uniform(), zs[i] = uniform();
	run("df3 64^3 8-bit interpolate 0", nb_density_grid(pool, g, 0), secs);
	run("df3 64^3 8-bit interpolate 1", nb_density_grid(pool, g, 1), secs);
	run("df3 64^3 8-bit interpolate 2", nb_density_grid(pool, g, 2), secs);
	/* the same voxels as a volume (NanoVDB, float), placed on the unit cube */
	static float fvox[G * G * G];
	for (int i = 0; i < G * G * G; i++)
		fvox[i] = (float)(vox[i] / 255.0);
	double m[12] = {1.0 / G, 0, 0, 0, 0, 1.0 / G, 0, 0, 0, 0, 1.0 / G, 0};
	struct nb_volume *v;
	if (nb_volume_from_dense(pool, fvox, 1, G, G, G, m, 0.0, NULL, &v, &err) == NB_OK) {
		run("vdb 64^3 float interpolate 0", nb_density_volume(pool, v, 0, 0), secs);
		run("vdb 64^3 float interpolate 1", nb_density_volume(pool, v, 1, 0), secs);
		run("vdb 64^3 float interpolate 2", nb_density_volume(pool, v, 2, 0), secs);
	}
	nb_density_pool_free(pool);
	return 0;
}
