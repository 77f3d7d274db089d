/* glyph.c: one glyph of POV-Ray 3.7's `text` (scene/glyph.h): the outline in the local xy
 * plane extruded from z = 0 to z = depth. A text object is a union of these, one per
 * character, each translated to its place in the string (sdl/parse_text.c).
 *
 * Intersection follows POV-Ray's TrueType object: the ray goes to local space (direction
 * not renormalised, so depths are the world ray's); the front face z = 0 and the back face
 * z = depth count where the point there passes the glyph's inside test; unless the ray
 * runs along z, every segment of the outline is cut with the ray's projection onto the xy
 * plane (a line by its parameter in [0, 1], a quadratic Bezier by the roots of a quadratic
 * in [0, 1]), and the cut counts when its z is in [0, depth]. Every hit must be deeper than
 * 1e-6. Inside: 0 <= z <= depth and the inside test, an even-odd count of the crossings of
 * a ray towards +x with the outline, with POV-Ray's rules for end points.
 */
#include "scene/glyph.h"
#include "scene/shape_int.h"

#define GLYPH_TOLERANCE 1.0e-6 /* POV-Ray's TTF_Tolerance */
#define COEFF_LIMIT 1.0e-20

enum { FRONT_HIT = 1, BACK_HIT = 2, SIDE_HIT = 3 };

void nb_glyph_add_contour(struct nb_glyph *g, const double *x, const double *y,
			  const unsigned char *on, int n)
{
	double x0 = x[0], y0 = y[0];
	for (int j = 1; j <= n; j++) {
		int k = j % n; /* POV-Ray repeats the first point after the last */
		struct nb_glyph_segment *s = &g->seg[g->n_seg];
		s->x0 = x0;
		s->y0 = y0;
		s->x1 = x[k];
		s->y1 = y[k];
		if (on[k]) {
			s->curve = 0;
			x0 = s->x1;
			y0 = s->y1;
			/* Zero-length lines (after a curve ending on this point) never count. */
			if (s->x0 != s->x1 || s->y0 != s->y1)
				g->n_seg++;
			continue;
		}
		s->curve = 1;
		if (j == n) {
			s->x2 = x[0];
			s->y2 = y[0];
		} else {
			int m = (j + 1) % n;
			s->x2 = x[m];
			s->y2 = y[m];
			if (!on[m]) {
				s->x2 = 0.5 * (s->x1 + s->x2);
				s->y2 = 0.5 * (s->y1 + s->y2);
			}
		}
		x0 = s->x2;
		y0 = s->y2;
		g->n_seg++;
	}
}

/* POV-Ray's quadratic solver: the roots of c[0] s^2 + c[1] s + c[2] = 0 in
 * [lo, hi], the larger-numerator root first. */
static int solve_quad(const double *c, double *s, double lo, double hi)
{
	double a = c[0], b = -c[1], k = c[2];
	if (fabs(a) < COEFF_LIMIT) {
		if (fabs(b) < COEFF_LIMIT)
			return 0;
		double q = k / b;
		if (q >= lo && q <= hi) {
			s[0] = q;
			return 1;
		}
		return 0;
	}
	double d = b * b - 4.0 * a * k;
	if (d < NB_EPSILON)
		return 0;
	d = sqrt(d);
	double t = 2.0 * a, q = (b + d) / t;
	int n = 0;
	if (q >= lo && q <= hi)
		s[n++] = q;
	q = (b - d) / t;
	if (q >= lo && q <= hi)
		s[n++] = q;
	return n;
}

static int line_crosses(const struct nb_glyph_segment *s, double x, double y)
{
	if (s->y0 == s->y1)
		return 0;
	if ((s->y0 < y) == (s->y1 < y))
		return 0;
	int r0 = s->x0 > x, r1 = s->x1 > x;
	if (r0 && r1)
		return 1;
	if (!r0 && !r1)
		return 0;
	double m = (s->y1 - s->y0) / (s->x1 - s->x0);
	double b = (s->y1 - y) - m * (s->x1 - x);
	return b / m < NB_EPSILON;
}

/* Whether a root at s really is on the curve's span in y (POV-Ray drops roots at the
 * ends when y is beyond the end point and the control point). */
