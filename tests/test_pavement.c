/* test_pavement.c: the pavement pattern (src/pattern/pavement.c, pavement_tri.c): every
 * arrangement cuts the plane into stones of number_of_tiles squares, triangles or
 * hexagons, and values at fixed points equal those POV-Ray 3.7 prints for the same
 * pattern (measured with `#debug` of a pigment function with a 0-to-1 grey colour map).
 * Whole images against POV-Ray: tests/pov/pat_pavement*.pov. */
#include <math.h>
#include <stdio.h>

#include "tap.h"
#include "pattern/pattern.h"
#include "pattern/pattern_int.h"

static void pavement(struct nb_pattern *p, int tiles, int n, int e, int i, int f)
{
	nb_pattern_init(p, NB_PAT_PAVEMENT, 2);
	p->u.pavement.sides = 4;
	p->u.pavement.tiles = tiles;
	p->u.pavement.pattern = n;
	p->u.pavement.exterior = e;
	p->u.pavement.interior = i;
	p->u.pavement.form = f;
}

#define SIDE 24

static int find(int *parent, int i)
{
	while (parent[i] != i)
		i = parent[i] = parent[parent[i]];
	return i;
}

/* Stones from the lines: a cell edge is a line when the value just inside it is above
 * 1/2 (form 3: no bends drawn). Every stone away from the region's border has `tiles`
 * cells. */
static int stones_ok(int tiles, int n)
{
	struct nb_pattern p;
	pavement(&p, tiles, n, 0, 0, 3);
	int parent[SIDE * SIDE], size[SIDE * SIDE];
	for (int i = 0; i < SIDE * SIDE; i++)
		parent[i] = i, size[i] = 0;
	for (int z = 0; z < SIDE; z++)
		for (int x = 0; x < SIDE; x++) {
			int c = z * SIDE + x;
			if (x + 1 < SIDE && nb_pattern_raw(&p, nb_v3(x + 0.98, 0, z + 0.5)) < 0.5)
				parent[find(parent, c)] = find(parent, c + 1);
			if (z + 1 < SIDE && nb_pattern_raw(&p, nb_v3(x + 0.5, 0, z + 0.98)) < 0.5)
				parent[find(parent, c)] = find(parent, c + SIDE);
		}
	for (int i = 0; i < SIDE * SIDE; i++)
		size[find(parent, i)]++;
	for (int z = 7; z < SIDE - 7; z++)
		for (int x = 7; x < SIDE - 7; x++)
			if (size[find(parent, z * SIDE + x)] != tiles)
				return 0;
	return 1;
}

static void check_stones(void)
{
	static const int count[6] = {1, 1, 2, 5, 12, 35};
	for (int t = 1; t <= 6; t++) {
		int bad = 0;
		for (int n = 1; n <= count[t - 1]; n++)
			bad += !stones_ok(t, n);
		tap_ok(bad == 0, "%d square(s): all %d patterns make stones of %d cells", t, count[t - 1], t);
	}
}

