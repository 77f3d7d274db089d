/* penrose.c: POV-Ray 3.7's Penrose tilings, `tiling 25` (P1: pentagons, pentagrams, boats
 * and diamonds), `tiling 26` (P2: kites and darts) and `tiling 27` (P3: thick and thin
 * rhombs), centred on the origin (docs/povray-behaviour.md, "tiling").
 *
 * Each is made by deflation: the plane around the origin is folded by its tenfold symmetry
 * onto one wedge, the point is scaled down by a power of the inflation factor until it lies
 * in the seed tile, and then each step of the subdivision finds which of the tile's pieces
 * holds the point and maps that piece (moved, turned, scaled by phi) onto its prototile.
 * At depth 0 the point is in a prototile, and its value is a band by the tile's kind with a
 * measure of its distance to some of the tile's edges. The scales of those distances (5.55
 * and 4.46) are POV-Ray's empirical ones; the angles are multiples of 18 degrees. */
#include <math.h>

#include "pattern/tiling_int.h"

#define PHI 1.6180339887498948482     /* (1 + sqrt 5) / 2 */
#define IPHI 0.61803398874989484820   /* 1 / phi */
#define PHI2 2.6180339887498948482    /* phi^2 */
#define IPHI2 0.38196601125010515180  /* 1 / phi^2 */
#define S18 0.30901699437494742410    /* sin 18 = cos 72 */
#define S36 0.58778525229247312917    /* sin 36 = cos 54 */
#define S54 0.80901699437494742410    /* sin 54 = cos 36 */
#define S72 0.95105651629515357212    /* sin 72 = cos 18 */
#define T18 0.32491969623290632616    /* tan 18 */
#define T36 0.72654252800536088590    /* tan 36 */
#define T54 1.3763819204711735382     /* tan 54 */
#define T72 3.0776835371752534026     /* tan 72 */
#define EPS 1e-6                      /* keeps a band off its neighbours */

static double min2(double a, double b)
{
	return a < b ? a : b;
}

static double max2(double a, double b)
{
	return a > b ? a : b;
}

/* (x, z) turned by the angle whose cosine and sine are c and s (counter-clockwise in the
 * x-z plane for s > 0). */
static void turn(double *x, double *z, double c, double s)
{
	double rx = *x * c - *z * s, rz = *z * c + *x * s;
	*x = rx;
	*z = rz;
}

/* The tenfold fold: mirror z >= 0, then the wedges beyond 36 degrees turned back by 72 or
 * 144 degrees (and mirrored again) onto the wedge [0, 36] degrees. */
static void fold_wedge(double *x, double *z, double r)
{
	*z = fabs(*z);
	if (*x < r * S54) {
		if (*x < r * -S18)
			turn(x, z, -S54, -S36);
		else
			turn(x, z, S18, -S72);
		*z = fabs(*z);
	}
}

/* ---- P2 and P3: half kites and half darts (Robinson triangles) ----
 * The half kite has its apex at the origin, its long side along x to (1, 0) and its third
 * corner at (cos 36, sin 36); the half dart its apex at (1, 0). P3's rhombs are cut from
 * the same triangles, so the same subdivision serves both, only the last step measures
 * differently. */
static double kite_dart(double x, double z, int depth, int rhombs)
{
	int dart = 0;
	for (; depth > 0; depth--) {
		z = fabs(z);
		if (!dart) {
			if (z < (x - IPHI) * -T36) {
				dart = 1;
			} else {
				x -= S54;
				z -= S36;
				turn(&x, &z, -S18, S72); /* 108 degrees */
			}
		} else {
			if (z < (x - IPHI) * -T72) {
				turn(&x, &z, S54, -S36); /* -36 degrees */
				dart = 0;
			} else {
				x -= 1;
				turn(&x, &z, -S54, -S36); /* -144 degrees */
			}
		}
		x *= PHI;
		z *= PHI;
	}
	z = fabs(z);
	double d1, d2;
	if (!dart && rhombs) {
		if (z < (x - IPHI) * T72) {
			/* the thick rhomb's half */
			d1 = fabs(S72 * (x - IPHI) - S18 * z) * 5.55;
			d2 = fabs(S72 * (x - 1) - -S18 * z) * 5.55;
			return max2(max2(1.0 - d1 / 2, 1.0 - d2 / 2), 0.5 + EPS);
		}
		d1 = fabs(z) * 5.55;
		d2 = fabs(S72 * (x - IPHI) - S18 * z) * 5.55;
		return min2(max2(max2(0.5 - d1 / 2, 0.5 - d2 / 2), 0.0), 0.5 - EPS);
	}
	if (!dart) {
		d1 = fabs(S36 * x - S54 * z) * 4.46;
		d2 = fabs(S72 * (x - 1) - -S18 * z) * 4.46;
		return min2(max2(max2(0.5 - d1 / 2, 0.5 - d2 / 2), 0.0), 0.5 - EPS);
	}
	if (rhombs) {
		d1 = fabs(S36 * x - S54 * z) * 5.55;
		d2 = fabs(S36 * (x - 1) - -S54 * z) * 5.55;
		return min2(max2(max2(0.5 - d1 / 2, 0.5 - d2 / 2), 0.0), 0.5 - EPS);
	}
	d1 = fabs(z) * 4.46;
	d2 = fabs(S36 * (x - 1) - -S54 * z) * 4.46;
	return max2(max2(1.0 - d1 / 2, 1.0 - d2 / 2), 0.5 + EPS);
}

