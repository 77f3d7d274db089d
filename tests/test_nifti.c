/* test_nifti.c: NIfTI volumes (src/io/nifti.c) against nibabel.
 *
 * tests/mknifti.py (run here with /usr/bin/python3) writes NIfTI-1 and NIfTI-2 files - .nii
 * and .nii.gz, both byte orders, ten data types and RGB24, scl_slope/scl_inter, sforms with
 * flipped axes and an oblique rotation, qform-only files, a file with neither, units in
 * metres and micrometres, a 4-D file - with a manifest of what nibabel reads from each:
 * every voxel value, img.affine, and where the affine puts voxel (1, 2, 3). The reader must
 * give the same float values exactly and the same affine (to 1e-6 of its largest entry:
 * libnifti2 and nibabel work out a quaternion each their own way), and must fail on the
 * damaged files with the right status, a message saying why and the file name. Nothing may
 * reach stderr meanwhile (libnifti2 prints on its own errors). Then round trips through
 * nb_io_nifti_write, read back here and by nibabel.
 */
#include <dirent.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/volume_files.h"
#include "tap.h"

static char dir[512];
static const char *srcdir;

static int status_of(const char *name)
{
	return !strcmp(name, "IO") ? NB_ERR_IO : !strcmp(name, "FORMAT") ? NB_ERR_FORMAT
	       : !strcmp(name, "INVALID") ? NB_ERR_INVALID : -1;
}

static double *read_f64(const char *path, size_t *n)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	fseek(f, 0, SEEK_END);
	long len = ftell(f);
	fseek(f, 0, SEEK_SET);
	double *v = malloc((size_t)len + 8);
	*n = fread(v, sizeof(double), (size_t)len / sizeof(double), f);
	fclose(f);
	return v;
}

/* Largest |entry| of a 3x4 matrix, for a tolerance relative to its size. */
static double scale_of(const double *m)
{
	double s = 1.0;
	for (int i = 0; i < 12; i++)
		s = fmax(s, fabs(m[i]));
	return s;
}

/* "ok NAME VOLUME NCOMP NX NY NZ UNIT A0..A11 WX WY WZ": values and placement. */
static void check_ok(char *rest)
{
	char name[128];
	int volume, ncomp, nx, ny, nz, used;
	double unit, a[12], w[3];
	if (sscanf(rest, "%127s %d %d %d %d %d %lf%n", name, &volume, &ncomp, &nx, &ny, &nz,
		   &unit, &used) != 7) {
		tap_ok(0, "manifest line: %s", rest);
		return;
	}
	char *p = rest + used;
	for (int i = 0; i < 15; i++)
		*(i < 12 ? &a[i] : &w[i - 12]) = strtod(p, &p);
	char path[700];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	struct nb_dense_volume d;
	struct nb_error err;
	nb_error_clear(&err);
	int st = nb_io_nifti_read(path, volume, &d, &err);
	if (!tap_ok(st == NB_OK, "%s (volume %d) reads", name, volume)) {
		printf("# %s\n", err.message);
		return;
	}
	tap_ok(d.ncomp == ncomp && d.nx == nx && d.ny == ny && d.nz == nz,
	       "%s: %d components, %dx%dx%d (got %d, %dx%dx%d)", name, ncomp, nx, ny, nz, d.ncomp,
	       d.nx, d.ny, d.nz);
	snprintf(path, sizeof path, "%s/%s.f64", dir, name);
	size_t n = 0, count = (size_t)nx * ny * nz * ncomp, bad = 0, first = 0;
	double *want = read_f64(path, &n);
	for (size_t i = 0; want && n == count && i < count; i++) {
		float x = isnan(want[i]) ? 0.0f : (float)want[i];
		if (d.v[i] != x && !bad++)
			first = i;
	}
	if (!tap_ok(want && n == count && bad == 0, "%s: all %zu values as nibabel reads them",
		    name, count) && want && n == count)
		printf("# %zu differ, first at %zu: %.9g, nibabel %.17g\n", bad, first,
		       d.v[first], want[first]);
	free(want);
	double tol = 1e-6 * scale_of(a) * unit, worst = 0.0, wworst = 0.0;
	for (int i = 0; i < 12; i++)
		worst = fmax(worst, fabs(d.m[i] - a[i] * unit));
	for (int r = 0; r < 3; r++) {
		double x = d.m[4 * r] * 1 + d.m[4 * r + 1] * 2 + d.m[4 * r + 2] * 3 + d.m[4 * r + 3];
		wworst = fmax(wworst, fabs(x - w[r] * unit));
	}
	if (!tap_ok(worst <= tol, "%s: affine is nibabel's (x %g to mm)", name, unit))
		printf("# largest difference %g (tolerance %g)\n", worst, tol);
	if (!tap_ok(wworst <= 4 * tol, "%s: voxel (1, 2, 3) where nibabel puts it", name))
		printf("# off by %g\n", wworst);
	nb_dense_volume_release(&d);
}

