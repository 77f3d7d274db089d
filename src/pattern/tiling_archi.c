/* tiling_archi.c: POV-Ray 3.7's tilings 13, 14, 16, 17 and 19 to 24 in the x-z plane
 * (docs/povray-behaviour.md, "tiling"). Each one folds the point by the tiling's
 * translations, mirrors and rotations into a small fundamental region, then measures the
 * distance to the edges of the tile found there: with k kinds of tile, kind i takes the
 * band [i/k, (i+1)/k], its low end at the tile's middle and its high end on the edges.
 * Distances are kept in the units POV-Ray scales them by (the measure is 1 on an edge),
 * and the small constants that keep a band off its neighbour are POV-Ray's. */
#include <math.h>

#include "pattern/tiling_int.h"

#define R2 1.4142135623730950488016887242097  /* sqrt 2 */
#define R3 1.7320508075688772935274463415059  /* sqrt 3 */
#define H3 0.86602540378443864676372317075294 /* sqrt 3 / 2 */

/* v - p floor(v / p): v reduced into [0, p). */
static double wrap(double v, double p)
{
	return v - p * floor(v / p);
}

static double min2(double a, double b)
{
	return a < b ? a : b;
}

static double max2(double a, double b)
{
	return a > b ? a : b;
}

/* ---- 13, 14: squares ringed by trapezoids ----
 * In coordinates scaled by sqrt 2 and folded about the middle of each 4x4 period: a square
 * of half side 1 at the middle and, beyond each of its sides, a trapezoid of width 1 cut by
 * the diagonals through the corners of the period. The measure is 1 - 2 (distance to the
 * nearest edge), never below 0. */

/* The trapezoid beyond the square along the first axis (a the folded coordinate along it,
 * b across): its edges are a = 1, a = 2 and the diagonal a = b; `base` is added to both
 * measures before they are compared (POV-Ray's rounding). */
static double trapezoid(double a, double b, double base)
{
	return max2(base + fabs(1.5 - a) * 2.0, (base + 1.0) - R2 * fabs(a - b));
}

/* The folded coordinate along one axis and which half of the period it came from. */
static double fold_sqrt2(double v, int *low)
{
	double a = wrap(v * R2, 4.0) - 2.0;
	*low = a < 0;
	return fabs(a);
}

/* 13: the squares the first band, the trapezoids beyond them along z the second, those
 * along x the third. 14: five bands, the trapezoids by side (+x, -x, -z, +z), then the
 * squares a hair above 4/5. */
static double square_internal(double px, double pz, int five)
{
	int lowx, lowz;
	double a = fold_sqrt2(px, &lowx), b = fold_sqrt2(pz, &lowz);
	int ia = (int)a, ib = (int)b;
	int xside = lowx ? 1 : 0, zside = lowz ? 2 : 3;
	if (ia == 0 && ib == 0) {
		double m = max2(max2(a - 0.5, 0.0) * 2.0, max2(b - 0.5, 0.0) * 2.0);
		return five ? (4.000001 + m) / 5.0 : m / 3.0;
	}
	/* a or b is 2 only on the period's edge: POV-Ray's cell number ia + 2 ib then takes
	 * the z trapezoid's measure for (2, b < 1) and 0 for the others */
	if (ia > 1 || ib > 1) {
		if (ib != 0 || ia != 2)
			return 0.0;
		return five ? (trapezoid(b, a, 0.0) + zside) / 5.0 : trapezoid(b, a, 1.0) / 3.0;
	}
	if (ia == 1 && (ib == 0 || a > b))
		return five ? (trapezoid(a, b, 0.0) + xside) / 5.0 : trapezoid(a, b, 2.0) / 3.0;
	return five ? (trapezoid(b, a, 0.0) + zside) / 5.0 : trapezoid(b, a, 1.0) / 3.0;
}

/* ---- 16, 17: hexagons, squares and triangles (3.4.6.4) ----
 * Period 3 + sqrt 3 along x (from x = -0.5) and 2 (1 + sqrt 3) along z, each period two
 * copies of a (1.5 + sqrt 3 / 2) x (1 + sqrt 3) block, the second moved up by half a block;
 * each block mirrors about its middle lines into the quarter [0, 1 + sqrt 3 / 2]^2, whose
 * corner (sqrt 3 / 2, 0.5) is a hexagon's centre, with a square beside it and a triangle
 * between. The part of the quarter below the hexagon's slanted edge is turned by 60 degrees
 * about the quarter's far corner onto the square and triangle. 16 has three bands (squares,
 * triangles, hexagons); 17 six: squares unturned, turned one way and the other, then
 * triangles of the two orientations, then hexagons. */
