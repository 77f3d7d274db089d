/* render.h (internal to src/cli/): `nimbus render`, and the pieces other commands reuse to
 * render a scene the same way (study.c's cells, the animation's frames).
 *
 * Everything checkable without parsing (size, threads, scene file, output name and folder)
 * is checked by nb_cli_check_render before any work; functions that print do so through
 * POV-Ray's message streams (+G?[file]) and return an exit status (NB_CLI_EXIT_*).
 */
#ifndef NB_CLI_RENDER_H
#define NB_CLI_RENDER_H

#include <stddef.h>
#include <stdio.h>

#include "nimbus/image.h"
#include "nimbus/render.h"
#include "nimbus/scene.h"

#include "cli/options.h"

/* Exit status: 0 success; 1 the scene, the render or the write failed; 2 the command line
 * was wrong or impossible, found before any parsing or rendering work. */
enum { NB_CLI_EXIT_FAILED = 1, NB_CLI_EXIT_USAGE = 2 };

/* Prints "nimbus: <reason>" and the --help hint on stderr; returns NB_CLI_EXIT_USAGE. */
int nb_cli_usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* POV-Ray's message streams: each goes to the console (stderr) when on, and to its file
 * when +G?file or X_File= named one. Streams naming the same file share one handle. */
struct nb_cli_streams {
	int console[NB_CLI_N_STREAMS];
	FILE *file[NB_CLI_N_STREAMS];
	int quiet; /* --quiet: no render status on the console */
	struct nb_cli_held *held; /* when set, messages are kept here, not printed */
};

/* Messages kept for printing later, in the order they came: a frame rendered beside
 * others holds its messages until the frames before it have printed theirs. */
struct nb_cli_held {
	char *text; /* records: the stream kind as one byte, the text, a NUL; owned */
	size_t len, cap;
	int failed; /* an allocation failed: the messages are incomplete */
};

/* Prints the held messages through `st` (which must not hold), then empties `h`. */
void nb_cli_held_flush(struct nb_cli_held *h, struct nb_cli_streams *st);
void nb_cli_held_release(struct nb_cli_held *h);

int nb_cli_streams_open(struct nb_cli_streams *st, const struct nb_cli_options *o);
void nb_cli_streams_close(struct nb_cli_streams *st);
void nb_cli_emit(struct nb_cli_streams *st, int kind, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

/* "file:line:column: error: message", the source line and a caret under the column, on
 * the fatal stream. */
void nb_cli_print_error(struct nb_cli_streams *st, const struct nb_error *err);

/* An nb_message_fn for nb_parse_options.message with `user` a struct nb_cli_streams. */
void nb_cli_on_message(void *user, enum nb_message_kind kind, const char *text);

/* Fills `ro` from the options and checks it; returns 0 or NB_CLI_EXIT_USAGE after printing
 * why. */
int nb_cli_render_options(const struct nb_cli_options *o, struct nb_render_options *ro);

/* Fills `ro` from the options and checks it, the scene file, the output's name, format and
 * folder; `out` receives the output path, *exr and *bits its format. Returns 0 or
 * NB_CLI_EXIT_USAGE after printing why. */
int nb_cli_check_render(const struct nb_cli_options *o, struct nb_render_options *ro, char *out,
			size_t n, int *exr, int *bits);
int nb_cli_check_scene(const char *path);
int nb_cli_check_writable(const char *path);

/* POV-Ray's File_Gamma (0 = the scene's own, < 0 sRGB, > 0 a power curve) over `enc`. */
void nb_cli_apply_file_gamma(struct nb_encoding *enc, double file_gamma);

/* The frames to render: POV-Ray's animation clock (docs/povray-media.md 7). A still image is
 * the one frame 0 with clock = +K. */
struct nb_cli_frames {
	int animated;
	int initial, final; /* initial_frame, final_frame (one more than +KFF under +KC) */
	int first, last;    /* the frames rendered: +SF..+EF, last >= first */
	int digits;         /* frame number width in file names: that of `final` */
	double delta;       /* clock_delta as computed, before POV-Ray rounds what it declares */
	double clock0, clock1; /* initial and final clock in single precision, as POV-Ray */
};

/* Fills `f` from the options. POV-Ray accepts every combination (it clamps frames rather
 * than refusing them), so this cannot fail; returns 0. */
int nb_cli_plan_frames(const struct nb_cli_options *o, struct nb_cli_frames *f);

/* POV-Ray's frame file name: `digits` digits before the extension (out.png -> out07.png);
 * a longer number overwrites the end of the name, as POV-Ray's does (frame 10 of
 * +KFF9 +EF10 is o10.png for "oo.png"). */
void nb_cli_frame_name(const char *base, int frame, int digits, char *out, size_t n);

/* The folder of `path` ("." when it has none). */
void nb_cli_folder_of(const char *path, char *out, size_t n);

/* The parse options of frame `frame` (any value for a still): include folders, declares,
 * the clock, image size, `out_dir` for #fopen, messages to `st`. Pointers into `o`. */
void nb_cli_parse_setup(const struct nb_cli_options *o, const struct nb_cli_frames *fr, int frame,
			const char *out_dir, struct nb_cli_streams *st,
			struct nb_parse_options *po);

/* Loads and renders one scene, the file `scene_path` or, when scene_text is not NULL, that
 * text under the name scene_path: *img (free with nb_image_free; NULL on failure), *enc the
 * file encoding the scene asks for with File_Gamma applied, *stats. Prints nothing; returns
 * an NB_ status with `err` filled. Safe to call from several threads at once. */
int nb_cli_render_image(const char *scene_path, const char *scene_text,
			const struct nb_parse_options *po,
			const struct nb_render_options *ro, double file_gamma,
			struct nb_image **img, struct nb_encoding *enc,
			struct nb_render_stats *stats, struct nb_error *err);

/* Renders frame `frame` to `out` (bits per channel `bits`) with a progress bar on a
 * terminal, and prints the summary line. Returns 0 or NB_CLI_EXIT_FAILED after printing
 * the error. */
int nb_cli_render_frame(const struct nb_cli_options *o, struct nb_render_options *ro,
			struct nb_cli_streams *st, const struct nb_cli_frames *fr, int frame,
			const char *out, int bits);

/* `nimbus render`: every frame of the options. Returns an exit status. */
int nb_cli_render(const struct nb_cli_options *o);

#endif
