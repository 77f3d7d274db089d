/* parse_text.c: `text { ttf "font" "string" thickness, <offset> }` (POV-Ray 3.7's
 * Parse_TrueType and ProcessNewTTF): the font is found where #include files are (with
 * ".ttf" appended when the name alone is not found) and read through FreeType, unhinted
 * and unscaled; each character becomes a glyph object (scene/glyph.h) in a union, placed
 * by the font's horizontal metrics, its kerning and the offset vector the way POV-Ray
 * places it, and the union turns by <0.001, 0.001, 0.001> degrees before the modifiers.
 * docs/povray-behaviour.md ("Text") holds the facts and how they were established.
 */
#include <stdio.h>
#include <string.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include FT_TRUETYPE_TAGS_H

#include "scene/glyph.h"
#include "sdl/grammar.h"

struct font {
	FT_Face face;
	int upem;
	FT_Byte *hmtx;
	FT_ULong hmtx_len;
	int n_hmetrics;
};

/* POV-Ray's cmap choices for plain (ASCII) strings: Macintosh Roman first, then
 * Microsoft Unicode, Unicode 2.0, Microsoft symbol. */
static void choose_charmap(FT_Face face)
{
	static const int pref[4][2] = {{1, 0}, {3, 1}, {0, 3}, {3, 0}};
	for (int k = 0; k < 4; k++)
		for (int i = 0; i < face->num_charmaps; i++)
			if (face->charmaps[i]->platform_id == pref[k][0] &&
			    face->charmaps[i]->encoding_id == pref[k][1]) {
				FT_Set_Charmap(face, face->charmaps[i]);
				return;
			}
}

/* hmtx's advance width and left side bearing of glyph gi, font units. */
static void metrics(const struct font *f, unsigned gi, int *aw, int *lsb)
{
	*aw = *lsb = 0;
	if (!f->hmtx || f->n_hmetrics <= 0)
		return;
	unsigned last = (unsigned)f->n_hmetrics - 1;
	unsigned a = 4 * (gi < last ? gi : last);
	if (a + 4 <= f->hmtx_len)
		*aw = (f->hmtx[a] << 8) | f->hmtx[a + 1];
	unsigned b = gi < (unsigned)f->n_hmetrics ? 4 * gi + 2
						  : 4 * (unsigned)f->n_hmetrics + 2 * (gi - (unsigned)f->n_hmetrics);
	if (b + 2 <= f->hmtx_len)
		*lsb = (int16_t)((f->hmtx[b] << 8) | f->hmtx[b + 1]);
}

/* The glyph of character c (glyph index gi) in the scene arena. */
static struct nb_glyph *load_glyph(struct nb_parser *p, const struct font *f, unsigned gi, int c)
{
	struct nb_glyph *g = nb_arena_alloc(p->arena, sizeof *g);
	if (!g)
		return NULL;
	memset(g, 0, sizeof *g);
	g->units_per_em = f->upem;
	/* POV-Ray reads no outline for a space. */
	if (c == ' ' || FT_Load_Glyph(f->face, gi, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING) ||
	    f->face->glyph->format != FT_GLYPH_FORMAT_OUTLINE)
		return g;
	const FT_Outline *ol = &f->face->glyph->outline;
	if (ol->n_points <= 0)
		return g;
	size_t np = (size_t)ol->n_points;
	double *x = nb_arena_alloc(p->arena, np * sizeof *x), *y = nb_arena_alloc(p->arena, np * sizeof *y);
	unsigned char *on = nb_arena_alloc(p->arena, np);
	g->seg = nb_arena_alloc(p->arena, np * sizeof *g->seg);
	if (!x || !y || !on || !g->seg)
		return NULL;
	g->xmin = g->xmax = (double)ol->points[0].x;
	g->ymin = g->ymax = (double)ol->points[0].y;
	for (size_t i = 0; i < np; i++) {
		double px = (double)ol->points[i].x, py = (double)ol->points[i].y;
		g->xmin = fmin(g->xmin, px);
		g->xmax = fmax(g->xmax, px);
		g->ymin = fmin(g->ymin, py);
		g->ymax = fmax(g->ymax, py);
		x[i] = px / f->upem;
		y[i] = py / f->upem;
		on[i] = FT_CURVE_TAG(ol->tags[i]) == FT_CURVE_TAG_ON;
	}
	for (int k = 0, first = 0; k < ol->n_contours; k++) {
		int n = ol->contours[k] - first + 1;
		if (n > 0)
			nb_glyph_add_contour(g, x + first, y + first, on + first, n);
		first = ol->contours[k] + 1;
	}
	return g;
}

