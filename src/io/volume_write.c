/* volume_write.c: the writers of volume.h (nb_volume_write_df3, _nifti, _raw) over the
 * file formats of volume_files.h. A vec3 block is written as its length where the format
 * holds one value per voxel (df3, raw); NIfTI takes ncomp 1 only. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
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
