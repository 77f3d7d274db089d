/* test_tiling.c: the block patterns cubic, square and triangular (src/pattern/blocks.c) and
 * the tilings (src/pattern/tiling.c) on their geometry: which block a point falls in, the
 * periods, and the symmetries. Values against POV-Ray itself: tests/pov/pat_blocks.pov and
 * tests/pov/pat_tiling*.pov (tiling 13-27: pat_tiling3.pov and pat_tiling4.pov). */
#include <math.h>

#include "tap.h"
#include "pattern/pattern.h"
#include "pattern/pattern_int.h"

#define SQRT3 1.7320508075688772935274463415059
#define SQRT2_ 1.4142135623730950488016887242097

static double raw(enum nb_pattern_kind kind, double x, double y, double z)
{
	struct nb_pattern p;
	nb_pattern_init(&p, kind, 2);
	return nb_pattern_raw(&p, nb_v3(x, y, z));
}

static void check_cubic(void)
{
	static const struct { double x, y, z, v; } c[] = {
		{1, 0.2, -0.3, 0}, {0.1, 2, 0.5, 1}, {0.1, -0.2, 3, 2},
		{-1, 0.2, -0.3, 3}, {0.1, -2, 0.5, 4}, {0.1, -0.2, -3, 5},
		{1, 1, 1, 0}, {0, 0, 0, 0}, {-1, 1, 0.5, 1}, {-1, -1, -1, 3},
	};
	int bad = 0;
	for (size_t i = 0; i < sizeof c / sizeof c[0]; i++)
		bad += raw(NB_PAT_CUBIC, c[i].x, c[i].y, c[i].z) != c[i].v;
	tap_ok(bad == 0, "cubic: the six face directions, ties to the first (+x, +y, +z, -x, -y)");
	tap_ok(nb_pattern_blocks(NB_PAT_CUBIC) == 6 && nb_pattern_blocks(NB_PAT_SQUARE) == 4 &&
		       nb_pattern_blocks(NB_PAT_TRIANGULAR) == 6,
	       "cubic, square and triangular select from 6, 4 and 6 blocks");
}

static void check_square(void)
{
	tap_ok(raw(NB_PAT_SQUARE, 0.5, 7, 0.5) == 0 && raw(NB_PAT_SQUARE, 0.5, 7, 1.5) == 1 &&
		       raw(NB_PAT_SQUARE, 1.5, 7, 1.5) == 2 && raw(NB_PAT_SQUARE, 1.5, 7, 0.5) == 3,
	       "square: the four cells of the 2x2 block, y ignored");
	tap_ok(raw(NB_PAT_SQUARE, -0.5, 0, -0.5) == 2 && raw(NB_PAT_SQUARE, -1.5, 0, -0.5) == 1 &&
		       raw(NB_PAT_SQUARE, 2.0, 0, 0.0) == 0,
	       "square: negative cells and cell boundaries (floor)");
}

static void check_triangular(void)
{
	/* The six triangles around the vertex at the origin, by their centres (at distance
	 * 1/sqrt(3), angles 30 + 60k degrees): all six blocks, each once. */
	int seen[6] = {0}, bad = 0;
	for (int k = 0; k < 6; k++) {
		double a = (30.0 + 60.0 * k) * M_PI / 180.0, r = 1.0 / SQRT3;
		double v = raw(NB_PAT_TRIANGULAR, r * cos(a), 0, r * sin(a));
		if (v < 0 || v > 5 || v != floor(v))
			bad++;
		else
			seen[(int)v]++;
	}
	for (int k = 0; k < 6; k++)
		bad += seen[k] != 1;
	tap_ok(bad == 0, "triangular: the six triangles around a vertex are the six blocks");
	/* The pattern repeats every 3 along x and sqrt(3) along z. */
	bad = 0;
	for (int i = 0; i < 40; i++) {
		double x = 0.137 * i - 2.3, z = 0.091 * i - 1.7;
		double v = raw(NB_PAT_TRIANGULAR, x, 0, z);
		bad += raw(NB_PAT_TRIANGULAR, x + 3.0, 0, z) != v;
		bad += raw(NB_PAT_TRIANGULAR, x, 0, z + 2 * SQRT3) != v;
	}
	tap_ok(bad == 0, "triangular: periods 3 along x and sqrt(3) along z");
}

