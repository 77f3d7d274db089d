/* pigment.c: pigment evaluation as POV-Ray 3.7's Compute_Pigment does it: solid colours,
 * pattern pigments looked up in their colour map, pigment map, block list or `average`, the
 * default maps, image maps, and what textures let through on shadow rays. */
#include "render/pigment.h"

#include <math.h>

#include "math/transform.h"

/* POV-Ray nudges checker coordinates by this much so that points computed on a block's
 * face (x = 1 - 1e-16, say) land in the block the face belongs to. Measured: -1.1e-10 falls
 * in the lower block, -0.9e-10 in the upper one. */
#define CHECKER_NUDGE 1.0e-10

int nb_pigment_checker(nb_vec3 p)
{
	double sum = floor(p.x + CHECKER_NUDGE) + floor(p.y + CHECKER_NUDGE) +
		     floor(p.z + CHECKER_NUDGE);
	/* The sum is an integer-valued double; its parity is what matters, so take the
	 * remainder in floating point to avoid overflowing an int far from the origin. */
	return fabs(fmod(sum, 2.0)) == 1.0;
}

/* ---- default maps (measured with povray: `function { pigment { P } }` against
 * `function { pattern { P } }` at 60 points per pattern) ---- */

#define ENTRY(v, r, g, b) {.value = (v), .color = {(r), (g), (b), 0, 0}}

static struct nb_map_entry grey_entries[] = { ENTRY(0, 0, 0, 0), ENTRY(1, 1, 1, 1) };
/* Hard steps: white below 0.4, green to 0.6, blue to 0.8, red above. */
static struct nb_map_entry bozo_entries[] = {
	ENTRY(0.4f, 1, 1, 1), ENTRY(0.4f, 0, 1, 0), ENTRY(0.6f, 0, 1, 0),
	ENTRY(0.6f, 0, 0, 1), ENTRY(0.8f, 0, 0, 1), ENTRY(0.8f, 1, 0, 0)
};
static struct nb_map_entry wood_entries[] = {
	ENTRY(0.6f, 0.666f, 0.312f, 0.2f), ENTRY(0.6f, 0.4f, 0.1333f, 0.066f)
};
static struct nb_map_entry marble_entries[] = {
	ENTRY(0.0f, 0.9f, 0.8f, 0.8f), ENTRY(0.9f, 0.9f, 0.08f, 0.08f), ENTRY(0.9f, 0, 0, 0)
};
static struct nb_map_entry agate_entries[] = {
	ENTRY(0.0f, 1.0f, 1.0f, 1.0f), ENTRY(0.5f, 0.95f, 0.75f, 0.5f),
	ENTRY(0.5f, 0.9f, 0.7f, 0.5f), ENTRY(0.6f, 0.9f, 0.7f, 0.4f),
	ENTRY(0.6f, 1.0f, 0.7f, 0.4f), ENTRY(1.0f, 0.6f, 0.3f, 0.0f)
};
static struct nb_map_entry radial_entries[] = {
	ENTRY(0.0f, 0, 1, 1), ENTRY(0.333f, 1, 1, 0), ENTRY(0.666f, 1, 0, 1), ENTRY(1.0f, 0, 1, 1)
};
static struct nb_map_entry mandel_entries[] = {
	ENTRY(0.001f, 0, 0, 0), ENTRY(0.001f, 0, 1, 1), ENTRY(0.012f, 1, 1, 0),
	ENTRY(0.015f, 1, 0, 1), ENTRY(0.1f, 0, 1, 1)
};
static struct nb_map_entry checker_entries[] = { ENTRY(0, 0, 0, 1), ENTRY(1, 0, 1, 0) };
static struct nb_map_entry hexagon_entries[] = {
	ENTRY(0, 0, 0, 1), ENTRY(1, 0, 1, 0), ENTRY(2, 1, 0, 0)
};
/* Mortar (0) grey, bricks (1) brick red. */
static struct nb_map_entry brick_entries[] = {
	ENTRY(0, 0.5f, 0.5f, 0.5f), ENTRY(1, 0.6f, 0.15f, 0.15f)
};

#define MAP(entries, list) {NB_MAP_COLOR, (int)(sizeof entries / sizeof entries[0]), entries, list}

static const struct nb_map grey_map = MAP(grey_entries, 0);
static const struct nb_map bozo_map = MAP(bozo_entries, 0);
static const struct nb_map wood_map = MAP(wood_entries, 0);
static const struct nb_map marble_map = MAP(marble_entries, 0);
static const struct nb_map agate_map = MAP(agate_entries, 0);
static const struct nb_map radial_map = MAP(radial_entries, 0);
static const struct nb_map mandel_map = MAP(mandel_entries, 0);
static const struct nb_map checker_map = MAP(checker_entries, 1);
static const struct nb_map hexagon_map = MAP(hexagon_entries, 1);
static const struct nb_map brick_map = MAP(brick_entries, 1);

const struct nb_map *nb_pigment_default_map(enum nb_pattern_kind kind)
{
	switch (kind) {
	case NB_PAT_BOZO: return &bozo_map;
	case NB_PAT_WOOD: return &wood_map;
	case NB_PAT_MARBLE: return &marble_map;
	case NB_PAT_AGATE: return &agate_map;
	case NB_PAT_RADIAL: return &radial_map;
	case NB_PAT_MANDEL: return &mandel_map;
	case NB_PAT_CHECKER: return &checker_map;
	case NB_PAT_HEXAGON: return &hexagon_map;
	case NB_PAT_BRICK: return &brick_map;
	default: return &grey_map;
	}
}

