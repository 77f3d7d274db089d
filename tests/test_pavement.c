/* test_pavement.c: the pavement pattern (src/pattern/pavement.c): every arrangement of
 * number_of_sides 4 cuts the plane into stones of number_of_tiles squares, and values at
 * fixed points equal those POV-Ray 3.7 prints for the same pattern (measured with
 * `#debug` of a pigment function with a 0-to-1 grey colour map). Whole images against
 * POV-Ray: tests/pov/pat_pavement4*.pov. */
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
	tap_ok(nb_pattern_pavement_supported(4) && !nb_pattern_pavement_supported(5),
	       "number_of_sides 4 is supported");
}

int main(void)
{
	check_stones();
	check_povray();
	check_edges();
	return tap_done();
}
