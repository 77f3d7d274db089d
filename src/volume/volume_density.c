/* volume_density.c: the density over a volume (nimbus/volume.h's nb_density_volume), in
 * world space through the grid's index-to-world map.
 *
 * A point is taken to index coordinates p (the inverse map, in double); interpolate 0 reads
 * voxel floor(p + 0.5), 1 blends the 8 voxels around p (a + u (b - a) along x, then y, then
 * z), 2 runs Catmull-Rom weights over the 4^3 voxels around p (rows along x, then y, then z,
 * as differences from the voxel below p).
 * Values are read through the volume's block table (volume_table.c: one array index to the
 * leaf's values, or to the one value covering the block), or, for a volume too sparse for a
 * table, through a PNanoVDB read accessor; both read the same floats. Every inactive value of
 * a volume is its background, so the background is what inactive and empty space gives; a
 * stencil wholly outside the active box reads nothing and gives what the blends of the
 * background give (background + 0.0).
 *
 * Bounds over a world box: the box's 8 corners in index space (the map is affine and each
 * term of it is monotone under rounding, so the corners hold every point's index), widened
 * by the interpolation's support to a box of voxels, whose extremes come from the tree: root
 * tiles, and the min/max statistics of every node the box holds whole (with the background
 * when the node holds inactive space), down to the voxels of the leaves it cuts. Trilinear
 * weights are convex; the Catmull-Rom weights' negative parts sum to at most 0.4765625 in 3-D
 * (1.25^3 = 1 + 2 * 0.4765625), so tricubic values lie in [lo - 0.4765625 (hi - lo),
 * hi + 0.4765625 (hi - lo)].
 */
#include <math.h>
#include <stdint.h>

#include "volume/density_int.h"
#include "volume/volume_int.h"

/* Index coordinates beyond this are background (and bounds clamp to it): no int overflow. */
#define FAR 1.0e9

struct vol_density {
	const struct nb_volume *v;
	int mode;  /* 0 nearest, 1 trilinear, 2 tricubic */
	int comp;  /* float: 0; vec3: 0, 1, 2 or -1 (length) */
	int vec;
	double background;
	double far;     /* what the interpolation gives from background values only */
};

/* ---- sampling ---- */

static inline double read_value(const struct vol_density *d, pnanovdb_address_t a)
{
	pnanovdb_buf_t buf = d->v->buf;
	if (!d->vec)
		return pnanovdb_read_float(buf, a);
	if (d->comp >= 0)
		return pnanovdb_read_float(buf, pnanovdb_address_offset(a, 4u * (unsigned)d->comp));
	double x = pnanovdb_read_float(buf, a), y = pnanovdb_read_float(buf, pnanovdb_address_offset(a, 4u)),
	       z = pnanovdb_read_float(buf, pnanovdb_address_offset(a, 8u));
	return sqrt(x * x + y * y + z * z);
}

static inline double at(const struct vol_density *d, pnanovdb_readaccessor_t *acc, int i, int j, int k)
{
	pnanovdb_coord_t q = {i, j, k};
	return read_value(d, pnanovdb_readaccessor_get_value_address(d->v->type, d->v->buf, acc, &q));
}

static inline void to_index(const struct nb_volume *v, double x, double y, double z, double p[3])
{
	for (int r = 0; r < 3; r++)
		p[r] = v->inv[4 * r] * x + v->inv[4 * r + 1] * y + v->inv[4 * r + 2] * z + v->inv[4 * r + 3];
}

static inline void catmull_rom(double t, double w[4])
{
	w[0] = t * ((2.0 - t) * t - 1.0) * 0.5;
	w[1] = (t * t * (3.0 * t - 5.0) + 2.0) * 0.5;
	w[2] = t * ((4.0 - 3.0 * t) * t + 1.0) * 0.5;
	w[3] = (t - 1.0) * t * t * 0.5;
}

static inline double lerp(double a, double b, double u) { return a + u * (b - a); }

/* ---- through the block table ---- */

/* floor(x) for |x| < 2^31, bit for bit (-0 stays -0), without a call to libm's. */
static inline double floor_of(double x)
{
	double t = (double)(int)x;
	return t > x ? t - 1.0 : t < x ? t : x;
}

/* Inlined into each (mode, value type) case, so that none of them tests what it is. */
#define HOT static inline __attribute__((always_inline))

