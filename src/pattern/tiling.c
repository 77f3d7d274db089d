/* tiling.c: POV-Ray 3.7's `tiling N` patterns in the x-z plane (docs/povray-behaviour.md,
 * "tiling"). Each tiling is written here from its geometry: the tile that holds the point
 * and how far the point is from that tile's edges. With one kind of tile the value is 0 at
 * the tile's centre (or centre line) and 1 on its edges; with k kinds the range is split
 * into k bands, kind i taking [i/k, (i+1)/k].
 *
 * This file has tilings 1 to 12, 15 and 18; tiling_archi.c the other periodic ones (13, 14,
 * 16, 17, 19 to 24) and penrose.c the Penrose tilings 25 to 27. */
#include <math.h>

#include "pattern/pattern_int.h"
#include "pattern/tiling_int.h"

#define SQRT2 1.4142135623730950488016887242097
#define SQRT3 1.7320508075688772935274463415059

/* v - p floor(v / p): v reduced into [0, p). */
static double wrap(double v, double p)
{
	return v - p * floor(v / p);
}

/* 1: unit squares with corners on the integers; the larger of the two axis distances from
 * the centre, over the half side. */
static double squares(nb_vec3 p)
{
	double fx = fabs(p.x) - floor(fabs(p.x)), fz = fabs(p.z) - floor(fabs(p.z));
	return fmax(2 * fabs(fx - 0.5), 2 * fabs(fz - 0.5));
}

/* 2: hexagons of side 1 with two edges parallel to x, centred at (0.5 + 1.5 i,
 * sqrt(3)/2 (i + 1) + sqrt(3) j): the nearest centre's hexagon, then the largest distance
 * along the three edge normals over the inner radius sqrt(3)/2. */
static double hexagons(nb_vec3 p)
{
	/* The centres form the lattice (0.5, sqrt(3)/2) + i (1.5, sqrt(3)/2) + j (0, sqrt(3)):
	 * the two candidate columns either side of the point, two rows in each. */
	double best = INFINITY, dx = 0, dz = 0;
	double ci = floor((p.x - 0.5) / 1.5);
	for (int di = 0; di <= 1; di++) {
		double i = ci + di, cx = 0.5 + 1.5 * i, base = SQRT3 / 2 * (i + 1);
		double cj = floor((p.z - base) / SQRT3);
		for (int dj = 0; dj <= 1; dj++) {
			double cz = base + SQRT3 * (cj + dj);
			double ex = p.x - cx, ez = p.z - cz, d = ex * ex + ez * ez;
			if (d < best) {
				best = d;
				dx = fabs(ex);
				dz = fabs(ez);
			}
		}
	}
	double v = fmax(dz, 0.5 * dz + SQRT3 / 2 * dx) / (SQRT3 / 2);
	return fmin(1.0, fmax(0.0, v));
}

/* The point in the triangle lattice of side 1 spanned by (1, 0) and (1/2, sqrt(3)/2):
 * fractional lattice coordinates s, t of its cell. */
static void lattice(nb_vec3 p, double *s, double *t)
{
	double tt = p.z / (SQRT3 / 2), ss = p.x - p.z / SQRT3;
	*s = ss - floor(ss);
	*t = tt - floor(tt);
}

/* 3: equilateral triangles of side 1 with edges along x and a vertex at the origin; the
 * upward ones (a horizontal edge below) are the first band, the downward ones the second.
 * Within a triangle, 1 minus the smallest barycentric coordinate times 3 (the distance to
 * the nearest edge over the inner radius). */
static double triangles(nb_vec3 p)
{
	double s, t;
	lattice(p, &s, &t);
	if (s + t < 1.0)
		return 0.5 * (1.0 - 3.0 * fmin(fmin(s, t), 1.0 - s - t));
	return 0.5 + 0.5 * (1.0 - 3.0 * fmin(fmin(1.0 - s, 1.0 - t), s + t - 1.0));
}

/* 4: 60-degree rhombi of side 1, the cells of the triangle lattice; 1 minus the distance
 * to the nearest edge over the inner radius sqrt(3)/4. */
static double lozenges(nb_vec3 p)
{
	double s, t;
	lattice(p, &s, &t);
	return fmax(fabs(2.0 * s - 1.0), fabs(2.0 * t - 1.0));
}

