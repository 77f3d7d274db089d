/* test_hfield.c: hfield.c and hfield_ray.c against analytic cases: a height field sampled
 * from a plane is hit where the plane is, with the plane's normal (smooth or not); a
 * single cell is split along the diagonal from (1, 0) to (0, 1); water_level hides what
 * is below it and is inside; the inside test; the block walk (`hierarchy`) finds the same
 * first hits as the plain grid walk and as a brute-force test of every triangle. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "scene/hfield.h"
#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_isect_stack st;
static struct nb_arena arena;

static struct nb_object field(int nx, int nz, const uint16_t *h, double water, int smooth)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_HFIELD;
	struct nb_hfield *hf = nb_hfield_new(&arena, nx, nz, h, water, smooth);
	if (!hf || nb_hfield_attach(&o, &arena, hf) != 0)
		abort();
	return o;
}

/* The nearest hit of o along r (as a top-level object sees it): its t, or -1. */
static double first(const struct nb_object *o, nb_vec3 from, nb_vec3 dir, int child, nb_vec3 *n)
{
	struct nb_ray r = {from, dir};
	st.n = 0;
	if (nb_object_intersect_flip(o, &r, INFINITY, child ? NB_FLIP_CHILD : 0, &st) <= 0)
		return -1;
	int best = 0;
	for (int i = 1; i < st.n; i++)
		if (st.v[i].t < st.v[best].t)
			best = i;
	if (n)
		*n = nb_object_normal(&st.v[best]);
	return st.v[best].t;
}

static uint64_t rng = 0x2545f4914f6cdd1dull;
static double rnd_in(double a, double b)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return a + (b - a) * (double)(rng >> 11) / 9007199254740992.0;
}

/* Heights 1000 + 300 x + 200 z on a 17 by 9 grid: the plane Y = (1000 + 4800 X + 1600 Z)
 * / 65536 in the unit cube. */
static void test_ramp(int smooth)
{
	uint16_t h[17 * 9];
	for (int z = 0; z < 9; z++)
		for (int x = 0; x < 17; x++)
			h[z * 17 + x] = (uint16_t)(1000 + 300 * x + 200 * z);
	struct nb_object o = field(17, 9, h, 0.0, smooth);
	nb_vec3 pn = nb_v3_norm(nb_v3(-4800.0 / 65536, 1.0, -1600.0 / 65536));
	if (smooth) {
		/* POV-Ray keeps the grid-space normal (-300, 1, -200) as shorts, times 32767
		 * and truncated, which its steepness makes visible in the unit cube. */
		nb_vec3 g = nb_v3_norm(nb_v3(-300, 1, -200));
		nb_vec3 q = nb_v3((int16_t)(32767 * g.x), (int16_t)(32767 * g.y), (int16_t)(32767 * g.z));
		pn = nb_v3_norm(nb_transform_normal(o.trans, q));
	}
	int bad_t = 0, bad_n = 0, miss = 0;
	for (int i = 0; i < 2000; i++) {
		nb_vec3 target = nb_v3(rnd_in(0.02, 0.98), 0, rnd_in(0.02, 0.98));
		target.y = (1000 + 4800 * target.x + 1600 * target.z) / 65536.0;
		nb_vec3 from = nb_v3(rnd_in(-1, 2), rnd_in(0.5, 3), rnd_in(-1, 2));
		nb_vec3 d = nb_v3_norm(nb_v3_sub(target, from));
		nb_vec3 n;
		double t = first(&o, from, d, i & 1, &n);
		if (t < 0) {
			miss++;
			continue;
		}
		double want = nb_v3_len(nb_v3_sub(target, from));
		if (fabs(t - want) > 1e-9 * (1 + want))
			bad_t++;
		if (nb_v3_len(nb_v3_sub(n, pn)) > 1e-9)
			bad_n++;
	}
	tap_ok(miss == 0 && bad_t == 0, "ramp%s: 2000 rays hit where the plane is (%d missed, %d off)",
	       smooth ? " (smooth)" : "", miss, bad_t);
	tap_ok(bad_n == 0, "ramp%s: the plane's normal (%d off)", smooth ? " (smooth)" : "", bad_n);
	tap_ok(nb_object_inside(&o, nb_v3(0.5, 0.02, 0.5)) && !nb_object_inside(&o, nb_v3(0.5, 0.2, 0.5)) &&
	       !nb_object_inside(&o, nb_v3(1.01, 0.0, 0.5)) && !nb_object_inside(&o, nb_v3(0.5, 0.0, -0.01)) &&
	       nb_object_inside(&o, nb_v3(0.5, -5.0, 0.5)),
	       "ramp: inside below the surface (however deep), outside above it and beside it");
	o.inverse = 1;
	tap_ok(!nb_object_inside(&o, nb_v3(0.5, 0.02, 0.5)) && nb_object_inside(&o, nb_v3(0.5, 0.2, 0.5)),
	       "ramp: inverse swaps the inside");
}

