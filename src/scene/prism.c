/* prism.c: POV-Ray's prism, a closed 2-D spline curve in the local xz plane swept along y
 * between two heights (linear sweep) or scaled with the height towards the origin (conic
 * sweep: the point (u, v) of the curve is at (u y, y, v y)).
 *
 * The curve is cut into segments S(w) = ((A w + B) w + C) w + D, w in [0, 1], from the
 * points the way POV-Ray's Compute_Prism does it for linear, quadratic (a segment per point
 * pair, its first point a control point), cubic (Catmull-Rom, first and last point
 * control points) and Bezier splines (four points per segment); a point equal to the first
 * point of the current sub-curve closes it and the next points start another. Each segment
 * keeps a bounding rectangle, with the same shortcut POV-Ray takes for the extrema of
 * quadratic and cubic segments (they replace the rectangle's first two corners).
 *
 * Intersection follows POV-Ray: the ray goes to local space with its direction normalised,
 * the overall rectangle and each segment's rectangle reject early (a modified
 * Cohen-Sutherland test; cubic and Bezier segments also a 2-D slab test), the segment's
 * equation along the ray is solved with the polynomial solver (sturm on request), roots
 * with w in [0, 1] and a height in [height1, height2] count, the caps (unless `open`) are
 * tested with the even-odd crossing count of a +u ray against the curve, and depths must
 * exceed 1e-4 (this shape's own tolerance). Before all that, a prism that is not a CSG child
 * must pass POV-Ray's single-precision box test (povbox.c) or has no hits. Inside: height1 <=
 * y < height2 and the (scaled) point inside the curve.
 */
#include "scene/polysolve.h"
#include "scene/shape_int.h"

#define PRISM_DEPTH_TOLERANCE 1.0e-4
#define BOUND_HUGE 2.0e10

enum { BASE_HIT = 1, CAP_HIT = 2, SPLINE_HIT = 3 };
#define PART_SEGMENT_SHIFT 9 /* a spline hit's segment index lives above NB_PART_INVERTED */

struct segment {
	double a[2], b[2], c[2], d[2];
	double x1, x2, y1, y2; /* rectangle tested against rays (scaled for conic sweeps) */
	double u2, v1, v2;     /* rectangle tested by the crossing count (unscaled) */
};

struct prism_data {
	int n, degenerate;
	struct segment *seg;
	double x1, x2, y1, y2; /* overall rectangle for rays */
	double u1, u2, v1, v2; /* overall rectangle for the crossing count */
};

static double cubic_at(const double *a, const double *b, const double *c, const double *d,
		       int k, double w)
{
	return w * (w * (w * a[k] + b[k]) + c[k]) + d[k];
}

static double min4(const double *x)
{
	return fmin(fmin(x[0], x[1]), fmin(x[2], x[3]));
}

static double max4(const double *x)
{
	return fmax(fmax(x[0], x[1]), fmax(x[2], x[3]));
}

/* Coefficients and corner points of the segment starting at point i. */
static void segment_from(int spline, const double (*p)[2], int i, struct segment *s,
			 double *x, double *y)
{
	for (int k = 0; k < 2; k++) {
		double p0 = p[i][k], p1 = p[i + 1][k];
		double p2 = spline >= 1 ? p[i + 2][k] : 0, p3 = spline >= 2 ? p[i + 3][k] : 0;
		double c[4] = {0, 0, 0, 0}; /* a, b, c, d */
		double e[4];
		switch (spline) {
		case 0:
			c[2] = p1 - p0;
			c[3] = p0;
			e[0] = e[2] = p0;
			e[1] = e[3] = p1;
			break;
		case 1:
			c[1] = 0.5 * p0 - p1 + 0.5 * p2;
			c[2] = -0.5 * p0 + 0.5 * p2;
			c[3] = p1;
			e[0] = e[2] = p1;
			e[1] = e[3] = p2;
			break;
		case 2:
			c[0] = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
			c[1] = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
			c[2] = -0.5 * p0 + 0.5 * p2;
			c[3] = p1;
			e[0] = e[2] = p1;
			e[1] = e[3] = p2;
			break;
		default:
			c[0] = p0 - 3.0 * p1 + 3.0 * p2 - p3;
			c[1] = 3.0 * p1 - 6.0 * p2 + 3.0 * p3;
			c[2] = 3.0 * p2 - 3.0 * p3;
			c[3] = p3;
			e[0] = p0;
			e[1] = p1;
			e[2] = p2;
			e[3] = p3;
			break;
		}
		s->a[k] = c[0];
		s->b[k] = c[1];
		s->c[k] = c[2];
		s->d[k] = c[3];
		double *out = k == 0 ? x : y;
		for (int j = 0; j < 4; j++)
			out[j] = e[j];
	}
}

