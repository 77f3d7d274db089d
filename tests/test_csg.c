/* test_csg.c: union, merge, intersection and difference (intersection with inverted
 * children), `inverse` on CSG nodes, surviving hits counted along lines, inside tests,
 * normals of cut surfaces, bounds, and parity of random CSG trees; clipped_by and
 * bounded_by as POV-Ray applies them. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_isect_stack st;

static struct nb_object sphere(double x, double y, double z, double r)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_SPHERE;
	o.u.sphere.center = nb_v3(x, y, z);
	o.u.sphere.radius = r;
	return o;
}

static struct nb_object box(nb_vec3 lo, nb_vec3 hi)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_BOX;
	o.u.box.lo = lo;
	o.u.box.hi = hi;
	return o;
}

static struct nb_object plane(nb_vec3 n, double d)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_PLANE;
	o.u.plane.normal = n;
	o.u.plane.distance = d;
	return o;
}

static struct nb_object csg(enum nb_shape_kind k, struct nb_object **c, int n)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = k;
	o.u.csg.children = c;
	o.u.csg.n = n;
	nb_object_update_bbox(&o);
	return o;
}

static int cmp_t(const void *a, const void *b)
{
	double x = ((const struct nb_isect *)a)->t, y = ((const struct nb_isect *)b)->t;
	return (x > y) - (x < y);
}

static int hits(const struct nb_object *o, nb_vec3 from, nb_vec3 dir)
{
	struct nb_ray r = {from, dir};
	st.n = 0;
	int n = nb_object_intersect(o, &r, INFINITY, &st);
	if (n > 0)
		qsort(st.v, (size_t)st.n, sizeof *st.v, cmp_t);
	return n;
}

/* Expects exactly the hits ts[0..n) along the x axis from x = -5. */
static void expect_x(const struct nb_object *o, const double *ts, int n, const char *what)
{
	int got = hits(o, nb_v3(-5, 0, 0), nb_v3(1, 0, 0));
	int ok = got == n;
	for (int i = 0; ok && i < n; i++)
		ok = fabs(st.v[i].t - ts[i]) < 1e-12;
	if (!tap_ok(ok, "%s: %d surviving hits", what, n)) {
		printf("# got %d:", got);
		for (int i = 0; i < got; i++)
			printf(" %g", st.v[i].t);
		printf("\n");
	}
}

static int near3(nb_vec3 a, nb_vec3 b)
{
	return fabs(a.x - b.x) < 1e-12 && fabs(a.y - b.y) < 1e-12 && fabs(a.z - b.z) < 1e-12;
}

/* A at x in [-1.5, 0.5], B at x in [-0.5, 1.5]; along the x axis from x = -5 the
 * crossings are A in 3.5, B in 4.5, A out 5.5, B out 6.5. */
