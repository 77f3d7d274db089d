/* raw.c: raw voxel files (read and written) and df3 files (written) as dense volumes
 * (volume_files.h). */
#include "io/volume_files.h"
#include "io/atomic.h"
#include "core/error.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void nb_dense_volume_release(struct nb_dense_volume *d)
{
	free(d->v);
	memset(d, 0, sizeof *d);
}

static const char *type_name(enum nb_raw_type t)
{
	switch (t) {
	case NB_RAW_UINT8: return "uint8";
	case NB_RAW_UINT16: return "uint16";
	case NB_RAW_INT16: return "int16";
	case NB_RAW_FLOAT32: return "float32";
	}
	return "?";
}

/* Bytes per voxel; 0 for an unknown type. */
static size_t type_size(enum nb_raw_type t)
{
	switch (t) {
	case NB_RAW_UINT8: return 1;
	case NB_RAW_UINT16: case NB_RAW_INT16: return 2;
	case NB_RAW_FLOAT32: return 4;
	}
	return 0;
}

/* An unsigned integer of `size` bytes at p, in the given byte order. */
static uint32_t load(const unsigned char *p, size_t size, int big_endian)
{
	uint32_t x = 0;
	for (size_t b = 0; b < size; b++)
		x |= (uint32_t)p[big_endian ? b : size - 1 - b] << (8 * (size - 1 - b));
	return x;
}

static void store(unsigned char *p, uint32_t x, size_t size, int big_endian)
{
	for (size_t b = 0; b < size; b++)
		p[big_endian ? b : size - 1 - b] = (unsigned char)(x >> (8 * (size - 1 - b)));
}

static float decode(const unsigned char *p, enum nb_raw_type t, int big_endian)
{
	uint32_t x = load(p, type_size(t), big_endian);
	switch (t) {
	case NB_RAW_UINT8: return (float)(x / 255.0);
	case NB_RAW_UINT16: return (float)(x / 65535.0);
	case NB_RAW_INT16: return (float)((int16_t)(uint16_t)x / 32767.0);
	case NB_RAW_FLOAT32: {
		float f;
		memcpy(&f, &x, 4);
		return f;
	}
	}
	return 0.0f;
}

/* nx * ny * nz with overflow checked against a byte size of `size` per voxel. */
static int voxel_count(int nx, int ny, int nz, size_t size, size_t *count)
{
	if (nx < 1 || ny < 1 || nz < 1)
		return 0;
	size_t n, bytes;
	if (__builtin_mul_overflow((size_t)nx, (size_t)ny, &n) ||
	    __builtin_mul_overflow(n, (size_t)nz, &n) ||
	    __builtin_mul_overflow(n, size > sizeof(float) ? size : sizeof(float), &bytes) ||
	    bytes > (size_t)INT64_MAX)
		return 0;
	*count = n;
	return 1;
}

static int read_file(FILE *f, const char *path, size_t count, enum nb_raw_type type,
		     int big_endian, float *out, struct nb_error *err)
{
	size_t size = type_size(type);
	unsigned char buf[1 << 14];
	size_t per = sizeof buf / size;
	for (size_t done = 0; done < count;) {
		size_t n = count - done < per ? count - done : per;
		if (fread(buf, size, n, f) != n)
			return nb_error_set(err, NB_ERR_IO, "%s: read error after %zu of %zu voxels",
					    path, done, count);
		for (size_t i = 0; i < n; i++)
			out[done + i] = decode(buf + i * size, type, big_endian);
		done += n;
	}
	return NB_OK;
}

