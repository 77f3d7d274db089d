/* transform.h: affine transforms as POV-Ray builds them. The type and its constructors are
 * public (nimbus/vector.h); this adds what only the library uses. Included by every module
 * that places things. */
#ifndef NB_TRANSFORM_H
#define NB_TRANSFORM_H

#include "math/vec.h"
#include "nimbus/vector.h"

/* POV-Ray's Compute_Coordinate_Transform with its rounding: scale <radius, radius, length>,
 * then the rotation taking z to the unit vector `up` (about <-up.y, up.x, 0> by acos(up.z),
 * or about x when up is within EPSILON of +-z), then the translation to `origin`. Cones,
 * cylinders and discs are solved in this frame, so coincident surfaces round as in
 * POV-Ray. */
void nb_transform_coordinate_frame(struct nb_transform *t, nb_vec3 origin, nb_vec3 up,
				   double radius, double length);

/* Box enclosing the image of box b under t. */
struct nb_bbox nb_transform_bbox(const struct nb_transform *t, struct nb_bbox b);

#endif