static void test_two_spheres(void)
{
	struct nb_object a = sphere(-0.5, 0, 0, 1), b = sphere(0.5, 0, 0, 1);
	struct nb_object *kids[2] = {&a, &b};

	struct nb_object u = csg(NB_SHAPE_UNION, kids, 2);
	expect_x(&u, (double[]){3.5, 4.5, 5.5, 6.5}, 4, "union keeps every surface");
	struct nb_object m = csg(NB_SHAPE_MERGE, kids, 2);
	expect_x(&m, (double[]){3.5, 6.5}, 2, "merge drops inner surfaces");
	struct nb_object in = csg(NB_SHAPE_INTERSECTION, kids, 2);
	expect_x(&in, (double[]){4.5, 5.5}, 2, "intersection keeps the lens");

	nb_vec3 left = nb_v3(-1, 0, 0), mid = nb_v3(0, 0, 0), far = nb_v3(5, 0, 0);
	tap_ok(nb_object_inside(&u, left) && nb_object_inside(&u, mid) && !nb_object_inside(&u, far),
	       "union inside");
	tap_ok(nb_object_inside(&m, left) && !nb_object_inside(&m, far), "merge inside");
	tap_ok(!nb_object_inside(&in, left) && nb_object_inside(&in, mid), "intersection inside");

	/* difference { A B } = intersection { A, inverse B } */
	b.inverse = 1;
	struct nb_object d = csg(NB_SHAPE_INTERSECTION, kids, 2);
	expect_x(&d, (double[]){3.5, 4.5}, 2, "difference A - B");
	tap_ok(near3(nb_object_normal(&st.v[0]), nb_v3(-1, 0, 0)), "difference: A's normal outward");
	tap_ok(near3(nb_object_normal(&st.v[1]), nb_v3(1, 0, 0)),
	       "difference: the cut (B's surface) faces out of A - B");
	tap_ok(nb_object_inside(&d, left) && !nb_object_inside(&d, mid) && !nb_object_inside(&d, far),
	       "difference inside");
	/* tmax cuts before filtering changes nothing that is kept. */
	struct nb_ray r = {nb_v3(-5, 0, 0), nb_v3(1, 0, 0)};
	st.n = 0;
	tap_ok(nb_object_intersect(&d, &r, 4.0, &st) == 1 && st.v[0].t == 3.5,
	       "difference with tmax 4: one hit");
	b.inverse = 0;

	/* inverse union = intersection of inverted children: the outer shell, inside-out. */
	u.inverse = 1;
	expect_x(&u, (double[]){3.5, 6.5}, 2, "inverse union keeps the outer shell");
	tap_ok(near3(nb_object_normal(&st.v[0]), nb_v3(1, 0, 0)), "inverse union: normal points in");
	tap_ok(!nb_object_inside(&u, mid) && nb_object_inside(&u, far), "inverse union inside");
	/* inverse intersection = merge of inverted children: the lens, inside-out. */
	in.inverse = 1;
	expect_x(&in, (double[]){4.5, 5.5}, 2, "inverse intersection keeps the lens");
	tap_ok(!nb_object_inside(&in, mid) && nb_object_inside(&in, left), "inverse intersection inside");
	m.inverse = 1;
	expect_x(&m, (double[]){3.5, 6.5}, 2, "inverse merge keeps the outer shell");
	tap_ok(!nb_object_inside(&m, mid) && nb_object_inside(&m, far), "inverse merge inside");
}

/* difference { box, union { two spheres } }: the inverted union becomes an intersection of
 * inverted spheres, so overlapping holes cut cleanly. */
static void test_nested(void)
{
	struct nb_object bx = box(nb_v3(-2, -1, -1), nb_v3(2, 1, 1));
	struct nb_object a = sphere(-0.5, 0, 0, 0.75), b = sphere(0.5, 0, 0, 0.75);
	struct nb_object *pair[2] = {&a, &b};
	struct nb_object holes = csg(NB_SHAPE_UNION, pair, 2);
	holes.inverse = 1;
	struct nb_object *kids[2] = {&bx, &holes};
	struct nb_object d = csg(NB_SHAPE_INTERSECTION, kids, 2);
	/* Box faces at x = -2, 2 (t 3, 7); hole walls at x = -1.25 and 1.25 (t 3.75, 6.25);
	 * the spheres' inner crossings at x = -0.25 and 0.25 lie inside the other hole. */
	expect_x(&d, (double[]){3, 3.75, 6.25, 7}, 4, "box minus a union of spheres");
	tap_ok(nb_object_inside(&d, nb_v3(1.5, 0, 0)) && !nb_object_inside(&d, nb_v3(0, 0, 0)),
	       "box minus spheres: inside");
	tap_ok(near3(nb_object_normal(&st.v[1]), nb_v3(1, 0, 0)), "hole wall faces into the hole");

	/* The same hole with merge: the union (not inverted) is kept whole. */
	holes.inverse = 0;
	struct nb_object u = csg(NB_SHAPE_UNION, kids, 2);
	expect_x(&u, (double[]){3, 3.75, 4.75, 5.25, 6.25, 7}, 6, "union of box and spheres");
	struct nb_object m = csg(NB_SHAPE_MERGE, kids, 2);
	expect_x(&m, (double[]){3, 7}, 2, "merge of box and spheres");
}

