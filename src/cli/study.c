/* study.c: `nimbus study` (study.h): the checks, the cells rendered in parallel, and the
 * sheet, the EXR files and the statistics written once every cell has rendered.
 *
 * Cells are independent renders of one scene under different declarations, so they run on
 * separate threads (pool.c), each render with its share of the threads; a render's pixels
 * do not depend on its thread count, so neither do the cells'.
 */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "nimbus/image.h"
#include "nimbus/nimbus.h"
#include "nimbus/render.h"
#include "nimbus/scene.h"

#include "cli/pool.h"
#include "cli/progress.h"
#include "cli/render.h"
#include "cli/sheet.h"
#include "cli/study.h"

struct cell {
	unsigned char *rgb[2]; /* the sheet's images (8-bit RGB) */
	struct nb_image *keep; /* the render, kept for --exr-dir */
	double seconds;
	double mean, min, max, bright; /* luminance statistics */
	double histogram[NB_SHEET_BINS];
	int has_histogram;
	struct nb_error err;
};

struct run {
	struct nb_cli_study *s;
	struct nb_render_options ro; /* per cell: cell size, its share of threads */
	struct nb_cli_streams st;
	char out_dir[1100];
	int n_cells;
	struct cell *cells;
	struct nb_cli_progress bar;
	int show_progress, done;
};

static char *pattern_text(const struct nb_cli_study *s, int i, int kind);

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Cell i's row and column values (index into each vary). */
static void cell_values(const struct nb_cli_study *s, int i, int *a, int *b)
{
	if (s->n_vary == 2) {
		*a = i / s->vary[1].n;
		*b = i % s->vary[1].n;
	} else {
		*a = i;
		*b = 0;
	}
}

/* "NAME=value" for each vary of cell i, after the options' own --declare entries; `clock`
 * is not declared but sets the clock, as +K does. */
struct decls {
	const char *list[256];
	char own[2][NB_STUDY_VALUE_LEN + 70];
	int n;
	int slot[2]; /* each vary's index in list, or -1 */
	int has_clock;
	double clock;
};

static void cell_declares(const struct nb_cli_study *s, int i, struct decls *d)
{
	int idx[2];
	cell_values(s, i, &idx[0], &idx[1]);
	d->n = 0;
	for (int k = 0; k < s->o.n_declares && d->n < 250; k++)
		d->list[d->n++] = s->o.declares[k];
	/* a pattern study writes a plain pattern's values into its scene text */
	int declared = !s->pattern || nb_study_pattern_is_preset(s->pattern);
	d->has_clock = 0;
	for (int k = 0; k < s->n_vary; k++) {
		d->slot[k] = -1;
		if (declared && !strcmp(s->vary[k].name, "clock")) {
			d->has_clock = 1;
			d->clock = strtod(s->vary[k].value[idx[k]], NULL);
		} else if (declared) {
			snprintf(d->own[k], sizeof d->own[k], "%s=%s", s->vary[k].name,
				 s->vary[k].value[idx[k]]);
			d->slot[k] = d->n;
			d->list[d->n++] = d->own[k];
		}
	}
}

/* Messages of the first cell reach the console (the others repeat them); under the lock,
 * since cells parse on several threads. */
struct msg_ctx {
	struct run *r;
	int forward;
	pthread_mutex_t *lock; /* the pool's */
};

static void cell_message(void *user, enum nb_message_kind kind, const char *text)
{
	struct msg_ctx *m = user;
	if (!m->forward)
		return;
	pthread_mutex_lock(m->lock);
	nb_cli_on_message(&m->r->st, kind, text);
	pthread_mutex_unlock(m->lock);
}

static void luminance_stats(struct cell *c, const struct nb_image *img)
{
	size_t n = (size_t)img->width * (size_t)img->height;
	double sum = 0, lo = INFINITY, hi = -INFINITY;
	size_t bright = 0;
	for (size_t i = 0; i < n; i++) {
		const float *p = img->rgba + 4 * i;
		double y = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
		sum += y;
		lo = fmin(lo, y);
		hi = fmax(hi, y);
		bright += y > 0.5;
	}
	c->mean = sum / (double)n;
	c->min = lo;
	c->max = hi;
	c->bright = (double)bright / (double)n;
}

