/* media.c: POV-Ray 3.7's participating media integrator (MediaFunction::ComputeMedia and
 * what it calls), as docs/povray-media.md sections 1-3 describe it, quirks included:
 * the controlling medium, lit ranges of spotlights and cylinder lights with the ratio split,
 * methods 1 and 2 with the chi-square stopping rule, method 3 (media_refine.c), left-end
 * attenuation between intervals, and shadow rays that only compute optical depth.
 *
 * Densities are evaluated in batches through nb_medium_coefficients_n (all samples of an
 * interval for methods 1 and 2; method 3's nodes and midpoints, and without jitter its
 * refinement level by level); single points only where jitter makes method 3 recurse. */
#include "render/media.h"
#include "render/media_int.h"
#include "render/fog.h"
#include "render/hash.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nimbus/material.h"
#include "nimbus/phase.h"

static double grey(struct nb_rgb c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }

/* ---- random numbers: a hash of the ray and a running index ---- */


static uint64_t ray_seed(nb_vec3 o, nb_vec3 d, int shadow)
{
	const double c[6] = {o.x, o.y, o.z, d.x, d.y, d.z};
	return nb_hash_doubles(shadow ? 0x5851f42d4c957f2du : 0x9e3779b97f4a7c15u, c, 6);
}

/* A number in [0, 1): POV-Ray draws these from a per-thread table, which no other renderer
 * can follow; nimbus's depend only on the ray and the order of the draws within it. */
double nb_media_random(struct segment *sg)
{
	if (!sg->seeded) {
		/* Made on the first draw: most shadow rays draw none. */
		sg->seed = ray_seed(sg->o, sg->d, sg->shadow);
		sg->seeded = 1;
	}
	return nb_hash_unit(nb_mix64(sg->seed + 0x9e3779b97f4a7c15u * ++sg->counter));
}

/* ---- scratch ---- */

void nb_media_scratch_free(struct nb_media_scratch *s)
{
	if (!s)
		return;
	for (int i = 0; i < s->n_thr; i++)
		free(s->thr[i].v);
	free(s->thr);
	free(s->list[0]);
	free(s->list[1]);
	free(s->atmos);
	free(s->lights);
	free(s->a);
	free(s->b);
	free(s->sa);
	free(s->sb);
	free(s->parts);
	free(s->nodes);
	free(s->rc);
	free(s->rt);
	free(s);
}

static struct nb_media_scratch *scratch_of(struct nb_tracer *t)
{
	if (t->media)
		return t->media;
	const struct nb_scene *sc = t->scene;
	struct nb_media_scratch *s = calloc(1, sizeof *s);
	int n = sc->n_lights > 0 ? sc->n_lights : 1;
	if (s) {
		s->cap_lights = n;
		s->lights = calloc((size_t)n, sizeof *s->lights);
		s->a = calloc((size_t)n, sizeof *s->a);
		s->b = calloc((size_t)n, sizeof *s->b);
		s->sa = calloc((size_t)n, sizeof *s->sa);
		s->sb = calloc((size_t)n, sizeof *s->sb);
		s->parts = calloc((size_t)(2 * n + 1), sizeof *s->parts);
		s->atmos = calloc((size_t)(sc->n_media > 0 ? sc->n_media : 1), sizeof *s->atmos);
	}
	if (!s || !s->lights || !s->a || !s->b || !s->sa || !s->sb || !s->parts || !s->atmos) {
		nb_media_scratch_free(s);
		t->status = NB_ERR_NOMEM;
		return NULL;
	}
	for (int j = 0; j < sc->n_media; j++)
		if (sc->media[j])
			s->atmos[s->n_atmos++] = sc->media[j];
	t->media = s;
	return s;
}

/* The tracer's scratch with room for `need` media in the contained-media list of `level`
 * (grown by doubling, at least 8); NULL when out of memory (t->status says so). */
static struct nb_media_scratch *reserve_list(struct nb_tracer *t, int level, int need)
{
	struct nb_media_scratch *s = scratch_of(t);
	if (!s || need <= s->cap_list[level])
		return s;
	int cap = s->cap_list[level] > 0 ? s->cap_list[level] : 8;
	while (cap < need)
		cap *= 2;
	const struct nb_medium **v = realloc(s->list[level], (size_t)cap * sizeof *v);
	if (!v) {
		t->status = NB_ERR_NOMEM;
		return NULL;
	}
	s->list[level] = v;
	s->cap_list[level] = cap;
	return s;
}