/* 26 (rhombs 0) and 27 (rhombs 1): five darts at the centre forming a star, or five thick
 * rhombs in a decagon of thin ones. */
static double penrose_p2p3(double x, double z, int rhombs)
{
	double r = sqrt(x * x + z * z);
	if (r <= 1e-10)
		return 1.0;
	fold_wedge(&x, &z, r);
	if (rhombs) {
		x *= IPHI;
		z *= IPHI;
	}
	/* how many double deflations (scale phi^2, with a 36 degree turn) bring the point
	 * inside the seed: by its distance along the wedge's outer edge direction */
	double reach = fabs(S72 * x - -S18 * z) / S72;
	int depth = (int)ceil(log(reach) / log(PHI2));
	depth = depth > 0 ? depth : 0;
	x *= pow(IPHI2, depth);
	z *= pow(IPHI2, depth);
	if (depth % 2) {
		turn(&x, &z, S54, -S36);
		z = fabs(z);
	}
	return kite_dart(x, z, 2 * depth, rhombs);
}

/* ---- P1: pentagons (three kinds), pentagrams, boats and diamonds ----
 * Six bands: the three pentagon kinds (by the way they sit in their parent), the star,
 * the boat, the diamond. `flag` is the piece's side of its parent (inside the quadrangle or
 * the wedge, or diamond side A). */
enum p1_tile { PENT1, PENT2, PENT3, STAR, BOAT, DIAMOND };

/* The distance measure of a pentagon from its edge at x = 1 / (2 tan 36), and of the
 * star's and boat's point. */
static double pentagon_measure(double x)
{
	return fabs(x - 0.5 / T36) * 5.55 * IPHI;
}

static double point_measure(double x, double z)
{
	return fabs(S18 * (x - PHI * 0.5 / S36) - -S72 * z) * 5.55 * IPHI;
}

/* One deflation step: the piece of `*tile` holding (x, z), mapped onto its prototile
 * (before the scale by phi). */
