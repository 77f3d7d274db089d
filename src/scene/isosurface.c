/* isosurface.c: POV-Ray 3.7's isosurface, the surface f(x, y, z) = threshold of a user
 * function inside a container (a box or a sphere), found along each ray by recursive
 * subdivision under a bound on the function's gradient (max_gradient).
 *
 * Everything is reproduced as POV-Ray 3.7 computes it (docs/povray-behaviour.md,
 * "Isosurfaces"):
 *  - the ray meets the container first (the box with POV-Ray's slab rules and face
 *    numbers, the sphere with its direction normalised in local space); the segment inside
 *    it is searched, from depth 0 when the ray starts inside;
 *  - closed (the default), the container's surface counts where the function is negative
 *    on it, so the solid is cut open by the container and shows its inside; `open` drops
 *    those faces, and the search then takes the sign the function has at the segment's
 *    start as "outside";
 *  - the search: on [t1, t2] with values f1, f2 (sign-adjusted so positive is "outside"),
 *    there can be no root when f1 + f2 >= max_gradient * |D| * (t2 - t1); otherwise the
 *    interval is halved, the near half searched first, down to intervals shorter than
 *    `accuracy`, where a root is where the far end is negative;
 *  - after a root the search goes on from 5 * accuracy beyond it with the sign turned,
 *    up to max_trace roots (all_intersections: 10);
 *  - a failed search is remembered per thread (POV-Ray's isosurface cache): the next
 *    search of the same isosurface skips at once when the smallest value sampled on the
 *    failed segment exceeds max_gradient times how far the new segment's ends are from the
 *    old one's. With a max_gradient that really bounds the function that only saves time,
 *    but with one too small it can drop surface, so it is kept, in POV-Ray's order of rays
 *    within a tile; a tile's first ray has no cache;
 *  - inside is f(p) - threshold <= 0 within the container; normals are forward
 *    differences with step `accuracy`, or the container's face normal on its faces.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pattern/function.h"
#include "scene/shape_int.h"

#define BOUND_HUGE 2.0e10
#define CLOSE_TOLERANCE 1.0e-6

/* std::min and std::max, as POV-Ray compares (a NaN goes as they let it). */
static inline double min2(double a, double b) { return b < a ? b : a; }
static inline double max2(double a, double b) { return a < b ? b : a; }

/* Container face numbers as POV-Ray's (0: no face, the function's own surface). */
enum { SIDE_NONE, SIDE_X0, SIDE_X1, SIDE_Y0, SIDE_Y1, SIDE_Z0, SIDE_Z1 };

/* The function at local point v (further parameters 0). */
static double eval_fn(const struct nb_object *o, nb_vec3 v)
{
	if (o->u.iso.density)
		return nb_density_eval(o->u.iso.density, v.x, v.y, v.z);
	return nb_function_eval_xyz(o->u.iso.fn, v.x, v.y, v.z);
}

/* POV-Ray's Vector_Function: f - threshold. */
static double value(const struct nb_object *o, nb_vec3 v)
{
	return eval_fn(o, v) - o->u.iso.threshold;
}

/* ---- the container ---- */

/* POV-Ray's Box::Intersect in local space (p, d not normalised): the depths where the ray
 * enters and leaves, with the faces (SIDE_NONE for an entry behind the origin). */
struct span {
	double t1, t2;
	int s1, s2;
};

/* One axis of the slab test; `k` is the axis, ad[] the direction's absolute components.
 * The tie-breaks between nearly equal depths prefer the face met most head-on, for the
 * y and z axes only, comparing with the face chosen so far (POV-Ray's rules, including
 * that a z face never replaces "no face"). */