/* POV-Ray's Sample_Threshold list of a medium: variance * X(i+1) / X(max-1) for i below
 * samples max, X the inverse chi-square at the medium's confidence. Made once per tracer and
 * medium. NULL when out of memory. */
static const double *thresholds_of(struct nb_tracer *t, struct nb_media_scratch *s,
				   const struct nb_medium *m)
{
	for (int i = 0; i < s->n_thr; i++)
		if (s->thr[i].m == m)
			return s->thr[i].v;
	const struct nb_media_sampling *sp = &m->sampling;
	int n = sp->samples_max > 1 ? sp->samples_max : 1;
	double *v = malloc((size_t)n * sizeof *v);
	struct thresholds *grown = realloc(s->thr, (size_t)(s->n_thr + 1) * sizeof *grown);
	if (!v || !grown) {
		free(v);
		if (grown)
			s->thr = grown;
		t->status = NB_ERR_NOMEM;
		return NULL;
	}
	s->thr = grown;
	if (sp->samples_max > 1) {
		double x = nb_media_chi2_inverse(sp->samples_max - 1, sp->confidence);
		double scale = x > 0.0 ? sp->variance / x : sp->variance * NB_EPSILON;
		for (int i = 0; i < n; i++)
			v[i] = scale * nb_media_chi2_inverse(i + 1, sp->confidence);
	} else {
		v[0] = 0.0;
	}
	s->thr[s->n_thr].m = m;
	s->thr[s->n_thr].v = v;
	s->n_thr++;
	return v;
}

/* ---- coefficients and samples ---- */

static int has_rgb(const float *c) { return c[0] != 0.0f || c[1] != 0.0f || c[2] != 0.0f; }

static int medium_extinguishes(const struct nb_medium *m)
{
	return has_rgb(m->absorption) || has_rgb(m->scattering);
}

static int medium_matters(const struct nb_medium *m, int shadow)
{
	if (shadow)
		return has_rgb(m->absorption) || (m->extinction != 0.0 && has_rgb(m->scattering));
	return medium_extinguishes(m) || has_rgb(m->emission);
}

/* Sums the coefficients of every medium at the batch's first n points: em, ss and st on eye
 * segments, st alone on shadow rays. */
static void coefficients(struct segment *sg, size_t n)
{
	struct batch *b = sg->b;
	int first = 1;
	for (int i = 0; i < sg->n_media; i++) {
		const struct nb_medium *m = sg->media[i];
		if (!medium_matters(m, sg->shadow))
			continue;
		struct nb_medium_coeffs out = {NULL, NULL, NULL, NULL};
		if (first) {
			out.sigma_t = b->st;
			if (!sg->shadow) {
				out.emission = b->em;
				out.sigma_s = b->ss;
			}
		} else {
			out.sigma_t = b->tst;
			if (!sg->shadow) {
				out.emission = b->tem;
				out.sigma_s = b->tss;
			}
		}
		nb_medium_coefficients_n(m, n, b->x, b->y, b->z, &out);
		if (first) {
			first = 0;
			continue;
		}
		for (size_t k = 0; k < 3 * n; k++)
			b->st[k] += b->tst[k];
		if (!sg->shadow) {
			for (size_t k = 0; k < 3 * n; k++) {
				b->em[k] += b->tem[k];
				b->ss[k] += b->tss[k];
			}
		}
	}
	if (first) {
		memset(b->st, 0, 3 * n * sizeof b->st[0]);
		memset(b->em, 0, 3 * n * sizeof b->em[0]);
		memset(b->ss, 0, 3 * n * sizeof b->ss[0]);
	}
}

/* POV-Ray's phase value averaged over every medium of the segment, scattering or not
 * (docs/povray-media.md 2.3, several media). */
static double phase_average(const struct segment *sg, double mu)
{
	if (sg->isotropic)
		return 1.0;
	double k = 0.0;
	for (int i = 0; i < sg->n_media; i++)
		k += nb_phase_pov(&sg->media[i]->phase, mu);
	return k / sg->n_media;
}

