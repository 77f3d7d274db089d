/* bench_clock.h: what the density benchmarks (tests/density_bench.c, bench/volume_bench.c)
 * share: a CPU-time clock (the machine is shared) and one seeded uniform generator, so both
 * measure at the same points. */
#ifndef NB_TESTS_BENCH_CLOCK_H
#define NB_TESTS_BENCH_CLOCK_H

#include <stdint.h>
#include <time.h>

static inline double bench_now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* A uniform double in [0, 1) from a 64-bit LCG with state *s. */
static inline double bench_uniform(uint64_t *s)
{
	*s = *s * 6364136223846793005u + 1442695040888963407u;
	return (double)(*s >> 11) * 0x1.0p-53;
}

#endif
