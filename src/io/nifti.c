/* nifti.c: NIfTI-1 and NIfTI-2 volumes (volume_files.h).
 *
 * libnifti2 turns a header into a nifti_image (byte swapping, the quaternion and the sform,
 * units) and gives the quaternion of a matrix when writing. Its file readers are not used:
 * they print to stderr on every failure whatever the debug level, and they cannot tell a
 * truncated file from a missing one. So the header is read and checked here (everything
 * nifti_convert_n?hdr2nim would complain about), and the voxels are read here with zlib,
 * which reads compressed and plain files alike.
 */
#include "io/volume_files.h"
#include "io/atomic.h"
#include "core/error.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nifti2_io.h>
#include <zlib.h>

/* Voxels converted per read. */
enum { CHUNK = 1 << 16 };

/* What the header says, in this machine's byte order. */
struct header {
	int version;        /* 1 or 2 */
	int swap;           /* the file's byte order is not this machine's */
	int64_t dim[8];     /* dims beyond dim[0] are 1 */
	int datatype;
	int64_t vox_offset;
	union {             /* the header as read (file byte order), for libnifti2 */
		nifti_1_header n1;
		nifti_2_header n2;
		unsigned char bytes[sizeof(nifti_2_header)];
	} raw;
};

static int32_t swap32(int32_t x)
{
	uint32_t u = (uint32_t)x;
	return (int32_t)(u >> 24 | (u >> 8 & 0xff00u) | (u << 8 & 0xff0000u) | u << 24);
}

/* The version and byte order from sizeof_hdr (348 or 540 in either order). */
static int header_kind(const unsigned char *b, int *version, int *swap)
{
	int32_t size;
	memcpy(&size, b, 4);
	for (*swap = 0; *swap < 2; (*swap)++, size = swap32(size)) {
		if (size == (int32_t)sizeof(nifti_1_header) || size == (int32_t)sizeof(nifti_2_header)) {
			*version = size == (int32_t)sizeof(nifti_1_header) ? 1 : 2;
			return 1;
		}
	}
	return 0;
}

static int check_magic(const struct header *h, const char *path, struct nb_error *err)
{
	const char *magic = h->version == 1 ? h->raw.n1.magic : h->raw.n2.magic;
	char want[4] = {'n', '+', (char)('0' + h->version), '\0'};
	if (memcmp(magic, want, 4) == 0)
		return NB_OK;
	if (magic[0] == 'n' && magic[1] == 'i' && magic[2] == want[2] && magic[3] == '\0')
		return nb_error_set(err, NB_ERR_FORMAT,
				    "%s: a two-file NIfTI-%d header (.hdr and .img); only single "
				    ".nii files are read", path, h->version);
	if (h->version == 1)
		return nb_error_set(err, NB_ERR_FORMAT,
				    "%s: not a NIfTI file (a 348-byte header without the NIfTI "
				    "magic \"n+1\": ANALYZE 7.5 or something else)", path);
	return nb_error_set(err, NB_ERR_FORMAT,
			    "%s: not a NIfTI file (a 540-byte header without the NIfTI-2 magic)",
			    path);
}

/* Dimensions, data type and voxel offset from a swapped copy of the header. */
static void header_fields(struct header *h)
{
	int64_t dim[8];
	if (h->version == 1) {
		nifti_1_header c = h->raw.n1;
		if (h->swap)
			nifti_swap_as_nifti1(&c);
		for (int i = 0; i < 8; i++)
			dim[i] = c.dim[i];
		h->datatype = c.datatype;
		h->vox_offset = isfinite(c.vox_offset) && c.vox_offset > 0 ? (int64_t)c.vox_offset : 0;
	} else {
		nifti_2_header c = h->raw.n2;
		if (h->swap)
			nifti_swap_as_nifti2(&c);
		memcpy(dim, c.dim, sizeof dim);
		h->datatype = c.datatype;
		h->vox_offset = c.vox_offset;
	}
	int64_t hsize = h->version == 1 ? (int64_t)sizeof(nifti_1_header)
					: (int64_t)sizeof(nifti_2_header);
	if (h->vox_offset < hsize)
		h->vox_offset = hsize; /* as libnifti2 and nibabel take it */
	for (int i = 0; i < 8; i++)
		h->dim[i] = i == 0 || i <= dim[0] ? dim[i] : 1;
}

