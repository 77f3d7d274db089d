/* test_bvh.c: the first hit through the BVH equals brute force over every top-level object,
 * for 10 000 random rays (camera-like, shadow rays with no_shadow objects, and rays leaving
 * surfaces, where the minimum depths matter) over a few hundred random objects: primitives,
 * transformed primitives, CSG, planes, a top-level union that the BVH splits, and
 * primitives bounded_by a smaller sphere, whose camera box is then smaller than their
 * shadow box (shadow rays ignore bounded_by). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "scene/shape_int.h"
#include "tap.h"

#define N_OBJECTS 300
#define N_RAYS 10000

static uint64_t rng = 0x853c49e6748fea9bull;
static double rnd(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }
static nb_vec3 rnd_vec(double a, double b) { return nb_v3(rnd_in(a, b), rnd_in(a, b), rnd_in(a, b)); }
static nb_vec3 rnd_unit(void)
{
	for (;;) {
		nb_vec3 v = rnd_vec(-1, 1);
		double l = nb_v3_len(v);
		if (l > 0.1 && l <= 1)
			return nb_v3_scale(v, 1.0 / l);
	}
}

/* Everything lives in this pool, like a scene's arena. */
static struct nb_object pool[4 * N_OBJECTS];
static struct nb_object *kids[4 * N_OBJECTS];
static struct nb_transform trans[N_OBJECTS];
static int n_pool, n_kids, n_trans;

static struct nb_object *new_obj(enum nb_shape_kind k)
{
	struct nb_object *o = &pool[n_pool++];
	memset(o, 0, sizeof *o);
	o->kind = k;
	return o;
}

static const struct nb_transform *rnd_transform(nb_vec3 at)
{
	struct nb_transform *t = &trans[n_trans++], s, r, m;
	nb_transform_scale(&s, rnd_vec(0.4, 1.6));
	nb_transform_rotate(&r, rnd_vec(-180, 180));
	nb_transform_compose(&m, &s, &r);
	nb_transform_translate(&s, at);
	nb_transform_compose(t, &m, &s);
	return t;
}

/* A primitive about the size `size` near `c`. */
static struct nb_object *primitive(nb_vec3 c, double size)
{
	struct nb_object *o;
	int kind = (int)(rnd() * 6);
	switch (kind) {
	case 0:
		o = new_obj(NB_SHAPE_SPHERE);
		o->u.sphere.center = c;
		o->u.sphere.radius = size;
		break;
	case 1:
		o = new_obj(NB_SHAPE_BOX);
		o->u.box.lo = nb_v3_sub(c, rnd_vec(0.2 * size, size));
		o->u.box.hi = nb_v3_add(c, rnd_vec(0.2 * size, size));
		break;
	case 2:
		o = new_obj(NB_SHAPE_CYLINDER);
		o->u.cylinder.base = nb_v3_sub(c, nb_v3_scale(rnd_unit(), size));
		o->u.cylinder.cap = nb_v3_add(c, nb_v3_scale(rnd_unit(), size));
		o->u.cylinder.radius = rnd_in(0.2, 0.6) * size;
		o->u.cylinder.open = rnd() < 0.3;
		break;
	case 3:
		o = new_obj(NB_SHAPE_CONE);
		o->u.cone.base = nb_v3_sub(c, nb_v3_scale(rnd_unit(), size));
		o->u.cone.cap = nb_v3_add(c, nb_v3_scale(rnd_unit(), size));
		o->u.cone.base_radius = rnd_in(0, 0.7) * size;
		o->u.cone.cap_radius = rnd_in(0, 0.7) * size;
		break;
	case 4:
		o = new_obj(NB_SHAPE_TORUS);
		o->u.torus.major = 0.7 * size;
		o->u.torus.minor = rnd_in(0.1, 0.3) * size;
		o->trans = rnd_transform(c);
		return o;
	default:
		o = new_obj(NB_SHAPE_DISC);
		o->u.disc.center = c;
		o->u.disc.normal = rnd_unit();
		o->u.disc.radius = size;
		o->u.disc.hole_radius = rnd_in(0, 0.5) * size;
		break;
	}
	if (rnd() < 0.3) {
		/* Move the local shape to the origin's neighbourhood and transform it back. */
		o->trans = rnd_transform(nb_v3(0, 0, 0));
	}
	return o;
}

static struct nb_object *csg_of(enum nb_shape_kind k, int n, nb_vec3 c, double size)
{
	struct nb_object *o = new_obj(k);
	o->u.csg.children = &kids[n_kids];
	o->u.csg.n = n;
	for (int i = 0; i < n; i++) {
		struct nb_object *p;
		/* No discs in intersections: POV-Ray bounds those by the disc's thin box, which
		 * drops hits a brute-force test finds (tests/pov/csg_disc_bbox.pov covers it). */
		do
			p = primitive(nb_v3_add(c, rnd_vec(-0.5 * size, 0.5 * size)), size);
		while (k == NB_SHAPE_INTERSECTION && p->kind == NB_SHAPE_DISC);
		p->inverse = i > 0 && rnd() < 0.4;
		kids[n_kids++] = p;
	}
	return o;
}

