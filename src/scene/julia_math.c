/* julia_math.c: the iterations behind julia_fractal, as POV-Ray 3.7 computes them (read in
 * its quatern.cpp and hcmplx.cpp; docs/povray-behaviour.md, "julia_fractal").
 *
 * Quaternions iterate z^2 + c or z^3 + c; a point escapes when the squared norm before a
 * step exceeds the exit value, and the step from an outside point is the classic distance
 * estimate built from the product of the orbit. Hypercomplex numbers iterate z^2 + c
 * (`sqr`; `cube` also squares, with a differently ordered sum), 1/z + c, or f(z) + c for a
 * complex function f applied to the two "duplex" halves (x - w, y + z) and (x + w, y - z);
 * their step estimate comes from the normal of the partial orbit. Every sum below is
 * evaluated in the order POV-Ray writes it, so the bits agree.
 */
#include "scene/julia.h"

#include <math.h>

struct cplx {
	double x, y;
};

/* ---- complex functions (POV-Ray's Complex_* of hcmplx.cpp) ---- */

static struct cplx cmul(struct cplx a, struct cplx b)
{
	struct cplx r = {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x};
	return r;
}

/* a / b; *r is left alone when b is zero. */
static void cdiv(struct cplx *r, struct cplx a, struct cplx b)
{
	double m = b.x * b.x + b.y * b.y;
	if (m == 0)
		return;
	double re = b.x / m, im = -b.y / m;
	r->x = a.x * re - a.y * im;
	r->y = a.x * im + a.y * re;
}

static struct cplx cln(struct cplx a)
{
	struct cplx r = {log(sqrt(a.x * a.x + a.y * a.y)), atan2(a.y, a.x)};
	return r;
}

static struct cplx csqrt_(struct cplx a)
{
	struct cplx r = {0, 0};
	if (a.x == 0.0 && a.y == 0.0)
		return r;
	double m = sqrt(sqrt(a.x * a.x + a.y * a.y)), th = atan2(a.y, a.x) / 2;
	r.y = m * sin(th);
	r.x = m * cos(th);
	return r;
}

/* atanh; *r is left alone at +-1. */
static void catanh_(struct cplx *r, struct cplx a)
{
	if (a.x == 0.0) {
		r->x = 0;
		r->y = atan(a.y);
	} else if (fabs(a.x) == 1.0 && a.y == 0.0) {
		return;
	} else if (fabs(a.x) < 1.0 && a.y == 0.0) {
		r->x = log((1 + a.x) / (1 - a.x)) / 2;
		r->y = 0;
	} else {
		struct cplx n = {1 + a.x, a.y}, d = {1 - a.x, -a.y}, q = {0, 0};
		cdiv(&q, n, d);
		q = cln(q);
		r->x = .5 * q.x;
		r->y = .5 * q.y;
	}
}

static void catan_(struct cplx *r, struct cplx a)
{
	if (a.x == 0.0 && a.y == 0.0) {
		r->x = r->y = 0;
	} else if (a.x != 0.0 && a.y == 0.0) {
		r->x = atan(a.x);
		r->y = 0;
	} else if (a.x == 0.0) {
		struct cplx t = {a.y, 0.0};
		catanh_(&t, t);
		r->x = -t.y;
		r->y = t.x;
	} else {
		/* i a = (-y, x); atan a = (i/2) ln((1 - i a) / (1 + i a)) */
		struct cplx ia = {-a.y, a.x}, n = {1 - ia.x, -ia.y}, d = {1 + ia.x, ia.y};
		struct cplx q = {0, 0};
		cdiv(&q, n, d);
		q = cln(q);
		r->x = -q.y * .5;
		r->y = .5 * q.x;
	}
}

/* f(a) for the hypercomplex functions; r keeps its value where POV-Ray's leaves its
 * target unset (a pole of tan or tanh, atanh at +-1). */
