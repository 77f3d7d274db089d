/* light.c: light sources as POV-Ray 3.7 computes them: the direction and distance to a
 * light (ComputeOneWhiteLightRay), spotlight, cylinder and fade attenuation
 * (Attenuate_Light), and the shadow rays that filter light through transparent objects
 * (TracePointLightShadowRay, ComputeShadowColour), one per point light and POV-Ray's
 * adaptive grid of them per area light (TraceAreaLightShadowRay). */
#include "render/render_int.h"
#include "render/hash.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "render/media.h"
#include "scene/blob.h"
#include "texture/texture.h"

/* Area-light grid points remembered per shadow test; larger grids recompute shared corners
 * (the result is the same: jitter is a function of the point, not of the call order). */
#define AREA_CACHE 1156
/* POV-Ray subdivides a grid cell when neighbouring corners differ by more than this (sum of
 * the absolute channel differences). */
#define AREA_COLOUR_DISTANCE 0.1

static struct nb_rgb rgb_mul(struct nb_rgb a, struct nb_rgb b)
{
	return nb_rgb_make(a.r * b.r, a.g * b.g, a.b * b.b);
}
static struct nb_rgb rgb_scale(struct nb_rgb a, double s)
{
	return nb_rgb_make(a.r * s, a.g * s, a.b * s);
}
static int rgb_near_zero(struct nb_rgb c)
{
	return fabs(c.r) < NB_EPSILON && fabs(c.g) < NB_EPSILON && fabs(c.b) < NB_EPSILON;
}
static double rgb_distance(struct nb_rgb a, struct nb_rgb b)
{
	return fabs(a.r - b.r) + fabs(a.g - b.g) + fabs(a.b - b.b);
}

/* POV-Ray's Light->Direction: the unit axis from the light towards point_at. */
static nb_vec3 light_axis(const struct nb_light *light)
{
	if (light->trig_ready)
		return light->axis;
	nb_vec3 d = nb_v3_sub(light->point_at, light->location);
	double len = nb_v3_len(d);
	return len > NB_EPSILON ? nb_v3_scale(d, 1.0 / len) : d;
}

/* nb_light_ray_offset's body, inlined into both entry points: per surface point and light,
 * the call would cost as much as the arithmetic. */
static inline int ray_to(const struct nb_light *light, nb_vec3 p, nb_vec3 offset, nb_vec3 *dir,
			 double *depth)
{
	nb_vec3 centre = nb_v3_add(light->location, offset);
	if (light->kind == NB_LIGHT_CYLINDER) {
		/* A cylinder's rays run along its axis; the shadow ray ends at the plane through
		 * the light's centre, so its length is the projection onto the axis. */
		nb_vec3 d = nb_v3_sub(centre, light->point_at);
		double len = nb_v3_len(d);
		if (!(len > 0.0))
			return 0;
		*dir = nb_v3_scale(d, 1.0 / len);
		*depth = nb_v3_dot(nb_v3_sub(centre, p), *dir);
	} else {
		nb_vec3 to = nb_v3_sub(centre, p);
		*depth = nb_v3_len(to);
		if (!(*depth > 0.0))
			return 0; /* a surface point exactly at the light has no direction to it */
		*dir = nb_v3_scale(to, 1.0 / *depth);
	}
	if (nb_light_is_parallel(light)) {
		/* Parallel rays end at the plane through the light perpendicular to them, so
		 * objects behind that plane cast no shadow. An area light's samples each shine
		 * from their own point towards point_at. */
		nb_vec3 axis = light->area ? nb_v3_norm(nb_v3_sub(centre, light->point_at))
					   : nb_v3_neg(light_axis(light));
		*depth *= nb_v3_dot(axis, *dir);
		*dir = axis;
	}
	return 1;
}

int nb_light_ray_offset(const struct nb_light *light, nb_vec3 p, nb_vec3 offset, nb_vec3 *dir,
			double *depth)
{
	return ray_to(light, p, offset, dir, depth);
}