static int slab(struct span *s, int k, double lo, double hi, double p, double dd, const double *ad)
{
	if (!(dd < -NB_EPSILON || dd > NB_EPSILON))
		return !(p < lo || p > hi);
	int neg = dd < 0;
	double t_far = ((neg ? lo : hi) - p) / dd, t_near = ((neg ? hi : lo) - p) / dd;
	int far_side = 1 + 2 * k + (neg ? 0 : 1), near_side = 1 + 2 * k + (neg ? 1 : 0);
	double close = k > 0 ? CLOSE_TOLERANCE : 0.0;
	if (t_far < s->t1)
		return 0;
	if (t_far <= s->t2 - close) {
		s->s2 = far_side;
		s->t2 = t_far;
	} else if (k > 0 && t_far <= s->t2 + close) {
		if (k == 1 ? ad[1] > ad[0] : (s->s2 != SIDE_NONE && s->s2 < SIDE_Z0 &&
					       ad[2] > ad[(s->s2 - 1) / 2]))
			s->s2 = far_side;
	}
	if (t_near >= s->t1 + close) {
		if (t_near > s->t2)
			return 0;
		s->s1 = near_side;
		s->t1 = t_near;
	} else if (k > 0 && t_near >= s->t1 - close) {
		if (k == 1 ? ad[1] > ad[0] : (s->s1 != SIDE_NONE && s->s1 < SIDE_Z0 &&
					       ad[2] > ad[(s->s1 - 1) / 2]))
			s->s1 = near_side;
	}
	return 1;
}

static int box_span(const struct nb_object *o, nb_vec3 p, nb_vec3 d, struct span *s)
{
	nb_vec3 lo = o->u.iso.lo, hi = o->u.iso.hi;
	const double ad[3] = {fabs(d.x), fabs(d.y), fabs(d.z)};
	s->t1 = 0.0;
	s->t2 = BOUND_HUGE;
	s->s1 = s->s2 = SIDE_NONE;
	if (!slab(s, 0, lo.x, hi.x, p.x, d.x, ad) || !slab(s, 1, lo.y, hi.y, p.y, d.y, ad) ||
	    !slab(s, 2, lo.z, hi.z, p.z, d.z, ad))
		return 0;
	return !(s->t2 < NB_DEPTH_TOLERANCE);
}

/* POV-Ray's Sphere::Intersect on the local ray with its direction normalised, the depths
 * scaled back by the direction's length. */
static int sphere_span(const struct nb_object *o, nb_vec3 p, nb_vec3 d, struct span *s)
{
	double len = nb_v3_len(d);
	d = nb_v3_scale(d, 1.0 / len);
	nb_vec3 oc = nb_v3_sub(o->u.iso.center, p);
	double r2 = o->u.iso.radius * o->u.iso.radius;
	double oc2 = nb_v3_dot(oc, oc), tca = nb_v3_dot(oc, d);
	s->s1 = s->s2 = SIDE_NONE;
	if (oc2 >= r2 && tca < NB_EPSILON)
		return 0;
	double h2 = r2 - oc2 + tca * tca;
	if (!(h2 > NB_EPSILON))
		return 0;
	double h = sqrt(h2);
	s->t1 = (tca - h) / len;
	s->t2 = (tca + h) / len;
	return 1;
}

/* ---- the search ---- */

/* One ray's search: the ray in local space (pg + t dg, POV-Ray's Pglobal and Dglobal),
 * the sign (Inv3), the thread's state and the object's slot. */
struct search {
	const struct nb_object *o;
	struct nb_iso_state *st;
	struct nb_iso_slot *slot;
	double gradient;  /* used when there is no state */
	nb_vec3 pg, dg;
	double vlength;
	double tl;        /* the root found */
	double fmax;
	int inv3;
	double maxg;      /* the max_gradient of this ray (changes only with evaluate) */
	double *grad;     /* where the largest gradient seen goes */
	double acc;       /* the object's accuracy */
	int evaluate;     /* the object's evaluate flag */
	double memo_t[2], memo_v[2]; /* the last two values at the segment's ends, by depth */
	int memo_next;
};

/* POV-Ray's Float_Function: the sign-adjusted value at depth t. */
static double at(const struct search *s, double t)
{
	return (double)s->inv3 * value(s->o, nb_v3_madd(s->pg, s->dg, t));
}