/* POV-Ray's extrema shortcut for quadratic and cubic segments: the curve's turning points
 * replace corners 0 and 1 (the roots' order decides which). */
static void turning_points(const struct segment *s, double *e, int k)
{
	double c[3] = {3.0 * s->a[k], 2.0 * s->b[k], s->c[k]}, r[2];
	int n = nb_polysolve_roots(2, c, r, 0, 0.0);
	while (n--)
		if (r[n] >= 0.0 && r[n] <= 1.0)
			e[n] = cubic_at(s->a, s->b, s->c, s->d, k, r[n]);
}

static int closes(const double *p, const double *first)
{
	return fabs(p[0] - first[0]) < NB_EPSILON && fabs(p[1] - first[1]) < NB_EPSILON;
}

/* Index of the next segment's first point after a segment starting at i (POV-Ray's walk:
 * a point equal to the sub-curve's first point closes it). */
static int advance(int spline, const double (*p)[2], int n, int i, const double **first)
{
	switch (spline) {
	case 0:
		if (closes(p[i + 1], *first)) {
			i++;
			if (i + 1 < n)
				*first = p[i + 1];
		}
		break;
	case 1:
		if (closes(p[i + 2], *first)) {
			i += 2;
			if (i + 2 < n)
				*first = p[i + 2];
		}
		break;
	case 2:
		if (closes(p[i + 2], *first)) {
			i += 3;
			if (i + 2 < n)
				*first = p[i + 2];
		}
		break;
	default:
		i += 3;
		break;
	}
	return i + 1;
}

static void conic_scale(double *lo, double *hi, double h1, double h2)
{
	double v[4] = {*lo * h1, *lo * h2, *hi * h1, *hi * h2};
	*lo = min4(v);
	*hi = max4(v);
}

int nb_prism_setup(struct nb_object *o, struct nb_arena *arena, int degenerate, const char **msg)
{
	int spline = o->u.prism.spline, n = o->u.prism.n;
	const double (*p)[2] = (const double (*)[2])o->u.prism.pts;
	int need = spline == 0 ? 1 : spline == 1 ? 2 : 3;
	struct prism_data *pd = nb_arena_alloc(arena, sizeof *pd);
	struct segment *seg = nb_arena_alloc(arena, (size_t)(n > 0 ? n : 1) * sizeof *seg);
	*msg = NULL;
	if (!pd || !seg) {
		*msg = "out of memory";
		return -1;
	}
	double xmin = BOUND_HUGE, ymin = BOUND_HUGE, xmax = -BOUND_HUGE, ymax = -BOUND_HUGE;
	const double *first = spline == 0 ? p[0] : p[1];
	int count = 0;
	for (int i = 0; i < n - 1;) {
		if (i + need >= n) {
			*msg = spline == 0 || spline == 3
				       ? "Too few points in prism. Prism not closed? Control points missing?"
				       : "Too few points in prism.";
			return -1;
		}
		struct segment *s = &seg[count++];
		double x[4], y[4];
		segment_from(spline, p, i, s, x, y);
		if (spline == 1 || spline == 2) {
			turning_points(s, x, 0);
			turning_points(s, y, 1);
		}
		s->x1 = min4(x);
		s->x2 = s->u2 = max4(x);
		s->y1 = s->v1 = min4(y);
		s->y2 = s->v2 = max4(y);
		xmin = fmin(xmin, s->x1);
		xmax = fmax(xmax, s->x2);
		ymin = fmin(ymin, s->y1);
		ymax = fmax(ymax, s->y2);
		i = advance(spline, p, n, i, &first);
	}
	pd->n = count;
	pd->degenerate = degenerate;
	pd->seg = seg;
	pd->x1 = pd->u1 = xmin;
	pd->x2 = pd->u2 = xmax;
	pd->y1 = pd->v1 = ymin;
	pd->y2 = pd->v2 = ymax;
	if (o->u.prism.sweep == 1) {
		double h1 = o->u.prism.height1, h2 = o->u.prism.height2;
		for (int i = 0; i < count; i++) {
			conic_scale(&seg[i].x1, &seg[i].x2, h1, h2);
			conic_scale(&seg[i].y1, &seg[i].y2, h1, h2);
		}
		conic_scale(&pd->x1, &pd->x2, h1, h2);
		conic_scale(&pd->y1, &pd->y2, h1, h2);
	}
	o->u.prism.data = pd;
	return 0;
}

