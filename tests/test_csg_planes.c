/* test_csg_planes.c: intersections of planes (csg_planes.c, csg_hull.c). The fast path
 * must keep exactly the hits of the plain rule (every child's hits, kept where inside
 * every other child): the same count, order and values, on random polyhedra of
 * transformed, inverted planes mixed with other shapes, for rays through, near and along
 * their faces, edges and vertices. And the box of a closed polyhedron is finite and holds
 * it, an open one's is infinite. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "scene/shape.h"
#include "scene/shape_int.h"
#include "tap.h"

static struct nb_isect_stack st, ref;

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static double rnd(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }

#define MAXC 24
static struct nb_object kids[MAXC];
static struct nb_object *kid_ptr[MAXC];
static struct nb_transform trans[MAXC];

static void make_plane(struct nb_object *o, nb_vec3 n, double d)
{
	memset(o, 0, sizeof *o);
	o->kind = NB_SHAPE_PLANE;
	o->u.plane.normal = nb_v3_norm(n);
	o->u.plane.distance = d;
}

/* Random unit-ish direction. */
static nb_vec3 rnd_dir(void)
{
	for (;;) {
		nb_vec3 v = nb_v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
		double l = nb_v3_dot(v, v);
		if (l > 0.01 && l <= 1)
			return nb_v3_scale(v, 1 / sqrt(l));
	}
}

/* A polyhedron of n planes around the origin, each with its own transform; some planes
 * axis-aligned and without a transform, and optionally a sphere child. */
static struct nb_object polyhedron(int n, int with_sphere)
{
	for (int i = 0; i < n; i++) {
		struct nb_object *o = &kids[i];
		kid_ptr[i] = o;
		if (with_sphere && i == n - 1) {
			memset(o, 0, sizeof *o);
			o->kind = NB_SHAPE_SPHERE;
			o->u.sphere.radius = rnd_in(0.8, 1.5);
			continue;
		}
		if (rnd() < 0.2) {
			int k = (int)(rnd() * 3);
			nb_vec3 e = nb_v3(k == 0, k == 1, k == 2);
			make_plane(o, rnd() < 0.5 ? e : nb_v3_neg(e), rnd_in(0.5, 1.5));
			continue;
		}
		make_plane(o, nb_v3(0, 0, rnd() < 0.5 ? 1 : -1), rnd_in(0.5, 1.5));
		struct nb_transform r, s, t;
		nb_transform_rotate(&r, nb_v3(rnd_in(-180, 180), rnd_in(-180, 180), rnd_in(-180, 180)));
		nb_transform_scale(&s, nb_v3(rnd_in(0.5, 2), rnd_in(0.5, 2), rnd_in(0.5, 2)));
		nb_transform_translate(&t, nb_v3(rnd_in(-0.3, 0.3), rnd_in(-0.3, 0.3), rnd_in(-0.3, 0.3)));
		nb_transform_compose(&trans[i], &s, &r);
		nb_transform_compose(&trans[i], &trans[i], &t);
		o->trans = &trans[i];
		if (rnd() < 0.15) { /* inverted: an outer plane keeps the far side */
			o->inverse = 1;
			o->u.plane.distance = -rnd_in(2.5, 4);
		}
	}
	struct nb_object c;
	memset(&c, 0, sizeof c);
	c.kind = NB_SHAPE_INTERSECTION;
	c.u.csg.children = kid_ptr;
	c.u.csg.n = n;
	nb_object_update_bbox(&c);
	return c;
}

/* The plain rule, by hand. */
static int reference(const struct nb_object *o, const struct nb_ray *r, int flip)
{
	int inv = o->inverse ^ NB_FLIP_INV(flip);
	ref.n = 0;
	for (int i = 0; i < o->u.csg.n; i++) {
		int start = ref.n;
		nb_object_intersect_flip(o->u.csg.children[i], r, INFINITY,
					 inv | (flip & ~1) | NB_FLIP_CHILD, &ref);
		int keep = start;
		for (int h = start; h < ref.n; h++) {
			int in = 1;
			for (int j = 0; j < o->u.csg.n && in; j++)
				if (j != i)
					in = nb_object_inside_flip(o->u.csg.children[j], ref.v[h].p, inv);
			if (in)
				ref.v[keep++] = ref.v[h];
		}
		ref.n = keep;
	}
	return ref.n;
}

static int same_hits(void)
{
	if (st.n != ref.n)
		return 0;
	for (int h = 0; h < st.n; h++)
		if (st.v[h].t != ref.v[h].t || st.v[h].obj != ref.v[h].obj ||
		    st.v[h].part != ref.v[h].part)
			return 0;
	return 1;
}

