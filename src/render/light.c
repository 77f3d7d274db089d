/* light.c: light sources as POV-Ray 3.7 computes them: the direction and distance to a
 * light, spotlight and fade attenuation (Attenuate_Light), and the shadow rays that filter
 * light through transparent objects (TracePointLightShadowRay, ComputeShadowColour). */
#include "render/render_int.h"

#include <math.h>

#include "render/pigment.h"

static struct nb_rgb rgb_mul(struct nb_rgb a, struct nb_rgb b)
{
	return nb_rgb_make(a.r * b.r, a.g * b.g, a.b * b.b);
}
static int rgb_near_zero(struct nb_rgb c)
{
	return fabs(c.r) < NB_EPSILON && fabs(c.g) < NB_EPSILON && fabs(c.b) < NB_EPSILON;
}

/* Unit direction from p towards the light and the length of the shadow ray; returns 0 when
 * there is no direction. A parallel light shines along point_at - location everywhere; its
 * shadow ray ends at the plane through the light perpendicular to that direction (POV-Ray
 * 3.7's ComputeOneWhiteLightRay), so objects behind that plane cast no shadow. */
int nb_light_ray(const struct nb_light *light, nb_vec3 p, nb_vec3 *dir, double *depth)
{
	nb_vec3 to = nb_v3_sub(light->location, p);
	*depth = nb_v3_len(to);
	if (!(*depth > 0.0))
		return 0; /* a surface point exactly at the light has no direction to it */
	*dir = nb_v3_scale(to, 1.0 / *depth);
	if (light->kind == NB_LIGHT_PARALLEL) {
		nb_vec3 axis = nb_v3_norm(nb_v3_sub(light->point_at, light->location));
		*depth *= -nb_v3_dot(axis, *dir);
		*dir = nb_v3_neg(axis);
	}
	return 1;
}

/* 0 below low, 1 above high, a smooth cubic in between (POV-Ray's cubic_spline). */
static double cubic_spline(double low, double high, double pos)
{
	if (pos < low)
		return 0.0;
	if (pos >= high)
		return 1.0;
	pos = (pos - low) / (high - low);
	return (3.0 - 2.0 * pos) * pos * pos;
}

/* Spotlight cone and distance fade (POV-Ray's Attenuate_Light). The spot's radius and
 * falloff are half-angles in degrees; fade uses POV-Ray's formula with its factor 2, so a
 * light is at full strength at fade_distance, not at the light. */
double nb_light_attenuation(const struct nb_light *light, nb_vec3 dir, double depth)
{
	double att = 1.0;
	if (light->kind == NB_LIGHT_SPOT) {
		nb_vec3 axis = nb_v3_norm(nb_v3_sub(light->point_at, light->location));
		double c = nb_v3_dot(dir, axis);
		if (depth > 0.0)
			c = -c;
		if (c <= 0.0)
			return 0.0;
		att = pow(c, light->tightness);
		double cos_radius = cos(light->radius * M_PI / 180.0);
		double cos_falloff = cos(light->falloff * M_PI / 180.0);
		if (cos_radius > 0.0 && c < cos_radius)
			att *= cubic_spline(cos_falloff, cos_radius, c);
	}
	if (att > 0.0 && light->fade_power > 0.0) {
		if (fabs(light->fade_distance) >= NB_EPSILON)
			att *= 2.0 / (1.0 + pow(depth / light->fade_distance, light->fade_power));
		else
			att *= pow(depth, -light->fade_power);
	}
	return att;
}

/* Colour change of light crossing an interior over `dist` (POV-Ray's fade_distance,
 * fade_power and fade_color; a power of 1000 or more means exponential absorption). */
struct nb_rgb nb_interior_fade(const struct nb_interior *in, double dist)
{
	const struct nb_rgb fc = in->fade_color;
	if (in->fade_power >= 1000.0) {
		double k = dist / in->fade_distance;
		return nb_rgb_make(exp(-(1.0 - fc.r) * k), exp(-(1.0 - fc.g) * k),
				   exp(-(1.0 - fc.b) * k));
	}
	double k = 1.0 + pow(dist / in->fade_distance, in->fade_power);
	return nb_rgb_make(fc.r + (1.0 - fc.r) / k, fc.g + (1.0 - fc.g) / k, fc.b + (1.0 - fc.b) / k);
}

/* Filters *light by everything between p and the light. The shadow ray walks from surface to
 * surface: each surface multiplies the light by what its pigment lets through (rgb*filter +
 * transmit, over all layers) and, when the ray travelled inside that object, by its fade; an
 * opaque surface ends the walk in full shadow (POV-Ray's TracePointLightShadowRay and
 * ComputeShadowColour). The shadow ray starts inside the interiors of the eye ray. */
static void filter_shadow(struct nb_tracer *t, const struct nb_path *eye, nb_vec3 p, nb_vec3 dir,
			  double depth, struct nb_rgb *light)
{
	const struct nb_scene *sc = t->scene;
	struct nb_interiors inside = eye->inside;
	struct nb_ray ray = {p, dir};
	struct nb_isect hit;

	t->rays++;
	/* Hits within NB_SHADOW_TOLERANCE of the light do not shadow (POV-Ray); the geometry
	 * ignores those within it of the start. */
	while (nb_trace_hit(t, &ray, depth - NB_SHADOW_TOLERANCE, 1, &hit)) {
		struct nb_rgb through = nb_texture_through(sc, hit.obj, hit.p);

		struct nb_interior_ref ref = nb_interior_of(hit.obj);
		if (nb_interiors_has(&inside, ref.key) && ref.in->fade_power > 0.0 &&
		    fabs(ref.in->fade_distance) > NB_EPSILON)
			through = rgb_mul(through, nb_interior_fade(ref.in, hit.t));
		*light = rgb_mul(*light, through);
		if (rgb_near_zero(*light)) {
			*light = nb_rgb_make(0, 0, 0);
			return;
		}
		if (inside.n == 0 || !nb_interiors_remove(&inside, ref.key))
			nb_interiors_append(&inside, ref);
		depth -= hit.t;
		ray.o = hit.p;
	}
}


void nb_light_shadow(struct nb_tracer *t, const struct nb_path *eye, const struct nb_light *light,
		     nb_vec3 p, nb_vec3 dir, double depth, struct nb_rgb *lc)
{
	(void)light;
	filter_shadow(t, eye, p, dir, depth, lc);
}
