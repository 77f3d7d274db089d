/* sor.c: POV-Ray's surface of revolution, r^2 = A y^3 + B y^2 + C y + D per segment, turned
 * about the local y axis.
 *
 * n points give n - 3 segments as POV-Ray's Compute_Sor makes them: segment i runs from
 * point i+1 to point i+2 in height; its cubic in y matches the squared radii there and the
 * slopes of r^2 that the neighbouring points give (2 r dr/dy, with dr/dy the chord slope
 * from point i to i+2 and from i+1 to i+3). Coefficients below 1e-10 are set to 0. Each
 * segment's radius bounds come from its end radii and the radius at turning points of r^2
 * inside its height range (replacing corners 0 and 1 by the roots' order, POV-Ray's
 * shortcut). The caps are discs at the lowest and highest heights with the end segments'
 * r^2 there (negative taken as 0), skipped when r^2 <= 1e-4 or the sor is `open`.
 *
 * Intersection follows POV-Ray: in local space with the direction normalised, each
 * segment's cubic along the ray is solved in the depth k (sturm on request), and a root
 * counts when its height lies in the segment's range; depths must exceed 1e-4. Inside:
 * within the overall height range and radius, the first segment whose height range holds
 * the point decides (r^2 <= its cubic).
 */
#include "scene/polysolve.h"
#include "scene/shape_int.h"

#define SOR_DEPTH_TOLERANCE 1.0e-4
#define BOUND_HUGE 2.0e10
#define PART_SEGMENT_SHIFT 9

enum { BASE_PLANE = 1, CAP_PLANE = 2, CURVE = 3 };

struct sor_segment {
	double a, b, c, d;
	double r1, r2, h1, h2;
};

struct sor_data {
	int n;
	struct sor_segment *seg;
	double r1, r2, h1, h2;
	double base_r2, cap_r2; /* squared cap radii */
};

static double cubic(const struct sor_segment *s, double y)
{
	return y * (y * (y * s->a + s->b) + s->c) + s->d;
}

/* The determinant of the 3x3 minor of m without row r and column c, by the rule of Sarrus
 * with its products taken in the order POV-Ray's MInvers takes them (so the coefficients
 * round the same way). */
static double minor3(double m[4][4], int r, int c)
{
	double x[9];
	int n = 0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			if (i != r && j != c)
				x[n++] = m[i][j];
	double a = x[0], b = x[1], cc = x[2], d = x[3], e = x[4], f = x[5], g = x[6], h = x[7],
	       k = x[8];
	return a * e * k + b * f * g + cc * d * h - g * e * cc - h * f * a - k * d * b;
}

/* x = M^-1 k with M inverted through its cofactors; 0 when M is singular. */
static int solve4(double m[4][4], const double *k, double *x)
{
	double cof[4][4];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			cof[i][j] = minor3(m, i, j);
	double det = m[0][0] * cof[0][0] - m[0][1] * cof[0][1] + m[0][2] * cof[0][2] -
		     m[0][3] * cof[0][3];
	if (det == 0.0)
		return 0;
	for (int i = 0; i < 4; i++) {
		double inv[4];
		for (int j = 0; j < 4; j++)
			inv[j] = (((i + j) & 1) ? -cof[j][i] : cof[j][i]) / det;
		x[i] = k[0] * inv[0] + k[1] * inv[1] + k[2] * inv[2] + k[3] * inv[3];
	}
	return 1;
}

static void cubic_row(double *row, double w, int slope)
{
	if (slope) {
		row[0] = 3.0 * w * w;
		row[1] = 2.0 * w;
		row[2] = 1.0;
		row[3] = 0.0;
	} else {
		row[0] = w * w * w;
		row[1] = w * w;
		row[2] = w;
		row[3] = 1.0;
	}
}

