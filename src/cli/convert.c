/* convert.c: the convert command (convert.h): a volume file read through the library's
 * readers, its voxels taken as a dense block (nb_volume_to_dense), written by the library's
 * writers. For df3, the block is padded by one background voxel on every side, so POV-Ray's
 * cyclic neighbours at the top edge and its zero outside the unit cube both meet the
 * background, and the include file places the unit cube where the block lies in world space:
 * POV-Ray's trilinear df3 sample for voxel m sits at m / n of the cube, nimbus's at index m
 * of the block, so the transform is the block's map after a scale by n. A resampled block
 * is padded by as many of its steps as the interpolation reaches beyond the data (so that
 * its outermost samples are the background again).
 */
#include "cli/convert.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/compare.h"

enum { EXIT_OK = 0, EXIT_FAILED = 1 };

enum format { FMT_NONE, FMT_VDB, FMT_NIFTI, FMT_RAW, FMT_DF3 };

static int ends_with(const char *s, const char *tail)
{
	size_t a = strlen(s), b = strlen(tail);
	return a >= b && strcasecmp(s + a - b, tail) == 0;
}

static enum format format_of(const char *path)
{
	if (ends_with(path, ".vdb"))
		return FMT_VDB;
	if (ends_with(path, ".nii") || ends_with(path, ".nii.gz"))
		return FMT_NIFTI;
	if (ends_with(path, ".raw"))
		return FMT_RAW;
	if (ends_with(path, ".df3"))
		return FMT_DF3;
	return FMT_NONE;
}

static const char *format_name(enum format f)
{
	switch (f) {
	case FMT_VDB: return "OpenVDB";
	case FMT_NIFTI: return "NIfTI";
	case FMT_RAW: return "raw";
	case FMT_DF3: return "df3";
	default: return "unknown";
	}
}

/* "A,B,C" of positive integers. */
static int triple(const char *s, int v[3])
{
	char *end;
	for (int a = 0; a < 3; a++) {
		errno = 0;
		long x = strtol(s, &end, 10);
		if (end == s || errno || x < 1 || x > 1 << 20 || (a < 2 ? *end != ',' : *end != '\0'))
			return -1;
		v[a] = (int)x;
		s = end + (a < 2);
	}
	return 0;
}

static int number(const char *s, double *out)
{
	char *end;
	double v = strtod(s, &end);
	if (!*s || *end || !isfinite(v))
		return -1;
	*out = v;
	return 0;
}

static int raw_type(const char *s, enum nb_raw_type *t)
{
	static const struct { const char *name; enum nb_raw_type t; } types[] = {
		{"uint8", NB_RAW_UINT8}, {"uint16", NB_RAW_UINT16}, {"int16", NB_RAW_INT16},
		{"float32", NB_RAW_FLOAT32}};
	for (size_t i = 0; i < sizeof types / sizeof types[0]; i++) {
		if (!strcmp(s, types[i].name)) {
			*t = types[i].t;
			return 0;
		}
	}
	return -1;
}

