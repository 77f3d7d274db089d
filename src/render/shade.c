/* shade.c: the colour of a surface point as POV-Ray 3.7 computes it: the object's texture
 * resolved into the plain textures it blends there (texture.c; each is shaded on its own and
 * the results are blended by weight, as ComputeTextureColour does), every layer with its
 * own perturbed normal (normal.c), light sources and their attenuation (point, spot,
 * parallel, fade, area_illumination), shadow rays through transparent objects, the classic
 * finish (ambient, emission, diffuse with brilliance, phong, specular, metallic), the
 * reflected and transmitted contributions of each texture layer, and what POV-Ray's +Q
 * levels leave out (Trace::ComputeLightedTexture and the functions it calls). */
#include "render/render_int.h"
#include "render/hash.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pattern/pattern_surface.h"
#include "scene/blob.h"
#include "texture/texture.h"

static double grey(struct nb_rgb c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }
static double max3(double a, double b, double c) { return fmax(a, fmax(b, c)); }
static struct nb_rgb rgb_mul(struct nb_rgb a, struct nb_rgb b)
{
	return nb_rgb_make(a.r * b.r, a.g * b.g, a.b * b.b);
}
static struct nb_rgb rgb_scale(struct nb_rgb a, double s)
{
	return nb_rgb_make(a.r * s, a.g * s, a.b * s);
}
static void rgb_add_to(struct nb_rgb *a, struct nb_rgb b)
{
	a->r += b.r;
	a->g += b.g;
	a->b += b.b;
}
static int rgb_near_zero(struct nb_rgb c)
{
	return fabs(c.r) < NB_EPSILON && fabs(c.g) < NB_EPSILON && fabs(c.b) < NB_EPSILON;
}
static struct nb_rgb color_rgb(struct nb_color c) { return nb_rgb_make(c.r, c.g, c.b); }
/* What a pigment colour lets through: rgb*filter + transmit. */
static struct nb_rgb color_through(struct nb_color c)
{
	return nb_rgb_make(c.r * c.f + c.t, c.g * c.f + c.t, c.b * c.f + c.t);
}

/* POV-Ray's empirical Fresnel-like weight for metallic highlights and reflection, from the
 * cosine between the normal and the light (or the eye). */
static double metallic_fresnel(double cosine)
{
	double x = fabs(acos(fmax(-1.0, fmin(1.0, cosine)))) / (M_PI / 2.0);
	double f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
	return fmin(1.0, fmax(0.0, f));
}

/* Light colour tinted towards the surface colour for metallic finishes. */
static struct nb_rgb metallic_tint(struct nb_rgb light, struct nb_rgb surface, double metallic,
				   double ndotl)
{
	double k = metallic * (1.0 - metallic_fresnel(ndotl));
	return nb_rgb_make(light.r * (1.0 + k * (surface.r - 1.0)),
			   light.g * (1.0 + k * (surface.g - 1.0)),
			   light.b * (1.0 + k * (surface.b - 1.0)));
}

static const struct nb_texture *texture_of(const struct nb_scene *sc, const struct nb_object *obj)
{
	return obj->texture ? obj->texture : sc->default_texture;
}

static const struct nb_finish *finish_of(const struct nb_scene *sc, const struct nb_texture *layer)
{
	return layer->finish ? layer->finish : sc->default_texture->finish;
}

/* ---- light sources ---- */

/* Diffuse, phong and specular light `lc` arriving along unit `dir` (POV-Ray's
 * ComputeDiffuseColour and the highlights after it). `n` faces the viewer; `att` is the
 * layer's opacity, which dims diffuse light but not highlights; shadowless (fill) lights
 * give no highlights. */
