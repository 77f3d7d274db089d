/* volume_table.c: a volume's block table (volume_int.h) - for every 8^3 block of index space
 * over the active voxels' box, with one block of margin on each side, where the block's
 * values are: its leaf's value array, or the one value (a tile's, or the background) that
 * covers the whole block. volume_density.c reads a voxel through it with one array index and
 * one load instead of a walk down the tree, and gets the same float the tree holds.
 *
 * The table costs 8 bytes per block (1/256 of the box as dense float); it is made only when
 * that stays under max(4 MiB, a quarter of the grid), so a sparse volume with a huge box
 * (clusters far apart) keeps its small footprint and is sampled through the tree.
 */
#include <stdint.h>

#include "volume/density_int.h"
#include "volume/volume_int.h"

enum { TABLE_MIN_BLOCKS = 1 << 19 };

/* The entry of the block whose first voxel is q: the address of its values, tagged
 * NB_VOL_CONST when one value covers it. */
static uintptr_t entry(const struct nb_volume *v, pnanovdb_readaccessor_t *acc, pnanovdb_coord_t q)
{
	pnanovdb_uint32_t level = 0;
	pnanovdb_address_t a = pnanovdb_readaccessor_get_value_address_and_level(v->type, v->buf, acc, &q, &level);
	/* q is a leaf's first voxel, so a leaf's address is its value array's start */
	const unsigned char *p = (const unsigned char *)v->buf.data + a.byte_offset;
	return (uintptr_t)p | (level == 0u ? 0u : (uintptr_t)NB_VOL_CONST);
}

void nb_volume_table_build(struct nb_density_pool *pool, struct nb_volume *v, size_t grid_bytes)
{
	const struct nb_volume_info *in = &v->info;
	v->table = NULL;
	if (in->active_voxels == 0)
		return;
	double blocks = 1.0;
	for (int c = 0; c < 3; c++) {
		if (in->index_min[c] < -(1 << 30) || in->index_max[c] > 1 << 30)
			return; /* block origins would overflow int */
		v->table_lo[c] = (in->index_min[c] >> NB_VOL_LEAF_LOG2) - 1;
		double n = (double)(in->index_max[c] >> NB_VOL_LEAF_LOG2) + 1.0 - (double)v->table_lo[c] + 1.0;
		v->table_n[c] = n < 2147483647.0 ? (int)n : 0;
		blocks *= n;
	}
	double cap = (double)grid_bytes / 32.0;
	if (blocks > (cap > TABLE_MIN_BLOCKS ? cap : TABLE_MIN_BLOCKS))
		return;
	/* An optimisation only: without memory for it the volume is sampled through the tree. */
	uintptr_t *t = nb_density_pool_alloc(pool, (size_t)blocks * sizeof *t);
	if (!t)
		return;
	v->table_sy = (size_t)v->table_n[2];
	v->table_sx = v->table_sy * (size_t)v->table_n[1];
	pnanovdb_readaccessor_t acc;
	pnanovdb_readaccessor_init(&acc, v->root);
	size_t n = 0;
	for (int x = 0; x < v->table_n[0]; x++)
		for (int y = 0; y < v->table_n[1]; y++)
			for (int z = 0; z < v->table_n[2]; z++) {
				pnanovdb_coord_t q = {(v->table_lo[0] + x) * 8, (v->table_lo[1] + y) * 8,
						      (v->table_lo[2] + z) * 8};
				t[n++] = entry(v, &acc, q);
			}
	v->table = t;
	v->info.bytes += (size_t)blocks * sizeof *t;
}