/* Point, spot and parallel lights that are not area lights: simple_light handles them. */
static int light_simple(const struct nb_light *l)
{
	return (l->kind == NB_LIGHT_POINT || l->kind == NB_LIGHT_SPOT || nb_light_is_parallel(l)) &&
	       l->kind != NB_LIGHT_CYLINDER && !l->area;
}

/* nb_light_ray and nb_light_attenuation for plain point and spot lights, with the light's
 * axis and cosines from nb_scene_prepare: the media hot path calls this for every sample
 * and light. */
static double simple_light(const struct nb_light *l, nb_vec3 p, nb_vec3 *dir, double *depth)
{
	nb_vec3 to = nb_v3_sub(l->location, p);
	*depth = nb_v3_len(to);
	if (!(*depth > 0.0))
		return -1.0;
	*dir = nb_v3_scale(to, 1.0 / *depth);
	double att = 1.0;
	if (nb_light_is_parallel(l)) {
		/* Rays along the axis, ending at the plane through the light; a parallel spot's
		 * cone never dims it (nb_light_ray_offset, nb_light_attenuation). */
		nb_vec3 back = nb_v3_neg(l->axis);
		*depth *= nb_v3_dot(back, *dir);
		*dir = back;
	} else if (l->kind == NB_LIGHT_SPOT) {
		double cs = -nb_v3_dot(*dir, l->axis);
		if (cs <= 0.0)
			return 0.0;
		att = l->tightness == 0.0 ? 1.0 : l->tightness == 1.0 ? cs : pow(cs, l->tightness);
		if (l->cos_radius > 0.0 && cs < l->cos_radius)
			att *= nb_light_smooth(l->cos_falloff, l->cos_radius, cs);
	}
	if (att > 0.0 && l->fade_power > 0.0) {
		if (fabs(l->fade_distance) >= NB_EPSILON)
			att *= 2.0 / (1.0 + pow(*depth / l->fade_distance, l->fade_power));
		else
			att *= pow(*depth, -l->fade_power);
	}
	return att;
}

/* Light l arriving at p: colour x attenuation x visibility (docs/povray-media.md 3), with the unit
 * direction towards the light. Returns 0 when nothing arrives. */
static int light_at(struct segment *sg, const struct nb_light *l, nb_vec3 p, struct nb_rgb *lc,
		    nb_vec3 *dir)
{
	struct nb_tracer *t = sg->t;
	double depth, att;
	if (light_simple(l)) {
		att = simple_light(l, p, dir, &depth);
		if (att < 0.0)
			return 0;
	} else {
		if (!nb_light_ray(l, p, dir, &depth))
			return 0;
		/* area_illumination makes POV-Ray skip the attenuation here (POV-Ray issue
		 * #225). */
		int full = l->area && l->area_illumination && t->quality >= 5;
		att = full ? 1.0 : nb_light_attenuation(l, *dir, depth);
	}
	*lc = nb_rgb_make(l->color.r * att, l->color.g * att, l->color.b * att);
	if (fabs(lc->r) < NB_EPSILON && fabs(lc->g) < NB_EPSILON && fabs(lc->b) < NB_EPSILON)
		return 0;
	if ((!l->shadowless || l->projected_through) && t->quality >= 4)
		nb_light_shadow(t, sg->eye, l, p, *dir, depth, lc);
	return !(fabs(lc->r) < NB_EPSILON && fabs(lc->g) < NB_EPSILON && fabs(lc->b) < NB_EPSILON);
}

