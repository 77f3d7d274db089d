/* volume_int.h: what volume.c (volumes: making, walking, info) and volume_density.c (the
 * volume density: sampling, bounds) share; private to src/volume/.
 *
 * A volume is one NanoVDB grid of float or vec3f values in pool memory, read from C through
 * PNanoVDB.h. Every inactive value in it equals the background (io/vdb.h), so a value read
 * at any index is what the density sees there.
 */
#ifndef NB_VOLUME_VOLUME_INT_H
#define NB_VOLUME_VOLUME_INT_H

#include <stdint.h>

#define PNANOVDB_C
#include <nanovdb/PNanoVDB.h>

#include "nimbus/volume.h"

struct nb_volume {
	pnanovdb_buf_t buf;
	pnanovdb_grid_type_t type; /* PNANOVDB_GRID_TYPE_FLOAT or _VEC3F */
	pnanovdb_root_handle_t root;
	double m[12];              /* index to world, row-major 3x4 */
	double inv[12];            /* world to index */
	struct nb_volume_info info;
	/* Per internal node (indexed by its offset from the first node of its level, over the
	 * level's node size), NB_VOL_* flags: whether it holds inactive space somewhere (an
	 * inactive tile, or a descendant leaf with an inactive voxel), so bounds over a box
	 * holding the whole node must include the background, and whether it holds any
	 * active value (only then are its statistics meaningful). */
	pnanovdb_address_t upper_base, lower_base;
	pnanovdb_uint32_t upper_size, lower_size;
	const unsigned char *upper_flags, *lower_flags;
	/* The block table (volume_table.c), NULL when not made: entry
	 * ((bx - lo[0]) * sx + (by - lo[1]) * sy + bz - lo[2]) for block (bx, by, bz) = index >> 3
	 * is the address of the block's values (its leaf's 512, z fastest), or of the one value
	 * covering it, tagged NB_VOL_CONST. It covers the active box and one block more. */
	const uintptr_t *table;
	int table_lo[3], table_n[3];
	size_t table_sx, table_sy;
};

enum { NB_VOL_SPARSE = 1, NB_VOL_ACTIVE = 2 };

/* The tag of a block table entry whose block holds one value throughout. */
enum { NB_VOL_CONST = 1 };

/* Makes v's block table (adding it to info.bytes), unless it would exceed
 * max(4 MiB, grid_bytes / 4) or memory runs out: then v->table stays NULL. */
void nb_volume_table_build(struct nb_density_pool *pool, struct nb_volume *v, size_t grid_bytes);

/* Node extents in voxels (log2): leaf 8, lower 128, upper 4096. */
enum { NB_VOL_LEAF_LOG2 = 3, NB_VOL_LOWER_LOG2 = 7, NB_VOL_UPPER_LOG2 = 12 };

static inline int nb_volume_upper_flags(const struct nb_volume *v, pnanovdb_upper_handle_t n)
{
	return v->upper_flags[(n.address.byte_offset - v->upper_base.byte_offset) / v->upper_size];
}

static inline int nb_volume_lower_flags(const struct nb_volume *v, pnanovdb_lower_handle_t n)
{
	return v->lower_flags[(n.address.byte_offset - v->lower_base.byte_offset) / v->lower_size];
}

#endif
