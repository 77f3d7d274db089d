/* study_args.c: the arguments of `nimbus study` and the values of --vary (study.h).
 *
 * Study takes its own options (--vary, -o, --cell, --exr-dir, --stats, --title, --pattern,
 * --colormap, --dry-run) and hands every other argument to the render option parser, so a
 * study renders with exactly the options `nimbus render` would take (anti-aliasing, -L,
 * --declare, +Q, threads, ...).
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli/options.h"
#include "cli/study.h"

int nb_study_fail(char *msg, size_t n, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, n, fmt, ap);
	va_end(ap);
	return -1;
}

static int is_identifier(const char *s, size_t len)
{
	if (len == 0 || len >= 64 || !(isalpha((unsigned char)s[0]) || s[0] == '_'))
		return 0;
	for (size_t i = 1; i < len; i++)
		if (!isalnum((unsigned char)s[i]) && s[i] != '_')
			return 0;
	return 1;
}

/* A whole number or decimal: strtod over all of `s`. */
static int parse_number(const char *s, double *v)
{
	char *end;
	errno = 0;
	*v = strtod(s, &end);
	return end != s && *end == '\0' && errno == 0 && isfinite(*v);
}

static int parse_integer(const char *s, long *v)
{
	char *end;
	errno = 0;
	*v = strtol(s, &end, 10);
	return end != s && *end == '\0' && errno == 0 && labs(*v) < 1000000000L;
}

/* "<x, y[, z...]>": 2 to 5 numbers. */
static int is_vector(const char *s)
{
	size_t len = strlen(s);
	if (len < 5 || s[0] != '<' || s[len - 1] != '>')
		return 0;
	char buf[NB_STUDY_VALUE_LEN];
	snprintf(buf, sizeof buf, "%.*s", (int)(len - 2), s + 1);
	int count = 0;
	for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
		while (isspace((unsigned char)*tok))
			tok++;
		char *e = tok + strlen(tok);
		while (e > tok && isspace((unsigned char)e[-1]))
			*--e = '\0';
		double v;
		if (!parse_number(tok, &v))
			return 0;
		count++;
	}
	return count >= 2 && count <= 5;
}

static int add_value(struct nb_study_vary *v, const char *value, const char *label, int bare,
		     char *msg, size_t n)
{
	if (v->n == NB_STUDY_MAX_VALUES)
		return nb_study_fail(msg, n, "--vary %s: more than %d values", v->name,
				     NB_STUDY_MAX_VALUES);
	if (strlen(value) >= NB_STUDY_VALUE_LEN)
		return nb_study_fail(msg, n, "--vary %s: the value '%s' is too long", v->name,
				     value);
	snprintf(v->value[v->n], NB_STUDY_VALUE_LEN, "%.*s", NB_STUDY_VALUE_LEN - 1, value);
	snprintf(v->label[v->n], NB_STUDY_VALUE_LEN, "%.*s", NB_STUDY_VALUE_LEN - 1, label);
	v->bare[v->n] = bare;
	v->n++;
	return 0;
}

/* One list element, trimmed. */
static int list_value(struct nb_study_vary *v, const char *s, size_t len, int words, char *msg,
		      size_t n)
{
	while (len > 0 && isspace((unsigned char)*s))
		s++, len--;
	while (len > 0 && isspace((unsigned char)s[len - 1]))
		len--;
	char buf[NB_STUDY_VALUE_LEN * 2];
	if (len == 0)
		return nb_study_fail(msg, n, "--vary %s: an empty value in the list", v->name);
	if (len >= sizeof buf)
		return nb_study_fail(msg, n, "--vary %s: a value is too long", v->name);
	snprintf(buf, sizeof buf, "%.*s", (int)len, s);
	double d;
	if (parse_number(buf, &d))
		return add_value(v, buf, buf, 0, msg, n);
	if (len >= 2 && buf[0] == '"' && buf[len - 1] == '"') {
		if (memchr(buf + 1, '"', len - 2))
			return nb_study_fail(msg, n, "--vary %s: a quote inside the string %s",
					     v->name, buf);
		char label[NB_STUDY_VALUE_LEN * 2];
		snprintf(label, sizeof label, "%.*s", (int)len - 2, buf + 1);
		return add_value(v, buf, label, 0, msg, n);
	}
	if (buf[0] == '<') {
		if (!is_vector(buf))
			return nb_study_fail(msg, n,
					     "--vary %s: '%s' is not a vector <x, y, z> of 2 to 5 "
					     "numbers",
					     v->name, buf);
		return add_value(v, buf, buf, 0, msg, n);
	}
	if (words && is_identifier(buf, len))
		return add_value(v, buf, buf, 1, msg, n);
	return nb_study_fail(msg, n,
			     "--vary %s: '%s' is not a number, a \"string\" or a <vector>%s",
			     v->name, buf, words ? " or a keyword" : "");
}

