/* transform.c: affine transforms with their inverse (see transform.h). */
#include "math/transform.h"

#include <string.h>

static void mat_identity(double m[4][4])
{
	memset(m, 0, sizeof(double) * 16);
	for (int i = 0; i < 4; i++)
		m[i][i] = 1.0;
}

/* r = a * b (column-vector convention: b is applied first). r may not alias a or b. */
static void mat_mul(double r[4][4], const double a[4][4], const double b[4][4])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double s = 0;
			for (int k = 0; k < 4; k++)
				s += a[i][k] * b[k][j];
			r[i][j] = s;
		}
}

static void mat_transpose3(double r[4][4], const double a[4][4])
{
	mat_identity(r);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			r[i][j] = a[j][i];
}

/* Inverse of an affine matrix (last row 0 0 0 1). Returns -1 when singular. */
static int mat_affine_inverse(double r[4][4], const double a[4][4])
{
	double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
	double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
	double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
	double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
	if (fabs(det) < 1e-300 || !isfinite(det))
		return -1;
	double id = 1.0 / det;
	mat_identity(r);
	r[0][0] = c00 * id;
	r[1][0] = c01 * id;
	r[2][0] = c02 * id;
	r[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * id;
	r[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * id;
	r[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * id;
	r[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * id;
	r[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * id;
	r[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * id;
	for (int i = 0; i < 3; i++)
		r[i][3] = -(r[i][0] * a[0][3] + r[i][1] * a[1][3] + r[i][2] * a[2][3]);
	return 0;
}

void nb_transform_identity(struct nb_transform *t)
{
	mat_identity(t->m);
	mat_identity(t->inv);
}

void nb_transform_translate(struct nb_transform *t, nb_vec3 v)
{
	nb_transform_identity(t);
	t->m[0][3] = v.x;
	t->m[1][3] = v.y;
	t->m[2][3] = v.z;
	t->inv[0][3] = -v.x;
	t->inv[1][3] = -v.y;
	t->inv[2][3] = -v.z;
}

void nb_transform_scale(struct nb_transform *t, nb_vec3 v)
{
	/* POV-Ray treats a zero scale factor as 1 with a warning left to the parser; both
	 * matrices must agree on that, or m * inv is not the identity. */
	double x = v.x != 0 ? v.x : 1.0, y = v.y != 0 ? v.y : 1.0, z = v.z != 0 ? v.z : 1.0;
	nb_transform_identity(t);
	t->m[0][0] = x;
	t->m[1][1] = y;
	t->m[2][2] = z;
	t->inv[0][0] = 1.0 / x;
	t->inv[1][1] = 1.0 / y;
	t->inv[2][2] = 1.0 / z;
}

/* Rotation by `deg` degrees about one axis; i, j are the two other axes in cyclic order. */
static void axis_rotation(double m[4][4], int i, int j, double deg)
{
	double a = deg * (M_PI / 180.0);
	double c = cos(a), s = sin(a);
	mat_identity(m);
	m[i][i] = c;
	m[j][j] = c;
	m[i][j] = -s;
	m[j][i] = s;
}

void nb_transform_rotate(struct nb_transform *t, nb_vec3 deg)
{
	double rx[4][4], ry[4][4], rz[4][4], tmp[4][4];
	axis_rotation(rx, 1, 2, deg.x);
	axis_rotation(ry, 2, 0, deg.y);
	axis_rotation(rz, 0, 1, deg.z);
	mat_mul(tmp, ry, rx);
	mat_mul(t->m, rz, tmp);
	/* A rotation's inverse is its transpose. */
	mat_transpose3(t->inv, t->m);
}

int nb_transform_matrix(struct nb_transform *t, const double v[12])
{
	double m[4][4];
	mat_identity(m);
	for (int row = 0; row < 4; row++)
		for (int col = 0; col < 3; col++)
			m[col][row] = v[row * 3 + col];
	double inv[4][4];
	if (mat_affine_inverse(inv, m) != 0)
		return -1;
	memcpy(t->m, m, sizeof m);
	memcpy(t->inv, inv, sizeof inv);
	return 0;
}

void nb_transform_axis_rotate(struct nb_transform *t, nb_vec3 axis, double degrees)
{
	nb_vec3 a = nb_v3_norm(axis);
	double ang = degrees * (M_PI / 180.0);
	double c = cos(ang), s = sin(ang), k = 1.0 - c;
	mat_identity(t->m);
	/* Rodrigues' formula, with the sign POV-Ray's Compute_Axis_Rotation_Transform uses so
	 * that axis_rotate(x, a) equals rotate <a,0,0>. */
	t->m[0][0] = a.x * a.x * k + c;
	t->m[0][1] = a.x * a.y * k - a.z * s;
	t->m[0][2] = a.x * a.z * k + a.y * s;
	t->m[1][0] = a.y * a.x * k + a.z * s;
	t->m[1][1] = a.y * a.y * k + c;
	t->m[1][2] = a.y * a.z * k - a.x * s;
	t->m[2][0] = a.z * a.x * k - a.y * s;
	t->m[2][1] = a.z * a.y * k + a.x * s;
	t->m[2][2] = a.z * a.z * k + c;
	mat_transpose3(t->inv, t->m);
}

void nb_transform_coordinate_frame(struct nb_transform *t, nb_vec3 origin, nb_vec3 up,
				   double radius, double length)
{
	struct nb_transform scale, rot, move;
	nb_transform_scale(&scale, nb_v3(radius, radius, length));
	nb_vec3 axis;
	double uz = up.z;
	if (fabs(uz) > 1.0 - 1.0e-10 /* POV-Ray's EPSILON */) {
		axis = nb_v3(1, 0, 0);
		uz = uz < 0.0 ? -1.0 : 1.0;
	} else {
		axis = nb_v3(-up.y, up.x, 0);
	}
	double l = sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z), il = 1.0 / l;
	nb_vec3 v = nb_v3(axis.x * il, axis.y * il, axis.z * il);
	double ang = acos(uz), c = cos(ang), s = sin(ang);
	/* The rotation as POV-Ray writes it for row vectors (r[i][j] takes component i to
	 * component j); this library's matrices act on columns, so m is its transpose and the
	 * inverse (a rotation's transpose) is r itself. */
	double r[3][3] = {
		{v.x * v.x + c * (1.0 - v.x * v.x), v.x * v.y * (1.0 - c) + v.z * s,
		 v.x * v.z * (1.0 - c) - v.y * s},
		{v.x * v.y * (1.0 - c) - v.z * s, v.y * v.y + c * (1.0 - v.y * v.y),
		 v.y * v.z * (1.0 - c) + v.x * s},
		{v.x * v.z * (1.0 - c) + v.y * s, v.y * v.z * (1.0 - c) - v.x * s,
		 v.z * v.z + c * (1.0 - v.z * v.z)},
	};
	nb_transform_identity(&rot);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			rot.m[j][i] = r[i][j];
			rot.inv[i][j] = r[i][j];
		}
	nb_transform_translate(&move, origin);
	nb_transform_compose(t, &scale, &rot);
	nb_transform_compose(t, t, &move);
}

void nb_transform_compose(struct nb_transform *t, const struct nb_transform *a,
			  const struct nb_transform *b)
{
	struct nb_transform r;
	mat_mul(r.m, b->m, a->m);
	mat_mul(r.inv, a->inv, b->inv);
	*t = r;
}

void nb_transform_invert(struct nb_transform *t)
{
	double tmp[4][4];
	memcpy(tmp, t->m, sizeof tmp);
	memcpy(t->m, t->inv, sizeof tmp);
	memcpy(t->inv, tmp, sizeof tmp);
}

static nb_vec3 apply_point(const double m[4][4], nb_vec3 p)
{
	return nb_v3(m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
		     m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
		     m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]);
}

static nb_vec3 apply_dir(const double m[4][4], nb_vec3 d)
{
	return nb_v3(m[0][0] * d.x + m[0][1] * d.y + m[0][2] * d.z,
		     m[1][0] * d.x + m[1][1] * d.y + m[1][2] * d.z,
		     m[2][0] * d.x + m[2][1] * d.y + m[2][2] * d.z);
}

nb_vec3 nb_transform_point(const struct nb_transform *t, nb_vec3 p) { return apply_point(t->m, p); }
nb_vec3 nb_transform_direction(const struct nb_transform *t, nb_vec3 d) { return apply_dir(t->m, d); }
nb_vec3 nb_transform_inv_point(const struct nb_transform *t, nb_vec3 p) { return apply_point(t->inv, p); }
nb_vec3 nb_transform_inv_direction(const struct nb_transform *t, nb_vec3 d) { return apply_dir(t->inv, d); }

nb_vec3 nb_transform_normal(const struct nb_transform *t, nb_vec3 n)
{
	const double (*i)[4] = t->inv;
	return nb_v3(i[0][0] * n.x + i[1][0] * n.y + i[2][0] * n.z,
		     i[0][1] * n.x + i[1][1] * n.y + i[2][1] * n.z,
		     i[0][2] * n.x + i[1][2] * n.y + i[2][2] * n.z);
}

struct nb_bbox nb_transform_bbox(const struct nb_transform *t, struct nb_bbox b)
{
	struct nb_bbox r;
	if (b.lo.x > b.hi.x || b.lo.y > b.hi.y || b.lo.z > b.hi.z)
		return b;
	r.lo = nb_v3(INFINITY, INFINITY, INFINITY);
	r.hi = nb_v3(-INFINITY, -INFINITY, -INFINITY);
	for (int c = 0; c < 8; c++) {
		nb_vec3 p = nb_v3(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y,
				  c & 4 ? b.hi.z : b.lo.z);
		/* Infinite boxes stay infinite rather than producing NaN. */
		if (!isfinite(p.x) || !isfinite(p.y) || !isfinite(p.z)) {
			r.lo = nb_v3(-INFINITY, -INFINITY, -INFINITY);
			r.hi = nb_v3(INFINITY, INFINITY, INFINITY);
			return r;
		}
		nb_vec3 q = apply_point(t->m, p);
		r.lo = nb_v3(fmin(r.lo.x, q.x), fmin(r.lo.y, q.y), fmin(r.lo.z, q.z));
		r.hi = nb_v3(fmax(r.hi.x, q.x), fmax(r.hi.y, q.y), fmax(r.hi.z, q.z));
	}
	return r;
}