/* Half-spaces: a hemisphere cut by a plane, and bounds of plane intersections. */
static void test_planes(void)
{
	struct nb_object s = sphere(0, 0, 0, 1);
	struct nb_object p = plane(nb_v3(0, 1, 0), 0);
	p.inverse = 1; /* difference { sphere plane{y,0} }: keep y > 0 */
	struct nb_object *kids[2] = {&s, &p};
	struct nb_object h = csg(NB_SHAPE_INTERSECTION, kids, 2);
	int n = hits(&h, nb_v3(0, 5, 0), nb_v3(0, -1, 0));
	tap_ok(n == 2 && st.v[0].t == 4 && st.v[1].t == 5, "hemisphere: top and cut");
	tap_ok(n == 2 && near3(nb_object_normal(&st.v[1]), nb_v3(0, -1, 0)),
	       "hemisphere: the cut faces down, out of the solid");
	tap_ok(h.bbox.lo.y >= -1 - 1e-6 && h.bbox.hi.y <= 1 + 1e-6 && isfinite(h.bbox.lo.x),
	       "hemisphere: bounded by the sphere");

	/* intersection { plane{y,1} box{-5,5} } is bounded by y <= 1. */
	struct nb_object q = plane(nb_v3(0, 1, 0), 1);
	struct nb_object bx = box(nb_v3(-5, -5, -5), nb_v3(5, 5, 5));
	struct nb_object *k2[2] = {&q, &bx};
	struct nb_object cut = csg(NB_SHAPE_INTERSECTION, k2, 2);
	tap_ok(fabs(cut.bbox.hi.y - 1) < 1e-6 && fabs(cut.bbox.lo.y + 5) < 1e-6,
	       "plane cuts the box's bounds: y in [-5, 1]");
	/* Inverted: y >= 1. */
	q.inverse = 1;
	nb_object_update_bbox(&cut);
	tap_ok(fabs(cut.bbox.lo.y - 1) < 1e-6 && fabs(cut.bbox.hi.y - 5) < 1e-6,
	       "inverse plane cuts the other side: y in [1, 5]");
	/* A plane alone in an intersection stays unbounded; a union with a plane too. */
	struct nb_object *k1[1] = {&q};
	struct nb_object lone = csg(NB_SHAPE_INTERSECTION, k1, 1);
	tap_ok(isinf(lone.bbox.hi.x), "intersection of one plane: unbounded");
	struct nb_object un = csg(NB_SHAPE_UNION, k2, 2);
	tap_ok(isinf(un.bbox.hi.x), "union with a plane: unbounded");
	/* Disjoint intersection: nothing to bound. */
	struct nb_object s1 = sphere(-3, 0, 0, 1), s2 = sphere(3, 0, 0, 1);
	struct nb_object *k3[2] = {&s1, &s2};
	struct nb_object none = csg(NB_SHAPE_INTERSECTION, k3, 2);
	tap_ok(none.bbox.lo.x > none.bbox.hi.x, "disjoint intersection: empty bounds");
	tap_ok(hits(&none, nb_v3(-5, 0, 0), nb_v3(1, 0, 0)) == 0, "disjoint intersection: no hits");
	/* Union bounds enclose both children. */
	struct nb_object two = csg(NB_SHAPE_UNION, k3, 2);
	tap_ok(two.bbox.lo.x <= -4 && two.bbox.hi.x >= 4 && two.bbox.hi.y < 1.01,
	       "union bounds enclose both spheres");
}

/* ---- random trees: surviving crossings alternate in and out ---- */

static uint64_t rng = 0x2545f4914f6cdd1dull;
static double rnd(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }

#define POOL 64
static struct nb_object pool[POOL];
static struct nb_object *kid_ptrs[POOL];
static int used;

static struct nb_object *leaf(void)
{
	struct nb_object *o = &pool[used++];
	if (rnd() < 0.5)
		*o = sphere(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(0.4, 1.2));
	else {
		nb_vec3 c = nb_v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
		nb_vec3 h = nb_v3(rnd_in(0.3, 1), rnd_in(0.3, 1), rnd_in(0.3, 1));
		*o = box(nb_v3_sub(c, h), nb_v3_add(c, h));
	}
	o->inverse = rnd() < 0.3;
	return o;
}

/* Merge, intersection and difference nodes only: their surfaces separate in from out.
 * (A union keeps inner surfaces, so its crossings need not alternate.) */
static struct nb_object *tree(int depth)
{
	if (depth == 0 || rnd() < 0.3)
		return leaf();
	struct nb_object *a = tree(depth - 1), *b = tree(depth - 1);
	struct nb_object *o = &pool[used++];
	struct nb_object **k = &kid_ptrs[used];
	k[0] = a;
	k[1] = b;
	used++;
	*o = csg(rnd() < 0.5 ? NB_SHAPE_MERGE : NB_SHAPE_INTERSECTION, k, 2);
	o->inverse = rnd() < 0.3;
	return o;
}