static int supported_type(int dt)
{
	switch (dt) {
	case DT_UINT8: case DT_INT8: case DT_INT16: case DT_UINT16: case DT_INT32:
	case DT_UINT32: case DT_INT64: case DT_UINT64: case DT_FLOAT32: case DT_FLOAT64:
	case DT_RGB24:
		return 1;
	default:
		return 0;
	}
}

static int check_header(const struct header *h, const char *path, struct nb_error *err)
{
	if (h->dim[0] < 1 || h->dim[0] > 7)
		return nb_error_set(err, NB_ERR_FORMAT,
				    "%s: NIfTI header gives %lld dimensions (dim[0] must be 1 to 7)",
				    path, (long long)h->dim[0]);
	for (int i = 1; i <= h->dim[0]; i++)
		if (h->dim[i] < 1)
			return nb_error_set(err, NB_ERR_FORMAT,
					    "%s: NIfTI dimension %d has size %lld (sizes must be "
					    ">= 1)", path, i, (long long)h->dim[i]);
	for (int i = 1; i <= 3; i++)
		if (h->dim[i] > INT_MAX)
			return nb_error_set(err, NB_ERR_FORMAT, "%s: NIfTI dimension %d has size "
					    "%lld, too large", path, i, (long long)h->dim[i]);
	if (!supported_type(h->datatype))
		return nb_error_set(err, NB_ERR_FORMAT,
				    "%s: NIfTI data type %s (code %d) is not read (nimbus reads "
				    "uint8, int8, int16, uint16, int32, uint32, int64, uint64, "
				    "float32, float64 and RGB24)", path,
				    nifti_datatype_string(h->datatype), h->datatype);
	return NB_OK;
}

/* Reads and checks the header; on success *nim is libnifti2's image of it. */
static int read_header(gzFile gz, const char *path, struct header *h, nifti_image **nim,
		       struct nb_error *err)
{
	memset(h, 0, sizeof *h);
	int n = gzread(gz, h->raw.bytes, (unsigned)sizeof(nifti_1_header));
	if (n < 0)
		return nb_error_set(err, NB_ERR_FORMAT, "%s: damaged compressed data (%s)", path,
				    gzerror(gz, &n));
	if (n < (int)sizeof(nifti_1_header) || !header_kind(h->raw.bytes, &h->version, &h->swap))
		return nb_error_set(err, NB_ERR_FORMAT,
				    "%s: not a NIfTI file (%s)", path,
				    n < (int)sizeof(nifti_1_header)
					    ? "shorter than the 348-byte NIfTI-1 header"
					    : "its first 4 bytes give no NIfTI header size, 348 or 540");
	if (h->version == 2) {
		unsigned rest = (unsigned)(sizeof(nifti_2_header) - sizeof(nifti_1_header));
		int m = gzread(gz, h->raw.bytes + sizeof(nifti_1_header), rest);
		if (m != (int)rest)
			return nb_error_set(err, NB_ERR_FORMAT,
					    "%s: truncated within the 540-byte NIfTI-2 header", path);
	}
	int st = check_magic(h, path, err);
	if (st != NB_OK)
		return st;
	header_fields(h);
	if ((st = check_header(h, path, err)) != NB_OK)
		return st;
	*nim = h->version == 1 ? nifti_convert_n1hdr2nim(h->raw.n1, NULL)
			       : nifti_convert_n2hdr2nim(h->raw.n2, NULL);
	if (!*nim)
		return nb_error_set(err, NB_ERR_NOMEM, "%s: out of memory for the NIfTI header",
				    path);
	return NB_OK;
}

/* ---- voxels ---- */

#define CONVERT(T)                                                                  \
	for (size_t i = 0; i < n; i++) {                                             \
		double x = (double)((const T *)src)[i] * slope + inter;              \
		dst[i] = isnan(x) ? 0.0f : (float)x;                                 \
	}                                                                            \
	break

/* n values of type dt at src to floats, scaled; NaN becomes 0. */
static void convert(const void *src, int dt, size_t n, double slope, double inter, float *dst)
{
	switch (dt) {
	case DT_UINT8: CONVERT(uint8_t);
	case DT_INT8: CONVERT(int8_t);
	case DT_INT16: CONVERT(int16_t);
	case DT_UINT16: CONVERT(uint16_t);
	case DT_INT32: CONVERT(int32_t);
	case DT_UINT32: CONVERT(uint32_t);
	case DT_INT64: CONVERT(int64_t);
	case DT_UINT64: CONVERT(uint64_t);
	case DT_FLOAT32: CONVERT(float);
	case DT_FLOAT64: CONVERT(double);
	case DT_RGB24:
		for (size_t i = 0; i < 3 * n; i++)
			dst[i] = (float)((const uint8_t *)src)[i];
		break;
	}
}
#undef CONVERT