static double hexa_square_triangle(double px, double pz, int six)
{
	const double bw = H3 + 1.5, bh = R3 + 1.0, q = 1.0 + H3;
	double x = wrap(px + 0.5, 3.0 + R3);
	double z = wrap(pz, 2.0 * (1.0 + R3));
	int mx = 0, mz = 0, turned = 0;
	if (x > bw) {
		x -= bw;
		z += z < bh ? H3 + 0.5 : -(H3 + 0.5);
	}
	if (z > bh)
		z -= bh;
	if (z > 0.5 + H3) {
		z = bh - z;
		mz = 1;
	}
	if (x > q) {
		x = R3 + 2.0 - x;
		mx = 1;
	}
	if (R3 * x + z < H3 + 2.0 && x < 0.5 + H3) {
		/* 60 degrees about (1 + sqrt 3 / 2, 0.5 + sqrt 3 / 2) */
		double dx = x - q, dz = z - (0.5 + H3);
		double rx = dx / 2.0 - dz * H3, rz = dz / 2.0 + dx * H3;
		x = rx + q;
		z = rz + (0.5 + H3);
		turned = 1;
		if (z < 0)
			z = -z;
		if (x > q) {
			x = R3 + 2.0 - x;
			mx ^= 1;
			mz ^= 1;
		}
	}
	if (!(R3 * x + z < H3 + 2.0) && !(z < 0.5)) {
		/* the hexagon: its three edge directions */
		double ax = fabs(x - H3), az = fabs(z - 0.5);
		double m = min2(2 * az * R3, (R3 * ax + az) * R3 - 1.5);
		if (six)
			return max2(6.0 - m, 5.000001) / 6.0;
		return max2(3.0 - m, 2.0000001) / 3.0;
	}
	if (!(z < 0.5))
		return 0.0;
	if (x > H3 + 0.5) {
		/* the square, centred at (1 + sqrt 3 / 2, 0.5) on the quarter's edge */
		double sx = x - (H3 + 0.5), sz = z - 0.5;
		double m = max2(max2(1.0 + sz * 2 * R3, 0.0), max2(1.0 - sx * 2 * R3, 0.0));
		if (six)
			return (m + turned * (1.000001 + (mx + mz) % 2)) / 6.0;
		return m / 3.0;
	}
	/* the triangle with its apex at (0.5 + sqrt 3 / 2, 0.5) */
	double tx = fabs(x - (H3 + 0.5));
	double m = max2(2.0 - tx * 2.0 * R3, (R3 * z + tx) * R3 + 0.5);
	if (six)
		return (((turned + mx) % 2 ? 2.0 : 3.0) + m) / 6.0;
	return m / 3.0;
}

/* ---- 19, 20: snub hexagonal (3.3.3.3.6), right- and left-handed ----
 * Rows of height 3 sqrt 3 / 2 (1.5 triangle rows), each shifted along x by half a unit
 * per row (to the right for 19, the left for 20); within a row a 7-unit period holds two
 * hexagons, moved onto one by three translations. What is not hexagon lies in the triangle
 * lattice of side 1 and is folded onto one triangle, whose orientation (up or down) is the
 * first or second band; hexagons are the third. */
