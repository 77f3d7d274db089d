/* parse_volume.c: volume data files in a density tree or a density {} block's pattern
 * position (nimbus, inside `#ifdef (nimbus_version)`):
 *
 *   density_file vdb "smoke.vdb" [grid "density"] [OPTIONS]
 *   density_file nifti "head.nii.gz" [volume N] [OPTIONS]
 *   density_file raw "ct.raw" <nx, ny, nz> type uint8|uint16|int16|float32 [big_endian]
 *                [OPTIONS]
 *   OPTIONS: [interpolate 0|1|2] [filter mean W | gaussian S | laplace S]...
 *
 * Each (kind, file, grid or volume or layout, filters) is read once per scene and shared;
 * the density is the volume's own (world space through the file's map; the block's or
 * node's transforms move it further). A vec3 grid gives its length as a density; as a
 * density {} block's pattern without a map it is also the block's colour (an RGB density
 * through a channels transfer of its three components). Errors are located at the file
 * name, or at the option that is wrong.
 */
#include <math.h>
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

enum vol_kind { VOL_VDB, VOL_NIFTI, VOL_RAW };

int nb_grammar_volume_next(struct nb_parser *p)
{
	struct nb_token t;
	return nb_parser_peek(p, &t) == NB_OK &&
	       (is_word(&t, "vdb") || is_word(&t, "nifti") || is_word(&t, "raw"));
}

/* What a raw file is: its size, voxel type and byte order. */
struct raw_layout {
	int n[3];
	enum nb_raw_type type;
	int big_endian;
};