/* Why a read stopped short: zlib's message for a damaged stream, else truncation. */
static int short_read(gzFile gz, const char *path, const char *what, long long got,
		      long long want, struct nb_error *err)
{
	int code = Z_OK;
	const char *msg = gzerror(gz, &code);
	if (code != Z_OK && code != Z_BUF_ERROR)
		return nb_error_set(err, NB_ERR_FORMAT, "%s: damaged compressed data in %s (%s)",
				    path, what, msg);
	return nb_error_set(err, NB_ERR_FORMAT,
			    "%s: truncated: %s ends after %lld of its %lld bytes", path, what, got,
			    want);
}

/* Reads count voxels of nim's type into out (ncomp floats each), CHUNK at a time. */
static int read_voxels(gzFile gz, const char *path, const nifti_image *nim, size_t count,
		       float *out, struct nb_error *err)
{
	size_t nbyper = (size_t)nim->nbyper, ncomp = nim->datatype == DT_RGB24 ? 3 : 1;
	void *buf = malloc(CHUNK * nbyper);
	if (!buf)
		return nb_error_set(err, NB_ERR_NOMEM, "%s: out of memory", path);
	double slope = nim->scl_slope, inter = nim->scl_inter;
	if (nim->datatype == DT_RGB24 || slope == 0.0 || !isfinite(slope) || !isfinite(inter))
		slope = 1.0, inter = 0.0;
	int swap = nim->byteorder != nifti_short_order() && nim->swapsize > 1;
	for (size_t done = 0; done < count;) {
		size_t n = count - done < CHUNK ? count - done : CHUNK;
		int got = gzread(gz, buf, (unsigned)(n * nbyper));
		if (got < 0 || (size_t)got != n * nbyper) {
			free(buf);
			long long have = (long long)(done * nbyper) + (got > 0 ? got : 0);
			return short_read(gz, path, "the voxel data", have,
					  (long long)(count * nbyper), err);
		}
		if (swap)
			nifti_swap_Nbytes((int64_t)(n * nbyper / (size_t)nim->swapsize),
					  nim->swapsize, buf);
		convert(buf, nim->datatype, n, slope, inter, out + done * ncomp);
		done += n;
	}
	free(buf);
	return NB_OK;
}

/* A compressed file is read to its end, so that zlib checks the stream's length and CRC. */
static int check_stream_end(gzFile gz, const char *path, struct nb_error *err)
{
	unsigned char buf[1 << 14];
	int n;
	while ((n = gzread(gz, buf, sizeof buf)) > 0)
		;
	if (n < 0)
		return short_read(gz, path, "the compressed stream", 0, 0, err);
	int code = Z_OK;
	const char *msg = gzerror(gz, &code);
	if (code != Z_OK)
		return nb_error_set(err, NB_ERR_FORMAT,
				    "%s: the compressed stream is truncated or damaged (%s)", path,
				    msg);
	return NB_OK;
}

/* ---- placement ---- */

static void affine_of(const nifti_image *nim, double m[12])
{
	/* libnifti2 fills qto_xyz with NIfTI's method 1 (voxel sizes) when qform_code is 0. */
	const nifti_dmat44 *a = nim->sform_code > 0 ? &nim->sto_xyz : &nim->qto_xyz;
	double unit = nim->xyz_units == NIFTI_UNITS_METER	 ? 1000.0
		      : nim->xyz_units == NIFTI_UNITS_MICRON ? 0.001
							     : 1.0;
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 4; c++)
			m[4 * r + c] = a->m[r][c] * unit;
}