static void cfunc(int f, struct cplx *r, struct cplx a, const double *e)
{
	struct cplx t;
	double k, den;
	switch (f) {
	case NB_JULIA_EXP:
		k = exp(a.x);
		r->x = k * cos(a.y);
		r->y = k * sin(a.y);
		break;
	case NB_JULIA_LN: *r = cln(a); break;
	case NB_JULIA_SIN:
		r->x = sin(a.x) * cosh(a.y);
		r->y = cos(a.x) * sinh(a.y);
		break;
	case NB_JULIA_ASIN:
		/* -i ln(i a + sqrt(1 - a^2)) */
		t = cmul(a, a);
		t.x = 1 - t.x;
		t.y = -t.y;
		t = csqrt_(t);
		t.x += -a.y;
		t.y += a.x;
		t = cln(t);
		r->x = t.y;
		r->y = -t.x;
		break;
	case NB_JULIA_COS:
		r->x = cos(a.x) * cosh(a.y);
		r->y = -sin(a.x) * sinh(a.y);
		break;
	case NB_JULIA_ACOS:
		t = cmul(a, a);
		t.x -= 1;
		t = csqrt_(t);
		t.x += a.x;
		t.y += a.y;
		t = cln(t);
		r->x = t.y;
		r->y = -t.x;
		break;
	case NB_JULIA_TAN:
		den = cos(2 * a.x) + cosh(2 * a.y);
		if (den != 0) {
			r->x = sin(2 * a.x) / den;
			r->y = sinh(2 * a.y) / den;
		}
		break;
	case NB_JULIA_ATAN: catan_(r, a); break;
	case NB_JULIA_SINH:
		r->x = sinh(a.x) * cos(a.y);
		r->y = cosh(a.x) * sin(a.y);
		break;
	case NB_JULIA_ASINH:
		t = cmul(a, a);
		t.x += 1;
		t = csqrt_(t);
		t.x += a.x;
		t.y += a.y;
		*r = cln(t);
		break;
	case NB_JULIA_COSH:
		r->x = cosh(a.x) * cos(a.y);
		r->y = sinh(a.x) * sin(a.y);
		break;
	case NB_JULIA_ACOSH:
		t = cmul(a, a);
		t.x -= 1;
		t = csqrt_(t);
		t.x = a.x + t.x;
		t.y = a.y + t.y;
		*r = cln(t);
		break;
	case NB_JULIA_TANH:
		den = cosh(2 * a.x) + cos(2 * a.y);
		if (den != 0) {
			r->x = sinh(2 * a.x) / den;
			r->y = sin(2 * a.y) / den;
		}
		break;
	case NB_JULIA_ATANH: catanh_(r, a); break;
	case NB_JULIA_PWR: {
		if (a.x == 0 && a.y == 0) {
			r->x = r->y = 0.0;
			break;
		}
		struct cplx ex = {e[0], e[1]};
		t = cmul(cln(a), ex);
		k = t.x < -690 ? 0 : exp(t.x);
		r->x = k * cos(t.y);
		r->y = k * sin(t.y);
		break;
	}
	default: break;
	}
}

/* ---- hypercomplex arithmetic ---- */

struct hc {
	double x, y, z, w;
};

static struct hc hmul(struct hc a, struct hc b)
{
	struct hc r;
	r.x = a.x * b.x - a.y * b.y - a.z * b.z + a.w * b.w;
	r.y = a.y * b.x + a.x * b.y - a.w * b.z - a.z * b.w;
	r.z = a.z * b.x - a.w * b.y + a.x * b.z - a.y * b.w;
	r.w = a.w * b.x + a.z * b.y + a.y * b.z + a.x * b.w;
	return r;
}

static struct hc hsqr(struct hc a)
{
	struct hc r;
	r.x = a.x * a.x - a.y * a.y - a.z * a.z + a.w * a.w;
	r.y = 2.0 * (a.x * a.y - a.z * a.w);
	r.z = 2.0 * (a.z * a.x - a.w * a.y);
	r.w = 2.0 * (a.w * a.x + a.z * a.y);
	return r;
}

/* 1/a; *r is left alone when a is a zero divisor. */
static void hrecip(struct hc *r, struct hc a)
{
	double det = ((a.x - a.w) * (a.x - a.w) + (a.y + a.z) * (a.y + a.z)) *
		     ((a.x + a.w) * (a.x + a.w) + (a.y - a.z) * (a.y - a.z));
	if (det == 0.0)
		return;
	double mod = a.x * a.x + a.y * a.y + a.z * a.z + a.w * a.w;
	double k = a.x * a.w - a.y * a.z;
	r->x = (a.x * mod - 2 * a.w * k) / det;
	r->y = (-a.y * mod - 2 * a.z * k) / det;
	r->z = (-a.z * mod - 2 * a.y * k) / det;
	r->w = (a.w * mod - 2 * a.x * k) / det;
}