static double tiling(int n, double x, double z)
{
	struct nb_pattern p;
	nb_pattern_init(&p, NB_PAT_TILING, 2);
	p.u.tiling = n;
	return nb_pattern_raw(&p, nb_v3(x, 5.0, z));
}

static void check_tilings(void)
{
	tap_near(tiling(1, 0.5, 0.5), 0.0, 1e-15, "tiling 1: 0 at a square's centre");
	tap_near(tiling(1, 0.5, 1.0), 1.0, 1e-15, "tiling 1: 1 on its edge");
	tap_near(tiling(1, -0.25, 0.5), 0.5, 1e-15, "tiling 1: halfway out, on the negative side");
	tap_near(tiling(2, 0.5, SQRT3 / 2), 0.0, 1e-12, "tiling 2: 0 at a hexagon's centre");
	tap_near(tiling(2, 0.5, 0.0), 1.0, 1e-12, "tiling 2: 1 on its lower edge");
	tap_near(tiling(2, 2.0, 0.0), 0.0, 1e-12, "tiling 2: the next column's centre");
	tap_near(tiling(3, 0.5, SQRT3 / 6), 0.0, 1e-12, "tiling 3: 0 at an upward triangle's centre");
	tap_near(tiling(3, 1.0, SQRT3 / 3), 0.5, 1e-12, "tiling 3: 0.5 at a downward one's centre");
	tap_near(tiling(3, 0.5, 0.0), 0.5, 1e-12, "tiling 3: 0.5 on an upward triangle's edge");
	tap_near(tiling(4, 0.75, SQRT3 / 4), 0.0, 1e-12, "tiling 4: 0 at a rhombus's centre");
	tap_near(tiling(4, 0.5, 0.0), 1.0, 1e-12, "tiling 4: 1 on its edge");
	tap_near(tiling(5, 0.75, SQRT3 / 4), 0.0, 1e-12, "tiling 5: 0 at a first-band rhombus's centre");
	tap_near(tiling(5, 0.0, SQRT3 / 2), 1.0 / 3.0, 1e-12,
		 "tiling 5: 1/3 at the centre of the upright rhombus above the origin");
	tap_near(tiling(6, 0.5, 1.0), 0.5, 1e-12, "tiling 6: 0.5 on the centre line of a rectangle along z");
	tap_near(tiling(6, 2.0, 0.5), 0.0, 1e-12, "tiling 6: 0 on the centre line of one across");
	tap_near(tiling(7, (SQRT2_ + 1) / 2, (SQRT2_ + 1) / 2), 0.0, 1e-12, "tiling 7: 0 at a square's centre");
	tap_near(tiling(7, 0.0, 0.0), 0.500000000001, 1e-15, "tiling 7: an octagon's centre");
	tap_near(tiling(8, 0.5, 0.5), 2.0000001 / 3.0, 1e-12, "tiling 8: a square's flat middle");
	tap_near(tiling(8, 0.5, 1.0 + SQRT3 / 6), 0.0, 1e-12, "tiling 8: an upward triangle's centre");
	tap_near(tiling(9, 0.5, SQRT3 / 2), 2.0000001 / 3.0, 1e-12, "tiling 9: a hexagon's centre");
	tap_near(tiling(9, -0.5, SQRT3 / 6), 0.0, 1e-12, "tiling 9: an upward triangle's centre");
	tap_near(tiling(10, 1.0, 1.5), 0.0, 1e-12, "tiling 10: a shifted square's centre");
	tap_near(tiling(11, 1.5, 1.5), 0.0, 1e-12, "tiling 11: the middle square's centre");
	tap_near(tiling(11, 2.0, 0.5), 1.0 / 3.0, 1e-12, "tiling 11: a rectangle along x, middle");
	tap_near(tiling(12, 4.5, 4.5), 0.0, 1e-12, "tiling 12: the mirrored block's square");
	tap_near(tiling(15, 2.5, 1.5), 0.0, 1e-12, "tiling 15: a small square's centre");
	tap_near(tiling(15, 3.0, 3.0), 0.50000001, 1e-12, "tiling 15: a big square's centre");
	tap_near(tiling(18, 3.0, 0.5), 0.0, 1e-12, "tiling 18: a rectangle across, on its centre line");
	tap_near(tiling(18, 0.5, 1.0), 0.5, 1e-12, "tiling 18: a rectangle along z, centre line");
	/* every tiling: values in [0, 1] and the same after a period */
	static const struct { int n; double px, pz; } period[] = {
		{1, 1, 1}, {2, 3, SQRT3}, {3, 1, SQRT3}, {4, 1, SQRT3}, {5, 3, SQRT3}, {6, 4, 4},
		{7, SQRT2_ + 1, SQRT2_ + 1}, {8, 1, 2 + SQRT3}, {9, 2, 2 * SQRT3}, {10, 1, 2},
		{11, 3, 3}, {12, 6, 6}, {15, 5, 5}, {18, 4, 4},
	};
	int bad = 0;
	for (size_t k = 0; k < sizeof period / sizeof period[0]; k++)
		for (int i = 0; i < 50; i++) {
			double x = 0.1237 * i - 3.1, z = 0.0931 * i - 2.2, v = tiling(period[k].n, x, z);
			bad += !(v >= 0.0 && v <= 1.0);
			bad += fabs(tiling(period[k].n, x + 2 * period[k].px, z) - v) > 1e-9;
			bad += fabs(tiling(period[k].n, x, z + 2 * period[k].pz) - v) > 1e-9;
		}
	tap_ok(bad == 0, "tilings 1-12, 15, 18: values in [0, 1], periodic along x and z (%d bad)", bad);
	int all = 1;
	for (int n = 1; n <= 27; n++)
		all &= nb_pattern_tiling_supported(n);
	tap_ok(all && !nb_pattern_tiling_supported(0) && !nb_pattern_tiling_supported(28),
	       "tilings 1 to 27 supported");
}

