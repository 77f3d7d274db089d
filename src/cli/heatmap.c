/* heatmap.c: false-colour error maps with a labelled colour bar (heatmap.h), drawn with
 * cairo and written through the library's PNG writer. */
#include "cli/heatmap.h"

#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static int fail(struct nb_error *err, int status, const char *what)
{
	if (err) {
		nb_error_clear(err);
		err->status = status;
		snprintf(err->message, sizeof err->message, "%s", what);
	}
	return status;
}

/* The map's anchors in Oklab (L, a, b), evenly spaced in t: L rises by 0.2 between
 * neighbours; a and b turn the hue from violet through magenta and red to orange and yellow
 * at chromas the sRGB gamut holds at each lightness. */
static const double anchors[5][3] = {
	{0.16, 0.025, -0.075}, {0.36, 0.110, -0.120}, {0.56, 0.160, 0.020},
	{0.76, 0.075, 0.130},  {0.96, -0.015, 0.115},
};

static double srgb_encode(double v)
{
	v = v < 0 ? 0 : v > 1 ? 1 : v;
	return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
}

/* Oklab to linear sRGB (Ottosson 2020's matrices). */
static void oklab_to_rgb(const double lab[3], double rgb[3])
{
	double l = lab[0] + 0.3963377774 * lab[1] + 0.2158037573 * lab[2];
	double m = lab[0] - 0.1055613458 * lab[1] - 0.0638541728 * lab[2];
	double s = lab[0] - 0.0894841775 * lab[1] - 1.2914855480 * lab[2];
	l = l * l * l;
	m = m * m * m;
	s = s * s * s;
	rgb[0] = 4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s;
	rgb[1] = -1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s;
	rgb[2] = -0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s;
}

void nb_heat_color(double t, unsigned char out[3])
{
	t = isnan(t) ? 0 : t < 0 ? 0 : t > 1 ? 1 : t;
	double f = t * 4;
	int i = f >= 4 ? 3 : (int)f;
	double u = f - i, lab[3], rgb[3];
	for (int k = 0; k < 3; k++)
		lab[k] = anchors[i][k] + u * (anchors[i + 1][k] - anchors[i][k]);
	oklab_to_rgb(lab, rgb);
	for (int k = 0; k < 3; k++)
		out[k] = (unsigned char)lrint(255 * srgb_encode(rgb[k]));
}

void nb_heat_release_fonts(void)
{
	cairo_debug_reset_static_data();
	FcFini();
}

struct nb_image *nb_heat_image(const float *map, int width, int height, double scale)
{
	struct nb_image *img = nb_image_new(width, height, 0);
	if (!img)
		return NULL;
	img->values = NB_VALUES_SRGB;
	for (size_t i = 0; i < (size_t)width * height; i++) {
		unsigned char c[3];
		nb_heat_color(scale > 0 ? map[i] / scale : 0, c);
		for (int k = 0; k < 3; k++)
			img->rgba[4 * i + k] = c[k] / 255.0f;
		img->rgba[4 * i + 3] = 1.0f;
	}
	return img;
}

/* A tick value as short text: 0, 0.5, 12, 3.1e-05. */
static void tick_label(double v, char *buf, size_t n)
{
	snprintf(buf, n, "%.3g", v);
}

#define BAR_WIDTH 16
#define MARGIN 10
#define LABELS 64 /* room for the tick labels right of the bar */
#define MIN_BAR 100
#define FONT 11.0

