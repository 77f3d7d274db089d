/* parse_volume.c: volume data files in a density tree or a density {} block's pattern
 * position (nimbus, inside `#ifdef (nimbus_version)`):
 *
 *   density_file vdb "smoke.vdb" [grid "density"] [interpolate 0|1|2]
 *                [filter mean W | gaussian S | laplace S]...
 *
 * Each (file, grid, filters) is read once per scene and shared; the density is the
 * volume's own (world space through the file's transform; the block's or node's transforms
 * move it further). A vec3 grid gives its length. Errors are located at the file name.
 */
#include <stdio.h>
#include <string.h>

#include "core/error.h"
#include "nimbus/volume.h"
#include "sdl/grammar.h"

/* The most filters one file takes. */
#define MAX_FILTERS 16

static int is_word(const struct nb_token *t, const char *w)
{
	return (t->kind == NB_TOK_KEYWORD || (t->kind == NB_TOK_IDENT && !t->value)) &&
	       strcmp(t->text, w) == 0;
}

int nb_grammar_volume_next(struct nb_parser *p)
{
	struct nb_token t;
	return nb_parser_peek(p, &t) == NB_OK && is_word(&t, "vdb");
}

/* `mean w | gaussian s | laplace s`, the word `filter` read. */
static int filter_spec(struct nb_parser *p, struct nb_volume_filter *f)
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (is_word(&t, "mean"))
		f->kind = NB_GRID_MEAN;
	else if (is_word(&t, "gaussian"))
		f->kind = NB_GRID_GAUSSIAN;
	else if (is_word(&t, "laplace"))
		f->kind = NB_GRID_LAPLACE;
	else
		return nb_parser_expected(p, &t, "mean, gaussian or laplace");
	return nb_expr_float(p, &f->param);
}

/* The volume for (path, grid, filters), read on first use. */
static int cached_volume(struct nb_parser *p, const struct nb_token *at, const char *path,
			 const struct nb_volume_options *opt, const struct nb_volume **out)
{
	struct nb_grammar_media *ms = nb_grammar_media_of(p);
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	char key[4096 + 64 + MAX_FILTERS * 32];
	int len = snprintf(key, sizeof key, "%s\n%s", path, opt->grid ? opt->grid : "");
	for (int i = 0; i < opt->n_filters && len > 0 && (size_t)len < sizeof key; i++)
		len += snprintf(key + len, sizeof key - (size_t)len, "\n%d %.17g", (int)opt->filters[i].kind,
				opt->filters[i].param);
	if (!ms || !pool)
		return nb_grammar_nomem(p);
	for (int i = 0; i < ms->n_volumes; i++) {
		if (strcmp(ms->volume_keys[i], key) == 0) {
			*out = ms->volumes[i];
			return NB_OK;
		}
	}
	struct nb_error err;
	struct nb_volume *v;
	nb_error_clear(&err);
	if (nb_volume_read_vdb(pool, path, opt, &v, &err))
		return nb_grammar_pool_error(p, at, &err);
	const char *saved = nb_arena_strdup(p->arena, key);
	int n = ms->n_volumes;
	if (!saved || nb_grammar_push_ptr(p, (void ***)&ms->volume_keys, &n, (void *)saved) ||
	    nb_grammar_push_ptr(p, (void ***)&ms->volumes, &ms->n_volumes, v))
		return nb_grammar_nomem(p);
	*out = v;
	return NB_OK;
}

int nb_grammar_parse_volume_file(struct nb_parser *p, const struct nb_density **out)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	struct nb_volume_filter filters[MAX_FILTERS];
	struct nb_volume_options opt = {.filters = filters};
	struct nb_token at;
	const char *name;
	char path[4096];
	int rc, interp = 1;
	if (!pool)
		return nb_grammar_nomem(p);
	struct nb_token vdb;
	if ((rc = nb_parser_next(p, &vdb)) || (rc = nb_parser_peek(p, &at)) ||
	    (rc = nb_expr_string(p, &name)))
		return rc;
	if (!nb_parser_find_file(p, name, path, sizeof path))
		return nb_grammar_error(p, &at, NB_ERR_PARSE, "Cannot read volume file '%s'.", name);
	for (;;) {
		struct nb_token t;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (is_word(&t, "grid")) {
			if ((rc = nb_expr_string(p, &opt.grid)))
				return rc;
		} else if (nb_tok_is_kw(&t, "interpolate")) {
			if ((rc = nb_expr_int(p, &interp)))
				return rc;
			if (interp < 0 || interp > 2)
				return nb_grammar_error(p, &t, NB_ERR_PARSE, "interpolate %d: 0, 1 or 2 for a volume.",
							interp);
		} else if (nb_tok_is_kw(&t, "filter")) {
			if (opt.n_filters == MAX_FILTERS)
				return nb_grammar_error(p, &t, NB_ERR_PARSE, "More than %d filters.", MAX_FILTERS);
			if ((rc = filter_spec(p, &filters[opt.n_filters])))
				return rc;
			opt.n_filters++;
		} else {
			nb_parser_unget(p, &t);
			break;
		}
	}
	const struct nb_volume *v = NULL;
	if ((rc = cached_volume(p, &at, path, &opt, &v)))
		return rc;
	/* a vec3 grid gives its length (-1) */
	struct nb_density *d = nb_density_volume(pool, v, interp, -1);
	if (!d)
		return nb_grammar_nomem(p);
	*out = d;
	return NB_OK;
}
