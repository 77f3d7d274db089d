/* pavement.c: POV-Ray 3.7's `pavement` pattern in the x-z plane (docs/povray-behaviour.md,
 * "pavement"). The plane is cut into unit cells (squares for number_of_sides 4) and the
 * cells are grouped into paving stones of number_of_tiles cells each, one arrangement per
 * `pattern` value. The value is 0 inside a stone and rises to 1 on the lines between
 * stones; `exterior`, `interior` and `form` shape the corners (0 sharp, 1 bevelled,
 * 2 rounded).
 *
 * Each arrangement is periodic. It is written down as one period block of w x h cells
 * whose copies repeat every w cells along x and, for each h cells up z, shifted by `shift`
 * cells along x. A block is a picture, row by row from z = 0 up, one character per cell
 * saying which of the cell's own right and top edges lie between two stones:
 * '.' neither, '|' the right edge, '-' the top edge, '+' both. The pictures were measured
 * from POV-Ray's own output (docs/povray-behaviour.md says how) and are listed in
 * POV-Ray's order of `pattern`. */
#include <math.h>

#include "pattern/pattern_int.h"

struct arrangement {
	unsigned char w, h, shift;
	const char *walls;
};

/* The 56 polyomino pavements: 1, 1, 2, 5, 12 and 35 for 1 to 6 squares. */
static const struct arrangement squares[] = {
	/* 1 square */
	{1, 1, 0, "+"}, /* 1 */
	/* 2 squares */
	{1, 2, 0, "| +"}, /* 1 */
	/* 3 squares */
	{3, 1, 0, "--+"}, /* 1 */
	{3, 2, 0, "|-| -++"}, /* 2 */
	/* 4 squares */
	{4, 1, 0, "---+"}, /* 1 */
	{4, 2, 0, "|--| --++"}, /* 2 */
	{4, 1, 2, "-.++"}, /* 3 */
	{2, 2, 0, ".| -+"}, /* 4 */
	{2, 2, 1, "+. -+"}, /* 5 */
	/* 5 squares */
	{5, 1, 0, "----+"}, /* 1 */
	{5, 2, 0, "|---| ---++"}, /* 2 */
	{5, 2, 2, "+.|.. --+-+"}, /* 3 */
	{5, 1, 3, "--.++"}, /* 4 */
	{5, 1, 3, "-.++|"}, /* 5 */
	{10, 1, 9, "||--+--||+"}, /* 6 */
	{10, 1, 9, "+|-|-+-|-|"}, /* 7 */
	{10, 1, 7, ".-|+|+|--+"}, /* 8 */
	{5, 1, 4, "|--|+"}, /* 9 */
	{5, 2, 2, "|--|+ -.++|"}, /* 10 */
	{5, 2, 1, "+.-+. -+--+"}, /* 11 */
	{10, 1, 2, "-.+--+|+||"}, /* 12 */
	/* 6 squares */
	{6, 1, 0, "-----+"}, /* 1 */
	{6, 2, 0, ".---+| +----+"}, /* 2 */
	{6, 2, 0, "-.--+| ++----"}, /* 3 */
	{6, 2, 0, "--.-+| -++---"}, /* 4 */
	{6, 1, 1, "-+.--+"}, /* 5 */
	{6, 2, 0, "..-+.| -+---+"}, /* 6 */
	{6, 2, 0, "+.|-.. ---+-+"}, /* 7 */
	{6, 1, 1, "--+.-+"}, /* 8 */
	{3, 2, 0, "+.. --+"}, /* 9 */
	{3, 2, 0, "..| --+"}, /* 10 */
	{4, 3, 0, "|-.| .|-| --++"}, /* 11 */
	{6, 1, 5, "--|-|+"}, /* 12 */
	{4, 3, 0, "-.-| |+|+ ---+"}, /* 13 */
	{3, 4, 0, "-.+ ||- |-+ -+-"}, /* 14 */
	{3, 2, 1, "-.| |-+"}, /* 15 */
	{6, 1, 4, "|-.|-+"}, /* 16 */
	{6, 2, 5, "-.-+|+ |+--.+"}, /* 17 */
	{6, 2, 5, "|+---| .--+|+"}, /* 18 */
	{6, 1, 5, "|--||+"}, /* 19 */
	{6, 1, 1, "+.--+|"}, /* 20 */
	{6, 1, 1, "+|.--+"}, /* 21 */
	{4, 3, 0, ".--| +||+ -+--"}, /* 22 */
	{4, 3, 0, "|--| -.+| |+|+"}, /* 23 */
	{6, 2, 2, "-|--|+ |.-+-+"}, /* 24 */
	{2, 3, 0, "-| |- -+"}, /* 25 */
	{2, 3, 0, ".| -| +-"}, /* 26 */
	{2, 3, 0, ".+ |- -+"}, /* 27 */
	{6, 1, 5, "|--|-+"}, /* 28 */
	{6, 2, 2, "-|+|-+ |--+.-"}, /* 29 */
	{6, 2, 3, "+|-.+- --|+-|"}, /* 30 */
	{6, 2, 3, ".--+|+ +-.-+|"}, /* 31 */
	{6, 1, 2, "|+-.-+"}, /* 32 */
	{3, 4, 0, "--| .+| |-+ --+"}, /* 33 */
	{12, 1, 5, ".--+|+|+--.+"}, /* 34 */
	{4, 3, 2, "|--| .-+| +||+"}, /* 35 */
};
/* Where each number_of_tiles starts in squares[], and how many patterns it has. */
static const unsigned char square_first[6] = {0, 1, 2, 4, 9, 21};
static const unsigned char square_count[6] = {1, 1, 2, 5, 12, 35};

