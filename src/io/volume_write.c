/* volume_write.c: the writers of volume.h (nb_volume_write_df3, _nifti, _raw, _vdb) over
 * the file formats of volume_files.h and the OpenVDB files of vdb.h. A vec3 block is
 * written as its length where the format holds one value per voxel (df3, raw); NIfTI takes
 * ncomp 1 only; OpenVDB keeps the vectors. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "io/atomic.h"
#include "io/vdb.h"
#include "io/volume_files.h"
#include "nimbus/volume.h"

/* d as the dense volume of volume_files.h, sharing or (vec3: lengths) copying its values;
 * *owned is what the caller frees. */
static int as_scalar(const struct nb_volume_dense *d, struct nb_dense_volume *out, float **owned,
		     struct nb_error *err)
{
	*owned = NULL;
	memset(out, 0, sizeof *out);
	if (!d || !d->v || d->n[0] < 1 || d->n[1] < 1 || d->n[2] < 1 ||
	    (d->ncomp != 1 && d->ncomp != 3))
		return nb_error_set(err, NB_ERR_INVALID, "volume writer: an empty or malformed block");
	out->ncomp = 1;
	out->nx = d->n[0];
	out->ny = d->n[1];
	out->nz = d->n[2];
	memcpy(out->m, d->m, sizeof out->m);
	if (d->ncomp == 1) {
		out->v = d->v;
		return NB_OK;
	}
	size_t count = (size_t)d->n[0] * d->n[1] * d->n[2];
	float *len = malloc(count * sizeof *len);
	if (!len)
		return nb_error_set(err, NB_ERR_NOMEM, "volume writer: out of memory");
	for (size_t i = 0; i < count; i++) {
		const float *p = d->v + 3 * i;
		len[i] = (float)sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
	}
	out->v = *owned = len;
	return NB_OK;
}

int nb_volume_write_df3(const char *path, const struct nb_volume_dense *d, int bits, double lo,
			double hi, struct nb_error *err)
{
	struct nb_dense_volume s;
	float *owned;
	int rc = as_scalar(d, &s, &owned, err);
	if (!rc)
		rc = nb_io_df3_write(path, &s, bits, lo, hi, err);
	free(owned);
	return rc;
}

int nb_volume_write_raw(const char *path, const struct nb_volume_dense *d, enum nb_raw_type type,
			int big_endian, struct nb_error *err)
{
	struct nb_dense_volume s;
	float *owned;
	int rc = as_scalar(d, &s, &owned, err);
	if (!rc)
		rc = nb_io_raw_write(path, &s, type, big_endian, err);
	free(owned);
	return rc;
}

int nb_volume_write_nifti(const char *path, const struct nb_volume_dense *d, struct nb_error *err)
{
	if (d && d->ncomp == 3)
		return nb_error_set(err, NB_ERR_INVALID,
				    "%s: nimbus writes NIfTI files of one value per voxel, not vectors", path);
	struct nb_dense_volume s;
	float *owned;
	int rc = as_scalar(d, &s, &owned, err);
	if (!rc)
		rc = nb_io_nifti_write(path, &s, err);
	free(owned);
	return rc;
}

/* The block's 3x3 part is invertible (OpenVDB refuses a singular transform). */
static int invertible(const double m[12])
{
	double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
		     m[2] * (m[4] * m[9] - m[5] * m[8]);
	return isfinite(det) && det != 0.0;
}

/* The block built into a NanoVDB grid (voxels equal to the background inactive) as
 * nb_volume_from_dense builds one, converted back to OpenVDB by vdb.cpp and written to a
 * temporary beside path that is renamed over it once complete. */
int nb_volume_write_vdb(const char *path, const struct nb_volume_dense *d, double background,
			const char *grid, struct nb_error *err)
{
	if (!d || !d->v || d->n[0] < 1 || d->n[1] < 1 || d->n[2] < 1 ||
	    (d->ncomp != 1 && d->ncomp != 3))
		return nb_error_set(err, NB_ERR_INVALID, "%s: an empty or malformed block", path);
	if (!invertible(d->m))
		return nb_error_set(err, NB_ERR_INVALID, "%s: a block with a singular index-to-world map",
				    path);
	if (!isfinite(background))
		return nb_error_set(err, NB_ERR_INVALID, "%s: background %g", path, background);
	void *buf;
	size_t size;
	int rc = nb_vdb_from_dense(d->v, d->ncomp, d->n[0], d->n[1], d->n[2], d->m, background,
				   NULL, 0, &buf, &size, err);
	if (rc)
		return rc;
	struct nb_atomic a;
	if ((rc = nb_atomic_open(&a, path, err))) {
		free(buf);
		return rc;
	}
	/* OpenVDB opens the file by its name; the temporary's own stream is not used. */
	fclose(a.fp);
	a.fp = NULL;
	rc = nb_vdb_write(a.tmp, buf, size, grid ? grid : "density", err);
	free(buf);
	if (rc) {
		nb_atomic_abort(&a);
		return rc;
	}
	return nb_atomic_commit(&a, err);
}
