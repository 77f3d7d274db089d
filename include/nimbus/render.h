/* render.h: rendering a loaded scene into a float image.
 *
 * The image is split into tiles that worker threads take from one queue. Every pixel's
 * value depends only on the scene, the options and the pixel, so the image is bit-identical
 * whatever the thread count.
 */
#ifndef NIMBUS_RENDER_H
#define NIMBUS_RENDER_H

#include <stdint.h>
#include "nimbus/nimbus.h"
#include "nimbus/image.h"
#include "nimbus/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Called from worker threads (serialised by the renderer) after each finished tile with the
 * count of finished pixels so far and the total. Must be cheap. */
typedef void (*nb_progress_fn)(void *user, int64_t done, int64_t total);

struct nb_render_options {
	int width, height; /* image size in pixels, >= 1 */
	int threads;       /* 0 = one per core */
	int tile_size;     /* edge of a square tile in pixels, 0 = default (32) */
	int alpha;         /* compute colours as POV-Ray does with +UA (alpha written): the
	                      background and see-through pixels then keep their filter part */
	nb_progress_fn progress; /* may be NULL */
	void *progress_user;
};

struct nb_render_stats {
	double seconds;       /* wall time of the render */
	int64_t pixels;
	int64_t rays;         /* camera, reflected, refracted and shadow rays */
	int threads;          /* threads actually used */
};

/* Largest accepted image edge and pixel count; larger requests fail with NB_ERR_INVALID. */
#define NB_MAX_IMAGE_EDGE 65536
#define NB_MAX_IMAGE_PIXELS (1LL << 28)

void nb_render_options_init(struct nb_render_options *opts);

/* Checks options without rendering (size limits, thread count). */
int nb_render_check(const struct nb_render_options *opts, struct nb_error *err);

/* Renders `scene` into a new image (*out, with depth). `stats` may be NULL. */
int nb_render(const struct nb_scene *scene, const struct nb_render_options *opts,
	      struct nb_image **out, struct nb_render_stats *stats, struct nb_error *err);

#ifdef __cplusplus
}
#endif
#endif
