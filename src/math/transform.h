/* transform.h: affine transforms as POV-Ray builds them (translate, rotate, scale, matrix),
 * stored with their inverse. Points are row vectors in POV-Ray's convention, but the API
 * only speaks of "apply" and "apply inverse", so callers never see the layout. */
#ifndef NB_TRANSFORM_H
#define NB_TRANSFORM_H

#include "math/vec.h"

/* m maps local to world: world = m * local (column-vector maths, m[row][col], last row is
 * 0 0 0 1); inv maps world to local. */
struct nb_transform {
	double m[4][4];
	double inv[4][4];
};

void nb_transform_identity(struct nb_transform *t);
/* Each constructor overwrites *t. rotate takes degrees and rotates about x, then y, then z,
 * left-handed as POV-Ray does. */
void nb_transform_translate(struct nb_transform *t, nb_vec3 v);
void nb_transform_scale(struct nb_transform *t, nb_vec3 v);
void nb_transform_rotate(struct nb_transform *t, nb_vec3 degrees);
/* POV-Ray's `matrix <a00,a01,a02, a10,a11,a12, a20,a21,a22, a30,a31,a32>`: the 12 values
 * in SDL order. Returns 0 on success, -1 if the matrix is singular. */
int nb_transform_matrix(struct nb_transform *t, const double v[12]);
/* Rotation that takes `from` onto `to` is not needed; `axis_rotate` is: degrees about axis. */
void nb_transform_axis_rotate(struct nb_transform *t, nb_vec3 axis, double degrees);

/* *t = b after a: first a is applied, then b (POV-Ray's order of modifiers). */
void nb_transform_compose(struct nb_transform *t, const struct nb_transform *a,
			  const struct nb_transform *b);
/* Swaps m and inv (POV-Ray's `inverse` in a transform block). */
void nb_transform_invert(struct nb_transform *t);

nb_vec3 nb_transform_point(const struct nb_transform *t, nb_vec3 p);
nb_vec3 nb_transform_direction(const struct nb_transform *t, nb_vec3 d);
nb_vec3 nb_transform_inv_point(const struct nb_transform *t, nb_vec3 p);
nb_vec3 nb_transform_inv_direction(const struct nb_transform *t, nb_vec3 d);
/* Normals transform by the inverse transpose; the result is not normalised. */
nb_vec3 nb_transform_normal(const struct nb_transform *t, nb_vec3 n);
/* Box enclosing the image of box b under t. */
struct nb_bbox nb_transform_bbox(const struct nb_transform *t, struct nb_bbox b);

#endif
