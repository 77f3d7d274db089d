/* study.h (internal to src/cli/): `nimbus study`, sheets of small renders over one or two
 * varied values.
 *
 *   nimbus study SCENE --vary NAME=VALUES [--vary NAME=VALUES] [-o SHEET.png] [options]
 *   nimbus study --pattern NAME [--vary PARAM=VALUES ...] [--colormap MAP] [options]
 *
 * A scene study declares NAME for each cell as --declare NAME=VALUE would, so every cell is
 * the image `nimbus render SCENE --declare NAME=VALUE -W w -H h` writes, byte for byte. A
 * pattern study writes its own scenes (study_pattern.c): a slice of the pattern's raw value
 * and a swatch of it as a medium in a cube, with a histogram of the slice's values.
 *
 * Every check (values, names, sizes, output folders, the scene and whether it uses the
 * varied names) is made before the first cell renders; a failure leaves no file behind.
 */
#ifndef NB_CLI_STUDY_H
#define NB_CLI_STUDY_H

#include <stddef.h>

#include "cli/options.h"

#define NB_STUDY_MAX_VALUES 64
#define NB_STUDY_VALUE_LEN 96

/* One --vary: a name and its values, each as declared (a number written so it reads back
 * as the same double, a "string" with its quotes, a <vector>) and as labelled (a string
 * without its quotes). */
struct nb_study_vary {
	char name[64];
	int n;
	char value[NB_STUDY_MAX_VALUES][NB_STUDY_VALUE_LEN];
	char label[NB_STUDY_MAX_VALUES][NB_STUDY_VALUE_LEN];
	int bare[NB_STUDY_MAX_VALUES]; /* a bare word (a pattern study's keyword value) */
};

/* Writes a reason into msg (n bytes) and returns -1: how the study's parsers fail. */
int nb_study_fail(char *msg, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* Parses NAME=VALUES: a list split at commas outside <> and quotes (numbers, "strings",
 * <vectors>, and bare words when `words` is set), an integer range a:b (a <= b, both ends
 * included) or lo:hi:steps (steps >= 2 evenly spaced values, both ends included). Returns 0,
 * or -1 with the reason in msg. */
int nb_study_parse_vary(const char *spec, int words, struct nb_study_vary *v, char *msg, size_t n);

struct nb_cli_study {
	const char *scene;    /* a scene study's file, or NULL */
	const char *pattern;  /* a pattern study's pattern or preset, or NULL */
	const char *output;   /* the sheet; NULL = <scene or pattern>-study.png */
	const char *exr_dir;  /* --exr-dir, or NULL */
	const char *stats;    /* --stats CSV, or NULL */
	const char *title;    /* --title, or NULL for the default */
	const char *colormap; /* --colormap for pattern slices: grey (default), fire, heat */
	int cell_w, cell_h;   /* --cell WxH, default 160x120 */
	int dry_run;          /* --dry-run: print the cells' declarations, render nothing */
	struct nb_study_vary vary[2];
	int n_vary;
	struct nb_cli_options o; /* the render options (every argument study does not take) */
	char **argv;             /* owned: the argument vector given to nb_cli_options_parse */
	char *argv_owned;        /* owned: a pattern study's placeholder scene argument */
};

/* Parses `nimbus study` arguments (argv after "study"). Returns 0, or -1 with a reason in
 * msg; release either way. */
int nb_cli_study_parse(struct nb_cli_study *s, int argc, char **argv, char *msg, size_t n);

/* Checks, renders and writes the sheet; returns an exit status (render.h). */
int nb_cli_study_run(struct nb_cli_study *s);

void nb_cli_study_release(struct nb_cli_study *s);

/* ---- pattern studies (study_pattern.c) ---- */

/* Checks a --pattern name and fills the default --vary values when none were given.
 * Returns 0, or -1 with the reason in msg (an unknown pattern, a parameter the pattern does
 * not have). */
int nb_study_pattern_check(const char *pattern, struct nb_study_vary *vary, int *n_vary, char *msg,
			   size_t n);

/* Whether a --pattern name is one of the presets of textures/ (its parameters are declared
 * identifiers, checked for use like a scene study's) rather than a pattern. */
int nb_study_pattern_is_preset(const char *pattern);

/* What a pattern study keeps fixed that a reader should know (e.g. "turbulence 0.5" when
 * octaves vary), or "" . */
const char *nb_study_pattern_note(const char *pattern, const struct nb_study_vary *vary,
				  int n_vary);

/* The text of the slice (kind 0) or the swatch (kind 1) scene of `pattern` with the
 * parameters of one cell (names and declared values, n of them). Returns a malloc'd
 * string, or NULL when out of memory. */
char *nb_study_pattern_scene(const char *pattern, int kind, const char *const *names,
			     const char *const *values, const int *bare, int n);

/* The colour of value t in [0, 1] under a --colormap (grey, fire, heat) as 8-bit sRGB;
 * nb_study_colormap_known says whether a name is one. */
int nb_study_colormap_known(const char *name);
void nb_study_colormap(const char *name, double t, unsigned char rgb[3]);

#endif
