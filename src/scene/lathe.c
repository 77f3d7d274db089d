/* lathe.c: POV-Ray's lathe, a 2-D spline curve in the local xy plane (x the radius, y the
 * height) turned about the y axis.
 *
 * The points are cut into segments S(w) = ((A w + B) w + C) w + D, w in [0, 1], per
 * component, as POV-Ray's Compute_Lathe does: linear (a segment per point pair), quadratic
 * (points i, i+1, i+2, the first a control point), cubic (Catmull-Rom over i..i+3, the
 * first and last control points) and Bezier (four points per segment, forward Bernstein
 * form). Each segment keeps a bounding cylinder (radius r1..r2, height h1..h2) found the
 * way POV-Ray finds it: the end points, with the turning points of quadratic and cubic
 * segments replacing two of the four corners, and a Bezier segment's control points.
 *
 * A ray r(k) = P + k D (D normalised in local space) meets the surface where
 * (Px + k Dx)^2 + (Pz + k Dz)^2 = x(w)^2 and Py + k Dy = y(w); eliminating k gives a
 * polynomial in w of twice the spline's degree, solved with POV-Ray's solvers (sturm on
 * request, never for linear splines). Roots with w in [0, 1] give k from the height
 * equation, or, for a ray level in y, from the circle equation at radius x(w). Depths must
 * exceed 1e-4 (this shape's own tolerance in POV-Ray). A hit keeps its segment in `part`
 * and its w in `w`, from which the normal is the rotated tangent.
 *
 * Inside: between the overall heights and radii, a point is inside when an odd number of
 * the roots w in [0, 1] of y(w) = Py (in segments whose height range holds Py, within
 * 1e-10) lie at a radius x(w) >= the point's.
 */
#include "scene/polysolve.h"
#include "scene/shape_int.h"

#define LATHE_DEPTH_TOLERANCE 1.0e-4
#define BOUND_HUGE 2.0e10
#define PART_SEGMENT_SHIFT 9 /* the segment index lives above NB_PART_INVERTED */

struct lathe_segment {
	double a[2], b[2], c[2], d[2]; /* [0] radius, [1] height */
	double r1, r2, h1, h2;         /* bounding cylinder */
};

struct lathe_data {
	int n;
	struct lathe_segment *seg;
	double r1, r2, h1, h2; /* overall bounding cylinder */
};

static double poly3(const double *a, const double *b, const double *c, const double *d, int k,
		    double w)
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

/* Coefficients of the segment built on points p[i..] for component k, and its four
 * corner values e[]. */
