/* jpeg.h (internal): reading JPEG files (jpeg.c, libjpeg), for height fields and images. */
#ifndef NB_IO_JPEG_H
#define NB_IO_JPEG_H

#include "core/error.h"
#include "nimbus/image.h"

/* Reads the JPEG at path into *out as 8-bit file values over 255 (R = G = B and grey 1 for
 * a grey file), alpha 1, values NB_VALUES_SRGB, not gamma-decoded. On success the caller
 * owns *out (nb_image_free); on failure *out is NULL and err says why (NB_ERR_IO,
 * NB_ERR_FORMAT, NB_ERR_NOMEM). */
int nb_image_read_jpeg(const char *path, struct nb_image **out, struct nb_error *err);

#endif