/* The value at depth t of this ray, remembered for the two depths last asked for: the
 * segment's ends are evaluated by the container tests and again by each search from
 * there, always at the same point (p and d do not change), so they are computed once. */
static double end_value(struct search *s, double t)
{
	for (int i = 0; i < 2; i++)
		if (s->memo_t[i] == t && signbit(s->memo_t[i]) == signbit(t))
			return s->memo_v[i];
	double v = value(s->o, nb_v3_madd(s->pg, s->dg, t));
	s->memo_t[s->memo_next] = t;
	s->memo_v[s->memo_next] = v;
	s->memo_next ^= 1;
	return v;
}

struct pair {
	double t, f;
};

static int find_root_r(struct search *s, const struct pair *e1, const struct pair *e2, double dt,
		       double t21, double len)
{
	double temp = fabs((e2->f - e1->f) * len);
	double *grad = s->grad;
	if (*grad < temp)
		*grad = temp;
	if (s->evaluate && s->maxg < temp * s->o->u.iso.eval[1]) {
		s->maxg = temp * s->o->u.iso.eval[1] * s->o->u.iso.eval[1];
		dt = s->maxg * s->vlength * t21;
	}
	if (t21 < s->acc) {
		if (e2->f < 0) {
			s->tl = e2->t;
			return 1;
		}
		return 0;
	}
	if (!(e1->f + e2->f - dt < 0))
		return 0;
	t21 *= 0.5;
	dt *= 0.5;
	struct pair mid = {e1->t + t21, 0.0};
	mid.f = at(s, mid.t);
	s->fmax = min2(mid.f, s->fmax);
	if (find_root_r(s, e1, &mid, dt, t21, len * 2.0))
		return 1;
	return find_root_r(s, &mid, e2, dt, t21, len * 2.0);
}

/* POV-Ray's Function_Find_Root over [*t1, *t2] of the local ray p + t d: 1 with the root
 * in *t1, or 0. */
static int find_root(struct search *s, nb_vec3 p, nb_vec3 d, double *t1, double *t2, int shadow)
{
	const struct nb_object *o = s->o;
	struct nb_iso_state *st = s->st;
	s->vlength = nb_v3_len(d);
	if (st && st->cache && st->current == o) {
		double lb = nb_v3_len(nb_v3_sub(nb_v3_madd(p, d, *t1), st->p));
		double le = nb_v3_len(nb_v3_sub(nb_v3_madd(p, d, *t2), st->d));
		if (st->fmax - s->maxg * max2(lb, le) > 0.0)
			return 0;
	}
	s->pg = p;
	s->dg = d;
	if (st)
		st->cache = 0;
	struct pair e1 = {*t1, (double)s->inv3 * end_value(s, *t1)}, e2;
	s->fmax = e1.f;
	if (!o->u.iso.closed && e1.f < 0.0) {
		s->inv3 = -s->inv3;
		e1.f = -e1.f;
	}
	e2.t = *t2;
	e2.f = (double)s->inv3 * end_value(s, *t2);
	s->fmax = min2(e2.f, s->fmax);
	double oldmg = s->maxg, t21 = *t2 - *t1;
	if (o->u.iso.evaluate && oldmg > o->u.iso.eval[0])
		s->maxg = oldmg * o->u.iso.eval[2];
	double dt = s->maxg * s->vlength * t21;
	if (find_root_r(s, &e1, &e2, dt, t21, 1.0 / (s->vlength * t21))) {
		if (o->u.iso.evaluate && s->slot) {
			struct nb_iso_slot *sl = s->slot;
			double var = fabs(s->maxg - oldmg);
			if (var > sl->eval_var)
				sl->eval_var = var;
			sl->eval_cnt++;
			sl->eval_sum += s->maxg;
			if (s->maxg > sl->eval_max)
				sl->eval_max = s->maxg;
		}
		*t1 = s->tl;
		return 1;
	}
	if (st && !shadow) {
		st->cache = 1;
		st->fmax = s->fmax;
		st->p = nb_v3_madd(p, d, e1.t);
		st->d = nb_v3_madd(p, d, e2.t);
		st->current = o;
	}
	return 0;
}