static int make_segment(const double (*p)[2], int i, struct sor_segment *s)
{
	if (fabs(p[i + 2][1] - p[i][1]) < NB_EPSILON || fabs(p[i + 3][1] - p[i + 1][1]) < NB_EPSILON)
		return -1;
	double k[4], m[4][4], x[4];
	k[0] = p[i + 1][0] * p[i + 1][0];
	k[1] = p[i + 2][0] * p[i + 2][0];
	k[2] = 2.0 * p[i + 1][0] * ((p[i + 2][0] - p[i][0]) / (p[i + 2][1] - p[i][1]));
	k[3] = 2.0 * p[i + 2][0] * ((p[i + 3][0] - p[i + 1][0]) / (p[i + 3][1] - p[i + 1][1]));
	cubic_row(m[0], p[i + 1][1], 0);
	cubic_row(m[1], p[i + 2][1], 0);
	cubic_row(m[2], p[i + 1][1], 1);
	cubic_row(m[3], p[i + 2][1], 1);
	if (!solve4(m, k, x))
		return -1;
	for (int j = 0; j < 4; j++)
		if (fabs(x[j]) < NB_EPSILON)
			x[j] = 0.0;
	s->a = x[0];
	s->b = x[1];
	s->c = x[2];
	s->d = x[3];
	double y[2] = {p[i + 1][1], p[i + 2][1]};
	double e[4] = {p[i + 1][0], p[i + 2][0], p[i + 1][0], p[i + 2][0]};
	double c[3] = {3.0 * s->a, 2.0 * s->b, s->c}, r[2];
	int n = nb_polysolve_roots(2, c, r, 0, 0.0);
	while (n--)
		if (r[n] >= y[0] && r[n] <= y[1])
			e[n] = sqrt(cubic(s, r[n]));
	s->r1 = fmin(fmin(e[0], e[1]), fmin(e[2], e[3]));
	s->r2 = fmax(fmax(e[0], e[1]), fmax(e[2], e[3]));
	s->h1 = y[0];
	s->h2 = y[1];
	return 0;
}