/* Unit direction from p towards the light and the length of the shadow ray; returns 0 when
 * there is no direction, and for a cylinder light when p lies outside its beam (behind the
 * light or farther than `falloff` from the axis), which gives a shadowless cylinder its
 * edge; the soft part of the beam is applied with the shadow (nb_light_beam). */
int nb_light_ray(const struct nb_light *light, nb_vec3 p, nb_vec3 *dir, double *depth)
{
	if (light->kind == NB_LIGHT_CYLINDER && nb_light_beam(light, p) <= 0.0)
		return 0;
	/* The zero offset is still added: it turns a -0 coordinate into +0, as before. */
	return ray_to(light, p, nb_v3(0, 0, 0), dir, depth);
}

/* The cylinder light's cross-section at p (Attenuate_Light's CYLINDER_SOURCE case): 0
 * behind the light or beyond `falloff` from the axis, (1 - r/falloff)^tightness inside,
 * smoothed to 0 between `radius` and `falloff`. 1 for every other kind. */
double nb_light_beam(const struct nb_light *light, nb_vec3 p)
{
	if (light->kind != NB_LIGHT_CYLINDER)
		return 1.0;
	nb_vec3 axis = light_axis(light);
	nb_vec3 v = nb_v3_sub(p, light->location);
	double k = nb_v3_dot(v, axis);
	if (!(k > 0.0))
		return 0.0;
	double len = nb_v3_len(nb_v3_madd(v, axis, -k));
	if (!(len < light->falloff))
		return 0.0;
	double dist = 1.0 - len / light->falloff;
	double att = pow(dist, light->tightness);
	if (light->radius > 0.0 && len > light->radius)
		att *= nb_light_smooth(0.0, 1.0 - light->radius / light->falloff, dist);
	return att;
}

/* Spotlight cone and distance fade (POV-Ray's Attenuate_Light). The spot's radius and
 * falloff are half-angles in degrees; fade uses POV-Ray's formula with its factor 2, so a
 * light is at full strength at fade_distance, not at the light. A parallel spotlight's rays
 * all run along its axis, so its cone never dims it (as in POV-Ray). */