static void light_contribution(const struct nb_finish *f, nb_vec3 d, nb_vec3 n, nb_vec3 dir,
			       struct nb_rgb lc, struct nb_rgb pigment, double att, int shadowless,
			       double crand_u, struct nb_rgb *out)
{
	double ndotl = nb_v3_dot(n, dir);
	if (f->diffuse > 0.0) {
		double k = f->brilliance != 1.0 ? pow(fabs(ndotl), f->brilliance) : fabs(ndotl);
		k *= f->diffuse * att;
		/* crand lowers the diffuse intensity by crand times a uniform number in [0,1)
		 * (measured: crand 0.2 on diffuse 0.8 spreads a flat plane over [0.6, 0.8]). */
		if (f->crand > 0.0)
			k -= crand_u * f->crand;
		rgb_add_to(out, rgb_scale(rgb_mul(pigment, lc), k));
	}
	if (shadowless)
		return;
	struct nb_rgb hl = f->metallic > 0.0 ? metallic_tint(lc, pigment, f->metallic, ndotl) : lc;
	if (f->phong > 0.0) {
		nb_vec3 r = nb_v3_madd(d, n, -2.0 * nb_v3_dot(d, n));
		double c = nb_v3_dot(r, dir);
		/* Tight highlights are cut off where they are too faint to matter. */
		if (c > 0.0 && (f->phong_size < 60.0 || c > 0.0008))
			rgb_add_to(out, rgb_scale(hl, f->phong * pow(c, f->phong_size)));
	}
	if (f->specular > 0.0) {
		double roughness_exp = f->roughness != 0.0 ? 1.0 / f->roughness : 0.0;
		nb_vec3 h = nb_v3_scale(nb_v3_sub(dir, d), 0.5);
		double hlen = nb_v3_len(h);
		if (hlen > 0.0) {
			double c = nb_v3_dot(h, n) / hlen;
			if (c > 0.0)
				rgb_add_to(out, rgb_scale(hl, f->specular * pow(c, roughness_exp)));
		}
	}
}

/* A number in [0,1) that depends only on the surface point, the light and the lightlet:
 * POV-Ray draws crand's numbers from a per-thread sequence, so its grain changes with the
 * thread count; nimbus's grain has the same distribution and never changes. */
static double crand_number(nb_vec3 p, int light, int lightlet)
{
	uint64_t h = 0x9e3779b97f4a7c15u * (uint64_t)(light + 1) + (uint64_t)lightlet;
	const double c[3] = {p.x, p.y, p.z};
	return nb_hash_unit(nb_hash_doubles(h, c, 3));
}

/* light_contribution for the light along `dir`, tinted by the finish's irid, which sees the
 * light along `irid_dir` (POV-Ray's ComputeIridColour after the diffuse and highlights). */
static void lit(const struct nb_tracer *t, const struct nb_finish *f, nb_vec3 d, nb_vec3 n,
		nb_vec3 dir, nb_vec3 irid_dir, nb_vec3 p, struct nb_rgb lc, struct nb_rgb pigment,
		double att, int shadowless, double crand_u, struct nb_rgb *out)
{
	if (!(f->irid > 0.0)) {
		light_contribution(f, d, n, dir, lc, pigment, att, shadowless, crand_u, out);
		return;
	}
	struct nb_rgb own = nb_rgb_make(0, 0, 0);
	light_contribution(f, d, n, dir, lc, pigment, att, shadowless, crand_u, &own);
	rgb_add_to(out, rgb_mul(own, nb_irid_factor(t->scene, f, irid_dir, d, n, p)));
}

/* Diffuse, phong and specular light from every light source onto a surface point
 * (POV-Ray's ComputeDiffuseLight and ComputeOneDiffuseLight). Area lights with
 * area_illumination (from +Q5) are shadowed once and then lit lightlet by lightlet
 * (ComputeFullAreaDiffuseLight), each lightlet with its own back-face test. */
