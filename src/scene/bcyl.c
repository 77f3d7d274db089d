/* bcyl.c: the bounding-cylinder test POV-Ray's lathe and sor put in front of each spline
 * segment (Intersect_BCyl), as nimbus's own code: which segments a ray is tested against
 * decides what is seen where a segment leaves its nominal bounds (a lathe segment whose
 * radius turns negative is still seen through the cylinder of its squared inner radius).
 *
 * The segment's bound is the region r1^2 <= x^2 + z^2 <= r2^2, h1 <= y <= h2 (squared
 * radii, so a negative r1 bounds from outside). The ray meets the two height planes (when
 * |Dy| > 1e-10) where its squared radius lies between the two, and the two cylinders
 * (those with squared radius > 1e-10) where its height lies between h1 and h2. None of
 * these: the segment is skipped. Two or four: it is tested when the farthest is beyond
 * 1e-10. Any other count: POV-Ray cannot tell where the ray enters and tests it.
 */
#include "scene/shape_int.h"

int nb_bcyl_admits(double r1, double r2, double h1, double h2, nb_vec3 p, nb_vec3 d)
{
	double a = d.x * d.x + d.z * d.z, b = p.x * d.x + p.z * d.z, c = p.x * p.x + p.z * p.z;
	double rr[2] = {r1 * r1, r2 * r2}, hh[2] = {h2, h1};
	double far = -INFINITY;
	int n = 0;
	if (d.y < -NB_EPSILON || d.y > NB_EPSILON) {
		for (int i = 0; i < 2; i++) {
			double k = (hh[i] - p.y) / d.y;
			double w = k * (a * k + 2.0 * b) + c;
			if (w >= rr[0] && w <= rr[1]) {
				n++;
				far = fmax(far, k);
			}
		}
	}
	for (int i = 0; i < 2; i++) {
		if (!(rr[i] > NB_EPSILON))
			continue;
		double disc = b * b - a * (c - rr[i]);
		if (!(disc > 0.0))
			continue;
		disc = sqrt(disc);
		double ks[2] = {(-b + disc) / a, (-b - disc) / a};
		for (int j = 0; j < 2; j++) {
			double h = p.y + ks[j] * d.y;
			if (h >= h1 && h <= h2) {
				n++;
				far = fmax(far, ks[j]);
			}
		}
	}
	if (n == 0)
		return 0;
	if (n == 2 || n == 4)
		return far > NB_EPSILON;
	return 1;
}

int nb_revolution_ray(const struct nb_object *o, const struct nb_ray *ray, double h1, double h2,
		      double r2, nb_vec3 *p, nb_vec3 *d, double *len)
{
	nb_shape_local_ray(o, ray, p, d);
	*len = nb_v3_len(*d);
	if (!(*len > 0))
		return 0;
	*d = nb_v3_scale(*d, 1.0 / *len);
	return !((d->y >= 0.0 && p->y > h2) || (d->y <= 0.0 && p->y < h1) ||
		 (d->x >= 0.0 && p->x > r2) || (d->x <= 0.0 && p->x < -r2));
}
