/* sheet.h (internal to src/cli/): a study sheet, the picture `nimbus study` writes: a grid of
 * small renders with a title, the varied values labelled on the axes, the render time under
 * each cell and, for pattern studies, a histogram of the cell's values. Drawn with cairo in
 * DejaVu Sans.
 *
 * Cell images are placed at whole pixels and never scaled, so the sheet holds each render's
 * 8-bit file values exactly (tests crop them out and compare them with `nimbus render`'s
 * file). nb_sheet_layout gives every position before anything is drawn.
 */
#ifndef NB_CLI_SHEET_H
#define NB_CLI_SHEET_H

#include "nimbus/nimbus.h"

#define NB_SHEET_BINS 32 /* histogram bins over [0, 1] */

struct nb_sheet_cell {
	const unsigned char *image[2]; /* 8-bit RGB, cell_w x cell_h, row 0 at the top; the
					  second is NULL unless images == 2 */
	double seconds;                /* render time (both images) */
	const double *histogram;       /* NB_SHEET_BINS shares summing to 1, or NULL */
	const char *caption;           /* shown under the cell (one --vary: its value) or NULL */
};

struct nb_sheet {
	const char *title;          /* first line, bold */
	const char *subtitle;       /* second line (what varies), may be NULL */
	const char *footer;         /* last line, small (version, sizes, total time), may be NULL */
	int cell_w, cell_h;         /* one image */
	int images;                 /* 1, or 2 side by side (pattern studies: slice and swatch) */
	const char *image_names[2]; /* small headings over the images of the first row when
				       images == 2 ("slice", "swatch"), or NULL */
	int rows, cols;
	/* Two --vary: the row values down the left side, the column values along the top, and
	 * each axis's name; NULL for one --vary (cells carry their caption instead). */
	const char *row_name, *col_name;
	const char *const *row_labels, *const *col_labels;
	const struct nb_sheet_cell *cells; /* rows*cols, row by row; n_cells may be fewer */
	int n_cells;
};

/* The sheet's size and where cell `i`'s first image starts (second at x + cell_w + gap, in
 * *x2). Any pointer may be NULL. */
void nb_sheet_layout(const struct nb_sheet *s, int i, int *width, int *height, int *x, int *y,
		     int *x2);

/* Draws the sheet and writes it to `path` as an 8-bit sRGB PNG (atomically: a complete file
 * or none). Returns NB_OK or a status with `err` filled. */
int nb_sheet_write(const struct nb_sheet *s, const char *path, struct nb_error *err);

#endif