/* A value from its floats at p; vec: whether the grid holds vec3 values. */
HOT double value_at(const struct vol_density *d, const float *p, int vec)
{
	if (!vec)
		return p[0];
	if (d->comp >= 0)
		return p[d->comp];
	double x = p[0], y = p[1], z = p[2];
	return sqrt(x * x + y * y + z * z);
}

/* Where a stencil's voxels i0 .. i0 + n - 1 along axis c are: each one's term of the table
 * index and its offset (in floats) in the block's values. 0 when none is in the active box:
 * then every voxel of the stencil is background. */
struct axis {
	size_t blk[4];
	unsigned off[4];
};

HOT int axis_at(const struct nb_volume *v, int c, int i0, int n, int vec, struct axis *a)
{
	if (i0 + n - 1 < v->info.index_min[c] || i0 > v->info.index_max[c])
		return 0;
	size_t stride = c == 0 ? v->table_sx : c == 1 ? v->table_sy : 1;
	int shift = c == 0 ? 2 * NB_VOL_LEAF_LOG2 : c == 1 ? NB_VOL_LEAF_LOG2 : 0;
	for (int q = 0; q < n; q++) {
		int i = i0 + q;
		a->blk[q] = (size_t)((i >> NB_VOL_LEAF_LOG2) - v->table_lo[c]) * stride;
		a->off[q] = ((unsigned)(i & 7) << shift) * (vec ? 3u : 1u);
	}
	return 1;
}

HOT int axes_at(const struct nb_volume *v, int i, int j, int k, int n, int vec, struct axis a[3])
{
	return axis_at(v, 0, i, n, vec, &a[0]) && axis_at(v, 1, j, n, vec, &a[1]) &&
	       axis_at(v, 2, k, n, vec, &a[2]);
}

/* Stencil voxel (a, b, c); a block of one value gives it at every offset. */
HOT double tab(const struct vol_density *d, const struct axis s[3], int a, int b, int c, int vec)
{
	uintptr_t e = d->v->table[s[0].blk[a] + s[1].blk[b] + s[2].blk[c]];
	unsigned n = (s[0].off[a] + s[1].off[b] + s[2].off[c]) & ((unsigned)(e & NB_VOL_CONST) - 1u);
	return value_at(d, (const float *)(e & ~(uintptr_t)NB_VOL_CONST) + n, vec);
}

/* Trilinear when the 2^3 voxels lie in one block: one table entry, and the values at fixed
 * steps from the first (no step in a block of one value). */
HOT double trilinear_block(const struct vol_density *d, const struct axis s[3], double u, double v,
			   double w, int vec)
{
	uintptr_t e = d->v->table[s[0].blk[0] + s[1].blk[0] + s[2].blk[0]];
	unsigned m = (unsigned)(e & NB_VOL_CONST) - 1u, nc = vec ? 3u : 1u;
	const float *q = (const float *)(e & ~(uintptr_t)NB_VOL_CONST) + ((s[0].off[0] + s[1].off[0] + s[2].off[0]) & m);
	unsigned sz = nc & m, sy = (8u * nc) & m, sx = (64u * nc) & m;
	double c[2];
	for (int dz = 0; dz < 2; dz++) {
		const float *r = q + (dz ? sz : 0u);
		double a = lerp(value_at(d, r, vec), value_at(d, r + sx, vec), u);
		double b = lerp(value_at(d, r + sy, vec), value_at(d, r + sy + sx, vec), u);
		c[dz] = lerp(a, b, v);
	}
	return lerp(c[0], c[1], w);
}

/* The same blends as sample_tree below, in the same order. */
HOT double table_nearest(const struct vol_density *d, const double p[3], int vec)
{
	struct axis s[3];
	if (!axes_at(d->v, (int)floor_of(p[0] + 0.5), (int)floor_of(p[1] + 0.5),
		     (int)floor_of(p[2] + 0.5), 1, vec, s))
		return d->far;
	return tab(d, s, 0, 0, 0, vec);
}

