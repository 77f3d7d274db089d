/* pigment.c: pigment evaluation as POV-Ray 3.7's Compute_Pigment does it: solid colours,
 * pattern pigments looked up in their colour map, pigment map, block list or `average`
 * (POV-Ray's default map when none is given), and image maps. */
#include "texture/pigment.h"

#include "pattern/pattern_surface.h"

static struct nb_color color_blend(struct nb_color a, double wa, struct nb_color b, double wb)
{
	return (struct nb_color){a.r * wa + b.r * wb, a.g * wa + b.g * wb, a.b * wa + b.b * wb,
				 a.f * wa + b.f * wb, a.t * wa + b.t * wb};
}

/* `s`: the surface hit (NULL off a surface), passed down to every entry. */
static struct nb_color eval_at(const struct nb_pigment *pg, nb_vec3 world, int quick,
			       const struct nb_pattern_surface *s);

/* Entry i of a colour or pigment map; pigment entries are evaluated at the parent's warped
 * point q. */
static struct nb_color entry_color(const struct nb_map *map, int i, nb_vec3 q, int quick,
				   const struct nb_pattern_surface *s)
{
	const struct nb_map_entry *e = &map->entries[i];
	if (map->kind == NB_MAP_PIGMENT)
		return e->pigment ? eval_at(e->pigment, q, quick, s) : (struct nb_color){0, 0, 0, 0, 0};
	return e->color;
}

/* `average`: the entries weighted by their values (POV-Ray sums the weights in single
 * precision). */
static struct nb_color average(const struct nb_map *map, nb_vec3 q, int quick,
			       const struct nb_pattern_surface *s)
{
	struct nb_color sum = {0, 0, 0, 0, 0};
	float total = 0.0f;
	for (int i = 0; i < map->n; i++) {
		double w = map->entries[i].value;
		sum = color_blend(sum, 1.0, entry_color(map, i, q, quick, s), w);
		total += map->entries[i].value;
	}
	if (total == 0.0f)
		return sum;
	return color_blend(sum, 1.0 / (double)total, sum, 0.0);
}

static struct nb_color eval_pattern(const struct nb_pigment *pg, nb_vec3 world, int quick,
				    const struct nb_pattern_surface *s)
{
	const struct nb_pattern *pat = &pg->pattern;
	const struct nb_map *map = pg->map ? pg->map : nb_map_pov_default(nb_map_default_kind(pat));
	nb_vec3 q = nb_pattern_warp(pat, world);
	if (map->n <= 0)
		return (struct nb_color){0, 0, 0, 0, 0};
	if (pat->kind == NB_PAT_AVERAGE)
		return average(map, q, quick, s);
	double v = nb_pattern_wave(pat, nb_pattern_raw_surface(pat, q, s));
	struct nb_map_pick k = nb_map_search(map, v);
	struct nb_color c = entry_color(map, k.cur, q, quick, s);
	if (k.prev == k.cur)
		return c;
	return color_blend(entry_color(map, k.prev, q, quick, s), k.w_prev, c, k.w_cur);
}

/* `quick`: POV-Ray's quick colours are on (+Q5 and below), so a pigment with a quick_color
 * is that colour, map entries included. */
static struct nb_color eval_at(const struct nb_pigment *pg, nb_vec3 world, int quick,
			       const struct nb_pattern_surface *s)
{
	if (quick && pg->has_quick_color)
		return pg->quick_color;
	switch (pg->kind) {
	case NB_PIGMENT_PATTERN:
		return eval_pattern(pg, world, quick, s);
	case NB_PIGMENT_UV:
		/* The hit's uv point, whatever point the pigment was asked at. */
		return pg->uv ? eval_at(pg->uv, nb_pattern_surface_uv(s, world), quick, s)
			      : (struct nb_color){0, 0, 0, 0, 0};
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
	return eval_at(pg, p, 0, NULL);
}

struct nb_color nb_pigment_eval_quality(const struct nb_pigment *pg, nb_vec3 p, int quality)
{
	if (!pg)
		return (struct nb_color){0, 0, 0, 0, 0};
	return eval_at(pg, p, quality <= NB_QUICK_COLOR_QUALITY, NULL);
}

struct nb_color nb_pigment_eval_surface(const struct nb_pigment *pg, nb_vec3 p, int quality,
					const struct nb_pattern_surface *surface)
{
	if (!pg)
		return (struct nb_color){0, 0, 0, 0, 0};
	return eval_at(pg, p, quality <= NB_QUICK_COLOR_QUALITY, surface);
}