/* lo:hi or lo:hi:steps. */
static int range_values(struct nb_study_vary *v, const char *spec, char *msg, size_t n)
{
	char buf[256];
	snprintf(buf, sizeof buf, "%s", spec);
	char *part[4];
	int k = 0;
	for (char *p = buf, *q; k < 4; p = q + 1) {
		part[k++] = p;
		q = strchr(p, ':');
		if (!q)
			break;
		*q = '\0';
	}
	if (k > 3 || strchr(part[k - 1], ':'))
		return nb_study_fail(msg, n, "--vary %s=%s: a range is a:b or lo:hi:steps", v->name,
				     spec);
	if (k == 2) {
		long a, b;
		if (!parse_integer(part[0], &a) || !parse_integer(part[1], &b))
			return nb_study_fail(
				msg, n,
				"--vary %s=%s: a range a:b takes two integers (lo:hi:steps "
				"for decimals)",
				v->name, spec);
		if (a > b)
			return nb_study_fail(msg, n, "--vary %s=%s: the range is empty (%ld > %ld)",
					     v->name, spec, a, b);
		if (b - a >= NB_STUDY_MAX_VALUES)
			return nb_study_fail(msg, n, "--vary %s=%s: %ld values, more than %d",
					     v->name, spec, b - a + 1, NB_STUDY_MAX_VALUES);
		for (long i = a; i <= b; i++) {
			char t[32];
			snprintf(t, sizeof t, "%ld", i);
			if (add_value(v, t, t, 0, msg, n))
				return -1;
		}
		return 0;
	}
	double lo, hi;
	long steps;
	if (!parse_number(part[0], &lo) || !parse_number(part[1], &hi) ||
	    !parse_integer(part[2], &steps))
		return nb_study_fail(msg, n,
				     "--vary %s=%s: lo:hi:steps takes two numbers and an integer",
				     v->name, spec);
	if (steps < 2)
		return nb_study_fail(msg, n,
				     "--vary %s=%s: steps must be at least 2 (both ends are "
				     "included)",
				     v->name, spec);
	if (steps > NB_STUDY_MAX_VALUES)
		return nb_study_fail(msg, n, "--vary %s=%s: %ld steps, more than %d", v->name, spec,
				     steps, NB_STUDY_MAX_VALUES);
	if (!(lo != hi))
		return nb_study_fail(msg, n, "--vary %s=%s: the range is empty (lo = hi)", v->name,
				     spec);
	for (long i = 0; i < steps; i++) {
		/* The last value is hi itself; the others are written to 15 digits, so a value
		 * like 0.4 is declared as "0.4" (the value --declare NAME=0.4 gives). */
		double x = i == steps - 1 ? hi : lo + (hi - lo) * (double)i / (double)(steps - 1);
		char t[40], label[40];
		snprintf(t, sizeof t, "%.15g", x);
		if (i == 0 || i == steps - 1)
			snprintf(t, sizeof t, "%s", part[i == 0 ? 0 : 1]);
		snprintf(label, sizeof label, "%.4g", strtod(t, NULL)); /* the sheet's label */
		if (add_value(v, t, label, 0, msg, n))
			return -1;
	}
	return 0;
}

