/* transfer.h: transfer functions, the second building block of participating media.
 *
 * A transfer function turns a density value v into renderable values: here an RGB triple
 * (linear, unitless: it multiplies a medium's absorption, emission and scattering). Kinds:
 *   CONSTANT  one colour whatever v is (POV-Ray's `density { rgb c }`): the density is not
 *             even evaluated, so to scale a colour by a density use a COLOR_MAP from 0 to the
 *             colour, or no transfer at all (NULL: the grey ramp, v as it is);
 *   COLOR_MAP entries (value, colour) in ascending order: below the first entry the first colour,
 *             at or above the last the last, in between the two neighbours blended linearly by
 *             v; entries out of order are kept and searched as POV-Ray searches them (the
 *             first entry at or above v, scanning from the first) (POV-Ray's color_map/density_map, docs/povray-media.md 4.1 step 5; entry values
 *             are 32-bit floats, as in POV-Ray). A "list" map selects entry clamp(floor(v), 0,
 *             n-1) without blending (POV-Ray's block patterns: checker, brick, hexagon);
 *   MAPPED    the same search, but each entry is a nested (density, transfer) pair: the two
 *             entries around v are evaluated at the point and blended (density_map with
 *             nested density {} blocks);
 *   GENERAL   a weighted sum of (density, transfer) pairs, weights normalised by their sum
 *             (POV-Ray's `average`): v is not used.
 * Kinds compose to any depth. POV-Ray's default maps are built by nb_transfer_pov_default.
 *
 * A (density, transfer) pair is an RGB density: struct nb_density_rgb, POV-Ray's `density {}`
 * block. Its value at p is transfer(density(p)) where nested entries are evaluated at
 * nb_density_map_point(density, p); a NULL transfer is the grey ramp (rgb v, v), POV-Ray's
 * default map for most patterns; a NULL density is the constant 0.
 *
 * Ownership: transfer functions are allocated from the density pool (density.h) and freed
 * with it; the nested pairs they hold are not copied and must outlive them (they do when
 * they come from the same pool). Building is single-threaded; once built they are
 * read-only, and evaluation is thread-safe and allocates nothing. Colours are
 * single-precision floats, as POV-Ray's are.
 */
#ifndef NIMBUS_TRANSFER_H
#define NIMBUS_TRANSFER_H

#include <stddef.h>

#include "nimbus/density.h"

#ifdef __cplusplus
extern "C" {
#endif

enum nb_transfer_kind {
	NB_TRANSFER_CONSTANT,
	NB_TRANSFER_COLOR_MAP,
	NB_TRANSFER_MAPPED,
	NB_TRANSFER_GENERAL
};

struct nb_transfer;

struct nb_density_rgb {
	const struct nb_density *density; /* NULL = the constant 0 */
	const struct nb_transfer *transfer;
};

struct nb_transfer_entry {
	float value;                /* COLOR_MAP and MAPPED: the entry's density value;
	                               GENERAL: its weight */
	float rgb[3];               /* COLOR_MAP */
	struct nb_density_rgb pair; /* MAPPED and GENERAL */
};

struct nb_transfer {
	enum nb_transfer_kind kind;
	float rgb[3];               /* CONSTANT */
	const struct nb_transfer_entry *entries;
	int n;
	int is_list;                /* COLOR_MAP and MAPPED: block selection, no blending */
};

/* Constructors (entries copied into the pool; n >= 1; rgb is copied). nb_transfer_constant
 * returns NULL only when out of memory. nb_transfer_new fails with NULL and err filled:
 * NB_ERR_INVALID on no entries, an unknown kind or a GENERAL total weight of 0 (equal values
 * in COLOR_MAP and MAPPED make a step; values out of order are accepted, as in POV-Ray); NB_ERR_NOMEM. is_list (COLOR_MAP and MAPPED) selects blocks
 * without blending; CONSTANT takes entries[0].rgb. */
NB_API struct nb_transfer *nb_transfer_constant(struct nb_density_pool *pool, const float rgb[3]);
NB_API struct nb_transfer *nb_transfer_new(struct nb_density_pool *pool, enum nb_transfer_kind kind,
					   const struct nb_transfer_entry *entries, int n, int is_list,
					   struct nb_error *err);

/* POV-Ray's default map for a pattern without one (docs/povray-media.md 4.2), by POV-Ray's
 * pattern name ("bozo", "granite", "wood", ...): a grey ramp for most, the coloured maps for
 * bozo, wood, marble, agate, radial and mandel; for checker, brick and hexagon the block
 * colours of their pigments (POV-Ray itself refuses a density of those patterns without
 * entries). Unknown names get the grey ramp. NULL only when out of memory. */
NB_API const struct nb_transfer *nb_transfer_pov_default(struct nb_density_pool *pool,
							 const char *pattern);

/* The transfer at density value v and point (x, y, z) (used by MAPPED and GENERAL entries,
 * which evaluate their nested pairs there); tf NULL is the grey ramp. */
NB_API void nb_transfer_eval(const struct nb_transfer *tf, double v, double x, double y, double z,
			     float rgb[3]);
/* The same over n points: rgb[3*i .. 3*i+2] for point i, bit for bit nb_transfer_eval. */
NB_API void nb_transfer_eval_n(const struct nb_transfer *tf, size_t n, const double *v,
			       const double *x, const double *y, const double *z, float *rgb);

/* An RGB density at one point and over n points (structure of arrays in, rgb triples out). */
NB_API void nb_density_rgb_eval(const struct nb_density_rgb *d, double x, double y, double z,
				float rgb[3]);
NB_API void nb_density_rgb_eval_n(const struct nb_density_rgb *d, size_t n, const double *x,
				  const double *y, const double *z, float *rgb);

#ifdef __cplusplus
}
#endif

#endif