/* 5: the rhombi of 4 in three orientations, three to a hexagon (the "tumbling blocks"):
 * each rhombus is two triangles of the lattice of 3 joined across one edge. Which edge
 * goes by the triangle's cell (i, j) and k = (i - j) mod 3: upward triangles join across
 * their sloping 120-degree edge for k = 0 (the rhombi of tiling 4, first band), across
 * their bottom edge for k = 1 (rhombi upright along z, second band) and across their
 * 60-degree edge for k = 2 (third band); downward triangles take the partner's choice.
 * Within a rhombus, as in 4: 1 minus the distance to its nearest edge over sqrt(3)/4,
 * computed from the triangle's two barycentric coordinates of the edges kept. */
static double rhombi(nb_vec3 p)
{
	double ss = p.x - p.z / SQRT3, tt = p.z / (SQRT3 / 2);
	double fi = floor(ss), fj = floor(tt), s = ss - fi, t = tt - fj;
	int k = (int)fmod(fi - fj, 3.0);
	k = k < 0 ? k + 3 : k;
	double b1, b2; /* the barycentric coordinates of the two edges not shared */
	int band;
	if (s + t < 1.0) {
		/* upward: edges bottom (t), left (s), sloping (1 - s - t) */
		band = k == 0 ? 0 : k == 1 ? 1 : 2;
		b1 = k == 1 ? s : t;
		b2 = k == 2 ? 1.0 - s - t : k == 0 ? s : 1.0 - s - t;
	} else {
		/* downward: edges top (1 - t), right (1 - s), sloping (s + t - 1); its partner
		 * across the top is the upward triangle of cell (i, j + 1), k one more; across
		 * the right edge the one of cell (i + 1, j), k one less */
		band = k == 0 ? 0 : k == 2 ? 1 : 2;
		b1 = k == 2 ? 1.0 - s : 1.0 - t;
		b2 = k == 1 ? s + t - 1.0 : k == 0 ? 1.0 - s : s + t - 1.0;
	}
	double v = fmax(fabs(2.0 * b1 - 1.0), fabs(2.0 * b2 - 1.0));
	return fmin(1.0, fmax(0.0, (v + band) / 3.0));
}

/* 6: 2x1 rectangles in a 4x4 block, two across (first band) and two along z (second band)
 * in every row and column. Each unit cell of the block names its rectangle: whether it runs
 * along z, and its centre. */
static const struct { unsigned char along_z; float cx, cz; } rectangle_of[4][4] = {
	/* [z cell][x cell] */
	{{1, 0.5f, 1.0f}, {0, 2.0f, 0.5f}, {0, 2.0f, 0.5f}, {1, 3.5f, 0.0f}},
	{{1, 0.5f, 1.0f}, {1, 1.5f, 2.0f}, {0, 3.0f, 1.5f}, {0, 3.0f, 1.5f}},
	{{0, 0.0f, 2.5f}, {1, 1.5f, 2.0f}, {1, 2.5f, 3.0f}, {0, 4.0f, 2.5f}},
	{{0, 1.0f, 3.5f}, {0, 1.0f, 3.5f}, {1, 2.5f, 3.0f}, {1, 3.5f, 4.0f}},
};

static double rectangles(nb_vec3 p)
{
	double x = wrap(p.x, 4.0), z = wrap(p.z, 4.0);
	int ix = (int)x, iz = (int)z;
	ix = ix > 3 ? 3 : ix;
	iz = iz > 3 ? 3 : iz;
	double ex = x - rectangle_of[iz][ix].cx, ez = z - rectangle_of[iz][ix].cz;
	/* across the rectangle: the distance from its centre line over the half width; along
	 * it: the distance beyond the middle unit over the half unit */
	double across, along;
	if (rectangle_of[iz][ix].along_z) {
		across = 2 * fabs(ex);
		along = 2 * (fmax(fabs(ez), 0.5) - 0.5);
		return fabs(fmax(across, along) / 2.0 + 0.5);
	}
	across = 2 * fabs(ez);
	along = 2 * (fmax(fabs(ex), 0.5) - 0.5);
	return fabs(fmax(along, across) / 2.0);
}