/* The edges and corners of a cell as the value formula needs them. A corner counts only
 * where both of its edges are open: then it is marked when the cell diagonally across
 * belongs to another stone, that is when a line between stones ends at the corner. */
enum {
	TOP = 1, RIGHT = 2, BOTTOM = 4, LEFT = 8,
	TOP_LEFT = 16, TOP_RIGHT = 32, BOTTOM_RIGHT = 64, BOTTOM_LEFT = 128
};

static long floor_div(long a, long b)
{
	long q = a / b;
	return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

/* Bit 1: the right edge of cell (x, z) is a line between stones; bit 2: its top edge. */
static int walls_at(const struct arrangement *a, long x, long z)
{
	long q = floor_div(z, a->h);
	long row = z - q * a->h;
	long col = x - (long)a->shift * q;
	col -= a->w * floor_div(col, a->w);
	switch (a->walls[row * (a->w + 1) + col]) {
	case '+': return 3;
	case '-': return 2;
	case '|': return 1;
	default: return 0;
	}
}

static int square_cell(const struct arrangement *a, long x, long z)
{
	int here = walls_at(a, x, z), left = walls_at(a, x - 1, z);
	int m = 0;
	if (here & 2) m |= TOP;
	if (here & 1) m |= RIGHT;
	if (walls_at(a, x, z - 1) & 2) m |= BOTTOM;
	if (left & 1) m |= LEFT;
	/* Across an open edge the neighbour is the same stone, so the diagonal cell is
	 * another stone exactly when the edge between it and that neighbour is a line. */
	if (!(m & (TOP | LEFT)) && (walls_at(a, x - 1, z + 1) & 1)) m |= TOP_LEFT;
	if (!(m & (TOP | RIGHT)) && (walls_at(a, x, z + 1) & 1)) m |= TOP_RIGHT;
	if (!(m & (BOTTOM | RIGHT)) && (walls_at(a, x, z - 1) & 1)) m |= BOTTOM_RIGHT;
	if (!(m & (BOTTOM | LEFT)) && (walls_at(a, x - 1, z - 1) & 1)) m |= BOTTOM_LEFT;
	return m;
}

static int has(int m, int bits)
{
	return (m & bits) == bits;
}

/* `form` on a cell where the stone turns a corner (two adjacent edges open, the other
 * two lines, and a line ending at the open corner): the whole cell is drawn as the bend
 * around that corner. Returns -1 on other cells. */
static double square_bend(int form, int m, double x, double z)
{
	int cx, cz; /* the open corner */
	if (has(m, TOP_LEFT | BOTTOM | RIGHT)) { cx = 0; cz = 1; }
	else if (has(m, TOP_RIGHT | BOTTOM | LEFT)) { cx = 1; cz = 1; }
	else if (has(m, BOTTOM_RIGHT | LEFT | TOP)) { cx = 1; cz = 0; }
	else if (has(m, BOTTOM_LEFT | TOP | RIGHT)) { cx = 0; cz = 0; }
	else return -1;
	/* u, v: twice the distances from the open corner along x and z. */
	double u = cx ? 2 - 2 * x : 2 * x, v = cz ? 2 - 2 * z : 2 * z;
	switch (form) {
	case 2: /* a quarter ring of radius 1/2 about the open corner */
		return fmin(fabs(sqrt(u * u + v * v) - 1.0), 1.0);
	case 1: /* a bevel across the bend */
		return fmin(fabs(u + v - 1.0), 1.0);
	default: /* sharp: the two far lines, and the lines meeting at the open corner */
		return fmax(fmax(u - 1, v - 1), fmin(1 - u, 1 - v));
	}
}

/* The value in a square cell with edges and corners m, at (x, z) within it. */
static double square_value(const struct nb_pattern *pat, int m, double x, double z)
{
	int form = pat->u.pavement.form % 4;
	int interior = pat->u.pavement.interior % 3, exterior = pat->u.pavement.exterior % 3;
	if (form < 3) {
		double b = square_bend(form, m, x, z);
		if (b >= 0)
			return b;
	}
	/* Lines: rising from 0 at the cell's centre line to 1 on the edge. */
	double v = 0;
	if (m & TOP) v = fmax(v, 2 * z - 1);
	if (m & RIGHT) v = fmax(v, 2 * x - 1);
	if (m & BOTTOM) v = fmax(v, 1 - 2 * z);
	if (m & LEFT) v = fmax(v, 1 - 2 * x);
	/* Inner corners, where a line ends at a corner of an open cell. */
	static const struct { int bit, cx, cz; } corner[4] = {
		{BOTTOM_RIGHT, 1, 0}, {BOTTOM_LEFT, 0, 0}, {TOP_LEFT, 0, 1}, {TOP_RIGHT, 1, 1}
	};
	for (int i = 0; i < 4; i++) {
		if (!(m & corner[i].bit))
			continue;
		double u = corner[i].cx ? 2 - 2 * x : 2 * x, w = corner[i].cz ? 2 - 2 * z : 2 * z;
		double c;
		if (interior == 2)
			c = 1.0 - sqrt(u * u + w * w);
		else if (interior == 1)
			c = 1.0 - (u + w);
		else
			c = fmin(1 - u, 1 - w);
		v = fmax(v, c);
	}
	/* Outer corners, where two lines of the cell meet. */
	double ex = 2 * x - 1, ez = 2 * z - 1;
	if (exterior == 2) {
		if ((has(m, RIGHT | BOTTOM) && ex >= 0 && ez <= 0) ||
		    (has(m, BOTTOM | LEFT) && ex <= 0 && ez <= 0) ||
		    (has(m, LEFT | TOP) && ex <= 0 && ez >= 0) ||
		    (has(m, TOP | RIGHT) && ex >= 0 && ez >= 0))
			v = fmax(v, fmin(sqrt(ex * ex + ez * ez), 1.0));
	} else if (exterior == 1) {
		if (has(m, RIGHT | BOTTOM)) v = fmax(v, fmin(2.0 - ((2 - 2 * x) + 2 * z), 1.0));
		if (has(m, BOTTOM | LEFT)) v = fmax(v, fmin(2.0 - (2 * x + 2 * z), 1.0));
		if (has(m, LEFT | TOP)) v = fmax(v, fmin(2.0 - (2 * x + (2 - 2 * z)), 1.0));
		if (has(m, TOP | RIGHT)) v = fmax(v, fmin(2.0 - ((2 - 2 * x) + (2 - 2 * z)), 1.0));
	}
	return v;
}

static const struct arrangement *square_arrangement(const struct nb_pattern *pat)
{
	int t = pat->u.pavement.tiles, n = pat->u.pavement.pattern;
	if (t < 1 || t > 6)
		t = 1;
	if (n < 1 || n > square_count[t - 1])
		n = 1;
	return &squares[square_first[t - 1] + n - 1];
}

static double square_pavement(const struct nb_pattern *pat, nb_vec3 q)
{
	double fx = floor(q.x), fz = floor(q.z);
	int m = square_cell(square_arrangement(pat), (long)fx, (long)fz);
	return square_value(pat, m, q.x - fx, q.z - fz);
}

int nb_pattern_pavement_supported(int sides)
{
	return sides == 3 || sides == 4 || sides == 6;
}

double nb_pattern_pavement(const struct nb_pattern *pat, nb_vec3 q)
{
	switch (pat->u.pavement.sides) {
	case 4:
		return square_pavement(pat, q);
	default: /* 3 and 6: pavement_tri.c */
		return nb_pattern_pavement_tri(pat, q);
	}
}
