/* test_raw.c: raw voxel files and df3 output (src/io/raw.c).
 *
 * Raw files are built byte by byte here, for the four types in both byte orders, and must
 * read as raw / 255, raw / 65535, raw / 32767 or the float itself, placed by
 * diag(1/nx, 1/ny, 1/nz); a file one byte too long or too short is refused with both
 * lengths in the message. Writing what was read gives the same bytes back. df3 files
 * written by nb_io_df3_write are read with nb_grid_read_df3 (the reader POV-Ray's
 * density_file df3 goes through) and must hold round((v - lo) / (hi - lo) * (2^bits - 1)).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nimbus/density.h"
#include "io/volume_files.h"
#include "tap.h"

enum { NX = 3, NY = 4, NZ = 2, N = NX * NY * NZ };

static char dir[512];

static const char *name_of(enum nb_raw_type t)
{
	static const char *names[] = {"uint8", "uint16", "int16", "float32"};
	return names[t];
}

static size_t size_of(enum nb_raw_type t)
{
	return t == NB_RAW_UINT8 ? 1 : t == NB_RAW_FLOAT32 ? 4 : 2;
}

/* Voxel i's stored word for type t: extremes first, then a spread. */
static uint32_t word_of(enum nb_raw_type t, int i)
{
	switch (t) {
	case NB_RAW_UINT8: return i == 0 ? 0 : i == 1 ? 255 : (uint32_t)(i * 37 % 256);
	case NB_RAW_UINT16: return i == 0 ? 0 : i == 1 ? 65535 : (uint32_t)(i * 7919 % 65536);
	case NB_RAW_INT16: {
		int v = i == 0 ? -32767 : i == 1 ? 32767 : i == 2 ? 0 : (i * 7919 % 65535) - 32767;
		return (uint16_t)(int16_t)v;
	}
	case NB_RAW_FLOAT32: {
		float f = i == 0 ? -0.0f : i == 1 ? 3.0e38f : i == 2 ? 1.0e-40f
						: (float)(sin(i) * pow(10.0, i % 9 - 4));
		uint32_t x;
		memcpy(&x, &f, 4);
		return x;
	}
	}
	return 0;
}

static float value_of(enum nb_raw_type t, uint32_t w)
{
	switch (t) {
	case NB_RAW_UINT8: return (float)(w / 255.0);
	case NB_RAW_UINT16: return (float)(w / 65535.0);
	case NB_RAW_INT16: return (float)((int16_t)(uint16_t)w / 32767.0);
	case NB_RAW_FLOAT32: {
		float f;
		memcpy(&f, &w, 4);
		return f;
	}
	}
	return 0.0f;
}

/* Writes the N words of type t in the given order, plus `extra` bytes (negative: cut). */
static const char *write_raw(const char *name, enum nb_raw_type t, int big, long extra,
			     unsigned char *bytes)
{
	static char path[700];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	size_t size = size_of(t), len = N * size;
	unsigned char buf[N * 4 + 8] = {0};
	for (int i = 0; i < N; i++) {
		uint32_t w = word_of(t, i);
		for (size_t b = 0; b < size; b++)
			buf[i * size + (big ? b : size - 1 - b)] =
				(unsigned char)(w >> (8 * (size - 1 - b)));
	}
	if (bytes)
		memcpy(bytes, buf, len);
	FILE *f = fopen(path, "wb");
	fwrite(buf, 1, (size_t)((long)len + extra), f);
	fclose(f);
	return path;
}

static int same_file(const char *path, const unsigned char *bytes, size_t len)
{
	unsigned char buf[N * 4 + 8];
	FILE *f = fopen(path, "rb");
	if (!f)
		return 0;
	size_t n = fread(buf, 1, sizeof buf, f);
	fclose(f);
	return n == len && !memcmp(buf, bytes, len);
}

