/* tiling.c: POV-Ray 3.7's `tiling N` patterns in the x-z plane (docs/povray-behaviour.md,
 * "tiling"). Each tiling is written here from its geometry: the tile that holds the point
 * and how far the point is from that tile's edges. With one kind of tile the value is 0 at
 * the tile's centre (or centre line) and 1 on its edges; with k kinds the range is split
 * into k bands, kind i taking [i/k, (i+1)/k].
 *
 * nimbus has tilings 1 (squares), 2 (hexagons), 3 (triangles), 4 (lozenges), 5 (rhombi),
 * 6 (rectangles) and 7 (octagons and squares); nb_pattern_tiling_supported says which. */
#include <math.h>

#include "pattern/pattern_int.h"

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

int nb_pattern_tiling_supported(int n)
{
	return n >= 1 && n <= 7;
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
	default:
		return squares(q);
	}
}
