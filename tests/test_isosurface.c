/* test_isosurface.c: the isosurface (src/scene/isosurface.c) and its parsing
 * (src/sdl/parse_isosurface.c), against analytic cases: a sphere function
 * f = x^2 + y^2 + z^2 - r^2 against the exact ray-sphere roots (every root found lies within
 * `accuracy` beyond the exact one, as POV-Ray's subdivision returns the far end of its last
 * interval), the same sphere as a threshold, a plane, the container's faces when closed and
 * their absence with `open`, rays that start inside, all_intersections, inside tests,
 * normals, the per-thread cache of a missed segment and the gradient statistics behind
 * POV-Ray's max_gradient warning, and the parser's checks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"
#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

#include "scene_text.h"

static struct nb_isect_stack st;

static int cmp_t(const void *a, const void *b)
{
	double x = ((const struct nb_isect *)a)->t, y = ((const struct nb_isect *)b)->t;
	return (x > y) - (x < y);
}

/* The hits of ray o + t d, sorted. */
static int hits(const struct nb_object *obj, nb_vec3 o, nb_vec3 d)
{
	struct nb_ray r = {o, d};
	st.n = 0;
	int n = nb_object_intersect(obj, &r, INFINITY, &st);
	if (n > 0)
		qsort(st.v, (size_t)st.n, sizeof *st.v, cmp_t);
	return n;
}

/* A scene with one isosurface; its object (the scene is kept in *s). */
static const struct nb_object *iso(const char *body, struct nb_scene **s)
{
	char text[2048];
	snprintf(text, sizeof text, "#version 3.7;\nisosurface { %s }\n", body);
	*s = ok_scene(text, body);
	if (!*s || (*s)->n_objects != 1 || (*s)->objects[0]->kind != NB_SHAPE_ISOSURFACE)
		return NULL;
	return (*s)->objects[0];
}

/* Exact roots of |o + t d|^2 = r^2; 0, or 2 with t1 <= t2. */
static int sphere_roots(nb_vec3 o, nb_vec3 d, double r, double *t1, double *t2)
{
	double a = nb_v3_dot(d, d), b = nb_v3_dot(o, d), c = nb_v3_dot(o, o) - r * r;
	double disc = b * b - a * c;
	if (disc < 0)
		return 0;
	*t1 = (-b - sqrt(disc)) / a;
	*t2 = (-b + sqrt(disc)) / a;
	return 2;
}

static double frand(unsigned *seed)
{
	*seed = *seed * 1103515245u + 12345u;
	return (double)((*seed >> 8) & 0xffffff) / 16777216.0;
}

/* Random rays from outside the container towards it: every first root within accuracy
 * beyond the exact root, and no hit for rays that miss the sphere by more than accuracy;
 * with all_intersections the exit root too. */
static void test_sphere_roots(void)
{
	struct nb_scene *s;
	const double r = 0.8, acc = 0.001;
	const struct nb_object *o = iso("function { x*x + y*y + z*z - 0.64 } max_gradient 3.5", &s);
	const struct nb_object *all = NULL;
	struct nb_scene *s2;
	all = iso("function { x*x + y*y + z*z - 0.64 } max_gradient 3.5 all_intersections", &s2);
	if (!o || !all)
		return;
	unsigned seed = 7;
	int bad = 0, bad_all = 0, n_hit = 0, n_miss = 0;
	for (int i = 0; i < 2000; i++) {
		nb_vec3 from = nb_v3(4 * frand(&seed) - 2, 4 * frand(&seed) - 2, -3 - 2 * frand(&seed));
		nb_vec3 to = nb_v3(1.8 * frand(&seed) - 0.9, 1.8 * frand(&seed) - 0.9, 0);
		nb_vec3 d = nb_v3_norm(nb_v3_sub(to, from));
		double t1 = 0, t2 = 0;
		int exact = sphere_roots(from, d, r, &t1, &t2);
		/* How far the ray passes from the centre, against the radius. */
		double b = nb_v3_dot(from, d);
		double dist = sqrt(fmax(0.0, nb_v3_dot(from, from) - b * b));
		int n = hits(o, from, d);
		if (exact && dist < r - 0.01) {
			n_hit++;
			if (n != 1 || !(st.v[0].t >= t1 - 1e-9 && st.v[0].t <= t1 + acc))
				bad++;
			n = hits(all, from, d);
			if (n != 2 || !(st.v[0].t >= t1 - 1e-9 && st.v[0].t <= t1 + acc) ||
			    !(st.v[1].t >= t2 - 1e-9 && st.v[1].t <= t2 + acc))
				bad_all++;
		} else if (dist > r + 0.01) {
			n_miss++;
			if (n != 0)
				bad++;
		}
	}
	tap_ok(bad == 0 && n_hit > 500 && n_miss > 100,
	       "sphere function: %d hits within accuracy of the exact root, %d misses (%d wrong)",
	       n_hit, n_miss, bad);
	tap_ok(bad_all == 0, "all_intersections: entry and exit roots within accuracy (%d wrong)",
	       bad_all);
	/* A root along an axis, and its normal by forward differences. */
	int n = hits(o, nb_v3(0, 0, -3), nb_v3(0, 0, 1));
	tap_ok(n == 1 && st.v[0].t >= 2.2 && st.v[0].t <= 2.2 + acc, "axis ray: root at 2.2");
	if (n == 1) {
		nb_vec3 nn = nb_object_normal(&st.v[0]);
		/* f's differences with step acc at (0, 0, -0.8): (acc^2, acc^2, -1.6 acc + acc^2). */
		double e = acc * acc, z = -1.6 * acc + acc * acc;
		nb_vec3 want = nb_v3_norm(nb_v3(e, e, z));
		tap_ok(nb_v3_len(nb_v3_sub(nn, want)) < 2e-3 && nn.z < -0.999,
		       "normal from forward differences with step accuracy");
	}
	nb_scene_free(s);
	nb_scene_free(s2);
}

