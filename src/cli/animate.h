/* animate.h (internal to src/cli/): the frames of `nimbus render`: which files to keep
 * (+C), how many frames to render at once, and their messages in frame order.
 *
 * Small frames render several at a time, each on fewer threads, because one small frame
 * cannot keep every core busy (docs/animation.md has the measurements). The pixels never
 * change with the split: renders are the same for any number of threads. Messages of a
 * frame rendered beside others are held and printed once the frames before it have
 * printed theirs, so the output reads as a serial run's.
 */
#ifndef NB_CLI_ANIMATE_H
#define NB_CLI_ANIMATE_H

#include "nimbus/render.h"

#include "cli/options.h"
#include "cli/render.h"

/* Frames with fewer pixels than this render several at once (docs/animation.md). */
#ifndef NB_CLI_SMALL_FRAME
#define NB_CLI_SMALL_FRAME (320 * 240)
#endif

/* How `frames` frames of `pixels` pixels share `threads` threads (> 0): *at_once frames at
 * a time with *per_frame threads each (*per_frame 0 = the render's own choice, all). */
void nb_cli_frame_split(int frames, long pixels, int threads, int *at_once, int *per_frame);

/* Whether `path` holds a complete image this run would write: it reads back as PNG
 * (exr = 0) or OpenEXR of `width` x `height`, `bits` per channel and, for PNG, an alpha
 * channel exactly when `alpha`. */
int nb_cli_frame_complete(const char *path, int exr, int bits, int alpha, int width, int height);

/* Renders the frames of `fr` to files named after `out` (nb_cli_frame_name; `out` itself
 * for a still), keeping complete ones under +C. Stops at the first frame that fails, as a
 * serial run would, and returns its exit status (0 when every frame is written). */
int nb_cli_animate(const struct nb_cli_options *o, const struct nb_render_options *ro,
		   struct nb_cli_streams *st, const struct nb_cli_frames *fr, const char *out,
		   int exr, int bits);

#endif
