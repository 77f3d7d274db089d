/* material.c: participating material (nimbus/material.h): POV-Ray's media defaults, the
 * checks and compilation done once before rendering, and the density and coefficients of a
 * medium over batches of points.
 *
 * Values follow POV-Ray 3.7's single-precision colours: a medium's density is the product of
 * its `density {}` colours, taken from the last block to the first with a running product
 * that starts at 1 (Evaluate_Density_Pigment walks its list backwards; in floats the order
 * shows in the last bit), and sigma_t multiplies that density by the extinction colour
 * A + e S computed once per medium, as its PostProcess does.
 *
 * Hot path: the integrator calls nb_medium_coefficients_n with its sample points. Each
 * density is evaluated through its compiled program over batches of NB_DENSITY_BATCH points
 * into stack buffers, then its transfer over the values: no allocation, no per-point
 * dispatch for the density tree.
 */
#include "nimbus/material.h"

#include <stdlib.h>
#include <string.h>

#include "core/error.h"

#define BATCH NB_DENSITY_BATCH

void nb_medium_init(struct nb_medium *m, double version)
{
	*m = (struct nb_medium){0};
	m->phase.kind = NB_PHASE_ISOTROPIC;
	m->phase.g = 0.0;
	m->extinction = 1.0;
	struct nb_media_sampling *s = &m->sampling;
	/* POV-Ray's Media starts from the old defaults; its parser switches to the 3.5 ones
	 * for scenes of language 3.5 and later. */
	if (version >= 3.5) {
		s->method = 3;
		s->intervals = 1;
		s->samples_min = s->samples_max = 10;
	} else {
		s->method = 1;
		s->intervals = 10;
		s->samples_min = s->samples_max = 1;
	}
	s->aa_level = 3;
	s->aa_threshold = 0.1;
	s->jitter = 0.0;
	s->ratio = 0.9;
	s->confidence = 0.9;
	s->variance = 1.0 / 128.0;
	s->collect = 1;
}

static int check_sampling(const struct nb_media_sampling *s, struct nb_error *err)
{
	if (s->method < 1 || s->method > 3)
		return nb_error_set(err, NB_ERR_INVALID, "media: method must be 1, 2 or 3 (got %d)",
				    s->method);
	if (s->intervals < 1)
		return nb_error_set(err, NB_ERR_INVALID, "media: intervals must be at least 1 "
				    "(got %d)", s->intervals);
	if (s->samples_min < 1)
		return nb_error_set(err, NB_ERR_INVALID, "media: samples must be at least 1 "
				    "(got %d)", s->samples_min);
	if (s->samples_max < s->samples_min)
		return nb_error_set(err, NB_ERR_INVALID, "media: maximum samples (%d) below the "
				    "minimum (%d)", s->samples_max, s->samples_min);
	if (!(s->aa_threshold > 0.0))
		return nb_error_set(err, NB_ERR_INVALID, "media: aa_threshold must be above 0 "
				    "(got %g)", s->aa_threshold);
	if (!(s->confidence >= 0.0 && s->confidence < 1.0))
		return nb_error_set(err, NB_ERR_INVALID, "media: confidence must be in [0, 1) "
				    "(got %g)", s->confidence);
	return NB_OK;
}

/* The density has no effect when the transfer is a constant colour. */
static int is_constant_pair(const struct nb_density_rgb *d)
{
	return d->transfer && d->transfer->kind == NB_TRANSFER_CONSTANT &&
	       (!d->density || d->density->kind == NB_DENSITY_CONSTANT);
}

int nb_medium_prepare(struct nb_medium *m, struct nb_error *err)
{
	nb_medium_release(m);
	int status = check_sampling(&m->sampling, err);
	if (status != NB_OK)
		return status;
	if (m->n_densities < 0 || (m->n_densities > 0 && !m->densities))
		return nb_error_set(err, NB_ERR_INVALID, "media: %d densities without a list",
				    m->n_densities);
	m->constant_density = 1;
	if (m->n_densities == 0)
		return NB_OK;
	m->programs = calloc((size_t)m->n_densities, sizeof *m->programs);
	if (!m->programs)
		return nb_error_set(err, NB_ERR_NOMEM, "out of memory preparing a medium");
	for (int i = 0; i < m->n_densities; i++) {
		const struct nb_density_rgb *d = &m->densities[i];
		if (!is_constant_pair(d))
			m->constant_density = 0;
		if (!d->density)
			continue; /* the constant 0: nothing to compile */
		status = nb_density_program_new(d->density, &m->programs[i], err);
		if (status != NB_OK) {
			nb_medium_release(m);
			return status;
		}
	}
	return NB_OK;
}

void nb_medium_release(struct nb_medium *m)
{
	if (m->programs) {
		for (int i = 0; i < m->n_densities; i++)
			nb_density_program_free(m->programs[i]);
		free(m->programs);
	}
	m->programs = NULL;
	m->constant_density = 0;
}

