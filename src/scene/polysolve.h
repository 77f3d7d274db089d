/* polysolve.h (private to src/scene): real roots of polynomials up to degree 35 (POV-Ray's MAX_ORDER), the way
 * POV-Ray's Solve_Polynomial finds them, so shapes built on it (the torus) hit the same
 * points, including where POV-Ray's solvers lose or keep marginal roots. */
#ifndef NB_POLYSOLVE_H
#define NB_POLYSOLVE_H

#define NB_POLYSOLVE_MAX_ORDER 35

/* Solves c[0] x^n + c[1] x^(n-1) + ... + c[n] = 0 (1 <= n <= NB_POLYSOLVE_MAX_ORDER) and
 * stores the real roots found in r (room for n), returning how many.
 *
 * Leading coefficients below 1e-10 in magnitude are dropped first. With epsilon > 0, a
 * root near zero (|c[n] / c[n-1]| < epsilon) is removed by lowering the order, which
 * avoids self-intersection acne for rays leaving a surface. Degrees 3 and 4 use closed
 * forms unless `sturm` is set or the coefficients span more than 12 orders of magnitude;
 * the Sturm-sequence solver returns only roots in [0, 1e7]; the closed forms also
 * return negative roots. Roots come in no particular order and may repeat. */
int nb_polysolve_roots(int n, const double *c, double *r, int sturm, double epsilon);

#endif