/* Everything after the header: which volume, where it starts, the voxels. */
static int read_volume(gzFile gz, const char *path, const struct header *h,
		       const nifti_image *nim, int volume, struct nb_dense_volume *out,
		       struct nb_error *err)
{
	int64_t volumes = 1;
	for (int i = 4; i <= 7; i++)
		volumes *= h->dim[i];
	if (volume < 0 || volume >= volumes)
		return nb_error_set(err, NB_ERR_INVALID,
				    "%s: volume %d asked for, but the file has %lld volume%s "
				    "(0 to %lld)", path, volume, (long long)volumes,
				    volumes == 1 ? "" : "s", (long long)volumes - 1);
	size_t count, bytes, total, ncomp = h->datatype == DT_RGB24 ? 3 : 1;
	if (__builtin_mul_overflow((size_t)h->dim[1], (size_t)h->dim[2], &count) ||
	    __builtin_mul_overflow(count, (size_t)h->dim[3], &count) ||
	    __builtin_mul_overflow(count, (size_t)nim->nbyper, &bytes) ||
	    __builtin_mul_overflow(bytes, (size_t)volumes, &total) ||
	    count * ncomp > SIZE_MAX / sizeof(float) || total > (size_t)INT64_MAX / 2)
		return nb_error_set(err, NB_ERR_FORMAT, "%s: NIfTI sizes too large", path);
	struct stat sb;
	if (gzdirect(gz) && stat(path, &sb) == 0 &&
	    (int64_t)sb.st_size < h->vox_offset + (int64_t)total)
		return nb_error_set(err, NB_ERR_FORMAT,
				    "%s: truncated: the header needs %lld bytes (%lld of data at "
				    "offset %lld), the file has %lld", path,
				    (long long)(h->vox_offset + (int64_t)total), (long long)total,
				    (long long)h->vox_offset, (long long)sb.st_size);
	int64_t start = h->vox_offset + (int64_t)volume * (int64_t)bytes;
	if (gzseek(gz, (z_off_t)start, SEEK_SET) != (z_off_t)start)
		return short_read(gz, path, "the file before the voxel data", 0, start, err);
	out->v = malloc(count * ncomp * sizeof(float));
	if (!out->v)
		return nb_error_set(err, NB_ERR_NOMEM, "%s: out of memory for %zu voxels", path,
				    count);
	out->ncomp = (int)ncomp;
	out->nx = (int)h->dim[1], out->ny = (int)h->dim[2], out->nz = (int)h->dim[3];
	affine_of(nim, out->m);
	int st = read_voxels(gz, path, nim, count, out->v, err);
	if (st == NB_OK && !gzdirect(gz))
		st = check_stream_end(gz, path, err);
	return st;
}

int nb_io_nifti_read(const char *path, int volume, struct nb_dense_volume *out,
		     struct nb_error *err)
{
	memset(out, 0, sizeof *out);
	errno = 0;
	gzFile gz = gzopen(path, "rb");
	if (!gz)
		return nb_error_set(err, errno ? NB_ERR_IO : NB_ERR_NOMEM, "%s: cannot open: %s",
				    path, errno ? strerror(errno) : "out of memory");
	struct header *h = malloc(sizeof *h);
	nifti_image *nim = NULL;
	int st = h ? read_header(gz, path, h, &nim, err)
		   : nb_error_set(err, NB_ERR_NOMEM, "%s: out of memory", path);
	if (st == NB_OK)
		st = read_volume(gz, path, h, nim, volume, out, err);
	if (nim)
		nifti_image_free(nim);
	free(h);
	gzclose(gz);
	if (st != NB_OK)
		nb_dense_volume_release(out);
	return st;
}

/* ---- writing ---- */

/* Columns orthogonal to one part in 1e6: the affine is a rotation (or reflection) times axis
 * scales, which a qform can hold. */
static int rotation_scale(const double m[12], double len[3])
{
	for (int c = 0; c < 3; c++)
		len[c] = sqrt(m[c] * m[c] + m[4 + c] * m[4 + c] + m[8 + c] * m[8 + c]);
	for (int a = 0; a < 3; a++) {
		if (!(len[a] > 0.0) || !isfinite(len[a]))
			return 0;
		for (int b = a + 1; b < 3; b++) {
			double dot = m[a] * m[b] + m[4 + a] * m[4 + b] + m[8 + a] * m[8 + b];
			if (fabs(dot) > 1e-6 * len[a] * len[b])
				return 0;
		}
	}
	return 1;
}

