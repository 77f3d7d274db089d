/* hfield.h (internal): POV-Ray 3.7's height_field, for the grammar that builds one; the
 * geometry (intersect, inside, normal, bbox) is shape_int.h's.
 *
 * A height field is a grid of nx by nz 16-bit heights. In its grid space point (x, z) of
 * the grid sits at x = column, z = row, y = height (0..65535), and the object's transform
 * starts with POV-Ray's scale <1/(nx-1), 1/65536, 1/(nz-1)>, so the field fills the unit
 * cube. Each cell (x..x+1, z..z+1) is two triangles split along the diagonal from
 * (x+1, z) to (x, z+1): the one holding corner (x, z) where s + t <= 1, the other holding
 * (x+1, z+1). Row z = 0 is the picture's bottom row. The data lives in the scene's arena
 * and is read-only once built, so copies of the object share it.
 * docs/povray-behaviour.md ("Height fields") says what is POV-Ray's and how it was found.
 */
#ifndef NB_HFIELD_H
#define NB_HFIELD_H

#include <stdint.h>

#include "core/arena.h"
#include "scene/scene.h"

/* A rectangle of cells xmin..xmax by zmin..zmax with the heights over it (plus
 * POV-Ray's 0.001 margin; ymin is at least the water level). */
struct nb_hfield_block {
	int xmin, xmax, zmin, zmax;
	double ymin, ymax;
};

struct nb_hfield {
	int nx, nz;                 /* grid points: the picture's width and height (>= 2) */
	const uint16_t *map;        /* nz rows of nx heights, row z at map + z * nx */
	const int16_t (*normals)[3];/* `smooth`: each point's normal times 32767, else NULL */
	int min_y, max_y;           /* lowest and highest height */
	nb_vec3 lo, hi;             /* the grid-space bounding box: y from the water level
	                               (or the lowest height) - 0.001 to the highest + 0.001 */
	/* POV-Ray's block grid for `hierarchy`: bx by bz blocks of bw_x by bw_z points,
	 * rows of bx; `whole` is the one block used without it. */
	int bx, bz, bw_x, bw_z;
	const struct nb_hfield_block *blocks;
	struct nb_hfield_block whole;
};

/* Builds the height field of nx by nz heights (row z = 0 first, copied) with `water` the
 * water_level as written (a fraction of the full height; 0 for none) and normals when
 * `smooth`. Returns NULL when out of memory or when nx or nz is below 2. */
struct nb_hfield *nb_hfield_new(struct nb_arena *arena, int nx, int nz, const uint16_t *heights,
				double water, int smooth);

/* Sets o (kind NB_SHAPE_HFIELD) to show `hf`: its grid-to-unit-cube scale becomes the
 * start of o->trans (textures do not follow it), `hierarchy` on. Returns 0, or -1 when out
 * of memory. */
int nb_hfield_attach(struct nb_object *o, struct nb_arena *arena, const struct nb_hfield *hf);

#endif