/* A pattern slice: the raw values (the red channel of a grey render) through the colour
 * map, and their histogram. */
static void slice_image(struct cell *c, const struct nb_image *img, const char *map)
{
	size_t n = (size_t)img->width * (size_t)img->height;
	memset(c->histogram, 0, sizeof c->histogram);
	for (size_t i = 0; i < n; i++) {
		double v = img->rgba[4 * i];
		v = v < 0 ? 0 : v > 1 ? 1 : v;
		nb_study_colormap(map, v, c->rgb[0] + 3 * i);
		int b = (int)(v * NB_SHEET_BINS);
		c->histogram[b < NB_SHEET_BINS ? b : NB_SHEET_BINS - 1] += 1.0 / (double)n;
	}
	c->has_histogram = 1;
}

static int render_one(struct run *r, int i, const char *text, int forward, struct nb_cli_pool *pool,
		      struct nb_image **img, struct nb_encoding *enc, struct nb_error *err)
{
	struct nb_cli_study *s = r->s;
	struct decls d;
	cell_declares(s, i, &d);
	struct nb_parse_options po;
	struct nb_cli_frames still = {0};
	nb_cli_parse_setup(&s->o, &still, 0, r->out_dir, &r->st, &po);
	po.declares = d.list;
	po.n_declares = d.n;
	po.image_width = s->cell_w;
	po.image_height = s->cell_h;
	if (d.has_clock) {
		po.clock = d.clock;
		po.clock_on = 1;
	}
	struct msg_ctx m = {r, forward, &pool->lock};
	po.message = cell_message;
	po.message_user = &m;
	struct nb_render_stats stats;
	return nb_cli_render_image(text ? "study.pov" : s->scene, text, &po, &r->ro,
				   s->o.file_gamma, img, enc, &stats, err);
}

/* The slice and swatch scene texts of a pattern cell. */
static char *pattern_text(const struct nb_cli_study *s, int i, int kind)
{
	int idx[2];
	cell_values(s, i, &idx[0], &idx[1]);
	const char *names[2], *values[2];
	int bare[2];
	for (int k = 0; k < s->n_vary; k++) {
		names[k] = s->vary[k].name;
		values[k] = s->vary[k].value[idx[k]];
		bare[k] = s->vary[k].bare[idx[k]];
	}
	return nb_study_pattern_scene(s->pattern, kind, names, values, bare, s->n_vary);
}

static int cell_job(void *user, int i, struct nb_cli_pool *pool)
{
	struct run *r = user;
	struct nb_cli_study *s = r->s;
	struct cell *c = &r->cells[i];
	size_t bytes = (size_t)s->cell_w * (size_t)s->cell_h * 3;
	double t0 = now();
	int images = s->pattern ? 2 : 1;
	int status = NB_OK;
	for (int k = 0; k < images && status == NB_OK; k++) {
		char *text = s->pattern ? pattern_text(s, i, k) : NULL;
		struct nb_image *img = NULL;
		struct nb_encoding enc;
		c->rgb[k] = malloc(bytes);
		if ((s->pattern && !text) || !c->rgb[k]) {
			status = c->err.status = NB_ERR_NOMEM;
			snprintf(c->err.message, sizeof c->err.message, "out of memory");
		} else {
			status = render_one(r, i, text, i == 0 && k == images - 1, pool, &img, &enc,
					    &c->err);
		}
		free(text);
		if (status == NB_OK && s->pattern && k == 0) {
			slice_image(c, img, s->colormap ? s->colormap : "grey");
		} else if (status == NB_OK) {
			nb_image_encode(img, 8, 0, &enc, c->rgb[k]);
			luminance_stats(c, img);
		}
		if (status == NB_OK && s->exr_dir && k == images - 1) {
			c->keep = img;
			img = NULL;
		}
		nb_image_free(img);
	}
	c->seconds = now() - t0;
	pthread_mutex_lock(&pool->lock);
	r->done++;
	if (r->show_progress)
		nb_cli_progress_update(&r->bar, r->done, r->n_cells);
	pthread_mutex_unlock(&pool->lock);
	return status == NB_OK ? 0 : NB_CLI_EXIT_FAILED;
}

/* ---- checks before rendering ---- */

