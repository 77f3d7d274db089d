/* volume.c: volumes (nimbus/volume.h) - the NanoVDB grid io/vdb.cpp builds, copied into the
 * pool, walked once for what bounds and info need, and read from C through PNanoVDB.h. The
 * density over a volume is volume_density.c's.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "io/vdb.h"
#include "volume/density_int.h"
#include "volume/volume_int.h"

/* NanoVDB's data alignment. */
enum { NANO_ALIGN = 32 };

/* ---- the walk made once at load ---- */

struct walk {
	struct nb_volume *v;
	unsigned char *upper_flags, *lower_flags;
	double lo, hi; /* extremes of the active values (vec3: of their components) */
};

static void take(struct walk *w, pnanovdb_address_t a)
{
	const struct nb_volume *v = w->v;
	int n = v->type == PNANOVDB_GRID_TYPE_VEC3F ? 3 : 1;
	for (int c = 0; c < n; c++) {
		double x = pnanovdb_read_float(v->buf, pnanovdb_address_offset(a, 4u * (unsigned)c));
		w->lo = x < w->lo ? x : w->lo;
		w->hi = x > w->hi ? x : w->hi;
	}
}

/* Whether every bit of a mask of n_words 32-bit words at a is set. */
static int mask_full(pnanovdb_buf_t buf, pnanovdb_address_t a, unsigned n_words)
{
	for (unsigned i = 0; i < n_words; i++)
		if (pnanovdb_read_uint32(buf, pnanovdb_address_offset(a, 4u * i)) != 0xFFFFFFFFu)
			return 0;
	return 1;
}

static int walk_leaf(struct walk *w, pnanovdb_leaf_handle_t leaf)
{
	const struct nb_volume *v = w->v;
	pnanovdb_coord_t o = pnanovdb_leaf_get_bbox_min(v->buf, leaf);
	o.x &= ~7, o.y &= ~7, o.z &= ~7;
	int flags = mask_full(v->buf, pnanovdb_address_offset(leaf.address, PNANOVDB_LEAF_OFF_VALUE_MASK), 16)
			    ? 0 : NB_VOL_SPARSE;
	for (unsigned n = 0; n < 512; n++) {
		if (!pnanovdb_leaf_get_value_mask(v->buf, leaf, n))
			continue;
		flags |= NB_VOL_ACTIVE;
		pnanovdb_coord_t q = {o.x + (int)(n >> 6), o.y + (int)((n >> 3) & 7), o.z + (int)(n & 7)};
		take(w, pnanovdb_leaf_get_value_address(v->type, v->buf, leaf, &q));
	}
	return flags;
}

/* A node's flags from its entries' (children's flags, or a tile's activity). */
static int tile_flags(int active) { return active ? NB_VOL_ACTIVE : NB_VOL_SPARSE; }

static int walk_lower(struct walk *w, pnanovdb_lower_handle_t node)
{
	const struct nb_volume *v = w->v;
	int flags = 0;
	for (unsigned n = 0; n < 4096; n++) {
		if (pnanovdb_lower_get_child_mask(v->buf, node, n)) {
			flags |= walk_leaf(w, pnanovdb_lower_get_child(v->type, v->buf, node, n));
		} else {
			int on = pnanovdb_lower_get_value_mask(v->buf, node, n);
			if (on)
				take(w, pnanovdb_lower_get_table_address(v->type, v->buf, node, n));
			flags |= tile_flags(on);
		}
	}
	w->lower_flags[(node.address.byte_offset - v->lower_base.byte_offset) / v->lower_size] =
		(unsigned char)flags;
	return flags;
}

static void walk_upper(struct walk *w, pnanovdb_upper_handle_t node)
{
	const struct nb_volume *v = w->v;
	int flags = 0;
	for (unsigned n = 0; n < 32768; n++) {
		if (pnanovdb_upper_get_child_mask(v->buf, node, n)) {
			flags |= walk_lower(w, pnanovdb_upper_get_child(v->type, v->buf, node, n));
		} else {
			int on = pnanovdb_upper_get_value_mask(v->buf, node, n);
			if (on)
				take(w, pnanovdb_upper_get_table_address(v->type, v->buf, node, n));
			flags |= tile_flags(on);
		}
	}
	w->upper_flags[(node.address.byte_offset - v->upper_base.byte_offset) / v->upper_size] =
		(unsigned char)flags;
}

static void walk_root(struct walk *w)
{
	const struct nb_volume *v = w->v;
	pnanovdb_uint32_t n = pnanovdb_root_get_tile_count(v->buf, v->root);
	for (pnanovdb_uint32_t i = 0; i < n; i++) {
		pnanovdb_root_tile_handle_t t = pnanovdb_root_get_tile(v->type, v->root, i);
		if (pnanovdb_root_tile_get_child(v->buf, t))
			walk_upper(w, pnanovdb_root_get_child(v->type, v->buf, v->root, t));
		else if (pnanovdb_root_tile_get_state(v->buf, t))
			take(w, pnanovdb_root_tile_get_value_address(v->type, v->buf, t));
	}
}

