/* rainbow.h (private to src/render/): POV-Ray 3.7's rainbows (Trace::ComputeRainbow),
 * applied by the tracer to every ray that is not a shadow ray, after the surface or the
 * sky and before atmospheric media and fog. */
#ifndef NB_RENDER_RAINBOW_H
#define NB_RENDER_RAINBOW_H

#include "render/render_int.h"

/* Whether rainbow `rb` colours a ray of unit direction d, and with what: the direction's
 * angle around the antisolar direction, measured from `up`, must be within arc_angle, the
 * direction must be in the antisolar half-space, and its colour-map index (its angle to
 * the antisolar direction, from the band's inner edge, in band widths), moved by
 * jitter * (2u - 1) when jitter > 0 (u in [0, 1)), must lie in [0, 1 - 1e-10]. Then
 * *color is the colour map at *index and *fade the falloff (0 inside falloff_angle,
 * rising smoothly as 3s^2 - 2s^3 to 1 at arc_angle), and 1 is returned; else 0. The
 * rainbow must have a colour map and a non-zero distance and width (nb_rainbow_apply skips
 * others). Thread-safe. */
int nb_rainbow_lookup(const struct nb_rainbow *rb, nb_vec3 d, double u, int quality,
		      double *index, double *fade, struct nb_color *color);

/* Applies every rainbow of the scene to the colour arriving along `ray` (unit direction)
 * from `depth` away (the surface hit, or 2e10 for a ray that hits nothing). Each rainbow
 * that colours the ray (nb_rainbow_lookup) with colour C (filter F, transmit T) weighs
 * the incoming colour by k = max(exp(-depth/distance), fade (1 - T) + T) and adds
 * (1 - k) C, the incoming colour filtered by C with filter F (1 - k); the result is the
 * mean over those rainbows, and *transm is multiplied by every k T. Nothing happens below
 * +Q9, for a shadow ray, or when an interior in `inside` is not hollow, as in POV-Ray.
 * Thread-safe; no allocation. */
void nb_rainbow_apply(const struct nb_tracer *t, const struct nb_interiors *inside,
		      const struct nb_ray *ray, double depth, struct nb_rgb *col, double *transm);

#endif