/* Pushes the hit at depth t (world ray) when it survives the object's clip objects, as
 * POV-Ray's All_Intersections tests them itself: 1 kept (and on the stack when within
 * range), 0 clipped away, -1 out of memory. *pushed says whether it went on the stack. */
static int hit(struct nb_isect_stack *st, const struct nb_object *o, const struct nb_ray *r,
	       double t, double tmax, int part, int *pushed)
{
	*pushed = 0;
	if (o->n_clip > 0 && !nb_shape_in_clip(o, nb_ray_at(r, t)))
		return 0;
	int k = nb_shape_push(st, o, r, t, tmax, part);
	if (k < 0)
		return -1;
	*pushed = k;
	return 1;
}

int nb_isosurface_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			    int inv, int shadow, struct nb_isect_stack *st)
{
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	struct span sp;
	if (!(o->u.iso.sphere ? sphere_span(o, p, d, &sp) : box_span(o, p, d, &sp)))
		return 0;
	double d1 = sp.t1 < 0.0 ? 0.0 : sp.t1, d2 = sp.t2;
	double acc = o->u.iso.accuracy;
	struct search s;
	s.o = o;
	s.st = st->iso;
	s.slot = (st->iso && o->u.iso.index < st->iso->n) ? &st->iso->slot[o->u.iso.index] : NULL;
	s.gradient = 0.0;
	s.grad = s.slot ? &s.slot->gradient : &s.gradient;
	s.acc = o->u.iso.accuracy;
	s.evaluate = o->u.iso.evaluate;
	s.inv3 = 1;
	s.pg = p;
	s.dg = d;
	s.memo_t[0] = s.memo_t[1] = NAN;
	s.memo_next = 0;
	s.maxg = s.slot ? s.slot->max_gradient : o->u.iso.max_gradient;
	double maxg = s.maxg;
	int part = inv ? NB_PART_INVERTED : 0;
	int found = 0, last_pushed = 0, itrace = 0, pushed, k;

	if (o->u.iso.closed) {
		double f = end_value(&s, d1);
		if (d1 > acc) {
			if (f < 0.0) {
				if ((k = hit(st, o, r, d1, tmax, sp.s1 | part, &pushed)) < 0)
					return -1;
				if (k) {
					found = 1;
					last_pushed = pushed;
					itrace++;
					s.inv3 = -s.inv3;
				}
			}
		} else {
			if (f < maxg * acc * 4.0) {
				d1 = acc * 5.0;
				if (end_value(&s, d1) < 0)
					s.inv3 = -1;
			}
			if (end_value(&s, d2) < 0.0) {
				if ((k = hit(st, o, r, d2, tmax, sp.s2 | part, &pushed)) < 0)
					return -1;
				if (k) {
					found = 1;
					last_pushed = pushed;
				}
			}
		}
	}

	double t2 = d2 = min2(d2, BOUND_HUGE);
	double t1 = d1 = min2(d2, d1);
	if (t2 - t1 < acc) {
		/* POV-Ray takes the container hit back. */
		if (found && last_pushed)
			st->n--;
		return 0;
	}
	int n = found ? last_pushed : 0;
	if (d1 < acc && s.inv3 == 1) {
		if (fabs(end_value(&s, t1)) < maxg * acc * 4.0) {
			t1 = acc * 5.0;
			if (end_value(&s, t1) < 0)
				s.inv3 = -1;
		}
	}
	for (; itrace < o->u.iso.max_trace; itrace++) {
		if (!find_root(&s, p, d, &t1, &t2, shadow))
			break;
		if ((k = hit(st, o, r, t1, tmax, part, &pushed)) < 0)
			return -1;
		n += pushed;
		t1 += acc * 5.0;
		if (t2 - t1 < acc)
			break;
		s.inv3 = -s.inv3;
	}
	if (o->u.iso.evaluate && s.slot)
		s.slot->max_gradient = max2(s.slot->max_gradient, s.maxg);
	return n;
}