/* Density i's colour at m <= BATCH points. Before nb_medium_prepare (no programs) the tree
 * is walked instead: the same values, only slower. */
static void density_batch(const struct nb_medium *med, int i, size_t m, const double *x,
			  const double *y, const double *z, float *c)
{
	const struct nb_density_rgb *d = &med->densities[i];
	const struct nb_transfer *tf = d->transfer;
	double v[BATCH];
	if (tf && tf->kind == NB_TRANSFER_CONSTANT) {
		/* The value is not looked at: skip evaluating the density. */
		for (size_t j = 0; j < m; j++)
			memcpy(c + 3 * j, tf->rgb, sizeof tf->rgb);
		return;
	}
	if (!d->density)
		memset(v, 0, m * sizeof *v);
	else if (med->programs && med->programs[i])
		nb_density_program_eval_n(med->programs[i], m, x, y, z, v);
	else
		nb_density_eval_n(d->density, m, x, y, z, v);
	if (!d->density || !tf || (tf->kind != NB_TRANSFER_MAPPED && tf->kind != NB_TRANSFER_GENERAL)) {
		nb_transfer_eval_n(tf, m, v, x, y, z, c);
		return;
	}
	double qx[BATCH], qy[BATCH], qz[BATCH];
	for (size_t j = 0; j < m; j++) {
		double q[3];
		nb_density_map_point(d->density, x[j], y[j], z[j], q);
		qx[j] = q[0];
		qy[j] = q[1];
		qz[j] = q[2];
	}
	nb_transfer_eval_n(tf, m, v, qx, qy, qz, c);
}

/* The product runs over the blocks from the last written to the first (POV-Ray walks its
 * list backwards). Points whose product is already 0 in every channel stay 0 (densities
 * and map colours are finite), so later blocks are evaluated only at the points still
 * alive: in a container whose outer block is spherical, half the points skip the costly
 * inner patterns. */
static void density_n_batch(const struct nb_medium *med, size_t m, const double *x,
			    const double *y, const double *z, float *rgb)
{
	for (size_t j = 0; j < 3 * m; j++)
		rgb[j] = 1.0f;
	size_t live[BATCH], n_live = m;
	for (size_t j = 0; j < m; j++)
		live[j] = j;
	for (int i = med->n_densities - 1; i >= 0 && n_live > 0; i--) {
		float c[3 * BATCH];
		if (n_live == m) {
			density_batch(med, i, m, x, y, z, c);
			for (size_t j = 0; j < 3 * m; j++)
				rgb[j] *= c[j];
		} else {
			double lx[BATCH], ly[BATCH], lz[BATCH];
			for (size_t j = 0; j < n_live; j++) {
				lx[j] = x[live[j]];
				ly[j] = y[live[j]];
				lz[j] = z[live[j]];
			}
			density_batch(med, i, n_live, lx, ly, lz, c);
			for (size_t j = 0; j < n_live; j++)
				for (int k = 0; k < 3; k++)
					rgb[3 * live[j] + k] *= c[3 * j + k];
		}
		if (i > 0) {
			size_t kept = 0;
			for (size_t j = 0; j < n_live; j++) {
				const float *v = &rgb[3 * live[j]];
				if (v[0] != 0.0f || v[1] != 0.0f || v[2] != 0.0f)
					live[kept++] = live[j];
			}
			n_live = kept;
		}
	}
}

void nb_medium_density_n(const struct nb_medium *m, size_t n, const double *x, const double *y,
			 const double *z, float *rgb)
{
	for (size_t off = 0; off < n; off += BATCH) {
		size_t k = n - off < BATCH ? n - off : BATCH;
		density_n_batch(m, k, x + off, y + off, z + off, rgb + 3 * off);
	}
}

static void scale(float *out, const float *d, const float coef[3], size_t m)
{
	for (size_t j = 0; j < m; j++)
		for (int c = 0; c < 3; c++)
			out[3 * j + c] = d[3 * j + c] * coef[c];
}

void nb_medium_coefficients_n(const struct nb_medium *m, size_t n, const double *x,
			      const double *y, const double *z, const struct nb_medium_coeffs *out)
{
	if (!out->sigma_a && !out->emission && !out->sigma_s && !out->sigma_t)
		return;
	float ext[3];
	for (int c = 0; c < 3; c++)
		ext[c] = m->absorption[c] + (float)(m->extinction * (double)m->scattering[c]);
	for (size_t off = 0; off < n; off += BATCH) {
		size_t k = n - off < BATCH ? n - off : BATCH;
		float d[3 * BATCH];
		density_n_batch(m, k, x + off, y + off, z + off, d);
		if (out->sigma_a)
			scale(out->sigma_a + 3 * off, d, m->absorption, k);
		if (out->emission)
			scale(out->emission + 3 * off, d, m->emission, k);
		if (out->sigma_s)
			scale(out->sigma_s + 3 * off, d, m->scattering, k);
		if (out->sigma_t)
			scale(out->sigma_t + 3 * off, d, ext, k);
	}
}
