/* animate.c: the frames of `nimbus render`, kept, split over threads and printed in order
 * (animate.h). */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nimbus/image.h"
#include "nimbus/nimbus.h"
#include "nimbus/render.h"

#include "cli/animate.h"
#include "cli/options.h"
#include "cli/pool.h"
#include "cli/render.h"

void nb_cli_frame_split(int frames, long pixels, int threads, int *at_once, int *per_frame)
{
	*at_once = 1;
	*per_frame = 0;
	if (frames < 2 || pixels >= NB_CLI_SMALL_FRAME || threads < 2)
		return;
	*at_once = frames < threads ? frames : threads;
	*per_frame = threads / *at_once;
}

int nb_cli_frame_complete(const char *path, int exr, int bits, int alpha, int width, int height)
{
	if (access(path, R_OK) != 0)
		return 0;
	struct nb_image *img = NULL;
	struct nb_error err;
	int status = exr ? nb_image_read_exr(path, &img, &err) : nb_image_read_png(path, &img, &err);
	int ok = status == NB_OK && img->width == width && img->height == height &&
		 img->bits == bits && (exr || img->has_alpha == (alpha != 0));
	nb_image_free(img);
	return ok;
}

/* One frame to render, with what it printed while others were still printing. */
struct frame {
	int number;
	char name[1200];
	struct nb_cli_held held;
	int done;
};

struct run {
	const struct nb_cli_options *o;
	const struct nb_render_options *ro;
	struct nb_cli_streams *st;
	const struct nb_cli_frames *fr;
	int bits;
	struct frame *frames;
	int n;
	int at_once, per_frame;
	int next_print; /* the first frame whose messages are not yet out; under the lock */
	int failed_at;  /* the lowest frame that failed, INT_MAX if none; under the lock */
};

/* Prints, in frame order, the messages of every finished frame whose predecessors have
 * printed theirs, up to the first failed frame: what a serial run would have shown. */
static void print_ready(struct run *r)
{
	while (r->next_print < r->n && r->next_print <= r->failed_at &&
	       r->frames[r->next_print].done) {
		nb_cli_held_flush(&r->frames[r->next_print].held, r->st);
		r->next_print++;
	}
}

static int render_job(void *user, int i, struct nb_cli_pool *pool)
{
	struct run *r = user;
	struct frame *f = &r->frames[i];
	struct nb_render_options ro = *r->ro;
	struct nb_cli_streams st = *r->st;
	if (r->at_once > 1) {
		ro.threads = r->per_frame;
		st.held = &f->held;
	}
	int status = nb_cli_render_frame(r->o, &ro, &st, r->fr, f->number, f->name, r->bits);
	pthread_mutex_lock(&pool->lock);
	f->done = 1;
	if (status != 0 && i < r->failed_at)
		r->failed_at = i;
	print_ready(r);
	pthread_mutex_unlock(&pool->lock);
	return status;
}

/* Lists the frames to render into r->frames: all of them, or under +C those without a
 * complete file, after removing what killed runs left of their files. */
static int list_frames(struct run *r, const char *out, int exr)
{
	const struct nb_cli_frames *fr = r->fr;
	const struct nb_cli_options *o = r->o;
	int total = fr->last - fr->first + 1, kept = 0, stale = 0;
	r->frames = calloc((size_t)total, sizeof *r->frames);
	if (!r->frames) {
		nb_cli_emit(r->st, NB_CLI_STREAM_FATAL, "nimbus: out of memory\n");
		return NB_CLI_EXIT_FAILED;
	}
	for (int k = fr->first; k <= fr->last; k++) {
		struct frame *f = &r->frames[r->n];
		if (fr->animated)
			nb_cli_frame_name(out, k, fr->digits, f->name, sizeof f->name);
		else
			snprintf(f->name, sizeof f->name, "%s", out);
		f->number = k;
		if (o->continue_trace) {
			stale += nb_image_remove_stale_temporaries(f->name);
			if (nb_cli_frame_complete(f->name, exr, r->bits, o->alpha, r->ro->width,
						  r->ro->height)) {
				kept++;
				continue;
			}
		}
		r->n++;
	}
	if (o->continue_trace && !o->quiet)
		nb_cli_emit(r->st, NB_CLI_STREAM_RENDER,
			    "nimbus: continuing (+C): %d of %d frame%s already complete, kept; "
			    "%d to render%s\n",
			    kept, total, total == 1 ? "" : "s", r->n,
			    stale ? "; removed the temporary files of a killed run" : "");
	return 0;
}

int nb_cli_animate(const struct nb_cli_options *o, const struct nb_render_options *ro,
		   struct nb_cli_streams *st, const struct nb_cli_frames *fr, const char *out,
		   int exr, int bits)
{
	struct run r = { .o = o, .ro = ro, .st = st, .fr = fr, .bits = bits,
			 .failed_at = INT_MAX };
	int status = list_frames(&r, out, exr);
	if (status == 0) {
		int threads = ro->threads > 0 ? ro->threads : nb_cli_cores();
		nb_cli_frame_split(r.n, (long)ro->width * ro->height, threads, &r.at_once,
				   &r.per_frame);
		status = nb_cli_pool_run(r.n, r.at_once, render_job, &r);
	}
	for (int i = 0; i < r.n; i++)
		nb_cli_held_release(&r.frames[i].held);
	free(r.frames);
	return status;
}