/* The samples of an interval (media_int.h). */
void nb_media_sample(struct segment *sg, int n, const double *u, double *c, double *tau)
{
	struct batch *b = sg->b;
	for (int i = 0; i < n; i++) {
		double dist = sg->s0 + u[i] * sg->ds;
		b->x[i] = sg->o.x + dist * sg->d.x;
		b->y[i] = sg->o.y + dist * sg->d.y;
		b->z[i] = sg->o.z + dist * sg->d.z;
	}
	coefficients(sg, (size_t)n);
	const double ds = sg->ds;
	for (int i = 0; i < n; i++) {
		const float *st = &b->st[3 * i];
		tau[3 * i] = st[0] * ds;
		tau[3 * i + 1] = st[1] * ds;
		tau[3 * i + 2] = st[2] * ds;
		if (sg->shadow) {
			c[3 * i] = c[3 * i + 1] = c[3 * i + 2] = 0.0;
			continue;
		}
		const float *ss = &b->ss[3 * i];
		double r = b->em[3 * i], g = b->em[3 * i + 1], bl = b->em[3 * i + 2];
		/* A point without scattering needs no light: the shadow rays would add 0. */
		if (sg->lit && sg->use_scattering && has_rgb(ss)) {
			double dist = sg->s0 + u[i] * ds;
			nb_vec3 p = nb_v3(b->x[i], b->y[i], b->z[i]);
			/* The shadow rays below use the next level's batch, not this one. */
			const double sr = ss[0], sgr = ss[1], sb = ss[2];
			for (int l = 0; l < sg->n_lights; l++) {
				if (!(dist >= sg->s->a[l] && dist <= sg->s->b[l]))
					continue;
				struct nb_rgb lc;
				nb_vec3 dir;
				if (!light_at(sg, sg->s->lights[l], p, &lc, &dir))
					continue;
				double k = phase_average(sg, nb_v3_dot(dir, sg->d));
				r += k * sr * lc.r;
				g += k * sgr * lc.g;
				bl += k * sb * lc.b;
			}
		}
		c[3 * i] = r * ds;
		c[3 * i + 1] = g * ds;
		c[3 * i + 2] = bl * ds;
	}
}

/* ---- methods 1 and 2 (docs/povray-media.md 1.7) ---- */


static void add_regular(struct interval_sum *is, const double *c, const double *tau, double u)
{
	for (int ch = 0; ch < 3; ch++) {
		/* The attenuation inside the interval assumes sigma_t constant from its start. */
		double v = tau[ch] != 0.0 ? c[ch] * exp(-tau[ch] * u) : c[ch];
		is->te[ch] += v;
		is->te2[ch] += v * v;
		is->od[ch] += tau[ch];
	}
	is->samples++;
}

static void sample_regular(struct segment *sg, struct interval_sum *is)
{
	const struct nb_media_sampling *sp = &sg->ctl->sampling;
	struct batch *b = sg->b;
	const int n = sp->samples_min > 0 ? sp->samples_min : 1;
	const int method2 = sp->method == 2;
	for (int j0 = 0; j0 < n; j0 += BATCH) {
		int m = n - j0 < BATCH ? n - j0 : BATCH;
		for (int k = 0; k < m; k++) {
			int j = j0 + k;
			b->u[k] = method2 ? (j + 0.5) / n + (sp->jitter != 0.0 ? nb_media_random(sg) * sp->jitter / n : 0.0)
					  : nb_media_random(sg);
		}
		nb_media_sample(sg, m, b->u, b->c, b->tau);
		for (int k = 0; k < m; k++)
			add_regular(is, &b->c[3 * k], &b->tau[3 * k], b->u[k]);
	}
	if (sg->shadow || sp->samples_max <= n)
		return;
	/* Extra samples while the variance of the mean is above the confidence threshold. */
	const double *thr = thresholds_of(sg->t, sg->s, sg->ctl);
	if (!thr)
		return;
	for (;;) {
		double inv = 1.0 / is->samples, near = thr[is->samples - 1];
		int small = 1;
		for (int ch = 0; ch < 3; ch++) {
			double va = (is->te2[ch] * inv - (is->te[ch] * inv) * (is->te[ch] * inv)) * inv;
			if (!(fabs(va) < near))
				small = 0;
		}
		if (small)
			break;
		double u = nb_media_random(sg), c[3], tau[3];
		nb_media_sample(sg, 1, &u, c, tau);
		add_regular(is, c, tau, u);
		if (is->samples > sp->samples_max)
			break;
	}
}

/* ---- lit ranges (docs/povray-media.md 1.5) ---- */

/* Roots of qa t^2 + 2 qb t + qc = 0 in increasing order, when the discriminant exceeds
 * NB_EPSILON. */
static int roots(double qa, double qb, double qc, double *lo, double *hi, double *disc)
{
	*disc = qb * qb - qa * qc;
	if (!(*disc > NB_EPSILON))
		return 0;
	double r = sqrt(*disc), t1 = (-qb + r) / qa, t2 = (-qb - r) / qa;
	*lo = fmin(t1, t2);
	*hi = fmax(t1, t2);
	return 1;
}