static void add_lights(struct nb_tracer *t, const struct nb_path *eye, nb_vec3 p, nb_vec3 n,
		       const struct nb_finish *f, struct nb_rgb pigment, double att,
		       const struct nb_object *obj, struct nb_rgb *out)
{
	const struct nb_scene *sc = t->scene;
	nb_vec3 d = eye->ray.d;
	const int both = obj->double_illuminate;
	/* The scene's lights (unless a light_group turned them off for obj), then obj's
	 * light_group lights (POV-Ray's ComputeDiffuseLight). */
	const int first = obj->no_global_lights ? sc->n_lights : 0;

	for (int i = first; i < sc->n_lights + obj->n_local_lights; i++) {
		const struct nb_light *light = i < sc->n_lights ? sc->lights[i]
								: obj->local_lights[i - sc->n_lights];
		nb_vec3 dir;
		double depth;
		if (!nb_light_ray(light, p, &dir, &depth))
			continue;
		const int full = light->area && light->area_illumination && t->quality >= 5;
		struct nb_rgb lc = full ? light->color
					: rgb_scale(light->color, nb_light_attenuation(light, dir, depth));
		if (rgb_near_zero(lc))
			continue;
		/* The light behind the surface as seen from the eye gives nothing, unless the
		 * object is double_illuminate (then diffuse light takes |cos|). */
		if (!full && !both && nb_v3_dot(n, dir) < NB_EPSILON)
			continue;
		/* Below +Q4 POV-Ray casts no shadows. projected_through still limits a shadowless
		 * light to what passes through its object. */
		if ((!light->shadowless || light->projected_through) && t->quality >= 4)
			nb_light_shadow(t, eye, light, p, dir, depth, &lc);
		if (rgb_near_zero(lc))
			continue;
		if (!full) {
			lit(t, f, d, n, dir, dir, p, lc, pigment, att, light->shadowless,
			    f->crand > 0.0 ? crand_number(p, i, -1) : 0.0, out);
			continue;
		}
		for (int k = 0; k < light->size1 * light->size2; k++) {
			nb_vec3 ldir;
			double ldepth, w;
			if (!nb_light_lightlet(light, p, k, &ldir, &ldepth, &w))
				continue;
			if (!both && nb_v3_dot(n, ldir) < NB_EPSILON)
				continue;
			/* irid takes the direction to the light's centre (as POV-Ray's
			 * ComputeFullAreaDiffuseLight does). */
			lit(t, f, d, n, ldir, dir, p, rgb_scale(lc, w), pigment, att, light->shadowless,
			    f->crand > 0.0 ? crand_number(p, i, k) : 0.0, out);
		}
	}
}

/* ---- reflection and transmission ---- */

/* Index ratio used by fresnel reflection (POV-Ray's ComputeRelativeIOR, asymmetries
 * included). */
static double relative_ior(const struct nb_path *path, struct nb_interior_ref ref)
{
	const struct nb_interiors *in = &path->inside;
	if (in->n == 0)
		return ref.in->ior;
	if (nb_interiors_has(in, ref.key))
		return in->n == 1 ? 1.0 / ref.in->ior : in->v[in->n - 1].in->ior / ref.in->ior;
	return ref.in->ior / in->v[in->n - 1].in->ior;
}

/* How much a layer reflects at this angle, and the weight of its reflected ray
 * (POV-Ray's ComputeReflectivity and the metallic reflection tint). */
static struct nb_rgb reflectivity(const struct nb_finish *f, struct nb_rgb pigment, double cosine,
				  double ior, double *weight)
{
	struct nb_rgb mx = f->reflection_max, mn = f->reflection_min, r;
	if (f->reflection_fresnel) {
		double sq = ior * ior + cosine * cosine - 1.0;
		if (sq > 0.0) {
			double g = sqrt(sq);
			double a = (g - cosine) / (g + cosine);
			double b = (cosine * (g + cosine) - 1.0) / (cosine * (g - cosine) + 1.0);
			double k = fmin(1.0, fmax(0.0, 0.5 * a * a * (1.0 + b * b)));
			r = nb_rgb_make(k * mx.r + (1 - k) * mn.r, k * mx.g + (1 - k) * mn.g,
					k * mx.b + (1 - k) * mn.b);
		} else {
			r = mx;
		}
		*weight *= max3(r.r, r.g, r.b);
	} else {
		*weight *= fmax(max3(mx.r, mx.g, mx.b), max3(mn.r, mn.g, mn.b));
		double k = fabs(f->reflection_falloff - 1.0) > NB_EPSILON
				   ? pow(1.0 - cosine, f->reflection_falloff)
				   : 1.0 - cosine;
		if (fabs(k) < NB_EPSILON)
			r = mn;
		else if (fabs(k - 1.0) < NB_EPSILON)
			r = mx;
		else
			r = nb_rgb_make(k * mx.r + (1 - k) * mn.r, k * mx.g + (1 - k) * mn.g,
					k * mx.b + (1 - k) * mn.b);
	}
	if (f->reflection_metallic != 0.0) {
		double k = f->reflection_metallic * (1.0 - metallic_fresnel(cosine));
		r.r *= 1.0 + k * (pigment.r - 1.0);
		r.g *= 1.0 + k * (pigment.g - 1.0);
		r.b *= 1.0 + k * (pigment.b - 1.0);
	}
	return r;
}