static struct nb_object *objects[N_OBJECTS];
static int n_bounded;

static void build_scene(void)
{
	int n = 0;
	struct nb_object *p = new_obj(NB_SHAPE_PLANE);
	p->u.plane.normal = nb_v3(0, 1, 0);
	p->u.plane.distance = -12;
	objects[n++] = p;
	p = new_obj(NB_SHAPE_PLANE);
	p->u.plane.normal = nb_v3(0.3, 0.2, 1);
	p->u.plane.distance = 40;
	p->no_shadow = 1;
	objects[n++] = p;
	/* A top-level union (split by the BVH), itself no_shadow in part. */
	struct nb_object *u = csg_of(NB_SHAPE_UNION, 3, nb_v3(0, 0, 0), 2);
	u->u.csg.children[1]->no_shadow = 1;
	objects[n++] = u;
	struct nb_object *u2 = csg_of(NB_SHAPE_UNION, 2, nb_v3(3, 3, 3), 1.5);
	u2->no_shadow = 1;
	objects[n++] = u2;
	while (n < N_OBJECTS) {
		nb_vec3 c = rnd_vec(-10, 10);
		double size = rnd_in(0.2, 1.2);
		double pick = rnd();
		struct nb_object *o;
		if (pick < 0.15)
			o = csg_of(pick < 0.05 ? NB_SHAPE_MERGE : NB_SHAPE_INTERSECTION, 2, c, size);
		else
			o = primitive(c, size);
		if (rnd() < 0.1 && o->kind != NB_SHAPE_MERGE &&
		    o->kind != NB_SHAPE_INTERSECTION) {
			struct nb_object *b = new_obj(NB_SHAPE_SPHERE);
			b->u.sphere.center = c;
			b->u.sphere.radius = 0.6 * size;
			kids[n_kids] = b;
			o->bound = &kids[n_kids++];
			o->n_bound = 1;
			n_bounded++;
		}
		o->no_shadow = rnd() < 0.1;
		objects[n++] = o;
	}
	for (int i = 0; i < n; i++)
		nb_object_update_bbox(objects[i]);
}

/* ---- brute force: the definition ---- */

struct best {
	double t;
	struct nb_isect hit;
	int found;
};

static struct nb_isect_stack st;

static void brute_object(const struct nb_object *o, const struct nb_ray *r, double tmax,
			 int shadow, int no_shadow, struct best *b)
{
	no_shadow |= o->no_shadow;
	if (o->kind == NB_SHAPE_UNION && !o->inverse) {
		for (int i = 0; i < o->u.csg.n; i++)
			brute_object(o->u.csg.children[i], r, tmax, shadow, no_shadow, b);
		return;
	}
	if (shadow && no_shadow)
		return;
	st.n = 0;
	nb_object_intersect_flip(o, r, tmax, shadow ? NB_FLIP_SHADOW : 0, &st);
	for (int i = 0; i < st.n; i++) {
		double t = st.v[i].t;
		int deep = shadow ? t > 1e-3 : t >= 1e-4;
		if (deep && t < b->t) {
			b->t = t;
			b->hit = st.v[i];
			b->found = 1;
		}
	}
}

static int brute(const struct nb_ray *r, double tmax, int shadow, struct nb_isect *hit)
{
	struct best b;
	memset(&b, 0, sizeof b);
	b.t = tmax;
	for (int i = 0; i < N_OBJECTS; i++)
		brute_object(objects[i], r, tmax, shadow, 0, &b);
	*hit = b.hit;
	return b.found;
}

/* ---- rays ---- */

static struct nb_ray rays[N_RAYS];
static double tmaxes[N_RAYS];
static int shadows[N_RAYS];

static void make_rays(void)
{
	for (int i = 0; i < N_RAYS; i++) {
		int kind = i % 4;
		tmaxes[i] = INFINITY;
		shadows[i] = 0;
		if (kind == 0) {
			/* Camera-like: from outside, towards the cluster. */
			nb_vec3 o = nb_v3(rnd_in(-3, 3), rnd_in(-3, 3), -30);
			rays[i] = (struct nb_ray){o, nb_v3_norm(nb_v3_sub(rnd_vec(-10, 10), o))};
		} else if (kind == 1) {
			/* From inside the cluster, anywhere. */
			rays[i] = (struct nb_ray){rnd_vec(-11, 11), rnd_unit()};
		} else {
			/* Leaving a surface: start where a random ray hit something. */
			struct nb_ray r = {rnd_vec(-11, 11), rnd_unit()};
			struct nb_isect h;
			if (brute(&r, INFINITY, 0, &h))
				r.o = h.p;
			r.d = rnd_unit();
			rays[i] = r;
			if (kind == 3) {
				/* A shadow ray towards a "light" at a finite distance. */
				shadows[i] = 1;
				tmaxes[i] = rnd_in(0.5, 25);
			}
		}
	}
}