static int dir_writable(const char *dir, const char *what)
{
	struct stat st;
	if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
		fprintf(stderr, "nimbus: %s '%s' is not a folder\n", what, dir);
		return NB_CLI_EXIT_USAGE;
	}
	char probe[1200];
	snprintf(probe, sizeof probe, "%s/x", dir);
	return nb_cli_check_writable(probe);
}

/* Parses the scene once with the first cell's declarations: scene errors, and any varied
 * identifier the scene never names, are reported before a cell renders. */
static int check_scene_uses(struct run *r)
{
	struct nb_cli_study *s = r->s;
	struct decls d;
	cell_declares(s, 0, &d);
	unsigned char used[256] = {0};
	struct nb_parse_options po;
	struct nb_cli_frames still = {0};
	nb_cli_parse_setup(&s->o, &still, 0, r->out_dir, &r->st, &po);
	po.declares = d.list;
	po.n_declares = d.n;
	po.declares_used = used;
	po.image_width = s->cell_w;
	po.image_height = s->cell_h;
	if (d.has_clock) {
		po.clock = d.clock;
		po.clock_on = 1;
	}
	po.message = NULL; /* the first cell prints them */
	struct nb_scene *scene = NULL;
	struct nb_error err;
	nb_error_clear(&err);
	char *text = s->pattern ? pattern_text(s, 0, 1) : NULL;
	int st = text ? nb_scene_load_string(text, "study.pov", &po, &scene, &err)
		      : nb_scene_load(s->scene, &po, &scene, &err);
	free(text);
	if (st != NB_OK) {
		nb_cli_print_error(&r->st, &err);
		return NB_CLI_EXIT_FAILED;
	}
	nb_scene_free(scene);
	for (int k = 0; k < s->n_vary; k++)
		if (d.slot[k] >= 0 && !used[d.slot[k]]) {
			fprintf(stderr,
				"nimbus: %s never uses the identifier '%s' (--vary %s): "
				"the cells would all be the same\n",
				s->scene ? s->scene : s->pattern, s->vary[k].name, s->vary[k].name);
			return NB_CLI_EXIT_USAGE;
		}
	for (int k = 0; k < s->n_vary; k++)
		if (d.slot[k] >= 0 && used[d.slot[k]] == 2)
			fprintf(stderr,
				"nimbus: warning: %s replaces the value of '%s' that the study "
				"declares (a #declare without #ifndef?); its cells may not "
				"differ\n",
				s->scene ? s->scene : s->pattern, s->vary[k].name);
	return 0;
}

static const char *base_name(const char *path)
{
	const char *slash = strrchr(path, '/');
	return slash ? slash + 1 : path;
}

static int check(struct run *r, char *sheet, size_t n)
{
	struct nb_cli_study *s = r->s;
	if (s->pattern) {
		char msg[512];
		if (nb_study_pattern_check(s->pattern, s->vary, &s->n_vary, msg, sizeof msg))
			return nb_cli_usage_error("%s", msg);
	}
	r->n_cells = s->n_vary == 2 ? s->vary[0].n * s->vary[1].n : s->vary[0].n;
	if (s->output) {
		snprintf(sheet, n, "%s", s->output);
	} else {
		char stem[256];
		const char *b = base_name(s->scene ? s->scene : s->o.scene);
		const char *dot = strrchr(b, '.');
		snprintf(stem, sizeof stem, "%.*s", (int)(dot ? (size_t)(dot - b) : strlen(b)), b);
		snprintf(sheet, n, "%s-study.png", stem);
	}
	size_t len = strlen(sheet);
	if (len < 4 || strcmp(sheet + len - 4, ".png"))
		return nb_cli_usage_error("the sheet '%s' must be a .png file", sheet);
	nb_cli_folder_of(sheet, r->out_dir, sizeof r->out_dir);
	struct nb_cli_options o = s->o;
	o.width = s->cell_w;
	o.height = s->cell_h;
	int e = nb_cli_render_options(&o, &r->ro);
	if (e == 0 && s->scene)
		e = nb_cli_check_scene(s->scene);
	if (e == 0)
		e = nb_cli_check_writable(sheet);
	if (e == 0 && s->exr_dir)
		e = dir_writable(s->exr_dir, "--exr-dir");
	if (e == 0 && s->stats)
		e = nb_cli_check_writable(s->stats);
	return e;
}

