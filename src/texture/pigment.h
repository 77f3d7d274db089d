/* pigment.h: pigments as POV-Ray 3.7's Compute_Pigment evaluates them: a solid colour, or a
 * pattern (a density of the pattern engine) looked up in a colour map, pigment map, block
 * list or `average` - a transfer function over a pattern, with the map search of
 * volume/map.h that density maps use too - or an image map.
 *
 * Evaluation points. A pattern pigment first moves the point through its own warp chain
 * (nb_pattern_warp); the entries of its map are then evaluated at that warped point, not at
 * the world point, exactly as POV-Ray does: a parent's transforms and turbulence reach its
 * entries without being copied into them (`pigment { gradient y pigment_map {[0 checker
 * ...]} scale 2 }` has checker squares of size 2 in POV-Ray, measured). The grammar must not
 * push a parent's warps into its map entries.
 *
 * Included by the texture module, the scene structures, the renderer and the grammar.
 * Pigments are plain data in the scene's arena; evaluation is thread-safe and allocates
 * nothing.
 */
#ifndef NB_TEXTURE_PIGMENT_H
#define NB_TEXTURE_PIGMENT_H

#include "math/vec.h"
#include "pattern/pattern.h"
#include "texture/image_map.h"
#include "volume/map.h"

enum nb_pigment_kind {
	NB_PIGMENT_SOLID,   /* `color` */
	NB_PIGMENT_PATTERN, /* a pattern looked up in `map` (color_map/pigment_map/list/average) */
	NB_PIGMENT_IMAGE,   /* `image_map` placed by `pattern`'s warps */
	NB_PIGMENT_UV       /* `uv_mapping PIGMENT`: `uv` at the hit's (u, v, 0) */
};

struct nb_pigment {
	enum nb_pigment_kind kind;
	struct nb_color color;            /* NB_PIGMENT_SOLID */
	struct nb_pattern pattern;        /* NB_PIGMENT_PATTERN and NB_PIGMENT_IMAGE: the pattern
	                                     and its warp chain (transforms are warps) */
	const struct nb_map *map;         /* NB_PIGMENT_PATTERN; NULL = the pattern's default map
	                                     (nb_map_pov_default) */
	const struct nb_image_map *image; /* NB_PIGMENT_IMAGE */
	struct nb_color quick_color;      /* `quick_color`: used in place of the pigment at
	                                     render quality +Q5 and below */
	int has_quick_color;
	const struct nb_pigment *uv;      /* NB_PIGMENT_UV: evaluated at the uv point, the
	                                     pattern's warps unused (POV-Ray's UV_MAP_PATTERN) */
};

/* Colour (with filter and transmit) of `pg` at world point p (NULL: black). */
struct nb_color nb_pigment_eval(const struct nb_pigment *pg, nb_vec3 p);
/* POV-Ray uses a pigment's quick_color in its place at render quality +Q5 and below
 * (measured: +Q6 and up ignore it). */
#define NB_QUICK_COLOR_QUALITY 5
/* nb_pigment_eval at render quality `quality` (+Qn): quick colours below +Q6. */
struct nb_color nb_pigment_eval_quality(const struct nb_pigment *pg, nb_vec3 p, int quality);
/* nb_pigment_eval_quality at a surface hit: slope and aoi read `surface`, uv_mapping
 * pigments its uv coordinates (NULL: as nb_pigment_eval_quality, slope and aoi 0 and
 * uv_mapping at (x, y, 0) of p). */
struct nb_pattern_surface;
struct nb_color nb_pigment_eval_surface(const struct nb_pigment *pg, nb_vec3 p, int quality,
					const struct nb_pattern_surface *surface);

#endif
