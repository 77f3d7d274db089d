/* jpeg.c: JPEG files read with libjpeg (Debian libjpeg62-turbo), with the library's default
 * decompression settings as POV-Ray 3.7 uses them (base/image/jpeg.cpp), into 8-bit
 * file values under the sRGB curve. */
#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jpeglib.h>

#include "io/jpeg.h"

struct failure {
	struct jpeg_error_mgr mgr;
	jmp_buf back;
	char message[JMSG_LENGTH_MAX];
};

static void fail(j_common_ptr c)
{
	struct failure *f = (struct failure *)c->err;
	c->err->format_message(c, f->message);
	longjmp(f->back, 1);
}

static void quiet(j_common_ptr c, int level)
{
	(void)c;
	(void)level;
}

/* Decodes into img (allocated here); returns 0 or -1 with f->message set. */
static int decode(FILE *fp, struct jpeg_decompress_struct *ci, struct failure *f,
		  struct nb_image *volatile *img, unsigned char *volatile *row)
{
	if (setjmp(f->back))
		return -1;
	jpeg_create_decompress(ci);
	jpeg_stdio_src(ci, fp);
	jpeg_read_header(ci, TRUE);
	if (ci->out_color_space != JCS_GRAYSCALE)
		ci->out_color_space = JCS_RGB;
	jpeg_start_decompress(ci);
	int w = (int)ci->output_width, h = (int)ci->output_height, n = ci->output_components;
	if (!(*img = nb_image_new(w, h, 0)) || !(*row = malloc((size_t)w * (size_t)n))) {
		snprintf(f->message, sizeof f->message, "out of memory for a %dx%d image", w, h);
		return -1;
	}
	while (ci->output_scanline < ci->output_height) {
		int y = (int)ci->output_scanline;
		JSAMPROW rows[1] = {*row};
		jpeg_read_scanlines(ci, rows, 1);
		float *px = (*img)->rgba + 4 * (size_t)y * (size_t)w;
		for (int x = 0; x < w; x++, px += 4) {
			const unsigned char *s = *row + (size_t)x * (size_t)n;
			px[0] = (float)s[0] / 255.0f;
			px[1] = (float)s[n == 3 ? 1 : 0] / 255.0f;
			px[2] = (float)s[n == 3 ? 2 : 0] / 255.0f;
			px[3] = 1.0f;
		}
	}
	(*img)->grey = n == 1;
	jpeg_finish_decompress(ci);
	return 0;
}

int nb_image_read_jpeg(const char *path, struct nb_image **out, struct nb_error *err)
{
	*out = NULL;
	FILE *fp = fopen(path, "rb");
	if (!fp)
		return nb_error_set(err, NB_ERR_IO, "cannot open '%s': %s", path, strerror(errno));
	struct jpeg_decompress_struct ci;
	struct failure f;
	struct nb_image *volatile img = NULL;
	unsigned char *volatile row = NULL;
	memset(&f, 0, sizeof f);
	ci.err = jpeg_std_error(&f.mgr);
	f.mgr.error_exit = fail;
	f.mgr.emit_message = quiet;
	int r = decode(fp, &ci, &f, &img, &row);
	jpeg_destroy_decompress(&ci);
	fclose(fp);
	free(row);
	if (r != 0) {
		nb_image_free(img);
		return nb_error_set(err, NB_ERR_FORMAT, "cannot read JPEG '%s': %s", path, f.message);
	}
	img->values = NB_VALUES_SRGB;
	img->bits = 8;
	img->has_alpha = 0;
	*out = img;
	return NB_OK;
}
