/* map.c: POV-Ray's default colour maps (the search itself is inline in map.h). */
#include "volume/map.h"

/* Measured with povray: `function { pigment { P } }` against `function { pattern { P } }`
 * at 60 points per pattern. */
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
/* cubic, and the first 4 of them for square (triangular: all 6). */
static struct nb_map_entry cubic_entries[] = {
	ENTRY(0, 1, 0, 0), ENTRY(1, 0, 1, 0), ENTRY(2, 0, 0, 1), ENTRY(3, 1, 1, 0),
	ENTRY(4, 0, 1, 1), ENTRY(5, 1, 0, 1)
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
static const struct nb_map cubic_map = MAP(cubic_entries, 1);
static const struct nb_map square_map = {NB_MAP_COLOR, 4, cubic_entries, 1};

const struct nb_map *nb_map_pov_default(enum nb_pattern_kind kind)
{
	switch (kind) {
	case NB_PAT_BOZO: return &bozo_map;
	case NB_PAT_WOOD: return &wood_map;
	case NB_PAT_MARBLE: return &marble_map;
	case NB_PAT_AGATE: return &agate_map;
	case NB_PAT_RADIAL: return &radial_map;
	case NB_PAT_MANDEL: return &mandel_map;
	case NB_PAT_CHECKER: case NB_PAT_OBJECT: return &checker_map;
	case NB_PAT_HEXAGON: return &hexagon_map;
	case NB_PAT_BRICK: return &brick_map;
	case NB_PAT_CUBIC: case NB_PAT_TRIANGULAR: return &cubic_map;
	case NB_PAT_SQUARE: return &square_map;
	default: return &grey_map;
	}
}

enum nb_pattern_kind nb_map_default_kind(const struct nb_pattern *pat)
{
	/* POV-Ray keeps mandel's own map for exponent 2 only: other exponents make it another
	 * pattern type, which has the grey ramp (measured: `mandel 33 exponent 6`). */
	if (pat->kind == NB_PAT_MANDEL && pat->u.fractal.exponent != 2)
		return NB_PAT_NONE;
	return pat->kind;
}
