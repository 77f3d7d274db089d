/* sheet.c: drawing a study sheet with cairo (sheet.h).
 *
 * Text and lines are drawn first; the cells' pixels are then copied into the surface's
 * memory directly, so no blending or filtering touches them. The finished surface goes
 * through the library's PNG writer with its values unchanged (atomic, sRGB chunks).
 */
#include <cairo.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "nimbus/image.h"
#include "nimbus/nimbus.h"

#include "cli/heatmap.h"
#include "cli/sheet.h"

enum {
	MARGIN = 16,
	TITLE_SIZE = 17, /* font sizes in pixels */
	TEXT_SIZE = 12,
	SMALL_SIZE = 10,
	TITLE_LINE = 24, /* line heights */
	TEXT_LINE = 17,
	SMALL_LINE = 14,
	GAP_X = 14, /* between cells */
	GAP_Y = 10,
	GAP_IMAGES = 4, /* between a cell's two images */
	HIST_H = 26,    /* histogram strip */
	AXIS_W = 18     /* the rotated row-axis name */
};

static const double INK[3] = {0.13, 0.13, 0.14};
static const double PAPER[3] = {0.965, 0.96, 0.945};
static const double FAINT[3] = {0.45, 0.45, 0.47};

static int two_axes(const struct nb_sheet *s)
{
	return s->row_labels && s->col_labels;
}

static double text_width(cairo_t *cr, const char *text, double size, int bold)
{
	cairo_text_extents_t e;
	cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
			       bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, size);
	cairo_text_extents(cr, text, &e);
	return e.x_advance;
}

struct geometry {
	int width, height;
	int grid_x, grid_y; /* the first cell's top left */
	int block_w;        /* a cell's images side by side */
	int block_h;        /* images, caption line, histogram */
	int gutter;         /* row labels' width (two axes) */
	int text_lines;     /* under a cell: 1 (caption and time side by side) or 2 */
};

/* Every measure of the sheet; text widths need a cairo context (`cr`, any surface). */
static void measure(const struct nb_sheet *s, cairo_t *cr, struct geometry *g)
{
	int has_hist = 0;
	for (int i = 0; i < s->n_cells; i++)
		has_hist |= s->cells[i].histogram != NULL;
	g->block_w = s->images * s->cell_w + (s->images - 1) * GAP_IMAGES;
	g->text_lines = 1;
	double time_w = text_width(cr, "00.00 s", SMALL_SIZE, 0);
	for (int i = 0; i < s->n_cells; i++)
		if (s->cells[i].caption &&
		    text_width(cr, s->cells[i].caption, SMALL_SIZE, 0) + time_w + 6 > g->block_w)
			g->text_lines = 2; /* a narrow cell: the time goes under its caption */
	g->block_h = s->cell_h + g->text_lines * SMALL_LINE + (has_hist ? HIST_H + 2 : 0);
	int top = MARGIN + TITLE_LINE + (s->subtitle ? TEXT_LINE : 0) + 8;
	g->gutter = 0;
	if (two_axes(s)) {
		double w = 0;
		for (int r = 0; r < s->rows; r++)
			w = fmax(w, text_width(cr, s->row_labels[r], TEXT_SIZE, 0));
		g->gutter = AXIS_W + (int)ceil(w) + 10;
		top += 2 * TEXT_LINE;
	}
	g->grid_x = MARGIN + g->gutter;
	g->grid_y = top;
	int grid_w = s->cols * g->block_w + (s->cols - 1) * GAP_X;
	int grid_h = s->rows * g->block_h + (s->rows - 1) * GAP_Y;
	double need = fmax(text_width(cr, s->title, TITLE_SIZE, 1),
			   s->subtitle ? text_width(cr, s->subtitle, TEXT_SIZE, 0) : 0);
	if (s->footer)
		need = fmax(need, text_width(cr, s->footer, SMALL_SIZE, 0));
	g->width = (int)fmax(g->grid_x + grid_w + MARGIN, 2 * MARGIN + ceil(need));
	g->height = g->grid_y + grid_h + (s->footer ? 8 + SMALL_LINE : 0) + MARGIN;
}