int nb_sor_setup(struct nb_object *o, struct nb_arena *arena, const double (*p)[2], int n)
{
	int count = n - 3;
	struct sor_data *sd = nb_arena_alloc(arena, sizeof *sd);
	struct sor_segment *seg = nb_arena_alloc(arena, (size_t)(count > 0 ? count : 1) * sizeof *seg);
	if (!sd || !seg)
		return -2;
	sd->r1 = sd->h1 = BOUND_HUGE;
	sd->r2 = sd->h2 = -BOUND_HUGE;
	for (int i = 0; i < count; i++) {
		struct sor_segment *s = &seg[i];
		if (make_segment(p, i, s) != 0)
			return -1;
		sd->r1 = fmin(sd->r1, s->r1);
		sd->r2 = fmax(sd->r2, s->r2);
		sd->h1 = fmin(sd->h1, s->h1);
		sd->h2 = fmax(sd->h2, s->h2);
	}
	sd->n = count;
	sd->seg = seg;
	sd->cap_r2 = fmax(0.0, cubic(&seg[count - 1], seg[count - 1].h2));
	sd->base_r2 = fmax(0.0, cubic(&seg[0], seg[0].h1));
	if (!(sd->cap_r2 >= 0.0))
		sd->cap_r2 = 0.0;
	if (!(sd->base_r2 >= 0.0))
		sd->base_r2 = 0.0;
	o->u.sor.data = sd;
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

static int push(struct hit_ctx *c, double dist, int part)
{
	if (!(dist > SOR_DEPTH_TOLERANCE && dist < NB_MAX_DISTANCE))
		return 0;
	int rc = nb_shape_push(c->st, c->o, c->r, dist, c->tmax, part | c->flag);
	if (rc < 0)
		return -1;
	c->n += rc;
	return 0;
}

static int cap(struct hit_ctx *c, nb_vec3 p, nb_vec3 d, double len, double h, double r2,
	       int part)
{
	if (!(r2 > SOR_DEPTH_TOLERANCE))
		return 0;
	double k = (h - p.y) / d.y;
	double u = p.x + k * d.x, v = p.z + k * d.z;
	if (u * u + v * v <= r2)
		return push(c, k / len, part);
	return 0;
}

int nb_sor_intersect(const struct nb_object *o, const struct nb_ray *ray, double tmax,
		     int inv, struct nb_isect_stack *st)
{
	const struct sor_data *sd = o->u.sor.data;
	if (!sd || sd->n == 0)
		return 0;
	nb_vec3 p, d;
	double len;
	if (!nb_revolution_ray(o, ray, sd->h1, sd->h2, sd->r2, &p, &d, &len))
		return 0;
	/* POV-Ray takes this distance signed, so only one side of the axis is culled. */
	double r0 = p.x * d.z - p.z * d.x, a = d.x * d.x + d.z * d.z;
	if (a > 0.0)
		r0 /= sqrt(a);
	if (r0 > sd->r2)
		return 0;
	struct hit_ctx c = {o, ray, tmax, inv ? NB_PART_INVERTED : 0, 0, st};
	if (!o->u.sor.open && fabs(d.y) > NB_EPSILON) {
		if (cap(&c, p, d, len, sd->h1, sd->base_r2, BASE_PLANE) < 0 ||
		    cap(&c, p, d, len, sd->h2, sd->cap_r2, CAP_PLANE) < 0)
			return -1;
	}
	for (int j = 0; j < sd->n; j++) {
		const struct sor_segment *s = &sd->seg[j];
		if (!nb_bcyl_admits(s->r1, s->r2, s->h1, s->h2, p, d))
			continue;
		double x[4], k[3];
		x[0] = s->a * d.y * d.y * d.y;
		x[1] = d.y * d.y * (3.0 * s->a * p.y + s->b) - a;
		x[2] = d.y * (p.y * (3.0 * s->a * p.y + 2.0 * s->b) + s->c) -
		       2.0 * (p.x * d.x + p.z * d.z);
		x[3] = p.y * (p.y * (s->a * p.y + s->b) + s->c) + s->d - p.x * p.x - p.z * p.z;
		int n = nb_polysolve_roots(3, x, k, o->u.sor.sturm, 0.0);
		while (n--) {
			double h = p.y + k[n] * d.y;
			if (h >= s->h1 && h <= s->h2 &&
			    push(&c, k[n] / len, CURVE | (j << PART_SEGMENT_SHIFT)) < 0)
				return -1;
		}
	}
	return c.n;
}

int nb_sor_inside(const struct nb_object *o, nb_vec3 wp, int inv)
{
	const struct sor_data *sd = o->u.sor.data;
	nb_vec3 p = nb_shape_local_point(o, wp);
	if (!sd || !(p.y >= sd->h1 && p.y <= sd->h2))
		return inv;
	double r0 = p.x * p.x + p.z * p.z;
	if (!(r0 <= sd->r2 * sd->r2))
		return inv;
	for (int i = 0; i < sd->n; i++) {
		const struct sor_segment *s = &sd->seg[i];
		if (p.y >= s->h1 && p.y <= s->h2)
			return r0 <= cubic(s, p.y) ? !inv : inv;
	}
	return inv;
}

nb_vec3 nb_sor_normal(const struct nb_object *o, const struct nb_isect *h)
{
	const struct sor_data *sd = o->u.sor.data;
	nb_vec3 n;
	switch (NB_PART_FACE(h->part) & 0xf) {
	case BASE_PLANE:
		n = nb_v3(0.0, -1.0, 0.0);
		break;
	case CAP_PLANE:
		n = nb_v3(0.0, 1.0, 0.0);
		break;
	default: {
		const struct sor_segment *s = &sd->seg[h->part >> PART_SEGMENT_SHIFT];
		nb_vec3 p = nb_shape_local_point(o, h->p);
		double k = 0.5 * (p.y * (3.0 * s->a * p.y + 2.0 * s->b) + s->c);
		n = nb_v3(p.x, -k, p.z);
		break;
	}
	}
	return nb_shape_world_normal(o, n);
}

struct nb_bbox nb_sor_bbox(const struct nb_object *o)
{
	const struct sor_data *sd = o->u.sor.data;
	if (!sd || sd->n == 0)
		return nb_bbox_empty();
	struct nb_bbox b = {nb_v3(-sd->r2, sd->h1, -sd->r2), nb_v3(sd->r2, sd->h2, sd->r2)};
	if (o->trans)
		b = nb_transform_bbox(o->trans, b);
	return nb_bbox_pad(b);
}

/* POV-Ray's Sor::UVCoord v: on segment i (of n) its height fraction, (i + f) / n; on the
 * caps the distance from the rim as a fraction of the cap's radius, below 0 at the base
 * and above 1 at the top. */
double nb_sor_hit_v(const struct nb_object *o, const struct nb_isect *h, nb_vec3 q)
{
	const struct sor_data *sd = o->u.sor.data;
	if (!sd || sd->n == 0)
		return 0.0;
	double rr = sqrt(q.x * q.x + q.z * q.z);
	switch (NB_PART_FACE(h->part)) {
	case BASE_PLANE: return rr / sqrt(sd->base_r2) - 1.0;
	case CAP_PLANE: return -rr / sqrt(sd->cap_r2) + 2.0;
	default: {
		int i = h->part >> PART_SEGMENT_SHIFT;
		const struct sor_segment *s = &sd->seg[i];
		double per = 1.0 / sd->n;
		return (q.y - s->h1) / (s->h2 - s->h1) * per + i * per;
	}
	}
}