static void check_povray(void)
{
	static const double pts[4][2] = {{0.3, 0.7}, {-2.15, 3.9}, {4.61, -1.23}, {-3.7, -5.45}};
	/* tiles, pattern, exterior, interior, form, then POV-Ray's values at pts. */
	static const struct { int t, n, e, i, f; double v[4]; } c[] = {
		{1, 1, 0, 0, 0, {0.400000, 0.800000, 0.540000, 0.400000}},
		{2, 1, 1, 1, 1, {0.400000, 1.000000, 0.220000, 0.400000}},
		{3, 2, 2, 2, 2, {0.400000, 0.824829, 0.540000, 0.081665}},
		{4, 3, 0, 1, 2, {0.400000, 0.800000, 0.540000, 0.400000}},
		{4, 5, 2, 0, 1, {0.400000, 0.800000, 0.240000, 1.000000}},
		{5, 3, 1, 2, 0, {0.400000, 0.800000, 0.000000, 0.000000}},
		{5, 8, 2, 1, 3, {0.400000, 0.700000, 0.540000, 0.100000}},
		{5, 12, 0, 2, 2, {0.400000, 0.639445, 0.220000, 0.400000}},
		{6, 7, 2, 2, 1, {0.400000, 1.000000, 0.000000, 0.000000}},
		{6, 17, 1, 0, 2, {0.800000, 0.700000, 0.760000, 0.500000}},
		{6, 29, 2, 1, 0, {0.565685, 0.800000, 0.540000, 0.412311}},
		{6, 35, 1, 2, 2, {0.400000, 0.700000, 0.760000, 0.400000}},
	};
	int bad = 0;
	for (size_t k = 0; k < sizeof c / sizeof c[0]; k++) {
		struct nb_pattern p;
		pavement(&p, c[k].t, c[k].n, c[k].e, c[k].i, c[k].f);
		for (int j = 0; j < 4; j++) {
			double v = nb_pattern_raw(&p, nb_v3(pts[j][0], 0, pts[j][1]));
			if (fabs(v - c[k].v[j]) > 1e-6) {
				printf("# tiles %d pattern %d (%d %d %d) at %g %g: %.6f, povray %.6f\n",
					 c[k].t, c[k].n, c[k].e, c[k].i, c[k].f, pts[j][0], pts[j][1], v,
					 c[k].v[j]);
				bad++;
			}
		}
	}
	tap_ok(bad == 0, "values at fixed points equal povray's (12 pavements, all corner shapes)");
}

/* The triangle lattice of number_of_sides 3 and 6: triangle (t, r) lies in row r and
 * points up when t - r is even. The midpoint of the side it shares with (t + 1, r), and
 * for an up triangle of the side it shares with (t, r - 1), nudged off the vertices. */
#define H_TRI 0.86602540378443864676
#define TRI_W 48
#define TRI_H 24

static nb_vec3 right_side(int t, int r)
{
	return nb_v3(t / 2.0 + 0.75 + 1e-7, 0, (r + 0.5) * H_TRI);
}

/* Stones from the lines: a side is a line when the value at its midpoint is above 1/2.
 * Every stone away from the region's border has `per_stone` triangles. */
static int tri_stones_ok(int sides, int tiles, int n, int per_stone)
{
	struct nb_pattern p;
	nb_pattern_init(&p, NB_PAT_PAVEMENT, 2);
	p.u.pavement.sides = sides;
	p.u.pavement.tiles = tiles;
	p.u.pavement.pattern = n;
	static int parent[TRI_W * TRI_H], size[TRI_W * TRI_H];
	for (int i = 0; i < TRI_W * TRI_H; i++)
		parent[i] = i, size[i] = 0;
	for (int r = 0; r < TRI_H; r++)
		for (int t = 0; t < TRI_W; t++) {
			int c = r * TRI_W + t;
			if (t + 1 < TRI_W && nb_pattern_raw(&p, right_side(t, r)) < 0.5)
				parent[find(parent, c)] = find(parent, c + 1);
			if ((t - r) % 2 == 0 && r > 0 &&
			    nb_pattern_raw(&p, nb_v3(t / 2.0 + 0.5 + 1e-7, 0, r * H_TRI)) < 0.5)
				parent[find(parent, c)] = find(parent, c - TRI_W);
		}
	for (int i = 0; i < TRI_W * TRI_H; i++)
		size[find(parent, i)]++;
	for (int r = 8; r < TRI_H - 8; r++)
		for (int t = 14; t < TRI_W - 14; t++)
			if (size[find(parent, r * TRI_W + t)] != per_stone)
				return 0;
	return 1;
}

static void check_tri_stones(void)
{
	static const int iamonds[6] = {1, 1, 1, 3, 4, 12}, hexes[5] = {1, 1, 3, 7, 22};
	for (int t = 1; t <= 6; t++) {
		int bad = 0;
		for (int n = 1; n <= iamonds[t - 1]; n++)
			bad += !tri_stones_ok(3, t, n, t);
		tap_ok(bad == 0, "%d triangle(s): all %d patterns make stones of %d triangles", t,
		       iamonds[t - 1], t);
	}
	for (int t = 1; t <= 5; t++) {
		int bad = 0;
		for (int n = 1; n <= hexes[t - 1]; n++)
			bad += !tri_stones_ok(6, t, n, 6 * t);
		tap_ok(bad == 0, "%d hexagon(s): all %d patterns make stones of %d triangles", t,
		       hexes[t - 1], 6 * t);
	}
}