static void test_random_parity(void)
{
	int lines = 0, crossings = 0, bad = 0;
	for (int trial = 0; trial < 400; trial++) {
		used = 0;
		struct nb_object *root = tree(3);
		nb_object_update_bbox(root);
		for (int k = 0; k < 20; k++) {
			nb_vec3 from = nb_v3(rnd_in(-8, 8), rnd_in(-8, 8), 8);
			nb_vec3 to = nb_v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
			nb_vec3 dir = nb_v3_norm(nb_v3_sub(to, from));
			int n = hits(root, from, dir);
			if (n == 0)
				continue;
			lines++;
			struct nb_ray r = {from, dir};
			int in = nb_object_inside(root, from);
			for (int h = 0; h < n; h++) {
				in = !in;
				double next = h + 1 < n ? st.v[h + 1].t : st.v[h].t + 1.0;
				if (next - st.v[h].t < 1e-6)
					break; /* coincident surfaces: parity is ambiguous */
				crossings++;
				nb_vec3 mid = nb_ray_at(&r, 0.5 * (st.v[h].t + next));
				if (nb_object_inside(root, mid) != in) {
					if (getenv("CSG_DEBUG")) {
						printf("# trial %d line %d crossing %d of %d, t=%.17g next %.17g\n", trial, k, h, n, st.v[h].t, next);
						for (int q = 0; q < n; q++) printf("#   t=%.17g obj kind %d inv %d part %x\n", st.v[q].t, st.v[q].obj->kind, st.v[q].obj->inverse, st.v[q].part);
					}
					bad++;
					break;
				}
			}
		}
	}
	tap_ok(lines > 1500 && crossings > 3000, "random CSG: %d lines, %d crossings", lines,
	       crossings);
	tap_ok(bad == 0, "random CSG: inside tests agree with surviving crossings (%d disagree)", bad);
}


/* ---- clipped_by and bounded_by ---- */

static void test_clip(void)
{
	/* The unit sphere clipped to y <= 0 by a plane: only the lower half of the surface
	 * is left, and only the lower half of the solid is inside (POV-Ray's Inside_Object). */
	struct nb_object s = sphere(0, 0, 0, 1), p = plane(nb_v3(0, 1, 0), 0);
	struct nb_object *clips[1] = {&p};
	s.clip = clips;
	s.n_clip = 1;
	tap_ok(hits(&s, nb_v3(0, 5, 0), nb_v3(0, -1, 0)) == 1 && fabs(st.v[0].t - 6) < 1e-12,
	       "clipped sphere: the upper hit is cut away");
	tap_ok(hits(&s, nb_v3(-5, -0.5, 0), nb_v3(1, 0, 0)) == 2, "clipped sphere: lower chord kept");
	tap_ok(!nb_object_inside(&s, nb_v3(0, 0.5, 0)) && nb_object_inside(&s, nb_v3(0, -0.5, 0)),
	       "clipped sphere: inside only below the clip plane");
	/* Inverting the object leaves its clip alone: outside the sphere and below the plane. */
	s.inverse = 1;
	tap_ok(nb_object_inside(&s, nb_v3(3, -0.5, 0)) && !nb_object_inside(&s, nb_v3(3, 0.5, 0)) &&
	       !nb_object_inside(&s, nb_v3(0, -0.5, 0)), "inverse clipped sphere keeps its clip");
	s.inverse = 0;
	/* An inverted clip object keeps the other side. */
	p.inverse = 1;
	tap_ok(hits(&s, nb_v3(0, 5, 0), nb_v3(0, -1, 0)) == 1 && fabs(st.v[0].t - 4) < 1e-12,
	       "clipped by an inverted plane: the lower hit is cut away");
	p.inverse = 0;
	nb_object_update_bbox(&s);
	tap_ok(s.bbox.hi.y < 1e-6 && s.bbox.lo.y < -0.99, "clipped sphere: bbox shrinks to the clip's solid");

	/* A clipped quadric is bounded by its clip box. */
	struct nb_object q;
	memset(&q, 0, sizeof q);
	q.kind = NB_SHAPE_QUADRIC;
	q.u.quadric.sq = nb_v3(1, 0, 1);
	q.u.quadric.k = -1;
	struct nb_object b = box(nb_v3(-2, -1, -2), nb_v3(2, 1, 2));
	struct nb_object *qc[1] = {&b};
	q.clip = qc;
	q.n_clip = 1;
	nb_object_update_bbox(&q);
	tap_ok(!nb_bbox_is_infinite(q.bbox) && q.bbox.hi.y < 1.01 && q.bbox.lo.y > -1.01,
	       "clipped quadric: finite bbox");
	tap_ok(hits(&q, nb_v3(-5, 0, 0), nb_v3(1, 0, 0)) == 2 && hits(&q, nb_v3(-5, 1.5, 0), nb_v3(1, 0, 0)) == 0,
	       "clipped quadric: hits only inside the clip box");

	/* Clipping a CSG filters its surviving hits. */
	struct nb_object a = sphere(-0.5, 0, 0, 1), c = sphere(0.5, 0, 0, 1);
	struct nb_object *kids[2] = {&a, &c};
	struct nb_object u = csg(NB_SHAPE_UNION, kids, 2);
	struct nb_object cut = plane(nb_v3(1, 0, 0), 0);
	struct nb_object *uc[1] = {&cut};
	u.clip = uc;
	u.n_clip = 1;
	double want[2] = {3.5, 4.5};
	expect_x(&u, want, 2, "clipped union (x <= 0)");
}