/* ---- making a volume ---- */

static int invert(const double m[12], double inv[12])
{
	double a = m[0], b = m[1], c = m[2], d = m[4], e = m[5], f = m[6], g = m[8], h = m[9], k = m[10];
	double det = a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g);
	if (!(fabs(det) > 0.0) || !isfinite(det))
		return -1;
	double r[9] = {e * k - f * h, c * h - b * k, b * f - c * e, f * g - d * k, a * k - c * g,
		       c * d - a * f, d * h - e * g, b * g - a * h, a * e - b * d};
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 3; j++)
			inv[4 * i + j] = r[3 * i + j] / det;
		inv[4 * i + 3] = -(inv[4 * i] * m[3] + inv[4 * i + 1] * m[7] + inv[4 * i + 2] * m[11]);
	}
	return 0;
}

static void fill_info(struct nb_volume *v, size_t size)
{
	struct nb_volume_info *in = &v->info;
	pnanovdb_grid_handle_t grid = {pnanovdb_address_null()};
	pnanovdb_tree_handle_t tree = pnanovdb_grid_get_tree(v->buf, grid);
	pnanovdb_map_handle_t map = pnanovdb_grid_get_map(v->buf, grid);
	in->type = v->type == PNANOVDB_GRID_TYPE_VEC3F ? NB_VOLUME_VEC3 : NB_VOLUME_FLOAT;
	for (unsigned i = 0; i < sizeof in->name - 1; i++) {
		pnanovdb_uint32_t w = pnanovdb_grid_get_grid_name(v->buf, grid, i / 4);
		in->name[i] = (char)((w >> (8 * (i % 4))) & 0xFF);
	}
	for (int r = 0; r < 3; r++) {
		for (int c = 0; c < 3; c++)
			v->m[4 * r + c] = pnanovdb_map_get_matd(v->buf, map, (unsigned)(3 * r + c));
		v->m[4 * r + 3] = pnanovdb_map_get_vecd(v->buf, map, (unsigned)r);
	}
	memcpy(in->m, v->m, sizeof in->m);
	for (int c = 0; c < 3; c++)
		in->voxel_size[c] = sqrt(v->m[c] * v->m[c] + v->m[4 + c] * v->m[4 + c] +
					 v->m[8 + c] * v->m[8 + c]);
	pnanovdb_coord_t lo = pnanovdb_root_get_bbox_min(v->buf, v->root);
	pnanovdb_coord_t hi = pnanovdb_root_get_bbox_max(v->buf, v->root);
	in->index_min[0] = lo.x, in->index_min[1] = lo.y, in->index_min[2] = lo.z;
	in->index_max[0] = hi.x, in->index_max[1] = hi.y, in->index_max[2] = hi.z;
	in->active_voxels = (size_t)pnanovdb_tree_get_voxel_count(v->buf, tree);
	in->background = pnanovdb_read_float(v->buf, pnanovdb_address_offset(v->root.address, PNANOVDB_GRID_TYPE_GET(v->type, root_off_background)));
	if (in->active_voxels == 0) {
		in->index_min[0] = in->index_min[1] = in->index_min[2] = 0;
		in->index_max[0] = in->index_max[1] = in->index_max[2] = -1;
	}
	in->bytes = size;
}

/* The volume over the NanoVDB grid buf (malloc'd, freed here), copied into the pool. */
static int adopt(struct nb_density_pool *pool, void *buf, size_t size, const char *what,
		 struct nb_volume **out, struct nb_error *err)
{
	struct nb_volume *v = nb_density_pool_alloc(pool, sizeof *v);
	unsigned char *mem = nb_density_pool_alloc(pool, size + NANO_ALIGN);
	if (!v || !mem) {
		free(buf);
		return nb_error_set(err, NB_ERR_NOMEM, "out of memory holding %s", what);
	}
	mem += (NANO_ALIGN - (uintptr_t)mem % NANO_ALIGN) % NANO_ALIGN;
	memcpy(mem, buf, size);
	free(buf);
	v->buf = pnanovdb_make_buf((uint32_t *)mem, size / 4);
	pnanovdb_grid_handle_t grid = {pnanovdb_address_null()};
	v->type = pnanovdb_grid_get_grid_type(v->buf, grid);
	if (v->type != PNANOVDB_GRID_TYPE_FLOAT && v->type != PNANOVDB_GRID_TYPE_VEC3F)
		return nb_error_set(err, NB_ERR_FORMAT, "%s: unexpected NanoVDB grid type %u", what,
				    (unsigned)v->type);
	pnanovdb_tree_handle_t tree = pnanovdb_grid_get_tree(v->buf, grid);
	v->root = pnanovdb_tree_get_root(v->buf, tree);
	v->upper_base = pnanovdb_address_offset64(tree.address, pnanovdb_tree_get_node_offset_upper(v->buf, tree));
	v->lower_base = pnanovdb_address_offset64(tree.address, pnanovdb_tree_get_node_offset_lower(v->buf, tree));
	v->upper_size = PNANOVDB_GRID_TYPE_GET(v->type, upper_size);
	v->lower_size = PNANOVDB_GRID_TYPE_GET(v->type, lower_size);
	pnanovdb_uint32_t nu = pnanovdb_tree_get_node_count_upper(v->buf, tree);
	pnanovdb_uint32_t nl = pnanovdb_tree_get_node_count_lower(v->buf, tree);
	struct walk w = {v, nb_density_pool_alloc(pool, nu + 1), nb_density_pool_alloc(pool, nl + 1),
			 INFINITY, -INFINITY};
	if (!w.upper_flags || !w.lower_flags)
		return nb_error_set(err, NB_ERR_NOMEM, "out of memory holding %s", what);
	v->upper_flags = w.upper_flags;
	v->lower_flags = w.lower_flags;
	fill_info(v, size + nu + nl + sizeof *v);
	walk_root(&w);
	v->info.value_min = w.lo <= w.hi ? w.lo : v->info.background;
	v->info.value_max = w.lo <= w.hi ? w.hi : v->info.background;
	if (invert(v->m, v->inv))
		return nb_error_set(err, NB_ERR_FORMAT, "%s: the grid's transform is singular", what);
	nb_volume_table_build(pool, v, size);
	*out = v;
	return NB_OK;
}