static void test_read(enum nb_raw_type t, int big)
{
	char name[64];
	snprintf(name, sizeof name, "%s_%s.raw", name_of(t), big ? "be" : "le");
	unsigned char bytes[N * 4];
	const char *path = write_raw(name, t, big, 0, bytes);
	struct nb_dense_volume d;
	struct nb_error err;
	if (!tap_ok(nb_io_raw_read(path, NX, NY, NZ, t, big, &d, &err) == NB_OK, "%s reads", name)) {
		printf("# %s\n", err.message);
		return;
	}
	int bad = 0;
	for (int i = 0; i < N; i++) {
		float want = value_of(t, word_of(t, i));
		bad += memcmp(&d.v[i], &want, sizeof want) != 0;
	}
	tap_ok(bad == 0 && d.ncomp == 1 && d.nx == NX && d.ny == NY && d.nz == NZ,
	       "%s: %dx%dx%d, every voxel normalised as df3 is (%d differ)", name, NX, NY, NZ, bad);
	static const double m[12] = {1.0 / NX, 0, 0, 0, 0, 1.0 / NY, 0, 0, 0, 0, 1.0 / NZ, 0};
	tap_ok(!memcmp(d.m, m, sizeof m), "%s: placed by diag(1/%d, 1/%d, 1/%d)", name, NX, NY, NZ);
	char out[700];
	snprintf(out, sizeof out, "%s/%s.out", dir, name);
	int st = nb_io_raw_write(out, &d, t, big, &err);
	tap_ok(st == NB_OK && same_file(out, bytes, N * size_of(t)),
	       "%s: written again, the same %zu bytes", name, N * size_of(t));
	nb_dense_volume_release(&d);
}

static void test_errors(void)
{
	struct nb_dense_volume d;
	struct nb_error err;
	const char *path = write_raw("long.raw", NB_RAW_UINT16, 0, 1, NULL);
	int st = nb_io_raw_read(path, NX, NY, NZ, NB_RAW_UINT16, 0, &d, &err);
	tap_ok(st == NB_ERR_FORMAT && strstr(err.message, "48 bytes") &&
	       strstr(err.message, "has 49") && strstr(err.message, path) && !d.v,
	       "one byte too long: %s", err.message);
	path = write_raw("short.raw", NB_RAW_FLOAT32, 1, -1, NULL);
	st = nb_io_raw_read(path, NX, NY, NZ, NB_RAW_FLOAT32, 1, &d, &err);
	tap_ok(st == NB_ERR_FORMAT && strstr(err.message, "96 bytes") && strstr(err.message, "has 95"),
	       "one byte too short: %s", err.message);
	st = nb_io_raw_read(path, NX, NY, 0, NB_RAW_FLOAT32, 1, &d, &err);
	tap_ok(st == NB_ERR_INVALID, "size 0: invalid (%s)", err.message);
	char missing[700];
	snprintf(missing, sizeof missing, "%s/missing.raw", dir);
	st = nb_io_raw_read(missing, NX, NY, NZ, NB_RAW_UINT8, 0, &d, &err);
	tap_ok(st == NB_ERR_IO && strstr(err.message, missing), "missing file: %s", err.message);
	path = write_raw("int16_min.raw", NB_RAW_INT16, 1, 0, NULL);
	FILE *f = fopen(path, "r+b");
	fputc(0x80, f), fputc(0x00, f); /* voxel 0 = -32768 */
	fclose(f);
	st = nb_io_raw_read(path, NX, NY, NZ, NB_RAW_INT16, 1, &d, &err);
	tap_ok(st == NB_OK && d.v[0] == (float)(-32768 / 32767.0),
	       "int16 -32768 reads as -32768 / 32767 (%.9g)", st == NB_OK ? d.v[0] : 0.0);
	nb_dense_volume_release(&d);
}

/* What a df3 voxel must hold for value v. */
static double df3_expect(double v, double lo, double hi, int bits)
{
	double full = bits == 32 ? 4294967295.0 : (double)((1u << bits) - 1);
	double t = (v - lo) / (hi - lo);
	t = isnan(t) || t < 0 ? 0 : t > 1 ? 1 : t;
	return floor(t * full + 0.5) / full;
}