HOT double table_trilinear(const struct vol_density *d, const double p[3], int vec)
{
	struct axis s[3];
	double f[3] = {floor_of(p[0]), floor_of(p[1]), floor_of(p[2])};
	double u = p[0] - f[0], v = p[1] - f[1], w = p[2] - f[2];
	int i = (int)f[0], j = (int)f[1], k = (int)f[2];
	if (!axes_at(d->v, i, j, k, 2, vec, s))
		return d->far;
	if ((i & 7) != 7 && (j & 7) != 7 && (k & 7) != 7)
		return trilinear_block(d, s, u, v, w, vec);
	double c[2];
	for (int dz = 0; dz < 2; dz++) {
		double a = lerp(tab(d, s, 0, 0, dz, vec), tab(d, s, 1, 0, dz, vec), u);
		double b = lerp(tab(d, s, 0, 1, dz, vec), tab(d, s, 1, 1, dz, vec), u);
		c[dz] = lerp(a, b, v);
	}
	return lerp(c[0], c[1], w);
}

HOT double table_tricubic(const struct vol_density *d, const double p[3], int vec)
{
	struct axis s[3];
	double f[3] = {floor_of(p[0]), floor_of(p[1]), floor_of(p[2])};
	double u = p[0] - f[0], v = p[1] - f[1], w = p[2] - f[2];
	if (!axes_at(d->v, (int)f[0] - 1, (int)f[1] - 1, (int)f[2] - 1, 4, vec, s))
		return d->far;
	double wx[4], wy[4], wz[4], sum = 0.0, base = tab(d, s, 1, 1, 1, vec);
	catmull_rom(u, wx);
	catmull_rom(v, wy);
	catmull_rom(w, wz);
	for (int dz = 0; dz < 4; dz++) {
		double sz = 0.0;
		for (int dy = 0; dy < 4; dy++) {
			double sy = 0.0;
			for (int dx = 0; dx < 4; dx++)
				sy += wx[dx] * (tab(d, s, dx, dy, dz, vec) - base);
			sz += wy[dy] * sy;
		}
		sum += wz[dz] * sz;
	}
	return base + sum;
}

HOT double sample_table(const struct vol_density *d, const double p[3], int vec)
{
	return d->mode == 0 ? table_nearest(d, p, vec) : d->mode == 1 ? table_trilinear(d, p, vec)
								      : table_tricubic(d, p, vec);
}

/* ---- through the tree ---- */

static inline double sample_tree(const struct vol_density *d, pnanovdb_readaccessor_t *acc,
				 const double p[3])
{
	if (d->mode == 0)
		return at(d, acc, (int)floor(p[0] + 0.5), (int)floor(p[1] + 0.5), (int)floor(p[2] + 0.5));
	double f[3] = {floor(p[0]), floor(p[1]), floor(p[2])};
	double u = p[0] - f[0], v = p[1] - f[1], w = p[2] - f[2];
	int i = (int)f[0], j = (int)f[1], k = (int)f[2];
	if (d->mode == 1) {
		double c[2];
		for (int dz = 0; dz < 2; dz++) {
			double a = lerp(at(d, acc, i, j, k + dz), at(d, acc, i + 1, j, k + dz), u);
			double b = lerp(at(d, acc, i, j + 1, k + dz), at(d, acc, i + 1, j + 1, k + dz), u);
			c[dz] = lerp(a, b, v);
		}
		return lerp(c[0], c[1], w);
	}
	/* Sums of differences from the voxel below p, so that a constant neighbourhood (empty
	 * space) gives its value exactly, whatever the weights' rounding. */
	double wx[4], wy[4], wz[4], s = 0.0, base = at(d, acc, i, j, k);
	catmull_rom(u, wx);
	catmull_rom(v, wy);
	catmull_rom(w, wz);
	for (int dz = 0; dz < 4; dz++) {
		double sz = 0.0;
		for (int dy = 0; dy < 4; dy++) {
			double sy = 0.0;
			for (int dx = 0; dx < 4; dx++)
				sy += wx[dx] * (at(d, acc, i + dx - 1, j + dy - 1, k + dz - 1) - base);
			sz += wy[dy] * sy;
		}
		s += wz[dz] * sz;
	}
	return base + s;
}

/* The density at world (x, y, z); acc is used only by a volume without a table. */
static inline double sample(const struct vol_density *d, pnanovdb_readaccessor_t *acc, double x,
			    double y, double z)
{
	double p[3];
	to_index(d->v, x, y, z, p);
	if (!(fabs(p[0]) < FAR && fabs(p[1]) < FAR && fabs(p[2]) < FAR))
		return d->background;
	if (!d->v->table)
		return sample_tree(d, acc, p);
	return d->vec ? sample_table(d, p, 1) : sample_table(d, p, 0);
}