int nb_cli_convert_parse(struct nb_cli_convert *c, int argc, char **argv, char *msg, size_t n)
{
	memset(c, 0, sizeof *c);
	c->bits = 16;
	c->interpolate = 1;
	c->raw_type = NB_RAW_FLOAT32;
	msg[0] = '\0';
	for (int i = 0; i < argc; i++) {
		const char *arg = argv[i];
		static const char *const valued[] = {"--grid",     "--volume",      "--range",
						     "--bits",     "--resample",    "--interpolate",
						     "--raw-size", "--raw-type",    NULL};
		const char *value = NULL, *name = arg;
		char key[32];
		for (int k = 0; valued[k]; k++) {
			size_t len = strlen(valued[k]);
			if (!strcmp(arg, valued[k])) {
				if (i + 1 >= argc)
					return nb_cli_reason(msg, n, "convert: %s needs a value", arg);
				value = argv[++i];
			} else if (!strncmp(arg, valued[k], len) && arg[len] == '=') {
				value = arg + len + 1;
			} else {
				continue;
			}
			snprintf(key, sizeof key, "%s", valued[k]);
			name = key;
			break;
		}
		if (!value) {
			if (!strcmp(arg, "--big-endian")) {
				c->big_endian = 1;
			} else if (arg[0] == '-' && arg[1]) {
				return nb_cli_reason(msg, n, "convert: unknown option %s", arg);
			} else if (!c->in) {
				c->in = arg;
			} else if (!c->out) {
				c->out = arg;
			} else {
				return nb_cli_reason(msg, n, "convert: one input and one output, not also %s", arg);
			}
			continue;
		}
		double x;
		if (!strcmp(name, "--grid")) {
			c->grid = value;
		} else if (!strcmp(name, "--volume")) {
			if (number(value, &x) || x < 0 || x != floor(x) || x > INT_MAX)
				return nb_cli_reason(msg, n, "convert: --volume takes a volume number (0 is the first), not %s", value);
			c->volume = (int)x;
		} else if (!strcmp(name, "--range")) {
			char lo[64];
			const char *colon = strchr(value, ':');
			if (!colon || (size_t)(colon - value) >= sizeof lo)
				return nb_cli_reason(msg, n, "convert: --range takes LO:HI, not %s", value);
			memcpy(lo, value, (size_t)(colon - value));
			lo[colon - value] = '\0';
			if (number(lo, &c->lo) || number(colon + 1, &c->hi) || !(c->hi > c->lo))
				return nb_cli_reason(msg, n, "convert: --range takes LO:HI with LO < HI, not %s", value);
			c->have_range = 1;
		} else if (!strcmp(name, "--bits")) {
			if (number(value, &x) || (x != 8 && x != 16 && x != 32))
				return nb_cli_reason(msg, n, "convert: --bits takes 8, 16 or 32, not %s", value);
			c->bits = (int)x;
		} else if (!strcmp(name, "--resample")) {
			if (triple(value, c->resample) || c->resample[0] < 2 || c->resample[1] < 2 ||
			    c->resample[2] < 2)
				return nb_cli_reason(msg, n, "convert: --resample takes NX,NY,NZ (each at least 2), not %s", value);
			c->have_resample = 1;
		} else if (!strcmp(name, "--interpolate")) {
			if (number(value, &x) || x < 0 || x > 2 || x != floor(x))
				return nb_cli_reason(msg, n, "convert: --interpolate takes 0, 1 or 2, not %s", value);
			c->interpolate = (int)x;
		} else if (!strcmp(name, "--raw-size")) {
			if (triple(value, c->raw_size))
				return nb_cli_reason(msg, n, "convert: --raw-size takes NX,NY,NZ, not %s", value);
			c->have_raw_size = 1;
		} else if (!strcmp(name, "--raw-type")) {
			if (raw_type(value, &c->raw_type))
				return nb_cli_reason(msg, n, "convert: --raw-type takes uint8, uint16, int16 or float32, not %s", value);
		}
	}
	if (!c->in || !c->out)
		return nb_cli_reason(msg, n, "%s", "convert: needs an input and an output file");
	enum format fi = format_of(c->in), fo = format_of(c->out);
	if (fi == FMT_NONE || fo == FMT_NONE)
		return nb_cli_reason(msg, n, "convert: %s is not a .vdb, .nii, .nii.gz, .raw or .df3 file",
				     fi == FMT_NONE ? c->in : c->out);
	if (fi == FMT_RAW && !c->have_raw_size)
		return nb_cli_reason(msg, n, "convert: the raw input %s needs --raw-size NX,NY,NZ", c->in);
	if (fi == FMT_RAW && fo == FMT_RAW && !strcmp(c->in, c->out))
		return nb_cli_reason(msg, n, "%s", "convert: the output would overwrite the input");
	return 0;
}

/* ---- reading ---- */

/* A df3 file as a volume placed as POV-Ray places it: voxel (i, j, k) at (i, j, k) / n. */
static int read_df3(struct nb_density_pool *pool, const char *path, struct nb_volume **out,
		    struct nb_error *err)
{
	struct nb_grid *g;
	int n[3], rc;
	if ((rc = nb_grid_read_df3(pool, path, &g, err)))
		return rc;
	nb_grid_size(g, &n[0], &n[1], &n[2], NULL);
	size_t count = (size_t)n[0] * n[1] * n[2];
	float *v = malloc(count * sizeof *v);
	if (!v) {
		snprintf(err->message, sizeof err->message, "%s: out of memory", path);
		return err->status = NB_ERR_NOMEM;
	}
	size_t at = 0;
	for (int k = 0; k < n[2]; k++)
		for (int j = 0; j < n[1]; j++)
			for (int i = 0; i < n[0]; i++)
				v[at++] = (float)nb_grid_voxel(g, i, j, k);
	double m[12] = {1.0 / n[0], 0, 0, 0, 0, 1.0 / n[1], 0, 0, 0, 0, 1.0 / n[2], 0};
	rc = nb_volume_from_dense(pool, v, 1, n[0], n[1], n[2], m, 0.0, NULL, out, err);
	free(v);
	return rc;
}

static int read_volume(const struct nb_cli_convert *c, struct nb_density_pool *pool,
		       struct nb_volume **v, struct nb_error *err)
{
	struct nb_volume_options opt;
	memset(&opt, 0, sizeof opt);
	opt.grid = c->grid;
	opt.volume = c->volume;
	switch (format_of(c->in)) {
	case FMT_VDB: return nb_volume_read_vdb(pool, c->in, &opt, v, err);
	case FMT_NIFTI: return nb_volume_read_nifti(pool, c->in, &opt, v, err);
	case FMT_RAW:
		return nb_volume_read_raw(pool, c->in, c->raw_size[0], c->raw_size[1], c->raw_size[2],
					  c->raw_type, c->big_endian, &opt, v, err);
	default: return read_df3(pool, c->in, v, err);
	}
}

