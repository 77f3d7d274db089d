/* pigment.h (private to src/render/): the colour of a pigment at a point.
 *
 * A top-level pigment's `trans` maps its pattern space from world space. The block pigments
 * of a checker are evaluated, as in POV-Ray, at the checker's pattern-space point, so their
 * own `trans` is relative to the checker's pattern space: a transform written after the
 * checker moves the whole checker, its blocks included, and is stored on the checker only.
 */
#ifndef NB_RENDER_PIGMENT_H
#define NB_RENDER_PIGMENT_H

#include "scene/scene.h"

/* Colour (with filter and transmit) of `pg` at world point p. Thread-safe. */
struct nb_color nb_pigment_eval(const struct nb_pigment *pg, nb_vec3 p);

/* POV-Ray's checker value at a pattern-space point: 0 or 1 (1 selects the second block). */
int nb_pigment_checker(nb_vec3 p);

#endif
