/* test_pattern_surface.c: slope, aoi, the object pattern and facets
 * (src/pattern/pattern_surface.c) against values worked out by hand. */
#include <math.h>

#include "pattern/noise.h"
#include "pattern/pattern_surface.h"
#include "tap.h"

#define EPS 1.0e-10

static struct nb_pattern slope_of(nb_vec3 dir, double lo, double hi, nb_vec3 alt, double alo,
				  double ahi, int point_at)
{
	struct nb_pattern pat;
	int es, ea;
	nb_pattern_init(&pat, NB_PAT_SLOPE, 2);
	nb_pattern_slope_setup(&pat, dir, lo, hi, alt, alo, ahi, point_at, &es, &ea);
	return pat;
}

static double at(const struct nb_pattern *pat, nb_vec3 q, nb_vec3 normal, nb_vec3 dir)
{
	const struct nb_pattern_surface s = {q, nb_v3_norm(normal), nb_v3_norm(dir), NULL, NULL};
	return nb_pattern_raw_surface(pat, q, &s);
}

static void check_slope(void)
{
	const nb_vec3 o = {0, 0, 0}, zero = {0, 0, 0}, down = {0, -1, 0};
	struct nb_pattern s = slope_of(nb_v3(0, 1, 0), 0, 0, zero, 0, 0, 0);
	/* (asin(n.y) / (pi / 2) + 1) / 2, an exact 1 kept just below 1 */
	tap_near(at(&s, o, nb_v3(0, 1, 0), down), 1.0 - EPS, 1e-15, "slope y, normal up: 1 - EPSILON");
	tap_near(at(&s, o, nb_v3(1, 1, 0), down), 0.75, 1e-12, "slope y, normal at 45 degrees: 0.75");
	tap_near(at(&s, o, nb_v3(1, 0, 0), down), 0.5, 1e-15, "slope y, vertical wall: 0.5");
	tap_near(at(&s, o, nb_v3(0, -1, 0), down), 0.0, 1e-15, "slope y, normal down: 0");
	tap_near(at(&s, o, nb_v3(0, 1, 1), down), 0.75, 1e-12, "slope y, normal y+z: 0.75");
	tap_near(nb_pattern_raw(&s, o), 0.0, 0, "slope off a surface: 0");

	struct nb_pattern d = slope_of(nb_v3(0, 0, -3), 0, 0, zero, 0, 0, 0);
	tap_near(at(&d, o, nb_v3(0, 1, -1), down), 0.75, 1e-12, "slope -3z is unit -z: 0.75");

	struct nb_pattern r = slope_of(nb_v3(0, 1, 0), 0.5, 1.0, zero, 0, 0, 0);
	tap_near(at(&r, o, nb_v3(1, 1, 0), down), 0.5, 1e-12, "slope { y, 0.5, 1 } at 45 degrees: 0.5");
	tap_near(at(&r, o, nb_v3(0, -1, 0), down), 1.0, 1e-12,
		 "slope { y, 0.5, 1 } below the range: -1 wraps as 1 + fmod(-1, 1) = 1");

	struct nb_pattern a = slope_of(nb_v3(0, 1, 0), 0, 0, nb_v3(0, 1, 0), 0, 0, 0);
	tap_near(at(&a, nb_v3(3, 0.4, 2), nb_v3(1, 0, 0), down), 0.45, 1e-12,
		 "slope { y altitude y }: half the slope 0.5 plus half the height 0.4");
	struct nb_pattern a2 = slope_of(nb_v3(0, 3, 0), 0, 0, nb_v3(0, 1, 0), 0, 2, 0);
	tap_near(at(&a2, nb_v3(0, 1, 0), nb_v3(1, 0, 0), down), 0.75 * 0.5 + 0.25 * 0.5, 1e-12,
		 "slope { 3y altitude y, 0, 2 }: weights 3/4 and 1/4, height 1 in [0, 2]");

	struct nb_pattern pa = slope_of(nb_v3(0, 10, 0), 0, 0, zero, 0, 0, 1);
	tap_near(at(&pa, nb_v3(0, 0, 0), nb_v3(0, 1, 0), down), 1.0 - EPS, 1e-15,
		 "slope { point_at }: a normal towards the point gives 1 - EPSILON");
	tap_near(at(&pa, nb_v3(0, 0, 0), nb_v3(1, 0, 0), down), 0.5, 1e-12,
		 "slope { point_at }: a normal across gives 0.5");
}