/* irid's tint of a mirror ray (and of total internal reflection) about `normal`: it sees
 * the light along the ray's direction (POV-Ray's ComputeReflection). */
static struct nb_rgb reflect_irid(const struct nb_scene *sc, const struct nb_finish *f, nb_vec3 d,
				  nb_vec3 normal, nb_vec3 raw, nb_vec3 p)
{
	nb_vec3 r = nb_v3_norm(nb_trace_reflect_dir(d, normal, raw));
	return nb_irid_factor(sc, f, r, d, normal, p);
}

/* Remembers a layer's mirror ray on top of the tracer's layer stack (grown by doubling when
 * full; out of memory sets t->status and forgets it). Entries are addressed by index: the
 * stack may move while the rays of deeper surfaces are traced. */
static int push_layer(struct nb_tracer *t, double weight, nb_vec3 normal, struct nb_rgb reflec,
		      const struct nb_finish *f)
{
	if (t->n_layers == t->cap_layers) {
		int cap = t->cap_layers > 0 ? 2 * t->cap_layers : 16;
		struct nb_layer_reflection *v = realloc(t->layers, (size_t)cap * sizeof *v);
		if (!v) {
			t->status = NB_ERR_NOMEM;
			return 0;
		}
		t->layers = v;
		t->cap_layers = cap;
	}
	t->layers[t->n_layers++] = (struct nb_layer_reflection){weight, normal, reflec, f};
	return 1;
}

/* A surface being shaded: its colour and transmittance add up over the leaves of its
 * texture, each times its weight. */
struct surface {
	struct nb_tracer *t;
	const struct nb_path *path;
	const struct nb_isect *hit;
	nb_vec3 raw;
	double weight;
	struct nb_rgb col;
	double transm;
	nb_vec3 at; /* where textures are evaluated: the hit, or (u, v, 0) under uv_mapping */
	const struct nb_pattern_surface *ps; /* what slope, aoi and uv_mapping pigments read */
};

static void hit_uv(const void *hit, double uv[2]) { nb_object_hit_uv(hit, uv); }

/* One plain texture (a leaf of the object's texture at this point) lit and traced as
 * POV-Ray's ComputeLightedTexture does: each layer with its own perturbed normal for light,
 * reflectivity and its mirror ray, the top layer's for the transmitted ray. Pigments are
 * evaluated at the leaf's point, lights at the true hit point. Adds the result, times the
 * leaf's weight, to the surface `user` (nb_texture_leaves's visitor). */