/* Even-odd count of the curve's crossings with the +u ray from (u, v). */
static int in_curve(const struct nb_object *o, double u, double v)
{
	const struct prism_data *pd = o->u.prism.data;
	int nc = 0;
	if (!(u >= pd->u1 && u <= pd->u2 && v >= pd->v1 && v <= pd->v2))
		return 0;
	for (int i = 0; i < pd->n; i++) {
		const struct segment *s = &pd->seg[i];
		if (!(v >= s->v1 && v <= s->v2 && u <= s->u2))
			continue;
		double c[4] = {s->a[1], s->b[1], s->c[1], s->d[1] - v}, r[3];
		int n = nb_polysolve_roots(3, c, r, o->u.prism.sturm, 0.0);
		while (n--) {
			double w = r[n];
			if (w >= 0.0 && w <= 1.0 && cubic_at(s->a, s->b, s->c, s->d, 0, w) - u >= 0.0)
				nc++;
		}
	}
	return nc & 1;
}

/* Whether the 2-D ray p + t d (x and z) meets the rectangle [x1, x2] x [z1, z2] ahead. */
static int test_rectangle(nb_vec3 p, nb_vec3 d, double x1, double z1, double x2, double z2)
{
	double dmin, dmax;
	if (fabs(d.x) > NB_EPSILON) {
		dmin = ((d.x > 0 ? x1 : x2) - p.x) / d.x;
		dmax = ((d.x > 0 ? x2 : x1) - p.x) / d.x;
		if (dmax < NB_EPSILON || dmin > dmax)
			return 0;
	} else {
		if (p.x < x1 || p.x > x2)
			return 0;
		dmin = -BOUND_HUGE;
		dmax = BOUND_HUGE;
	}
	if (fabs(d.z) > NB_EPSILON) {
		double tmin = ((d.z > 0 ? z1 : z2) - p.z) / d.z;
		double tmax = ((d.z > 0 ? z2 : z1) - p.z) / d.z;
		if (tmax < dmax) {
			if (tmax < NB_EPSILON)
				return 0;
			if (tmin > dmin ? tmin > tmax : dmin > tmax)
				return 0;
		} else if (tmin > dmin && tmin > dmax) {
			return 0;
		}
	} else if (p.z < z1 || p.z > z2) {
		return 0;
	}
	return 1;
}

/* Modified Cohen-Sutherland: the ray points away from the rectangle on some side. */
static int outside_rect(nb_vec3 p, nb_vec3 d, double x1, double x2, double y1, double y2)
{
	return (d.x >= 0.0 && p.x > x2) || (d.x <= 0.0 && p.x < x1) || (d.z >= 0.0 && p.z > y2) ||
	       (d.z <= 0.0 && p.z < y1);
}

struct ray_ctx {
	const struct nb_object *o;
	const struct nb_ray *r;
	double tmax, len;
	int flag, n;
	struct nb_isect_stack *st;
};

static int push(struct ray_ctx *c, double k, int part)
{
	double dist = k / c->len;
	if (!(dist > PRISM_DEPTH_TOLERANCE && dist < NB_MAX_DISTANCE))
		return 0;
	int rc = nb_shape_push(c->st, c->o, c->r, dist, c->tmax, part | c->flag);
	if (rc < 0)
		return -1;
	c->n += rc;
	return 0;
}

/* The cap planes at height h (scaled by 1/h for conic sweeps). */
static int caps(struct ray_ctx *c, nb_vec3 p, nb_vec3 d, int conic)
{
	const struct nb_object *o = c->o;
	double hs[2] = {o->u.prism.height2, o->u.prism.height1};
	int parts[2] = {CAP_HIT, BASE_HIT};
	for (int i = 0; i < 2; i++) {
		double h = hs[i];
		if (conic && !(fabs(h) > NB_EPSILON))
			continue;
		double k = (h - p.y) / d.y;
		if (!(k > PRISM_DEPTH_TOLERANCE && k < NB_MAX_DISTANCE))
			continue;
		double u = p.x + k * d.x, v = p.z + k * d.z;
		if (conic) {
			u /= h;
			v /= h;
		}
		if (in_curve(o, u, v) && push(c, k, parts[i]) < 0)
			return -1;
	}
	return 0;
}