static double vol_eval(const struct nb_density *node, double x, double y, double z)
{
	const struct vol_density *d = node->data;
	pnanovdb_readaccessor_t acc;
	if (!d->v->table)
		pnanovdb_readaccessor_init(&acc, d->v->root);
	return sample(d, &acc, x, y, z);
}

/* One accessor for the batch: neighbouring points hit its cached nodes. */
static void vol_eval_n(const struct nb_density *node, size_t n, const double *x, const double *y,
		       const double *z, double *out)
{
	const struct vol_density *d = node->data;
	pnanovdb_readaccessor_t acc;
	if (!d->v->table)
		pnanovdb_readaccessor_init(&acc, d->v->root);
	for (size_t i = 0; i < n; i++)
		out[i] = sample(d, &acc, x[i], y[i], z[i]);
}

/* ---- bounds ---- */

struct range {
	const struct vol_density *d;
	int lo[3], hi[3]; /* the voxels, inclusive */
	double vmin, vmax;
};

static void add(struct range *r, double x)
{
	r->vmin = x < r->vmin ? x : r->vmin;
	r->vmax = x > r->vmax ? x : r->vmax;
}

/* A node's statistics: float min and max; vec3 ones are the vectors of least and greatest
 * length (as float), so a component lies within +-|max| and the length within [|min|, |max|]
 * (widened: float and double may order near-equal lengths apart). */
static void add_stats(struct range *r, pnanovdb_address_t amin, pnanovdb_address_t amax)
{
	const struct vol_density *d = r->d;
	if (!d->vec) {
		add(r, pnanovdb_read_float(d->v->buf, amin));
		add(r, pnanovdb_read_float(d->v->buf, amax));
		return;
	}
	struct vol_density len = *d;
	len.comp = -1;
	double big = read_value(&len, amax) * (1.0 + 1e-6);
	if (d->comp >= 0) {
		add(r, -big);
		add(r, big);
	} else {
		add(r, read_value(&len, amin) * (1.0 - 1e-6));
		add(r, big);
	}
}

/* The overlap of the query with the node at o of side 2^log2, in the node's entries of
 * side 2^child_log2; 1 when the query holds the whole node. */
static int overlap(const struct range *r, const int o[3], int log2, int child_log2, int a[3], int b[3])
{
	int whole = 1;
	for (int c = 0; c < 3; c++) {
		int hi = o[c] + (1 << log2) - 1;
		int l = r->lo[c] > o[c] ? r->lo[c] : o[c], h = r->hi[c] < hi ? r->hi[c] : hi;
		whole &= l == o[c] && h == hi;
		a[c] = (l - o[c]) >> child_log2;
		b[c] = (h - o[c]) >> child_log2;
	}
	return whole;
}

static void leaf_range(struct range *r, pnanovdb_leaf_handle_t leaf, const int o[3])
{
	const struct vol_density *d = r->d;
	int a[3], b[3];
	if (overlap(r, o, NB_VOL_LEAF_LOG2, 0, a, b)) {
		pnanovdb_address_t m = pnanovdb_address_offset(leaf.address, PNANOVDB_LEAF_OFF_VALUE_MASK);
		int any = 0, all = 1;
		for (unsigned i = 0; i < 16; i++) {
			pnanovdb_uint32_t w = pnanovdb_read_uint32(d->v->buf, pnanovdb_address_offset(m, 4u * i));
			any |= w != 0;
			all &= w == 0xFFFFFFFFu;
		}
		if (any)
			add_stats(r, pnanovdb_leaf_get_min_address(d->v->type, d->v->buf, leaf),
				  pnanovdb_leaf_get_max_address(d->v->type, d->v->buf, leaf));
		if (!all)
			add(r, d->background);
		return;
	}
	for (int x = a[0]; x <= b[0]; x++)
		for (int y = a[1]; y <= b[1]; y++)
			for (int z = a[2]; z <= b[2]; z++) {
				pnanovdb_coord_t q = {o[0] + x, o[1] + y, o[2] + z};
				add(r, read_value(d, pnanovdb_leaf_get_value_address(d->v->type, d->v->buf, leaf, &q)));
			}
}

