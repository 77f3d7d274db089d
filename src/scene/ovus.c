/* ovus.c: `ovus { bottom, top }`, POV-Ray 3.7's egg shape (docs/povray-behaviour.md,
 * "Ovus"; read in its ovus.cpp and parse.cpp, checked against renders).
 *
 * A sphere of radius `bottom` at the origin and one of radius `top` centred at
 * <0, bottom, 0> are joined by a spindle: the inner ("lemon") part of a self-crossing
 * torus around the y axis whose tube circle of radius `conn` (twice the larger radius)
 * touches both spheres from outside the axis. Below height y_lo the bottom sphere is the
 * surface, above y_hi the top one, in between the spindle. The ray, in the object's space
 * with a unit direction, meets the bottom sphere (kept below y_lo), the top sphere (kept
 * above y_hi; skipped when the bottom sphere already gave two such hits) and the torus
 * quartic (skipped likewise; its roots kept between y_lo and y_hi where they lie on the
 * lemon within 1e-4, at most two). Hits count beyond a local depth of 1e-10.
 */
#include "scene/shape_int.h"

#include "scene/polysolve.h"

enum { ON_BOTTOM = 1, ON_TOP, ON_SPINDLE };

void nb_ovus_setup(struct nb_object *o)
{
	double b = o->u.ovus.bottom, t = o->u.ovus.top, v, h;
	/* The tube circle touches the bigger sphere from inside (radius twice its own) and the
	 * smaller one from inside too; y_lo and y_hi are the heights of the two contacts. */
	if (b > t) {
		o->u.ovus.conn = 2.0 * b;
		v = 2.0 * t - b - t * t / (2.0 * b);
		h = sqrt(b * b - v * v);
		o->u.ovus.y_lo = -v;
		o->u.ovus.y_hi = (b - v) * t / (o->u.ovus.conn - t) + b;
	} else {
		o->u.ovus.conn = 2.0 * t;
		v = -2.0 * t + b + 1.5 * t * t / b;
		h = sqrt(t * t - (v - b) * (v - b));
		o->u.ovus.y_hi = 2.0 * b - v;
		o->u.ovus.y_lo = -v * b / (o->u.ovus.conn - b);
	}
	o->u.ovus.vpos = v;
	o->u.ovus.hpos = h;
}

/* The line's two depths through the sphere of radius r at height cy, unless the ray
 * starts outside it and the centre is behind (POV-Ray's sphere test). */
static int sphere_depths(nb_vec3 p, nb_vec3 d, double cy, double r, double t[2])
{
	nb_vec3 oc = nb_v3_sub(nb_v3(0, cy, 0), p);
	double oc2 = nb_v3_dot(oc, oc), tc = nb_v3_dot(oc, d), r2 = r * r;
	if (!(oc2 < r2 || tc > NB_EPSILON))
		return 0;
	double h2 = r2 - oc2 + tc * tc;
	if (!(h2 > NB_EPSILON))
		return 0;
	double h = sqrt(h2);
	t[0] = tc - h;
	t[1] = tc + h;
	return 1;
}

/* The spindle's two depths into t (-100 or another negative value: none). */
static int spindle_depths(const struct nb_object *o, nb_vec3 p, nb_vec3 d, double t[2])
{
	double big = o->u.ovus.hpos * o->u.ovus.hpos, tube = o->u.ovus.conn * o->u.ovus.conn;
	nb_vec3 q = nb_v3(p.x, p.y - o->u.ovus.vpos, p.z);
	double k1 = nb_v3_dot(q, q) - big - tube, k2 = nb_v3_dot(q, d);
	/* (|X|^2 - R^2 - r^2)^2 + 4 R^2 (y^2 - r^2) along X = q + t d */
	double c[5] = {
		1.0,
		4.0 * k2,
		2.0 * (k1 + 2.0 * (k2 * k2 + big * d.y * d.y)),
		4.0 * (k2 * k1 + 2.0 * big * q.y * d.y),
		k1 * k1 + 4.0 * big * (q.y * q.y - tube),
	};
	double root[4];
	int n = nb_polysolve_roots(4, c, root, o->u.ovus.sturm, 1e-4);
	/* POV-Ray's two slots: the first root kept goes to the first slot while that holds a
	 * negative depth (so a negative one is overwritten), later ones to the second. */
	t[0] = t[1] = -100.0;
	while (n--) {
		nb_vec3 x = nb_v3_madd(p, d, root[n]);
		if (!(x.y > o->u.ovus.y_lo && x.y < o->u.ovus.y_hi))
			continue;
		double hr = sqrt(x.x * x.x + x.z * x.z) + o->u.ovus.hpos, dy = x.y - o->u.ovus.vpos;
		if (!(fabs(hr * hr + dy * dy - tube) < 1e-4))
			continue;
		t[t[0] < 0 ? 0 : 1] = root[n];
	}
	return 2;
}