static void check_tri_povray(void)
{
	static const double pts[6][2] = {
		{0.3, 0.7}, {-2.15, 3.9}, {4.61, -1.23}, {-3.7, -5.45}, {1.37, 2.18}, {-0.62, -0.91}
	};
	/* sides, tiles, pattern, exterior, interior, form, then POV-Ray's values at pts. */
	static const struct { int s, t, n, e, i, f; double v[6]; } c[] = {
		{3, 1, 1, 0, 0, 0, {0.687564, 0.695002, 0.699578, 0.539677, 0.665871, 0.847668}},
		{3, 2, 1, 1, 1, 1, {1.000000, 0.790004, 0.959155, 0.660323, 0.291742, 1.000000}},
		{3, 3, 1, 2, 2, 2, {1.000000, 0.000000, 0.736761, 0.230951, 0.012636, 0.847668}},
		{3, 4, 2, 1, 0, 2, {0.687564, 0.695002, 0.736761, 0.230951, 0.677817, 0.716166}},
		{3, 4, 3, 2, 1, 1, {0.687564, 0.714215, 0.699578, 0.120646, 0.665871, 0.716166}},
		{3, 5, 2, 0, 2, 1, {0.687564, 0.000000, 0.699578, 0.120646, 0.000000, 0.847668}},
		{3, 5, 4, 1, 2, 2, {1.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.616589}},
		{3, 6, 3, 2, 0, 1, {1.000000, 0.790004, 0.000000, 0.703246, 0.000000, 0.563834}},
		{3, 6, 6, 1, 1, 2, {0.687564, 0.000000, 0.202240, 0.120646, 0.677817, 0.847668}},
		{3, 6, 8, 2, 2, 0, {1.000000, 0.695002, 0.699578, 0.120646, 0.000000, 0.616589}},
		{3, 6, 11, 0, 1, 1, {0.687564, 0.000000, 0.699578, 0.000000, 0.000000, 0.847668}},
		{3, 6, 12, 1, 2, 2, {0.830331, 0.000000, 0.736761, 0.230951, 0.012636, 0.000000}},
		{6, 1, 1, 0, 0, 1, {1.000000, 0.000000, 0.959155, 0.520646, 0.291742, 0.000000}},
		{6, 2, 1, 0, 1, 2, {0.830331, 0.000000, 0.736761, 0.120646, 0.012636, 0.000000}},
		{6, 3, 1, 0, 2, 1, {1.000000, 0.000000, 0.699578, 0.520646, 0.000000, 0.000000}},
		{6, 3, 3, 0, 0, 2, {0.830331, 0.000000, 0.736761, 0.230951, 0.012636, 0.000000}},
		{6, 4, 2, 0, 1, 1, {0.687564, 0.000000, 0.000000, 0.520646, 0.291742, 0.000000}},
		{6, 4, 4, 0, 2, 2, {0.830331, 0.000000, 0.699578, 0.000000, 0.012636, 0.000000}},
		{6, 4, 6, 0, 0, 1, {1.000000, 0.000000, 0.000000, 0.120646, 0.000000, 0.000000}},
		{6, 5, 1, 0, 1, 2, {0.830331, 0.000000, 0.699578, 0.000000, 0.000000, 0.000000}},
		{6, 5, 7, 0, 2, 1, {1.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000}},
		{6, 5, 12, 0, 0, 2, {0.687564, 0.000000, 0.000000, 0.120646, 0.000000, 0.000000}},
		{6, 5, 17, 0, 1, 1, {0.268653, 0.000000, 0.959155, 0.000000, 0.291742, 0.000000}},
		{6, 5, 22, 0, 2, 2, {0.687564, 0.000000, 0.736761, 0.120646, 0.012636, 0.000000}},
	};
	int bad = 0;
	for (size_t k = 0; k < sizeof c / sizeof c[0]; k++) {
		struct nb_pattern p;
		pavement(&p, c[k].t, c[k].n, c[k].e, c[k].i, c[k].f);
		p.u.pavement.sides = c[k].s;
		for (int j = 0; j < 6; j++) {
			double v = nb_pattern_raw(&p, nb_v3(pts[j][0], 0, pts[j][1]));
			if (fabs(v - c[k].v[j]) > 1e-6) {
				printf("# sides %d tiles %d pattern %d (%d %d %d) at %g %g: %.6f, povray %.6f\n",
				       c[k].s, c[k].t, c[k].n, c[k].e, c[k].i, c[k].f, pts[j][0],
				       pts[j][1], v, c[k].v[j]);
				bad++;
			}
		}
	}
	tap_ok(bad == 0, "values at fixed points equal povray's (12 polyiamond and 12 polyhex "
	       "pavements, all corner shapes)");
}