/* f through the duplex form: f on (x - w, y + z) and on (x + w, y - z), then back. */
static struct hc hfunc(const struct nb_object *o, struct hc a)
{
	struct cplx p = {a.x - a.w, a.y + a.z}, q = {a.x + a.w, a.y - a.z};
	struct cplx fp = {0, 0}, fq = {0, 0};
	cfunc(o->u.julia.func, &fp, p, o->u.julia.exponent);
	cfunc(o->u.julia.func, &fq, q, o->u.julia.exponent);
	struct hc r = {.5 * (fp.x + fq.x), .5 * (fp.y + fq.y), .5 * (fp.y - fq.y),
		       .5 * (fq.x - fp.x)};
	return r;
}

/* ---- the orbit ---- */

static inline struct hc stack_at(const struct nb_julia_stack *s, int i)
{
	struct hc v = {s->x[i], s->y[i], s->z[i], s->w[i]};
	return v;
}

static inline void stack_put(struct nb_julia_stack *s, int i, struct hc v)
{
	s->x[i] = v.x;
	s->y[i] = v.y;
	s->z[i] = v.z;
	s->w[i] = v.w;
}

#define HOT static inline __attribute__((always_inline))

/* The 4-D start for (x, y, z): w from the slice plane. The division by the slice's w is
 * skipped when that is 1 (the default slice and most given ones), where it is exact. */
HOT struct hc start(const struct nb_object *o, double x, double y, double z)
{
	const double *sl = o->u.julia.slice;
	double w = o->u.julia.slice_dist - sl[0] * x - sl[1] * y - sl[2] * z;
	if (sl[3] != 1.0)
		w /= sl[3];
	struct hc v = {x, y, z, w};
	return v;
}

enum rule { Q_SQR, Q_CUBE, H_SQR, H_CUBE, H_RECIP, H_FUNC };

static enum rule rule_of(const struct nb_object *o)
{
	int f = o->u.julia.func;
	if (!o->u.julia.hypercomplex)
		return f == NB_JULIA_CUBE ? Q_CUBE : Q_SQR;
	switch (f) {
	case NB_JULIA_SQR: return H_SQR;
	case NB_JULIA_CUBE: return H_CUBE;
	case NB_JULIA_RECIPROCAL: return H_RECIP;
	default: return H_FUNC;
	}
}

/* The squared norm POV-Ray tests before step i: quaternions and hypercomplex `sqr` sum
 * their parts in their own orders. */

HOT double norm2(enum rule r, struct hc v)
{
	switch (r) {
	case Q_SQR:
	case Q_CUBE: return (v.y * v.y + v.z * v.z + v.w * v.w) + v.x * v.x;
	case H_SQR: return (v.x * v.x + v.w * v.w) + (v.y * v.y + v.z * v.z);
	default: return v.x * v.x + v.y * v.y + v.z * v.z + v.w * v.w;
	}
}

/* One step v -> f(v) + c. *raw holds f(v) of the previous step and keeps it where 1/v
 * does not exist, as POV-Ray's local does. */
HOT struct hc step(const struct nb_object *o, enum rule r, struct hc v, struct hc *raw)
{
	const double *c = o->u.julia.c;
	struct hc n;
	double d = v.y * v.y + v.z * v.z + v.w * v.w, x2 = v.x * v.x, k;
	switch (r) {
	case Q_SQR:
		k = 2.0 * v.x;
		n.y = k * v.y + c[1];
		n.z = k * v.z + c[2];
		n.w = k * v.w + c[3];
		n.x = x2 - d + c[0];
		return n;
	case Q_CUBE:
		k = 3.0 * x2 - d;
		n.x = v.x * (x2 - 3.0 * d) + c[0];
		n.y = v.y * k + c[1];
		n.z = v.z * k + c[2];
		n.w = v.w * k + c[3];
		return n;
	case H_SQR:
		n.x = (v.x * v.x + v.w * v.w) - (v.y * v.y + v.z * v.z) + c[0];
		n.y = 2.0 * (v.x * v.y - v.z * v.w) + c[1];
		n.z = 2.0 * (v.x * v.z - v.w * v.y) + c[2];
		n.w = 2.0 * (v.x * v.w + v.y * v.z) + c[3];
		return n;
	case H_CUBE: *raw = hsqr(v); break;
	case H_RECIP: hrecip(raw, v); break;
	default: *raw = hfunc(o, v); break;
	}
	n = *raw;
	n.x += c[0];
	n.y += c[1];
	n.z += c[2];
	n.w += c[3];
	return n;
}

/* Iterates from v; returns the step at which the orbit escaped (its norm then in *norm),
 * or 0 when it never did. */