/* One cell, flat but for corner (1, 1) at height H: the near triangle (the corner (0, 0)
 * side of the diagonal from (1, 0) to (0, 1)) stays at 0 and the far one rises to H. */
static void test_diagonal(void)
{
	const uint16_t h[4] = {0, 0, 0, 65535};
	struct nb_object o = field(2, 2, h, 0.0, 0);
	double H = 65535.0 / 65536.0;
	double t1 = first(&o, nb_v3(0.3, 2, 0.3), nb_v3(0, -1, 0), 0, NULL);
	double t2 = first(&o, nb_v3(0.8, 2, 0.4), nb_v3(0, -1, 0), 0, NULL);
	tap_ok(fabs(t1 - 2.0) < 1e-12, "diagonal: (0.3, 0.3) on the flat near triangle (t %g)", t1);
	tap_ok(fabs(t2 - (2.0 - 0.2 * H)) < 1e-9,
	       "diagonal: (0.8, 0.4) on the far triangle, height H (x + z - 1) (t %g)", t2);
	/* An oblique ray across the diagonal sees the same split. */
	nb_vec3 from = nb_v3(-1, 1.2 * H, 0.4), target = nb_v3(0.8, 0.2 * H, 0.4);
	nb_vec3 d = nb_v3_norm(nb_v3_sub(target, from));
	double t3 = first(&o, from, d, 0, NULL);
	tap_ok(fabs(t3 - nb_v3_len(nb_v3_sub(target, from))) < 1e-9, "diagonal: an oblique ray too");
	nb_vec3 n;
	first(&o, nb_v3(0.8, 2, 0.4), nb_v3(0, -1, 0), 0, &n);
	nb_vec3 want = nb_v3_norm(nb_v3(-H, 1, -H));
	tap_ok(nb_v3_len(nb_v3_sub(n, want)) < 1e-9, "diagonal: the far triangle's normal");
}

/* water_level 0.5 over heights 0 (left half) and 50000 (right half). */
static void test_water(void)
{
	uint16_t h[8 * 8];
	for (int i = 0; i < 64; i++)
		h[i] = (uint16_t)((i % 8) < 4 ? 0 : 50000);
	struct nb_object o = field(8, 8, h, 0.5, 0);
	double lo = first(&o, nb_v3(0.1, 2, 0.5), nb_v3(0, -1, 0), 0, NULL);
	double oblique = first(&o, nb_v3(-1, 0.45, 0.5), nb_v3(1, 0, 0), 0, NULL);
	double hi = first(&o, nb_v3(0.9, 2, 0.5), nb_v3(0, -1, 0), 0, NULL);
	tap_ok(lo < 0 && oblique < 0, "water_level: the ground below the water is not hit");
	tap_ok(fabs(hi - (2 - 50000 / 65536.0)) < 1e-9, "water_level: the ground above it is");
	tap_ok(nb_object_inside(&o, nb_v3(0.1, 0.45, 0.5)) && !nb_object_inside(&o, nb_v3(0.1, 0.55, 0.5)),
	       "water_level: inside below the water, outside above it");
	struct nb_bbox b = nb_hfield_bbox(&o);
	tap_ok(fabs(b.lo.y - (0.5 - 0.001 / 65536)) < 1e-8 && fabs(b.hi.y - (50000.001 / 65536)) < 1e-8,
	       "water_level: the box starts at the water");
}