int nb_io_raw_read(const char *path, int nx, int ny, int nz, enum nb_raw_type type,
		   int big_endian, struct nb_dense_volume *out, struct nb_error *err)
{
	memset(out, 0, sizeof *out);
	size_t size = type_size(type), count;
	if (!size)
		return nb_error_set(err, NB_ERR_INVALID, "%s: unknown raw voxel type %d", path,
				    (int)type);
	if (!voxel_count(nx, ny, nz, size, &count))
		return nb_error_set(err, NB_ERR_INVALID,
				    "%s: raw size %dx%dx%d: every size must be >= 1 (and the "
				    "volume fit in memory)", path, nx, ny, nz);
	FILE *f = fopen(path, "rb");
	if (!f)
		return nb_error_set(err, NB_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
	long long len = -1;
	if (fseeko(f, 0, SEEK_END) == 0)
		len = (long long)ftello(f);
	if (len < 0 || fseeko(f, 0, SEEK_SET) != 0) {
		fclose(f);
		return nb_error_set(err, NB_ERR_IO, "%s: cannot read its length", path);
	}
	if ((unsigned long long)len != (unsigned long long)count * size) {
		fclose(f);
		return nb_error_set(err, NB_ERR_FORMAT,
				    "%s: a raw %dx%dx%d %s file must have %llu bytes (%zu voxels "
				    "of %zu), but it has %lld", path, nx, ny, nz, type_name(type),
				    (unsigned long long)count * size, count, size, len);
	}
	out->v = malloc(count * sizeof(float));
	if (!out->v) {
		fclose(f);
		return nb_error_set(err, NB_ERR_NOMEM, "%s: out of memory for %zu voxels", path,
				    count);
	}
	int st = read_file(f, path, count, type, big_endian, out->v, err);
	fclose(f);
	if (st != NB_OK) {
		nb_dense_volume_release(out);
		return st;
	}
	out->ncomp = 1, out->nx = nx, out->ny = ny, out->nz = nz;
	memset(out->m, 0, sizeof out->m);
	out->m[0] = 1.0 / nx, out->m[5] = 1.0 / ny, out->m[10] = 1.0 / nz;
	return NB_OK;
}

/* ---- writing ---- */

/* round(clamp(t, 0, 1) * full), NaN as 0. */
static uint32_t quantise(double t, double full)
{
	if (!(t > 0.0))
		return 0;
	if (t >= 1.0)
		return (uint32_t)full;
	return (uint32_t)floor(t * full + 0.5);
}

static uint32_t encode(float v, enum nb_raw_type t)
{
	switch (t) {
	case NB_RAW_UINT8: return quantise(v, 255.0);
	case NB_RAW_UINT16: return quantise(v, 65535.0);
	case NB_RAW_INT16: { /* [-1, 1] to -32767..32767 */
		double x = isnan(v) ? 0.0 : v < -1.0f ? -1.0 : v > 1.0f ? 1.0 : v;
		return (uint16_t)(int16_t)floor(x * 32767.0 + 0.5);
	}
	case NB_RAW_FLOAT32: {
		uint32_t x;
		memcpy(&x, &v, 4);
		return x;
	}
	}
	return 0;
}

/* Writes `count` voxels made by word(i) in `size` bytes each, after an optional header. */
static int write_voxels(const char *path, const unsigned char *header, size_t header_len,
			const struct nb_dense_volume *d, size_t size, int big_endian,
			uint32_t (*word)(const struct nb_dense_volume *, size_t, const void *),
			const void *arg, struct nb_error *err)
{
	struct nb_atomic a;
	int st = nb_atomic_open(&a, path, err);
	if (st != NB_OK)
		return st;
	size_t count = (size_t)d->nx * (size_t)d->ny * (size_t)d->nz;
	unsigned char buf[1 << 14];
	size_t per = sizeof buf / size;
	errno = 0;
	int ok = header_len == 0 || fwrite(header, 1, header_len, a.fp) == header_len;
	for (size_t done = 0; ok && done < count;) {
		size_t n = count - done < per ? count - done : per;
		for (size_t i = 0; i < n; i++)
			store(buf + i * size, word(d, done + i, arg), size, big_endian);
		ok = fwrite(buf, size, n, a.fp) == n;
		done += n;
	}
	if (!ok) {
		int e = errno;
		nb_atomic_abort(&a);
		return nb_error_set(err, NB_ERR_IO, "%s: cannot write: %s", path,
				    e ? strerror(e) : "write error");
	}
	return nb_atomic_commit(&a, err);
}

static int check_dense(const char *path, const struct nb_dense_volume *d, const char *what,
		       struct nb_error *err)
{
	size_t count;
	if (d->ncomp != 1 || !d->v)
		return nb_error_set(err, NB_ERR_INVALID,
				    "%s: %s output takes one value per voxel, not %d", path, what,
				    d->ncomp);
	if (!voxel_count(d->nx, d->ny, d->nz, 4, &count))
		return nb_error_set(err, NB_ERR_INVALID, "%s: size %dx%dx%d: every size must be "
				    ">= 1", path, d->nx, d->ny, d->nz);
	return NB_OK;
}

static uint32_t raw_word(const struct nb_dense_volume *d, size_t i, const void *arg)
{
	return encode(d->v[i], *(const enum nb_raw_type *)arg);
}

int nb_io_raw_write(const char *path, const struct nb_dense_volume *d, enum nb_raw_type type,
		    int big_endian, struct nb_error *err)
{
	size_t size = type_size(type);
	if (!size)
		return nb_error_set(err, NB_ERR_INVALID, "%s: unknown raw voxel type %d", path,
				    (int)type);
	int st = check_dense(path, d, "raw", err);
	if (st != NB_OK)
		return st;
	return write_voxels(path, NULL, 0, d, size, big_endian, raw_word, &type, err);
}

struct df3_map {
	double lo, scale, full; /* t = (v - lo) * scale */
};

static uint32_t df3_word(const struct nb_dense_volume *d, size_t i, const void *arg)
{
	const struct df3_map *map = arg;
	return quantise(((double)d->v[i] - map->lo) * map->scale, map->full);
}

int nb_io_df3_write(const char *path, const struct nb_dense_volume *d, int bits, double lo,
		    double hi, struct nb_error *err)
{
	if (bits != 8 && bits != 16 && bits != 32)
		return nb_error_set(err, NB_ERR_INVALID, "%s: df3 voxels of %d bits (8, 16 or 32)",
				    path, bits);
	if (!isfinite(lo) || !isfinite(hi) || lo == hi || !isfinite(1.0 / (hi - lo)))
		return nb_error_set(err, NB_ERR_INVALID,
				    "%s: df3 value range %g to %g: both finite and different", path,
				    lo, hi);
	int st = check_dense(path, d, "df3", err);
	if (st != NB_OK)
		return st;
	if (d->nx > 65535 || d->ny > 65535 || d->nz > 65535)
		return nb_error_set(err, NB_ERR_INVALID,
				    "%s: size %dx%dx%d: df3 sizes are at most 65535", path, d->nx,
				    d->ny, d->nz);
	unsigned char header[6];
	store(header, (uint32_t)d->nx, 2, 1);
	store(header + 2, (uint32_t)d->ny, 2, 1);
	store(header + 4, (uint32_t)d->nz, 2, 1);
	struct df3_map map = {lo, 1.0 / (hi - lo), bits == 32 ? 4294967295.0 : (double)((1u << bits) - 1)};
	return write_voxels(path, header, 6, d, (size_t)bits / 8, 1, df3_word, &map, err);
}