static void cell_origin(const struct nb_sheet *s, const struct geometry *g, int i, int *x, int *y)
{
	int r = i / s->cols, c = i % s->cols;
	*x = g->grid_x + c * (g->block_w + GAP_X);
	*y = g->grid_y + r * (g->block_h + GAP_Y);
}

/* measure() on a scratch surface, for callers without a cairo context. */
static void geometry_of(const struct nb_sheet *s, struct geometry *g)
{
	cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
	cairo_t *cr = cairo_create(surf);
	measure(s, cr, g);
	cairo_destroy(cr);
	cairo_surface_destroy(surf);
}

void nb_sheet_layout(const struct nb_sheet *s, int i, int *width, int *height, int *x, int *y,
		     int *x2)
{
	struct geometry g;
	geometry_of(s, &g);
	int cx, cy;
	cell_origin(s, &g, i, &cx, &cy);
	if (width)
		*width = g.width;
	if (height)
		*height = g.height;
	if (x)
		*x = cx;
	if (y)
		*y = cy;
	if (x2)
		*x2 = cx + s->cell_w + GAP_IMAGES;
}

static void show(cairo_t *cr, double x, double y, const char *text, double size, int bold,
		 const double *rgb)
{
	cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
			       bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, size);
	cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
	cairo_move_to(cr, x, y);
	cairo_show_text(cr, text);
}

/* The bars of a histogram over [0, 1] in a box of w x HIST_H at (x, y), with 0 and 1
 * marked under the ends. Heights are the square root of each share, scaled so the tallest
 * bar fills the box: a background of one value would otherwise flatten every other bar. */
static void draw_histogram(cairo_t *cr, const double *h, int x, int y, int w)
{
	double top = 0;
	for (int b = 0; b < NB_SHEET_BINS; b++)
		top = fmax(top, sqrt(h[b]));
	int box_h = HIST_H - SMALL_SIZE;
	cairo_set_source_rgb(cr, 0.9, 0.895, 0.88);
	cairo_rectangle(cr, x, y, w, box_h);
	cairo_fill(cr);
	cairo_set_source_rgb(cr, 0.3, 0.32, 0.36);
	for (int b = 0; b < NB_SHEET_BINS && top > 0; b++) {
		double x0 = x + (double)w * b / NB_SHEET_BINS;
		double x1 = x + (double)w * (b + 1) / NB_SHEET_BINS;
		double bh = box_h * sqrt(h[b]) / top;
		if (h[b] > 0 && bh < 1)
			bh = 1; /* a value that occurs at all shows */
		cairo_rectangle(cr, x0, y + box_h - bh, x1 - x0 - 0.5, bh);
	}
	cairo_fill(cr);
	show(cr, x, y + HIST_H, "0", SMALL_SIZE - 1, 0, FAINT);
	show(cr, x + w - 6, y + HIST_H, "1", SMALL_SIZE - 1, 0, FAINT);
}