int main(void)
{
	nb_isect_stack_init(&st);
	build_scene();
	make_rays();

	struct nb_bvh *empty = nb_bvh_build(NULL, 0);
	struct nb_isect h;
	tap_ok(empty && nb_bvh_first_hit(empty, &rays[0], INFINITY, 0, &h, &st) == 0,
	       "an empty BVH exists and finds nothing");
	nb_bvh_free(empty);

	struct nb_bvh *bvh = nb_bvh_build(objects, N_OBJECTS);
	tap_ok(bvh != NULL, "BVH over %d objects, %d of them bounded_by", N_OBJECTS, n_bounded);

	static int want_found[N_RAYS];
	static struct nb_isect want[N_RAYS];
	clock_t c0 = clock();
	for (int i = 0; i < N_RAYS; i++)
		want_found[i] = brute(&rays[i], tmaxes[i], shadows[i], &want[i]);
	clock_t c1 = clock();
	int found_mismatch = 0, t_mismatch = 0, obj_mismatch = 0, n_found = 0, n_min_depth = 0;
	struct nb_isect_stack scratch;
	nb_isect_stack_init(&scratch);
	for (int i = 0; i < N_RAYS; i++) {
		int f = nb_bvh_first_hit(bvh, &rays[i], tmaxes[i], shadows[i], &h, &scratch);
		if (f != want_found[i]) {
			found_mismatch++;
			continue;
		}
		if (!f)
			continue;
		n_found++;
		if (h.t != want[i].t)
			t_mismatch++;
		else if (h.obj != want[i].obj)
			obj_mismatch++;
		n_min_depth += h.t < 2e-3;
	}
	clock_t c2 = clock();
	printf("# brute force %.3f s, BVH %.3f s; %d of %d rays hit\n",
	       (double)(c1 - c0) / CLOCKS_PER_SEC, (double)(c2 - c1) / CLOCKS_PER_SEC, n_found, N_RAYS);
	tap_ok(n_found > N_RAYS / 3, "a good share of rays hit something (%d)", n_found);
	tap_ok(found_mismatch == 0, "BVH finds a hit exactly when brute force does (%d differ)",
	       found_mismatch);
	tap_ok(t_mismatch == 0, "BVH first hit at the same t (%d differ)", t_mismatch);
	tap_ok(obj_mismatch == 0, "BVH first hit on the same object (%d differ)", obj_mismatch);
	tap_ok(scratch.n == 0, "scratch stack left empty");

	/* Minimum depths: a ray leaving a sphere's surface ignores the hit at its origin, and a
	 * shadow ray ignores hits up to 1e-3. */
	struct nb_object s;
	memset(&s, 0, sizeof s);
	s.kind = NB_SHAPE_SPHERE;
	s.u.sphere.radius = 1;
	nb_object_update_bbox(&s);
	struct nb_object *one[1] = {&s};
	struct nb_bvh *b1 = nb_bvh_build(one, 1);
	struct nb_ray r = {nb_v3(0, 0, -1 - 5e-5), nb_v3(0, 0, 1)};
	int f = nb_bvh_first_hit(b1, &r, INFINITY, 0, &h, &scratch);
	tap_ok(f == 1 && fabs(h.t - (2 + 5e-5)) < 1e-9, "hit closer than 1e-4 skipped (t %g)", h.t);
	r.o = nb_v3(0, 0, -1 - 5e-4);
	f = nb_bvh_first_hit(b1, &r, INFINITY, 0, &h, &scratch);
	tap_ok(f == 1 && fabs(h.t - 5e-4) < 1e-9, "hit at 5e-4 kept for a camera ray");
	f = nb_bvh_first_hit(b1, &r, INFINITY, 1, &h, &scratch);
	tap_ok(f == 1 && fabs(h.t - (2 + 5e-4)) < 1e-9, "hit at 5e-4 skipped for a shadow ray");
	f = nb_bvh_first_hit(b1, &r, 1.0, 1, &h, &scratch);
	tap_ok(f == 0, "nothing before tmax 1 for that shadow ray");
	s.no_shadow = 1;
	nb_bvh_free(b1);
	b1 = nb_bvh_build(one, 1);
	r.o = nb_v3(0, 0, -5);
	tap_ok(nb_bvh_first_hit(b1, &r, INFINITY, 1, &h, &scratch) == 0 &&
	       nb_bvh_first_hit(b1, &r, INFINITY, 0, &h, &scratch) == 1,
	       "no_shadow: invisible to shadow rays only");
	nb_bvh_free(b1);

	nb_bvh_free(bvh);
	nb_isect_stack_release(&scratch);
	nb_isect_stack_release(&st);
	return tap_done();
}
