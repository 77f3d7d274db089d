/* texture.c: patterned textures (texture_map, block lists, average) resolved to the plain
 * textures they blend at a point, as POV-Ray 3.7's ComputeOneTextureColour walks them: each
 * entry is shaded on its own and the shaded colours are blended by weight, so a texture
 * resolves to weighted leaves that shade.c lights one by one. */
#include "texture/texture.h"

#include "pattern/pattern_surface.h"

void nb_finish_init(struct nb_finish *f)
{
	*f = (struct nb_finish){0};
	f->ambient = nb_rgb_make(0.1, 0.1, 0.1);
	f->diffuse = 0.6;
	f->brilliance = 1.0;
	f->phong_size = 40.0;
	f->roughness = 0.05;
	f->reflection_falloff = 1.0;
}

/* ---- patterned textures ---- */

struct walk {
	nb_texture_visit *visit;
	void *user;
	const struct nb_pattern_surface *surface; /* NULL off a surface */
};

static void walk_patterned(const struct walk *w, const struct nb_texture *tex, nb_vec3 p,
			   double weight, const struct nb_texture_parent *parents, int n_parents);

/* One texture under `parents` (innermost first) at its point p: a plain one is visited
 * here, a patterned one walked (most entries are plain: no call for them). */
static inline void walk(const struct walk *w, const struct nb_texture *tex, nb_vec3 p,
			double weight, const struct nb_texture_parent *parents, int n_parents)
{
	if (!tex || weight == 0.0)
		return;
	if (nb_texture_is_plain(tex)) {
		const struct nb_texture_leaf leaf = {weight, tex, p, parents, n_parents, w->surface};
		w->visit(&leaf, w->user);
	} else {
		walk_patterned(w, tex, p, weight, parents, n_parents);
	}
}

/* The entries of a patterned texture are evaluated at its warped point. */
static void walk_patterned(const struct walk *w, const struct nb_texture *tex, nb_vec3 p,
			   double weight, const struct nb_texture_parent *parents, int n_parents)
{
	if (tex->uv) {
		/* uv_mapping: the texture inside, at the hit's (u, v, 0), its normals through
		 * the transforms given to the uv texture (ComputeOneTextureColour's warps). */
		const struct nb_texture_parent up = {tex->pattern, parents};
		nb_vec3 uv = nb_pattern_surface_uv(w->surface, p);
		if (tex->pattern)
			walk(w, tex->uv, uv, weight, &up, n_parents + 1);
		else
			walk(w, tex->uv, uv, weight, parents, n_parents);
		return;
	}
	const struct nb_map *map = tex->map;
	const struct nb_pattern *pat = tex->pattern;
	nb_vec3 q = nb_pattern_warp(pat, p);
	const struct nb_texture_parent here = {pat, parents};
	if (pat->kind == NB_PAT_AVERAGE) {
		float total = 0.0f;
		for (int i = 0; i < map->n; i++)
			total += map->entries[i].value;
		if (total == 0.0f)
			return;
		for (int i = 0; i < map->n; i++)
			walk(w, map->entries[i].texture, q,
			     weight * (double)map->entries[i].value / (double)total, &here,
			     n_parents + 1);
		return;
	}
	struct nb_map_pick k = nb_map_search(map, nb_pattern_wave(pat, nb_pattern_raw_surface(pat, q, w->surface)));
	walk(w, map->entries[k.cur].texture, q, weight * k.w_cur, &here, n_parents + 1);
	if (k.prev != k.cur)
		walk(w, map->entries[k.prev].texture, q, weight * k.w_prev, &here, n_parents + 1);
}

void nb_texture_leaves(const struct nb_texture *tex, nb_vec3 p, nb_texture_visit *visit, void *user)
{
	nb_texture_leaves_surface(tex, p, NULL, visit, user);
}

void nb_texture_leaves_surface(const struct nb_texture *tex, nb_vec3 p,
			       const struct nb_pattern_surface *surface, nb_texture_visit *visit,
			       void *user)
{
	const struct walk w = {visit, user, surface};
	walk(&w, tex, p, 1.0, NULL, 0);
}