static void test_df3(int bits)
{
	float v[N];
	const double lo = -2.5, hi = 7.0;
	for (int i = 0; i < N; i++)
		v[i] = (float)(lo + (hi - lo) * (i - 2) / (N - 5)); /* a ramp past both ends */
	v[5] = NAN;
	struct nb_dense_volume d = {v, 1, NX, NY, NZ, {0}};
	char path[700];
	snprintf(path, sizeof path, "%s/out%d.df3", dir, bits);
	struct nb_error err;
	if (!tap_ok(nb_io_df3_write(path, &d, bits, lo, hi, &err) == NB_OK, "df3 %d-bit written",
		    bits)) {
		printf("# %s\n", err.message);
		return;
	}
	struct nb_density_pool *pool = nb_density_pool_new();
	struct nb_grid *g;
	if (tap_ok(nb_grid_read_df3(pool, path, &g, &err) == NB_OK, "df3 %d-bit read by "
		   "nb_grid_read_df3", bits)) {
		int nx, ny, nz, b;
		nb_grid_size(g, &nx, &ny, &nz, &b);
		tap_ok(nx == NX && ny == NY && nz == NZ && b == bits, "df3: %dx%dx%d, %d bits", nx,
		       ny, nz, b);
		int bad = 0;
		for (int k = 0; k < NZ; k++)
			for (int j = 0; j < NY; j++)
				for (int i = 0; i < NX; i++) {
					int idx = i + NX * (j + NY * k);
					bad += nb_grid_voxel(g, i, j, k) !=
					       df3_expect(v[idx], lo, hi, bits);
				}
		tap_ok(bad == 0, "df3 %d-bit: every voxel round((v - lo) / (hi - lo) * full), "
		       "clamped, NaN as 0 (%d differ)", bits, bad);
		tap_ok(nb_grid_voxel(g, 0, 0, 0) == 0.0 && nb_grid_voxel(g, 2, 3, 1) == 1.0,
		       "df3 %d-bit: below lo is 0, above hi is 1", bits);
	}
	nb_density_pool_free(pool);
}

static void test_df3_errors(void)
{
	float v[N] = {0};
	struct nb_dense_volume d = {v, 1, NX, NY, NZ, {0}};
	char path[700];
	snprintf(path, sizeof path, "%s/bad.df3", dir);
	struct nb_error err;
	tap_ok(nb_io_df3_write(path, &d, 12, 0, 1, &err) == NB_ERR_INVALID, "df3 12 bits: invalid");
	tap_ok(nb_io_df3_write(path, &d, 8, 1, 1, &err) == NB_ERR_INVALID, "df3 lo == hi: invalid");
	tap_ok(nb_io_df3_write(path, &d, 8, 0, INFINITY, &err) == NB_ERR_INVALID,
	       "df3 hi infinite: invalid");
	d.nx = 70000;
	tap_ok(nb_io_df3_write(path, &d, 8, 0, 1, &err) == NB_ERR_INVALID,
	       "df3 size 70000: invalid (%s)", err.message);
	d.nx = NX, d.ncomp = 3;
	tap_ok(nb_io_raw_write(path, &d, NB_RAW_UINT8, 0, &err) == NB_ERR_INVALID,
	       "raw output of 3 components: invalid");
}

int main(void)
{
	const char *build = getenv("top_builddir");
	snprintf(dir, sizeof dir, "%s/tests/out/raw", build ? build : ".");
	char cmd[600];
	snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
	if (system(cmd) != 0)
		return 1;
	for (int t = NB_RAW_UINT8; t <= NB_RAW_FLOAT32; t++)
		for (int big = 0; big < 2; big++)
			test_read((enum nb_raw_type)t, big);
	test_errors();
	test_df3(8);
	test_df3(16);
	test_df3(32);
	test_df3_errors();
	return tap_done();
}