/* The nearest hit over every triangle of the grid (no walk), POV-Ray's per-triangle test. */
static double brute(const struct nb_object *o, nb_vec3 from, nb_vec3 dir)
{
	const struct nb_hfield *hf = o->u.hfield.data;
	nb_vec3 p = nb_transform_inv_point(o->trans, from), d = nb_transform_inv_direction(o->trans, dir);
	double best = -1;
	for (int z = 0; z + 1 < hf->nz; z++)
		for (int x = 0; x + 1 < hf->nx; x++) {
			double a = hf->map[z * hf->nx + x], b = hf->map[z * hf->nx + x + 1];
			double c = hf->map[(z + 1) * hf->nx + x], e = hf->map[(z + 1) * hf->nx + x + 1];
			for (int k = 0; k < 2; k++) {
				nb_vec3 cn = k ? nb_v3(x + 1, e, z + 1) : nb_v3(x, a, z);
				nb_vec3 n = k ? nb_v3(c - e, 1, b - e) : nb_v3(a - b, 1, a - c);
				double dn = nb_v3_dot(n, d);
				if (fabs(dn) <= 1e-10)
					continue;
				double t = nb_v3_dot(n, nb_v3_sub(cn, p)) / dn;
				double s = p.x + t * d.x - x, u = p.z + t * d.z - z;
				int in = k ? (s <= 1 && u <= 1 && s + u >= 1) : (s >= 0 && u >= 0 && s + u <= 1);
				if (in && t > 1e-6 && (best < 0 || t < best))
					best = t;
			}
		}
	return best;
}

static void test_walks(void)
{
	enum { NX = 90, NZ = 70 };
	static uint16_t h[NX * NZ];
	for (int z = 0; z < NZ; z++)
		for (int x = 0; x < NX; x++)
			h[z * NX + x] = (uint16_t)(30000 + 12000 * sin(x * 0.21) * cos(z * 0.17) +
						   rnd_in(0, 6000));
	struct nb_object o = field(NX, NZ, h, 0.0, 0);
	tap_ok(o.u.hfield.data->bx > 1 && o.u.hfield.data->bz > 1, "walks: a %d by %d block grid",
	       o.u.hfield.data->bx, o.u.hfield.data->bz);
	struct nb_object flat = o;
	flat.u.hfield.hierarchy = 0;
	int differ = 0, wrong = 0, hits_n = 0;
	for (int i = 0; i < 4000; i++) {
		nb_vec3 from = nb_v3(rnd_in(-0.5, 1.5), rnd_in(0.6, 2), rnd_in(-0.5, 1.5));
		nb_vec3 to = nb_v3(rnd_in(0, 1), rnd_in(0.2, 0.7), rnd_in(0, 1));
		if (i % 4 == 0) /* grazing rays */
			from.y = to.y + rnd_in(0.0, 0.05);
		nb_vec3 d = nb_v3_norm(nb_v3_sub(to, from));
		double a = first(&o, from, d, 0, NULL), b = first(&flat, from, d, 0, NULL);
		double c = brute(&o, from, d);
		hits_n += c > 0;
		if (fabs(a - b) > 1e-9)
			differ++;
		if ((a < 0) != (c < 0) || fabs(a - c) > 1e-7 * (1 + c))
			wrong++;
	}
	tap_ok(differ == 0, "walks: the block walk finds the plain walk's first hits (%d of 4000 differ)",
	       differ);
	tap_ok(wrong <= 4, "walks: the first hits of every triangle (%d of 4000 differ, %d hits)", wrong,
	       hits_n);
}

int main(void)
{
	nb_arena_init(&arena);
	nb_isect_stack_init(&st);
	test_ramp(0);
	test_ramp(1);
	test_diagonal();
	test_water();
	test_walks();
	nb_isect_stack_release(&st);
	nb_arena_release(&arena);
	return tap_done();
}