/* n through the parents' warps, outermost first. */
static nb_vec3 warp_in(const struct nb_texture_parent *pa, nb_vec3 n)
{
	if (!pa)
		return n;
	return nb_normal_warp(pa->pattern, warp_in(pa->up, n), 0);
}

nb_vec3 nb_texture_layer_normal(const struct nb_texture_leaf *leaf,
				const struct nb_texture *layer, nb_vec3 n)
{
	if (!layer->normal)
		return n;
	/* uv_mapping normals perturb by the normal inside, evaluated at the hit's uv point. */
	const struct nb_normal *nm = layer->normal;
	nb_vec3 at = leaf->p;
	for (int depth = 0; nm->uv && depth < 64; depth++) {
		at = nb_pattern_surface_uv(leaf->surface, at);
		nm = nm->uv;
	}
	n = warp_in(leaf->parents, n);
	n = nb_normal_perturb(nm, n, at);
	/* POV-Ray's Perturb_Normal normalises again after a uv_mapping normal. */
	if (nm != layer->normal)
		n = nb_v3_norm(n);
	if (nm->no_bump_scale)
		n = nb_v3_norm(n);
	for (const struct nb_texture_parent *pa = leaf->parents; pa; pa = pa->up)
		n = nb_normal_unwarp(pa->pattern, n, 0);
	return n;
}

/* ---- shadow rays ---- */

static struct nb_rgb layers_through(const struct nb_texture *tex, nb_vec3 p, int quality)
{
	struct nb_rgb through = nb_rgb_make(1, 1, 1);
	for (const struct nb_texture *layer = tex; layer; layer = layer->next) {
		struct nb_color c = nb_pigment_eval_quality(layer->pigment, p, quality);
		through.r *= c.r * c.f + c.t;
		through.g *= c.g * c.f + c.t;
		through.b *= c.b * c.f + c.t;
	}
	return through;
}

struct through_sum {
	struct nb_rgb sum;
	int quality;
	nb_vec3 raw, dir;
	double power; /* fake caustics' exponent, 0 for none */
};

/* One plain texture's layers with fake caustics. */
static struct nb_rgb leaf_caustics(const struct nb_texture_leaf *leaf, const struct through_sum *ts)
{
	struct nb_rgb through = nb_rgb_make(1, 1, 1);
	for (const struct nb_texture *layer = leaf->tex; layer; layer = layer->next) {
		struct nb_color c = nb_pigment_eval_quality(layer->pigment, leaf->p, ts->quality);
		nb_vec3 n = ts->quality >= 8 ? nb_texture_layer_normal(leaf, layer, ts->raw) : ts->raw;
		double k = 1.0 + pow(fabs(nb_v3_dot(n, ts->dir)), ts->power);
		through.r *= (c.r * c.f + c.t) * k;
		through.g *= (c.g * c.f + c.t) * k;
		through.b *= (c.b * c.f + c.t) * k;
	}
	return through;
}

static void add_through(const struct nb_texture_leaf *leaf, void *user)
{
	struct through_sum *ts = user;
	struct nb_rgb c = ts->power != 0.0 ? leaf_caustics(leaf, ts)
					    : layers_through(leaf->tex, leaf->p, ts->quality);
	ts->sum.r += leaf->weight * c.r;
	ts->sum.g += leaf->weight * c.g;
	ts->sum.b += leaf->weight * c.b;
}

struct nb_rgb nb_texture_through(const struct nb_texture *tex, nb_vec3 p, int quality)
{
	if (!tex || nb_texture_is_plain(tex))
		return layers_through(tex, p, quality);
	struct through_sum ts = {nb_rgb_make(0, 0, 0), quality, {0, 0, 0}, {0, 0, 0}, 0.0};
	nb_texture_leaves(tex, p, add_through, &ts);
	return ts.sum;
}

struct nb_rgb nb_texture_through_caustics(const struct nb_texture *tex, nb_vec3 p, int quality,
					  nb_vec3 raw, nb_vec3 dir, double power)
{
	struct through_sum ts = {nb_rgb_make(0, 0, 0), quality, raw, dir, power};
	if (!tex)
		return layers_through(tex, p, quality);
	nb_texture_leaves(tex, p, add_through, &ts);
	return ts.sum;
}