/* The part of the ray inside a spotlight's cone of half-angle falloff (the forward nappe,
 * apex at the light), open ends at MAX_DISTANCE, as POV-Ray's ComputeSpotLightInterval
 * decides it (case by case, including its tangent and degenerate cases). */
static int spot_range(const struct nb_light *l, nb_vec3 o, nb_vec3 d, double *t1, double *t2)
{
	const nb_vec3 axis = l->axis, v = nb_v3_sub(o, l->location);
	const double cf = l->cos_falloff;
	const double k1 = nb_v3_dot(d, axis), k2 = nb_v3_dot(v, axis), len = nb_v3_len(v);
	const int origin_inside = len > NB_EPSILON && k2 / len >= cf;
	if (k1 <= 0.0 && k2 < 0.0)
		return 0;
	/* |v + t d|^2 cos^2 = ((v + t d) . axis)^2, divided by cos^2. */
	const double m = 1.0 / (cf * cf);
	const double qa = 1.0 - k1 * k1 * m, qb = nb_v3_dot(v, d) - k1 * k2 * m;
	const double qc = nb_v3_dot(v, v) - k2 * k2 * m;
	if (qa == 0.0) {
		if (!origin_inside)
			return 0;
		*t1 = 0.0;
		*t2 = -qc / qb;
		return 1;
	}
	double lo, hi, disc;
	if (roots(qa, qb, qc, &lo, &hi, &disc)) {
		/* Heights of the two crossings along the axis: <= 0 is the backward nappe. */
		double h1 = k2 + lo * k1, h2 = k2 + hi * k1;
		if (h1 <= 0.0 && h2 <= 0.0)
			return 0;
		if (h1 <= 0.0) {
			if (origin_inside) {
				hi = hi > 0.0 ? hi : MAX_DISTANCE;
				lo = 0.0;
			} else {
				lo = hi;
				hi = MAX_DISTANCE;
			}
		} else if (h2 <= 0.0) {
			if (origin_inside) {
				hi = lo;
				lo = 0.0;
			} else {
				hi = MAX_DISTANCE;
			}
		}
		*t1 = lo;
		*t2 = hi;
		return 1;
	}
	if (disc > -NB_EPSILON) {
		double t0 = -qb / qa;
		*t1 = origin_inside ? 0.0 : t0;
		*t2 = origin_inside ? t0 : MAX_DISTANCE;
		return 1;
	}
	return 0;
}

/* The part of the ray inside a cylinder light's beam (radius falloff around the axis, in
 * front of the light), as POV-Ray's ComputeCylinderLightInterval decides it: a crossing
 * behind the light moves the start to 0 (not to the light's plane). */
static int cylinder_range(const struct nb_light *l, nb_vec3 o, nb_vec3 d, double *t1,
			  double *t2)
{
	const nb_vec3 axis = l->axis, v = nb_v3_sub(o, l->location);
	const double k1 = nb_v3_dot(d, axis), k2 = nb_v3_dot(v, axis);
	if (k1 <= 0.0 && k2 < 0.0)
		return 0;
	const double qa = 1.0 - k1 * k1;
	if (qa == 0.0)
		return 0;
	const double qb = nb_v3_dot(v, d) - k1 * k2;
	const double qc = nb_v3_dot(v, v) - k2 * k2 - l->falloff * l->falloff;
	double lo, hi, disc;
	if (!roots(qa, qb, qc, &lo, &hi, &disc))
		return 0;
	double h1 = k2 + lo * k1, h2 = k2 + hi * k1;
	if (h1 <= 0.0 && h2 <= 0.0)
		return 0;
	if (h1 <= 0.0)
		lo = 0.0;
	else if (h2 <= 0.0)
		hi = (MAX_DISTANCE - k2) / k1;
	*t1 = lo;
	*t2 = hi;
	return 1;
}

static int cmp_double(const void *pa, const void *pb)
{
	double a = *(const double *)pa, b = *(const double *)pb;
	return (a > b) - (a < b);
}

/* Collects the lights that light this eye segment and their ranges, and merges them into
 * lit and unlit parts of [0, depth]. Returns the number of parts. */