static void check_tri_modifiers(void)
{
	struct nb_pattern a, b;
	int same_ext = 1, same_mod = 1;
	for (int k = 0; k < 200; k++) {
		nb_vec3 q = nb_v3(-7.3 + 0.0731 * k, 0.5, 3.1 - 0.0417 * k);
		pavement(&a, 4, 5, 0, 1, 2);
		a.u.pavement.sides = 6;
		b = a;
		b.u.pavement.exterior = 2;
		same_ext &= nb_pattern_raw(&a, q) == nb_pattern_raw(&b, q);
		pavement(&a, 6, 4, 1, 2, 0);
		a.u.pavement.sides = 3;
		pavement(&b, 6, 4, 4, 5, 3);
		b.u.pavement.sides = 3;
		same_mod &= nb_pattern_raw(&a, q) == nb_pattern_raw(&b, q);
	}
	tap_ok(same_ext, "hexagons ignore exterior");
	tap_ok(same_mod, "triangles take exterior, interior and form modulo 3");
	/* nb_pattern_init leaves sides, tiles and pattern 0; the parser sets POV-Ray's
	 * defaults 3, 1, 1, and 0 evaluates as those. */
	nb_pattern_init(&a, NB_PAT_PAVEMENT, 2);
	tap_ok(nb_pattern_raw(&a, nb_v3(0.5, 0, 0.02)) > 0.8 &&
		       fabs(nb_pattern_raw(&a, nb_v3(0.5, 0, H_TRI / 3))) < 1e-12 &&
		       fabs(nb_pattern_raw(&a, nb_v3(1.0, 0, H_TRI * 2 / 3)) -
			    nb_pattern_raw(&a, nb_v3(0.5, 0, H_TRI * 1 / 3))) < 1e-12,
	       "the default pavement: single triangles, 1 on the sides, 0 at the centres");
}

static void check_edges(void)
{
	struct nb_pattern p;
	pavement(&p, 1, 1, 0, 0, 0);
	tap_ok(nb_pattern_raw(&p, nb_v3(0.5, 0, 0.5)) == 0 &&
		       nb_pattern_raw(&p, nb_v3(0.75, 3, 0.5)) == 0.5 &&
		       nb_pattern_raw(&p, nb_v3(-0.5, 0, -0.25)) == 0.5,
	       "single squares: 0 at the centre rising linearly to 1 on the edges, y ignored");
	pavement(&p, 6, 36, 0, 0, 0);
	struct nb_pattern q;
	pavement(&q, 6, 1, 0, 0, 0);
	tap_ok(nb_pattern_raw(&p, nb_v3(2.3, 0, 0.4)) == nb_pattern_raw(&q, nb_v3(2.3, 0, 0.4)),
	       "a pattern past the last one falls back to pattern 1 (POV-Ray refuses it)");
	tap_ok(nb_pattern_pavement_supported(3) && nb_pattern_pavement_supported(4) &&
		       nb_pattern_pavement_supported(6) && !nb_pattern_pavement_supported(5),
	       "number_of_sides 3, 4 and 6 are supported");
}

int main(void)
{
	check_stones();
	check_povray();
	check_edges();
	check_tri_stones();
	check_tri_povray();
	check_tri_modifiers();
	return tap_done();
}
