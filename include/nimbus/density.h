/* density.h: density functions, the first building block of participating media.
 *
 * A density function gives a scalar at every point of its own space (world units). Every
 * kind answers the same questions through a small ops table, so users and embedders can
 * add their own kinds (nb_density_custom):
 *   eval       the value at one point;
 *   eval_n     the values at n points given as structure of arrays (x[], y[], z[]); out[i]
 *              must equal eval at point i bit for bit, whatever n is;
 *   bounds     a conservative interval [lo, hi] holding every value over an axis-aligned
 *              box (interval arithmetic): lo <= eval(p) <= hi for every p in the box;
 *              infinite ends are allowed when nothing better is known. Every built-in kind
 *              computes them and the tests check that they hold; the renderer does not use
 *              them yet (they are meant for empty-space skipping and the local majorants of
 *              a path tracer);
 *   map_point  (optional) the point a MAPPED transfer's nested entries are evaluated at:
 *              POV-Ray evaluates a density_map's entries after the parent pattern's warps
 *              (docs/povray-media.md 4.2); NULL means the point itself.
 *
 * Built-in kinds: constants; emitters (spherical, ellipsoidal, segment and point-set
 * sources with a smooth falloff); grids (df3 volume data with POV-Ray's interpolations and
 * nimbus's load-time filters); arithmetic (add, subtract, multiply, divide, min, max, pow,
 * clamp, abs) and the transform node, over any other densities, to any depth; and the
 * procedural kinds of pattern.h (noise, turbulence, POV-Ray's patterns).
 *
 * Ownership: every node, and the data it holds, is allocated from a struct nb_density_pool
 * that owns it; nb_density_pool_free releases them all at once. A scene has its own pool
 * (nb_scene_density_pool, scene.h), freed with the scene.
 *
 * Speed: evaluating a tree node by node costs one indirect call per node and point. Hot
 * loops compile the tree once (nb_density_program_new) into a flat program: arithmetic
 * nodes become register instructions, each leaf one eval_n call per batch of up to
 * NB_DENSITY_BATCH points, and evaluation allocates nothing.
 *
 * Thread safety: building a tree, and a pool, is single-threaded (one thread per pool at a
 * time); once built, trees and programs are read-only and every eval, eval_n, bounds and
 * map_point call may run on many threads at once.
 */
#ifndef NIMBUS_DENSITY_H
#define NIMBUS_DENSITY_H

#include <stddef.h>

#include "nimbus/nimbus.h"
#include "nimbus/vector.h"