static void test_bound(void)
{
	/* A sphere bounded by a smaller box: rays that miss the box miss the sphere; rays that
	 * hit the box, or start inside it, see every hit of the sphere (POV-Ray's Ray_In_Bound). */
	struct nb_object s = sphere(0, 0, 0, 1), b = box(nb_v3(-0.5, -0.5, -0.5), nb_v3(0.5, 0.5, 0.5));
	struct nb_object *bounds[1] = {&b};
	s.bound = bounds;
	s.n_bound = 1;
	tap_ok(hits(&s, nb_v3(0.8, 0, -5), nb_v3(0, 0, 1)) == 0, "bounded sphere: ray missing the bound misses");
	tap_ok(hits(&s, nb_v3(0, 0, -5), nb_v3(0, 0, 1)) == 2 && fabs(st.v[0].t - 4) < 1e-12,
	       "bounded sphere: ray through the bound sees the sphere's own hits");
	tap_ok(hits(&s, nb_v3(0, 0, 0), nb_v3(1, 0, 0)) == 1, "bounded sphere: origin inside the bound");
	/* The bound is behind the ray: no hit at depth >= 1e-4 and the origin is outside. */
	tap_ok(hits(&s, nb_v3(0.9, 0, 0), nb_v3(1, 0, 0)) == 0, "bounded sphere: bound behind the ray");
	tap_ok(nb_object_inside(&s, nb_v3(0.8, 0, 0)), "bounded sphere: bounds do not change inside");
	nb_object_update_bbox(&s);
	tap_ok(fabs(s.bbox.hi.x - 0.5) < 1e-6, "bounded sphere: the bound's smaller box is taken");
	/* Once Link_To_Frame dropped the test, only the box remains. */
	s.bound_bbox_only = 1;
	tap_ok(hits(&s, nb_v3(0.9, 0, 0), nb_v3(1, 0, 0)) == 1, "bbox-only bound: no ray test");
	nb_object_update_bbox(&s);
	tap_ok(fabs(s.bbox.hi.x - 0.5) < 1e-6, "bbox-only bound: the box is kept");
	/* A larger bound leaves the object's own box. */
	struct nb_object big = box(nb_v3(-5, -5, -5), nb_v3(5, 5, 5));
	struct nb_object *bb[1] = {&big};
	s.bound = bb;
	nb_object_update_bbox(&s);
	tap_ok(s.bbox.hi.x < 1.01, "bounded sphere: a larger bound keeps the sphere's box");
}

int main(void)
{
	nb_isect_stack_init(&st);
	test_two_spheres();
	test_nested();
	test_planes();
	test_random_parity();
	test_clip();
	test_bound();
	nb_isect_stack_release(&st);
	return tap_done();
}