static void lower_range(struct range *r, pnanovdb_lower_handle_t node, const int o[3])
{
	const struct vol_density *d = r->d;
	int a[3], b[3];
	if (overlap(r, o, NB_VOL_LOWER_LOG2, NB_VOL_LEAF_LOG2, a, b)) {
		int f = nb_volume_lower_flags(d->v, node);
		if (f & NB_VOL_ACTIVE)
			add_stats(r, pnanovdb_lower_get_min_address(d->v->type, d->v->buf, node),
				  pnanovdb_lower_get_max_address(d->v->type, d->v->buf, node));
		if (f & NB_VOL_SPARSE)
			add(r, d->background);
		return;
	}
	for (int x = a[0]; x <= b[0]; x++)
		for (int y = a[1]; y <= b[1]; y++)
			for (int z = a[2]; z <= b[2]; z++) {
				unsigned n = (unsigned)(x << 8 | y << 4 | z);
				if (pnanovdb_lower_get_child_mask(d->v->buf, node, n)) {
					int c[3] = {o[0] + (x << 3), o[1] + (y << 3), o[2] + (z << 3)};
					leaf_range(r, pnanovdb_lower_get_child(d->v->type, d->v->buf, node, n), c);
				} else {
					add(r, read_value(d, pnanovdb_lower_get_table_address(d->v->type, d->v->buf, node, n)));
				}
			}
}

static void upper_range(struct range *r, pnanovdb_upper_handle_t node, const int o[3])
{
	const struct vol_density *d = r->d;
	int a[3], b[3];
	if (overlap(r, o, NB_VOL_UPPER_LOG2, NB_VOL_LOWER_LOG2, a, b)) {
		int f = nb_volume_upper_flags(d->v, node);
		if (f & NB_VOL_ACTIVE)
			add_stats(r, pnanovdb_upper_get_min_address(d->v->type, d->v->buf, node),
				  pnanovdb_upper_get_max_address(d->v->type, d->v->buf, node));
		if (f & NB_VOL_SPARSE)
			add(r, d->background);
		return;
	}
	for (int x = a[0]; x <= b[0]; x++)
		for (int y = a[1]; y <= b[1]; y++)
			for (int z = a[2]; z <= b[2]; z++) {
				unsigned n = (unsigned)(x << 10 | y << 5 | z);
				if (pnanovdb_upper_get_child_mask(d->v->buf, node, n)) {
					int c[3] = {o[0] + (x << 7), o[1] + (y << 7), o[2] + (z << 7)};
					lower_range(r, pnanovdb_upper_get_child(d->v->type, d->v->buf, node, n), c);
				} else {
					add(r, read_value(d, pnanovdb_upper_get_table_address(d->v->type, d->v->buf, node, n)));
				}
			}
}

/* The root's tiles the query meets; the background too when they do not cover it. */
static void root_range(struct range *r)
{
	const struct nb_volume *v = r->d->v;
	pnanovdb_uint32_t n = pnanovdb_root_get_tile_count(v->buf, v->root);
	double cells = 1.0, met = 0.0;
	for (int c = 0; c < 3; c++)
		cells *= (double)((r->hi[c] >> NB_VOL_UPPER_LOG2) - (r->lo[c] >> NB_VOL_UPPER_LOG2) + 1);
	for (pnanovdb_uint32_t i = 0; i < n; i++) {
		pnanovdb_root_tile_handle_t t = pnanovdb_root_get_tile(v->type, v->root, i);
		pnanovdb_uint64_t key = pnanovdb_root_tile_get_key(v->buf, t);
		int o[3] = {(int32_t)((uint32_t)((key >> 42) & 0x1FFFFF) << 12),
			    (int32_t)((uint32_t)((key >> 21) & 0x1FFFFF) << 12),
			    (int32_t)((uint32_t)(key & 0x1FFFFF) << 12)};
		int in = 1;
		for (int c = 0; c < 3; c++)
			in &= o[c] <= r->hi[c] && o[c] + (1 << NB_VOL_UPPER_LOG2) - 1 >= r->lo[c];
		if (!in)
			continue;
		met += 1.0;
		if (pnanovdb_root_tile_get_child(v->buf, t))
			upper_range(r, pnanovdb_root_get_child(v->type, v->buf, v->root, t), o);
		else
			add(r, read_value(r->d, pnanovdb_root_tile_get_value_address(v->type, v->buf, t)));
	}
	if (met < cells)
		add(r, r->d->background);
}

