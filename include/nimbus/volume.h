/* volume.h: volume data sets as people have them - OpenVDB files (smoke and fire
 * simulations), NIfTI scans (CT, MRI) and raw voxel files - as densities (density.h).
 *
 * Every volume is held the same way, whatever file it came from: as one NanoVDB grid in
 * memory (OpenVDB files are read with OpenVDB and converted once; dense data is built into
 * a grid), sampled from C. A volume has
 *   - an index space: voxel (i, j, k) holds the value at integer index coordinates (the
 *     voxel's centre, as OpenVDB and NIfTI define it);
 *   - an affine index-to-world map (the file's voxel size, offset, rotation, flips);
 *   - a background value: what every inactive voxel and all space outside the data hold;
 *   - a value type: float (double and half grids are converted to float) or vec3;
 *   - per-node value extremes (the grid's tree: 8^3 leaves, 16^3 and 32^3 internal nodes),
 *     which give the density's interval bounds over a box at the cost of a few lookups.
 *
 * Ownership as in density.h: a volume belongs to the pool it was made in and is freed with
 * it; once made it is read-only and every query is thread-safe.
 */
#ifndef NIMBUS_VOLUME_H
#define NIMBUS_VOLUME_H

#include <stddef.h>

#include "nimbus/density.h"
#include "nimbus/transfer.h"

