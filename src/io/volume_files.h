/* volume_files.h (internal to the library): volume files as dense voxel data - NIfTI-1 and
 * NIfTI-2 scans (.nii, .nii.gz), raw voxel files without a header, and df3 for writing.
 *
 * Readers fill a struct nb_dense_volume: nx * ny * nz voxels of ncomp floats each, x fastest
 * (then y, then z; the components of a voxel side by side), and the index-to-world map that
 * places them. Volume densities are built from it (nb_volume_from_dense, volume.h); these
 * functions know only files. Every error names the file. Nothing here prints: libnifti2
 * writes to stderr on its own errors, so the NIfTI reader checks everything libnifti2 would
 * complain about before handing it a header, and reads the voxels itself (docs/volume-data.md,
 * "NIfTI and raw volumes"). All functions are thread-safe (no global state is touched).
 */
#ifndef NB_IO_VOLUME_FILES_H
#define NB_IO_VOLUME_FILES_H

#include "nimbus/nimbus.h"
#include "nimbus/volume.h"

struct nb_dense_volume {
	float *v;          /* nx * ny * nz * ncomp floats, malloc'd, owned by the struct */
	int ncomp, nx, ny, nz;
	double m[12];      /* row-major 3x4 index to world: world = m[0..2][0..2] * ijk + m[.][3] */
};

/* Frees d->v and zeroes *d; safe on a zeroed struct. */
void nb_dense_volume_release(struct nb_dense_volume *d);

/* Reads one 3-D volume of a NIfTI-1 or NIfTI-2 single file (.nii, or .nii.gz: compressed
 * or not, whatever the name says), either byte order. `volume` picks the 3-D volume of a
 * file with more dimensions (the volumes of dims 4 to 7 counted as one list, dim 4
 * fastest; 0 = the first).
 *  - Values: data types uint8, int8, int16, uint16, int32, uint32, int64, uint64, float32,
 *    float64 give ncomp 1, times scl_slope plus scl_inter (no scaling when the slope is 0
 *    or not finite), computed in double and stored as float; RGB24 gives ncomp 3 with the
 *    bytes as they are (0..255; NIfTI does not scale RGB).
 *  - Placement: the sform when sform_code > 0, else the qform (quaternion, offsets, voxel
 *    sizes, qfac) when qform_code > 0, else the voxel sizes alone (pixdim along the axes,
 *    no offset; NIfTI's "method 1"), in millimetres: a file in metres or micrometres
 *    (xyzt_units) is scaled to millimetres, one with unknown units is taken as millimetres.
 * On success *out holds the data (release it with nb_dense_volume_release); on failure *out
 * is zeroed and err says why, with the file name: NB_ERR_IO (cannot be opened or read),
 * NB_ERR_FORMAT (not NIfTI, a two-file or ANALYZE header, truncated - a compressed file is
 * decompressed to its end so that a damaged stream is found -, a dimension below 1, a
 * data type not listed above, which the message names), NB_ERR_INVALID (`volume` out of
 * range: the message says how many volumes there are), NB_ERR_NOMEM. */
int nb_io_nifti_read(const char *path, int volume, struct nb_dense_volume *out,
		     struct nb_error *err);

/* Writes d (ncomp 1) as a NIfTI-1 file of float32 voxels in this machine's byte order,
 * gzip-compressed when `path` ends in ".gz". The header carries the affine as an sform
 * (code 1, scanner) and, when its 3x3 part is a rotation times positive or negative axis
 * scales (orthogonal columns), also as a qform; otherwise the qform code is 0. Voxel sizes
 * (pixdim) are the columns' lengths; units millimetres. The header holds float32, so the
 * affine comes back to float precision. Written atomically (io/atomic.h): the target is
 * either the whole new file or untouched. NB_ERR_INVALID (ncomp not 1, a size below 1),
 * NB_ERR_IO, NB_ERR_NOMEM. */
int nb_io_nifti_write(const char *path, const struct nb_dense_volume *d, struct nb_error *err);

/* Reads a raw voxel file: nx * ny * nz voxels of `type`, x fastest, no header, big- or
 * little-endian. The file's length must be nx * ny * nz times the voxel size exactly.
 * Values are normalised as df3's are: uint8 / 255, uint16 / 65535, int16 / 32767 (so -1 to
 * 1), float32 as it is. Placed as POV-Ray places a df3 file: voxel (i, j, k) at
 * (i / nx, j / ny, k / nz), m = diag(1 / nx, 1 / ny, 1 / nz) with no offset. *out and the
 * errors as for nb_io_nifti_read: NB_ERR_INVALID (a size below 1, an unknown type),
 * NB_ERR_FORMAT (a length that does not match: the message gives the expected and the
 * actual length), NB_ERR_IO, NB_ERR_NOMEM. */
int nb_io_raw_read(const char *path, int nx, int ny, int nz, enum nb_raw_type type,
		   int big_endian, struct nb_dense_volume *out, struct nb_error *err);

/* Writes d (ncomp 1) as a raw file of `type`, the inverse of nb_io_raw_read: integers are
 * round(v * 255), round(v * 65535), round(v * 32767) after clamping v to [0, 1] ([-1, 1] for
 * int16; NaN as 0); float32 as it is. Atomic. NB_ERR_INVALID, NB_ERR_IO, NB_ERR_NOMEM. */
int nb_io_raw_write(const char *path, const struct nb_dense_volume *d, enum nb_raw_type type,
		    int big_endian, struct nb_error *err);

/* Writes d (ncomp 1) as a POV-Ray df3 file (docs/povray-media.md 4.6): the 6-byte header of
 * three big-endian uint16 sizes, then voxels of `bits` 8, 16 or 32, big-endian, each
 * round((v - lo) / (hi - lo) * (2^bits - 1)) after clamping the ratio to [0, 1] (NaN as 0),
 * so that POV-Ray reads v back as (v - lo) / (hi - lo). Atomic. NB_ERR_INVALID (bits, lo and
 * hi not finite or hi == lo, ncomp not 1, a size outside 1..65535), NB_ERR_IO,
 * NB_ERR_NOMEM. */
int nb_io_df3_write(const char *path, const struct nb_dense_volume *d, int bits, double lo,
		    double hi, struct nb_error *err);

#endif