/* ---- writing ---- */

static void exr_name(const struct run *r, int i, char *out, size_t n)
{
	int a, b;
	cell_values(r->s, i, &a, &b);
	if (r->s->n_vary == 2)
		snprintf(out, n, "%s/r%02d-c%02d.exr", r->s->exr_dir, a, b);
	else
		snprintf(out, n, "%s/c%02d.exr", r->s->exr_dir, a);
}

/* One row per cell: its values, the statistics, its place on the sheet. Written to a
 * temporary beside the target and renamed, so a failure leaves no half file. */
static int write_stats(const struct run *r, const struct nb_sheet *sheet)
{
	const struct nb_cli_study *s = r->s;
	char tmp[1200];
	snprintf(tmp, sizeof tmp, "%s.XXXXXX", s->stats);
	int fd = mkstemp(tmp);
	FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
	if (!f) {
		fprintf(stderr, "nimbus: cannot write '%s': %s\n", s->stats, strerror(errno));
		if (fd >= 0)
			close(fd), unlink(tmp);
		return NB_CLI_EXIT_FAILED;
	}
	fprintf(f, "cell,row,column");
	for (int k = 0; k < s->n_vary; k++)
		fprintf(f, ",%s", s->vary[k].name);
	fprintf(f, ",mean,min,max,above_0.5,seconds,x,y,width,height%s\n",
		s->exr_dir ? ",exr" : "");
	for (int i = 0; i < r->n_cells; i++) {
		const struct cell *c = &r->cells[i];
		int idx[2], x, y, x2;
		cell_values(s, i, &idx[0], &idx[1]);
		nb_sheet_layout(sheet, i, NULL, NULL, &x, &y, &x2);
		fprintf(f, "%d,%d,%d", i, i / sheet->cols, i % sheet->cols);
		for (int k = 0; k < s->n_vary; k++) {
			/* the value declared; a string without its quotes */
			const char *v = s->vary[k].value[idx[k]][0] == '"'
						? s->vary[k].label[idx[k]]
						: s->vary[k].value[idx[k]];
			fprintf(f, strpbrk(v, ",\"") ? ",\"%s\"" : ",%s", v);
		}
		fprintf(f, ",%.6f,%.6f,%.6f,%.6f,%.3f,%d,%d,%d,%d", c->mean, c->min, c->max,
			c->bright, c->seconds, s->pattern ? x2 : x, y, s->cell_w, s->cell_h);
		if (s->exr_dir) {
			char name[1200];
			exr_name(r, i, name, sizeof name);
			fprintf(f, ",%s", base_name(name));
		}
		fputc('\n', f);
	}
	int bad = ferror(f);
	bad |= fclose(f) != 0;
	if (bad || rename(tmp, s->stats) != 0) {
		fprintf(stderr, "nimbus: cannot write '%s': %s\n", s->stats, strerror(errno));
		unlink(tmp);
		return NB_CLI_EXIT_FAILED;
	}
	return 0;
}

static void describe(const struct nb_study_vary *v, char *out, size_t n)
{
	if (v->n <= 4) {
		size_t len = (size_t)snprintf(out, n, "%s = ", v->name);
		for (int i = 0; i < v->n && len < n; i++)
			len += (size_t)snprintf(out + len, n - len, "%s%s", i ? ", " : "",
						v->label[i]);
	} else {
		snprintf(out, n, "%s = %s ... %s (%d values)", v->name, v->label[0],
			 v->label[v->n - 1], v->n);
	}
}

/* Titles, labels and the grid of the sheet. */
struct texts {
	char title[600], subtitle[700], footer[300];
	char caption[NB_STUDY_MAX_VALUES][NB_STUDY_VALUE_LEN + 70];
	const char *rows[NB_STUDY_MAX_VALUES], *cols[NB_STUDY_MAX_VALUES];
};