static void lighted_texture(const struct nb_texture_leaf *leaf, void *user)
{
	struct surface *sf = user;
	struct nb_tracer *t = sf->t;
	const struct nb_path *path = sf->path;
	const struct nb_isect *hit = sf->hit;
	const nb_vec3 raw = sf->raw;
	const double weight = sf->weight;
	struct nb_rgb leaf_col;
	double leaf_transm;
	struct nb_rgb *col = &leaf_col;
	double *transm = &leaf_transm;
	const struct nb_scene *sc = t->scene;
	const nb_vec3 d = path->ray.d;
	const int legacy = lround(sc->language_version * 100.0) < 370;
	const struct nb_interior_ref ref = nb_interior_of(hit->obj);
	const double ior = relative_ior(path, ref);

	/* The layers that reflect: t->layers[base..base + n_mirrors - 1], top layer first. */
	const int base = t->n_layers;
	int n_mirrors = 0, n_layers = 0;
	nb_vec3 top = raw;
	const struct nb_finish *top_f = finish_of(sc, leaf->tex);
	struct nb_rgb result = nb_rgb_make(0, 0, 0);
	/* What the layers so far let through to the layers below and to the transmitted ray. */
	struct nb_rgb filter = nb_rgb_make(1, 1, 1);
	double trans = 1.0;

	for (const struct nb_texture *layer = leaf->tex;
	     layer && trans > t->adc_bailout; layer = layer->next) {
		const struct nb_finish *f = finish_of(sc, layer);
		/* POV-Ray perturbs normals from +Q8 up (measured: bumps at +Q7 render as none). */
		nb_vec3 n = t->quality >= 8 ? nb_texture_layer_normal(leaf, layer, raw) : raw;
		if (n_layers == 0) {
			top = n;
			top_f = f;
		}
		struct nb_color pc = nb_pigment_eval_surface(layer->pigment, leaf->p, t->quality, sf->ps);
		struct nb_rgb pig = color_rgb(pc);

		if (t->quality <= 1) {
			/* POV-Ray's ambient-only quality: the layer's plain colour, unlit; each
			 * layer reached replaces the last. */
			result = pig;
			filter = rgb_mul(filter, color_through(pc));
			trans = fmin(1.0, fabs(grey(filter)));
			continue;
		}

		n_layers++;
		double w = weight * trans;
		const struct nb_rgb reflec = reflectivity(f, pig, -nb_v3_dot(d, n), ior, &w);
		if (reflec.r != 0.0 || reflec.g != 0.0 || reflec.b != 0.0)
			n_mirrors += push_layer(t, w, n, reflec, f);

		/* A transparent layer's own light is dimmed by its opacity (3.7: 1 - f - t). */
		double att = legacy ? 1.0 - (pc.f * max3(pc.r, pc.g, pc.b) + pc.t) : 1.0 - pc.f - pc.t;
		struct nb_rgb own = rgb_scale(rgb_mul(rgb_mul(pig, f->ambient), sc->global.ambient_light), att);
		rgb_add_to(&own, rgb_scale(rgb_mul(pig, f->emission), att));
		if (f->diffuse != 0.0 || f->specular != 0.0 || f->phong != 0.0)
			add_lights(t, path, hit->p, n, f, pig, att, hit->obj, &own);
		rgb_add_to(&result, rgb_mul(own, filter));

		filter = rgb_mul(filter, color_through(pc));
		if (f->conserve_energy)
			filter = rgb_mul(filter, nb_rgb_make(fmin(1.0, 1.0 - reflec.r),
							     fmin(1.0, 1.0 - reflec.g),
							     fmin(1.0, 1.0 - reflec.b)));
		trans = fmin(1.0, fabs(grey(filter)));
	}

	*transm = 0.0;
	int tir = 0;
	if (trans > t->adc_bailout && t->quality >= 6) {
		double w = weight * max3(fabs(filter.r), fabs(filter.g), fabs(filter.b));
		struct nb_rgb through;
		double through_t;
		tir = nb_trace_refract(t, path, ref, hit->p, top, raw, w, &through, &through_t);

		struct nb_rgb fade = nb_rgb_make(1, 1, 1);
		if (nb_interiors_has(&path->inside, ref.key) && fabs(ref.in->fade_distance) > NB_EPSILON)
			fade = nb_interior_fade(ref.in, hit->t);
		if (tir && top_f->irid > 0.0)
			through = rgb_mul(through, reflect_irid(sc, top_f, d, top, raw, hit->p));
		if (tir) {
			/* Totally reflected light is not filtered by the surface. */
			rgb_add_to(&result, rgb_mul(fade, through));
		} else {
			rgb_add_to(&result, rgb_mul(rgb_mul(fade, through), filter));
			*transm = grey(fade) * through_t * trans;
		}
	}

	/* After total internal reflection the mirror ray has been traced already; below +Q8
	 * POV-Ray traces no mirror rays. */
	for (int i = 0; i < n_mirrors && !tir && t->quality >= 8; i++) {
		const struct nb_layer_reflection lr = t->layers[base + i];
		struct nb_rgb mirror;
		nb_trace_reflect(t, path, hit->p, lr.normal, raw, lr.weight, &mirror);
		if (lr.finish->irid > 0.0)
			mirror = rgb_mul(mirror, reflect_irid(sc, lr.finish, d, lr.normal, raw, hit->p));
		rgb_add_to(&result, rgb_mul(lr.reflec, mirror));
	}
	t->n_layers = base;
	*col = result;
	rgb_add_to(&sf->col, rgb_scale(leaf_col, leaf->weight));
	sf->transm += leaf->weight * leaf_transm;
}