#ifdef __cplusplus
extern "C" {
#endif

struct nb_volume;

enum nb_volume_type { NB_VOLUME_FLOAT, NB_VOLUME_VEC3 };

/* A load-time filter (the df3 filter kinds of density.h, nb_grid_filter, with the same
 * parameters). On a volume the filter replaces the value of every active voxel; its
 * neighbours are read from the grid (the background beyond the active voxels), except that
 * a volume made from dense data (NIfTI, raw, df3) clamps its neighbours to the data's box,
 * as nb_grid_filter does. Results are not clamped: volume values are real numbers. */
struct nb_volume_filter {
	enum nb_grid_filter kind;
	double param;
};

/* What a reader may be told; a zeroed struct (or NULL) is the default. */
struct nb_volume_options {
	const char *grid;  /* OpenVDB: the grid's name; NULL = a float grid named "density",
	                      else the first float grid, else the first grid */
	int volume;        /* NIfTI: which 3-D volume of a 4-D file (0 = the first) */
	const struct nb_volume_filter *filters; /* applied in order */
	int n_filters;
};

/* Readers. On success *out is the new volume, owned by the pool; on failure *out is NULL and
 * err says why, with the file name: NB_ERR_IO (cannot be opened or read), NB_ERR_FORMAT (not
 * a valid file of its kind, truncated, or a value type nimbus does not take - the message
 * names it), NB_ERR_INVALID (a grid name the file does not have - the message lists the
 * grids it has -, a volume index out of range, a bad filter), NB_ERR_NOMEM. */
NB_API int nb_volume_read_vdb(struct nb_density_pool *pool, const char *path,
			      const struct nb_volume_options *opt, struct nb_volume **out,
			      struct nb_error *err);
/* NIfTI-1 or NIfTI-2, .nii or .nii.gz, either byte order, any data type from uint8 to
 * float64, scl_slope/scl_inter applied; placed by the sform (else the qform, else the voxel
 * sizes) in millimetres. The background of NIfTI and raw volumes is the data's minimum
 * (air in a CT scan), the zero vector for RGB data. */
NB_API int nb_volume_read_nifti(struct nb_density_pool *pool, const char *path,
				const struct nb_volume_options *opt, struct nb_volume **out,
				struct nb_error *err);
/* A raw file of nx * ny * nz voxels, x fastest, no header. Integers are normalised as df3's
 * are (uint8 / 255, uint16 / 65535, int16 / 32767); float32 is taken as it is. Placed as
 * POV-Ray places a df3 file: voxel (i, j, k) at (i / nx, j / ny, k / nz) in the unit cube. */
enum nb_raw_type { NB_RAW_UINT8, NB_RAW_UINT16, NB_RAW_INT16, NB_RAW_FLOAT32 };
NB_API int nb_volume_read_raw(struct nb_density_pool *pool, const char *path, int nx, int ny,
			      int nz, enum nb_raw_type type, int big_endian,
			      const struct nb_volume_options *opt, struct nb_volume **out,
			      struct nb_error *err);
/* A volume from memory: nx * ny * nz voxels of ncomp (1 or 3) floats each, x fastest, placed
 * by the row-major 3x4 index-to-world matrix m (world = m[0..2][0..2] * ijk + m[.][3]).
 * Voxels equal to the background are left inactive. */
NB_API int nb_volume_from_dense(struct nb_density_pool *pool, const float *v, int ncomp, int nx,
				int ny, int nz, const double m[12], double background,
				const struct nb_volume_options *opt, struct nb_volume **out,
				struct nb_error *err);

/* What a volume is. */
struct nb_volume_info {
	enum nb_volume_type type;
	char name[64];            /* the grid's name ("" when it has none) */
	double m[12];             /* index to world, as nb_volume_from_dense takes it */
	double voxel_size[3];     /* world length of one step along each index axis */
	int index_min[3], index_max[3]; /* the active voxels' box, inclusive (min > max: none) */
	double value_min, value_max;    /* over the active voxels (vec3: over the components) */
	double background;
	size_t active_voxels;
	size_t bytes;             /* memory the volume holds */
};
NB_API void nb_volume_get_info(const struct nb_volume *v, struct nb_volume_info *info);
/* Voxel (i, j, k): its value, component c (0..2) of a vec3 grid (c is ignored for float);
 * the background outside the active voxels. */
NB_API double nb_volume_voxel(const struct nb_volume *v, int i, int j, int k, int c);

/* The names of the grids of an OpenVDB file, for messages and `nimbus convert`: *names is
 * an array of *n strings in one malloc'd block the caller frees with free(). */
NB_API int nb_volume_vdb_grids(const char *path, char ***names, int *n, struct nb_error *err);

/* The volume as a density in world space (its own index-to-world map; nb_density_transform
 * moves it further): interpolate 0 the nearest voxel (index coordinates rounded), 1
 * trilinear between the 8 voxels around the point, 2 (or more) tricubic Catmull-Rom over
 * the 4^3 around it; values outside the active voxels are the background. Not clamped.
 * component: a float grid ignores it; for a vec3 grid 0, 1, 2 is that component and -1 the
 * vector's length. NULL when out of memory. */
NB_API struct nb_density *nb_density_volume(struct nb_density_pool *pool,
					    const struct nb_volume *v, int interpolate,
					    int component);
/* The volume under a density node made by nb_density_volume (NULL for other nodes), and the
 * world length of its shortest voxel step (0 for other nodes): the natural step for
 * gradients by central differences. */
NB_API const struct nb_volume *nb_density_volume_of(const struct nb_density *d);
NB_API double nb_density_volume_step(const struct nb_density *d);

/* ---- export (`nimbus convert`) ---- */

/* A volume's values as a dense block, x fastest, with the map of its own voxel indices. */
struct nb_volume_dense {
	float *v;          /* malloc'd: n[0] * n[1] * n[2] * ncomp floats */
	int ncomp;         /* 1, or 3 for a vec3 volume */
	int n[3];
	double m[12];      /* this block's index to world, as nb_volume_from_dense takes it */
};

/* The voxels of the box of v's active voxels grown by pad (>= 0) on every side; or, when
 * samples is not NULL, samples[0] x samples[1] x samples[2] values (each >= 2) spread evenly
 * over that box from its first to its last voxel (and pad more steps of the same spacing
 * beyond), interpolated as nb_density_volume does with `interpolate`. A volume without
 * active voxels gives one background voxel. NB_ERR_INVALID on bad arguments or a block of
 * more than 2^31 values, NB_ERR_NOMEM. Release with nb_volume_dense_release. */
NB_API int nb_volume_to_dense(const struct nb_volume *v, int pad, const int samples[3],
			      int interpolate, struct nb_volume_dense *out, struct nb_error *err);
NB_API void nb_volume_dense_release(struct nb_volume_dense *d);

/* Writers, each atomic (a temporary file renamed over the target: a failed write leaves
 * nothing). df3: the values mapped (v - lo) / (hi - lo), clamped to [0, 1] and rounded to
 * `bits` 8, 16 or 32 (a vec3 block writes its length); NIfTI-1 float32 (.nii or .nii.gz)
 * with the block's map as sform and, where it is a rotation and scale, qform; raw: no
 * header, integers normalised as nb_volume_read_raw reads them; OpenVDB: one grid named
 * `grid` (NULL: "density"), with the block's map and voxels equal to background inactive. */
NB_API int nb_volume_write_df3(const char *path, const struct nb_volume_dense *d, int bits,
			       double lo, double hi, struct nb_error *err);
NB_API int nb_volume_write_nifti(const char *path, const struct nb_volume_dense *d,
				 struct nb_error *err);
NB_API int nb_volume_write_raw(const char *path, const struct nb_volume_dense *d,
			       enum nb_raw_type type, int big_endian, struct nb_error *err);
NB_API int nb_volume_write_vdb(const char *path, const struct nb_volume_dense *d,
			       double background, const char *grid, struct nb_error *err);

#ifdef __cplusplus
}
#endif

#endif