static int root_kept(const struct nb_glyph_segment *s, double r, double y)
{
	if (r <= NB_EPSILON)
		return !((y <= s->y0 && y < s->y1) || (y >= s->y0 && y > s->y1));
	if (r >= 1.0 - NB_EPSILON)
		return !((y < s->y2 && y < s->y1) || (y > s->y2 && y > s->y1));
	return 1;
}

static int curve_crosses(const struct nb_glyph_segment *s, double x, double y)
{
	if ((s->y0 < y && s->y1 < y && s->y2 < y) || (s->y0 > y && s->y1 > y && s->y2 > y))
		return 0;
	double c[3] = {s->y0 - 2.0 * s->y1 + s->y2, 2.0 * (s->y1 - s->y0), s->y0 - y};
	double r[2], kept[2];
	int k = solve_quad(c, r, 0.0, 1.0), n = 0;
	for (int i = 0; i < k; i++)
		if (root_kept(s, r[i], y))
			kept[n++] = r[i];
	double a = s->x0 - 2.0 * s->x1 + s->x2, b = 2.0 * (s->x1 - s->x0);
	int count = 0;
	for (int i = 0; i < n; i++)
		if ((a * kept[i] + b) * kept[i] + s->x0 > x)
			count++;
	return count;
}

int nb_glyph_contains(const struct nb_glyph *g, double x, double y)
{
	int crossings = 0;
	for (int i = 0; i < g->n_seg; i++) {
		const struct nb_glyph_segment *s = &g->seg[i];
		crossings += s->curve ? curve_crosses(s, x, y) : line_crosses(s, x, y);
	}
	return crossings & 1;
}

/* Pushes a hit at t when it is deeper than the glyph's tolerance. */
static int push(struct nb_isect_stack *st, const struct nb_object *o, const struct nb_ray *r,
		double t, double tmax, int part, int seg, int *n)
{
	if (!(t > GLYPH_TOLERANCE))
		return 0;
	int start = st->n, k = nb_shape_push(st, o, r, t, tmax, part);
	if (k < 0)
		return -1;
	if (k > 0)
		st->v[start].elem = seg;
	*n += k;
	return 0;
}

static int faces(const struct nb_object *o, const struct nb_ray *r, nb_vec3 p, nb_vec3 d,
		 double tmax, int part, struct nb_isect_stack *st, int *n)
{
	const struct nb_glyph *g = o->u.glyph.g;
	if (fabs(d.z) < NB_EPSILON)
		return 0;
	double t = -p.z / d.z;
	if (nb_glyph_contains(g, p.x + t * d.x, p.y + t * d.y) && t > 0.0 &&
	    push(st, o, r, t, tmax, part | FRONT_HIT, 0, n))
		return -1;
	t += o->u.glyph.depth / d.z;
	if (nb_glyph_contains(g, p.x + t * d.x, p.y + t * d.y) && t > 0.0 &&
	    push(st, o, r, t, tmax, part | BACK_HIT, 0, n))
		return -1;
	return 0;
}

int nb_glyph_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		       int inv, struct nb_isect_stack *st)
{
	const struct nb_glyph *g = o->u.glyph.g;
	double depth = o->u.glyph.depth;
	nb_vec3 p, d;
	int n = 0, part = inv ? NB_PART_INVERTED : 0;
	nb_shape_local_ray(o, r, &p, &d);
	if (faces(o, r, p, d, tmax, part, st, &n))
		return -1;
	int along_x = fabs(d.x) >= NB_EPSILON;
	if (!along_x && fabs(d.y) < NB_EPSILON)
		return n;
	double a = d.y, b = -d.x, c = p.y * d.x - p.x * d.y;
	for (int i = 0; i < g->n_seg; i++) {
		const struct nb_glyph_segment *s = &g->seg[i];
		double ts[2];
		int k = 0;
		if (!s->curve) {
			double d0 = s->x1 - s->x0, d1 = s->y1 - s->y0;
			double den = d1 * d.x - d0 * d.y;
			if (fabs(den) < NB_EPSILON)
				continue;
			double w = (d.x * (p.y - s->y0) - d.y * (p.x - s->x0)) / den;
			if (w < 0.0 || w > 1.0)
				continue;
			ts[k++] = along_x ? ((s->x0 + w * d0) - p.x) / d.x
					  : ((s->y0 + w * d1) - p.y) / d.y;
		} else {
			double xt2 = s->x0 - 2.0 * s->x1 + s->x2, xt1 = 2.0 * (s->x1 - s->x0);
			double yt2 = s->y0 - 2.0 * s->y1 + s->y2, yt1 = 2.0 * (s->y1 - s->y0);
			double cf[3] = {a * xt2 + b * yt2, a * xt1 + b * yt1, a * s->x0 + b * s->y0 + c};
			double w[2];
			int m = solve_quad(cf, w, 0.0, 1.0);
			for (int l = 0; l < m; l++)
				ts[k++] = along_x ? ((w[l] * w[l] * xt2 + w[l] * xt1 + s->x0) - p.x) / d.x
						  : ((w[l] * w[l] * yt2 + w[l] * yt1 + s->y0) - p.y) / d.y;
		}
		for (int l = 0; l < k; l++) {
			double z = p.z + ts[l] * d.z;
			if (z >= 0 && z <= depth && push(st, o, r, ts[l], tmax, part | SIDE_HIT, i, &n))
				return -1;
		}
	}
	return n;
}