static int lit_parts(struct segment *sg, double depth)
{
	struct nb_media_scratch *s = sg->s;
	const struct nb_scene *sc = sg->t->scene;
	int n = 0;
	for (int i = 0; i < sc->n_lights && n < s->cap_lights; i++) {
		const struct nb_light *l = sc->lights[i];
		/* Shadowless lights are POV-Ray's fill lights, which light no media. */
		if (!l->media_interaction || l->shadowless)
			continue;
		double t1 = 0.0, t2 = depth;
		int insert;
		if (l->kind == NB_LIGHT_SPOT)
			insert = spot_range(l, sg->o, sg->d, &t1, &t2) && t1 < depth &&
				 t2 > NB_SMALL_TOLERANCE;
		else if (l->kind == NB_LIGHT_CYLINDER)
			insert = cylinder_range(l, sg->o, sg->d, &t1, &t2) && t1 < depth &&
				 t2 > NB_SMALL_TOLERANCE;
		else
			insert = 1; /* point, parallel and area lights light the whole segment */
		if (!insert)
			continue;
		s->lights[n] = l;
		s->a[n] = s->sa[n] = fmax(t1, 0.0);
		s->b[n] = s->sb[n] = fmin(t2, depth);
		n++;
	}
	sg->n_lights = n;
	struct part *p = s->parts;
	if (n == 0) {
		p[0] = (struct part){0.0, depth, 0};
		return 1;
	}
	qsort(s->sa, (size_t)n, sizeof s->sa[0], cmp_double);
	qsort(s->sb, (size_t)n, sizeof s->sb[0], cmp_double);
	int np = 0;
	if (s->sa[0] > 0.0)
		p[np++] = (struct part){0.0, s->sa[0], 0};
	p[np++] = (struct part){s->sa[0], s->sb[0], 1};
	for (int i = 1; i < n; i++) {
		if (s->sa[i] > p[np - 1].s1) {
			p[np] = (struct part){p[np - 1].s1, s->sa[i], 0};
			np++;
			p[np++] = (struct part){s->sa[i], s->sb[i], 1};
		} else if (s->sb[i] > p[np - 1].s1) {
			p[np - 1].s1 = s->sb[i];
		}
	}
	if (p[np - 1].s1 < depth) {
		p[np] = (struct part){p[np - 1].s1, depth, 0};
		np++;
	}
	return np;
}

/* ---- the segment ---- */

/* Integrates the segment [0, depth] of the unit ray o + t d through media[0..n-1]: te, the
 * light it adds, and od, its optical depth (docs/povray-media.md 1.4-1.10). */
