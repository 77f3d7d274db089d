/* volume_dense.c: the NIfTI and raw readers of volume.h - the file read as dense data
 * (volume_files.h), then built into a volume by nb_volume_from_dense, with background 0. */
#include "nimbus/volume.h"
#include "io/volume_files.h"
#include "core/error.h"

#include <stdio.h>
#include <string.h>

/* Puts "path: " before a message that does not start with it (nb_volume_from_dense's
 * messages name no file). */
static int with_path(struct nb_error *err, const char *path, int status)
{
	if (!err || status == NB_OK)
		return status;
	size_t n = strlen(path);
	if (strncmp(err->message, path, n) == 0 && err->message[n] == ':')
		return status;
	char msg[sizeof err->message];
	snprintf(msg, sizeof msg, "%s", err->message);
	return nb_error_set(err, status, "%s: %s", path, msg);
}

static int from_dense(struct nb_density_pool *pool, const char *path,
		      struct nb_dense_volume *d, const struct nb_volume_options *opt,
		      struct nb_volume **out, struct nb_error *err)
{
	int st = nb_volume_from_dense(pool, d->v, d->ncomp, d->nx, d->ny, d->nz, d->m,
				      0.0 /* background */, opt, out, err);
	nb_dense_volume_release(d);
	return with_path(err, path, st);
}

int nb_volume_read_nifti(struct nb_density_pool *pool, const char *path,
			 const struct nb_volume_options *opt, struct nb_volume **out,
			 struct nb_error *err)
{
	*out = NULL;
	struct nb_dense_volume d;
	int st = nb_io_nifti_read(path, opt ? opt->volume : 0, &d, err);
	if (st != NB_OK)
		return st;
	return from_dense(pool, path, &d, opt, out, err);
}

int nb_volume_read_raw(struct nb_density_pool *pool, const char *path, int nx, int ny,
		       int nz, enum nb_raw_type type, int big_endian,
		       const struct nb_volume_options *opt, struct nb_volume **out,
		       struct nb_error *err)
{
	*out = NULL;
	struct nb_dense_volume d;
	int st = nb_io_raw_read(path, nx, ny, nz, type, big_endian, &d, err);
	if (st != NB_OK)
		return st;
	return from_dense(pool, path, &d, opt, out, err);
}