/* 13, 14, 16, 17, 19-24 (tiling_archi.c): tile centres and the lattices of translations. */
static void check_archimedean(void)
{
	const double r = SQRT2_;
	tap_near(tiling(13, r, r), 0.0, 1e-12, "tiling 13: 0 at a square's centre");
	tap_near(tiling(13, 3.5 / r, r), 2.0 / 3.0, 1e-12, "tiling 13: a trapezoid beyond it along x");
	tap_near(tiling(13, r, 3.5 / r), 1.0 / 3.0, 1e-12, "tiling 13: and along z");
	tap_near(tiling(14, r, r), 4.000001 / 5.0, 1e-12, "tiling 14: a square's centre, last band");
	tap_near(tiling(14, 3.5 / r, r), 0.0, 1e-12, "tiling 14: the trapezoid on +x, first band");
	tap_near(tiling(14, 0.5 / r, r), 0.2, 1e-12, "tiling 14: on -x, second band");
	tap_near(tiling(14, r, 0.5 / r), 0.4, 1e-12, "tiling 14: on -z, third band");
	tap_near(tiling(14, r, 3.5 / r), 0.6, 1e-12, "tiling 14: on +z, fourth band");
	/* the translations of each: two lattice vectors */
	static const struct { int n; double ax, az, bx, bz; } lat[] = {
		{13, 2 * SQRT2_, 0, 0, 2 * SQRT2_}, {14, 2 * SQRT2_, 0, 0, 2 * SQRT2_},
		{16, 3 + SQRT3, 0, 0, 2 + 2 * SQRT3}, {17, 3 + SQRT3, 0, 0, 2 + 2 * SQRT3},
		{19, 7, 0, -0.5, 1.5 * SQRT3}, {20, 7, 0, 0.5, 1.5 * SQRT3},
		{21, 1 + SQRT3, 0, 0, 1 + SQRT3}, {22, 2 + SQRT3, 0, 0, 3 + 2 * SQRT3},
		{23, 3 + SQRT3, 0, 0, 3 + 3 * SQRT3}, {24, 3 + SQRT3, 0, 0, 3 + 3 * SQRT3},
	};
	int bad = 0;
	for (size_t k = 0; k < sizeof lat / sizeof lat[0]; k++)
		for (int i = 0; i < 60; i++) {
			double x = 0.1237 * i - 3.1, z = 0.0931 * i - 2.2;
			double v = tiling(lat[k].n, x, z);
			bad += !(v >= 0.0 && v <= 1.0);
			bad += fabs(tiling(lat[k].n, x + lat[k].ax, z + lat[k].az) - v) > 1e-9;
			bad += fabs(tiling(lat[k].n, x + 2 * lat[k].bx, z + 2 * lat[k].bz) - v) > 1e-9;
		}
	tap_ok(bad == 0, "tilings 13, 14, 16, 17, 19-24: values in [0, 1] and their translations (%d bad)",
	       bad);
	/* every band of each tiling occurs */
	static const struct { int n, bands; } nb[] = {
		{13, 3}, {14, 5}, {16, 3}, {17, 6}, {19, 3}, {20, 3}, {21, 6}, {22, 3}, {23, 3}, {24, 5},
		{25, 6}, {26, 2}, {27, 2},
	};
	bad = 0;
	for (size_t k = 0; k < sizeof nb / sizeof nb[0]; k++) {
		int seen[6] = {0};
		for (int i = 0; i < 200; i++)
			for (int j = 0; j < 200; j++) {
				int b = (int)(tiling(nb[k].n, -7.0 + 0.0713 * i, -6.0 + 0.0671 * j) * nb[k].bands);
				seen[b < nb[k].bands ? b : nb[k].bands - 1]++;
			}
		for (int b = 0; b < nb[k].bands; b++)
			bad += seen[b] == 0;
	}
	tap_ok(bad == 0, "tilings 13-27: every band is some tile's (%d missing)", bad);
}

