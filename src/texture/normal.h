/* normal.h: surface normal perturbation as POV-Ray 3.7's Perturb_Normal computes it: the
 * normal-only patterns with their own formulas (bumps, dents, wrinkles, ripples, waves,
 * quilted), every other pattern by the slope of its value, slope_map, normal_map,
 * `average` and bump_map.
 *
 * Included by the texture module, the scene structures, the renderer and the grammar.
 * Normals are plain data in the scene's arena; evaluation is thread-safe and allocates
 * nothing.
 */
#ifndef NB_TEXTURE_NORMAL_H
#define NB_TEXTURE_NORMAL_H

#include "math/vec.h"
#include "pattern/pattern.h"
#include "texture/image_map.h"
#include "volume/map.h"

/* A perturbation. `pattern` gives the shape: bumps, dents, ripples, waves and wrinkles have
 * POV-Ray's own normal formulas; every other pattern perturbs by the slope of its value
 * (sampled at `accuracy`), through `map` when a slope_map or normal_map is given. */
struct nb_normal {
	struct nb_pattern pattern;
	double amount;        /* bump_size / the float after the pattern keyword; default 0.5 */
	float accuracy;       /* default 0.02 */
	const struct nb_map *map; /* NB_MAP_NORMAL, NB_MAP_SLOPE or NULL */
	int no_bump_scale;
	int is_bump_map;      /* bump_map { png ... }: `image` holds the picture */
	const struct nb_image_map *image;
	int bump_use_index;   /* bump_map use_color/use_index */
	/* `uv_mapping NORMAL`: the normal to use instead, at the hit's uv point (u, v, 0)
	 * (POV-Ray's UV_MAP_PATTERN); NULL for none. Never transformed (as in POV-Ray). */
	struct nb_normal *uv;
};

/* The shading normal `n` (unit, world space) perturbed by `nm` at world point p (POV-Ray's
 * Perturb_Normal, its Warp_Normal/UnWarp_Normal included): bumps, dents, ripples, waves,
 * wrinkles and quilted with their own formulas, every other pattern by the slope of its
 * value sampled around p at `accuracy` (through slope_map), normal_map entries blended,
 * average, bump_map (the slope of the image's greyscale between neighbouring pixels).
 * Returns a unit vector unless `no_bump_scale` asks for the raw one. NULL nm: n. */
nb_vec3 nb_normal_perturb(const struct nb_normal *nm, nb_vec3 n, nb_vec3 p);

/* Normal `n` carried into the pattern space of `pat` (the transposed linear part of its
 * transform warps, POV-Ray's Warp_Normal) and back (UnWarp_Normal); both normalise unless
 * `raw`. */
nb_vec3 nb_normal_warp(const struct nb_pattern *pat, nb_vec3 n, int raw);
nb_vec3 nb_normal_unwarp(const struct nb_pattern *pat, nb_vec3 n, int raw);

#endif