static void coefficients(int spline, const double (*p)[2], int i, int k,
			 struct lathe_segment *s, double *e)
{
	double p0 = p[i][k], p1 = p[i + 1][k];
	double p2 = spline >= 1 ? p[i + 2][k] : 0.0, p3 = spline >= 2 ? p[i + 3][k] : 0.0;
	double c[4] = {0.0, 0.0, 0.0, 0.0};
	switch (spline) {
	case 0:
		c[2] = p1 - p0;
		c[3] = p0;
		e[0] = e[2] = p0;
		e[1] = e[3] = p1;
		break;
	case 1:
		c[1] = 0.5 * p0 - p1 + 0.5 * p2;
		c[2] = 0.5 * p2 - 0.5 * p0;
		c[3] = p1;
		e[0] = e[2] = p1;
		e[1] = e[3] = p2;
		break;
	case 2:
		c[0] = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
		c[1] = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
		c[2] = 0.5 * p2 - 0.5 * p0;
		c[3] = p1;
		e[0] = e[2] = p1;
		e[1] = e[3] = p2;
		break;
	default:
		c[0] = p3 - 3.0 * p2 + 3.0 * p1 - p0;
		c[1] = 3.0 * p2 - 6.0 * p1 + 3.0 * p0;
		c[2] = 3.0 * p1 - 3.0 * p0;
		c[3] = p0;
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
}

/* POV-Ray's extrema shortcut: the turning points in [0, 1] replace corners 0 and 1 (by the
 * roots' order). */
static void turning_points(const struct lathe_segment *s, int k, double *e)
{
	double c[3] = {3.0 * s->a[k], 2.0 * s->b[k], s->c[k]}, r[2];
	int n = nb_polysolve_roots(2, c, r, 0, 0.0);
	while (n--)
		if (r[n] >= 0.0 && r[n] <= 1.0)
			e[n] = poly3(s->a, s->b, s->c, s->d, k, r[n]);
}

int nb_lathe_setup(struct nb_object *o, struct nb_arena *arena, const double (*p)[2], int n)
{
	int spline = o->u.lathe.spline;
	int count = spline == 0 ? n - 1 : spline == 1 ? n - 2 : spline == 2 ? n - 3 : n / 4;
	struct lathe_data *ld = nb_arena_alloc(arena, sizeof *ld);
	struct lathe_segment *seg = nb_arena_alloc(arena, (size_t)(count > 0 ? count : 1) * sizeof *seg);
	if (!ld || !seg)
		return -1;
	ld->r1 = ld->h1 = BOUND_HUGE;
	ld->r2 = ld->h2 = -BOUND_HUGE;
	for (int j = 0; j < count; j++) {
		struct lathe_segment *s = &seg[j];
		int i = spline == 3 ? 4 * j : j;
		double x[4], y[4];
		coefficients(spline, p, i, 0, s, x);
		coefficients(spline, p, i, 1, s, y);
		if (spline == 1 || spline == 2) {
			turning_points(s, 0, x);
			turning_points(s, 1, y);
		}
		s->r1 = min4(x);
		s->r2 = max4(x);
		s->h1 = min4(y);
		s->h2 = max4(y);
		ld->r1 = fmin(ld->r1, s->r1);
		ld->r2 = fmax(ld->r2, s->r2);
		ld->h1 = fmin(ld->h1, s->h1);
		ld->h2 = fmax(ld->h2, s->h2);
	}
	ld->n = count;
	ld->seg = seg;
	o->u.lathe.data = ld;
	return 0;
}

struct hit_ctx {
	const struct nb_object *o;
	const struct nb_ray *r;
	double tmax;
	int flag;
	int n;
	struct nb_isect_stack *st;
};

static int push(struct hit_ctx *c, double dist, int seg, double w)
{
	if (!(dist > LATHE_DEPTH_TOLERANCE && dist < NB_MAX_DISTANCE))
		return 0;
	int rc = nb_shape_push(c->st, c->o, c->r, dist, c->tmax,
			       (seg << PART_SEGMENT_SHIFT) | c->flag);
	if (rc < 0)
		return -1;
	if (rc > 0)
		c->st->v[c->st->n - 1].w = w;
	c->n += rc;
	return 0;
}

/* The polynomial in w whose roots are where the ray meets segment s: degree 2, 4 or 6 for
 * linear, quadratic, cubic/Bezier splines, as POV-Ray writes its coefficients. */
static int segment_poly(int spline, const struct lathe_segment *s, nb_vec3 p, nb_vec3 d,
			double r, double m, double *x)
{
	const double *A = s->a, *B = s->b, *C = s->c, *D = s->d;
	double dy2 = d.y * d.y, e = D[1] - p.y;
	double last = e * (e * r + 2.0 * d.y * m) + dy2 * (p.x * p.x + p.z * p.z - D[0] * D[0]);
	double lin = 2.0 * (C[1] * (e * r + d.y * m) - C[0] * D[0] * dy2);
	switch (spline) {
	case 0:
		x[0] = C[1] * C[1] * r - C[0] * C[0] * dy2;
		x[1] = lin;
		x[2] = last;
		return 2;
	case 1:
		x[0] = B[1] * B[1] * r - B[0] * B[0] * dy2;
		x[1] = 2.0 * (B[1] * C[1] * r - B[0] * C[0] * dy2);
		x[2] = r * (2.0 * B[1] * e + C[1] * C[1]) + 2.0 * B[1] * d.y * m -
		       (2.0 * B[0] * D[0] + C[0] * C[0]) * dy2;
		x[3] = lin;
		x[4] = last;
		return 4;
	default:
		x[0] = A[1] * A[1] * r - A[0] * A[0] * dy2;
		x[1] = 2.0 * (A[1] * B[1] * r - A[0] * B[0] * dy2);
		x[2] = (2.0 * A[1] * C[1] + B[1] * B[1]) * r -
		       (2.0 * A[0] * C[0] + B[0] * B[0]) * dy2;
		x[3] = 2.0 * ((A[1] * D[1] + B[1] * C[1] - A[1] * p.y) * r + A[1] * d.y * m -
			      (A[0] * D[0] + B[0] * C[0]) * dy2);
		x[4] = (2.0 * B[1] * e + C[1] * C[1]) * r + 2.0 * B[1] * d.y * m -
		       (2.0 * B[0] * D[0] + C[0] * C[0]) * dy2;
		x[5] = lin;
		x[6] = last;
		return 6;
	}
}

/* The depths along the ray of the root w of segment j. */
static int root_hits(struct hit_ctx *c, const struct lathe_segment *s, int j, double w,
		     nb_vec3 p, nb_vec3 d, double len, double r, double m)
{
	if (fabs(d.y) > NB_EPSILON) {
		double k = poly3(s->a, s->b, s->c, s->d, 1, w) - p.y;
		return push(c, k / (d.y * len), j, w);
	}
	double x = poly3(s->a, s->b, s->c, s->d, 0, w);
	double q[3] = {r, 2.0 * m, p.x * p.x + p.z * p.z - x * x}, k[2];
	int n = nb_polysolve_roots(2, q, k, 0, 0.0);
	while (n--)
		if (push(c, k[n] / len, j, w) < 0)
			return -1;
	return 0;
}

int nb_lathe_intersect(const struct nb_object *o, const struct nb_ray *ray, double tmax,
		       int inv, struct nb_isect_stack *st)
{
	const struct lathe_data *ld = o->u.lathe.data;
	if (!ld || ld->n == 0)
		return 0;
	nb_vec3 p, d;
	double len;
	if (!nb_revolution_ray(o, ray, ld->h1, ld->h2, ld->r2, &p, &d, &len))
		return 0;
	double r = d.x * d.x + d.z * d.z;
	double r0 = fabs(p.x * d.z - p.z * d.x);
	if (r > 0.0)
		r0 /= sqrt(r);
	if (r0 > ld->r2)
		return 0;
	double m = d.x * p.x + d.z * p.z;
	struct hit_ctx c = {o, ray, tmax, inv ? NB_PART_INVERTED : 0, 0, st};
	int spline = o->u.lathe.spline, sturm = o->u.lathe.sturm && spline != 0;
	for (int j = 0; j < ld->n; j++) {
		const struct lathe_segment *s = &ld->seg[j];
		if (!nb_bcyl_admits(s->r1, s->r2, s->h1, s->h2, p, d))
			continue;
		double x[7], w[6];
		int deg = segment_poly(spline, s, p, d, r, m, x);
		int n = nb_polysolve_roots(deg, x, w, sturm, 0.0);
		while (n--)
			if (w[n] >= 0.0 && w[n] <= 1.0 &&
			    root_hits(&c, s, j, w[n], p, d, len, r, m) < 0)
				return -1;
	}
	return c.n;
}

int nb_lathe_inside(const struct nb_object *o, nb_vec3 wp, int inv)
{
	const struct lathe_data *ld = o->u.lathe.data;
	int crossings = 0;
	nb_vec3 p = nb_shape_local_point(o, wp);
	if (ld && p.y >= ld->h1 && p.y <= ld->h2) {
		double r = sqrt(p.x * p.x + p.z * p.z);
		if (r >= ld->r1 && r <= ld->r2) {
			for (int i = 0; i < ld->n; i++) {
				const struct lathe_segment *s = &ld->seg[i];
				if (p.y < s->h1 - NB_EPSILON || p.y > s->h2 + NB_EPSILON)
					continue;
				double x[4] = {s->a[1], s->b[1], s->c[1], s->d[1] - p.y}, w[3];
				int n = nb_polysolve_roots(3, x, w, o->u.lathe.sturm, 0.0);
				while (n--)
					if (w[n] >= 0.0 && w[n] <= 1.0 &&
					    poly3(s->a, s->b, s->c, s->d, 0, w[n]) - r >= 0.0)
						crossings++;
			}
		}
	}
	return (crossings & 1) ? !inv : inv;
}

nb_vec3 nb_lathe_normal(const struct nb_object *o, const struct nb_isect *h)
{
	const struct lathe_data *ld = o->u.lathe.data;
	const struct lathe_segment *s = &ld->seg[h->part >> PART_SEGMENT_SHIFT];
	nb_vec3 p = nb_shape_local_point(o, h->p), n = nb_v3(0.0, 1.0, 0.0);
	double r = p.x * p.x + p.z * p.z;
	if (r > NB_EPSILON) {
		r = sqrt(r);
		double w = h->w;
		double dx = w * (3.0 * s->a[0] * w + 2.0 * s->b[0]) + s->c[0];
		double dy = w * (3.0 * s->a[1] * w + 2.0 * s->b[1]) + s->c[1];
		n = nb_v3(dy * p.x, -dx * r, dy * p.z);
	}
	return nb_shape_world_normal(o, n);
}

struct nb_bbox nb_lathe_bbox(const struct nb_object *o)
{
	const struct lathe_data *ld = o->u.lathe.data;
	if (!ld || ld->n == 0)
		return nb_bbox_empty();
	struct nb_bbox b = {nb_v3(-ld->r2, ld->h1, -ld->r2), nb_v3(ld->r2, ld->h2, ld->r2)};
	if (o->trans)
		b = nb_transform_bbox(o->trans, b);
	return nb_bbox_pad(b);
}

/* POV-Ray's Lathe::UVCoord v: the hit's segment plus its spline parameter, over the
 * number of segments, at most 1. */
double nb_lathe_hit_v(const struct nb_object *o, const struct nb_isect *h)
{
	const struct lathe_data *ld = o->u.lathe.data;
	if (!ld || ld->n == 0)
		return 0.0;
	double v = (h->w + (double)(h->part >> PART_SEGMENT_SHIFT)) / ld->n;
	return v > 1.0 ? 1.0 : v;
}
