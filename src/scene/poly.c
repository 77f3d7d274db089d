/* poly.c: the algebraic surfaces poly, cubic and quartic: a polynomial f(x, y, z) of
 * total degree `order` (2..35) whose zero set is the surface and whose negative side
 * (f < 1e-4) is the inside.
 *
 * As in POV-Ray 3.7 (read in its poly.cpp):
 * - the coefficients run over the monomials x^i y^j z^k with i + j + k <= order, i from
 *   order down to 0, then j from order - i down to 0, then k from order - i - j down to
 *   0 (so a quartic's 35 start with x^4, x^3 y, x^3 z, x^3, x^2 y^2 and end with z, 1);
 * - the ray goes to local space with its direction normalised; order 2 is solved by the
 *   quadratic formula directly (a linear equation when the t^2 term is below 1e-20);
 *   higher orders substitute the ray into every monomial with binomial expansions, drop
 *   exactly-zero leading terms of the polynomial in t, and hand it to Solve_Polynomial
 *   (nb_polysolve_roots) with a root tolerance of 1e-4 when its degree is above 1 (a ray
 *   along which the polynomial is linear misses);
 * - depths must exceed 1e-4 in that normalised local t, and a depth equal to an earlier
 *   root is dropped;
 * - the normal is the gradient, <1,0,0> when it vanishes;
 * - the bounds are infinite; only clipped_by or bounded_by narrow them.
 * The order of the floating-point sums follows POV-Ray's, so the same roots come out.
 */
#include "scene/polysolve.h"
#include "scene/shape_int.h"

#define POLY_DEPTH_TOLERANCE 1.0e-4
#define POLY_INSIDE_TOLERANCE 1.0e-4
#define POLY_ROOT_TOLERANCE 1.0e-4
#define POLY_COEFF_LIMIT 1.0e-20
#define MAXO NB_POLY_MAX_ORDER

/* Powers v[0..n] of x by repeated multiplication. */
static void powers(double x, int n, double *v)
{
	v[0] = 1.0;
	if (n >= 1)
		v[1] = x;
	for (int i = 2; i <= n; i++)
		v[i] = x * v[i - 1];
}

/* The ray's t^2, t and 1 coefficients for order 2 (POV-Ray's intersect_quadratic). */
static int quadratic_roots(const double *a, nb_vec3 p, nb_vec3 d, double *t)
{
	double x = p.x, y = p.y, z = p.z, xx = d.x, yy = d.y, zz = d.z;
	double ac = a[0] * xx * xx + a[1] * xx * yy + a[2] * xx * zz + a[4] * yy * yy +
		    a[5] * yy * zz + a[7] * zz * zz;
	double bc = 2 * a[0] * x * xx + a[1] * (x * yy + xx * y) + a[2] * (x * zz + xx * z) +
		    a[3] * xx + 2 * a[4] * y * yy + a[5] * (y * zz + yy * z) + a[6] * yy +
		    2 * a[7] * z * zz + a[8] * zz;
	double cc = a[0] * x * x + a[1] * x * y + a[2] * x * z + a[3] * x + a[4] * y * y +
		    a[5] * y * z + a[6] * y + a[7] * z * z + a[8] * z + a[9];
	if (fabs(ac) < POLY_COEFF_LIMIT) {
		if (fabs(bc) < POLY_COEFF_LIMIT)
			return 0;
		t[0] = -cc / bc;
		return 1;
	}
	double disc = bc * bc - 4.0 * ac * cc;
	if (disc < 0.0)
		return 0;
	disc = sqrt(disc);
	t[0] = (-bc + disc) / (2.0 * ac);
	t[1] = (-bc - disc) / (2.0 * ac);
	return 2;
}

/* Scalar code: vector loads of the powers just stored one by one stall on store
 * forwarding (measured with GCC 12: a third of the time in this function). */
#if defined(__GNUC__) && !defined(__clang__)
#define SCALAR_LOOPS __attribute__((optimize("no-tree-vectorize")))
#else
#define SCALAR_LOOPS
#endif