/* threshold: f = x^2 + y^2 + z^2 at 0.64 is the same sphere; a plane f = y - 0.3. */
static void test_threshold_plane(void)
{
	struct nb_scene *s;
	const struct nb_object *o = iso("function { x*x + y*y + z*z } threshold 0.64 max_gradient 3.5", &s);
	if (o) {
		int n = hits(o, nb_v3(0, -3, 0), nb_v3(0, 1, 0));
		tap_ok(n == 1 && st.v[0].t >= 2.2 && st.v[0].t <= 2.201, "threshold 0.64: the sphere of radius 0.8");
		tap_ok(nb_object_inside(o, nb_v3(0.79, 0, 0)) && !nb_object_inside(o, nb_v3(0.81, 0, 0)),
		       "inside where f <= threshold");
		tap_ok(!nb_object_inside(o, nb_v3(0, 0, 1.5)), "outside the container is outside");
		nb_scene_free(s);
	}
	o = iso("function { y - 0.3 } max_gradient 1", &s);
	if (o) {
		nb_vec3 d = nb_v3_norm(nb_v3(0.3, -1, 0.2));
		int n = hits(o, nb_v3(0, 2, 0), d);
		double t = (2 - 0.3) / -d.y;
		tap_ok(n == 1 && st.v[0].t >= t - 1e-9 && st.v[0].t <= t + 0.001, "plane y = 0.3: root at %.6f", t);
		if (n == 1) {
			nb_vec3 nn = nb_object_normal(&st.v[0]);
			tap_ok(fabs(nn.y - 1) < 1e-12 && fabs(nn.x) < 1e-12, "plane: normal +y");
		}
		/* From below the plane the ray starts in the solid: the container's bottom face
		 * is the surface (closed), with its face normal. */
		n = hits(o, nb_v3(0, -3, 0), nb_v3(0, 1, 0));
		tap_ok(n == 1 && fabs(st.v[0].t - 2) < 1e-12, "closed: the container face where f < 0");
		if (n == 1) {
			nb_vec3 nn = nb_object_normal(&st.v[0]);
			tap_ok(nn.y == -1 && nn.x == 0 && nn.z == 0, "closed: the face's normal -y");
		}
		nb_scene_free(s);
	}
	o = iso("function { y - 0.3 } max_gradient 1 open", &s);
	if (o) {
		int n = hits(o, nb_v3(0, -3, 0), nb_v3(0, 1, 0));
		tap_ok(n == 1 && st.v[0].t >= 3.3 && st.v[0].t <= 3.301,
		       "open: no face; the plane is found from below (the sign turned)");
		nb_scene_free(s);
	}
}

