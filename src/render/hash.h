/* hash.h: the renderer's random numbers, which depend only on what is being sampled (a ray,
 * a point, a grid cell) and never on the thread or the tile order: splitmix64's finaliser
 * over the bits of the doubles, and a number in [0, 1) from the result. Used by media
 * jitter, rainbow jitter, crand and area-light jitter. */
#ifndef NB_RENDER_HASH_H
#define NB_RENDER_HASH_H

#include <stdint.h>
#include <string.h>

/* splitmix64's finaliser */
static inline uint64_t nb_mix64(uint64_t h)
{
	h ^= h >> 30;
	h *= 0xbf58476d1ce4e5b9u;
	h ^= h >> 27;
	h *= 0x94d049bb133111ebu;
	h ^= h >> 31;
	return h;
}

/* Folds one double's bits into h (boost's hash_combine constant). */
static inline uint64_t nb_hash_fold(uint64_t h, double x)
{
	uint64_t bits;
	memcpy(&bits, &x, sizeof bits);
	return h ^ (bits + 0x9e3779b97f4a7c15u + (h << 6) + (h >> 2));
}

/* Folds n doubles into h, mixing after each. */
static inline uint64_t nb_hash_doubles(uint64_t h, const double *c, int n)
{
	for (int i = 0; i < n; i++)
		h = nb_mix64(nb_hash_fold(h, c[i]));
	return h;
}

/* The top 53 bits of h as a number in [0, 1). */
static inline double nb_hash_unit(uint64_t h)
{
	return (double)(h >> 11) * (1.0 / 9007199254740992.0);
}

#endif