SCALAR_LOOPS
void nb_poly_ray_coeffs(int order, const double *coef, nb_vec3 p, nb_vec3 d, double *eqn)
{
	/* ex[a][n][h] = binom(n, h) d^(n-h) p^h on axis a: (p + t d)^n by powers of t,
	 * highest first, each formed as POV-Ray forms it (binomial, then d's power, then
	 * p's). */
	double ex[3][MAXO + 1][MAXO + 1], pascal[MAXO + 1];
	const double po[3] = {p.x, p.y, p.z}, dd[3] = {d.x, d.y, d.z};
	for (int a = 0; a < 3; a++) {
		double pv[MAXO + 1], dv[MAXO + 1];
		powers(po[a], order, pv);
		powers(dd[a], order, dv);
		for (int n = 0; n <= order; n++) {
			/* Row n of Pascal's triangle, updated in place from row n - 1. */
			pascal[n] = 1.0;
			for (int k = n - 1; k > 0; k--)
				pascal[k] += pascal[k - 1];
			for (int h = 0; h <= n; h++)
				ex[a][n][h] = pascal[h] * dv[n - h] * pv[h];
		}
	}
	for (int h = 0; h <= order; h++)
		eqn[h] = 0.0;
	/* eqn[h] holds the coefficient of t^(order - h); every term adds its products in
	 * POV-Ray's order, ((c tx) ty) tz, with the partial products hoisted. */
	int term = 0;
	for (int i = order; i >= 0; i--) {
		const double *tx = ex[0][i];
		for (int j = order - i; j >= 0; j--) {
			const double *ty = ex[1][j];
			for (int k = order - i - j; k >= 0; k--, term++) {
				double c = coef[term];
				if (c == 0)
					continue;
				const double *tz = ex[2][k];
				double *e = eqn + order - (i + j + k);
				for (int i1 = 0; i1 <= i; i1++) {
					double cx = c * tx[i1];
					for (int j1 = 0; j1 <= j; j1++) {
						double cxy = cx * ty[j1];
						double *ee = e + i1 + j1;
						for (int k1 = 0; k1 <= k; k1++)
							ee[k1] += cxy * tz[k1];
					}
				}
			}
		}
	}
}

/* Roots along the local ray (direction unit length) as POV-Ray's Poly::intersect. */
static int ray_roots(const struct nb_object *o, nb_vec3 p, nb_vec3 d, double *t)
{
	int order = o->u.poly.order;
	if (order == 2)
		return quadratic_roots(o->u.poly.coeffs, p, d, t);
	double eqn[MAXO + 1];
	nb_poly_ray_coeffs(order, o->u.poly.coeffs, p, d, eqn);
	int i = 0;
	while (i <= order && eqn[i] == 0.0)
		i++;
	int deg = order - i;
	if (deg <= 1)
		return 0;
	return nb_polysolve_roots(deg, eqn + i, t, o->u.poly.sturm, POLY_ROOT_TOLERANCE);
}

int nb_poly_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax, int inv,
		      struct nb_isect_stack *st)
{
	nb_vec3 p, d;
	nb_shape_local_ray(o, r, &p, &d);
	double len = nb_v3_len(d);
	if (!(len > 0))
		return 0;
	d = nb_v3_scale(d, 1.0 / len);
	double t[MAXO];
	int nr = ray_roots(o, p, d, t);
	int n = 0, part = inv ? NB_PART_INVERTED : 0;
	for (int i = 0; i < nr; i++) {
		if (!(t[i] > POLY_DEPTH_TOLERANCE))
			continue;
		int same = 0;
		for (int j = 0; j < i && !same; j++)
			same = t[j] == t[i];
		if (same)
			continue;
		int k = nb_shape_push(st, o, r, t[i] / len, tmax, part);
		if (k < 0)
			return -1;
		/* POV-Ray's hit point: the local ray's, moved to world space. */
		if (k > 0 && o->trans)
			st->v[st->n - 1].p = nb_transform_point(o->trans, nb_v3_madd(p, d, t[i]));
		else if (k > 0)
			st->v[st->n - 1].p = nb_v3_madd(p, d, t[i]);
		n += k;
	}
	return n;
}

double nb_poly_value(int order, const double *coef, nb_vec3 q)
{
	double x[MAXO + 1], y[MAXO + 1], z[MAXO + 1];
	powers(q.x, order, x);
	powers(q.y, order, y);
	powers(q.z, order, z);
	double v = 0.0;
	int term = 0;
	for (int i = order; i >= 0; i--)
		for (int j = order - i; j >= 0; j--)
			for (int k = order - i - j; k >= 0; k--, term++)
				if (coef[term] != 0.0)
					v += coef[term] * x[i] * y[j] * z[k];
	return v;
}

int nb_poly_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	nb_vec3 q = nb_shape_local_point(o, p);
	int in = nb_poly_value(o->u.poly.order, o->u.poly.coeffs, q) < POLY_INSIDE_TOLERANCE;
	return in != !!inv;
}

