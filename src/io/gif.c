/* gif.c: the palette indices of a GIF file's first image, decoded by giflib, for POV-Ray's
 * `gif` and `pot` height fields (a pot file is a GIF whose right half holds the low bytes
 * of 16-bit heights), and the same with the global colour map as the palette for image
 * maps (nb_image_read_gif). Interlaced images are refused, as POV-Ray refuses them. */
#include <errno.h>
#include <gif_lib.h>
#include <stdlib.h>
#include <string.h>

#include "io/gif.h"
#include "io/readers.h"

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

/* The global colour map as RGBA file values over 255, with alpha 0 for the transparent
 * index of the first image's graphic control extension (POV-Ray's gif.cpp, read). */
static int gif_palette(const char *path, struct nb_image *img, struct nb_error *err)
{
	int code = 0;
	GifFileType *gif = DGifOpenFileName(path, &code);
	if (!gif)
		return nb_error_set(err, NB_ERR_FORMAT, "cannot read GIF '%s': %s", path,
				    GifErrorString(code));
	int status = NB_OK;
	const ColorMapObject *map = gif->SColorMap;
	if (DGifSlurp(gif) != GIF_OK || !map || map->ColorCount < 1) {
		status = nb_error_set(err, NB_ERR_FORMAT, "'%s': error in GIF color map", path);
	} else if (!(img->palette = malloc((size_t)map->ColorCount * 4 * sizeof *img->palette))) {
		status = nb_error_set(err, NB_ERR_NOMEM, "out of memory reading '%s'", path);
	} else {
		img->n_palette = map->ColorCount;
		for (int i = 0; i < map->ColorCount; i++) {
			float *e = img->palette + 4 * i;
			e[0] = (float)map->Colors[i].Red / 255.0f;
			e[1] = (float)map->Colors[i].Green / 255.0f;
			e[2] = (float)map->Colors[i].Blue / 255.0f;
			e[3] = 1.0f;
		}
		GraphicsControlBlock gcb;
		if (DGifSavedExtensionToGCB(gif, 0, &gcb) == GIF_OK &&
		    gcb.TransparentColor >= 0 && gcb.TransparentColor < map->ColorCount) {
			img->palette[4 * gcb.TransparentColor + 3] = 0.0f;
			img->has_alpha = 1;
		}
	}
	DGifCloseFile(gif, &code);
	return status;
}

int nb_image_read_gif(const char *path, struct nb_image **out, struct nb_error *err)
{
	unsigned char *idx = NULL;
	int w = 0, h = 0;
	*out = NULL;
	int rc = nb_gif_read_indices(path, &w, &h, &idx, err);
	if (rc != NB_OK)
		return rc;
	struct nb_image *img = nb_image_new(w, h, 0);
	if (!img) {
		free(idx);
		return nb_error_set(err, NB_ERR_NOMEM, "out of memory reading '%s'", path);
	}
	img->index = idx;
	img->has_alpha = 0;
	if ((rc = gif_palette(path, img, err)) != NB_OK) {
		nb_image_free(img);
		return rc;
	}
	for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
		float *q = img->rgba + 4 * i;
		if (idx[i] < img->n_palette)
			memcpy(q, img->palette + 4 * idx[i], 4 * sizeof *q);
		else
			q[0] = q[1] = q[2] = 0.0f, q[3] = 1.0f;
	}
	img->values = NB_VALUES_SRGB;
	img->bits = 8;
	*out = img;
	return NB_OK;
}