HOT int orbit_rule(const struct nb_object *o, enum rule r, struct hc v, struct nb_julia_stack *s,
		   double *norm)
{
	int n = o->u.julia.iterations;
	double exit = o->u.julia.exit_value;
	struct hc raw = {0, 0, 0, 0};
	int keep = r == H_FUNC && s->fx;
	stack_put(s, 0, v);
	for (int i = 1; i <= n; i++) {
		double m = norm2(r, v);
		if (m > exit) {
			*norm = m;
			if (keep)
				s->nf = i - 1;
			return i;
		}
		v = step(o, r, v, &raw);
		if (keep) {
			s->fx[i - 1] = raw.x;
			s->fy[i - 1] = raw.y;
			s->fz[i - 1] = raw.z;
			s->fw[i - 1] = raw.w;
		}
		stack_put(s, i, v);
	}
	if (keep)
		s->nf = n;
	return 0;
}

/* orbit_rule specialised for each rule (the hot loop of the search). */
HOT int orbit(const struct nb_object *o, enum rule r, struct hc v, struct nb_julia_stack *s,
		 double *norm)
{
	switch (r) {
	case Q_SQR: return orbit_rule(o, Q_SQR, v, s, norm);
	case Q_CUBE: return orbit_rule(o, Q_CUBE, v, s, norm);
	case H_SQR: return orbit_rule(o, H_SQR, v, s, norm);
	case H_CUBE: return orbit_rule(o, H_CUBE, v, s, norm);
	case H_RECIP: return orbit_rule(o, H_RECIP, v, s, norm);
	default: return orbit_rule(o, H_FUNC, v, s, norm);
	}
}

int nb_julia_iterate(const struct nb_object *o, nb_vec3 p, struct nb_julia_stack *s)
{
	enum rule r = rule_of(o);
	/* POV-Ray's function iteration (not its stepping one) starts z at the point's y. */
	double z0 = r == H_FUNC ? p.y : p.z;
	double norm;
	return orbit(o, r, start(o, p.x, p.y, z0), s, &norm) == 0;
}

/* The quaternion's distance estimate after escaping at step i with squared norm m. */
static double quat_distance(enum rule r, const struct nb_julia_stack *s, int i, double m)
{
	struct hc a = stack_at(s, 0);
	double pw = r == Q_CUBE ? 1.0 / 3.0 : 1.0 / 2.0;
	for (int j = 1; j < i; j++) {
		struct hc b = stack_at(s, j), t;
		if (r == Q_CUBE) {
			t.x = a.x * b.x - a.y * b.y - a.z * b.z - a.w * b.w;
			t.y = a.x * b.y + a.y * b.x - a.z * b.w + a.w * b.z;
			t.z = a.x * b.z + a.y * b.w + a.z * b.x - a.w * b.y;
			t.w = a.x * b.w - a.y * b.z + a.z * b.y + a.w * b.x;
			pw /= 3.0;
		} else {
			t.x = a.x * b.x - a.y * b.y - a.z * b.z - a.w * b.w;
			t.y = a.x * b.y + a.y * b.x + a.w * b.z - a.z * b.w;
			t.z = a.x * b.z + a.z * b.x + a.y * b.w - a.w * b.y;
			t.w = a.x * b.w + a.w * b.x + a.z * b.y - a.y * b.z;
			pw /= 2.0;
		}
		a = t;
	}
	return pw * sqrt(m / (a.x * a.x + a.y * a.y + a.z * a.z + a.w * a.w)) * log(m);
}

static nb_vec3 hc_normal(const struct nb_object *o, enum rule r, const struct nb_julia_stack *s,
			 int nmax);

int nb_julia_d_iterate(const struct nb_object *o, nb_vec3 p, nb_vec3 d, double *dist,
		       struct nb_julia_stack *s)
{
	enum rule r = rule_of(o);
	double m;
	int i = orbit(o, r, start(o, p.x, p.y, p.z), s, &m);
	double prec = o->u.julia.precision;
	*dist = prec;
	if (i == 0)
		return 1;
	if (r == Q_SQR || r == Q_CUBE) {
		*dist = quat_distance(r, s, i, m);
		return 0;
	}
	nb_vec3 n = hc_normal(o, r, s, i - 1);
	double k = n.x * d.x + n.y * d.y + n.z * d.z;
	if (k < -NB_JULIA_HC_TOLERANCE) {
		k = -2.0 * k;
		if (m > prec * k && m < 30 * prec * k)
			*dist = m / k;
	}
	return 0;
}

