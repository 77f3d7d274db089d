/* glyph.h (internal): one glyph of POV-Ray 3.7's `text` object, for the grammar that
 * reads a font (sdl/parse_text.c) and the shape code (glyph.c). The geometry questions
 * (intersect, inside, normal, bbox) are shape_int.h's.
 *
 * A glyph is its outline in the font's em square scaled to one unit (x right, y up),
 * extruded along +z from 0 to the object's depth. The outline is a list of segments
 * walked the way POV-Ray walks a TrueType contour: a straight line between two on-curve
 * points, or a quadratic Bezier from the end of the previous segment through an off-curve
 * control point to the next point (the midpoint of two off-curve points in a row).
 * Glyph data lives in the scene's arena, is read-only once built and is shared by every
 * object made from it. docs/povray-behaviour.md ("Text") says what is POV-Ray's.
 */
#ifndef NB_GLYPH_H
#define NB_GLYPH_H

/* A straight segment uses p0 -> p1; a curve p0 (start), p1 (control), p2 (end). */
struct nb_glyph_segment {
	int curve;
	double x0, y0, x1, y1, x2, y2;
};

struct nb_glyph {
	struct nb_glyph_segment *seg;
	int n_seg;
	/* The glyph's box in font units as POV-Ray keeps it (the glyf header widened by the
	 * points), and the font's units per em: the bounds are these over units_per_em. */
	double xmin, ymin, xmax, ymax;
	int units_per_em;
};

/* One contour as a TrueType font stores it: n points (em units) with their on-curve
 * flags. nb_glyph_add_contour appends its segments to g (seg must have room for n more:
 * a contour never gives more segments than points). */
void nb_glyph_add_contour(struct nb_glyph *g, const double *x, const double *y,
			  const unsigned char *on, int n);

/* POV-Ray's even-odd test of (x, y) (em units) against the glyph's outline. */
int nb_glyph_contains(const struct nb_glyph *g, double x, double y);

#endif