int nb_heat_write(const float *map, int width, int height, double scale, const char *title,
		  const char *unit, const char *path, struct nb_error *err)
{
	const int bar_h = height - 2 * MARGIN > MIN_BAR ? height - 2 * MARGIN : MIN_BAR;
	const int W = width + 2 * MARGIN + BAR_WIDTH + LABELS;
	const int H = (height > bar_h + 2 * MARGIN ? height : bar_h + 2 * MARGIN) + 2 * MARGIN +
		      (int)FONT;
	cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
	cairo_t *cr = cairo_create(surf);
	if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
		cairo_destroy(cr);
		cairo_surface_destroy(surf);
		return fail(err, NB_ERR_NOMEM, "cannot draw the heat map (out of memory)");
	}
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);

	/* The map, pixel for pixel, under the title line. */
	cairo_surface_flush(surf);
	unsigned char *data = cairo_image_surface_get_data(surf);
	const int stride = cairo_image_surface_get_stride(surf);
	const int top = MARGIN + (int)FONT + MARGIN / 2;
	for (int y = 0; y < height; y++)
		for (int x = 0; x < width; x++) {
			unsigned char c[3];
			nb_heat_color(scale > 0 ? map[(size_t)y * width + x] / scale : 0, c);
			uint32_t *px = (uint32_t *)(data + (size_t)(top + y) * stride) + x;
			*px = (uint32_t)c[0] << 16 | (uint32_t)c[1] << 8 | c[2];
		}
	/* The colour bar, hottest at the top. */
	const int bx = width + MARGIN;
	for (int y = 0; y < bar_h; y++) {
		unsigned char c[3];
		nb_heat_color(1.0 - (double)y / (bar_h - 1), c);
		for (int x = 0; x < BAR_WIDTH; x++) {
			uint32_t *px = (uint32_t *)(data + (size_t)(top + y) * stride) + bx + x;
			*px = (uint32_t)c[0] << 16 | (uint32_t)c[1] << 8 | c[2];
		}
	}
	cairo_surface_mark_dirty(surf);
	cairo_set_source_rgb(cr, 0, 0, 0);
	cairo_set_line_width(cr, 1);
	cairo_rectangle(cr, bx - 0.5, top - 0.5, BAR_WIDTH + 1, bar_h + 1);
	cairo_stroke(cr);
	cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
			       CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, FONT);
	for (int k = 0; k <= 4; k++) {
		double y = top + (bar_h - 1) * (1.0 - k / 4.0);
		char label[32];
		tick_label(scale * k / 4.0, label, sizeof label);
		cairo_move_to(cr, bx + BAR_WIDTH, y + 0.5);
		cairo_line_to(cr, bx + BAR_WIDTH + 4, y + 0.5);
		cairo_stroke(cr);
		cairo_move_to(cr, bx + BAR_WIDTH + 6, y + FONT / 2 - 1);
		cairo_show_text(cr, label);
	}
	cairo_move_to(cr, MARGIN / 2, MARGIN + FONT - 2);
	char heading[256];
	snprintf(heading, sizeof heading, "%s%s%s", title, unit && *unit ? ", " : "",
		 unit ? unit : "");
	cairo_show_text(cr, heading);
	cairo_destroy(cr);
	cairo_surface_flush(surf);

	int st = nb_heat_write_surface(surf, path, err);
	cairo_surface_destroy(surf);
	return st;
}

int nb_heat_write_surface(cairo_surface_t *surf, const char *path, struct nb_error *err)
{
	cairo_surface_flush(surf);
	const int W = cairo_image_surface_get_width(surf), H = cairo_image_surface_get_height(surf);
	const unsigned char *data = cairo_image_surface_get_data(surf);
	const int stride = cairo_image_surface_get_stride(surf);
	/* Through the library's writer: its values are the file's (written unchanged). */
	struct nb_image *img = nb_image_new(W, H, 0);
	if (!img)
		return fail(err, NB_ERR_NOMEM, "out of memory for the picture");
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			uint32_t v = ((const uint32_t *)(data + (size_t)y * stride))[x];
			float *p = img->rgba + 4 * ((size_t)y * W + x);
			p[0] = (float)((v >> 16) & 255) / 255.0f;
			p[1] = (float)((v >> 8) & 255) / 255.0f;
			p[2] = (float)(v & 255) / 255.0f;
			p[3] = 1.0f;
		}
	struct nb_encoding unchanged = {NB_GAMMA_NONE, 1.0, 1.0};
	int st = nb_image_write_png(img, path, 8, 0, &unchanged, err);
	nb_image_free(img);
	return st;
}
