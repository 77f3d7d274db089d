/* pigment.h (private to src/render/): the colour of a pigment at a point.
 *
 * Every pigment's `trans`, a checker's block pigments included, maps its pattern space from
 * world space (scene/scene.h): the parser composes a checker's transforms into its blocks,
 * which gives POV-Ray's rule that blocks are evaluated in the checker's pattern space with
 * their own transforms on top.
 */
#ifndef NB_RENDER_PIGMENT_H
#define NB_RENDER_PIGMENT_H

#include "scene/scene.h"

/* Colour (with filter and transmit) of `pg` at world point p. Thread-safe. */
struct nb_color nb_pigment_eval(const struct nb_pigment *pg, nb_vec3 p);

/* What the texture of `obj` (the scene's default texture when it has none) lets through at
 * world point p, over all its layers: the product of rgb*filter + transmit (shadow rays,
 * POV-Ray's ComputeShadowColour). */
struct nb_rgb nb_texture_through(const struct nb_scene *scene, const struct nb_object *obj,
				 nb_vec3 p);

/* POV-Ray's checker value at a pattern-space point: 0 or 1 (1 selects the second block). */
int nb_pigment_checker(nb_vec3 p);

#endif