/* 25-27 (penrose.c): centred on the origin with its tenfold symmetry. */
static void check_penrose(void)
{
	int bad = 0;
	for (int n = 25; n <= 27; n++) {
		bad += tiling(n, 0, 0) != 1.0;
		for (int i = 0; i < 80; i++) {
			double x = 0.2137 * i - 8.1, z = 0.1931 * i - 7.3, v = tiling(n, x, z);
			double c = cos(72 * M_PI / 180), s = sin(72 * M_PI / 180);
			bad += !(v >= 0.0 && v <= 1.0);
			bad += tiling(n, x, -z) != v;
			bad += fabs(tiling(n, x * c - z * s, z * c + x * s) - v) > 1e-9;
		}
	}
	tap_ok(bad == 0, "tilings 25-27: 1 at the origin, mirrored in z, five-fold turns (%d bad)", bad);
	/* P2: kites below one half, darts above (along x: a kite from the centre to 1, then
	 * kites to 2, a dart); P3 likewise thin and thick rhombs; P1: the centre pentagon */
	tap_ok(tiling(26, 0.2, 0.01) < 0.5 && tiling(26, 0.9, 0.01) < 0.5 &&
		       tiling(26, 2.5, 0.01) > 0.5,
	       "tiling 26: kites at the centre, a dart beyond");
	tap_ok(tiling(27, 0.5, 0.01) < 0.5 && tiling(27, 1.2, 0.01) > 0.5,
	       "tiling 27: thin rhombs at the centre, a thick one beyond");
	tap_ok(tiling(25, 0.05, 0.02) < 1.0 / 6.0, "tiling 25: a pentagon (first band) at the centre");
}

int main(void)
{
	check_tilings();
	check_archimedean();
	check_penrose();
	check_cubic();
	check_square();
	check_triangular();
	return tap_done();
}