/* ---- the include file beside a df3 output ---- */

static void world(const double m[12], double i, double j, double k, double w[3])
{
	for (int r = 0; r < 3; r++)
		w[r] = m[4 * r] * i + m[4 * r + 1] * j + m[4 * r + 2] * k + m[4 * r + 3];
}

/* x in the fewest significant digits (at most 17) that read back as the same double, and
 * without an exponent where %g can do without one (200, not 2e+02). */
struct num {
	char s[32];
};

static struct num num(double x)
{
	struct num n;
	for (int digits = 1; digits <= 17; digits++) {
		snprintf(n.s, sizeof n.s, "%.*g", digits, x);
		int plain = !strchr(n.s, 'e') || fabs(x) < 1e-4 || fabs(x) >= 1e17;
		if (strtod(n.s, NULL) == x && plain)
			break;
	}
	return n;
}

/* OUT.df3 -> OUT.inc (OUT.inc appended when OUT has another ending). */
static void inc_path(const char *out, char *path, size_t n)
{
	size_t len = strlen(out);
	if (ends_with(out, ".df3"))
		len -= 4;
	snprintf(path, n, "%.*s.inc", (int)len, out);
}

static int write_inc(const struct nb_cli_convert *c, const struct nb_volume_dense *d, double lo,
		     double hi, double background, const char *path)
{
	/* unit cube -> world: the block's map after a scale by its size */
	double t[12];
	memcpy(t, d->m, sizeof t);
	for (int r = 0; r < 3; r++)
		for (int a = 0; a < 3; a++)
			t[4 * r + a] *= d->n[a];
	double wmin[3] = {INFINITY, INFINITY, INFINITY}, wmax[3] = {-INFINITY, -INFINITY, -INFINITY};
	for (int corner = 0; corner < 8; corner++) {
		double w[3];
		world(t, corner & 1, (corner >> 1) & 1, (corner >> 2) & 1, w);
		for (int a = 0; a < 3; a++) {
			wmin[a] = fmin(wmin[a], w[a]);
			wmax[a] = fmax(wmax[a], w[a]);
		}
	}
	char tmp[PATH_MAX + 16];
	snprintf(tmp, sizeof tmp, "%s.XXXXXX", path);
	int fd = mkstemp(tmp);
	/* mkstemp makes the file 0600; an include file is as readable as fopen would make it */
	mode_t mask = umask(0);
	umask(mask);
	if (fd >= 0)
		fchmod(fd, 0666 & ~mask);
	FILE *f = fd < 0 ? NULL : fdopen(fd, "w");
	if (!f) {
		if (fd >= 0) {
			close(fd);
			remove(tmp);
		}
		return -1;
	}
	fprintf(f, "// Written by nimbus convert from %s%s%s%s.\n", c->in, c->grid ? " (grid \"" : "",
		c->grid ? c->grid : "", c->grid ? "\")" : "");
	fprintf(f, "// density_file df3 \"...\" interpolate 1 transform Nb_Volume_Transform samples\n"
		   "// the values nimbus samples from the source at the same world points, the\n"
		   "// df3 value w standing for Nb_Volume_Range.u + w (Nb_Volume_Range.v - Nb_Volume_Range.u).\n");
	/* POV-Ray's matrix takes the columns of the 3x3 part, then the translation. */
	fprintf(f, "#declare Nb_Volume_Transform = transform { matrix <\n");
	for (int a = 0; a < 4; a++)
		fprintf(f, "  %s, %s, %s%s\n", num(t[a]).s, num(t[4 + a]).s, num(t[8 + a]).s,
			a < 3 ? "," : "");
	fprintf(f, "> }\n");
	fprintf(f, "#declare Nb_Volume_Min = <%s, %s, %s>;\n", num(wmin[0]).s, num(wmin[1]).s,
		num(wmin[2]).s);
	fprintf(f, "#declare Nb_Volume_Max = <%s, %s, %s>;\n", num(wmax[0]).s, num(wmax[1]).s,
		num(wmax[2]).s);
	fprintf(f, "#declare Nb_Volume_Range = <%s, %s>;\n", num(lo).s, num(hi).s);
	fprintf(f, "// The source's value outside its data. Outside the cube POV-Ray's df3 is 0,\n"
		   "// Nb_Volume_Range.u: a container box { 0, 1 } with the object transformed by\n"
		   "// Nb_Volume_Transform (and the density not) holds only the cube.\n");
	fprintf(f, "#declare Nb_Volume_Background = %s;\n", num(background).s);
	int bad = ferror(f) != 0;
	bad |= fclose(f) != 0;
	if (bad || rename(tmp, path) != 0) {
		remove(tmp);
		return -1;
	}
	return 0;
}

