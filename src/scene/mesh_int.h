/* mesh_int.h (private to mesh.c and mesh_tree.c): a mesh's arrays and its bounding tree. */
#ifndef NB_MESH_INT_H
#define NB_MESH_INT_H

#include "scene/shape_int.h"

/* One face, about 40 bytes: vertex indices in POV-Ray's order, the single-precision plane
 * normal (zero for a degenerate face) and the double distance. */
struct nb_mesh_tri {
	double dist;
	float normal[3];
	int v[3];
	unsigned char axis, vaxis, smooth;
};

/* Per face, only in meshes with smooth faces. */
struct nb_mesh_smooth {
	nb_vec3 perp;
	int n[3];
};

/* A tree node: a float box rounded outwards; an interior node's first child follows it
 * and the second is at `index`, a leaf holds perm[index .. index + count). */
struct nb_mesh_node {
	float lo[3], hi[3];
	int index, count;
};

struct nb_mesh {
	int n_tris, n_verts;
	struct nb_mesh_tri *tri;
	float (*vert)[3];
	float (*nrm)[3];              /* vertex normals, NULL without smooth faces */
	struct nb_mesh_smooth *smooth; /* per face, NULL without smooth faces */
	double (*uv)[2];              /* NULL when every face uses uv 0 (then uv0) */
	int (*uvi)[3];
	double uv0[2];
	int *tex;                     /* per face texture index (-1: none), or NULL */
	int (*tex23)[2];              /* per face 2nd and 3rd (-1: one texture), or NULL */
	int has_inside;
	nb_vec3 inside;               /* unit */
	struct nb_mesh_node *nodes;
	int n_nodes;
	int *perm;                    /* face indices in leaf order */
};

/* Builds m's tree in `arena`; 0, or -1 when out of memory. */
int nb_mesh_tree_build(struct nb_mesh *m, struct nb_arena *arena);
/* The box of all vertices (local space). */
struct nb_bbox nb_mesh_tree_bounds(const struct nb_mesh *m);
/* Calls hit(user, face, depth) for every face the local ray (unit d) meets at depth <=
 * tmax, nearer boxes first; with `nearest`, boxes farther than the nearest hit so far are
 * skipped. A non-zero return from hit stops the walk and is returned. */
int nb_mesh_tree_walk(const struct nb_mesh *m, nb_vec3 o, nb_vec3 d, double tmax, int nearest,
		      int (*hit)(void *user, int face, double depth), void *user);
/* POV-Ray's test of one face (nb_tri_hit on the face's data). */
int nb_mesh_tri_hit(const struct nb_mesh *m, int i, nb_vec3 o, nb_vec3 d, double *depth);

#endif