static void draw_text(const struct nb_sheet *s, cairo_t *cr, const struct geometry *g)
{
	cairo_set_source_rgb(cr, PAPER[0], PAPER[1], PAPER[2]);
	cairo_paint(cr);
	int y = MARGIN + TITLE_SIZE;
	show(cr, MARGIN, y, s->title, TITLE_SIZE, 1, INK);
	if (s->subtitle)
		show(cr, MARGIN, y + TEXT_LINE, s->subtitle, TEXT_SIZE, 0, FAINT);
	if (two_axes(s)) {
		int grid_w = s->cols * g->block_w + (s->cols - 1) * GAP_X;
		double nw = text_width(cr, s->col_name, TEXT_SIZE, 1);
		show(cr, g->grid_x + (grid_w - nw) / 2, g->grid_y - TEXT_LINE - 6, s->col_name,
		     TEXT_SIZE, 1, INK);
		for (int c = 0; c < s->cols; c++) {
			int x, cy;
			cell_origin(s, g, c, &x, &cy);
			double w = text_width(cr, s->col_labels[c], TEXT_SIZE, 0);
			show(cr, x + (g->block_w - w) / 2, g->grid_y - 6, s->col_labels[c],
			     TEXT_SIZE, 0, INK);
		}
		for (int r = 0; r < s->rows; r++) {
			int cx, cy;
			cell_origin(s, g, r * s->cols, &cx, &cy);
			double w = text_width(cr, s->row_labels[r], TEXT_SIZE, 0);
			show(cr, g->grid_x - 8 - w, cy + s->cell_h / 2 + TEXT_SIZE / 2 - 1,
			     s->row_labels[r], TEXT_SIZE, 0, INK);
		}
		int grid_h = s->rows * g->block_h + (s->rows - 1) * GAP_Y;
		double rw = text_width(cr, s->row_name, TEXT_SIZE, 1);
		cairo_save(cr);
		cairo_translate(cr, MARGIN + TEXT_SIZE, g->grid_y + (grid_h + rw) / 2);
		cairo_rotate(cr, -M_PI / 2);
		show(cr, 0, 0, s->row_name, TEXT_SIZE, 1, INK);
		cairo_restore(cr);
	}
	for (int i = 0; i < s->n_cells; i++) {
		const struct nb_sheet_cell *cell = &s->cells[i];
		int x, cy;
		cell_origin(s, g, i, &x, &cy);
		/* a hairline frame just outside the images */
		cairo_set_source_rgb(cr, 0.72, 0.72, 0.7);
		cairo_set_line_width(cr, 1);
		cairo_rectangle(cr, x - 0.5, cy - 0.5, g->block_w + 1, s->cell_h + 1);
		cairo_stroke(cr);
		int ty = cy + s->cell_h + SMALL_SIZE + 2;
		char t[32];
		snprintf(t, sizeof t, cell->seconds < 10 ? "%.2f s" : "%.1f s", cell->seconds);
		double tw = text_width(cr, t, SMALL_SIZE, 0);
		show(cr, x + g->block_w - tw, ty + (g->text_lines - 1) * SMALL_LINE, t, SMALL_SIZE, 0,
		     FAINT);
		if (cell->caption)
			show(cr, x, ty, cell->caption, SMALL_SIZE, 0, INK);
		if (cell->histogram)
			draw_histogram(cr, cell->histogram, x,
				       cy + s->cell_h + g->text_lines * SMALL_LINE + 2, g->block_w);
	}
	if (s->footer)
		show(cr, MARGIN, g->height - MARGIN, s->footer, SMALL_SIZE, 0, FAINT);
}

/* Copies the cells' bytes into the surface (RGB24: one 32-bit word per pixel). */
static void place_cells(const struct nb_sheet *s, const struct geometry *g, unsigned char *data,
			int stride)
{
	for (int i = 0; i < s->n_cells; i++) {
		int x, y;
		cell_origin(s, g, i, &x, &y);
		for (int k = 0; k < s->images; k++) {
			const unsigned char *src = s->cells[i].image[k];
			int x0 = x + k * (s->cell_w + GAP_IMAGES);
			for (int r = 0; src && r < s->cell_h; r++) {
				uint32_t *row = (uint32_t *)(data + (size_t)(y + r) * stride) + x0;
				const unsigned char *p = src + (size_t)r * s->cell_w * 3;
				for (int c = 0; c < s->cell_w; c++, p += 3)
					row[c] = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
			}
		}
	}
}

int nb_sheet_write(const struct nb_sheet *s, const char *path, struct nb_error *err)
{
	struct geometry g;
	geometry_of(s, &g);

	cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.width, g.height);
	cairo_t *cr = cairo_create(surf);
	if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
		cairo_destroy(cr);
		cairo_surface_destroy(surf);
		err->status = NB_ERR_NOMEM;
		snprintf(err->message, sizeof err->message, "cannot draw a %dx%d sheet", g.width,
			 g.height);
		return NB_ERR_NOMEM;
	}
	draw_text(s, cr, &g);
	cairo_destroy(cr);
	cairo_surface_flush(surf);
	place_cells(s, &g, cairo_image_surface_get_data(surf),
		    cairo_image_surface_get_stride(surf));
	cairo_surface_mark_dirty(surf);

	int st = nb_heat_write_surface(surf, path, err);
	cairo_surface_destroy(surf);
	return st;
}