static int inside_box(struct nb_bbox b, nb_vec3 p)
{
	return p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y && p.z >= b.lo.z &&
	       p.z <= b.hi.z;
}

static void test_random(void)
{
	int rays = 0, kept = 0, differ = 0, outside = 0, closed = 0;
	for (int trial = 0; trial < 300; trial++) {
		int n = 4 + (int)(rnd() * 17);
		struct nb_object poly = polyhedron(n, trial % 5 == 0);
		int finite = !nb_bbox_is_infinite(poly.shadow_bbox);
		closed += finite;
		for (int k = 0; k < 60; k++) {
			struct nb_ray r;
			/* Rays at random, and rays aimed at points on the surface found so far
			 * (grazing edges and vertices happen there). */
			r.o = nb_v3_scale(rnd_dir(), rnd_in(2, 6));
			nb_vec3 at = nb_v3_scale(rnd_dir(), rnd_in(0, 1.2));
			if (k % 3 == 1 && ref.n > 0)
				at = ref.v[0].p;
			if (k % 3 == 2 && ref.n > 0) { /* from the surface along it, roughly */
				r.o = ref.v[0].p;
				at = nb_v3_add(r.o, rnd_dir());
			}
			r.d = nb_v3_norm(nb_v3_sub(at, r.o));
			if (k % 7 == 0)
				r.d = nb_v3_scale(r.d, rnd_in(0.3, 3)); /* not unit length */
			int flip = (k % 4 == 0) ? NB_FLIP_SHADOW : 0;
			st.n = 0;
			nb_csg_intersect(&poly, &r, INFINITY, flip, &st);
			reference(&poly, &r, flip);
			rays++;
			kept += st.n;
			differ += !same_hits();
			if (finite)
				for (int h = 0; h < st.n; h++)
					outside += !inside_box(poly.shadow_bbox, st.v[h].p);
		}
	}
	tap_ok(rays == 18000 && kept > 5000, "random polyhedra: %d rays, %d hits kept", rays, kept);
	tap_ok(differ == 0, "random polyhedra: the same hits as the plain rule (%d rays differ)",
	       differ);
	tap_ok(closed > 100, "random polyhedra: %d of 300 closed (finite box)", closed);
	tap_ok(outside == 0, "random polyhedra: every kept hit inside the box (%d outside)", outside);
}

/* A cube of six planes turned 45 degrees about z: the box is +-sqrt(2) in x and y. */
static void test_hull(void)
{
	static struct nb_transform rot;
	nb_transform_rotate(&rot, nb_v3(0, 0, 45));
	nb_vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
	for (int i = 0; i < 6; i++) {
		make_plane(&kids[i], axes[i], 1);
		kids[i].trans = &rot;
		kid_ptr[i] = &kids[i];
	}
	struct nb_object c;
	memset(&c, 0, sizeof c);
	c.kind = NB_SHAPE_INTERSECTION;
	c.u.csg.children = kid_ptr;
	c.u.csg.n = 6;
	nb_object_update_bbox(&c);
	double s2 = sqrt(2.0);
	int ok = fabs(c.bbox.hi.x - s2) < 1e-4 && fabs(c.bbox.lo.y + s2) < 1e-4 &&
		 fabs(c.bbox.hi.z - 1) < 1e-4 && c.bbox.hi.x >= s2 && c.bbox.hi.z >= 1;
	tap_ok(ok, "turned cube of planes: box x in [%g, %g], z up to %g", c.bbox.lo.x,
	       c.bbox.hi.x, c.bbox.hi.z);
	tap_ok(!nb_bbox_is_infinite(c.shadow_bbox), "turned cube of planes: finite shadow box");
	c.u.csg.n = 5; /* without the bottom face: open downwards */
	nb_object_update_bbox(&c);
	tap_ok(nb_bbox_is_infinite(c.bbox), "five faces of the cube: unbounded");
	/* Inverted, the planes keep the outside: the solid is unbounded. */
	c.u.csg.n = 6;
	c.inverse = 1;
	nb_object_update_bbox(&c);
	struct nb_bbox sb = nb_csg_solid_bounds(&c, 0);
	tap_ok(nb_bbox_is_infinite(sb), "inverted cube of planes: unbounded solid");
}

int main(void)
{
	nb_isect_stack_init(&st);
	nb_isect_stack_init(&ref);
	test_hull();
	test_random();
	nb_isect_stack_release(&st);
	nb_isect_stack_release(&ref);
	return tap_done();
}