static void build_sheet(const struct run *r, struct nb_sheet *sh, struct nb_sheet_cell *cells,
			struct texts *t, double total)
{
	const struct nb_cli_study *s = r->s;
	memset(sh, 0, sizeof *sh);
	char what[560], a[260], b[260];
	describe(&s->vary[0], a, sizeof a);
	if (s->n_vary == 2) {
		describe(&s->vary[1], b, sizeof b);
		snprintf(what, sizeof what, "rows: %s; columns: %s", a, b);
	} else {
		snprintf(what, sizeof what, "%s", a);
	}
	if (s->title)
		snprintf(t->title, sizeof t->title, "%s", s->title);
	else if (s->pattern)
		snprintf(t->title, sizeof t->title, "%s: %s%s%s", s->pattern, s->vary[0].name,
			 s->n_vary == 2 ? " \xc3\x97 " : "", s->n_vary == 2 ? s->vary[1].name : "");
	else
		snprintf(t->title, sizeof t->title, "%s: %s%s%s", base_name(s->scene),
			 s->vary[0].name, s->n_vary == 2 ? " \xc3\x97 " : "",
			 s->n_vary == 2 ? s->vary[1].name : "");
	const char *note = s->pattern ? nb_study_pattern_note(s->pattern, s->vary, s->n_vary) : "";
	snprintf(t->subtitle, sizeof t->subtitle, "%.560s%s%.100s", what, *note ? "; " : "", note);
	snprintf(t->footer, sizeof t->footer, "nimbus %s, %d cells of %dx%d in %.2f s",
		 nb_version(), r->n_cells, s->cell_w, s->cell_h, total);
	sh->title = t->title;
	sh->subtitle = t->subtitle;
	sh->footer = t->footer;
	sh->cell_w = s->cell_w;
	sh->cell_h = s->cell_h;
	sh->images = s->pattern ? 2 : 1;
	if (s->n_vary == 2) {
		sh->rows = s->vary[0].n;
		sh->cols = s->vary[1].n;
		for (int i = 0; i < sh->rows; i++)
			t->rows[i] = s->vary[0].label[i];
		for (int i = 0; i < sh->cols; i++)
			t->cols[i] = s->vary[1].label[i];
		sh->row_name = s->vary[0].name;
		sh->col_name = s->vary[1].name;
		sh->row_labels = t->rows;
		sh->col_labels = t->cols;
	} else {
		/* one --vary: a row wrapped to a near-square grid */
		sh->cols = (int)ceil(sqrt((double)r->n_cells) - 1e-9);
		sh->rows = (r->n_cells + sh->cols - 1) / sh->cols;
	}
	for (int i = 0; i < r->n_cells; i++) {
		cells[i] = (struct nb_sheet_cell){
			.image = {r->cells[i].rgb[0], r->cells[i].rgb[1]},
			.seconds = r->cells[i].seconds,
			.histogram = r->cells[i].has_histogram ? r->cells[i].histogram : NULL};
		if (s->n_vary == 1) {
			snprintf(t->caption[i], sizeof t->caption[i], "%s = %s", s->vary[0].name,
				 s->vary[0].label[i]);
			cells[i].caption = t->caption[i];
		}
	}
	sh->cells = cells;
	sh->n_cells = r->n_cells;
}

static int cells_identical(const struct run *r)
{
	size_t bytes = (size_t)r->s->cell_w * (size_t)r->s->cell_h * 3;
	int images = r->s->pattern ? 2 : 1;
	for (int i = 1; i < r->n_cells; i++)
		for (int k = 0; k < images; k++)
			if (memcmp(r->cells[i].rgb[k], r->cells[0].rgb[k], bytes))
				return 0;
	return 1;
}

static int write_exrs(const struct run *r)
{
	for (int i = 0; i < r->n_cells; i++) {
		char name[1200];
		struct nb_error err;
		exr_name(r, i, name, sizeof name);
		nb_error_clear(&err);
		if (nb_image_write_exr(r->cells[i].keep, name, 0, &err) != NB_OK) {
			fprintf(stderr, "nimbus: %s\n", err.message);
			return NB_CLI_EXIT_FAILED;
		}
	}
	return 0;
}

static void dry_run(const struct run *r)
{
	for (int i = 0; i < r->n_cells; i++) {
		struct decls d;
		cell_declares(r->s, i, &d);
		printf("cell %d:", i);
		for (int k = r->s->o.n_declares; k < d.n; k++)
			printf(" %s", d.list[k]);
		if (d.has_clock)
			printf(" +K%.15g", d.clock);
		putchar('\n');
	}
}