static int clamp_index(double x)
{
	return x < -FAR - 4 ? (int)(-FAR - 4) : x > FAR + 4 ? (int)(FAR + 4) : (int)x;
}

static void vol_bounds(const struct nb_density *node, const double lo[3], const double hi[3],
		       double *vmin, double *vmax)
{
	const struct vol_density *d = node->data;
	double a[3] = {INFINITY, INFINITY, INFINITY}, b[3] = {-INFINITY, -INFINITY, -INFINITY};
	for (int c = 0; c < 8; c++) {
		double p[3];
		to_index(d->v, c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2], p);
		for (int k = 0; k < 3; k++) {
			/* a NaN corner (an infinite side times 0) reaches the whole axis */
			a[k] = isnan(p[k]) ? -INFINITY : fmin(a[k], p[k]);
			b[k] = isnan(p[k]) ? INFINITY : fmax(b[k], p[k]);
		}
	}
	struct range r = {.d = d, .vmin = INFINITY, .vmax = -INFINITY};
	int far = 0;
	for (int k = 0; k < 3; k++) {
		far |= !(a[k] > -FAR && b[k] < FAR);
		double l = d->mode == 0 ? floor(a[k] + 0.5) : d->mode == 1 ? floor(a[k]) : floor(a[k]) - 1;
		double h = d->mode == 0 ? floor(b[k] + 0.5) : d->mode == 1 ? floor(b[k]) + 1 : floor(b[k]) + 2;
		r.lo[k] = clamp_index(l);
		r.hi[k] = clamp_index(h);
	}
	if (far)
		add(&r, d->background);
	root_range(&r);
	/* One value throughout: every interpolation gives it exactly (lerp(a, a, u) = a; the
	 * tricubic sum of differences is 0). */
	if (d->mode >= 1 && r.vmin < r.vmax) {
		double s = d->mode >= 2 ? 0.4765625 * (r.vmax - r.vmin) : 0.0;
		r.vmin -= s;
		r.vmax += s;
		/* rounding: the blends and differences are a few operations deep */
		double pad = (fabs(r.vmin) + fabs(r.vmax)) * 1e-14;
		r.vmin -= pad;
		r.vmax += pad;
	}
	*vmin = r.vmin;
	*vmax = r.vmax;
}

static const struct nb_density_ops volume_ops = {vol_eval, vol_eval_n, vol_bounds, NULL};

struct nb_density *nb_density_volume(struct nb_density_pool *pool, const struct nb_volume *v,
				     int interpolate, int component)
{
	if (!pool || !v)
		return NULL;
	struct nb_density *node = nb_density_pool_alloc(pool, sizeof *node);
	struct vol_density *d = nb_density_pool_alloc(pool, sizeof *d);
	if (!node || !d)
		return NULL;
	d->v = v;
	d->mode = interpolate <= 0 ? 0 : interpolate == 1 ? 1 : 2;
	d->vec = v->type == PNANOVDB_GRID_TYPE_VEC3F;
	d->comp = !d->vec ? 0 : component >= 0 && component <= 2 ? component : -1;
	d->background = read_value(d, pnanovdb_address_offset(v->root.address,
							      PNANOVDB_GRID_TYPE_GET(v->type, root_off_background)));
	/* lerp(b, b, u) = b + u * (b - b) and the tricubic base + sum of w * (b - b) are both
	 * b + 0.0 * (b - b): b, but +0 for a background of -0 and NaN for an infinite one */
	d->far = d->mode == 0 ? d->background : d->background + 0.0 * (d->background - d->background);
	node->ops = &volume_ops;
	node->kind = NB_DENSITY_VOLUME;
	node->data = d;
	return node;
}

const struct nb_volume *nb_density_volume_of(const struct nb_density *d)
{
	return d && d->ops == &volume_ops ? ((const struct vol_density *)d->data)->v : NULL;
}

double nb_density_volume_step(const struct nb_density *d)
{
	const struct nb_volume *v = nb_density_volume_of(d);
	if (!v)
		return 0.0;
	const double *s = v->info.voxel_size;
	return fmin(s[0], fmin(s[1], s[2]));
}