/* A solid cut by its container: closed shows the cut, open does not; rays from inside. */
static void test_open_closed(void)
{
	struct nb_scene *s, *s2;
	const char *f = "function { x*x + y*y + z*z - 1.3 } contained_by { box { -1, 1 } } max_gradient 3.5";
	char buf[256];
	const struct nb_object *c = iso(f, &s);
	snprintf(buf, sizeof buf, "%s open", f);
	const struct nb_object *op = iso(buf, &s2);
	if (!c || !op)
		return;
	int n = hits(c, nb_v3(-5, 0, 0), nb_v3(1, 0, 0));
	tap_ok(n == 1 && st.v[0].t == 4.0, "closed: the cut face at x = -1");
	if (n == 1) {
		nb_vec3 nn = nb_object_normal(&st.v[0]);
		tap_ok(nn.x == -1 && nn.y == 0 && nn.z == 0, "closed: face normal -x");
	}
	n = hits(op, nb_v3(-5, 0, 0), nb_v3(1, 0, 0));
	tap_ok(n == 0, "open: through the cut, no surface along the axis");
	/* At y = 0.9 the ray meets the sphere at x = -0.7 inside the box. */
	n = hits(op, nb_v3(-5, 0.9, 0), nb_v3(1, 0, 0));
	tap_ok(n == 1 && st.v[0].t >= 4.3 && st.v[0].t <= 4.301, "open: the surface itself at x = -0.7");
	/* From the centre: the solid's exit is outside the box, so closed gives the face. */
	n = hits(c, nb_v3(0, 0, 0), nb_v3(1, 0, 0));
	tap_ok(n == 1 && st.v[0].t == 1.0, "closed, from inside: the exit face at x = 1");
	nb_scene_free(s);
	nb_scene_free(s2);
	const struct nb_object *in = iso("function { x*x + y*y + z*z - 0.64 } max_gradient 3.5", &s);
	if (in) {
		n = hits(in, nb_v3(0.1, 0, 0), nb_v3(1, 0, 0));
		tap_ok(n == 1 && st.v[0].t >= 0.7 && st.v[0].t <= 0.701, "from inside the solid: the exit root");
		nb_scene_free(s);
	}
}

/* The sphere container: its surface where f < 0 on it, with the radial normal. */
static void test_sphere_container(void)
{
	struct nb_scene *s;
	const struct nb_object *o =
		iso("function { y - 0.5 } contained_by { sphere { <0, 0, 0>, 1 } } max_gradient 1", &s);
	if (!o)
		return;
	int n = hits(o, nb_v3(0, -0.2, -3), nb_v3(0, 0, 1));
	double t = 3 - sqrt(1 - 0.04);
	tap_ok(n == 1 && fabs(st.v[0].t - t) < 1e-12, "sphere container: its surface where f < 0");
	if (n == 1) {
		nb_vec3 nn = nb_object_normal(&st.v[0]);
		nb_vec3 want = nb_v3_norm(st.v[0].p);
		tap_ok(nb_v3_len(nb_v3_sub(nn, want)) < 1e-9, "sphere container: radial normal");
	}
	n = hits(o, nb_v3(0, 0.8, -3), nb_v3(0, 0, 1));
	tap_ok(n == 0, "above the plane: nothing");
	tap_ok(o->bbox.lo.x <= -1 && o->bbox.hi.y >= 1 && o->bbox.hi.x < 1.001, "bounds: the container");
	nb_scene_free(s);
}

/* The cache: a missed segment lets a nearby ray skip its search when the smallest value
 * sampled on it exceeds max_gradient times the distance between the segments' ends; the
 * gradient statistic; shadow rays never fill the cache. */
static void test_cache_and_gradient(void)
{
	struct nb_scene *s;
	const struct nb_object *o = iso("function { sqrt(x*x + y*y + z*z) - 0.8 } max_gradient 1.1", &s);
	if (!o)
		return;
	struct nb_iso_state *state = nb_iso_state_new(s);
	tap_ok(state && state->n == 1 && state->slot[0].max_gradient == 1.1, "state: a slot per isosurface");
	if (!state) {
		nb_scene_free(s);
		return;
	}
	st.iso = state;
	/* 0.1 outside the sphere: a miss, remembered with its smallest value 0.1. */
	int n = hits(o, nb_v3(-3, 0.9, 0), nb_v3(1, 0, 0));
	tap_ok(n == 0 && state->cache == 1 && state->current == o && fabs(state->fmax - 0.1) < 1e-3,
	       "a miss fills the cache (smallest value %.4f)", state->fmax);
	double g = state->slot[0].gradient;
	tap_ok(g > 0.5 && g <= 1.0 + 1e-9, "gradient found %.4f (|grad f| = 1)", g);
	/* 0.02 away: 0.1 - 1.1 * 0.02 > 0, so the search is skipped (nothing sampled). */
	state->slot[0].gradient = 0;
	n = hits(o, nb_v3(-3, 0.88, 0), nb_v3(1, 0, 0));
	tap_ok(n == 0 && state->slot[0].gradient == 0 && state->cache == 1,
	       "a ray next to the missed one skips its search");
	/* 0.105 away, through the sphere: searched, and found. */
	n = hits(o, nb_v3(-3, 0.795, 0), nb_v3(1, 0, 0));
	tap_ok(n == 1 && state->slot[0].gradient > 0 && state->cache == 0,
	       "a ray farther away is searched and hits");
	/* A shadow ray that misses leaves the cache empty. */
	nb_iso_state_forget(state);
	struct nb_ray r = {nb_v3(-3, 0.9, 0), nb_v3(1, 0, 0)};
	st.n = 0;
	nb_object_intersect_flip(o, &r, INFINITY, NB_FLIP_SHADOW, &st);
	tap_ok(state->cache == 0, "shadow rays never fill the cache");
	st.iso = NULL;
	free(state);
	nb_scene_free(s);
}

