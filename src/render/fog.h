/* fog.h (private to src/render/): POV-Ray 3.7's fog (Trace::ComputeFog), applied by the
 * tracer to a ray segment after its atmospheric media. */
#ifndef NB_RENDER_FOG_H
#define NB_RENDER_FOG_H

#include "render/render_int.h"

/* Applies every fog of the scene to the light arriving along `ray` (unit direction) over
 * [0, depth]: depth is the distance to the surface that ends the segment, or 2e10
 * (NB_BOUND_HUGE) for a ray that hits nothing, which POV-Ray fogs like any other.
 *
 * With sum_att the product of every fog's attenuation and sum_col the sum of every fog's
 * colour weighted by (1 - its attenuation), *col becomes sum_col + sum_att * *col and
 * *transm is multiplied by sum_att's greyscale. Nothing happens below +Q9 or when an
 * interior in `inside` (the interiors the ray is in) is not hollow, as in POV-Ray, where a
 * solid object placed in fog holds none. Thread-safe; no allocation. */
void nb_fog_apply(const struct nb_tracer *t, const struct nb_interiors *inside,
		  const struct nb_ray *ray, double depth, struct nb_rgb *col, double *transm);

/* The same for a piece of a shadow ray towards a light with media_interaction and
 * media_attenuation (POV-Ray's ComputeShadowMedia): the fogs' attenuation only. */
void nb_fog_shadow(const struct nb_tracer *t, const struct nb_interiors *inside,
		   const struct nb_ray *ray, double depth, struct nb_rgb *light);

#endif
