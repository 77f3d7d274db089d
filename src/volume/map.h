/* map.h: POV-Ray's blend maps, the lookup half of every transfer function: a pattern value
 * chooses among the entries and blends the two around it. One search serves colour,
 * pigment, normal, slope, texture and density maps (pigments, normals and textures in
 * src/texture/, density maps in transfer.c), so a `pigment { P }` and a `density { P }`
 * with the same map give the same colour, and POV-Ray's default maps live here once.
 *
 * Included by volume/transfer.c, the texture module (src/texture/) and the scene structures
 * (scene/scene.h), and through them by the grammar; evaluation is thread-safe and
 * allocation-free.
 */
#ifndef NB_VOLUME_MAP_H
#define NB_VOLUME_MAP_H

#include <math.h>
#include <stddef.h>

#include "math/vec.h"
#include "pattern/pattern.h"

/* What a map's entries carry. Pigment, normal and texture entries point to the texture
 * module's structures (src/texture/), which this module never looks into. */
enum nb_map_kind {
	NB_MAP_COLOR,   /* `color_map`, a block pattern's colour list, `density_map` of colours */
	NB_MAP_PIGMENT, /* `pigment_map` */
	NB_MAP_NORMAL,  /* `normal_map` */
	NB_MAP_SLOPE,   /* `slope_map`: (height, slope) pairs */
	NB_MAP_TEXTURE  /* `texture_map` */
};

struct nb_pigment;
struct nb_normal;
struct nb_texture;

/* Entry values are 32-bit floats, as POV-Ray stores them (docs/povray-media.md 4.2). */
struct nb_map_entry {
	float value;
	struct nb_color color;
	double slope[2];
	struct nb_pigment *pigment;
	struct nb_normal *normal;
	struct nb_texture *texture;
};

/* Entries as written (normally ascending; POV-Ray accepts them out of order). A block pattern's list (`checker pigment {A}
 * pigment {B}`) and an `average`'s entries have is_list set: no blending. */
struct nb_map {
	enum nb_map_kind kind;
	int n;
	struct nb_map_entry *entries;
	int is_list;
};

/* Where a value falls in a map: the entries `prev` and `cur` around it and their weights
 * (w_prev + w_cur = 1; prev == cur with w_cur = 1 when nothing is blended). */
struct nb_map_pick {
	int prev, cur;
	double w_prev, w_cur;
};

/* POV-Ray's blend-map search over n >= 1 values spaced `stride` bytes apart (the `value`
 * member of an array of entries of any struct), so every kind of map, and the transfer
 * functions' entries, share it. A value below the first entry takes the first, at or above
 * the last the last; otherwise the scan from the first entry stops at the first value at or
 * above v and blends it linearly with the one before it (so with entries out of order, as
 * POV-Ray allows, the entries the scan passes are skipped), the
 * values compared as doubles against the float entries; equal neighbours make a step
 * (docs/povray-media.md 4.1). A list selects entry clamp(floor(v), 0, n-1) without
 * blending; NaN selects the first entry (both ways). Inline: media look colour maps up at
 * every sample. */
static inline struct nb_map_pick nb_map_search_values(const float *values, size_t stride, int n,
						      int is_list, double v)
{
#define NB_MAP_VALUE(i) (*(const float *)(const void *)((const char *)values + (size_t)(i) * stride))
	const int last = n - 1;
	struct nb_map_pick k = {0, 0, 0.0, 1.0};
	if (is_list) {
		double f = floor(v);
		k.prev = k.cur = !(f > 0.0) ? 0 : f >= (double)last ? last : (int)f;
		return k;
	}
	if (v >= (double)NB_MAP_VALUE(last)) {
		k.prev = k.cur = last;
		return k;
	}
	int i = 0;
	while (v > (double)NB_MAP_VALUE(i))
		i++;
	k.cur = i;
	k.prev = i > 0 ? i - 1 : 0;
	if (k.prev != k.cur) {
		double a = NB_MAP_VALUE(k.prev), b = NB_MAP_VALUE(k.cur);
		k.w_cur = (v - a) / (b - a);
		k.w_prev = 1.0 - k.w_cur;
	}
	return k;
#undef NB_MAP_VALUE
}

/* The search over a scene map (n >= 1). */
static inline struct nb_map_pick nb_map_search(const struct nb_map *map, double v)
{
	return nb_map_search_values(&map->entries[0].value, sizeof map->entries[0], map->n,
				    map->is_list, v);
}

/* The colour map POV-Ray gives a pattern of `kind` that has none, for pigments and
 * densities alike (docs/povray-media.md 4.2, measured with povray: `function { pigment
 * { P } }` against `function { pattern { P } }`): a grey ramp for most patterns, coloured
 * maps for bozo, wood, marble, agate, radial and mandel, block colours (a list) for
 * checker, brick and hexagon. A static map: never NULL, never freed. */
const struct nb_map *nb_map_pov_default(enum nb_pattern_kind kind);
/* The kind whose default map a pattern without a map gets: its own kind, except mandel with
 * an exponent other than 2, which has the grey ramp (NB_PAT_NONE's). */
enum nb_pattern_kind nb_map_default_kind(const struct nb_pattern *pat);

#endif