static double snub_hexagonal(double px, double pz, int left)
{
	/* POV-Ray's row number: z over sqrt 3 / 2 truncated, over 3 truncated, one less
	 * below z = 0 */
	int row = (int)(pz / H3);
	row /= 3;
	if (pz < 0)
		row -= 1;
	double x = left ? px - row / 2.0 : px + row / 2.0;
	double z = wrap(pz, 3 * H3);
	x += 7.0;
	x = wrap(x, 7.0);
	if (left) {
		if (x > 2.0 && z < H3) {
			x -= 2.0;
			z += R3;
		}
		if (x > 4.5 && z < R3) {
			x -= 4.5;
			z += H3;
		}
		if (x > 2.5 && z > R3) {
			x -= 2.5;
			z -= H3;
		}
	} else {
		if (x > 4.5 && z > R3) {
			x -= 4.5;
			z -= H3;
		}
		if (x > 5.0 && z < H3) {
			x -= 5;
			z += R3;
		}
		if (x > 2.5 && z < R3) {
			x -= 2.5;
			z += H3;
		}
	}
	int down = 0, level = (int)(z / H3);
	if (level == 2) {
		level = 1;
		z = 2 * R3 - z;
		down = 1;
	}
	if (level == 0 || x > 2.0 || z + R3 * x < R3 || R3 * x - z > R3) {
		/* a triangle: fold onto the upward one on [0, 0.5] x [0, sqrt 3 / 2] */
		x = wrap(x, 1.0);
		z = wrap(z, R3);
		if (z > H3) {
			z = R3 - z;
			down ^= 1;
		}
		if (x > 0.5)
			x = 1.0 - x;
		if (x == 0.0 || z / x > R3) {
			z = H3 - z;
			x = x == 0.0 ? 0.5 : 0.5 - x;
			down ^= 1;
		}
		double m = max2(1.0 - z * 2 * R3, 1.0 - (R3 * x - z) * R3);
		return (down + m) / 3.0;
	}
	/* the hexagon centred at (1, sqrt 3) */
	z -= H3;
	if (x > 1.0)
		x = 2.0 - x;
	double m = min2(2 + 2 * (z * R3), 2 + 2 * (R3 * x + z - H3) * H3);
	return max2(5.0 - m, 2.000001) / 3.0;
}

/* ---- 21: snub square (3.3.4.3.4) ----
 * Period 1 + sqrt 3 on both axes, folded about its middle lines (each mirror changing the
 * squares' tilt), then the quarter turned about its centre onto the corner piece: a square
 * and a triangle. Triangles take six bands' first four (by their orientation), squares the
 * fifth and sixth (by tilt). */
static double snub_square(double px, double pz)
{
	const double p = 1.0 + R3, half = 0.5 + H3;
	double x = wrap(px, p), z = wrap(pz, p);
	int tilt = 0, flipx = 0, orient = 0;
	if (z > half) {
		z = p - z;
		tilt ^= 1;
	}
	if (x > half) {
		x = p - x;
		tilt ^= 1;
		flipx = 1;
	}
	int xf = 2.0 * x + (R3 - 1.0) * 2.0 * z / (R3 + 1.0) > R3;
	int zf = 2.0 * z * R3 + (R3 - 3.0) * 2.0 * x / (R3 + 1.0) > R3;
	double t;
	switch (xf + 2 * zf) {
	case 0:
		orient = 2 * flipx;
		break;
	case 1: /* a quarter turn one way */
		orient = flipx ? 1 + 2 * tilt : 3 - 2 * tilt;
		t = x;
		x = z;
		z = H3 + 0.5 - t;
		break;
	case 2: /* and the other */
		orient = flipx ? 3 - 2 * tilt : 1 + 2 * tilt;
		t = z;
		z = x;
		x = H3 + 0.5 - t;
		break;
	default: /* a half turn */
		orient = flipx ? 0 : 2;
		x = H3 + 0.5 - x;
		z = H3 + 0.5 - z;
		break;
	}
	if (x == 0.0)
		z = 0.0;
	/* the square's edge through (0, sqrt 3 / 2) and (sqrt 3 / 2, 0) */
	double e = (z * 2 * R3) - R3 + x * 2;
	if (e < 0) {
		double m = min2(-1.5 / R3 * e, 2.0 * x * R3);
		return (orient + 1.0 - m) / 6.0;
	}
	e = min2(e * (1.5 / R3), 1.0);
	if (tilt)
		return min2(max2((-e + 6.0) / 6.0, 5.000001 / 6.0), 1.0);
	return max2(min2((-e + 5.0) / 6.0, 5.0 / 6.0), 4.000001 / 6.0);
}

/* ---- 22: dodecagons and triangles (3.12.12) ----
 * Period 2 + sqrt 3 along x and 3 + 2 sqrt 3 along z, its upper half the lower moved by
 * half a period along x; mirrored about the middle lines (the z mirror swaps the triangles'
 * orientation), and the part below the line x + sqrt 3 z = (1 + sqrt 3) / 2 turned by 60
 * degrees onto the rest. Triangles up and down are the first two bands, dodecagons the
 * third. */