int nb_glyph_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	nb_vec3 q = nb_shape_local_point(o, p);
	int in = q.z >= 0.0 && q.z <= o->u.glyph.depth &&
		 nb_glyph_contains(o->u.glyph.g, q.x, q.y);
	return in != !!inv;
}

/* The curve parameter of local point (x, y) on s: of the roots of x(w) = x and y(w) = y,
 * the one whose point is nearest. */
static double curve_param(const struct nb_glyph_segment *s, double x, double y)
{
	double best = 0.0, err = INFINITY;
	const double c0[2] = {s->x0, s->y0}, c1[2] = {s->x1, s->y1}, c2[2] = {s->x2, s->y2};
	const double v[2] = {x, y};
	for (int k = 0; k < 2; k++) {
		double cf[3] = {c0[k] - 2.0 * c1[k] + c2[k], 2.0 * (c1[k] - c0[k]), c0[k] - v[k]};
		double w[2];
		int m = solve_quad(cf, w, -1e-6, 1.0 + 1e-6);
		for (int l = 0; l < m; l++) {
			double px = (s->x0 - 2.0 * s->x1 + s->x2) * w[l] * w[l] +
				    2.0 * (s->x1 - s->x0) * w[l] + s->x0;
			double py = (s->y0 - 2.0 * s->y1 + s->y2) * w[l] * w[l] +
				    2.0 * (s->y1 - s->y0) * w[l] + s->y0;
			double e = (px - x) * (px - x) + (py - y) * (py - y);
			if (e < err) {
				err = e;
				best = w[l];
			}
		}
	}
	return best;
}

nb_vec3 nb_glyph_normal(const struct nb_object *o, const struct nb_isect *h)
{
	int face = NB_PART_FACE(h->part);
	if (face == FRONT_HIT)
		return nb_shape_world_normal(o, nb_v3(0, 0, -1));
	if (face == BACK_HIT)
		return nb_shape_world_normal(o, nb_v3(0, 0, 1));
	const struct nb_glyph_segment *s = &o->u.glyph.g->seg[h->elem];
	if (!s->curve)
		return nb_shape_world_normal(o, nb_v3(s->y1 - s->y0, -(s->x1 - s->x0), 0));
	nb_vec3 q = nb_shape_local_point(o, h->p);
	double w = curve_param(s, q.x, q.y);
	double xt2 = s->x0 - 2.0 * s->x1 + s->x2, xt1 = 2.0 * (s->x1 - s->x0);
	double yt2 = s->y0 - 2.0 * s->y1 + s->y2, yt1 = 2.0 * (s->y1 - s->y0);
	return nb_shape_world_normal(o, nb_v3(2.0 * yt2 * w + yt1, -2.0 * xt2 * w - xt1, 0));
}

struct nb_bbox nb_glyph_bbox(const struct nb_object *o)
{
	const struct nb_glyph *g = o->u.glyph.g;
	double u = 1.0 / g->units_per_em;
	struct nb_bbox b = {nb_v3(g->xmin * u, g->ymin * u, -GLYPH_TOLERANCE),
			    nb_v3(g->xmax * u, g->ymax * u, o->u.glyph.depth + GLYPH_TOLERANCE)};
	return o->trans ? nb_transform_bbox(o->trans, b) : b;
}