/* 7: regular octagons of side 1 with squares between them (period 1 + sqrt(2) on both
 * axes, octagons centred on the period's corners, squares standing on a corner at its
 * centre). Squares take [0, 0.5): the L1 distance from their centre over sqrt(2); octagons
 * take (0.5, 1]: 1 minus the distance to the nearest edge (in world units, not scaled by
 * the inner radius), never below just above one half. */
static double octagons(nb_vec3 p)
{
	const double period = SQRT2 + 1.0, half = SQRT2 / 2 + 0.5;
	double x = fabs(wrap(p.x, period) - half), z = fabs(wrap(p.z, period) - half);
	if (z > x) {
		double t = x;
		x = z;
		z = t;
	}
	if (x + z < SQRT2 / 2)
		return (x + z) / SQRT2;
	double straight = 1.0 - z, slanted = (SQRT2 + SQRT2 / 2 - (x + z)) / SQRT2;
	return fmax(0.500000000001, fmax(straight, slanted));
}

/* The value of a point in a unit triangle (barycentric coordinates of the lattice cell,
 * b the smallest) of band `band` out of `bands`: 1 at the edges, 0 at the centre. */
static double triangle_band(double b, int band, int bands)
{
	return ((double)band + 1.0 - 3.0 * b) / (double)bands;
}

/* The smallest barycentric coordinate of the lattice point (s, t) in its triangle, and
 * whether that triangle points up. */
static double smallest_bary(double s, double t, int *up)
{
	*up = s + t < 1.0;
	if (*up)
		return fmin(fmin(s, t), 1.0 - s - t);
	return fmin(fmin(1.0 - s, 1.0 - t), s + t - 1.0);
}

/* 8: rows of unit squares and rows of triangles of side 1 (upward ones the first band,
 * downward ones the second), every other pair of rows shifted by half a square; the squares
 * are the third band. */
static double squares_triangles(nb_vec3 p)
{
	const double h = 1.0 + SQRT3 / 2;
	double x = p.x - floor(p.x), z = wrap(p.z, 2 * h);
	if (z > h) {
		z -= h;
		x = x > 0.5 ? x - 0.5 : x + 0.5;
	}
	if (z <= 1.0) {
		double d = fmin(fmin(x, 1.0 - x), fmin(z, 1.0 - z)) * (2 * SQRT3);
		/* POV-Ray's square values start a little above 1 at the edges */
		return (5.0000001 - fmin(2.0 + d, 3.0)) / 3.0;
	}
	z -= 1.0;
	double ss = x - z / SQRT3, tt = z / (SQRT3 / 2);
	int up;
	double b = smallest_bary(ss - floor(ss), tt - floor(tt), &up);
	return triangle_band(b, up ? 0 : 1, 3);
}

/* 9: hexagons and triangles of side 1 (the trihexagonal tiling). In the triangle lattice
 * with its origin moved to (0.5, sqrt(3)/2), the hexagons are centred on the vertices
 * (i, j) with i and j even, the six triangles around each; the triangles left over, upward
 * in cells with i and j odd (first band) and downward in cells with both even (second
 * band), are the tiling's triangles. Hexagons are the third band, by their distance to the
 * nearest edge (the barycentric coordinate of the centre in the sub-triangle). */
static double hexagons_triangles(nb_vec3 p)
{
	double px = p.x - 0.5, pz = p.z - SQRT3 / 2;
	double ss = px - pz / SQRT3, tt = pz / (SQRT3 / 2);
	double fi = floor(ss), fj = floor(tt), s = ss - fi, t = tt - fj;
	int oi = (int)fmod(fabs(fi), 2.0), oj = (int)fmod(fabs(fj), 2.0), up;
	double b = smallest_bary(s, t, &up);
	if (up && oi && oj)
		return triangle_band(b, 0, 3);
	if (!up && !oi && !oj)
		return triangle_band(b, 1, 3);
	/* the hexagon's centre is the triangle's vertex with both indices even; its
	 * barycentric coordinate is the one of the opposite edge */
	double bc;
	if (up)
		bc = !oi && !oj ? 1.0 - s - t : oi && !oj ? s : t;
	else
		bc = oi && !oj ? 1.0 - t : !oi && oj ? 1.0 - s : s + t - 1.0;
	return fmax(3.0 - 3.0 * bc, 2.0000001) / 3.0;
}