int nb_study_parse_vary(const char *spec, int words, struct nb_study_vary *v, char *msg, size_t n)
{
	memset(v, 0, sizeof *v);
	const char *eq = strchr(spec, '=');
	if (!eq)
		return nb_study_fail(msg, n, "--vary '%s': expected NAME=VALUES", spec);
	if (!is_identifier(spec, (size_t)(eq - spec)))
		return nb_study_fail(msg, n, "--vary '%s': '%.*s' is not an identifier", spec,
				     (int)(eq - spec), spec);
	snprintf(v->name, sizeof v->name, "%.*s", (int)(eq - spec), spec);
	const char *vals = eq + 1;
	if (!*vals)
		return nb_study_fail(msg, n, "--vary %s: no values after '='", v->name);
	/* Split at commas outside <> and quotes; a colon outside them makes a range. */
	int depth = 0, quoted = 0, commas = 0, colons = 0;
	for (const char *p = vals; *p; p++) {
		if (*p == '"')
			quoted = !quoted;
		else if (!quoted && *p == '<')
			depth++;
		else if (!quoted && *p == '>')
			depth--;
		else if (!quoted && depth == 0 && *p == ',')
			commas++;
		else if (!quoted && depth == 0 && *p == ':')
			colons++;
	}
	if (quoted || depth != 0)
		return nb_study_fail(msg, n, "--vary %s=%s: an unclosed %s", v->name, vals,
				     quoted ? "quote" : "<");
	if (colons > 0) {
		if (commas > 0)
			return nb_study_fail(msg, n, "--vary %s=%s: a list or a range, not both",
					     v->name, vals);
		return range_values(v, vals, msg, n);
	}
	const char *start = vals;
	depth = quoted = 0;
	for (const char *p = vals;; p++) {
		if (*p == '"')
			quoted = !quoted;
		else if (!quoted && *p == '<')
			depth++;
		else if (!quoted && *p == '>')
			depth--;
		if (*p == '\0' || (!quoted && depth == 0 && *p == ',')) {
			if (list_value(v, start, (size_t)(p - start), words, msg, n))
				return -1;
			if (*p == '\0')
				break;
			start = p + 1;
		}
	}
	return 0;
}

/* ---- the command line ---- */

/* --name VALUE or --name=VALUE: *v points at the value, *i past what was used. */
static int option_value(const char *name, int argc, char **argv, int *i, const char **v)
{
	size_t len = strlen(name);
	if (strncmp(argv[*i], name, len) != 0)
		return 0;
	if (argv[*i][len] == '=') {
		*v = argv[*i] + len + 1;
		return 1;
	}
	if (argv[*i][len] != '\0')
		return 0;
	if (*i + 1 >= argc) {
		*v = NULL;
		return 1;
	}
	*v = argv[++*i];
	return 1;
}

static int parse_cell(const char *v, int *w, int *h, char *msg, size_t n)
{
	char *end;
	long a = strtol(v, &end, 10);
	if (end == v || (*end != 'x' && *end != 'X'))
		return nb_study_fail(msg, n, "--cell '%s': expected WIDTHxHEIGHT, e.g. 160x120", v);
	const char *hs = end + 1;
	long b = strtol(hs, &end, 10);
	if (end == hs || *end != '\0')
		return nb_study_fail(msg, n, "--cell '%s': expected WIDTHxHEIGHT, e.g. 160x120", v);
	if (a <= 0 || b <= 0)
		return nb_study_fail(msg, n, "--cell %s: the cell size must be at least 1x1", v);
	if (a > 4096 || b > 4096)
		return nb_study_fail(msg, n, "--cell %s: cells are at most 4096x4096", v);
	*w = (int)a;
	*h = (int)b;
	return 0;
}

/* -W/-H, +W/+H, --width/--height and Width=/Height=: the cell size is --cell's. */
static int is_size_option(const char *a)
{
	if (!strcmp(a, "-W") || !strcmp(a, "-H") || !strncmp(a, "--width", 7) ||
	    !strncmp(a, "--height", 8) || !strncasecmp(a, "width=", 6) ||
	    !strncasecmp(a, "height=", 7))
		return 1;
	return (a[0] == '+' || a[0] == '-') &&
	       (a[1] == 'W' || a[1] == 'w' || a[1] == 'H' || a[1] == 'h') &&
	       isdigit((unsigned char)a[2]);
}