static int render_cells(struct run *r)
{
	const struct nb_cli_study *s = r->s;
	int threads = s->o.threads > 0 ? s->o.threads : nb_cli_cores();
	int workers = threads < r->n_cells ? threads : r->n_cells;
	r->ro.threads = threads / workers > 1 ? threads / workers : 1;
	r->ro.progress = NULL;
	r->show_progress = !s->o.quiet && isatty(STDERR_FILENO);
	nb_cli_progress_init(&r->bar, stderr);
	int e = nb_cli_pool_run(r->n_cells, workers, cell_job, r);
	nb_cli_progress_finish(&r->bar);
	if (e != 0) {
		for (int i = 0; i < r->n_cells; i++) {
			if (r->cells[i].err.status == NB_OK)
				continue;
			int idx[2];
			cell_values(s, i, &idx[0], &idx[1]);
			fprintf(stderr, "nimbus: cell %d (", i);
			for (int k = 0; k < s->n_vary; k++)
				fprintf(stderr, "%s%s=%s", k ? ", " : "", s->vary[k].name,
					s->vary[k].value[idx[k]]);
			fprintf(stderr, ") failed:\n");
			nb_cli_print_error(&r->st, &r->cells[i].err);
			break;
		}
	}
	return e;
}

int nb_cli_study_run(struct nb_cli_study *s)
{
	struct run r = {.s = s};
	char sheet_path[1100];
	int wrote = 0;
	int e = check(&r, sheet_path, sizeof sheet_path);
	if (e)
		return e;
	if (s->dry_run) {
		dry_run(&r);
		return 0;
	}
	if ((e = nb_cli_streams_open(&r.st, &s->o)))
		return e;
	if (s->scene || nb_study_pattern_is_preset(s->pattern))
		e = check_scene_uses(&r);
	r.cells = e ? NULL : calloc((size_t)r.n_cells, sizeof *r.cells);
	if (!e && !r.cells) {
		fprintf(stderr, "nimbus: out of memory for %d cells\n", r.n_cells);
		e = NB_CLI_EXIT_FAILED;
	}
	double t0 = now();
	if (!e)
		e = render_cells(&r);
	double total = now() - t0;
	if (!e && r.n_cells > 1 && cells_identical(&r))
		fprintf(stderr,
			"nimbus: warning: all %d cells are the same image: does the scene "
			"use the varied values?\n",
			r.n_cells);
	struct nb_sheet sh;
	struct nb_sheet_cell *cells = e ? NULL : calloc((size_t)r.n_cells, sizeof *cells);
	struct texts *t = e ? NULL : calloc(1, sizeof *t);
	if (!e && (!cells || !t)) {
		fprintf(stderr, "nimbus: out of memory for the sheet\n");
		e = NB_CLI_EXIT_FAILED;
	}
	if (!e) {
		build_sheet(&r, &sh, cells, t, total);
		struct nb_error err;
		nb_error_clear(&err);
		if (nb_sheet_write(&sh, sheet_path, &err) != NB_OK) {
			fprintf(stderr, "nimbus: %s\n", err.message);
			e = NB_CLI_EXIT_FAILED;
		}
		wrote = !e;
	}
	if (!e && s->exr_dir)
		e = write_exrs(&r);
	if (!e && s->stats)
		e = write_stats(&r, &sh);
	if (e && wrote)
		unlink(sheet_path); /* a later failure takes the sheet back: all or nothing */
	if (!e && !s->o.quiet) {
		int w, h;
		nb_sheet_layout(&sh, 0, &w, &h, NULL, NULL, NULL);
		fprintf(stderr, "nimbus: %d cells of %dx%d in %.2f s; wrote %s (%dx%d)\n",
			r.n_cells, s->cell_w, s->cell_h, total, sheet_path, w, h);
	}
	for (int i = 0; r.cells && i < r.n_cells; i++) {
		free(r.cells[i].rgb[0]);
		free(r.cells[i].rgb[1]);
		nb_image_free(r.cells[i].keep);
	}
	free(r.cells);
	free(cells);
	free(t);
	nb_cli_streams_close(&r.st);
	return e;
}
