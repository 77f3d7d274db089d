/* parse_tiles.c: the two textures that are whole blocks, POV-Ray 3.7's Parse_Tiles and
 * Parse_Material_Map. `texture { tiles { texture {...} ... tile2 texture {...} ... } }` is
 * the old form of a checker texture: the textures before `tile2` are the layers of checker
 * block 1, those after it the layers of block 0. `texture { material_map { png "file"
 * options texture {...} texture {...} ... } }` picks a texture by the picture's palette
 * index. Transforms may follow either block inside the texture and move it whole. */
#include <string.h>

#include "sdl/grammar.h"
#include "texture/material_map.h"

/* The layered textures `texture { } texture { } ...` up to the first token that is not
 * `texture`; *out stays NULL when there are none. */
static int tile_layers(struct nb_parser *p, struct nb_texture **out)
{
	for (;;) {
		struct nb_token t;
		struct nb_texture *tex;
		int rc = nb_parser_next(p, &t);
		if (rc)
			return rc;
		if (!nb_tok_is_kw(&t, "texture")) {
			nb_parser_unget(p, &t);
			return NB_OK;
		}
		if ((rc = nb_grammar_parse_texture(p, &t, &tex)))
			return rc;
		nb_grammar_texture_link(out, tex);
	}
}

int nb_grammar_parse_tiles(struct nb_parser *p, const struct nb_token *kw, struct nb_texture *tex)
{
	struct nb_texture *first = NULL, *second = NULL;
	struct nb_pattern *pat = nb_arena_alloc(p->arena, sizeof *pat);
	struct nb_map *m = nb_arena_alloc(p->arena, sizeof *m);
	struct nb_map_entry *e = nb_arena_alloc(p->arena, 2 * sizeof *e);
	struct nb_token t;
	int rc;
	if (!pat || !m || !e)
		return nb_grammar_nomem(p);
	if ((rc = nb_grammar_begin(p, kw)) || (rc = tile_layers(p, &first)))
		return rc;
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (!nb_tok_is_kw(&t, "tile2"))
		return nb_parser_expected(p, &t, "tile2");
	if ((rc = tile_layers(p, &second)) || (rc = nb_grammar_end(p, kw)))
		return rc;
	if (!first)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "First texture missing from tiles");
	/* POV-Ray leaves a missing second tile empty; the default texture stands in. */
	if (!second && !(second = nb_grammar_texture_new(p)))
		return nb_grammar_nomem(p);
	nb_grammar_pattern_init(p, pat, NB_PAT_CHECKER);
	pat->frequency = 0.0f;
	e[0] = (struct nb_map_entry){.value = 0.0f, .texture = second};
	e[1] = (struct nb_map_entry){.value = 1.0f, .texture = first};
	*m = (struct nb_map){.kind = NB_MAP_TEXTURE, .n = 2, .entries = e, .is_list = 1};
	tex->pattern = pat;
	tex->pigment = NULL;
	tex->normal = NULL;
	tex->finish = NULL;
	tex->map = m;
	return NB_OK;
}

int nb_grammar_parse_material_map(struct nb_parser *p, const struct nb_token *kw,
				  struct nb_texture *tex)
{
	struct nb_material_map *mm = nb_arena_alloc(p->arena, sizeof *mm);
	struct nb_pattern *pat = nb_arena_alloc(p->arena, sizeof *pat);
	struct nb_map *m = nb_arena_alloc(p->arena, sizeof *m);
	struct nb_map_entry *e = NULL;
	struct nb_token t;
	int n = 0, rc;
	if (!mm || !pat || !m)
		return nb_grammar_nomem(p);
	if ((rc = nb_grammar_begin(p, kw)) || (rc = nb_grammar_parse_image_head(p, &mm->map)))
		return rc;
	/* Not gamma-decoded: the numbers are the file's. */
	mm->map.gamma = 1.0f;
	for (;;) {
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (nb_tok_is_punct(&t, '}') && n > 0)
			break;
		if (!nb_tok_is_kw(&t, "texture"))
			return n ? nb_grammar_end_error(p, kw, &t) : nb_parser_expected(p, &t, "texture");
		if (n % 16 == 0) {
			struct nb_map_entry *grown = nb_arena_alloc(p->arena, (size_t)(n + 16) * sizeof *e);
			if (!grown)
				return nb_grammar_nomem(p);
			if (n)
				memcpy(grown, e, (size_t)n * sizeof *e);
			e = grown;
		}
		memset(&e[n], 0, sizeof e[n]);
		e[n].value = (float)n;
		if ((rc = nb_grammar_parse_texture(p, &t, &e[n].texture)))
			return rc;
		n++;
	}
	mm->n = n;
	nb_grammar_pattern_init(p, pat, NB_PAT_NONE);
	pat->kind = NB_PAT_CALLBACK;
	pat->frequency = 0.0f; /* the texture numbers reach the list as they are */
	pat->u.callback.fn = nb_material_map_value;
	pat->u.callback.data = mm;
	pat->u.callback.rules = NB_CALLBACK_PLAIN;
	*m = (struct nb_map){.kind = NB_MAP_TEXTURE, .n = n, .entries = e, .is_list = 1};
	tex->pattern = pat;
	tex->pigment = NULL;
	tex->normal = NULL;
	tex->finish = NULL;
	tex->map = m;
	return NB_OK;
}