static void check_aoi(void)
{
	struct nb_pattern p;
	const nb_vec3 o = {0, 0, 0}, n = {0, 0, -1};
	nb_pattern_init(&p, NB_PAT_AOI, 2);
	tap_near(at(&p, o, n, nb_v3(0, 0, 1)), 1.0, 1e-15, "aoi head on: acos(-1) / pi = 1");
	tap_near(at(&p, o, n, nb_v3(0, sin(M_PI / 3), cos(M_PI / 3))), 2.0 / 3.0, 1e-12,
		 "aoi at 60 degrees from the normal: 2/3");
	tap_near(at(&p, o, n, nb_v3(1, 0, 0)), 0.5, 1e-12, "aoi grazing: 1/2");
	tap_near(nb_pattern_eval(&p, o), 0.0, 0, "aoi off a surface: 0");
}

static double in_unit_sphere(const void *data, nb_vec3 q)
{
	(void)data;
	return nb_v3_dot(q, q) <= 1.0 ? 1.0 : 0.0;
}

static void check_object(void)
{
	struct nb_pattern p;
	nb_pattern_init(&p, NB_PAT_OBJECT, 2);
	p.u.callback.fn = in_unit_sphere;
	tap_ok(nb_pattern_blocks(NB_PAT_OBJECT) == 2, "object selects from 2 entries");
	tap_near(nb_pattern_eval(&p, nb_v3(0.5, 0, 0)), 1.0, 0, "object: inside 1");
	tap_near(nb_pattern_eval(&p, nb_v3(0.5, 1, 0)), 0.0, 0, "object: outside 0");
}

/* The nearest random point by brute force over a 7x7x7 block of cells. */
static nb_vec3 nearest_cell_point(nb_vec3 t)
{
	nb_vec3 best = {0, 0, 0};
	double bd = INFINITY;
	for (int i = -3; i <= 3; i++)
		for (int j = -3; j <= 3; j++)
			for (int k = -3; k <= 3; k++) {
				double fx = floor(t.x - EPS) + i, fy = floor(t.y - EPS) + j,
				       fz = floor(t.z - EPS) + k;
				unsigned s = nb_noise_hash3((int)fx, (int)fy, (int)fz);
				nb_vec3 c = nb_v3(fx + nb_noise_pattern_random(s),
						  fy + nb_noise_pattern_random(s + 1),
						  fz + nb_noise_pattern_random(s + 2));
				double d = nb_v3_dot(nb_v3_sub(c, t), nb_v3_sub(c, t));
				if (d < bd) {
					bd = d;
					best = c;
				}
			}
	return best;
}

static void check_facets(void)
{
	struct nb_pattern p;
	nb_pattern_init(&p, NB_PAT_FACETS, 2);
	p.u.facets.size = 0.1;
	p.u.facets.metric = 2.0;
	int same = 1;
	for (int i = 0; i < 50 && same; i++) {
		nb_vec3 n = nb_v3_norm(nb_v3(sin(i * 1.3), cos(i * 0.7), sin(i * 2.1) + 0.1));
		nb_vec3 f = nb_pattern_facets(&p, nb_v3(0, 0, 0), n);
		nb_vec3 want = nearest_cell_point(nb_v3_scale(n, 10.0));
		same = nb_v3_len(nb_v3_sub(f, want)) == 0.0;
	}
	tap_ok(same, "facets: the nearest cell point to 10 n over 50 normals");
	nb_vec3 n = nb_v3(0, 1, 0);
	p.u.facets.coords = 0.5;
	nb_vec3 f = nb_pattern_facets(&p, nb_v3(0.3, 0.2, 0.1), n);
	nb_vec3 c = nearest_cell_point(nb_v3(3, 2, 1));
	nb_vec3 g = nb_noise_dnoise(c);
	tap_near(nb_v3_len(nb_v3_sub(f, nb_v3(0.5 * g.x, 1, 0.5 * g.z))), 0, 1e-15,
		 "facets coords 0.5: n plus half the tangential noise gradient of the nearest point");
}

int main(void)
{
	check_slope();
	check_aoi();
	check_object();
	check_facets();
	return tap_done();
}
