/* supersample.h (private to src/render/): camera samples and POV-Ray 3.7's anti-aliasing
 * over one tile (TraceTask's methods 0, 1 and 2).
 *
 * Every tile is computed from the scene and its own position only: method 1 traces the row
 * above and the column left of the tile afresh, as POV-Ray does, instead of reading the
 * neighbouring tiles. The image therefore never depends on the thread count or on the
 * order in which tiles finish.
 */
#ifndef NB_RENDER_SUPERSAMPLE_H
#define NB_RENDER_SUPERSAMPLE_H

#include <stdint.h>

#include "nimbus/image.h"
#include "nimbus/render.h"
#include "render/render_int.h"

struct nb_focal_blur;

/* A camera sample as POV-Ray's anti-aliasing handles it: working-space colour and the
 * transmittance (the fraction of the background seen), in float as POV-Ray keeps them. */
struct nb_rgbt {
	float r, g, b, t;
};

/* What tracing camera samples needs; read-only while rendering, shared by all workers. */
struct nb_view {
	const struct nb_scene *scene;
	/* Interiors containing the camera for perspective cameras (whose rays share their
	 * origin); NULL when each ray needs its own (orthographic). */
	const struct nb_interiors *camera_inside;
	int width, height;
	int method;           /* 0 (no anti-aliasing), 1 or 2 */
	int depth;            /* 1..9 */
	float threshold;      /* 0..1 */
	double jitter;        /* jitter amount, 0 = off (before POV-Ray's division per method) */
	float decode_gamma;   /* the scene's working gamma, undone before comparing (1 = none) */
	float encode_power;   /* 1 / Antialias_Gamma (1 = compare unencoded) */
	const struct nb_focal_blur *blur; /* focal blur's plan, NULL without blur */
};

/* Fills `v` from the options and the prepared scene (clipping values as POV-Ray does). */
void nb_view_init(struct nb_view *v, const struct nb_scene *scene,
		  const struct nb_render_options *opts, const struct nb_interiors *camera_inside);

/* Per-worker scratch memory, sized for tiles up to `tile_size` and the view's depth. */
struct nb_aa_scratch {
	struct nb_rgbt *pix;   /* (tile+2)^2 pixel or corner values, with the tile's frame */
	unsigned char *flag;   /* method 1: "already supersampled", same layout */
	struct nb_rgbt *sub;   /* method 2: (2^depth + 1)^2 sub-pixel samples */
	unsigned char *have;   /* method 2: which of `sub` are traced */
	int stride;            /* row length of pix/flag */
	int sub_size;          /* 2^depth */
	int64_t samples;       /* camera samples traced by this worker */
	int64_t supersampled;  /* pixels refined by this worker */
};

/* Returns NB_OK or NB_ERR_NOMEM. Release with nb_aa_scratch_release either way. */
int nb_aa_scratch_init(struct nb_aa_scratch *s, const struct nb_view *v, int tile_size);
void nb_aa_scratch_release(struct nb_aa_scratch *s);

/* Renders pixels [x0, x1) x [y0, y1) of `img` (RGB, alpha = 1 - transmittance, depth of
 * the pixel's first ray when img has a depth channel). */
void nb_aa_render_tile(const struct nb_view *v, struct nb_tracer *t, struct nb_aa_scratch *s,
		       struct nb_image *img, int x0, int y0, int x1, int y1);

/* POV-Ray's sub-pixel jitter at image position (x, y): two offsets in [-0.5, 0.5] from its
 * fixed 256-entry table, indexed through the noise hash. Exposed for tests. */
void nb_aa_jitter(double x, double y, double *jx, double *jy);

/* Entry i (0..255) of POV-Ray's jitter table, rebuilt from its bit pattern. For tests. */
float nb_aa_jitter_table(int i);

#endif