/* ---- running ---- */

/* The padding of a df3 block: one voxel, or for a resampled block as many of its steps as
 * the interpolation reaches beyond the last voxel (nearest 0.5 voxels, trilinear 1,
 * tricubic 2), the largest over the axes: the steps nb_volume_to_dense takes. */
static int df3_pad(const struct nb_cli_convert *c, const struct nb_volume *v)
{
	if (!c->have_resample)
		return 1;
	struct nb_volume_info info;
	nb_volume_get_info(v, &info);
	double reach = c->interpolate == 0 ? 0.5 : c->interpolate == 1 ? 1.0 : 2.0;
	int pad = 1;
	for (int a = 0; a < 3; a++) {
		double extent = info.index_max[a] - info.index_min[a];
		double step = extent > 0 ? extent / (c->resample[a] - 1) : 1.0;
		double need = ceil(reach / step - 1e-9);
		if (need > pad)
			pad = need > 1 << 20 ? 1 << 20 : (int)need;
	}
	return pad;
}

static void value_range(const struct nb_volume_dense *d, double *lo, double *hi)
{
	size_t count = (size_t)d->n[0] * d->n[1] * d->n[2];
	*lo = INFINITY;
	*hi = -INFINITY;
	for (size_t i = 0; i < count; i++) {
		double v;
		if (d->ncomp == 3) {
			const float *p = d->v + 3 * i;
			v = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
		} else {
			v = d->v[i];
		}
		*lo = fmin(*lo, v);
		*hi = fmax(*hi, v);
	}
	if (!(*hi > *lo))
		*hi = *lo + 1;
}

int nb_cli_convert_run(const struct nb_cli_convert *c)
{
	struct nb_density_pool *pool = nb_density_pool_new();
	struct nb_volume *v = NULL;
	struct nb_volume_dense d;
	struct nb_error err;
	enum format fo = format_of(c->out);
	int rc;

	memset(&d, 0, sizeof d);
	nb_error_clear(&err);
	if (!pool) {
		fprintf(stderr, "nimbus: convert: out of memory\n");
		return EXIT_FAILED;
	}
	if ((rc = read_volume(c, pool, &v, &err)) ||
	    (rc = nb_volume_to_dense(v, fo == FMT_DF3 ? df3_pad(c, v) : 0,
				     c->have_resample ? c->resample : NULL, c->interpolate, &d,
				     &err))) {
		fprintf(stderr, "nimbus: %s\n", err.message);
		nb_density_pool_free(pool);
		return EXIT_FAILED;
	}
	struct nb_volume_info info;
	nb_volume_get_info(v, &info);
	double lo = c->lo, hi = c->hi;
	if (!c->have_range)
		value_range(&d, &lo, &hi);
	switch (fo) {
	case FMT_VDB: rc = nb_volume_write_vdb(c->out, &d, info.background, info.name[0] ? info.name : NULL, &err); break;
	case FMT_NIFTI: rc = nb_volume_write_nifti(c->out, &d, &err); break;
	case FMT_RAW: rc = nb_volume_write_raw(c->out, &d, c->raw_type, c->big_endian, &err); break;
	default: rc = nb_volume_write_df3(c->out, &d, c->bits, lo, hi, &err); break;
	}
	char inc[PATH_MAX + 16] = "";
	if (!rc && fo == FMT_DF3) {
		inc_path(c->out, inc, sizeof inc);
		if (write_inc(c, &d, lo, hi, info.background, inc)) {
			fprintf(stderr, "nimbus: convert: cannot write %s: %s\n", inc, strerror(errno));
			remove(c->out);
			rc = NB_ERR_IO;
			err.message[0] = '\0';
		}
	}
	if (rc) {
		if (err.message[0])
			fprintf(stderr, "nimbus: %s\n", err.message);
	} else {
		printf("%s (%s%s%s%s, %s) -> %s (%s): %d x %d x %d voxels", c->in,
		       format_name(format_of(c->in)), info.name[0] ? ", grid \"" : "", info.name,
		       info.name[0] ? "\"" : "", info.type == NB_VOLUME_VEC3 ? "vec3" : "float", c->out,
		       format_name(fo), d.n[0], d.n[1], d.n[2]);
		if (fo == FMT_DF3)
			printf(", %d-bit, range %.9g:%.9g%s; %s", c->bits, lo, hi,
			       c->have_range ? "" : " (the data's minimum to maximum)", inc);
		printf("\n");
	}
	nb_volume_dense_release(&d);
	nb_density_pool_free(pool);
	return rc ? EXIT_FAILED : EXIT_OK;
}