int nb_isosurface_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	nb_vec3 q = nb_shape_local_point(o, p);
	if (o->u.iso.sphere) {
		nb_vec3 oc = nb_v3_sub(o->u.iso.center, q);
		if (nb_v3_dot(oc, oc) > o->u.iso.radius * o->u.iso.radius)
			return inv;
	} else {
		nb_vec3 lo = o->u.iso.lo, hi = o->u.iso.hi;
		if (q.x < lo.x || q.x > hi.x || q.y < lo.y || q.y > hi.y || q.z < lo.z || q.z > hi.z)
			return inv;
	}
	if (value(o, q) > 0)
		return inv;
	return !inv;
}

nb_vec3 nb_isosurface_normal(const struct nb_object *o, const struct nb_isect *h)
{
	static const nb_vec3 faces[6] = {
		{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1},
	};
	int side = NB_PART_FACE(h->part);
	nb_vec3 n;
	if (side >= SIDE_X0 && side <= SIDE_Z1) {
		n = faces[side - 1];
	} else {
		nb_vec3 q = nb_shape_local_point(o, h->p);
		if (o->u.iso.sphere) {
			n = nb_v3_sub(q, o->u.iso.center);
			if (fabs(nb_v3_len(n) - o->u.iso.radius) < NB_EPSILON)
				return nb_shape_world_normal(o, nb_v3_scale(n, 1.0 / o->u.iso.radius));
		}
		double acc = o->u.iso.accuracy, f = eval_fn(o, q);
		n.x = eval_fn(o, nb_v3(q.x + acc, q.y, q.z)) - f;
		n.y = eval_fn(o, nb_v3(q.x, q.y + acc, q.z)) - f;
		n.z = eval_fn(o, nb_v3(q.x, q.y, q.z + acc)) - f;
		if (n.x == 0 && n.y == 0 && n.z == 0)
			n.x = 1.0;
		n = nb_v3_norm(n);
	}
	/* POV-Ray normalises once more after its (always present) transform. */
	return nb_shape_world_normal(o, n);
}

/* The container's bounds: only rays that meet the container can do anything (even to the
 * cache), so any box around it culls as POV-Ray's does. */
struct nb_bbox nb_isosurface_bbox(const struct nb_object *o)
{
	if (o->u.iso.sphere)
		return nb_shape_sphere_bounds(o->trans, o->u.iso.center, o->u.iso.radius);
	struct nb_bbox b = {o->u.iso.lo, o->u.iso.hi};
	if (o->trans)
		b = nb_transform_bbox(o->trans, b);
	return nb_bbox_pad(b);
}

/* ---- per-thread state and the end-of-render messages ---- */

static void count_isosurfaces(const struct nb_object *o, const struct nb_object **seen, int n)
{
	if (o->kind == NB_SHAPE_ISOSURFACE) {
		if (o->u.iso.index >= 0 && o->u.iso.index < n && !seen[o->u.iso.index])
			seen[o->u.iso.index] = o;
		return;
	}
	if (nb_object_is_csg(o))
		for (int i = 0; i < o->u.csg.n; i++)
			count_isosurfaces(o->u.csg.children[i], seen, n);
	for (int i = 0; i < o->n_clip; i++)
		count_isosurfaces(o->clip[i], seen, n);
	for (int i = 0; i < o->n_bound; i++)
		count_isosurfaces(o->bound[i], seen, n);
}

