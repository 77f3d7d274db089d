/* heatmap.h (internal to src/cli/): false-colour pictures of a per-pixel error, with a colour
 * bar and its scale, drawn with cairo: what `nimbus compare --diff` and the HTML report show.
 *
 * The colours come from nimbus's own perceptually uniform map: its lightness in Oklab rises
 * linearly from 0.16 (near black) to 0.96 (pale yellow) while the hue turns from violet
 * through red and orange, so equal steps of error look like equal steps of colour and the
 * map reads the same in grey.
 */
#ifndef NB_CLI_HEATMAP_H
#define NB_CLI_HEATMAP_H

#include <cairo.h>

#include "nimbus/image.h"

/* The map's colour at t in [0, 1] (clamped) as 8-bit sRGB. */
void nb_heat_color(double t, unsigned char rgb[3]);

/* The error map (width x height floats, row by row) in false colour from 0 to `scale` (a
 * value at or above it is the hottest colour), a colour bar beside it labelled from 0 to
 * `scale` in `unit`, and `title` above the bar; written to `path` as an 8-bit PNG (atomic,
 * as every image nimbus writes). Returns NB_OK or an nb_status with err filled. */
int nb_heat_write(const float *map, int width, int height, double scale, const char *title,
		  const char *unit, const char *path, struct nb_error *err);

/* Writes an RGB24 cairo surface as an 8-bit PNG holding its pixel values unchanged, with
 * sRGB chunks (the library's writer: atomic). Returns NB_OK or a status with err filled. */
int nb_heat_write_surface(cairo_surface_t *surf, const char *path, struct nb_error *err);

/* Frees what drawing text left in cairo's and fontconfig's process-wide caches; call once,
 * after the last nb_heat_write, before the program ends (leak checkers then see nothing). */
void nb_heat_release_fonts(void);

/* The error map alone in false colour, as an image of file values (for the report's zoom). */
struct nb_image *nb_heat_image(const float *map, int width, int height, double scale);

#endif
