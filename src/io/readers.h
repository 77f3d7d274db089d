/* readers.h (internal): the image formats nimbus reads for image_map, bump_map,
 * image_pattern and height_field besides PNG and EXR (nimbus/image.h), JPEG (jpeg.h) and
 * GIF indices (gif.h): Targa (tga.c), PPM and PGM (pnm.c), Radiance HDR (hdr.c) and GIF
 * pictures with their palette (gif.c), each decoded as POV-Ray 3.7's reader decodes it
 * (docs/povray-behaviour.md, "Image files and gamma").
 *
 * Every reader fills *out with an image the caller owns (nb_image_free), row 0 at the top,
 * straight alpha (1 where the file has none), file values not gamma-decoded; on failure *out
 * is NULL and err says why (NB_ERR_IO, NB_ERR_FORMAT, NB_ERR_NOMEM).
 */
#ifndef NB_IO_READERS_H
#define NB_IO_READERS_H

#include "core/error.h"
#include "nimbus/image.h"

/* Targa types 1, 2, 3 (colour-mapped, true-colour, grey) and their RLE forms 9, 10, 11, 8,
 * 15, 16, 24 and 32 bits per pixel, values over 255 as NB_VALUES_SRGB. A colour-mapped file
 * keeps its indices and map (index, palette, n_palette). A grey file is read as RGB (grey
 * stays 0), as POV-Ray stores it. */
int nb_image_read_tga(const char *path, struct nb_image **out, struct nb_error *err);

/* PPM (P3, P6) and PGM (P2, P5), maxval 1 to 65535, values v / maxval as
 * NB_VALUES_WORKING; bits 8 for maxval < 256, else 16; a PGM has grey 1. */
int nb_image_read_pnm(const char *path, struct nb_image **out, struct nb_error *err);

/* Radiance RGBE, flat or run-length scanlines, as linear values (m + 0.5) * 2^(e - 136)
 * (NB_VALUES_LINEAR, alpha 1, bits 32); the first scanline is the top row whatever the
 * resolution line's orientation says, as POV-Ray reads it. */
int nb_image_read_hdr(const char *path, struct nb_image **out, struct nb_error *err);

/* The first image of a GIF: its indices, the global colour map as the palette (alpha 0 for
 * a graphic control extension's transparent index), values NB_VALUES_SRGB. */
int nb_image_read_gif(const char *path, struct nb_image **out, struct nb_error *err);

/* An OpenEXR file as POV-Ray's reader (OpenEXR's RGBA interface) gives it: every value
 * rounded to half precision whatever the file holds, and colour divided by alpha where
 * alpha is not 0 (the file's colours are premultiplied). NB_VALUES_LINEAR, straight alpha. */
int nb_image_read_exr_rgba(const char *path, struct nb_image **out, struct nb_error *err);

/* x rounded to the nearest IEEE half-precision value (ties to even), +-inf beyond 65504. */
float nb_half_round(float x);

#endif
