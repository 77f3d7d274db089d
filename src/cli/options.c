/* options.c: the command line, nimbus style and POV-Ray style (options.h). */
#include "cli/options.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "nimbus/nimbus.h"

/* A parse in progress: the options, where we are in argv, and the error message. */
struct parser {
	struct nb_cli_options *o;
	int argc, i;
	char **argv;
	char *msg;
	size_t n;
};

static int fail(struct parser *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int fail(struct parser *p, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(p->msg, p->n, fmt, ap);
	va_end(ap);
	return -1;
}

static int parse_int(const char *s, int *out)
{
	char *end;
	errno = 0;
	long v = strtol(s, &end, 10);
	if (!*s || *end || errno || v < INT_MIN || v > INT_MAX)
		return -1;
	*out = (int)v;
	return 0;
}

static int parse_double(const char *s, double *out)
{
	char *end;
	errno = 0;
	double v = strtod(s, &end);
	if (!*s || *end || errno || !isfinite(v))
		return -1;
	*out = v;
	return 0;
}

static int push(struct parser *p, const char ***list, int *count, const char *value)
{
	const char **grown = realloc((void *)*list, sizeof *grown * (size_t)(*count + 1));
	if (!grown)
		return fail(p, "out of memory");
	grown[(*count)++] = value;
	*list = grown;
	return 0;
}

/* "NAME=VALUE" with NAME an SDL identifier. */
static int add_declare(struct parser *p, const char *nv)
{
	const char *eq = strchr(nv, '=');
	int ok = eq && eq > nv && (isalpha((unsigned char)nv[0]) || nv[0] == '_');
	for (const char *c = nv; ok && c < eq; c++)
		ok = isalnum((unsigned char)*c) || *c == '_';
	if (!ok)
		return fail(p, "bad declaration '%s': expected NAME=VALUE", nv);
	return push(p, &p->o->declares, &p->o->n_declares, nv);
}

static int set_int(struct parser *p, const char *what, const char *s, int *out)
{
	if (parse_int(s, out) != 0)
		return fail(p, "%s: '%s' is not a whole number", what, s);
	return 0;
}

/* +F[type][bits]: N = PNG (8 or 16 bits), E = OpenEXR (half, or 32 for float). */
static int set_format(struct parser *p, const char *spec)
{
	struct nb_cli_options *o = p->o;
	char t = (char)toupper((unsigned char)spec[0]);
	const char *bits = spec[0] ? spec + 1 : spec;
	int b = 0;
	if (*bits && parse_int(bits, &b) != 0)
		return fail(p, "+F%s: bad bit count '%s'", spec, bits);
	if (t == 'N' || t == '\0') {
		if (b != 0 && b != 8 && b != 16)
			return fail(p, "+F%s: PNG output has 8 or 16 bits per channel", spec);
		o->format = NB_CLI_FORMAT_PNG;
		if (b)
			o->bits = b; /* plain +FN keeps a Bits_Per_Color given before it */
		return 0;
	}
	if (t == 'E') {
		if (b != 0 && b != 16 && b != 32)
			return fail(p, "+F%s: OpenEXR output has 16 (half) or 32 (float) bits", spec);
		o->format = NB_CLI_FORMAT_EXR;
		if (b)
			o->bits = b;
		return 0;
	}
	return fail(p, "+F%s: output type '%c' is not supported (use +FN for PNG or +FE for "
		    "OpenEXR)", spec, spec[0]);
}

/* File_Gamma=x: a positive number or "sRGB". */
static int set_file_gamma(struct parser *p, const char *v)
{
	double g;
	if (!strcasecmp(v, "srgb")) {
		p->o->file_gamma = -1.0;
		return 0;
	}
	if (parse_double(v, &g) != 0 || !(g > 0.0))
		return fail(p, "File_Gamma: '%s' is not a positive number or sRGB", v);
	p->o->file_gamma = g;
	return 0;
}

static int is_on(const char *v)
{
	return !strcasecmp(v, "on") || !strcasecmp(v, "true") || !strcasecmp(v, "yes") ||
	       !strcmp(v, "1");
}

/* POV-Ray's switches: a sign, a letter code, a value glued on ("+W320"). Codes are
 * case-insensitive as in POV-Ray. */
static int pov_switch(struct parser *p, const char *arg)
{
	struct nb_cli_options *o = p->o;
	int plus = arg[0] == '+';
	const char *s = arg + 1;
	char c = (char)toupper((unsigned char)s[0]);
	if (!strncasecmp(s, "WT", 2))
		return set_int(p, "+WT (threads)", s + 2, &o->threads);
	if (!strncasecmp(s, "UA", 2) && !s[2]) {
		o->alpha = plus;
		return 0;
	}
	switch (c) {
	case 'I':
		if (!s[1])
			return fail(p, "%s: no scene file name", arg);
		o->scene = s + 1;
		return 0;
	case 'O':
		if (!s[1])
			return fail(p, "%s: no output file name", arg);
		o->output = s + 1;
		return 0;
	case 'W':
		return set_int(p, "+W (width)", s + 1, &o->width);
	case 'H':
		return set_int(p, "+H (height)", s + 1, &o->height);
	case 'L':
		if (!s[1])
			return fail(p, "%s: no folder name", arg);
		return push(p, &o->include_dirs, &o->n_include_dirs, s + 1);
	case 'F':
		if (!plus)
			return fail(p, "-F (no output file) is not supported: nimbus always writes "
				    "an image");
		return set_format(p, s + 1);
	case 'K':
		if (parse_double(s + 1, &o->clock) != 0)
			return fail(p, "%s: bad clock value", arg);
		return 0;
	case 'D': /* display: there is none; accepted so povray command lines work */
	case 'G': /* POV-Ray's message streams */
	case 'P': /* pause when done */
	case 'V': /* verbose */
		return 0;
	case 'A':
		if (!plus)
			return 0; /* antialiasing off: what nimbus does anyway */
		return fail(p, "%s: antialiasing is not supported yet", arg);
	}
	return fail(p, "unknown option '%s' (see nimbus --help)", arg);
}

/* POV-Ray's INI keys given on the command line ("Width=320"). */
static int ini_option(struct parser *p, const char *arg, const char *eq)
{
	struct nb_cli_options *o = p->o;
	size_t k = (size_t)(eq - arg);
	const char *v = eq + 1;
#define KEY(name) (k == sizeof(name) - 1 && !strncasecmp(arg, name, k))
	if (KEY("Declare"))
		return add_declare(p, v);
	if (KEY("Width"))
		return set_int(p, "Width", v, &o->width);
	if (KEY("Height"))
		return set_int(p, "Height", v, &o->height);
	if (KEY("Work_Threads"))
		return set_int(p, "Work_Threads", v, &o->threads);
	if (KEY("Input_File_Name")) {
		o->scene = v;
		return 0;
	}
	if (KEY("Output_File_Name")) {
		o->output = v;
		return 0;
	}
	if (KEY("Library_Path"))
		return push(p, &o->include_dirs, &o->n_include_dirs, v);
	if (KEY("Output_Alpha")) {
		o->alpha = is_on(v);
		return 0;
	}
	if (KEY("Output_File_Type"))
		return set_format(p, v);
	if (KEY("Bits_Per_Color"))
		return set_int(p, "Bits_Per_Color", v, &o->bits);
	if (KEY("File_Gamma"))
		return set_file_gamma(p, v);
	if (KEY("Clock"))
		return parse_double(v, &o->clock) == 0 ? 0 : fail(p, "Clock: bad value '%s'", v);
	if (KEY("Display") || KEY("Pause_When_Done") || KEY("Verbose") || KEY("All_Console"))
		return 0;
#undef KEY
	return fail(p, "unknown option '%.*s' (see nimbus --help)", (int)k, arg);
}

/* The value of option `name`: glued on ("--width=3", "-W3") or the next argument. */
static const char *value_of(struct parser *p, const char *arg, const char *name)
{
	size_t n = strlen(name);
	if (arg[n] == '=' && arg[1] == '-')
		return arg + n + 1;
	if (arg[n] && arg[1] != '-')
		return arg + n;
	if (p->i + 1 >= p->argc) {
		fail(p, "%s needs a value", name);
		return NULL;
	}
	return p->argv[++p->i];
}

/* Whether `arg` is option `name` with or without a glued value. Long options take
 * "=value"; short ones take the value right after the letter. */
static int matches(const char *arg, const char *name)
{
	size_t n = strlen(name);
	if (strncmp(arg, name, n) != 0)
		return 0;
	return arg[n] == '\0' || (name[1] == '-' ? arg[n] == '=' : 1);
}

/* nimbus's own options for render. Returns 1 if handled, 0 if not ours, -1 on error. */
static int own_option(struct parser *p, const char *arg)
{
	struct nb_cli_options *o = p->o;
	const char *v;
	if (!strcmp(arg, "--quiet") || !strcmp(arg, "-q")) {
		o->quiet = 1;
		return 1;
	}
	if (!strcmp(arg, "--alpha")) {
		o->alpha = 1;
		return 1;
	}
	if (!strcmp(arg, "--exr-float")) {
		o->exr_float = 1;
		return 1;
	}
#define WITH_VALUE(name) (matches(arg, name) && (v = value_of(p, arg, name)) != NULL)
	if (matches(arg, "-o") || matches(arg, "--output")) {
		const char *name = arg[1] == '-' ? "--output" : "-o";
		if (!(v = value_of(p, arg, name)))
			return -1;
		o->output = v;
		return 1;
	}
	if (matches(arg, "-W") || matches(arg, "--width")) {
		const char *name = arg[1] == '-' ? "--width" : "-W";
		return (v = value_of(p, arg, name)) && set_int(p, name, v, &o->width) == 0 ? 1 : -1;
	}
	if (matches(arg, "-H") || matches(arg, "--height")) {
		const char *name = arg[1] == '-' ? "--height" : "-H";
		return (v = value_of(p, arg, name)) && set_int(p, name, v, &o->height) == 0 ? 1 : -1;
	}
	if (WITH_VALUE("--threads"))
		return set_int(p, "--threads", v, &o->threads) == 0 ? 1 : -1;
	if (WITH_VALUE("--bits"))
		return set_int(p, "--bits", v, &o->bits) == 0 ? 1 : -1;
	if (WITH_VALUE("--file-gamma"))
		return set_file_gamma(p, v) == 0 ? 1 : -1;
	if (WITH_VALUE("--clock"))
		return parse_double(v, &o->clock) == 0 ? 1 : fail(p, "--clock: bad value '%s'", v);
	if (matches(arg, "-L") || matches(arg, "--include")) {
		const char *name = arg[1] == '-' ? "--include" : "-L";
		if (!(v = value_of(p, arg, name)))
			return -1;
		return push(p, &o->include_dirs, &o->n_include_dirs, v) == 0 ? 1 : -1;
	}
	if (WITH_VALUE("--declare"))
		return add_declare(p, v) == 0 ? 1 : -1;
#undef WITH_VALUE
	/* A value-taking option at the end of the line already failed in value_of. */
	return p->msg[0] ? -1 : 0;
}

/* Whether arg[0..eq) looks like an INI key (Width, Output_File_Name, ...) rather than the
 * start of a file name. */
static int is_key(const char *arg, const char *eq)
{
	if (eq == arg)
		return 0;
	for (const char *c = arg; c < eq; c++)
		if (!isalnum((unsigned char)*c) && *c != '_')
			return 0;
	return 1;
}

static int render_arg(struct parser *p, const char *arg)
{
	struct nb_cli_options *o = p->o;
	int r = own_option(p, arg);
	if (r != 0)
		return r < 0 ? -1 : 0;
	if ((arg[0] == '+' || arg[0] == '-') && arg[1] && arg[1] != '-')
		return pov_switch(p, arg);
	if (arg[0] == '-' && arg[1])
		return fail(p, "unknown option '%s' (see nimbus --help)", arg);
	const char *eq = strchr(arg, '=');
	if (eq && is_key(arg, eq))
		return ini_option(p, arg, eq);
	if (o->scene)
		return fail(p, "more than one scene given ('%s' and '%s')", o->scene, arg);
	o->scene = arg;
	return 0;
}

static int compare_arg(struct parser *p, const char *arg)
{
	struct nb_cli_options *o = p->o;
	const char *v;
	if (matches(arg, "--min-psnr")) {
		if (!(v = value_of(p, arg, "--min-psnr")))
			return -1;
		if (parse_double(v, &o->min_psnr) != 0)
			return fail(p, "--min-psnr: '%s' is not a number", v);
		o->have_min_psnr = 1;
		return 0;
	}
	if (arg[0] == '-' && arg[1])
		return fail(p, "unknown option '%s' for compare (see nimbus --help)", arg);
	if (!o->compare_a)
		o->compare_a = arg;
	else if (!o->compare_b)
		o->compare_b = arg;
	else
		return fail(p, "compare takes two images, got a third: '%s'", arg);
	return 0;
}

int nb_cli_options_parse(struct nb_cli_options *o, int argc, char **argv, char *msg, size_t n)
{
	memset(o, 0, sizeof *o);
	o->command = NB_CLI_RENDER;
	o->width = NB_CLI_DEFAULT_WIDTH;
	o->height = NB_CLI_DEFAULT_HEIGHT;
	struct parser p = { o, argc, 1, argv, msg, n };
	msg[0] = '\0';
	if (argc > 1 && !strcmp(argv[1], "compare")) {
		o->command = NB_CLI_COMPARE;
		p.i = 2;
	} else if (argc > 1 && !strcmp(argv[1], "render")) {
		p.i = 2;
	}
	for (; p.i < argc; p.i++) {
		const char *arg = argv[p.i];
		if (!strcmp(arg, "--help") || !strcmp(arg, "-h") || !strcmp(arg, "-?")) {
			o->command = NB_CLI_HELP;
			return 0;
		}
		if (!strcmp(arg, "--version") || !strcmp(arg, "-V")) {
			o->command = NB_CLI_VERSION;
			return 0;
		}
		int r = o->command == NB_CLI_COMPARE ? compare_arg(&p, arg) : render_arg(&p, arg);
		if (r != 0)
			return -1;
	}
	if (o->command == NB_CLI_COMPARE) {
		if (!o->compare_b)
			return fail(&p, "compare needs two images: nimbus compare A B [--min-psnr X]");
		return 0;
	}
	if (argc < 2) {
		o->command = NB_CLI_HELP;
		return 0;
	}
	if (!o->scene)
		return fail(&p, "no scene file given (nimbus render SCENE, or +ISCENE)");
	if (o->bits != 0 && o->bits != 8 && o->bits != 16 && o->bits != 32)
		return fail(&p, "bits per channel: %d is not 8, 16 or 32", o->bits);
	return 0;
}

void nb_cli_options_release(struct nb_cli_options *o)
{
	free((void *)o->include_dirs);
	free((void *)o->declares);
	o->include_dirs = o->declares = NULL;
	o->n_include_dirs = o->n_declares = 0;
}

void nb_cli_usage(FILE *out)
{
	fprintf(out,
		"Usage: nimbus render SCENE [options]\n"
		"       nimbus [POV-Ray switches] +ISCENE\n"
		"       nimbus compare A B [--min-psnr X]\n"
		"\n"
		"Renders a POV-Ray 3.7 scene file to PNG or OpenEXR.\n"
		"\n"
		"Options (POV-Ray equivalent in brackets):\n"
		"  -o, --output FILE    output image (+OFILE); .png or .exr; default: the scene's\n"
		"                       base name with .png, in the current folder\n"
		"  -W, --width N        image width (+WN); default %d\n"
		"  -H, --height N       image height (+HN); default %d\n"
		"      --threads N      worker threads, 0 = one per core (+WTN); default 0\n"
		"  -L, --include DIR    add an include folder (+LDIR, Library_Path=DIR)\n"
		"      --declare N=V    declare SDL identifier N (Declare=N=V); V a number or \"string\"\n"
		"      --bits N         8 or 16 for PNG (+FN8, +FN16); 16 or 32 for EXR\n"
		"      --alpha          write an alpha channel (+UA; -UA turns it off)\n"
		"      --exr-float      32-bit float EXR channels instead of half (+FE32)\n"
		"      --file-gamma G   encode PNG with gamma G or sRGB (File_Gamma=G); default:\n"
		"                       sRGB; 1.0 writes linear values\n"
		"      --clock T        value of `clock` (+KT); default 0\n"
		"  -q, --quiet          no progress bar and no summary line\n"
		"  -h, --help           this help\n"
		"  -V, --version        the version\n"
		"\n"
		"POV-Ray switches: +I +O +W +H +L +WT +K +UA/-UA +FN[8|16] +FE, and INI keys\n"
		"such as Width=N, File_Gamma=G or Declare=N=V; +D/-D, -A, +GA/-GA and +P/-P\n"
		"are accepted and ignored.\n"
		"The image is %dx%d unless a size is given (nimbus reads no povray.ini).\n"
		"\n"
		"compare prints `PSNR <dB> dB` over the RGB channels of two PNG or EXR images and\n"
		"exits with status 1 when it is below --min-psnr.\n"
		"\n"
		"Exit status: 0 success, 1 scene, render or write error, 2 bad options.\n",
		NB_CLI_DEFAULT_WIDTH, NB_CLI_DEFAULT_HEIGHT, NB_CLI_DEFAULT_WIDTH,
		NB_CLI_DEFAULT_HEIGHT);
}