/* `<nx, ny, nz> type T [big_endian]` after a raw file's name. */
static int raw_layout(struct nb_parser *p, struct raw_layout *r)
{
	static const struct { const char *name; enum nb_raw_type type; } types[] = {
		{"uint8", NB_RAW_UINT8}, {"uint16", NB_RAW_UINT16}, {"int16", NB_RAW_INT16},
		{"float32", NB_RAW_FLOAT32}};
	struct nb_token at, t;
	nb_vec3 size;
	int rc;
	if ((rc = nb_parser_peek(p, &at)) || (rc = nb_expr_vector(p, &size)))
		return rc;
	double s[3] = {size.x, size.y, size.z};
	for (int a = 0; a < 3; a++) {
		if (!(s[a] >= 1 && s[a] <= 65536) || s[a] != floor(s[a]))
			return nb_grammar_error(p, &at, NB_ERR_PARSE,
						"A raw volume's size is three whole numbers from 1 to 65536 (got <%g, %g, %g>).",
						s[0], s[1], s[2]);
		r->n[a] = (int)s[a];
	}
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (!is_word(&t, "type"))
		return nb_parser_expected(p, &t, "type (uint8, uint16, int16 or float32)");
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	size_t i = 0;
	while (i < sizeof types / sizeof types[0] && !is_word(&t, types[i].name))
		i++;
	if (i == sizeof types / sizeof types[0])
		return nb_parser_expected(p, &t, "uint8, uint16, int16 or float32");
	r->type = types[i].type;
	r->big_endian = 0;
	if ((rc = nb_parser_next(p, &t)))
		return rc;
	if (is_word(&t, "big_endian"))
		r->big_endian = 1;
	else
		nb_parser_unget(p, &t);
	return NB_OK;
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
static int cached_volume(struct nb_parser *p, const struct nb_token *at, enum vol_kind kind,
			 const char *path, const struct raw_layout *raw,
			 const struct nb_volume_options *opt, const struct nb_volume **out)
{
	struct nb_grammar_media *ms = nb_grammar_media_of(p);
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	char key[4096 + 64 + MAX_FILTERS * 32];
	int len = snprintf(key, sizeof key, "%d %s\n%s\n%d\n%d %d %d %d %d", (int)kind, path,
			   opt->grid ? opt->grid : "", opt->volume, raw->n[0], raw->n[1], raw->n[2],
			   (int)raw->type, raw->big_endian);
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
	int rc = kind == VOL_VDB     ? nb_volume_read_vdb(pool, path, opt, &v, &err)
		 : kind == VOL_NIFTI ? nb_volume_read_nifti(pool, path, opt, &v, &err)
				     : nb_volume_read_raw(pool, path, raw->n[0], raw->n[1], raw->n[2],
							  raw->type, raw->big_endian, opt, &v, &err);
	if (rc)
		return nb_grammar_pool_error(p, at, &err);
	const char *saved = nb_arena_strdup(p->arena, key);
	int n = ms->n_volumes;
	if (!saved || nb_grammar_push_ptr(p, (void ***)&ms->volume_keys, &n, (void *)saved) ||
	    nb_grammar_push_ptr(p, (void ***)&ms->volumes, &ms->n_volumes, v))
		return nb_grammar_nomem(p);
	*out = v;
	return NB_OK;
}

/* The file after `density_file`, as a density; *channels (when not NULL) the RGB transfer
 * of a vec3 volume's components, NULL for a float volume. */
static int volume_file(struct nb_parser *p, const struct nb_density **out,
		       const struct nb_transfer **channels)
{
	struct nb_density_pool *pool = nb_grammar_density_pool(p);
	struct nb_volume_filter filters[MAX_FILTERS];
	struct nb_volume_options opt = {.filters = filters};
	struct raw_layout raw = {{0, 0, 0}, NB_RAW_UINT8, 0};
	struct nb_token at, word;
	const char *name;
	char path[4096];
	int rc, interp = 1;
	if (channels)
		*channels = NULL;
	if (!pool)
		return nb_grammar_nomem(p);
	if ((rc = nb_parser_next(p, &word)) || (rc = nb_parser_peek(p, &at)) ||
	    (rc = nb_expr_string(p, &name)))
		return rc;
	enum vol_kind kind = is_word(&word, "vdb") ? VOL_VDB : is_word(&word, "nifti") ? VOL_NIFTI : VOL_RAW;
	if (!nb_parser_find_file(p, name, path, sizeof path))
		return nb_grammar_error(p, &at, NB_ERR_PARSE, "Cannot read volume file '%s'.", name);
	if (kind == VOL_RAW && (rc = raw_layout(p, &raw)))
		return rc;
	for (;;) {
		struct nb_token t;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (kind == VOL_VDB && is_word(&t, "grid")) {
			if ((rc = nb_expr_string(p, &opt.grid)))
				return rc;
		} else if (kind == VOL_NIFTI && is_word(&t, "volume")) {
			if ((rc = nb_expr_int(p, &opt.volume)))
				return rc;
			if (opt.volume < 0)
				return nb_grammar_error(p, &t, NB_ERR_PARSE, "volume %d: the first volume is 0.",
							opt.volume);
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
	if ((rc = cached_volume(p, &at, kind, path, &raw, &opt, &v)))
		return rc;
	/* a vec3 volume gives its length (-1) */
	struct nb_density *d = nb_density_volume(pool, v, interp, -1);
	if (!d)
		return nb_grammar_nomem(p);
	*out = d;
	struct nb_volume_info info;
	nb_volume_get_info(v, &info);
	if (channels && info.type == NB_VOLUME_VEC3) {
		const struct nb_density *c[3];
		struct nb_error err;
		for (int i = 0; i < 3; i++)
			if (!(c[i] = nb_density_volume(pool, v, interp, i)))
				return nb_grammar_nomem(p);
		nb_error_clear(&err);
		if (!(*channels = nb_transfer_channels(pool, c, &err)))
			return nb_grammar_pool_error(p, &at, &err);
	}
	return NB_OK;
}

int nb_grammar_parse_volume_file(struct nb_parser *p, const struct nb_density **out)
{
	return volume_file(p, out, NULL);
}

int nb_grammar_parse_volume_block(struct nb_parser *p, const struct nb_density **out,
				  const struct nb_transfer **channels)
{
	return volume_file(p, out, channels);
}
