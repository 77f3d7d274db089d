/* parse_pattern_source.c: `pigment_pattern { PIGMENT_BODY }` and `image_pattern { [type]
 * "file" options }` as patterns (POV-Ray 3.7's PIGMENT_PATTERN_TOKEN case of Parse_Pattern
 * and ParseImagePattern): value sources of texture/pattern_source.h, usable wherever a
 * pattern is (pigments, normals, textures, densities, pattern functions). */
#include <string.h>

#include "sdl/grammar.h"
#include "texture/pattern_source.h"

/* The kind with its generic defaults, warps and turbulence kept (parse_pattern.c's
 * set_kind for a callback). */
static void source_kind(struct nb_pattern *pat, nb_pattern_fn fn, const void *data, float frequency)
{
	memset(&pat->u, 0, sizeof pat->u);
	pat->kind = NB_PAT_CALLBACK;
	pat->frequency = frequency;
	pat->wave = NB_WAVE_RAMP;
	pat->u.callback.fn = fn;
	pat->u.callback.fn_n = NULL;
	pat->u.callback.data = data;
	pat->u.callback.rules = NB_CALLBACK_PLAIN;
}

static int pigment_source(struct nb_parser *p, const struct nb_token *kw, struct nb_pattern *pat)
{
	struct nb_pigment *pig = nb_grammar_pigment_new(p);
	if (!pig)
		return nb_grammar_nomem(p);
	int rc = nb_grammar_parse_pigment(p, kw, &pig, 0);
	if (rc)
		return rc;
	source_kind(pat, nb_pigment_pattern_value, pig, 1.0f);
	return NB_OK;
}

static int image_source(struct nb_parser *p, const struct nb_token *kw, struct nb_pattern *pat)
{
	struct nb_image_pattern *ip = nb_arena_alloc(p->arena, sizeof *ip);
	struct nb_image_map *im;
	double bump_size = 0.0; /* the bump_map options: use_color, use_index (no filter) */
	int use_index = 0, rc;
	if (!ip)
		return nb_grammar_nomem(p);
	if ((rc = nb_grammar_parse_image_map(p, kw, &im, &use_index, &bump_size)))
		return rc;
	ip->map = *im;
	/* Read without gamma correction, as bump maps are (POV-Ray's Parse_Image without
	 * GammaCorrect). */
	ip->map.gamma = 1.0f;
	ip->use = im->use_alpha ? NB_IMAGE_USE_ALPHA : NB_IMAGE_USE_COLOUR;
	ip->map.use_alpha = 0;
	/* POV-Ray's image_pattern has frequency 0: its values go to the map as they are. */
	source_kind(pat, nb_image_pattern_value, ip, 0.0f);
	return NB_OK;
}

int nb_grammar_pattern_source(struct nb_parser *p, const struct nb_token *t, struct nb_pattern *pat,
			      int *hit)
{
	*hit = 1;
	if (nb_tok_is_kw(t, "pigment_pattern"))
		return pigment_source(p, t, pat);
	if (nb_tok_is_kw(t, "image_pattern"))
		return image_source(p, t, pat);
	*hit = 0;
	return NB_OK;
}
