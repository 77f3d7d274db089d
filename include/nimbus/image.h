/* image.h: float images and the files nimbus reads and writes (PNG, OpenEXR).
 *
 * An nb_image holds linear-light RGBA in single precision, row 0 at the top, plus an optional
 * depth channel (distance along the camera ray to the first hit, +inf where nothing was hit).
 * Writers always write to a temporary file beside the target and rename it on success, so a
 * failed write never leaves a partial file at `path`.
 *
 * Ownership: an image owns its arrays; every function that makes one (nb_image_new, the
 * readers, nb_render) gives it to the caller, who frees it with nb_image_free. Errors: the
 * readers and writers return NB_OK or fill err: NB_ERR_IO (a file that cannot be opened,
 * read, written or renamed, with its name and the system's reason), NB_ERR_FORMAT (a file
 * that is not a valid PNG or EXR), NB_ERR_INVALID (an argument out of range),
 * NB_ERR_UNSUPPORTED (EXR in a build without OpenEXR), NB_ERR_NOMEM. Thread safety: every
 * function is safe to call from several threads at once on different images.
 */
#ifndef NIMBUS_IMAGE_H
#define NIMBUS_IMAGE_H

#include <stddef.h>
#include "nimbus/nimbus.h"

#ifdef __cplusplus
extern "C" {
#endif

struct nb_image {
	int width;
	int height;
	float *rgba;  /* width*height*4 floats, RGBA interleaved, colour premultiplied by alpha
	                 (as POV-Ray's film and OpenEXR hold it); owned by the image */
	float *depth; /* width*height floats or NULL; owned by the image */
	/* Palette images (a PNG of colour type 3) keep their palette indices as well, because
	 * POV-Ray lets a scene give each palette entry its own filter and transmit (image_map's
	 * `filter N, f` and `transmit N, t`): `index` holds width*height entries, row 0 at the
	 * top, and `palette` n_palette RGBA file values (alpha from tRNS, 1 where it gives
	 * none), both owned by the image; rgba holds the expanded colours as for any image.
	 * NULL and 0 for other images. */
	unsigned char *index;
	float *palette;
	int n_palette;
	/* What the values are, as the readers found them in the file (nb_image_new makes
	 * NB_VALUES_LINEAR images with alpha: renders are that). */
	enum nb_values {
		NB_VALUES_LINEAR, /* linear light, colour premultiplied by alpha (renders, EXR) */
		NB_VALUES_SRGB,   /* file values under the sRGB curve, straight alpha: a PNG with
		                     an sRGB chunk, or with no gamma information at all */
		NB_VALUES_GAMMA,  /* file values under a power curve, straight alpha: a PNG with
		                     only a gAMA chunk; linear = value ^ decode_gamma */
		NB_VALUES_WORKING /* values meant as the scene's working-space values as they are,
		                     straight alpha (PPM, PGM: POV-Ray decodes them only when the
		                     scene gives `gamma`); linearised as if linear */
	} values;
	double decode_gamma; /* NB_VALUES_GAMMA: 100000 / the file's gAMA (2.2 for 45455) */
	int bits;            /* the file's bits per channel (PNG 1-16, EXR 16 half or 32 float);
	                        0 for images made in memory */
	int has_alpha;       /* the values include an alpha channel (PNG colour types 4 and 6 or
	                        a tRNS chunk, an EXR A channel, every image made in memory) */
	int grey;            /* 1: the file holds one grey channel (PNG colour type 0, grey JPEG,
	                        PGM), 2: grey and alpha (PNG colour type 4); R, G and B are then
	                        equal. 0 for colour files and images made in memory. */
};

/* Allocates a width x height image cleared to 0 (with a depth channel when with_depth, also
 * 0), NB_VALUES_LINEAR with alpha. Returns NULL when out of memory or when the size is not
 * positive. Free it with nb_image_free, which also takes NULL. */
NB_API struct nb_image *nb_image_new(int width, int height, int with_depth);
NB_API void nb_image_free(struct nb_image *img);

/* How working-space values become file values for integer formats, as POV-Ray 3.7 does it
 * (see docs: working value v is first decoded to linear light with `assumed_gamma`, then
 * encoded with the file gamma). */
enum nb_gamma_mode {
	NB_GAMMA_NONE = 0, /* pre-3.7 scene without assumed_gamma: values written unchanged */
	NB_GAMMA_POWER,    /* linear = v^assumed_gamma, file = linear^(1/file_gamma) */
	NB_GAMMA_SRGB      /* linear = v^assumed_gamma, file = sRGB transfer curve (the default) */
};

struct nb_encoding {
	enum nb_gamma_mode mode;
	double assumed_gamma; /* 1.0 for a linear working space */
	double file_gamma;    /* used by NB_GAMMA_POWER only */
};

/* The encoding a 3.7 scene gets by default: linear working space, sRGB file. A scene's own
 * is nb_scene_encoding (scene.h). */
NB_API struct nb_encoding nb_encoding_default(void);

/* Encodes one working-space channel value to [0,1] file space (clipped). Computed in single
 * precision, as POV-Ray does, so 16-bit codes match its files exactly. */
NB_API double nb_encoding_apply(const struct nb_encoding *enc, double v);

/* The samples nb_image_write_png would store, without writing a file: width*height pixels
 * row by row from the top, 3 channels (4 with_alpha), 8-bit bytes or 16-bit values in host
 * order for bits 16. */
NB_API void nb_image_encode(const struct nb_image *img, int bits, int with_alpha,
			    const struct nb_encoding *enc, void *out);

/* Writes `img` as PNG with 8 or 16 bits per channel, RGB or (with_alpha) RGBA, encoded with
 * `enc`, with gAMA/sRGB chunks as POV-Ray writes them. Integer rounding is to nearest.
 * With alpha the file holds rgb/alpha (alpha 0 taken as 1e-6) and alpha itself unencoded,
 * as POV-Ray's +UA; without alpha, rgb is written as it is (POV-Ray's -UA). */
NB_API int nb_image_write_png(const struct nb_image *img, const char *path, int bits,
			      int with_alpha, const struct nb_encoding *enc,
			      struct nb_error *err);

/* Writes `img` as OpenEXR, linear RGBA (+ Z when img->depth, always float), half
 * (use_float = 0) or float channels, ZIP compressed. Returns NB_ERR_UNSUPPORTED if built
 * without OpenEXR. */
NB_API int nb_image_write_exr(const struct nb_image *img, const char *path, int use_float,
			      struct nb_error *err);

/* Reads a PNG (any bit depth/colour type) into *out as file-space values in [0,1] (no
 * gamma decoding, straight alpha) with alpha 1 where the file has none; a palette PNG also
 * fills index, palette and n_palette. On success the caller owns *out (nb_image_free); on
 * failure *out is NULL. */
NB_API int nb_image_read_png(const char *path, struct nb_image **out, struct nb_error *err);

/* Reads an OpenEXR file's R, G, B, A (A = 1 if absent) and Z (if present, as the depth
 * channel) as the linear values the file holds, of any part type nimbus writes (scanline,
 * half or float). On success the caller owns *out (nb_image_free); on failure *out is NULL
 * (NB_ERR_UNSUPPORTED when built without OpenEXR). */
NB_API int nb_image_read_exr(const char *path, struct nb_image **out, struct nb_error *err);

/* Decodes an image's file values to linear light in place: the sRGB curve or the file's
 * power curve undone on R, G and B, which are then premultiplied by alpha, as renders and
 * EXR files hold them; values becomes NB_VALUES_LINEAR. Images already linear are left as
 * they are; a palette image's palette keeps its file values. */
NB_API void nb_image_linearize(struct nb_image *img);

/* Removes the temporary files that writes of `path` left behind when their process was
 * killed before renaming them into place (every writer here writes a hidden temporary
 * beside the target first). Only temporaries of processes that no longer run are removed,
 * so a write in progress elsewhere is safe. Returns how many files were removed. Never
 * touches `path` itself. */
NB_API int nb_image_remove_stale_temporaries(const char *path);

/* Writes by file extension (".png" or ".exr", case-insensitive). bits 0 means the default
 * (8 for PNG, half for EXR); for EXR 16 means half and 32 float, and with_alpha is ignored
 * (EXR always holds RGBA). */
NB_API int nb_image_write(const struct nb_image *img, const char *path, int bits, int with_alpha,
			  const struct nb_encoding *enc, struct nb_error *err);


#ifdef __cplusplus
}
#endif
#endif