#ifdef __cplusplus
extern "C" {
#endif

struct nb_density;

struct nb_density_ops {
	double (*eval)(const struct nb_density *d, double x, double y, double z);
	void (*eval_n)(const struct nb_density *d, size_t n, const double *x, const double *y,
		       const double *z, double *out);
	void (*bounds)(const struct nb_density *d, const double lo[3], const double hi[3],
		       double *vmin, double *vmax);
	void (*map_point)(const struct nb_density *d, double x, double y, double z, double q[3]);
};

/* What a node is. Leaves made by nb_density_custom, and the procedural leaves of pattern.h,
 * are NB_DENSITY_CUSTOM. Arithmetic: division by zero gives 0 (a density has no use for
 * infinities); pow(a, b) is C's pow, 0 where that is not a number; min and max ignore a
 * NaN operand and give the first of two equal ones. */
enum nb_density_kind {
	NB_DENSITY_CUSTOM,
	NB_DENSITY_CONSTANT,
	NB_DENSITY_EMITTER,
	NB_DENSITY_GRID,
	NB_DENSITY_ADD,
	NB_DENSITY_SUBTRACT,
	NB_DENSITY_MULTIPLY,
	NB_DENSITY_DIVIDE,
	NB_DENSITY_MIN,
	NB_DENSITY_MAX,
	NB_DENSITY_POW,
	NB_DENSITY_CLAMP, /* clamp(a, lo, hi) */
	NB_DENSITY_ABS,
	NB_DENSITY_TRANSFORM /* a placed where a transform takes it (nb_density_transform) */
};

/* A node. Treat it as read-only; ops is what every kind answers through, built-in kinds as
 * well as custom ones. The other fields are the built-in kinds' own. */
struct nb_density {
	const struct nb_density_ops *ops;
	enum nb_density_kind kind;
	const struct nb_density *a, *b; /* children of arithmetic nodes (b NULL for unary) */
	double p0, p1;                  /* constant value; clamp's lo and hi */
	const void *data;               /* the kind's own data (custom: the caller's) */
};

/* ---- ownership ---- */

struct nb_density_pool;

/* A new, empty pool; NULL when out of memory. nb_density_pool_free releases the pool and
 * everything made from it (nodes, emitter lists, grids, transfer functions, patterns);
 * nothing made from it may be used afterwards. NULL is allowed. */
NB_API struct nb_density_pool *nb_density_pool_new(void);
NB_API void nb_density_pool_free(struct nb_density_pool *pool);

/* Constructors: the new node belongs to the pool. They return NULL when out of memory, when
 * a child is NULL, or where noted on bad arguments with err filled. Children must come from
 * the same pool or outlive it. */
NB_API struct nb_density *nb_density_constant(struct nb_density_pool *pool, double value);
/* Binary: ADD, SUBTRACT, MULTIPLY, DIVIDE, MIN, MAX, POW. */
NB_API struct nb_density *nb_density_binary(struct nb_density_pool *pool, enum nb_density_kind kind,
					    const struct nb_density *a, const struct nb_density *b);
NB_API struct nb_density *nb_density_clamp(struct nb_density_pool *pool, const struct nb_density *a,
					   double lo, double hi);
NB_API struct nb_density *nb_density_abs(struct nb_density_pool *pool, const struct nb_density *a);
/* `a` moved by t (t copied): the value at p is a's at t's inverse of p, as POV-Ray's
 * transforms move a pattern. Its map point is a's at that point; its bounds over a box are
 * a's over the box's image through the inverse. */
NB_API struct nb_density *nb_density_transform(struct nb_density_pool *pool,
					       const struct nb_density *a,
					       const struct nb_transform *t);
/* A leaf of the caller's own kind: `ops` (eval, eval_n and bounds required, map_point
 * optional; NULL is returned otherwise) and `data`, which the ops find in node->data. Both
 * stay the caller's and must outlive the pool; the ops must be thread-safe as above. */
NB_API struct nb_density *nb_density_custom(struct nb_density_pool *pool,
					    const struct nb_density_ops *ops, const void *data);

/* ---- evaluation ---- */

/* Through the node's ops (thread-safe, allocation-free for the built-in kinds). eval_n: out
 * must not alias x, y, z. bounds: over the box lo..hi (lo <= hi per axis), into *vmin and
 * *vmax. */
NB_API double nb_density_eval(const struct nb_density *d, double x, double y, double z);
NB_API void nb_density_eval_n(const struct nb_density *d, size_t n, const double *x,
			      const double *y, const double *z, double *out);
NB_API void nb_density_bounds(const struct nb_density *d, const double lo[3], const double hi[3],
			      double *vmin, double *vmax);
/* The point nested map entries see (map_point, or p itself when the node has none). */
NB_API void nb_density_map_point(const struct nb_density *d, double x, double y, double z,
				 double q[3]);

/* The gradient of d at (x, y, z) by central differences with step h (> 0) in d's own space:
 * g[a] = (f(p + h e_a) - f(p - h e_a)) / (2 h), in value per unit length of that space.
 * Six evaluations; exact (up to rounding) for a field linear over [p - h, p + h]. The
 * batch form writes g[3*i .. 3*i+2] for point i, bit for bit the one-point form; g must not
 * alias x, y, z. Thread-safe and allocation-free as eval is. */
NB_API void nb_density_gradient(const struct nb_density *d, double x, double y, double z,
				double h, double g[3]);
NB_API void nb_density_gradient_n(const struct nb_density *d, size_t n, const double *x,
				  const double *y, const double *z, double h, double *g);

/* ---- emitters ---- */

/* A density emitter: a source whose density is strength * falloff(r), with r the normalised
 * distance of the point from the source (r = 0 at its centre or axis, r = 1 on its surface):
 *   falloff(r) = (1 - r^2)^2 for r < 1 and 0 beyond (smooth: value and slope vanish at r = 1).
 * Sources of one emitter node add up. Shapes:
 *   SPHERE     centre c, radius R:              r = |p - c| / R
 *   ELLIPSOID  centre c, radii (Rx, Ry, Rz):    r = |((p - c) / radii)|  (per axis)
 *   CYLINDER   segment a..b, radius R:          r = distance to the segment / R (rounded ends)
 * A point set is a list of spheres sharing one radius and strength. The formula is
 * written so a POV-Ray `function {}` can reproduce it exactly. */
enum nb_emitter_shape { NB_EMITTER_SPHERE, NB_EMITTER_ELLIPSOID, NB_EMITTER_CYLINDER };

struct nb_emitter {
	enum nb_emitter_shape shape;
	double center[3];   /* sphere and ellipsoid; cylinder: end a */
	double end[3];      /* cylinder: end b */
	double radius[3];   /* sphere and cylinder use radius[0]; ellipsoid all three (> 0) */
	double strength;    /* default 1 */
};

/* An emitter node summing n sources (copied into the pool). Fails (NULL, err filled,
 * NB_ERR_INVALID) on a radius <= 0 or n < 1; many sources are looked up through a uniform
 * grid, so each point costs only the sources near it. Bounds are exact per box. */
NB_API struct nb_density *nb_density_emitters(struct nb_density_pool *pool,
					      const struct nb_emitter *src, int n,
					      struct nb_error *err);
/* n spheres of one radius and strength at the given points (n xyz triples, copied). */
NB_API struct nb_density *nb_density_point_set(struct nb_density_pool *pool, const double *xyz,
					       int n, double radius, double strength,
					       struct nb_error *err);

/* ---- volume data (grids) ---- */

/* A volume data set held once, in the precision of its file (8, 16 or 32 bits per voxel),
 * x fastest, then y, then z. Values are raw / (2^bits - 1), so in [0, 1]. A grid belongs to
 * the pool it was made in and is read-only once made. */
struct nb_grid;

/* Reads a POV-Ray df3 file (docs/povray-media.md 4.6): a 6-byte header of three big-endian
 * unsigned 16-bit sizes, then big-endian voxels whose size (1, 2 or 4 bytes) follows from
 * the file length. On success *out is the new grid, owned by the pool; on failure *out is
 * NULL and err says why: NB_ERR_IO (the file cannot be read), NB_ERR_FORMAT (with the file
 * name and what is wrong: a length that matches no voxel size, a zero size), NB_ERR_NOMEM. */
NB_API int nb_grid_read_df3(struct nb_density_pool *pool, const char *path, struct nb_grid **out,
			    struct nb_error *err);
/* A grid from memory: nx * ny * nz voxels (x fastest) of `bits` 8, 16 or 32 (unsigned
 * integers in host byte order), copied into the pool. *out as above; NB_ERR_INVALID for a
 * size below 1 or another bit depth. */
NB_API int nb_grid_from_data(struct nb_density_pool *pool, int nx, int ny, int nz, int bits,
			     const void *voxels, struct nb_grid **out, struct nb_error *err);
/* The grid's size in voxels and its bits per voxel (8, 16 or 32); any pointer may be NULL. */
NB_API void nb_grid_size(const struct nb_grid *g, int *nx, int *ny, int *nz, int *bits);
/* Voxel (i, j, k) in [0, 1], indices taken cyclically (-1 is the last). */
NB_API double nb_grid_voxel(const struct nb_grid *g, int i, int j, int k);

/* Filters applied once on load (nimbus extension): *out is a new grid of the same size and
 * precision in the pool (in is unchanged), each voxel replaced by
 *   MEAN      the mean of the (2w+1)^3 neighbourhood, w = width (>= 1);
 *   GAUSSIAN  the separable Gaussian of standard deviation sigma voxels, truncated at
 *             3 sigma;
 *   LAPLACE   v - sigma * (discrete Laplacian: sum of the 6 neighbours - 6 v), a sharpen
 *             for sigma > 0;
 * neighbours clamped to the grid's edge, results clamped to [0, 1] and rounded to the
 * grid's precision. NB_ERR_INVALID for a width outside 1..1000, a sigma outside (0, 300],
 * a strength that is not finite, or an unknown kind; NB_ERR_NOMEM. */
enum nb_grid_filter { NB_GRID_MEAN, NB_GRID_GAUSSIAN, NB_GRID_LAPLACE };
NB_API int nb_grid_filter(struct nb_density_pool *pool, const struct nb_grid *in,
			  enum nb_grid_filter kind, double param, struct nb_grid **out,
			  struct nb_error *err);

/* A density over the unit cube [0,1)^3 from a grid, POV-Ray's `density_file df3 ...
 * interpolate n` exactly (docs/povray-media.md 4.6): n % 10 = 0 nearest voxel, 1 trilinear
 * with samples at cell corners and cyclic neighbours, other values tricubic Catmull-Rom in
 * single precision, clamped to >= 0; 0 outside [0,1)^3. Place it in the world with
 * nb_density_transform. */
NB_API struct nb_density *nb_density_grid(struct nb_density_pool *pool, const struct nb_grid *g,
					  int interpolate);

/* ---- compiled programs ---- */

/* The most points one program call evaluates at once: eval_n over more splits into
 * batches of this size. */
#define NB_DENSITY_BATCH 64

struct nb_density_program;

/* Compiles the tree under root into a flat program. On success *out is the program, which
 * the caller frees with nb_density_program_free (the tree must outlive it); on failure *out
 * is NULL and err says why: NB_ERR_INVALID when the tree is deeper than 256 levels, larger
 * than its limits (the message says which) or has a cycle, NB_ERR_NOMEM. */
NB_API int nb_density_program_new(const struct nb_density *root, struct nb_density_program **out,
				  struct nb_error *err);
/* NULL is allowed. */
NB_API void nb_density_program_free(struct nb_density_program *prog);
/* The same values as nb_density_eval_n on the root, bit for bit, for any n; no allocation;
 * thread-safe. out must not alias x, y, z. */
NB_API void nb_density_program_eval_n(const struct nb_density_program *prog, size_t n,
				      const double *x, const double *y, const double *z, double *out);
NB_API double nb_density_program_eval(const struct nb_density_program *prog, double x, double y,
				      double z);

#ifdef __cplusplus
}
#endif

#endif