int nb_cli_study_parse(struct nb_cli_study *s, int argc, char **argv, char *msg, size_t n)
{
	memset(s, 0, sizeof *s);
	s->cell_w = 160;
	s->cell_h = 120;
	/* argv for the render parser: "nimbus", "render", [+I placeholder], the rest. */
	s->argv = calloc((size_t)argc + 4, sizeof *s->argv);
	if (!s->argv)
		return nb_study_fail(msg, n, "out of memory");
	int rc = 0;
	s->argv[rc++] = "nimbus";
	s->argv[rc++] = "render";
	const char *varies[2] = {NULL, NULL};
	for (int i = 0; i < argc; i++) {
		const char *v = NULL;
		const char *a = argv[i];
		int vary = option_value("--vary", argc, argv, &i, &v);
		if (vary) {
			if (!v)
				return nb_study_fail(msg, n, "--vary needs NAME=VALUES");
			if (s->n_vary == 2)
				return nb_study_fail(msg, n,
						     "at most two --vary (rows and columns)");
			varies[s->n_vary++] = v;
		} else if (!strcmp(a, "-o") || option_value("--output", argc, argv, &i, &v)) {
			if (!strcmp(a, "-o"))
				v = i + 1 < argc ? argv[++i] : NULL;
			if (!v || !*v)
				return nb_study_fail(msg, n, "%s needs a file name", a);
			s->output = v;
		} else if (option_value("--cell", argc, argv, &i, &v)) {
			if (!v || parse_cell(v, &s->cell_w, &s->cell_h, msg, n))
				return v ? -1 : nb_study_fail(msg, n, "--cell needs WIDTHxHEIGHT");
		} else if (option_value("--exr-dir", argc, argv, &i, &v)) {
			if (!v || !*v)
				return nb_study_fail(msg, n, "--exr-dir needs a folder");
			s->exr_dir = v;
		} else if (option_value("--stats", argc, argv, &i, &v)) {
			if (!v || !*v)
				return nb_study_fail(msg, n, "--stats needs a file name");
			s->stats = v;
		} else if (option_value("--title", argc, argv, &i, &v)) {
			if (!v)
				return nb_study_fail(msg, n, "--title needs a text");
			s->title = v;
		} else if (option_value("--pattern", argc, argv, &i, &v)) {
			if (!v || !*v)
				return nb_study_fail(msg, n, "--pattern needs a pattern name");
			s->pattern = v;
		} else if (option_value("--colormap", argc, argv, &i, &v)) {
			if (!v || !nb_study_colormap_known(v))
				return nb_study_fail(msg, n,
						     "--colormap '%s': use grey, fire or heat",
						     v ? v : "");
			s->colormap = v;
		} else if (!strcmp(a, "--dry-run")) {
			s->dry_run = 1;
		} else if (is_size_option(a)) {
			return nb_study_fail(msg, n,
					     "study: the size of each cell is --cell WxH (%s "
					     "would set the image size)",
					     a);
		} else {
			s->argv[rc++] = argv[i];
		}
	}
	char placeholder[128];
	if (s->pattern) {
		/* The render parser wants a scene; a pattern study's is its own text, named
		 * after the pattern (the default sheet name comes from it). */
		snprintf(placeholder, sizeof placeholder, "+I%s.pov", s->pattern);
		memmove(s->argv + 3, s->argv + 2, (size_t)(rc - 2) * sizeof *s->argv);
		s->argv[2] = strdup(placeholder);
		s->argv_owned = s->argv[2];
		rc++;
	}
	if (nb_cli_options_parse(&s->o, rc, s->argv, msg, n) != 0)
		return -1;
	if (s->o.command != NB_CLI_RENDER)
		return nb_study_fail(msg, n,
				     "study: --help and --version are commands of their own");
	if (s->pattern && strcmp(s->o.scene, placeholder + 2))
		return nb_study_fail(
			msg, n, "a pattern study (--pattern %s) takes no scene file (got '%s')",
			s->pattern, s->o.scene);
	s->scene = s->pattern ? NULL : s->o.scene;
	if (s->o.alpha)
		return nb_study_fail(msg, n, "study sheets are opaque: +UA (alpha) cannot be used");
	for (int k = 0; k < s->n_vary; k++)
		if (nb_study_parse_vary(varies[k], s->pattern != NULL, &s->vary[k], msg, n))
			return -1;
	if (s->n_vary == 2 && !strcmp(s->vary[0].name, s->vary[1].name))
		return nb_study_fail(msg, n, "--vary %s is given twice", s->vary[0].name);
	for (int k = 0; k < s->n_vary; k++)
		for (int d = 0; d < s->o.n_declares; d++) {
			size_t len = strlen(s->vary[k].name);
			if (!strncmp(s->o.declares[d], s->vary[k].name, len) &&
			    s->o.declares[d][len] == '=')
				return nb_study_fail(msg, n, "%s is both declared (%s) and varied",
						     s->vary[k].name, s->o.declares[d]);
		}
	if (!s->pattern && s->n_vary == 0)
		return nb_study_fail(msg, n,
				     "a scene study needs --vary NAME=VALUES (at most two)");
	return 0;
}

void nb_cli_study_release(struct nb_cli_study *s)
{
	nb_cli_options_release(&s->o);
	free(s->argv_owned);
	free(s->argv);
	s->argv = NULL;
	s->argv_owned = NULL;
}
