/* texture.c: patterned textures (texture_map, block lists, average) resolved to the plain
 * textures they blend at a point, as POV-Ray 3.7's ComputeOneTextureColour walks them: each
 * entry is shaded on its own and the shaded colours are blended by weight, so a texture
 * resolves to weighted leaves that shade.c lights one by one. */
#include "render/pigment.h"

#include <math.h>

struct walk {
	struct nb_texture_leaf *out;
	int max, n;
};

static void add_leaf(struct walk *w, const struct nb_texture *tex, nb_vec3 p, double weight,
		     const struct nb_pattern *const *parents, int n_parents)
{
	if (w->n >= w->max)
		return;
	struct nb_texture_leaf *leaf = &w->out[w->n++];
	leaf->weight = weight;
	leaf->tex = tex;
	leaf->p = p;
	leaf->n_parents = n_parents;
	for (int i = 0; i < n_parents; i++)
		leaf->parents[i] = parents[i];
}

/* `parents` holds the patterned textures above `tex`, outermost first; the entries of a
 * patterned texture are evaluated at its warped point. */
static void walk(struct walk *w, const struct nb_texture *tex, nb_vec3 p, double weight,
		 const struct nb_pattern **parents, int n_parents)
{
	if (!tex || weight == 0.0)
		return;
	const struct nb_map *map = tex->map;
	if (!tex->pattern || !map || map->n <= 0 || n_parents >= NB_TEXTURE_MAX_DEPTH) {
		add_leaf(w, tex, p, weight, parents, n_parents);
		return;
	}
	const struct nb_pattern *pat = tex->pattern;
	nb_vec3 q = nb_pattern_warp(pat, p);
	parents[n_parents] = pat;
	if (pat->kind == NB_PAT_AVERAGE) {
		float total = 0.0f;
		for (int i = 0; i < map->n; i++)
			total += map->entries[i].value;
		if (total == 0.0f)
			return;
		for (int i = 0; i < map->n; i++)
			walk(w, map->entries[i].texture, q,
			     weight * (double)map->entries[i].value / (double)total, parents,
			     n_parents + 1);
		return;
	}
	int i0, i1;
	double w0, w1;
	nb_map_search(map, nb_pattern_wave(pat, nb_pattern_raw(pat, q)), &i0, &i1, &w0, &w1);
	walk(w, map->entries[i1].texture, q, weight * w1, parents, n_parents + 1);
	if (i0 != i1)
		walk(w, map->entries[i0].texture, q, weight * w0, parents, n_parents + 1);
}

int nb_texture_leaves(const struct nb_texture *tex, nb_vec3 p, struct nb_texture_leaf *out,
		      int max)
{
	const struct nb_pattern *parents[NB_TEXTURE_MAX_DEPTH];
	struct walk w = {out, max, 0};
	walk(&w, tex, p, 1.0, parents, 0);
	return w.n;
}

nb_vec3 nb_texture_layer_normal(const struct nb_texture_leaf *leaf,
				const struct nb_texture *layer, nb_vec3 n)
{
	if (!layer->normal)
		return n;
	for (int i = 0; i < leaf->n_parents; i++)
		n = nb_normal_warp(leaf->parents[i], n, 0);
	n = nb_normal_perturb(layer->normal, n, leaf->p);
	if (layer->normal->no_bump_scale)
		n = nb_v3_norm(n);
	for (int i = leaf->n_parents - 1; i >= 0; i--)
		n = nb_normal_unwarp(leaf->parents[i], n, 0);
	return n;
}