/* "err NAME VOLUME STATUS TEXT": the status, the reason and the file name. */
static void check_err(char *rest)
{
	char name[128], status[16];
	int volume, used;
	if (sscanf(rest, "%127s %d %15s %n", name, &volume, status, &used) != 3) {
		tap_ok(0, "manifest line: %s", rest);
		return;
	}
	char *text = rest + used;
	text[strcspn(text, "\n")] = '\0';
	char path[700];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	struct nb_dense_volume d;
	struct nb_error err;
	nb_error_clear(&err);
	int st = nb_io_nifti_read(path, volume, &d, &err);
	int ok = st == status_of(status) && strstr(err.message, text) && strstr(err.message, path);
	if (!tap_ok(ok && d.v == NULL, "%s (volume %d): %s error saying \"%s\"", name, volume,
		    status, text))
		printf("# status %d: %s\n", st, err.message);
}

static void check_manifest(void)
{
	char path[600];
	snprintf(path, sizeof path, "%s/manifest.txt", dir);
	FILE *f = fopen(path, "r");
	if (!tap_ok(f != NULL, "manifest %s", path))
		return;
	char line[2048];
	while (fgets(line, sizeof line, f)) {
		if (!strncmp(line, "ok ", 3))
			check_ok(line + 3);
		else if (!strncmp(line, "err ", 4))
			check_err(line + 4);
	}
	fclose(f);
}

/* Hand-worked values, independent of nibabel. */
static void check_known(void)
{
	char path[600];
	struct nb_dense_volume d;
	struct nb_error err;
	snprintf(path, sizeof path, "%s/u8_flipped.nii", dir);
	static const double flipped[12] = {-2, 0, 0, 10, 0, 3, 0, -4, 0, 0, -1.5, 7.5};
	if (nb_io_nifti_read(path, 0, &d, &err) == NB_OK) {
		tap_ok(!memcmp(d.m, flipped, sizeof flipped), "u8_flipped: the sform exactly");
		tap_ok(d.v[0] == 0.0f && d.v[59] == 255.0f, "u8_flipped: 0 and 255 at the ends");
		nb_dense_volume_release(&d);
	}
	snprintf(path, sizeof path, "%s/i16_scaled_oblique.nii.gz", dir);
	if (nb_io_nifti_read(path, 0, &d, &err) == NB_OK) {
		tap_ok(d.v[0] == -32768 * 0.5f - 3 && d.v[59] == 32767 * 0.5f - 3,
		       "int16 scaled: -32768 * 0.5 - 3 and 32767 * 0.5 - 3 (%g, %g)", d.v[0], d.v[59]);
		nb_dense_volume_release(&d);
	}
	snprintf(path, sizeof path, "%s/u16_be_micron.nii.gz", dir);
	if (nb_io_nifti_read(path, 0, &d, &err) == NB_OK) {
		tap_ok(d.m[0] == -0.002 && d.m[3] == 0.01 && d.v[59] == 65535.0f,
		       "micrometres become millimetres (%g, %g)", d.m[0], d.m[3]);
		nb_dense_volume_release(&d);
	}
}

static int qform_code_of(const char *path)
{
	/* For an uncompressed NIfTI-1 file in this machine's order: qform_code at byte 252. */
	FILE *f = fopen(path, "rb");
	short code[2] = {-1, -1};
	if (f) {
		fseek(f, 252, SEEK_SET);
		if (fread(code, 2, 2, f) != 2)
			code[0] = -1;
		fclose(f);
	}
	return code[1] == 1 ? code[0] : -1; /* and the sform code must be 1 */
}

static void write_values(const char *path, const struct nb_dense_volume *d)
{
	size_t n = (size_t)d->nx * d->ny * d->nz;
	FILE *f = fopen(path, "wb");
	for (size_t i = 0; i < n; i++) {
		double x = d->v[i];
		fwrite(&x, sizeof x, 1, f);
	}
	fclose(f);
}