static void integrate(struct nb_tracer *t, const struct nb_path *eye, nb_vec3 o, nb_vec3 d,
		      const struct nb_medium *const *media, int n, double depth, int shadow,
		      double te[3], double od[3])
{
	te[0] = te[1] = te[2] = od[0] = od[1] = od[2] = 0.0;
	if (n <= 0 || !(depth > 0.0))
		return;
	struct nb_media_scratch *s = scratch_of(t);
	if (!s)
		return;
	struct segment sg;
	memset(&sg, 0, sizeof sg);
	sg.t = t;
	sg.eye = eye;
	sg.o = o;
	sg.d = d;
	sg.media = media;
	sg.n_media = n;
	sg.shadow = shadow;
	sg.s = s;
	sg.b = &s->level[shadow ? 1 : 0];
	if (sg.b->busy)
		return; /* cannot happen (see struct batch); never clobber a live batch */

	int use_extinction = 0, use_emission = 0, all_constant = 1;
	sg.ctl = media[0];
	sg.aa_threshold = HUGE_VAL;
	sg.isotropic = 1;
	for (int i = 0; i < n; i++) {
		const struct nb_medium *m = media[i];
		if (m->sampling.intervals > sg.ctl->sampling.intervals)
			sg.ctl = m;
		if (m->sampling.aa_threshold < sg.aa_threshold)
			sg.aa_threshold = m->sampling.aa_threshold;
		use_extinction |= medium_extinguishes(m);
		use_emission |= has_rgb(m->emission);
		sg.use_scattering |= has_rgb(m->scattering);
		all_constant &= m->constant_density || m->n_densities == 0;
		if (m->phase.kind != NB_PHASE_ISOTROPIC)
			sg.isotropic = 0;
	}
	if (shadow && !use_extinction)
		return;
	/* Nothing to add and nothing to dim: the result would be col * 1 + 0. */
	if (!use_extinction && !use_emission)
		return;

	sg.b->busy = 1;
	if (shadow && all_constant) {
		/* POV-Ray's shadow rays through constant media take one sample per interval: the
		 * sum is sigma_t times the length, wherever the samples fall. */
		sg.s0 = 0.0;
		sg.ds = depth;
		double u = 0.5, c[3], tau[3];
		nb_media_sample(&sg, 1, &u, c, tau);
		for (int ch = 0; ch < 3; ch++)
			od[ch] = tau[ch];
		sg.b->busy = 0;
		return;
	}

	int np;
	struct part whole = {0.0, depth, 0};
	const struct part *parts;
	if (shadow) {
		np = 1;
		parts = &whole;
	} else {
		np = lit_parts(&sg, depth);
		parts = s->parts;
	}

	const struct nb_media_sampling *sp = &sg.ctl->sampling;
	const int intervals = sp->intervals > np ? sp->intervals : np;
	double sum_w = 0.0;
	for (int i = 0; i < np; i++)
		sum_w += parts[i].lit ? sp->ratio : 1.0 - sp->ratio;
	int remaining = intervals;
	double acc_od[3] = {0, 0, 0};
	for (int i = 0; i < np; i++) {
		int k;
		if (np == 1)
			k = !parts[0].lit && sg.ctl->n_densities == 0 ? 1 : intervals;
		else {
			double w = parts[i].lit ? sp->ratio : 1.0 - sp->ratio;
			k = (int)(w / sum_w * intervals) + 1;
			int cap = remaining - np + i + 1;
			if (k > cap)
				k = cap;
			remaining -= k;
		}
		if (k < 1)
			continue;
		const double delta = (parts[i].s1 - parts[i].s0) / k;
		for (int j = 0; j < k; j++) {
			struct interval_sum is;
			memset(&is, 0, sizeof is);
			sg.s0 = parts[i].s0 + delta * j;
			sg.ds = delta;
			sg.lit = parts[i].lit;
			if (sp->method == 3)
				nb_media_adaptive(&sg, &is);
			else
				sample_regular(&sg, &is);
			if (is.samples <= 0)
				continue;
			const double inv = 1.0 / is.samples;
			if (!shadow) {
				/* Left end point attenuation: only the intervals before this
				 * one. */
				double kk[3];
				nb_media_dim(acc_od, 1.0, kk);
				for (int ch = 0; ch < 3; ch++)
					te[ch] += is.te[ch] * inv * kk[ch];
			}
			for (int ch = 0; ch < 3; ch++)
				acc_od[ch] += is.od[ch] * inv;
		}
	}
	for (int ch = 0; ch < 3; ch++)
		od[ch] = acc_od[ch];
	sg.b->busy = 0;
}

/* ---- the tracer's entry points ---- */

static int all_hollow(const struct nb_interiors *in)
{
	for (int i = 0; i < in->n; i++)
		if (!in->v[i].hollow)
			return 0;
	return 1;
}

/* The contained media of the interiors in `in`, in the order entered, each interior's media
 * in the order written, into the scratch's list for `level` (0: eye segments, 1: shadow
 * rays), grown first when it is too short. Returns their number (0 also when out of memory,
 * which sets t->status) and the list in *out. */
static inline int contained_media(struct nb_tracer *t, const struct nb_interiors *in, int level,
				  const struct nb_medium *const **out)
{
	int need = 0;
	for (int i = 0; i < in->n; i++)
		need += in->v[i].in->n_media;
	if (need == 0)
		return 0;
	struct nb_media_scratch *s = t->media;
	if ((!s || need > s->cap_list[level]) && !(s = reserve_list(t, level, need)))
		return 0;
	const struct nb_medium **list = s->list[level];
	int n = 0;
	for (int i = 0; i < in->n; i++) {
		const struct nb_interior *it = in->v[i].in;
		for (int j = 0; j < it->n_media; j++)
			if (it->media[j])
				list[n++] = it->media[j];
	}
	*out = list;
	return n;
}