/* The hypercomplex normal from the orbit up to step nmax. */
static nb_vec3 hc_normal(const struct nb_object *o, enum rule r, const struct nb_julia_stack *s,
			 int nmax)
{
	struct hc a = stack_at(s, 0);
	double pw = 2.0;
	for (int i = 1; i < nmax; i++) {
		struct hc b = stack_at(s, i);
		if (r == H_RECIP) {
			/* where 1/b does not exist POV-Ray's local still holds the product */
			struct hc inv = a;
			hrecip(&inv, b);
			struct hc q = hsqr(inv);
			q.x = -q.x;
			q.y = -q.y;
			q.z = -q.z;
			q.w = -q.w;
			a = hmul(a, q);
		} else if (r == H_FUNC) {
			/* f(b) as the orbit computed it, where it is kept */
			struct hc f;
			if (i < s->nf) {
				f.x = s->fx[i];
				f.y = s->fy[i];
				f.z = s->fz[i];
				f.w = s->fw[i];
			} else {
				f = hfunc(o, b);
			}
			a = hmul(f, a);
		} else {
			a = hmul(b, a);
			pw *= 2.0;
		}
	}
	struct hc e = stack_at(s, nmax);
	if (r == H_SQR) {
		e.x *= pw;
		e.y *= pw;
		e.z *= pw;
		e.w *= pw;
	}
	return nb_v3(a.x * e.x + a.y * e.y + a.z * e.z + a.w * e.w,
		     -a.y * e.x + a.x * e.y - a.w * e.z + a.z * e.w,
		     -a.z * e.x - a.w * e.y + a.x * e.z + a.y * e.w);
}

/* The quaternion normal: the Jacobian rows carried along the orbit, applied to the end. */
static nb_vec3 quat_normal(const struct nb_object *o, enum rule r, const struct nb_julia_stack *s)
{
	double n[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
	int nmax = o->u.julia.iterations;
	for (int i = 1; i <= nmax; i++) {
		struct hc v = stack_at(s, i - 1);
		double q = v.y * v.y + v.z * v.z + v.w * v.w, x2 = v.x * v.x;
		double x3 = x2 - q, x4 = 3.0 * x2 - q;
		for (int k = 0; k < 3; k++) {
			double *a = n[k];
			if (r == Q_CUBE) {
				double t = 2.0 * (a[1] * v.y + a[2] * v.z + a[3] * v.w);
				double t2 = 6.0 * v.x * a[0] - t;
				a[0] = (a[0] * x3 - v.x * t) * 3.0;
				a[1] = a[1] * x4 + v.y * t2;
				a[2] = a[2] * x4 + v.z * t2;
				a[3] = a[3] * x4 + v.w * t2;
			} else {
				double t = a[0] * v.x - a[1] * v.y - a[2] * v.z - a[3] * v.w;
				a[1] = a[0] * v.y + v.x * a[1];
				a[2] = a[0] * v.z + v.x * a[2];
				a[3] = a[0] * v.w + v.x * a[3];
				a[0] = t;
			}
		}
	}
	struct hc e = stack_at(s, nmax);
	return nb_v3(n[0][0] * e.x + n[0][1] * e.y + n[0][2] * e.z + n[0][3] * e.w,
		     n[1][0] * e.x + n[1][1] * e.y + n[1][2] * e.z + n[1][3] * e.w,
		     n[2][0] * e.x + n[2][1] * e.y + n[2][2] * e.z + n[2][3] * e.w);
}

nb_vec3 nb_julia_orbit_normal(const struct nb_object *o, const struct nb_julia_stack *s)
{
	enum rule r = rule_of(o);
	if (r == Q_SQR || r == Q_CUBE)
		return quat_normal(o, r, s);
	return hc_normal(o, r, s, o->u.julia.iterations);
}

int nb_julia_keeps_f(const struct nb_object *o)
{
	return rule_of(o) == H_FUNC;
}

void nb_julia_setup(struct nb_object *o)
{
	double rad;
	if (!o->u.julia.hypercomplex) {
		const double *c = o->u.julia.c;
		rad = 1.0 + sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
		rad += NB_JULIA_TOLERANCE; /* so a zero parameter still has a set */
		if (rad > 2.0)
			rad = 2.0;
		o->u.julia.exit_value = rad * rad + NB_JULIA_TOLERANCE;
	} else {
		rad = 4.0;
		o->u.julia.exit_value = 16.0;
	}
	o->u.julia.radius2 = rad * rad;
}