static void fill_header(nifti_1_header *h, const struct nb_dense_volume *d)
{
	memset(h, 0, sizeof *h);
	h->sizeof_hdr = (int)sizeof *h;
	h->dim[0] = 3, h->dim[1] = (short)d->nx, h->dim[2] = (short)d->ny;
	h->dim[3] = (short)d->nz;
	for (int i = 4; i < 8; i++)
		h->dim[i] = 1;
	h->datatype = DT_FLOAT32, h->bitpix = 32;
	h->vox_offset = (float)(sizeof *h + 4);
	h->xyzt_units = NIFTI_UNITS_MM;
	strcpy(h->descrip, "nimbus");
	strcpy(h->magic, "n+1");
	const double *m = d->m;
	float *srow[3] = {h->srow_x, h->srow_y, h->srow_z};
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 4; c++)
			srow[r][c] = (float)m[4 * r + c];
	h->sform_code = NIFTI_XFORM_SCANNER_ANAT;
	double len[3];
	int qform = rotation_scale(m, len);
	h->pixdim[0] = 1.0f;
	for (int c = 0; c < 3; c++)
		h->pixdim[c + 1] = len[c] > 0.0 && isfinite(len[c]) ? (float)len[c] : 1.0f;
	if (!qform)
		return;
	nifti_dmat44 a;
	memset(&a, 0, sizeof a);
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 4; c++)
			a.m[r][c] = m[4 * r + c];
	a.m[3][3] = 1.0;
	double qb, qc, qd, qx, qy, qz, dx, dy, dz, qfac;
	nifti_dmat44_to_quatern(a, &qb, &qc, &qd, &qx, &qy, &qz, &dx, &dy, &dz, &qfac);
	h->quatern_b = (float)qb, h->quatern_c = (float)qc, h->quatern_d = (float)qd;
	h->qoffset_x = (float)qx, h->qoffset_y = (float)qy, h->qoffset_z = (float)qz;
	h->pixdim[0] = (float)qfac;
	h->qform_code = NIFTI_XFORM_SCANNER_ANAT;
}

static int ends_with(const char *s, const char *tail)
{
	size_t n = strlen(s), t = strlen(tail);
	return n >= t && strcmp(s + n - t, tail) == 0;
}

/* Writes n bytes through fp or, when gz is set, through it. */
static int put(FILE *fp, gzFile gz, const void *p, size_t n)
{
	if (!gz)
		return fwrite(p, 1, n, fp) == n;
	for (const char *c = p; n > 0;) {
		unsigned k = n > (1u << 30) ? 1u << 30 : (unsigned)n;
		if (gzwrite(gz, c, k) != (int)k)
			return 0;
		c += k, n -= k;
	}
	return 1;
}

static int write_body(struct nb_atomic *a, const struct nb_dense_volume *d, const char *path,
		      struct nb_error *err)
{
	nifti_1_header h;
	fill_header(&h, d);
	static const char extender[4] = {0, 0, 0, 0};
	gzFile gz = NULL;
	if (ends_with(path, ".gz")) {
		int fd = dup(fileno(a->fp));
		if (fd < 0 || !(gz = gzdopen(fd, "wb6"))) {
			if (fd >= 0)
				close(fd);
			return nb_error_set(err, NB_ERR_NOMEM, "%s: cannot start compressing",
					    path);
		}
	}
	size_t count = (size_t)d->nx * (size_t)d->ny * (size_t)d->nz;
	int ok = put(a->fp, gz, &h, sizeof h) && put(a->fp, gz, extender, 4) &&
		 put(a->fp, gz, d->v, count * sizeof(float));
	if (gz && gzclose(gz) != Z_OK)
		ok = 0;
	if (!ok)
		return nb_error_set(err, NB_ERR_IO, "%s: cannot write: %s", path,
				    errno ? strerror(errno) : "write error");
	return NB_OK;
}

int nb_io_nifti_write(const char *path, const struct nb_dense_volume *d, struct nb_error *err)
{
	if (d->ncomp != 1 || !d->v)
		return nb_error_set(err, NB_ERR_INVALID,
				    "%s: NIfTI output takes one value per voxel, not %d", path,
				    d->ncomp);
	if (d->nx < 1 || d->ny < 1 || d->nz < 1 || d->nx > SHRT_MAX || d->ny > SHRT_MAX ||
	    d->nz > SHRT_MAX)
		return nb_error_set(err, NB_ERR_INVALID,
				    "%s: size %dx%dx%d: NIfTI-1 sizes are 1 to %d", path, d->nx,
				    d->ny, d->nz, SHRT_MAX);
	struct nb_atomic a;
	int st = nb_atomic_open(&a, path, err);
	if (st != NB_OK)
		return st;
	errno = 0;
	st = write_body(&a, d, path, err);
	if (st != NB_OK) {
		nb_atomic_abort(&a);
		return st;
	}
	return nb_atomic_commit(&a, err);
}