/* 10: unit squares in rows along x, every other row shifted by half a square. */
static double squares_offset(nb_vec3 p)
{
	double z = wrap(p.z, 2.0), x = p.x;
	if (z > 1.0) {
		x += 0.5;
		z -= 1.0;
	}
	x -= floor(x);
	return fmax(2 * fabs(x - 0.5), 2 * fabs(z - 0.5));
}

/* ---- tilings of unit cells: squares and 2x1 rectangles ---- */

/* How a tile measures distance from its centre (dx, dz): a unit square (1 at its edges);
 * a 2x1 rectangle along x or along z (across: over the half width; along: beyond the
 * middle unit, over the half unit); a 2x2 square (beyond the middle unit on both axes). */
enum cell_shape { UNIT, ALONG_X, ALONG_Z, DOUBLE };

struct cell {
	unsigned char shape, band;
	float cx, cz; /* the tile's centre in block coordinates */
};

static double cell_measure(int shape, double dx, double dz)
{
	double ax = fabs(dx), az = fabs(dz);
	switch (shape) {
	case ALONG_X:
		return fmax(2 * (fmax(ax, 0.5) - 0.5), 2 * az);
	case ALONG_Z:
		return fmax(2 * ax, 2 * (fmax(az, 0.5) - 0.5));
	case DOUBLE:
		return fmax(2 * (fmax(ax, 0.5) - 0.5), 2 * (fmax(az, 0.5) - 0.5));
	default:
		return fmax(2 * ax, 2 * az);
	}
}

/* 11 and 12 share one 3x3 block: a unit square in the middle (first band) and four 2x1
 * rectangles around it, those along x the second band, those along z the third; cells
 * indexed [z][x]. */
static const struct cell pinwheel[3][3] = {
	{{ALONG_Z, 2, 0.5f, 1.0f}, {ALONG_X, 1, 2.0f, 0.5f}, {ALONG_X, 1, 2.0f, 0.5f}},
	{{ALONG_Z, 2, 0.5f, 1.0f}, {UNIT, 0, 1.5f, 1.5f}, {ALONG_Z, 2, 2.5f, 2.0f}},
	{{ALONG_X, 1, 1.0f, 2.5f}, {ALONG_X, 1, 1.0f, 2.5f}, {ALONG_Z, 2, 2.5f, 2.0f}},
};

static double pinwheel_at(double x, double z)
{
	/* x or z is 3 only on the fold's far edge (12); POV-Ray's cell index x + 3z then
	 * names another cell, or beyond the block none (measured from its origin as a
	 * rectangle along z) */
	int k = (int)x + 3 * (int)z;
	if (k > 8)
		return (cell_measure(ALONG_Z, x - 0.5, z) + 2.0) / 3.0;
	const struct cell *c = &pinwheel[k / 3][k % 3];
	return (cell_measure(c->shape, x - c->cx, z - c->cz) + c->band) / 3.0;
}

/* 11: the pinwheel block repeated every 3 units. */
static double square_rectangles(nb_vec3 p)
{
	return pinwheel_at(wrap(p.x, 3.0), wrap(p.z, 3.0));
}

/* 12: the pinwheel block mirrored both ways about the centre of every 6x6 block, so the
 * rectangles turn one way in two quadrants and the other way in the others. */
static double rectangle_squares(nb_vec3 p)
{
	return pinwheel_at(fabs(wrap(p.x, 6.0) - 3.0), fabs(wrap(p.z, 6.0) - 3.0));
}

/* 15: unit squares and 2x2 squares in a 5x5 block; the small ones take [0, 0.5], the big
 * ones a hair above 0.5 to 1. Cells indexed [z][x]. */
