/* material_map.h: POV-Ray 3.7's `material_map { png "file" options texture {} ... }`, a
 * picture choosing among textures: a pattern source (an NB_PAT_CALLBACK of pattern.h,
 * frequency 0) whose value is the number of the texture a point takes, used with a list
 * of the textures. Plain data in the scene's arena; thread-safe, allocation-free. */
#ifndef NB_TEXTURE_MATERIAL_MAP_H
#define NB_TEXTURE_MATERIAL_MAP_H

#include "texture/image_map.h"

struct nb_material_map {
	struct nb_image_map map; /* the file, mapping and once (no interpolation) */
	int n;                   /* the number of textures, at least 1 */
};

/* nb_pattern_fn for material_map: `data` is a struct nb_material_map. The number is the
 * palette index of the pixel at q (of a palette image), else (int)(255 red) of its file
 * value; 0 off a `once` picture; a number above n is taken modulo n, and n itself (or
 * anything past the last texture) means the last texture. Returns 0 .. n - 1. */
double nb_material_map_value(const void *data, nb_vec3 q);

#endif