/* Roots w of the segment's equation along the ray; returns how many. */
static int segment_roots(const struct nb_object *o, const struct segment *s, nb_vec3 p,
			 nb_vec3 d, double *w)
{
	int spline = o->u.prism.spline;
	double x[4];
	if (o->u.prism.sweep == 0) {
		if (spline >= 2 && !test_rectangle(p, d, s->x1, s->y1, s->x2, s->y2))
			return 0;
		x[0] = s->a[0] * d.z - s->a[1] * d.x;
		x[1] = s->b[0] * d.z - s->b[1] * d.x;
		x[2] = s->c[0] * d.z - s->c[1] * d.x;
		x[3] = d.z * (s->d[0] - p.x) - d.x * (s->d[1] - p.z);
	} else {
		double k1 = p.z * d.y - p.y * d.z, k2 = p.y * d.x - p.x * d.y;
		double k3 = p.x * d.z - p.z * d.x;
		x[0] = s->a[0] * k1 + s->a[1] * k2;
		x[1] = s->b[0] * k1 + s->b[1] * k2;
		x[2] = s->c[0] * k1 + s->c[1] * k2;
		x[3] = s->d[0] * k1 + s->d[1] * k2 + k3;
	}
	if (spline == 0) {
		if (!(fabs(x[2]) > NB_EPSILON))
			return 0;
		w[0] = -x[3] / x[2];
		return 1;
	}
	if (spline == 1)
		return nb_polysolve_roots(2, x + 1, w, 0, 0.0);
	return nb_polysolve_roots(3, x, w, o->u.prism.sturm, 0.0);
}

/* Depth along the normalised local ray of the root w of segment s, or NAN. */
static double root_depth(const struct nb_object *o, const struct segment *s, nb_vec3 p,
			 nb_vec3 d, double w)
{
	double kx = cubic_at(s->a, s->b, s->c, s->d, 0, w);
	double kz = cubic_at(s->a, s->b, s->c, s->d, 1, w);
	if (o->u.prism.sweep == 0)
		return fabs(d.x) > NB_EPSILON ? (kx - p.x) / d.x : (kz - p.z) / d.z;
	double h = d.x - kx * d.y;
	if (fabs(h) > NB_EPSILON)
		return (kx * p.y - p.x) / h;
	h = d.z - kz * d.y;
	return fabs(h) > NB_EPSILON ? (kz * p.y - p.z) / h : NAN;
}

void nb_prism_prepare(struct nb_object *o)
{
	const struct prism_data *pd = o->u.prism.data;
	if (!pd)
		return;
	double h1 = o->u.prism.height1, h2 = o->u.prism.height2;
	nb_pov_box_make(o->trans, nb_v3(pd->x1, h1, pd->y1),
			nb_v3(pd->x2 - pd->x1, h2 - h1, pd->y2 - pd->y1), o->u.prism.pov_lo,
			o->u.prism.pov_len);
	o->u.prism.pov_box = 1;
}

int nb_prism_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		       int flip, struct nb_isect_stack *st)
{
	const struct prism_data *pd = o->u.prism.data;
	if (!pd || pd->n == 0 || pd->degenerate)
		return 0;
	/* POV-Ray asks an object that is not a CSG child for its hits only when the ray
	 * passes its float box; a clipped or bounded object's box may be its clip's or bound's,
	 * which is not followed here. */
	if (!(flip & NB_FLIP_CHILD) && o->u.prism.pov_box && o->n_clip == 0 && o->n_bound == 0 &&
	    !nb_pov_box_hit(o->u.prism.pov_lo, o->u.prism.pov_len, r))
		return 0;
	int inv = o->inverse ^ NB_FLIP_INV(flip);
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	double len = nb_v3_len(d);
	if (!(len > 0))
		return 0;
	d = nb_v3_scale(d, 1.0 / len);
	if (outside_rect(p, d, pd->x1, pd->x2, pd->y1, pd->y2))
		return 0;
	struct ray_ctx c = {o, r, tmax, len, inv ? NB_PART_INVERTED : 0, 0, st};
	double h1 = o->u.prism.height1, h2 = o->u.prism.height2;
	int conic = o->u.prism.sweep == 1;
	if (fabs(d.y) < NB_EPSILON) {
		if (p.y < h1 || p.y > h2)
			return 0;
	} else if (!o->u.prism.open && caps(&c, p, d, conic) < 0) {
		return -1;
	}
	if (!(fabs(d.x) > NB_EPSILON || fabs(d.z) > NB_EPSILON))
		return c.n;
	for (int j = 0; j < pd->n; j++) {
		const struct segment *s = &pd->seg[j];
		if (outside_rect(p, d, s->x1, s->x2, s->y1, s->y2))
			continue;
		double w[3];
		int n = segment_roots(o, s, p, d, w);
		while (n--) {
			if (!(w[n] >= 0.0 && w[n] <= 1.0))
				continue;
			double k = root_depth(o, s, p, d, w[n]);
			double h = p.y + k * d.y;
			if (!(h >= h1 && h <= h2))
				continue;
			if (push(&c, k, SPLINE_HIT | (j << PART_SEGMENT_SHIFT)) < 0)
				return -1;
		}
	}
	return c.n;
}