double nb_light_attenuation(const struct nb_light *light, nb_vec3 dir, double depth)
{
	double att = 1.0;
	if (light->kind == NB_LIGHT_SPOT) {
		double c = nb_v3_dot(dir, light_axis(light));
		if (depth > 0.0)
			c = -c;
		if (c <= 0.0)
			return 0.0;
		/* pow(c, 0) is 1 and pow(c, 1) is c exactly: skip the call for the usual values. */
		att = light->tightness == 0.0 ? 1.0 : light->tightness == 1.0 ? c
						     : pow(c, light->tightness);
		double cos_radius, cos_falloff;
		if (light->trig_ready) {
			cos_radius = light->cos_radius;
			cos_falloff = light->cos_falloff;
		} else {
			cos_radius = cos(light->radius * M_PI / 180.0);
			cos_falloff = cos(light->falloff * M_PI / 180.0);
		}
		if (cos_radius > 0.0 && c < cos_radius)
			att *= nb_light_smooth(cos_falloff, cos_radius, c);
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

/* ---- area lights ---- */

void nb_light_area_axes(const struct nb_light *light, nb_vec3 p, nb_vec3 *a1, nb_vec3 *a2)
{
	*a1 = light->axis1;
	*a2 = light->axis2;
	if (!light->orient)
		return;
	nb_vec3 dir;
	double depth;
	if (!nb_light_ray_offset(light, p, nb_v3(0, 0, 0), &dir, &depth))
		return;
	/* Turned to face p: axis1 across the ray (crossed with z, or with y when the ray is
	 * nearly along z), axis2 across both; both get axis1's length, so the light is square. */
	double len = nb_v3_len(light->axis1);
	nb_vec3 helper = fabs(fabs(dir.z) - 1.0) < 0.01 ? nb_v3(0, 1, 0) : nb_v3(0, 0, 1);
	nb_vec3 u = nb_v3_norm(nb_v3_cross(dir, helper));
	nb_vec3 v = nb_v3_norm(nb_v3_cross(dir, u));
	*a1 = nb_v3_scale(u, len);
	*a2 = nb_v3_scale(v, len);
}

nb_vec3 nb_light_area_offset(const struct nb_light *light, nb_vec3 a1, nb_vec3 a2, double u, double v)
{
	/* POV-Ray 3.7.0 makes every oriented light circular (measured: `orient` renders as
	 * `orient circular`, for square and oblong grids alike). */
	if (light->circular || light->orient) {
		/* The square grid is pushed out onto circles: each ring of the grid (its
		 * Chebyshev radius) becomes a circle of that radius. POV-Ray's 0.001 keeps the
		 * centre point away from 0/0. */
		u = u / (light->size1 - 1) - 0.5 + 0.001;
		v = v / (light->size2 - 1) - 0.5 + 0.001;
		double k = fmax(fabs(u), fabs(v)) / sqrt(u * u + v * v);
		return nb_v3_add(nb_v3_scale(a1, u * k), nb_v3_scale(a2, v * k));
	}
	nb_vec3 o = nb_v3(0, 0, 0);
	if (light->size1 > 1)
		o = nb_v3_scale(a1, u / (light->size1 - 1) - 0.5);
	if (light->size2 > 1)
		o = nb_v3_add(o, nb_v3_scale(a2, v / (light->size2 - 1) - 0.5));
	return o;
}

/* A number in [0, 1) from the point, the grid point and the dimension: jitter depends only
 * on what is being sampled, so threads and tile order do not change the image. */
static double jitter_random(nb_vec3 p, int u, int v, int dim)
{
	uint64_t h = 0x9e3779b97f4a7c15u ^ ((uint64_t)(uint32_t)u << 32) ^ (uint32_t)v;
	/* The three coordinates folded first, mixed once at the end. */
	h = nb_hash_fold(nb_hash_fold(nb_hash_fold(h, p.x), p.y), p.z);
	h ^= (uint64_t)dim * 0xbf58476d1ce4e5b9u;
	return nb_hash_unit(nb_mix64(h));
}

nb_vec3 nb_light_area_sample(const struct nb_light *light, nb_vec3 p, nb_vec3 a1, nb_vec3 a2, int u, int v)
{
	double ju = u, jv = v;
	if (light->jitter) {
		ju += jitter_random(p, u, v, 0) - 0.5;
		jv += jitter_random(p, u, v, 1) - 0.5;
	}
	return nb_light_area_offset(light, a1, a2, ju, jv);
}

struct grid_point {
	struct nb_rgb c;
	int valid;
};

struct area_walk {
	struct nb_tracer *t;
	const struct nb_path *eye;
	const struct nb_light *light;
	nb_vec3 p, a1, a2;
	struct nb_rgb lc;          /* unshadowed light arriving at p */
	struct grid_point *cache;  /* size1 x size2, or NULL */
};

static void filter_shadow(struct nb_tracer *t, const struct nb_path *eye, const struct nb_light *l,
			  nb_vec3 p, nb_vec3 dir, double depth, int last_piece, struct nb_rgb *light);

static struct nb_rgb area_point(struct area_walk *w, int u, int v)
{
	struct grid_point *g = w->cache ? &w->cache[u * w->light->size2 + v] : NULL;
	if (g && g->valid)
		return g->c;
	struct nb_rgb c = w->lc;
	nb_vec3 off = nb_light_area_sample(w->light, w->p, w->a1, w->a2, u, v), dir;
	double depth;
	if (nb_light_ray_offset(w->light, w->p, off, &dir, &depth))
		filter_shadow(w->t, w->eye, w->light, w->p, dir, depth, 0, &c);
	if (g) {
		g->c = c;
		g->valid = 1;
	}
	return c;
}

/* POV-Ray's TraceAreaLightSubsetShadowRay: the corners of the cell (u1,v1)-(u2,v2) first;
 * the cell is split in four (the middle row and column shared when the cell is odd) while
 * the level is below `adaptive` or neighbouring corners differ, and the result is the
 * average of the four quarters (or corners). */
static struct nb_rgb area_cell(struct area_walk *w, int u1, int v1, int u2, int v2, int level)
{
	struct nb_rgb c[4] = { area_point(w, u1, v1), area_point(w, u2, v1), area_point(w, u1, v2),
			       area_point(w, u2, v2) };
	if ((u2 - u1 > 1 || v2 - v1 > 1) &&
	    (level < w->light->adaptive || rgb_distance(c[0], c[1]) > AREA_COLOUR_DISTANCE ||
	     rgb_distance(c[1], c[3]) > AREA_COLOUR_DISTANCE ||
	     rgb_distance(c[3], c[2]) > AREA_COLOUR_DISTANCE ||
	     rgb_distance(c[2], c[0]) > AREA_COLOUR_DISTANCE)) {
		int ulo = (u1 + u2) / 2, uhi = (u1 + u2 + 1) / 2; /* floor and ceil, both >= 0 */
		int vlo = (v1 + v2) / 2, vhi = (v1 + v2 + 1) / 2;
		c[0] = area_cell(w, u1, v1, ulo, vlo, level + 1);
		c[1] = area_cell(w, uhi, v1, u2, vlo, level + 1);
		c[2] = area_cell(w, u1, vhi, ulo, v2, level + 1);
		c[3] = area_cell(w, uhi, vhi, u2, v2, level + 1);
	}
	return nb_rgb_make(0.25 * (c[0].r + c[1].r + c[2].r + c[3].r),
			   0.25 * (c[0].g + c[1].g + c[2].g + c[3].g),
			   0.25 * (c[0].b + c[1].b + c[2].b + c[3].b));
}

static void area_shadow(struct nb_tracer *t, const struct nb_path *eye, const struct nb_light *light,
			nb_vec3 p, struct nb_rgb *lc)
{
	struct grid_point cache[AREA_CACHE];
	struct area_walk w = { t, eye, light, p, {0, 0, 0}, {0, 0, 0}, *lc, NULL };
	long n = (long)light->size1 * light->size2;
	if (n <= AREA_CACHE) {
		memset(cache, 0, (size_t)n * sizeof cache[0]);
		w.cache = cache;
	}
	nb_light_area_axes(light, p, &w.a1, &w.a2);
	*lc = area_cell(&w, 0, 0, light->size1 - 1, light->size2 - 1, 0);
}

/* ---- shadow rays ---- */

/* POV-Ray's projected_through: light reaches p only through the object. Returns how far
 * along the shadow ray objects still shadow p (up to just before the object), or -1 when the
 * ray misses the object or meets it only beyond the light. The object is kept as parsed;
 * projected_through_trans moves it to the world, so the ray is moved the other way (the
 * distances along it do not change). */
static double projected_reach(struct nb_tracer *t, const struct nb_light *light, const struct nb_ray *ray,
			      double depth)
{
	const struct nb_transform *m = &light->projected_through_trans;
	struct nb_ray local = { nb_transform_inv_point(m, ray->o), nb_transform_inv_direction(m, ray->d) };
	struct nb_isect_stack *st = &t->stack;
	int base = st->n;
	double nearest = INFINITY;
	if (nb_object_intersect(light->projected_through, &local, NB_BOUND_HUGE, st) < 0)
		t->status = NB_ERR_NOMEM;
	for (int i = base; i < st->n; i++)
		if (st->v[i].t >= NB_MIN_ISECT_DEPTH && st->v[i].t < nearest)
			nearest = st->v[i].t;
	st->n = base;
	if (!(nearest < depth))
		return -1.0;
	return nearest - NB_SMALL_TOLERANCE;
}

/* A multi-textured blob lets through its textures' share, each times its weight. */
struct blob_through {
	struct nb_rgb sum;
	nb_vec3 p;
	int quality;
};

static void add_blob_through(const struct nb_texture *tex, double w, void *user)
{
	struct blob_through *bt = user;
	struct nb_rgb c = nb_texture_through(tex, bt->p, bt->quality);
	bt->sum = nb_rgb_make(bt->sum.r + w * c.r, bt->sum.g + w * c.g, bt->sum.b + w * c.b);
}

static struct nb_rgb surface_through(const struct nb_tracer *t, const struct nb_isect *hit,
				     const struct nb_texture *tex, nb_vec3 at)
{
	if (hit->obj->kind != NB_SHAPE_BLOB || !hit->obj->u.blob.textures)
		return nb_texture_through(tex, at, t->quality);
	struct blob_through bt = {nb_rgb_make(0, 0, 0), hit->p, t->quality};
	nb_blob_textures(hit->obj, hit->p, tex, t->adc_bailout, add_blob_through, &bt);
	return bt.sum;
}

/* What one texture of the surface a shadow ray crosses lets through, with the interior's
 * fake caustics (POV-Ray's ComputeShadowTexture). */
static struct nb_rgb texture_through(const struct nb_tracer *t, const struct nb_isect *hit,
				     struct nb_interior_ref ref, const struct nb_texture *tex,
				     nb_vec3 at, nb_vec3 dir)
{
	if (ref.in && ref.in->caustics != 0.0 && hit->obj->kind != NB_SHAPE_BLOB) {
		nb_vec3 n = nb_object_normal(hit);
		if (nb_v3_dot(n, dir) > 0.0)
			n = nb_v3_scale(n, -1.0);
		return nb_texture_through_caustics(tex, at, t->quality, n, dir, ref.in->caustics);
	}
	return surface_through(t, hit, tex, at);
}

/* Filters *light by everything between p and the light. The shadow ray walks from surface to
 * surface: each surface multiplies the light by what its pigment lets through (rgb*filter +
 * transmit, over all layers) and, when the ray travelled inside that object, by its fade; an
 * opaque surface ends the walk in full shadow (POV-Ray's TracePointLightShadowRay and
 * ComputeShadowColour). The shadow ray starts inside the interiors of the eye ray. */
static void filter_shadow(struct nb_tracer *t, const struct nb_path *eye, const struct nb_light *l,
			  nb_vec3 p, nb_vec3 dir, double depth, int last_piece, struct nb_rgb *light)
{
	const struct nb_scene *sc = t->scene;
	struct nb_interiors inside;
	struct nb_ray ray = {p, dir};
	struct nb_isect hit;
	/* The stretch next to the light that casts no shadow: NB_SHADOW_TOLERANCE (POV-Ray),
	 * or everything from the projected_through object on. */
	double beyond = NB_SHADOW_TOLERANCE;

	t->rays++;
	if (l->projected_through) {
		double reach = projected_reach(t, l, &ray, depth);
		if (reach < 0.0 || l->shadowless) {
			if (reach < 0.0)
				*light = nb_rgb_make(0, 0, 0);
			return;
		}
		beyond = fmax(beyond, depth - reach);
	}
	if (nb_interiors_init(&inside, t, &eye->inside) != NB_OK)
		return;
	/* The geometry ignores hits within NB_SMALL_TOLERANCE of the start. */
	while (nb_trace_hit(t, &ray, depth - beyond, 1, &hit)) {
		int back = hit.obj->interior_texture && nb_v3_dot(nb_object_normal(&hit), dir) > 0.0;
		const struct nb_texture *tex = nb_shade_texture(sc, &hit, back);
		nb_vec3 at = hit.p;
		if (hit.obj->uv_mapping) {
			double uv[2];
			nb_object_hit_uv(&hit, uv);
			at = nb_v3(uv[0], uv[1], 0.0);
		}
		struct nb_interior_ref ref = nb_interior_of(hit.obj);
		const struct nb_texture *three[3];
		float w3[3];
		struct nb_rgb through;
		if (nb_shade_textures3(&hit, back, three, w3)) {
			/* ComputeShadowColour: the three textures' filters summed by weight. */
			through = nb_rgb_make(0, 0, 0);
			for (int i = 0; i < 3; i++)
				if (!(w3[i] < t->adc_bailout) && three[i]) {
					struct nb_rgb c = texture_through(t, &hit, ref, three[i], at, dir);
					through.r += w3[i] * c.r;
					through.g += w3[i] * c.g;
					through.b += w3[i] * c.b;
				}
		} else {
			through = texture_through(t, &hit, ref, tex, at, dir);
		}

		if (nb_interiors_has(&inside, ref.key) && ref.in->fade_power > 0.0 &&
		    fabs(ref.in->fade_distance) > NB_EPSILON)
			through = rgb_mul(through, nb_interior_fade(ref.in, hit.t));
		/* The media of the piece just travelled (ComputeShadowColour): contained media of
		 * the interiors the ray was inside, whatever media_attenuation says, and the
		 * atmosphere's only for lights with media_attenuation (even inside solid
		 * objects: POV-Ray checks the surface's interior there, not the hollow rule). */
		if (!rgb_near_zero(through))
			nb_media_shadow(t, &ray, &inside, hit.t, 1,
					l->media_interaction && l->media_attenuation ? 2 : 0, &through);
		*light = rgb_mul(*light, through);
		if (rgb_near_zero(*light)) {
			*light = nb_rgb_make(0, 0, 0);
			goto done;
		}
		if (inside.n == 0 || !nb_interiors_remove(&inside, ref.key))
			nb_interiors_append(&inside, t, ref);
		depth -= hit.t;
		ray.o = hit.p;
	}
	/* The last piece reaches the light without crossing a surface: contained media never
	 * dim it (a light inside a container is not dimmed by it), the atmosphere does for
	 * media_attenuation lights (TraceShadowRay). Area lights do this once for the grid. */
	if (last_piece && depth > NB_SHADOW_TOLERANCE && l->media_interaction && l->media_attenuation)
		nb_media_shadow(t, &ray, &inside, depth, 0, 1, light);
done:
	nb_interiors_release(&inside, t);
}

void nb_light_shadow(struct nb_tracer *t, const struct nb_path *eye, const struct nb_light *light,
		     nb_vec3 p, nb_vec3 dir, double depth, struct nb_rgb *lc)
{
	if (light->kind == NB_LIGHT_CYLINDER) {
		*lc = rgb_scale(*lc, nb_light_beam(light, p));
		if (rgb_near_zero(*lc))
			return;
	}
	/* Below +Q5 POV-Ray shadows area lights as point lights. */
	if (light->area && t->quality >= 5) {
		area_shadow(t, eye, light, p, lc);
		/* POV-Ray applies the atmosphere once after the grid, from p over the distance
		 * towards the light (TraceShadowRay). */
		if (depth > NB_SHADOW_TOLERANCE && light->media_interaction && light->media_attenuation) {
			struct nb_ray ray = {p, dir};
			nb_media_shadow(t, &ray, &eye->inside, depth, 0, 1, lc);
		}
	} else {
		filter_shadow(t, eye, light, p, dir, depth, 1, lc);
	}
}

/* ---- area_illumination ---- */

int nb_light_lightlet(const struct nb_light *light, nb_vec3 p, int i, nb_vec3 *dir, double *depth,
		      double *weight)
{
	nb_vec3 a1, a2;
	int u = i % light->size1, v = i / light->size1;
	double ju = u, jv = v;
	nb_light_area_axes(light, p, &a1, &a2);
	if (light->jitter) {
		/* POV-Ray draws fresh jitter for the lightlets; so does nimbus (dimensions 2, 3). */
		ju += jitter_random(p, u, v, 2) - 0.5;
		jv += jitter_random(p, u, v, 3) - 0.5;
	}
	if (!nb_light_ray_offset(light, p, nb_light_area_offset(light, a1, a2, ju, jv), dir, depth))
		return 0;
	/* A cylinder's cross-section is not repeated here: nb_light_shadow applied it. */
	*weight = nb_light_attenuation(light, *dir, *depth) / ((double)light->size1 * light->size2);
	return 1;
}
