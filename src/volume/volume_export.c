/* volume_export.c: a volume's values as a dense block (nimbus/volume.h, nb_volume_to_dense),
 * for `nimbus convert` and for anyone who wants the voxels as an array. Written over the
 * public volume interface only: voxels through nb_volume_voxel, resampled values through
 * the volume's own density.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "nimbus/volume.h"

void nb_volume_dense_release(struct nb_volume_dense *d)
{
	if (!d)
		return;
	free(d->v);
	memset(d, 0, sizeof *d);
}

/* m times the index map that takes block index b to source index o + s b (per axis). */
static void compose(const double m[12], const double o[3], const double s[3], double out[12])
{
	for (int r = 0; r < 3; r++) {
		const double *row = m + 4 * r;
		for (int c = 0; c < 3; c++)
			out[4 * r + c] = row[c] * s[c];
		out[4 * r + 3] = row[0] * o[0] + row[1] * o[1] + row[2] * o[2] + row[3];
	}
}

static void to_world(const double m[12], const double ijk[3], double w[3])
{
	for (int r = 0; r < 3; r++)
		w[r] = m[4 * r] * ijk[0] + m[4 * r + 1] * ijk[1] + m[4 * r + 2] * ijk[2] + m[4 * r + 3];
}

int nb_volume_to_dense(const struct nb_volume *v, int pad, const int samples[3], int interpolate,
		       struct nb_volume_dense *out, struct nb_error *err)
{
	struct nb_volume_info info;
	double o[3], s[3];
	int n[3];

	memset(out, 0, sizeof *out);
	if (!v || pad < 0 || pad > 1 << 20)
		return nb_error_set(err, NB_ERR_INVALID, "convert: a padding of %d voxels", pad);
	nb_volume_get_info(v, &info);
	out->ncomp = info.type == NB_VOLUME_VEC3 ? 3 : 1;
	int empty = info.index_min[0] > info.index_max[0] || info.index_min[1] > info.index_max[1] ||
		    info.index_min[2] > info.index_max[2];
	for (int a = 0; a < 3; a++) {
		double lo = empty ? 0 : info.index_min[a], hi = empty ? 0 : info.index_max[a];
		if (samples) {
			if (samples[a] < 2)
				return nb_error_set(err, NB_ERR_INVALID,
						    "convert: resampling needs at least 2 samples per axis, not %d",
						    samples[a]);
			s[a] = (hi - lo) / (samples[a] - 1);
			if (s[a] == 0)
				s[a] = 1;
			n[a] = samples[a] + 2 * pad;
		} else {
			s[a] = 1;
			n[a] = (int)(hi - lo) + 1 + 2 * pad;
		}
		o[a] = lo - pad * s[a];
	}
	uint64_t count = (uint64_t)n[0] * (uint64_t)n[1] * (uint64_t)n[2] * (uint64_t)out->ncomp;
	if (count > (1ull << 31))
		return nb_error_set(err, NB_ERR_INVALID,
				    "convert: %d x %d x %d voxels is more than nimbus converts at once",
				    n[0], n[1], n[2]);
	float *vals = malloc((size_t)count * sizeof *vals);
	if (!vals)
		return nb_error_set(err, NB_ERR_NOMEM, "convert: out of memory for %d x %d x %d voxels",
				    n[0], n[1], n[2]);

	struct nb_density_pool *pool = NULL;
	const struct nb_density *d[3] = {NULL, NULL, NULL};
	if (samples) {
		pool = nb_density_pool_new();
		for (int c = 0; pool && c < out->ncomp; c++)
			d[c] = nb_density_volume(pool, v, interpolate, out->ncomp == 3 ? c : -1);
		if (!pool || !d[0] || (out->ncomp == 3 && (!d[1] || !d[2]))) {
			nb_density_pool_free(pool);
			free(vals);
			return nb_error_set(err, NB_ERR_NOMEM, "convert: out of memory");
		}
	}
	size_t at = 0;
	for (int k = 0; k < n[2]; k++)
		for (int j = 0; j < n[1]; j++)
			for (int i = 0; i < n[0]; i++) {
				double ijk[3] = {o[0] + i * s[0], o[1] + j * s[1], o[2] + k * s[2]};
				if (samples) {
					double w[3];
					to_world(info.m, ijk, w);
					for (int c = 0; c < out->ncomp; c++)
						vals[at++] = (float)nb_density_eval(d[c], w[0], w[1], w[2]);
				} else {
					for (int c = 0; c < out->ncomp; c++)
						vals[at++] = (float)nb_volume_voxel(v, (int)ijk[0], (int)ijk[1],
										    (int)ijk[2], c);
				}
			}
	nb_density_pool_free(pool);
	out->v = vals;
	memcpy(out->n, n, sizeof n);
	compose(info.m, o, s, out->m);
	return NB_OK;
}
