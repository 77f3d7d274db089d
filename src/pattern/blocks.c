/* blocks.c: the block patterns POV-Ray 3.7 added beside checker, brick and hexagon: cubic
 * (6 blocks, one per face direction), square (4 blocks in a 2x2 unit square checkerboard of
 * the x-z plane) and triangular (6 blocks, equilateral triangles of side 1 in the x-z
 * plane). The value is the index of the block; docs/povray-behaviour.md, "Block patterns
 * cubic, square, triangular". */
#include <math.h>

#include "pattern/pattern_int.h"

#define SQRT3 1.7320508075688772935274463415059
#define SQRT3_2 0.86602540378443864676372317075294

/* The face of the cube around the origin that the ray from the origin through p leaves
 * through: +x 0, +y 1, +z 2, -x 3, -y 4, -z 5; on an edge the first in that order. */
static double cubic(nb_vec3 p)
{
	double ax = fabs(p.x), ay = fabs(p.y), az = fabs(p.z);
	if (p.x >= 0 && p.x >= ay && p.x >= az)
		return 0.0;
	if (p.y >= 0 && p.y >= ax && p.y >= az)
		return 1.0;
	if (p.z >= 0 && p.z >= ax && p.z >= ay)
		return 2.0;
	if (p.x < 0 && -p.x >= ay && -p.x >= az)
		return 3.0;
	if (p.y < 0 && -p.y >= ax && -p.y >= az)
		return 4.0;
	return 5.0;
}

/* Unit squares of the x-z plane: 0 where both cell indices are even, 1 for odd z only,
 * 3 for odd x only, 2 where both are odd. */
static double square(nb_vec3 p)
{
	int odd_x = ((int)floor(p.x)) & 1, odd_z = ((int)floor(p.z)) & 1;
	static const double block[2][2] = {{0.0, 1.0}, {3.0, 2.0}};
	return block[odd_x][odd_z];
}

/* The six triangles of side 1 around a vertex. The plane repeats in 3 by sqrt(3)
 * rectangles; the upper half of a rectangle mirrors the lower one (block 5 - b), and each
 * unit column of the lower half holds an upward triangle with its neighbours' halves.
 * Within a column the slopes of z/x and z/(1 - x) against sqrt(3) tell the triangles
 * apart: 0 inside the upward one, 1 right of it, 3 left of it; then the column shifts
 * the index by two per column (upward ones up, the others down). */
static double triangular(nb_vec3 p)
{
	double xs = p.x - 3.0 * floor(p.x / 3.0), zs = p.z - SQRT3 * floor(p.z / SQRT3);
	int col = (int)floor(xs), upper = zs >= SQRT3_2;
	xs -= col;
	if (upper)
		zs = SQRT3 - zs;
	double v = 1.0, k = 1.0 - xs;
	if (xs != 0.0 && k != 0.0) {
		int left = zs / xs < SQRT3, right = zs / k < SQRT3;
		/* both slopes steep can only happen at the apex itself: taken as block 0 */
		v = left && right ? 0.0 : right ? 1.0 : left ? 3.0 : 0.0;
	}
	if (((int)v) & 1)
		v = fmod(v + 2.0 * col, 6.0);
	else
		v = fmod(6.0 + v - 2.0 * col, 6.0);
	return upper ? 5.0 - v : v;
}

double nb_pattern_block(const struct nb_pattern *pat, nb_vec3 q)
{
	switch (pat->kind) {
	case NB_PAT_CUBIC:
		return cubic(q);
	case NB_PAT_SQUARE:
		return square(q);
	case NB_PAT_TRIANGULAR:
		return triangular(q);
	default:
		return 0.0;
	}
}