static void surface_texture(struct surface *sf, const struct nb_texture *tex)
{
	if (tex && nb_texture_is_plain(tex)) {
		const struct nb_texture_leaf leaf = {1.0, tex, sf->at, NULL, 0, sf->ps};
		lighted_texture(&leaf, sf);
	} else {
		nb_texture_leaves_surface(tex, sf->at, sf->ps, lighted_texture, sf);
	}
}

/* One texture of a multi-textured blob, shaded whole and added times its weight (POV-Ray's
 * ComputeTextureColour over Determine_Textures' list; scene/blob.h). */
static void blob_texture(const struct nb_texture *tex, double w, void *user)
{
	struct surface *sf = user;
	struct surface one = *sf;
	one.col = nb_rgb_make(0, 0, 0);
	one.transm = 0.0;
	surface_texture(&one, tex);
	rgb_add_to(&sf->col, rgb_scale(one.col, w));
	sf->transm += w * one.transm;
}

const struct nb_texture *nb_shade_texture(const struct nb_scene *sc, const struct nb_isect *hit,
					  int inside)
{
	const struct nb_object *o = hit->obj;
	/* A blob textured by its components never shows the interior texture (POV-Ray's
	 * Blob::Determine_Textures); a mesh does, before its triangles' own. */
	if (inside && o->interior_texture && !(o->kind == NB_SHAPE_BLOB && o->u.blob.textures))
		return o->interior_texture;
	const struct nb_texture *tex = nb_object_hit_texture(hit);
	return tex ? tex : texture_of(sc, o);
}

int nb_shade_textures3(const struct nb_isect *hit, int inside, const struct nb_texture *tex[3],
		       float w[3])
{
	if (inside && hit->obj->interior_texture)
		return 0;
	return nb_object_hit_textures3(hit, tex, w);
}

void nb_shade_surface(struct nb_tracer *t, const struct nb_path *path, const struct nb_isect *hit,
		      double weight, struct nb_rgb *col, double *transm)
{
	const struct nb_scene *sc = t->scene;

	/* Shading happens on the side the ray arrives from. */
	nb_vec3 n = nb_object_normal(hit);
	const int inside = nb_v3_dot(n, path->ray.d) > 0.0;
	if (inside)
		n = nb_v3_neg(n);

	/* A uv_mapping object's textures are evaluated at (u, v, 0) (POV-Ray's
	 * ComputeTextureColour). */
	const struct nb_texture *tex = nb_shade_texture(sc, hit, inside);
	nb_vec3 at = hit->p;
	if (hit->obj->uv_mapping) {
		double uv[2];
		nb_object_hit_uv(hit, uv);
		at = nb_v3(uv[0], uv[1], 0.0);
	}
	/* POV-Ray's PNormal: the raw normal turned to the ray, before any perturbation. */
	const struct nb_pattern_surface ps = {hit->p, n, path->ray.d, hit_uv, hit};
	struct surface sf = {t, path, hit, n, weight, nb_rgb_make(0, 0, 0), 0.0, at, &ps};
	const struct nb_texture *three[3];
	float w3[3];
	if (hit->obj->kind == NB_SHAPE_BLOB && hit->obj->u.blob.textures) {
		nb_blob_textures(hit->obj, hit->p, tex, t->adc_bailout, blob_texture, &sf);
	} else if (nb_shade_textures3(hit, inside, three, w3)) {
		/* A mesh face with a texture per vertex: each shaded on its own, summed by the
		 * vertex weights; weights below adc_bailout skipped (Trace::ComputeTextureColour). */
		for (int i = 0; i < 3; i++)
			if (!(w3[i] < t->adc_bailout) && three[i])
				blob_texture(three[i], w3[i], &sf);
	} else {
		surface_texture(&sf, tex);
	}
	*col = sf.col;
	*transm = sf.transm;
}
