/* gif.c: the palette indices of a GIF file's first image, decoded by giflib, for POV-Ray's
 * `gif` and `pot` height fields (a pot file is a GIF whose right half holds the low bytes
 * of 16-bit heights). Interlaced images are refused, as POV-Ray refuses them; the palette
 * is not kept. */
#include <errno.h>
#include <gif_lib.h>
#include <stdlib.h>
#include <string.h>

#include "io/gif.h"

int nb_gif_read_indices(const char *path, int *w, int *h, unsigned char **indices,
			struct nb_error *err)
{
	int code = 0;
	*indices = NULL;
	GifFileType *gif = DGifOpenFileName(path, &code);
	if (!gif) {
		if (code == D_GIF_ERR_OPEN_FAILED)
			return nb_error_set(err, NB_ERR_IO, "cannot open '%s': %s", path,
					    strerror(errno));
		return nb_error_set(err, NB_ERR_FORMAT, "cannot read GIF '%s': %s", path,
				    GifErrorString(code));
	}
	int status = NB_OK;
	if (DGifSlurp(gif) != GIF_OK || gif->ImageCount < 1) {
		status = nb_error_set(err, NB_ERR_FORMAT, "cannot read GIF '%s': %s", path,
				      GifErrorString(gif->Error ? gif->Error : D_GIF_ERR_NO_IMAG_DSCR));
	} else {
		const SavedImage *im = &gif->SavedImages[0];
		size_t n = (size_t)im->ImageDesc.Width * (size_t)im->ImageDesc.Height;
		if (im->ImageDesc.Interlace) {
			status = nb_error_set(err, NB_ERR_FORMAT,
					      "interlaced GIF '%s' is not supported", path);
		} else if (n == 0 || !im->RasterBits) {
			status = nb_error_set(err, NB_ERR_FORMAT, "cannot read GIF '%s'", path);
		} else if (!(*indices = malloc(n))) {
			status = nb_error_set(err, NB_ERR_NOMEM, "out of memory reading '%s'", path);
		} else {
			memcpy(*indices, im->RasterBits, n);
			*w = im->ImageDesc.Width;
			*h = im->ImageDesc.Height;
		}
	}
	DGifCloseFile(gif, &code);
	return status;
}