struct nb_iso_state *nb_iso_state_new(const struct nb_scene *scene)
{
	int n = scene->n_isosurfaces;
	struct nb_iso_state *s = calloc(1, sizeof *s + (size_t)n * sizeof s->slot[0]);
	if (!s)
		return NULL;
	s->n = n;
	if (n == 0)
		return s;
	const struct nb_object **seen = calloc((size_t)n, sizeof *seen);
	if (!seen) {
		free(s);
		return NULL;
	}
	for (int i = 0; i < scene->n_objects; i++)
		count_isosurfaces(scene->objects[i], seen, n);
	for (int i = 0; i < scene->n_lights; i++)
		if (scene->lights[i]->projected_through)
			count_isosurfaces(scene->lights[i]->projected_through, seen, n);
	for (int i = 0; i < n; i++)
		s->slot[i].max_gradient = s->slot[i].initial =
			seen[i] ? seen[i]->u.iso.max_gradient : 1.1;
	free(seen);
	return s;
}

static void warn_one(const struct nb_object *o, const struct nb_iso_slot *m,
		     nb_message_fn message, void *user)
{
	char text[512];
	const char *file = o->u.iso.file ? o->u.iso.file : "";
	int len = snprintf(text, sizeof text, "File '%s' line %d: ", file, o->u.iso.line);
	if (len < 0 || (size_t)len >= sizeof text)
		len = 0;
	if (!o->u.iso.evaluate) {
		if (!(m->gradient > NB_EPSILON && m->max_gradient > NB_EPSILON))
			return;
		double diff = m->max_gradient - m->gradient;
		double prop = fabs(m->max_gradient / m->gradient);
		if ((prop <= 0.9 && diff <= -0.5) ||
		    ((prop <= 0.95 || diff <= -0.1) && m->max_gradient < 10.0))
			snprintf(text + len, sizeof text - (size_t)len,
				 "The maximum gradient found was %0.3f, but max_gradient of the\n"
				 "isosurface was set to %0.3f. The isosurface may contain holes!\n"
				 "Adjust max_gradient to get a proper rendering of the isosurface.",
				 (double)(float)m->gradient, (double)(float)m->max_gradient);
		else if (diff >= 10.0 || (prop >= 1.1 && diff >= 0.5))
			snprintf(text + len, sizeof text - (size_t)len,
				 "The maximum gradient found was %0.3f, but max_gradient of\n"
				 "the isosurface was set to %0.3f. Adjust max_gradient to\n"
				 "get a faster rendering of the isosurface.",
				 (double)(float)m->gradient, (double)(float)m->max_gradient);
		else
			return;
	} else {
		double diff = m->eval_max / fmax(m->eval_max - m->eval_var, NB_EPSILON);
		if (!(o->u.iso.eval[0] > m->eval_max || o->u.iso.eval[1] > diff))
			return;
		double cnt = fmax(m->eval_cnt, 1.0);
		snprintf(text + len, sizeof text - (size_t)len,
			 "Evaluate found a maximum gradient of %0.3f and an average\n"
			 "gradient of %0.3f. The maximum gradient variation was %0.3f.\n",
			 (double)(float)m->eval_max, (double)(float)(m->eval_sum / cnt),
			 (double)(float)m->eval_var);
	}
	message(user, NB_MSG_WARNING, text);
}

void nb_iso_warnings(const struct nb_scene *scene, struct nb_iso_state *const *states, int n,
		     nb_message_fn message, void *user)
{
	if (!message)
		return;
	for (int i = 0; i < scene->n_objects; i++) {
		const struct nb_object *o = scene->objects[i];
		if (o->kind != NB_SHAPE_ISOSURFACE || o->u.iso.copy)
			continue;
		int k = o->u.iso.index;
		struct nb_iso_slot m = {0};
		m.max_gradient = o->u.iso.max_gradient;
		for (int j = 0; j < n; j++) {
			if (!states[j] || k >= states[j]->n)
				continue;
			const struct nb_iso_slot *s = &states[j]->slot[k];
			m.gradient = fmax(m.gradient, s->gradient);
			m.max_gradient = fmax(m.max_gradient, s->max_gradient);
			m.eval_max = fmax(m.eval_max, s->eval_max);
			m.eval_var = fmax(m.eval_var, s->eval_var);
			m.eval_cnt += s->eval_cnt;
			m.eval_sum += s->eval_sum;
		}
		warn_one(o, &m, message, user);
	}
}