static int check_filters(const struct nb_volume_options *opt, struct nb_error *err)
{
	for (int i = 0; opt && i < opt->n_filters; i++) {
		const struct nb_volume_filter *f = &opt->filters[i];
		if (f->kind == NB_GRID_MEAN && (!(f->param >= 1.0) || f->param > 1000.0))
			return nb_error_set(err, NB_ERR_INVALID, "mean filter width %g (an integer >= 1)", f->param);
		if (f->kind == NB_GRID_GAUSSIAN && (!(f->param > 0.0) || f->param > 300.0))
			return nb_error_set(err, NB_ERR_INVALID, "gaussian filter sigma %g (> 0)", f->param);
		if (f->kind == NB_GRID_LAPLACE && !isfinite(f->param))
			return nb_error_set(err, NB_ERR_INVALID, "laplace filter strength %g", f->param);
		if (f->kind != NB_GRID_MEAN && f->kind != NB_GRID_GAUSSIAN && f->kind != NB_GRID_LAPLACE)
			return nb_error_set(err, NB_ERR_INVALID, "unknown volume filter %d", (int)f->kind);
	}
	return NB_OK;
}

int nb_volume_read_vdb(struct nb_density_pool *pool, const char *path,
		       const struct nb_volume_options *opt, struct nb_volume **out,
		       struct nb_error *err)
{
	void *buf;
	size_t size;
	int rc;
	*out = NULL;
	if ((rc = check_filters(opt, err)) ||
	    (rc = nb_vdb_read(path, opt ? opt->grid : NULL, opt ? opt->filters : NULL,
			      opt ? opt->n_filters : 0, &buf, &size, err)))
		return rc;
	return adopt(pool, buf, size, path, out, err);
}

int nb_volume_from_dense(struct nb_density_pool *pool, const float *v, int ncomp, int nx,
			 int ny, int nz, const double m[12], double background,
			 const struct nb_volume_options *opt, struct nb_volume **out,
			 struct nb_error *err)
{
	void *buf;
	size_t size;
	double inv[12];
	int rc;
	*out = NULL;
	if (ncomp != 1 && ncomp != 3)
		return nb_error_set(err, NB_ERR_INVALID, "dense volume of %d components (1 or 3)", ncomp);
	if (nx < 1 || ny < 1 || nz < 1)
		return nb_error_set(err, NB_ERR_INVALID, "dense volume of %d x %d x %d voxels", nx, ny, nz);
	if (invert(m, inv))
		return nb_error_set(err, NB_ERR_INVALID, "dense volume with a singular index-to-world matrix");
	if ((rc = check_filters(opt, err)) ||
	    (rc = nb_vdb_from_dense(v, ncomp, nx, ny, nz, m, background, opt ? opt->filters : NULL,
				    opt ? opt->n_filters : 0, &buf, &size, err)))
		return rc;
	return adopt(pool, buf, size, "dense volume", out, err);
}

int nb_volume_vdb_grids(const char *path, char ***names, int *n, struct nb_error *err)
{
	return nb_vdb_grid_names(path, names, n, err);
}

void nb_volume_get_info(const struct nb_volume *v, struct nb_volume_info *info)
{
	*info = v->info;
}

double nb_volume_voxel(const struct nb_volume *v, int i, int j, int k, int c)
{
	pnanovdb_coord_t q = {i, j, k};
	pnanovdb_address_t a = pnanovdb_root_get_value_address(v->type, v->buf, v->root, &q);
	if (v->type == PNANOVDB_GRID_TYPE_VEC3F)
		a = pnanovdb_address_offset(a, 4u * (unsigned)(c < 0 ? 0 : c > 2 ? 2 : c));
	return pnanovdb_read_float(v->buf, a);
}