int nb_prism_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	if (!o->u.prism.data)
		return !!inv;
	nb_vec3 q = nb_shape_local_point(o, p);
	int in = 0;
	if (q.y >= o->u.prism.height1 && q.y < o->u.prism.height2) {
		if (o->u.prism.sweep == 1) {
			if (fabs(q.y) > NB_EPSILON) {
				q.x /= q.y;
				q.z /= q.y;
			} else {
				q.x = q.z = HUGE_VAL;
			}
		}
		in = in_curve(o, q.x, q.z);
	}
	return in != !!inv;
}

/* The parameter of segment s nearest the curve point (u, v): hits keep only the segment,
 * so the parameter is found again from the point (both coordinate equations are solved
 * and the root that lands closest wins). */
static double segment_param(const struct nb_object *o, const struct segment *s, double u,
			    double v)
{
	double best = 0.0, best_err = INFINITY;
	double q[2] = {u, v};
	for (int k = 0; k < 2; k++) {
		double c[4] = {s->a[k], s->b[k], s->c[k], s->d[k] - q[k]}, r[3];
		int n = nb_polysolve_roots(3, c, r, o->u.prism.sturm, 0.0);
		for (int i = 0; i < n; i++) {
			double w = fmin(1.0, fmax(0.0, r[i]));
			double ex = cubic_at(s->a, s->b, s->c, s->d, 0, w) - u;
			double ez = cubic_at(s->a, s->b, s->c, s->d, 1, w) - v;
			double err = ex * ex + ez * ez;
			if (err < best_err) {
				best_err = err;
				best = w;
			}
		}
	}
	return best;
}

nb_vec3 nb_prism_normal(const struct nb_object *o, const struct nb_isect *h)
{
	const struct prism_data *pd = o->u.prism.data;
	nb_vec3 n = nb_v3(0, 1, 0);
	int face = h->part & 0xff;
	int j = h->part >> PART_SEGMENT_SHIFT;
	if (face == SPLINE_HIT && pd && j < pd->n) {
		const struct segment *s = &pd->seg[j];
		nb_vec3 q = nb_shape_local_point(o, h->p);
		int conic = o->u.prism.sweep == 1;
		if (conic && !(fabs(q.y) > NB_EPSILON))
			return nb_shape_world_normal(o, n);
		double u = conic ? q.x / q.y : q.x, v = conic ? q.z / q.y : q.z;
		double w = segment_param(o, s, u, v);
		n.x = w * (3.0 * s->a[1] * w + 2.0 * s->b[1]) + s->c[1];
		n.z = -(w * (3.0 * s->a[0] * w + 2.0 * s->b[0]) + s->c[0]);
		n.y = conic ? -(q.x * n.x + q.z * n.z) / q.y : 0.0;
	}
	return nb_shape_world_normal(o, n);
}

struct nb_bbox nb_prism_bbox(const struct nb_object *o)
{
	const struct prism_data *pd = o->u.prism.data;
	if (!pd)
		return nb_bbox_empty();
	struct nb_bbox b = {nb_v3(pd->x1, o->u.prism.height1, pd->y1),
			    nb_v3(pd->x2, o->u.prism.height2, pd->y2)};
	if (o->trans)
		b = nb_transform_bbox(o->trans, b);
	return nb_bbox_pad(b);
}