/* nb_io_nifti_write then nb_io_nifti_read: the same floats, the affine to float precision. */
static void round_trip(const char *name, const double m[12], int want_qform, int nibabel)
{
	struct nb_dense_volume d = {NULL, 1, 5, 4, 3, {0}};
	memcpy(d.m, m, sizeof d.m);
	d.v = malloc(60 * sizeof(float));
	for (int i = 0; i < 60; i++)
		d.v[i] = (float)(sin(i * 1.7) * 1000.0) * (i % 7 == 3 ? 1e-30f : 1.0f);
	char path[600];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	struct nb_error err;
	nb_error_clear(&err);
	if (!tap_ok(nb_io_nifti_write(path, &d, &err) == NB_OK, "%s written", name))
		printf("# %s\n", err.message);
	struct nb_dense_volume back;
	if (!tap_ok(nb_io_nifti_read(path, 0, &back, &err) == NB_OK, "%s read back", name)) {
		printf("# %s\n", err.message);
		free(d.v);
		return;
	}
	tap_ok(back.nx == 5 && back.ny == 4 && back.nz == 3 && back.ncomp == 1 &&
	       !memcmp(back.v, d.v, 60 * sizeof(float)), "%s: 5x4x3, the same 60 floats", name);
	double worst = 0.0;
	for (int i = 0; i < 12; i++)
		worst = fmax(worst, fabs(back.m[i] - m[i]));
	if (!tap_ok(worst <= 1e-6 * scale_of(m), "%s: the affine to float precision", name))
		printf("# off by %g\n", worst);
	if (want_qform >= 0)
		tap_ok(qform_code_of(path) == want_qform, "%s: sform code 1, qform code %d", name,
		       want_qform);
	nb_dense_volume_release(&back);
	if (nibabel) {
		char values[640], cmd[4096];
		snprintf(values, sizeof values, "%s.f64", path);
		write_values(values, &d);
		int n = snprintf(cmd, sizeof cmd, "/usr/bin/python3 '%s/tests/mknifti.py' check '%s'",
				 srcdir, path);
		for (int i = 0; i < 12; i++)
			n += snprintf(cmd + n, sizeof cmd - (size_t)n, " %.17g", m[i]);
		snprintf(cmd + n, sizeof cmd - (size_t)n, " '%s'", values);
		tap_ok(system(cmd) == 0, "%s: nibabel reads the same values and affine", name);
	}
	free(d.v);
}

static int stray_temporaries(void)
{
	DIR *dp = opendir(dir);
	int n = 0;
	for (struct dirent *e; dp && (e = readdir(dp));)
		n += strstr(e->d_name, ".tmp-") != NULL;
	if (dp)
		closedir(dp);
	return n;
}

static void check_write_errors(void)
{
	float v[8] = {0};
	struct nb_dense_volume d = {v, 3, 2, 2, 2, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}};
	struct nb_error err;
	char path[600];
	snprintf(path, sizeof path, "%s/rgb_out.nii", dir);
	tap_ok(nb_io_nifti_write(path, &d, &err) == NB_ERR_INVALID && access(path, F_OK) != 0,
	       "writing 3 components: NB_ERR_INVALID, no file");
	d.ncomp = 1, d.nx = 0;
	tap_ok(nb_io_nifti_write(path, &d, &err) == NB_ERR_INVALID, "writing size 0: invalid");
	d.nx = 2;
	snprintf(path, sizeof path, "%s/no/such/folder/x.nii", dir);
	tap_ok(nb_io_nifti_write(path, &d, &err) == NB_ERR_IO && strstr(err.message, "no/such"),
	       "writing into a missing folder: NB_ERR_IO naming it (%s)", err.message);
	tap_ok(stray_temporaries() == 0, "no temporary files left behind");
}

/* Runs everything that reads with stderr sent to a file, which must stay empty. */
static void quiet_checks(void)
{
	char path[600];
	snprintf(path, sizeof path, "%s/stderr.txt", dir);
	fflush(stderr);
	int saved = dup(2), fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
	dup2(fd, 2);
	close(fd);
	check_manifest();
	check_known();
	check_write_errors();
	fflush(stderr);
	dup2(saved, 2);
	close(saved);
	struct stat sb;
	if (!tap_ok(stat(path, &sb) == 0 && sb.st_size == 0, "nothing was printed to stderr"))
		printf("# see %s\n", path);
}

int main(void)
{
	const char *build = getenv("top_builddir");
	srcdir = getenv("top_srcdir") ? getenv("top_srcdir") : NB_SRCDIR;
	snprintf(dir, sizeof dir, "%s/tests/out/nifti", build ? build : ".");
	char cmd[2048];
	snprintf(cmd, sizeof cmd, "mkdir -p '%s' && rm -f '%s'/*.nii* && /usr/bin/python3 "
		 "'%s/tests/mknifti.py' make '%s'", dir, dir, srcdir, dir);
	if (!tap_ok(system(cmd) == 0, "nibabel writes the test files (%s)", cmd)) {
		printf("Bail out! /usr/bin/python3 with python3-nibabel is needed\n");
		return 1;
	}
	quiet_checks();
	static const double c = 0.8, s = 0.6;
	const double oblique[12] = {1.5 * c, -2.0 * s, 0, -12.5, 1.5 * s, 2.0 * c, 0, 3.25,
				    0, 0, -0.75, 100.0};
	const double shear[12] = {1.0, 0.5, 0, 1, 0, 1.0, 0.25, 2, 0, 0, 2.0, 3};
	round_trip("rt_oblique.nii", oblique, 1, 1);
	round_trip("rt_oblique.nii.gz", oblique, -1, 1);
	round_trip("rt_shear.nii", shear, 0, 1);
	round_trip("rt_shear.nii", oblique, 1, 0); /* over an existing file */
	tap_ok(stray_temporaries() == 0, "no temporary files left after the round trips");
	return tap_done();
}