/* POV-Ray's expanded gradients for orders 2, 3 and 4 (its normal1); they round
 * differently from the general sum, which shows where the gradient nearly vanishes. */
static nb_vec3 gradient_low(int order, const double *a, nb_vec3 q)
{
	double x = q.x, y = q.y, z = q.z;
	double x2 = x * x, y2 = y * y, z2 = z * z;
	double x3 = x * x2, y3 = y * y2, z3 = z * z2;
	if (order == 2)
		return nb_v3(2 * a[0] * x + a[1] * y + a[2] * z + a[3],
			     a[1] * x + 2 * a[4] * y + a[5] * z + a[6],
			     a[2] * x + a[5] * y + 2 * a[7] * z + a[8]);
	if (order == 3)
		return nb_v3(3 * a[0] * x2 + 2 * x * (a[1] * y + a[2] * z + a[3]) + a[4] * y2 +
				     y * (a[5] * z + a[6]) + a[7] * z2 + a[8] * z + a[9],
			     a[1] * x2 + x * (2 * a[4] * y + a[5] * z + a[6]) + 3 * a[10] * y2 +
				     2 * y * (a[11] * z + a[12]) + a[13] * z2 + a[14] * z + a[15],
			     a[2] * x2 + x * (a[5] * y + 2 * a[7] * z + a[8]) + a[11] * y2 +
				     y * (2 * a[13] * z + a[14]) + 3 * a[16] * z2 + 2 * a[17] * z + a[18]);
	return nb_v3(4 * a[0] * x3 + 3 * x2 * (a[1] * y + a[2] * z + a[3]) +
			     2 * x * (a[4] * y2 + y * (a[5] * z + a[6]) + a[7] * z2 + a[8] * z + a[9]) +
			     a[10] * y3 + y2 * (a[11] * z + a[12]) + y * (a[13] * z2 + a[14] * z + a[15]) +
			     a[16] * z3 + a[17] * z2 + a[18] * z + a[19],
		     a[1] * x3 + x2 * (2 * a[4] * y + a[5] * z + a[6]) +
			     x * (3 * a[10] * y2 + 2 * y * (a[11] * z + a[12]) + a[13] * z2 + a[14] * z +
				  a[15]) +
			     4 * a[20] * y3 + 3 * y2 * (a[21] * z + a[22]) +
			     2 * y * (a[23] * z2 + a[24] * z + a[25]) + a[26] * z3 + a[27] * z2 +
			     a[28] * z + a[29],
		     a[2] * x3 + x2 * (a[5] * y + 2 * a[7] * z + a[8]) +
			     x * (a[11] * y2 + y * (2 * a[13] * z + a[14]) + 3 * a[16] * z2 +
				  2 * a[17] * z + a[18]) +
			     a[21] * y3 + y2 * (2 * a[23] * z + a[24]) +
			     y * (3 * a[26] * z2 + 2 * a[27] * z + a[28]) + 4 * a[30] * z3 +
			     3 * a[31] * z2 + 2 * a[32] * z + a[33]);
}

/* The general gradient (POV-Ray's normal0), term by term. */
static nb_vec3 gradient(int order, const double *a, nb_vec3 q)
{
	double x[MAXO + 1], y[MAXO + 1], z[MAXO + 1];
	powers(q.x, order, x);
	powers(q.y, order, y);
	powers(q.z, order, z);
	nb_vec3 g = nb_v3(0, 0, 0);
	int term = 0;
	for (int i = order; i >= 0; i--)
		for (int j = order - i; j >= 0; j--)
			for (int k = order - i - j; k >= 0; k--, term++) {
				if (i >= 1)
					g.x += i * a[term] * (x[i - 1] * y[j] * z[k]);
				if (j >= 1)
					g.y += j * a[term] * (x[i] * y[j - 1] * z[k]);
				if (k >= 1)
					g.z += k * a[term] * (x[i] * y[j] * z[k - 1]);
			}
	return g;
}

nb_vec3 nb_poly_normal(const struct nb_object *o, const struct nb_isect *h)
{
	int order = o->u.poly.order;
	const double *a = o->u.poly.coeffs;
	nb_vec3 q = nb_shape_local_point(o, h->p);
	nb_vec3 g = order <= 4 ? gradient_low(order, a, q) : gradient(order, a, q);
	nb_vec3 w = o->trans ? nb_transform_normal(o->trans, g) : g;
	double l2 = nb_v3_dot(w, w);
	if (!(l2 > 0.0))
		return nb_v3(1, 0, 0);
	return nb_v3_scale(w, 1.0 / sqrt(l2));
}