static void apply_eye(struct nb_tracer *t, const struct nb_path *path,
		      const struct nb_medium *const *list, int n, double depth, struct nb_rgb *col,
		      double *transm)
{
	double te[3], od[3];
	integrate(t, path, path->ray.o, path->ray.d, list, n, depth, 0, te, od);
	double f[3];
	nb_media_dim(od, 1.0, f);
	struct nb_rgb k = nb_rgb_make(f[0], f[1], f[2]);
	*col = nb_rgb_make(col->r * k.r + te[0], col->g * k.g + te[1], col->b * k.b + te[2]);
	*transm *= grey(k);
}

void nb_media_eye(struct nb_tracer *t, const struct nb_path *path, int found, double depth,
		  struct nb_rgb *col, double *transm)
{
	if (t->quality < 9 || !all_hollow(&path->inside))
		return;
	const struct nb_medium *const *list = NULL;
	int n;
	/* Contained media belong to the surface that ends the segment (POV-Ray computes them
	 * with the texture colour); a ray that leaves the scene gets none. */
	if (found && path->inside.n > 0 && (n = contained_media(t, &path->inside, 0, &list)) > 0)
		apply_eye(t, path, list, n, depth, col, transm);
	struct nb_media_scratch *s;
	if (t->scene->n_media > 0 && (s = scratch_of(t)) && s->n_atmos > 0)
		apply_eye(t, path, s->atmos, s->n_atmos, found ? depth : NB_BOUND_HUGE, col, transm);
}

/* Whether the atmosphere's densities are all constant, and then its sigma_t (shadow rays
 * through it need nothing else: one sample per interval, docs/povray-media.md 1.10). */
static void atmosphere_prepare(struct nb_media_scratch *s)
{
	s->atmos_known = 1;
	s->atmos_constant = 1;
	s->atmos_sigma_t[0] = s->atmos_sigma_t[1] = s->atmos_sigma_t[2] = 0.0;
	for (int i = 0; i < s->n_atmos; i++) {
		const struct nb_medium *m = s->atmos[i];
		if (!(m->constant_density || m->n_densities == 0)) {
			s->atmos_constant = 0;
			return;
		}
		if (!medium_matters(m, 1))
			continue;
		double x = 0.0, y = 0.0, z = 0.0;
		float st[3];
		struct nb_medium_coeffs out = {NULL, NULL, NULL, st};
		nb_medium_coefficients_n(m, 1, &x, &y, &z, &out);
		for (int ch = 0; ch < 3; ch++)
			s->atmos_sigma_t[ch] += st[ch];
	}
}

void nb_media_shadow(struct nb_tracer *t, const struct nb_ray *ray, const struct nb_interiors *inside,
		     double depth, int contained, int atmospheric, struct nb_rgb *light)
{
	if (t->quality < 9)
		return;
	if (light->r < NB_EPSILON && light->g < NB_EPSILON && light->b < NB_EPSILON)
		return;
	const int hollow = all_hollow(inside);
	const struct nb_medium *const *list = NULL;
	double te[3], od[3];
	for (int pass = 0; pass < 2; pass++) {
		int n = 0;
		if (pass == 0 && contained && hollow && inside->n > 0)
			n = contained_media(t, inside, 1, &list);
		else if (pass == 1 && (atmospheric > 1 || (atmospheric && hollow)) && t->scene->n_media > 0) {
			struct nb_media_scratch *s = scratch_of(t);
			if (!s)
				return;
			if (!s->atmos_known)
				atmosphere_prepare(s);
			if (s->atmos_constant) {
				double f[3];
				nb_media_dim(s->atmos_sigma_t, depth, f);
				*light = nb_rgb_make(light->r * f[0], light->g * f[1], light->b * f[2]);
				continue;
			}
			list = s->atmos;
			n = s->n_atmos;
		}
		if (n <= 0)
			continue;
		integrate(t, NULL, ray->o, ray->d, list, n, depth, 1, te, od);
		double f[3];
		nb_media_dim(od, 1.0, f);
		*light = nb_rgb_make(light->r * f[0], light->g * f[1], light->b * f[2]);
	}
	if (atmospheric) /* then the fogs, as ComputeShadowMedia (povscenes: fog.h) */
		nb_fog_shadow(t, inside, ray, depth, light);
}