static double dodeca_tri(double px, double pz)
{
	double x = wrap(px, 2.0 + R3), z = wrap(pz, 3.0 + 2.0 * R3);
	int down = 0;
	if (z > R3 + 1.5) {
		z -= R3 + 1.5;
		x += (x < 1.0 + H3 ? 1.0 : -1.0) * (1.0 + H3);
	}
	if (x > 1.0 + H3)
		x = 2.0 + R3 - x;
	if (z > 1.0 + H3) {
		z = 2.0 + R3 - z;
		down = 1;
	}
	double d2 = x - H3 - 0.5 + z * R3;
	if (d2 < 0.0) {
		double tx = x, tz = z;
		x = (1.0 + R3) / 4.0 + 0.5 * tx - H3 * tz;
		z = (3.0 + R3) / 4.0 - H3 * tx - 0.5 * tz;
		d2 = -d2;
	}
	double d3 = (z - H3 - 0.5 + x * R3) * R3;
	if (d3 < 0.0)
		return (max2(d3, -1.0) + (1 + down)) / 3.0;
	double m = min2(min2(min2(z * 3.0, d2 * R3), d3), x * 3.0);
	return (3.0000001 - min2(m, 1.0)) / 3.0;
}

/* ---- 23, 24: dodecagons, hexagons and squares (4.6.12) ----
 * Period 3 + sqrt 3 along x and 3 + 3 sqrt 3 along z, folded as in 22 (the turn about the
 * line x + sqrt 3 z = 1.5 + sqrt 3 / 2). 23: hexagons, squares, dodecagons in three bands;
 * 24: five, the squares split by tilt (the parity of the mirrors) and the dodecagons
 * last. */
static double dodeca_hex(double px, double pz, int five)
{
	double x = wrap(px, 3.0 + R3), z = wrap(pz, 3.0 + 3.0 * R3);
	int mx = 0, mz = 0;
	if (z > 1.5 * R3 + 1.5) {
		z -= 1.5 * R3 + 1.5;
		x += (x < 1.5 + H3 ? 1.0 : -1.0) * (1.5 + H3);
	}
	if (x > 1.5 + H3) {
		x = 3.0 + R3 - x;
		mx = 1;
	}
	if (z > 1.0 + R3) {
		z = 2.0 + 2.0 * R3 - z;
		mz = 1;
	}
	if (x - H3 - 1.5 + z * R3 < 0.0) {
		double tx = x, tz = z;
		x = (3.0 + R3) / 4.0 + 0.5 * tx - H3 * tz;
		z = (3.0 + 3.0 * R3) / 4.0 - H3 * tx - 0.5 * tz;
	}
	/* the dodecagon's edges near the fundamental region, signed inwards */
	double e2 = x - H3 - 2.5 + z * R3;
	double e1 = (z * 2.0) - R3;
	double e3 = z - 1.5 * R3 - 0.5 + x * R3;
	double e4 = (x - 0.5) * 2.0;
	double scale = five ? 5.0 : 3.0, v;
	if (e2 >= 0.0 && e1 >= 0.0 && e3 >= 0.0 && e4 >= 0.0) {
		double m = min2(min2(min2(min2(e1, e2), e3), e4), 1.0);
		v = (five ? 5.000001 : 3.000001) - m;
	} else {
		double e5 = 2 * z - 2 * R3 - 1.0;
		if (e5 >= 0) {
			v = 2.0 - min2(e5, -e4); /* the square above */
		} else {
			double e6 = R3 * x - z - H3 + 0.5, e7 = e6 - 2.0;
			if (e6 < 0 && !(e7 >= 0.0)) /* the hexagon on the left */
				v = 1.0 - min2(min2(min2(-e6, -e3), -e5), 1.0);
			else if (e6 >= 0 && e7 >= 0.0) /* the hexagon below */
				v = 1.0 - min2(min2(e7, -e1), 1.0);
			else { /* the slanted square */
				double m = min2(min2(e6, -e2), -e7);
				v = five ? (mz + mx) % 2 + 3.0 - m : 2.0 - m;
			}
		}
	}
	return v / scale;
}

double nb_tiling_archimedean(int n, double x, double z)
{
	switch (n) {
	case 13:
		return square_internal(x, z, 0);
	case 14:
		return square_internal(x, z, 1);
	case 16:
		return hexa_square_triangle(x, z, 0);
	case 17:
		return hexa_square_triangle(x, z, 1);
	case 19:
		return snub_hexagonal(x, z, 0);
	case 20:
		return snub_hexagonal(x, z, 1);
	case 21:
		return snub_square(x, z);
	case 22:
		return dodeca_tri(x, z);
	case 23:
		return dodeca_hex(x, z, 0);
	default:
		return dodeca_hex(x, z, 1);
	}
}
