/* gif.h (internal): reading the palette indices of a GIF file (gif.c), which POV-Ray's
 * `gif` and `pot` height fields take as heights. */
#ifndef NB_IO_GIF_H
#define NB_IO_GIF_H

#include "core/error.h"

/* Reads the first image of the GIF file at path: *w by *h palette indices, row 0 the top,
 * in *indices (malloc'ed; the caller frees it). Interlaced images fail with NB_ERR_FORMAT,
 * as they do in POV-Ray. Returns NB_OK or a status with err filled. */
int nb_gif_read_indices(const char *path, int *w, int *h, unsigned char **indices,
			struct nb_error *err);

#endif