static void test_parse(void)
{
	struct nb_scene *s;
	const struct nb_object *o = iso("function { x } contained_by { sphere { <1, 2, 3>, 4 } } threshold 0.5 "
					"accuracy 0.01 max_gradient 2 max_trace 3 open evaluate 1, 2, 3", &s);
	if (o) {
		tap_ok(o->u.iso.sphere && o->u.iso.radius == 4 && o->u.iso.center.z == 3 &&
		       o->u.iso.threshold == 0.5 && o->u.iso.accuracy == 0.01 &&
		       o->u.iso.max_gradient == 2 && o->u.iso.max_trace == 3 && !o->u.iso.closed &&
		       o->u.iso.evaluate && o->u.iso.eval[2] == 3, "every keyword read");
		nb_scene_free(s);
	}
	o = iso("function { x } contained_by { box { <1, -1, 2>, <-1, 1, -2> } }", &s);
	if (o) {
		tap_ok(o->u.iso.lo.x == -1 && o->u.iso.hi.z == 2 && o->u.iso.closed && o->u.iso.max_trace == 1 &&
		       o->u.iso.accuracy == 0.001 && o->u.iso.max_gradient == 1.1,
		       "box corners sorted; defaults");
		nb_scene_free(s);
	}
	o = iso("function { x } accuracy -1 max_gradient 0 max_trace 11.7", &s);
	if (o) {
		tap_ok(o->u.iso.accuracy == 0.001 && o->u.iso.max_gradient == 1.1 && o->u.iso.max_trace == 10 &&
		       strstr(messages, "'accuracy' is not positive") &&
		       strstr(messages, "'max_gradient' is not positive") &&
		       strstr(messages, "exceeds maximum of 10"), "POV-Ray's warnings and defaults");
		nb_scene_free(s);
	}
	o = iso("function { x } all_intersections", &s);
	if (o) {
		tap_ok(o->u.iso.max_trace == 10, "all_intersections is max_trace 10");
		nb_scene_free(s);
	}
	/* nimbus: a density tree as the function; its value is compared with the threshold
	 * as a function's is (inside where it is below). */
	o = iso("density { emitter { sphere { 0, 1 strength 1 } } translate x*0.5 } threshold 0.5 open", &s);
	if (o) {
		tap_ok(o->u.iso.density != NULL, "density { } as the function");
		tap_ok(!nb_object_inside(o, nb_v3(0.5, 0, 0)), "the emitter's centre (value 1) is outside");
		tap_ok(nb_object_inside(o, nb_v3(-0.45, 0, 0)), "0.95 from it (value %.4g) is inside",
		       (1 - 0.95 * 0.95) * (1 - 0.95 * 0.95));
		struct nb_ray r = {nb_v3(-3, 0, 0), nb_v3(1, 0, 0)};
		struct nb_isect_stack hits;
		nb_isect_stack_init(&hits);
		int n = nb_object_intersect(o, &r, 1e30, &hits);
		/* (1 - d^2)^2 = 0.5 at d^2 = 1 - sqrt(0.5): the surface 0.5412 from the centre. */
		double want = 3 + 0.5 - sqrt(1 - sqrt(0.5));
		double got = 1e30;
		for (int i = 0; i < hits.n; i++)
			got = fmin(got, hits.v[i].t);
		tap_ok(n > 0 && fabs(got - want) < 2e-3, "the first hit where the emitter is 0.5 (%.6f, want %.6f)",
		       got, want);
		nb_isect_stack_release(&hits);
		nb_scene_free(s);
	}
	fails("#version 3.7;\nisosurface { density { bozo } }\n", NB_ERR_PARSE, 2, 0, "density tree");
	fails("#version 3.7;\nisosurface { sphere { 0, 1 } }\n", NB_ERR_PARSE, 2, 0, "function");
	fails("#version 3.7;\nisosurface { function { x } translate x threshold 1 }\n", NB_ERR_PARSE, 2, 0,
	      "threshold");
}

int main(void)
{
	nb_isect_stack_init(&st);
	test_sphere_roots();
	test_threshold_plane();
	test_open_closed();
	test_sphere_container();
	test_cache_and_gradient();
	test_parse();
	nb_isect_stack_release(&st);
	return tap_done();
}
