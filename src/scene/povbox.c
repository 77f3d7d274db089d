/* povbox.c: POV-Ray's single-precision object box and the box test it makes before asking
 * an object (not a CSG child) for its intersections (see docs/povray-behaviour.md, "The
 * object box test").
 *
 * The box is kept as a lower corner and lengths, both floats. From an object's local box it
 * is made by taking the 8 corners (float corner plus float length, in double) through the
 * object's transform and rounding the extremes back to floats; the far corner the test uses
 * is the float sum of corner and length. The test is a slab test in floats: the origin
 * rounded to floats, 1/direction in double rounded to floats. A direction component that is
 * exactly zero makes that reciprocal infinite, and when the origin lies exactly on the
 * box's face on that axis the product 0 * inf is a NaN, which fails every comparison: the
 * object is not tested at all. That is what decides a ray of an axis-aligned orthographic
 * camera lying in the plane of a face.
 */
#include "scene/shape_int.h"

#include "math/transform.h"

#define BOX_HUGE 2.0e10 /* POV-Ray's BOUND_HUGE; boxes are clipped to half of it */

void nb_pov_box_make(const struct nb_transform *t, nb_vec3 lo, nb_vec3 len, float box_lo[3],
		     float box_len[3])
{
	float l[3] = {(float)lo.x, (float)lo.y, (float)lo.z};
	float s[3] = {(float)len.x, (float)len.y, (float)len.z};
	double mins[3] = {BOX_HUGE, BOX_HUGE, BOX_HUGE};
	double maxs[3] = {-BOX_HUGE, -BOX_HUGE, -BOX_HUGE};
	for (int i = 1; i <= 8; i++) {
		nb_vec3 c = nb_v3((double)l[0] + ((i & 1) ? (double)s[0] : 0.0),
				  (double)l[1] + ((i & 2) ? (double)s[1] : 0.0),
				  (double)l[2] + ((i & 4) ? (double)s[2] : 0.0));
		if (t)
			c = nb_transform_point(t, c);
		double v[3] = {c.x, c.y, c.z};
		for (int k = 0; k < 3; k++) {
			if (v[k] < mins[k])
				mins[k] = v[k];
			if (v[k] > maxs[k])
				maxs[k] = v[k];
		}
	}
	for (int k = 0; k < 3; k++) {
		if (mins[k] < -BOX_HUGE / 2)
			mins[k] = -BOX_HUGE / 2;
		if (maxs[k] > BOX_HUGE / 2)
			maxs[k] = BOX_HUGE / 2;
		box_lo[k] = (float)mins[k];
		box_len[k] = (float)(maxs[k] - mins[k]);
	}
}

int nb_pov_box_hit(const float box_lo[3], const float box_len[3], const struct nb_ray *r)
{
	const float o[3] = {(float)r->o.x, (float)r->o.y, (float)r->o.z};
	const float inv[3] = {(float)(1.0 / r->d.x), (float)(1.0 / r->d.y), (float)(1.0 / r->d.z)};
	float b[2][3];
	for (int k = 0; k < 3; k++) {
		b[0][k] = box_lo[k];
		b[1][k] = box_lo[k] + box_len[k];
	}
	float near[3], far[3];
	for (int k = 0; k < 3; k++) {
		int neg = inv[k] < 0.0f;
		near[k] = (b[neg][k] - o[k]) * inv[k];
		far[k] = (b[1 - neg][k] - o[k]) * inv[k];
	}
	/* The comparisons in POV-Ray's order; with a NaN they are all false, so a NaN
	 * entry or exit is kept and fails the final test. */
	float tmin = near[0], tmax = far[0];
	for (int k = 1; k < 3; k++) {
		if (tmin > far[k] || near[k] > tmax)
			return 0;
		if (near[k] > tmin)
			tmin = near[k];
		if (far[k] < tmax)
			tmax = far[k];
	}
	return tmin < (float)HUGE_VAL && tmax > (float)NB_MIN_ISECT_DEPTH;
}