static const struct cell double_squares[5][5] = {
	{{UNIT, 0, 0.5f, 0.5f}, {DOUBLE, 1, 2, 0}, {DOUBLE, 1, 2, 0}, {DOUBLE, 1, 4, 1},
	 {DOUBLE, 1, 4, 1}},
	{{DOUBLE, 1, 1, 2}, {DOUBLE, 1, 1, 2}, {UNIT, 0, 2.5f, 1.5f}, {DOUBLE, 1, 4, 1},
	 {DOUBLE, 1, 4, 1}},
	{{DOUBLE, 1, 1, 2}, {DOUBLE, 1, 1, 2}, {DOUBLE, 1, 3, 3}, {DOUBLE, 1, 3, 3},
	 {UNIT, 0, 4.5f, 2.5f}},
	{{DOUBLE, 1, 0, 4}, {UNIT, 0, 1.5f, 3.5f}, {DOUBLE, 1, 3, 3}, {DOUBLE, 1, 3, 3},
	 {DOUBLE, 1, 5, 4}},
	{{DOUBLE, 1, 0, 4}, {DOUBLE, 1, 2, 5}, {DOUBLE, 1, 2, 5}, {UNIT, 0, 3.5f, 4.5f},
	 {DOUBLE, 1, 5, 4}},
};

static double square_double(nb_vec3 p)
{
	double x = wrap(p.x, 5.0), z = wrap(p.z, 5.0);
	int ix = (int)x, iz = (int)z;
	ix = ix > 4 ? 4 : ix;
	iz = iz > 4 ? 4 : iz;
	const struct cell *c = &double_squares[iz][ix];
	double m = cell_measure(c->shape, x - c->cx, z - c->cz);
	return fabs(m / 2.0 + (c->band ? 0.50000001 : 0.0));
}

/* 18: pairs of 2x1 rectangles making 2x2 squares, the pairs along z (second band) and
 * across (first band) alternating in a 4x4 block. Cells indexed [z][x]. */
static const struct cell rectangle_pairs[4][4] = {
	{{ALONG_Z, 1, 0.5f, 1}, {ALONG_Z, 1, 1.5f, 1}, {ALONG_X, 0, 3, 0.5f}, {ALONG_X, 0, 3, 0.5f}},
	{{ALONG_Z, 1, 0.5f, 1}, {ALONG_Z, 1, 1.5f, 1}, {ALONG_X, 0, 3, 1.5f}, {ALONG_X, 0, 3, 1.5f}},
	{{ALONG_X, 0, 1, 2.5f}, {ALONG_X, 0, 1, 2.5f}, {ALONG_Z, 1, 2.5f, 3}, {ALONG_Z, 1, 3.5f, 3}},
	{{ALONG_X, 0, 1, 3.5f}, {ALONG_X, 0, 1, 3.5f}, {ALONG_Z, 1, 2.5f, 3}, {ALONG_Z, 1, 3.5f, 3}},
};

static double rectangle_pair(nb_vec3 p)
{
	double x = wrap(p.x, 4.0), z = wrap(p.z, 4.0);
	int ix = (int)x, iz = (int)z;
	ix = ix > 3 ? 3 : ix;
	iz = iz > 3 ? 3 : iz;
	const struct cell *c = &rectangle_pairs[iz][ix];
	return fabs((cell_measure(c->shape, x - c->cx, z - c->cz) + c->band) / 2.0);
}

int nb_pattern_tiling_supported(int n)
{
	return n >= 1 && n <= 27;
}

double nb_pattern_tiling(const struct nb_pattern *pat, nb_vec3 q)
{
	if (pat->kind != NB_PAT_TILING)
		return 0.0;
	switch (pat->u.tiling) {
	case 2:
		return hexagons(q);
	case 3:
		return triangles(q);
	case 4:
		return lozenges(q);
	case 5:
		return rhombi(q);
	case 6:
		return rectangles(q);
	case 7:
		return octagons(q);
	case 8:
		return squares_triangles(q);
	case 9:
		return hexagons_triangles(q);
	case 10:
		return squares_offset(q);
	case 11:
		return square_rectangles(q);
	case 12:
		return rectangle_squares(q);
	case 15:
		return square_double(q);
	case 18:
		return rectangle_pair(q);
	case 13:
	case 14:
	case 16:
	case 17:
	case 19:
	case 20:
	case 21:
	case 22:
	case 23:
	case 24:
		return nb_tiling_archimedean(pat->u.tiling, q.x, q.z);
	case 25:
	case 26:
	case 27:
		return nb_tiling_penrose(pat->u.tiling, q.x, q.z);
	default:
		return squares(q);
	}
}
