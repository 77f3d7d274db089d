/* rainbow.c: POV-Ray 3.7's rainbows (Trace::ComputeRainbow), as read in its source and
 * measured against povray 3.7.0.10 (docs/povray-behaviour.md "Rainbows").
 *
 * A rainbow is a band of colour centred on the antisolar direction: a ray's angle to that
 * direction picks an entry of the colour map, and the band can be cut to an arc around
 * the `up` direction, faded towards the arc's ends. The colour is mixed in like a fog that
 * thins with the distance the ray travelled. Several rainbows are averaged over those that
 * colour the ray; POV-Ray walks them newest first, and so does nimbus, so that the sums
 * are made in the same order.
 *
 * `jitter` moves the colour-map index by a random amount. POV-Ray draws it from a table
 * that each render thread walks in the order it traces rays, so its jittered rainbows
 * change with the number of threads (measured); nimbus's number depends on the ray alone.
 */
#include "render/rainbow.h"
#include "render/hash.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "texture/pigment.h"

#define RAINBOW_EPSILON 1e-10 /* POV-Ray's EPSILON */



/* A number in [0, 1) from the ray and the rainbow's place in the scene. */
static double jitter_random(const struct nb_ray *ray, int which)
{
	const double c[6] = {ray->o.x, ray->o.y, ray->o.z, ray->d.x, ray->d.y, ray->d.z};
	return nb_hash_unit(nb_hash_doubles(0x2545f4914f6cdd1du + (uint64_t)which, c, 6));
}

int nb_rainbow_lookup(const struct nb_rainbow *rb, nb_vec3 d, double u, int quality,
		      double *index, double *fade, struct nb_color *color)
{
	/* the direction's angle from up, in the plane across the antisolar direction */
	double x = nb_v3_dot(d, rb->right), y = nb_v3_dot(d, rb->up);
	double l = x * x + y * y;
	if (l > 0.0)
		y /= sqrt(l);
	double around = fabs(acos(y));
	if (!(around <= rb->arc_angle))
		return 0;
	double c = nb_v3_dot(d, rb->antisolar);
	if (!(c >= 0.0))
		return 0;
	double i = (acos(c) - rb->angle) / rb->width;
	if (rb->jitter > 0.0)
		i += (2.0 * u - 1.0) * rb->jitter;
	if (!(i >= 0.0 && i <= 1.0 - RAINBOW_EPSILON))
		return 0;
	*index = i;
	*color = nb_pigment_eval_quality(rb->pigment, nb_v3(i, 0.0, 0.0), quality);
	if (rb->falloff_width > 0.0 && around > rb->falloff_angle) {
		double s = (around - rb->falloff_angle) / rb->falloff_width;
		*fade = (3.0 - 2.0 * s) * s * s;
	} else {
		*fade = 0.0;
	}
	return 1;
}

static int all_hollow(const struct nb_interiors *in)
{
	for (int i = 0; i < in->n; i++)
		if (!in->v[i].hollow)
			return 0;
	return 1;
}

void nb_rainbow_apply(const struct nb_tracer *t, const struct nb_interiors *inside,
		      const struct nb_ray *ray, double depth, struct nb_rgb *col, double *transm)
{
	const struct nb_scene *s = t->scene;
	if (s->n_rainbows == 0 || t->quality < 9 || !all_hollow(inside))
		return;
	struct nb_rgb sum = {0.0, 0.0, 0.0};
	double through = 1.0;
	int n = 0;
	for (int w = s->n_rainbows - 1; w >= 0; w--) {
		const struct nb_rainbow *rb = &s->rainbows[w];
		if (!rb->pigment || rb->distance == 0.0 || rb->width == 0.0)
			continue;
		double u = rb->jitter > 0.0 ? jitter_random(ray, w) : 0.0, index, fade;
		struct nb_color c;
		if (!nb_rainbow_lookup(rb, ray->d, u, t->quality, &index, &fade, &c))
			continue;
		/* the distance thins the rainbow; its transmit (raised to 1 by the fade) is
		 * the least of the incoming light that passes */
		double k = exp(-depth / rb->distance);
		double least = fade * (1.0 - c.t) + c.t;
		if (k < least)
			k = least;
		double ki = 1.0 - k, f = c.f * ki;
		sum.r += k * col->r * ((1.0 - f) + f * c.r) + ki * c.r;
		sum.g += k * col->g * ((1.0 - f) + f * c.g) + ki * c.g;
		sum.b += k * col->b * ((1.0 - f) + f * c.b) + ki * c.b;
		through *= k * c.t;
		n++;
	}
	if (n == 0)
		return;
	double inv = 1.0 / n;
	col->r = sum.r * inv;
	col->g = sum.g * inv;
	col->b = sum.b * inv;
	*transm *= through;
}
