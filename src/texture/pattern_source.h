/* pattern_source.h: pigments and pictures as pattern values, POV-Ray 3.7's pigment_pattern
 * and image_pattern: NB_PAT_CALLBACK sources (pattern.h) whose raw value is a grey in
 * [0, 1], then shaped by the pattern's frequency, phase and wave like any other.
 *
 * Included by the grammar that builds them. The data are plain, in the scene's arena,
 * read-only while rendering; evaluation is thread-safe and allocates nothing.
 */
#ifndef NB_TEXTURE_PATTERN_SOURCE_H
#define NB_TEXTURE_PATTERN_SOURCE_H

#include "texture/pigment.h"

/* What an image_pattern reads from each pixel (POV-Ray's `use_colour`, the default, and
 * `use_alpha`; `use_index` reads the colour too: POV-Ray takes palette indices only when no
 * use_* is set, which image_pattern never allows). */
enum nb_image_use { NB_IMAGE_USE_COLOUR, NB_IMAGE_USE_INDEX, NB_IMAGE_USE_ALPHA };

struct nb_image_pattern {
	struct nb_image_map map; /* the file, mapping, once and interpolation */
	enum nb_image_use use;
};

/* nb_pattern_fn for pigment_pattern: `data` is a struct nb_pigment, evaluated at the point
 * the pattern's warps produced; the value is the greyscale 0.297 r + 0.589 g + 0.114 b of
 * its colour (filter and transmit play no part), 0 where an image_map pigment's `once`
 * leaves the point off the picture. */
double nb_pigment_pattern_value(const void *data, nb_vec3 q);

/* nb_pattern_fn for image_pattern: `data` is a struct nb_image_pattern. The grey of the
 * pixel's file values (not gamma-decoded), or its transmit under use_alpha (the red value
 * when the file has no alpha), clamped to [0, 1]; 0 off a `once` picture. */
double nb_image_pattern_value(const void *data, nb_vec3 q);

#endif