static void p1_step(enum p1_tile *tile, int *flag, double *x, double *z)
{
	*z = fabs(*z);
	switch (*tile) {
	case PENT1:
		fold_wedge(x, z, sqrt(*x * *x + *z * *z));
		if (*z < (*x - 0.5 / T36) * T54 + 0.5) {
			*x = *x - 0.5 / T36 - IPHI * 0.5 * S18 / S36;
			*tile = PENT2;
			*flag = 0;
		} else {
			turn(x, z, S54, -S36);
			*tile = STAR;
		}
		return;
	case PENT2:
		if (*flag) {
			if (*z < (*x - IPHI2 * 0.5 / S36) * T54) {
				*x = *x - 0.5 / S36;
				*tile = PENT1;
			} else if (*z < (*x - IPHI2 * 0.5 / S36) * -T18) {
				*x = -*x;
				*tile = DIAMOND;
				*flag = 1;
			} else {
				turn(x, z, -S18, S72);
				*x += IPHI * 0.5 / S36;
			}
		} else if (*z < (*x + 0.5 / S36) * T18) {
			*x = *x + 0.5 / S36 - IPHI2 * 0.5 / S36;
			*tile = DIAMOND;
			*flag = 0;
		} else {
			turn(x, z, S54, -S36);
			*x = -*x - S18 * 0.5 / S36;
			*z = *z - S72 * 0.5 / S36;
			*tile = PENT3;
			*flag = 0;
		}
		return;
	case PENT3:
		if (*flag && *x > IPHI2 * 0.5 * S18 / S36) {
			*x = -(*x - IPHI2 * 0.5 * S18 / S36 - IPHI * 0.5 / T36);
			*tile = PENT2;
			*flag = 1;
		} else if (!*flag && *x < 0.5 * -S18 / S36) {
			turn(x, z, -S54, -S36);
			*x -= 0.5 / S36;
			*tile = PENT2;
			*flag = 0;
		} else if (!*flag && *z > (*x - IPHI2 * 0.5 / S36) * -T54) {
			turn(x, z, S54, S36);
			*x = -*x - S18 * 0.5 / S36;
			*z = *z - S72 * 0.5 / S36;
		} else {
			*tile = BOAT;
		}
		return;
	case STAR:
		if (*x < IPHI * 0.5 / T36) {
			*tile = PENT1;
		} else {
			*x = -(*x - IPHI / T36);
			*tile = PENT3;
			*flag = 1;
		}
		return;
	case BOAT:
		if (*flag && *x > PHI * 0.5 * -S18 / S36) {
			*x = -*x;
			*tile = PENT1;
		} else {
			if (!*flag)
				turn(x, z, S18, S72);
			*x += 0.5 / S36;
			*tile = PENT3;
			*flag = 1;
		}
		return;
	default:
		*tile = *flag ? PENT1 : PENT3;
		*flag = 1;
		return;
	}
}

/* The value in a prototile of P1 at depth 0. */
static double p1_value(enum p1_tile tile, double x, double z)
{
	z = fabs(z);
	double d, d2;
	switch (tile) {
	case PENT1:
		fold_wedge(&x, &z, sqrt(x * x + z * z));
		d = pentagon_measure(x);
		return min2(max2(1.0 / 6 - d / 6, 0.0), 1.0 / 6 - EPS);
	case PENT2:
		fold_wedge(&x, &z, sqrt(x * x + z * z));
		d = pentagon_measure(x);
		return min2(max2(2.0 / 6 - d / 6, 1.0 / 6 + EPS), 2.0 / 6 - EPS);
	case PENT3:
		fold_wedge(&x, &z, sqrt(x * x + z * z));
		d = pentagon_measure(x);
		return min2(max2(3.0 / 6 - d / 6, 2.0 / 6 + EPS), 3.0 / 6 - EPS);
	case STAR:
		d = point_measure(x, z);
		return min2(max2(4.0 / 6 - d / 6, 3.0 / 6 + EPS), 4.0 / 6 - EPS);
	case BOAT:
		d = fabs(x - IPHI * 0.5 * S18 / S36) * 5.55 * IPHI;
		x = -x;
		fold_wedge(&x, &z, sqrt(x * x + z * z));
		d2 = point_measure(x, z);
		return min2(max2(max2(5.0 / 6 - d / 6, 5.0 / 6 - d2 / 6), 4.0 / 6 + EPS),
			    5.0 / 6 - EPS);
	default:
		d = fabs(S18 * (x + IPHI * 0.5 / S36) - S72 * z) * 5.55 * IPHI;
		return min2(max2(6.0 / 6 - d / 6, 5.0 / 6 + EPS), 6.0 / 6 - EPS);
	}
}

/* 25: a pentagon at the centre; four deflations (scale phi^4) a round. */
static double penrose_p1(double x, double z)
{
	double r = sqrt(x * x + z * z);
	if (r <= 1e-10)
		return 1.0;
	fold_wedge(&x, &z, r);
	double reach = x * 2 * T36;
	int depth = (int)ceil(log(reach) / log(PHI2 * PHI2));
	depth = depth > 0 ? depth : 0;
	x *= pow(IPHI2 * IPHI2, depth);
	z *= pow(IPHI2 * IPHI2, depth);
	enum p1_tile tile = PENT1;
	int flag = 0;
	for (depth *= 4; depth > 0; depth--) {
		p1_step(&tile, &flag, &x, &z);
		x *= PHI;
		z *= PHI;
	}
	return p1_value(tile, x, z);
}

double nb_tiling_penrose(int n, double x, double z)
{
	if (n == 25)
		return penrose_p1(x, z);
	return penrose_p2p3(x, z, n == 27);
}
