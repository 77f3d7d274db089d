/* bicubic.h (internal): bicubic_patch, POV-Ray 3.7's Bezier patch of 4 x 4 control points
 * (bicubic.c), for the grammar (sdl/parse_bicubic.c) and the tests.
 *
 * POV-Ray never keeps a transform for a patch: every transform moves the control points
 * and the patch is subdivided again. nimbus does the same (nb_bicubic_move), because the
 * subdivision - where it stops, by `flatness`, is measured in world units - decides which
 * flat triangles are hit. The patch is split in halves along u (the first index of cp),
 * along v (the second) or both, down to `flatness` or to max(u_steps, v_steps) levels, and
 * each piece is tested as the two triangles of its corners, with normals and (u, v)
 * interpolated from the exact surface at those corners. The patch has no inside.
 */
#ifndef NB_SCENE_BICUBIC_H
#define NB_SCENE_BICUBIC_H

#include "core/arena.h"
#include "math/transform.h"
#include "math/vec.h"

/* One triangle of a final piece, with what a ray test needs precomputed: the rows of the
 * inverse of the matrix (edge 1, edge 2, unit normal), whose dot products with a point's
 * offset from p0 give its barycentric a, b and its height over the plane. */
struct nb_bicubic_tri {
	nb_vec3 p0;
	nb_vec3 ib[3];
	nb_vec3 n[3];        /* unit surface normals at the corners */
	double u[3], v[3];   /* the corners' patch parameters */
	int ok;              /* 0: degenerate, never hit */
};

/* A piece of the subdivision: the sphere around its control points, and either its
 * children (n_children of them from `first`) or, for a leaf (n_children 0), its two
 * triangles tris[first], tris[first + 1]. */
struct nb_bicubic_node {
	nb_vec3 center;
	double r2;
	int first, n_children;
};

struct nb_bicubic {
	int type;              /* 0 or 1: the same surface (type 0 subdivides for every ray) */
	int u_steps, v_steps;  /* levels of subdivision at most: max of the two */
	double flatness;       /* a piece this close to a plane is not split; 0: never flat */
	double accuracy;       /* read and kept, unused by POV-Ray 3.7 (default 0.01) */
	nb_vec3 cp[4][4];      /* world space */
	double st[4][2];       /* uv_vectors: texture (u, v) at the corners (0,0) (1,0) (1,1)
	                          (0,1) of (v, u); default the unit square */
	/* The subdivision, nodes[0] the root; NULL until built (nb_bicubic_setup, which
	 * nb_scene_prepare calls through nb_bicubic_prepare) or when it would be too large.
	 * Without it rays subdivide on the fly, which gives the same hits. */
	struct nb_bicubic_node *nodes;
	struct nb_bicubic_tri *tris;
	int n_nodes, n_tris;
	int tried;             /* nb_bicubic_setup ran for these control points */
};

/* Defaults of a new patch (POV-Ray's: type -1, which the parser must replace, steps 0,
 * flatness 0, accuracy 0.01, the unit square of uv_vectors); cp is left alone. */
void nb_bicubic_init(struct nb_bicubic *b);
/* Subdivides b (type, steps, flatness and cp set) into its tree, in `arena`. Returns 0, or
 * -1 when out of memory. */
int nb_bicubic_setup(struct nb_bicubic *b, struct nb_arena *arena);
/* A copy of b in `arena` with its control points moved by t, not yet subdivided; NULL
 * when out of memory. */
struct nb_bicubic *nb_bicubic_moved(const struct nb_bicubic *b, const struct nb_transform *t,
				    struct nb_arena *arena);

/* The surface point and unit normal at patch parameters (u, v) (POV-Ray's bezier_value:
 * the normal is <1, 0, 0> where the tangents are parallel). */
void nb_bicubic_eval(const nb_vec3 cp[4][4], double u, double v, nb_vec3 *p, nb_vec3 *n);

/* One hit of a ray: depth, the interpolated unit normal and the texture (u, v). */
struct nb_bicubic_hit {
	double t;
	nb_vec3 n;
	double uv[2];
};
/* Calls hit(user, h) for every triangle the ray (o, d), d of unit length, meets at depth
 * >= 1e-5, in POV-Ray's order; a non-zero return from hit stops and is returned. */
int nb_bicubic_trace(const struct nb_bicubic *b, nb_vec3 o, nb_vec3 d,
		     int (*hit)(void *user, const struct nb_bicubic_hit *h), void *user);

#endif
