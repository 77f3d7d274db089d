/* image_map.h: pictures mapped onto patterns' space, POV-Ray 3.7's image_map (pigments) and
 * bump_map (normals) sampling: planar, spherical, cylindrical and torus mappings, `once`,
 * interpolation, filter and transmit (imageutil.cpp's map_pos and its mappers).
 *
 * Included by the texture module (pigment.h, normal.h), the scene structures and the
 * grammar that fills them. Evaluation is thread-safe and allocation-free.
 */
#ifndef NB_TEXTURE_IMAGE_MAP_H
#define NB_TEXTURE_IMAGE_MAP_H

#include "math/vec.h"
#include "nimbus/image.h"

/* A picture for image_map, bump_map and image_pattern: the file's values as
 * nb_image_read_png returns them (straight alpha, not gamma-decoded; image_map colours are
 * decoded with the sRGB curve or `gamma`, bump_map heights are left undecoded, as POV-Ray
 * 3.7 does), plus what POV-Ray keeps about the file. */
struct nb_image_map {
	const struct nb_image *image;
	int map_type;          /* 0 planar (default), 1 spherical, 2 cylindrical, 5 torus */
	int once;
	int interpolate;       /* 0 none, 2 bilinear, 4 normalised distance */
	int use_alpha;         /* the file's alpha channel becomes transmit */
	float filter_all, transmit_all; /* `filter all f`, `transmit all t` */
	/* Palette images (image->index set): each entry's filter and transmit, two floats per
	 * entry. They start at 0 and 1 - the entry's alpha; `filter N, f` / `transmit N, t`
	 * set one entry and `filter all` / `transmit all` every entry, and a pixel takes its
	 * entry's pair in place of filter_all/transmit_all (POV-Ray 3.7, measured). NULL for
	 * other images. */
	float *palette_ft;
	float gamma;           /* 0 = the file's own / POV-Ray's default rule */
	/* image_map pigments of #version 3.7 scenes: the scene's assumed_gamma, to which the
	 * decoded colours are re-encoded (POV-Ray's working gamma); 0 for a linear working
	 * space and for bump maps, image patterns and older scenes, which take no gamma. */
	float working_gamma;
	/* A grey PNG of 8 bits or fewer, which POV-Ray stores as truncated 8-bit greys after
	 * transcoding (set by the parser; other grey files, JPEG and PGM, are not). */
	int grey_store8;
};

/* Colour of image map `im` at pattern-space point q (after the pigment's warps): POV-Ray's
 * planar (the unit square x, y in [0,1], y up), spherical, cylindrical and torus mappings,
 * `once`, interpolate 2 (bilinear) and 4 (normalised distance), `filter all`, `transmit
 * all`, alpha as transmit. Returns 0 where `once` leaves the point off the image; *out is
 * then clear (transmit 1), as POV-Ray returns it. The picture's file values are decoded
 * to linear here, by the sRGB curve or the image map's `gamma`, for a linear working
 * space. */
int nb_image_map_eval(const struct nb_image_map *im, nb_vec3 q, struct nb_color *out);

/* The two steps of nb_image_map_eval, for bump maps: the pixel coordinates of q (x across,
 * y down from the top row, both wrapped onto the image; returns 0 off a `once` image), and
 * the decoded colour there with the map's interpolation. */
int nb_image_map_locate(const struct nb_image_map *im, nb_vec3 q, double *x, double *y);
struct nb_color nb_image_map_sample(const struct nb_image_map *im, double x, double y);
/* The palette index there (bump_map use_index), interpolated as the colour is and truncated
 * (POV-Ray's Interp); -1 for an image without a palette. */
int nb_image_map_sample_index(const struct nb_image_map *im, double x, double y);

#endif
