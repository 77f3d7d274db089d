/* vdb.h: OpenVDB files and NanoVDB grids behind a C interface (vdb.cpp, the library's one
 * C++ translation unit; private to the library).
 *
 * Every function catches its C++ exceptions and reports them in err: NB_ERR_IO (a file that
 * cannot be opened or written), NB_ERR_FORMAT (a file OpenVDB cannot read, a value type
 * nimbus does not take), NB_ERR_INVALID (a grid the file does not have: the message lists
 * those it has), NB_ERR_NOMEM. Thread-safe (OpenVDB is initialised once).
 *
 * A grid handed to C is one NanoVDB grid of float or vec3f values in a buffer of *size
 * bytes that the caller frees with free(); it is aligned to 32 bytes (NanoVDB's data
 * alignment). Every inactive value of the grid (voxels and tiles) equals its background, so
 * a value read anywhere is the value the density sees, and every node carries its
 * min/max statistics over its active values.
 */
#ifndef NB_IO_VDB_H
#define NB_IO_VDB_H

#include <stddef.h>

#include "nimbus/volume.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Grid `grid` of the file at path (NULL: a float or double grid named "density", else the
 * first float or double grid, else the first grid), converted to float (float, double and half grids) or vec3f (vec3s, vec3d), with
 * the filters applied in order (their parameters already checked). */
int nb_vdb_read(const char *path, const char *grid, const struct nb_volume_filter *filters,
		int n_filters, void **buf, size_t *size, struct nb_error *err);
/* A grid from dense data (volume.h's nb_volume_from_dense; m invertible); the filters'
 * neighbours are clamped into the data's box. */
int nb_vdb_from_dense(const float *v, int ncomp, int nx, int ny, int nz, const double m[12],
		      double background, const struct nb_volume_filter *filters, int n_filters,
		      void **buf, size_t *size, struct nb_error *err);
/* The names of the file's grids: volume.h's nb_volume_vdb_grids. */
int nb_vdb_grid_names(const char *path, char ***names, int *n, struct nb_error *err);
/* Writes the NanoVDB grid buf (size bytes, as nb_vdb_read gives) to an OpenVDB file at
 * path (created or truncated; not atomic: volume_write.c hands it a temporary), as one grid
 * named `name` (NULL: the grid's own name). */
int nb_vdb_write(const char *path, const void *buf, size_t size, const char *name,
		 struct nb_error *err);

#ifdef __cplusplus
}
#endif

#endif