/* ---- maps ---- */

void nb_map_search(const struct nb_map *map, double value, int *prev, int *cur, double *w_prev,
		   double *w_cur)
{
	const int last = map->n - 1;
	*w_prev = 0.0;
	*w_cur = 1.0;
	if (map->is_list) {
		double k = floor(value);
		int i = k <= 0.0 ? 0 : k >= (double)last ? last : (int)k;
		*prev = *cur = i;
		return;
	}
	if (value >= (double)map->entries[last].value) {
		*prev = *cur = last;
		return;
	}
	int i = 0;
	while (value > (double)map->entries[i].value)
		i++;
	*cur = i;
	*prev = i > 0 ? i - 1 : 0;
	if (*prev != *cur) {
		double a = map->entries[*prev].value, b = map->entries[*cur].value;
		*w_cur = (value - a) / (b - a);
		*w_prev = 1.0 - *w_cur;
	}
}

static struct nb_color color_blend(struct nb_color a, double wa, struct nb_color b, double wb)
{
	return (struct nb_color){a.r * wa + b.r * wb, a.g * wa + b.g * wb, a.b * wa + b.b * wb,
				 a.f * wa + b.f * wb, a.t * wa + b.t * wb};
}

static struct nb_color eval_at(const struct nb_pigment *pg, nb_vec3 world, int quick);

/* Entry i of a colour or pigment map; pigment entries are evaluated at the parent's warped
 * point q. */
static struct nb_color entry_color(const struct nb_map *map, int i, nb_vec3 q, int quick)
{
	const struct nb_map_entry *e = &map->entries[i];
	if (map->kind == NB_MAP_PIGMENT)
		return e->pigment ? eval_at(e->pigment, q, quick) : (struct nb_color){0, 0, 0, 0, 0};
	return e->color;
}

/* `average`: the entries weighted by their values (POV-Ray sums the weights in single
 * precision). */
static struct nb_color average(const struct nb_map *map, nb_vec3 q, int quick)
{
	struct nb_color sum = {0, 0, 0, 0, 0};
	float total = 0.0f;
	for (int i = 0; i < map->n; i++) {
		double w = map->entries[i].value;
		sum = color_blend(sum, 1.0, entry_color(map, i, q, quick), w);
		total += map->entries[i].value;
	}
	if (total == 0.0f)
		return sum;
	return color_blend(sum, 1.0 / (double)total, sum, 0.0);
}

static struct nb_color eval_pattern(const struct nb_pigment *pg, nb_vec3 world, int quick)
{
	const struct nb_pattern *pat = &pg->pattern;
	const struct nb_map *map = pg->map ? pg->map : nb_pigment_default_map(pat->kind);
	nb_vec3 q = nb_pattern_warp(pat, world);
	if (map->n <= 0)
		return (struct nb_color){0, 0, 0, 0, 0};
	if (pat->kind == NB_PAT_AVERAGE)
		return average(map, q, quick);
	double v = nb_pattern_wave(pat, nb_pattern_raw(pat, q));
	int i0, i1;
	double w0, w1;
	nb_map_search(map, v, &i0, &i1, &w0, &w1);
	struct nb_color c = entry_color(map, i1, q, quick);
	if (i0 == i1)
		return c;
	return color_blend(entry_color(map, i0, q, quick), w0, c, w1);
}

/* `quick`: POV-Ray's quick colours are on (+Q5 and below), so a pigment with a quick_color
 * is that colour, map entries included. */
static struct nb_color eval_at(const struct nb_pigment *pg, nb_vec3 world, int quick)
{
	if (quick && pg->has_quick_color)
		return pg->quick_color;
	switch (pg->kind) {
	case NB_PIGMENT_PATTERN:
		return eval_pattern(pg, world, quick);
	case NB_PIGMENT_IMAGE: {
		struct nb_color c = {1, 1, 1, 0, 1};
		if (pg->image)
			nb_image_map_eval(pg->image, nb_pattern_warp(&pg->pattern, world), &c);
		return c;
	}
	case NB_PIGMENT_SOLID:
	default:
		return pg->color;
	}
}

struct nb_color nb_pigment_eval(const struct nb_pigment *pg, nb_vec3 p)
{
	if (!pg)
		return (struct nb_color){0, 0, 0, 0, 0};
	return eval_at(pg, p, 0);
}

struct nb_color nb_pigment_eval_quality(const struct nb_pigment *pg, nb_vec3 p, int quality)
{
	if (!pg)
		return (struct nb_color){0, 0, 0, 0, 0};
	return eval_at(pg, p, quality <= NB_QUICK_COLOR_QUALITY);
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

struct nb_rgb nb_texture_through(const struct nb_scene *scene, const struct nb_object *obj,
				 nb_vec3 p, int quality)
{
	const struct nb_texture *tex = obj->texture ? obj->texture : scene->default_texture;
	if (!tex || !tex->pattern)
		return layers_through(tex, p, quality);
	struct nb_texture_leaf leaves[NB_TEXTURE_MAX_LEAVES];
	int n = nb_texture_leaves(tex, p, leaves, NB_TEXTURE_MAX_LEAVES);
	struct nb_rgb sum = nb_rgb_make(0, 0, 0);
	for (int i = 0; i < n; i++) {
		struct nb_rgb c = layers_through(leaves[i].tex, leaves[i].p, quality);
		sum.r += leaves[i].weight * c.r;
		sum.g += leaves[i].weight * c.g;
		sum.b += leaves[i].weight * c.b;
	}
	return sum;
}