static int open_font(struct nb_parser *p, const struct nb_token *at, FT_Library lib,
		     const char *name, struct font *f)
{
	char path[4096], alt[4096];
	if (!nb_parser_find_file(p, name, path, sizeof path)) {
		snprintf(alt, sizeof alt, "%s.ttf", name);
		if (!nb_parser_find_file(p, alt, path, sizeof path)) {
			nb_parser_warning(p, at, "Cannot find file '%s', even after trying to append "
				       "file type extension.", name);
			return nb_grammar_error(p, at, NB_ERR_PARSE, "Cannot open font file.");
		}
	}
	if (FT_New_Face(lib, path, 0, &f->face))
		return nb_grammar_error(p, at, NB_ERR_PARSE, "Cannot read TrueType font file.");
	f->upem = f->face->units_per_EM > 0 ? f->face->units_per_EM : 1;
	choose_charmap(f->face);
	const TT_HoriHeader *hh = FT_Get_Sfnt_Table(f->face, FT_SFNT_HHEA);
	f->n_hmetrics = hh ? hh->number_Of_HMetrics : 0;
	f->hmtx_len = 0;
	if (FT_Load_Sfnt_Table(f->face, TTAG_hmtx, 0, NULL, &f->hmtx_len) == 0 && f->hmtx_len) {
		f->hmtx = nb_arena_alloc(p->arena, f->hmtx_len);
		if (!f->hmtx || FT_Load_Sfnt_Table(f->face, TTAG_hmtx, 0, f->hmtx, &f->hmtx_len))
			f->hmtx = NULL;
	}
	return NB_OK;
}

static int add_glyph(struct nb_parser *p, struct nb_object *u, struct nb_glyph *g, double depth,
		     double dx, double dy)
{
	struct nb_grammar_object *c = nb_grammar_object_new(p, NB_SHAPE_GLYPH);
	struct nb_transform *t = nb_arena_alloc(p->arena, sizeof *t);
	if (!c || !t)
		return nb_grammar_nomem(p);
	c->obj.u.glyph.g = g;
	c->obj.u.glyph.depth = depth;
	nb_transform_translate(t, nb_v3(dx, dy, 0));
	c->obj.trans = t;
	return nb_grammar_push_object(p, &u->u.csg.children, &u->u.csg.n, &c->obj);
}

/* The glyphs of s placed as ProcessNewTTF places them. */
static int lay_out(struct nb_parser *p, struct nb_object *u, struct font *f, const char *s,
		   double depth, nb_vec3 offset)
{
	double unit = 1.0 / f->upem, tx = 0, ty = 0;
	unsigned last = 0;
	for (int i = 0; s[i]; i++) {
		int c = (unsigned char)s[i];
		unsigned gi = FT_Get_Char_Index(f->face, (FT_ULong)c);
		struct nb_glyph *g = load_glyph(p, f, gi, c);
		int aw, lsb, rc;
		if (!g)
			return nb_grammar_nomem(p);
		metrics(f, gi, &aw, &lsb);
		if (i == 0) {
			rc = add_glyph(p, u, g, depth, -g->xmin * unit, 0);
			tx = (aw - lsb) * unit;
		} else {
			FT_Vector k = {0, 0};
			if (FT_HAS_KERNING(f->face))
				FT_Get_Kerning(f->face, last, gi, FT_KERNING_UNSCALED, &k);
			double kx = fmax((double)k.x, -(double)f->upem);
			rc = add_glyph(p, u, g, depth, tx + (lsb - g->xmin + kx) * unit, ty);
			tx += (aw + kx) * unit;
		}
		if (rc)
			return rc;
		tx += offset.x;
		ty += offset.y;
		last = gi;
	}
	return NB_OK;
}

int nb_grammar_text_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	struct nb_token t;
	const char *font, *s;
	(void)kw;
	double depth;
	nb_vec3 offset;
	int rc = nb_parser_next(p, &t);
	if (rc)
		return rc;
	if (nb_tok_is_kw(&t, "internal")) {
		/* POV-Ray's built-in fonts are copies of the fonts povray-includes installs:
		 * 1 timrom, 2 cyrvetic, 3 crystal, any other number povlogo (3.7.0.10's
		 * IMemStream). They are read from the include folders like named fonts. */
		static const char *const builtin[] = {"povlogo.ttf", "timrom.ttf", "cyrvetic.ttf",
						      "crystal.ttf"};
		double id;
		if ((rc = nb_expr_float(p, &id)))
			return rc;
		int k = (int)id;
		font = builtin[k >= 1 && k <= 3 ? k : 0];
	} else if (!nb_tok_is_kw(&t, "ttf")) {
		return nb_grammar_error(p, &t, NB_ERR_PARSE, "Expected 'ttf or internal'");
	} else if ((rc = nb_expr_string(p, &font))) {
		return rc;
	}
	if ((rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_string(p, &s)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_float(p, &depth)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_vector(p, &offset)))
		return rc;
	FT_Library lib;
	if (FT_Init_FreeType(&lib))
		return nb_grammar_nomem(p);
	struct font f;
	memset(&f, 0, sizeof f);
	rc = open_font(p, &t, lib, font, &f);
	if (rc == NB_OK)
		rc = lay_out(p, o, &f, s, depth, offset);
	if (f.face)
		FT_Done_Face(f.face);
	FT_Done_FreeType(lib);
	if (rc)
		return rc;
	/* POV-Ray's tiny turn "to fix cracks in text that lies along an axis". */
	struct nb_transform r;
	nb_transform_rotate(&r, nb_v3(0.001, 0.001, 0.001));
	return nb_grammar_object_transform(p, nb_grammar_object_of(o), &r);
}