static int push(const struct nb_object *o, const struct nb_ray *r, double tmax, double len,
		double t, int part, struct nb_isect_stack *st)
{
	if (!(t > NB_EPSILON))
		return 0;
	return nb_shape_push(st, o, r, t / len, tmax, part);
}

int nb_ovus_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st)
{
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	double len = nb_v3_len(d);
	if (!(len > 0))
		return 0;
	d = nb_v3_scale(d, 1.0 / len);
	int flag = inv ? NB_PART_INVERTED : 0, low = 0, n = 0, k;
	double tb[2], tt[2], ts[2];
	int has_b = sphere_depths(p, d, 0.0, o->u.ovus.bottom, tb), has_t = 0, ns = 0;
	if (has_b)
		for (int i = 0; i < 2; i++)
			low += nb_v3_madd(p, d, tb[i]).y < o->u.ovus.y_lo;
	if (low < 2) {
		has_t = sphere_depths(p, d, o->u.ovus.bottom, o->u.ovus.top, tt);
		if (has_t)
			for (int i = 0; i < 2; i++)
				low += nb_v3_madd(p, d, tt[i]).y > o->u.ovus.y_hi;
		if (low < 2)
			ns = spindle_depths(o, p, d, ts);
	}
	for (int i = 0; has_b && i < 2; i++)
		if (nb_v3_madd(p, d, tb[i]).y < o->u.ovus.y_lo) {
			if ((k = push(o, r, tmax, len, tb[i], ON_BOTTOM | flag, st)) < 0)
				return -1;
			n += k;
		}
	for (int i = 0; has_t && i < 2; i++)
		if (nb_v3_madd(p, d, tt[i]).y > o->u.ovus.y_hi) {
			if ((k = push(o, r, tmax, len, tt[i], ON_TOP | flag, st)) < 0)
				return -1;
			n += k;
		}
	for (int i = 0; i < ns; i++) {
		if ((k = push(o, r, tmax, len, ts[i], ON_SPINDLE | flag, st)) < 0)
			return -1;
		n += k;
	}
	return n;
}

int nb_ovus_inside(const struct nb_object *o, nb_vec3 pt, int inv)
{
	nb_vec3 q = nb_shape_local_point(o, pt);
	nb_vec3 qt = nb_v3(q.x, q.y - o->u.ovus.bottom, q.z);
	int in = nb_v3_dot(q, q) < o->u.ovus.bottom * o->u.ovus.bottom ||
		 nb_v3_dot(qt, qt) < o->u.ovus.top * o->u.ovus.top;
	if (q.y > o->u.ovus.y_lo && q.y < o->u.ovus.y_hi) {
		double hr = sqrt(q.x * q.x + q.z * q.z) + o->u.ovus.hpos, dy = q.y - o->u.ovus.vpos;
		if (hr * hr + dy * dy < o->u.ovus.conn * o->u.ovus.conn)
			in = 1;
	}
	return in != !!inv;
}

nb_vec3 nb_ovus_normal(const struct nb_object *o, const struct nb_isect *h)
{
	nb_vec3 q = nb_shape_local_point(o, h->p), n;
	switch (NB_PART_FACE(h->part)) {
	case ON_BOTTOM:
		n = q;
		break;
	case ON_TOP:
		n = nb_v3(q.x, q.y - o->u.ovus.bottom, q.z);
		break;
	default: {
		/* From the tube circle's centre on the far side of the axis. */
		n = nb_v3(q.x, q.y - o->u.ovus.vpos, q.z);
		double hr = sqrt(n.x * n.x + n.z * n.z);
		n.x += n.x * o->u.ovus.hpos / hr;
		n.z += n.z * o->u.ovus.hpos / hr;
		break;
	}
	}
	return nb_shape_world_normal(o, n);
}

/* POV-Ray's box: the widest of the spindle and the two spheres, from the bottom of the
 * lower sphere to the top of the upper one. */
struct nb_bbox nb_ovus_bbox(const struct nb_object *o)
{
	double w = fmax(fmax(o->u.ovus.conn - o->u.ovus.hpos, o->u.ovus.bottom), o->u.ovus.top);
	struct nb_bbox b = {nb_v3(-w, -o->u.ovus.bottom, -w),
			    nb_v3(w, o->u.ovus.bottom + o->u.ovus.top, w)};
	b = nb_bbox_pad(b);
	return o->trans ? nb_transform_bbox(o->trans, b) : b;
}
