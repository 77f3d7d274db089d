/* sdl.c: loading a scene (nimbus/scene.h), the parser's lifetime, the token stream the
 * grammar reads (parser.h), include files and error reporting. */
#include "sdl/language.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* Scene and include files larger than this are refused rather than read. */
#define MAX_FILE_SIZE (256L * 1024 * 1024)

void nb_parse_options_init(struct nb_parse_options *opts)
{
	*opts = (struct nb_parse_options){0};
	opts->image_width = 160;
	opts->image_height = 120;
}

/* ---- sources ---- */

static int nomem(struct nb_parser *p)
{
	p->err->status = NB_ERR_NOMEM;
	snprintf(p->err->message, sizeof p->err->message, "out of memory");
	return NB_ERR_NOMEM;
}

/* Folder part of a path ("" when it has none). */
static const char *dir_of(struct nb_lang *c, const char *path)
{
	const char *slash = strrchr(path, '/');
	if (!slash)
		return "";
	return nb_strtab_intern(&c->strs, path, slash == path ? 1 : (size_t)(slash - path));
}

/* Takes ownership of `text` (malloc'd, len bytes plus a NUL). */
static struct nb_source *add_source(struct nb_parser *p, const char *name, char *text, size_t len)
{
	struct nb_lang *c = nb_lang_of(p);
	if (c->n_sources == c->cap_sources) {
		int cap = c->cap_sources ? c->cap_sources * 2 : 8;
		struct nb_source **s = realloc(c->sources, (size_t)cap * sizeof *s);
		if (!s) {
			free(text);
			return NULL;
		}
		c->sources = s;
		c->cap_sources = cap;
	}
	struct nb_source *src = nb_arena_alloc(&c->arena, sizeof *src);
	const char *iname = nb_strtab_intern(&c->strs, name, strlen(name));
	const char *dir = iname ? dir_of(c, iname) : NULL;
	if (!src || !iname || !dir) {
		free(text);
		return NULL;
	}
	src->name = iname;
	src->dir = dir;
	src->text = text;
	src->len = len;
	c->sources[c->n_sources++] = src;
	return src;
}

static const struct nb_source *find_source(struct nb_lang *c, const char *name)
{
	for (int i = 0; i < c->n_sources; i++)
		if (c->sources[i]->name == name)
			return c->sources[i];
	return NULL;
}

/* Reads a whole regular file. Returns 0, or -1 with errno set. */
static int read_file(const char *path, char **text, size_t *len)
{
	struct stat st;
	if (stat(path, &st) != 0)
		return -1;
	if (!S_ISREG(st.st_mode)) {
		errno = EISDIR;
		return -1;
	}
	if (st.st_size > MAX_FILE_SIZE) {
		errno = EFBIG;
		return -1;
	}
	FILE *f = fopen(path, "rb");
	if (!f)
		return -1;
	size_t cap = (size_t)st.st_size + 1, n = 0;
	char *buf = malloc(cap);
	while (buf) {
		n += fread(buf + n, 1, cap - 1 - n, f);
		if (n < cap - 1 || feof(f) || ferror(f))
			break;
		/* The file grew since stat: read on, up to the size limit. */
		int ch = fgetc(f);
		if (ch == EOF || cap > (size_t)MAX_FILE_SIZE)
			break;
		char *b = realloc(buf, cap * 2);
		if (!b) {
			free(buf);
			buf = NULL;
			break;
		}
		buf = b;
		buf[n++] = (char)ch;
		cap *= 2;
	}
	int err = !buf ? ENOMEM : ferror(f) ? EIO : 0;
	fclose(f);
	if (err) {
		free(buf);
		errno = err;
		return -1;
	}
	buf[n] = '\0';
	*text = buf;
	*len = n;
	return 0;
}

static char *copy_text(const char *text, size_t len)
{
	char *t = malloc(len + 1);
	if (t) {
		memcpy(t, text, len);
		t[len] = '\0';
	}
	return t;
}

/* ---- predeclared identifiers ---- */

static struct nb_symbol *declare_global(struct nb_parser *p, const char *name)
{
	struct nb_lang *c = nb_lang_of(p);
	const char *iname = nb_strtab_intern(&c->strs, name, strlen(name));
	return iname ? nb_symtab_add(&c->syms, 0, iname) : NULL;
}

static int declare_float(struct nb_parser *p, const char *name, double v)
{
	struct nb_symbol *s = declare_global(p, name);
	if (!s)
		return nomem(p);
	s->value = (struct nb_value){.kind = NB_VAL_FLOAT, .dim = 1, .v = {v}};
	return NB_OK;
}

static int declare_string(struct nb_parser *p, const char *name, const char *str, size_t n)
{
	struct nb_lang *c = nb_lang_of(p);
	struct nb_symbol *s = declare_global(p, name);
	const char *istr = nb_strtab_intern(&c->strs, str, n);
	if (!s || !istr)
		return nomem(p);
	s->value = (struct nb_value){.kind = NB_VAL_STRING, .str = istr};
	return NB_OK;
}

static int valid_name(const char *s, size_t n)
{
	if (n == 0 || !(((*s | 32) >= 'a' && (*s | 32) <= 'z') || *s == '_'))
		return 0;
	for (size_t i = 1; i < n; i++) {
		char ch = s[i];
		if (!(((ch | 32) >= 'a' && (ch | 32) <= 'z') || (ch >= '0' && ch <= '9') || ch == '_'))
			return 0;
	}
	return !nb_keyword_find(s, n);
}

/* One "NAME=VALUE" from opts->declares: a float, or a "quoted string". */
/* A vector option, "<x, y, z>" with 2 to 5 numbers (a nimbus extension: POV-Ray's
 * Declare= takes numbers and strings only). Returns the count, or 0 if it is not one. */
static int parse_vector_option(const char *val, double *v)
{
	const char *q = val + 1;
	int n = 0;
	for (;;) {
		char *end;
		while (*q == ' ')
			q++;
		double x = strtod(q, &end);
		if (end == q || n == 5)
			return 0;
		v[n++] = x;
		q = end;
		while (*q == ' ')
			q++;
		if (*q == '>')
			return q[1] == '\0' && n >= 2 ? n : 0;
		if (*q++ != ',')
			return 0;
	}
}

/* One Declare=NAME=VALUE option; the symbol is recorded so the caller can learn whether the
 * scene ever named it (nb_parse_options.declares_used). */
static int declare_option(struct nb_parser *p, const char *decl, struct nb_symbol **sym)
{
	const char *eq = decl ? strchr(decl, '=') : NULL;
	if (!eq || !valid_name(decl, (size_t)(eq - decl))) {
		p->err->status = NB_ERR_INVALID;
		snprintf(p->err->message, sizeof p->err->message,
			 "Invalid declaration '%s': expected NAME=VALUE with NAME an identifier",
			 decl ? decl : "(null)");
		return NB_ERR_INVALID;
	}
	char name[256];
	snprintf(name, sizeof name, "%.*s", (int)(eq - decl), decl);
	const char *val = eq + 1;
	size_t n = strlen(val);
	int s;
	double v[5];
	int dim = val[0] == '<' ? parse_vector_option(val, v) : 0;
	if (n >= 2 && val[0] == '"' && val[n - 1] == '"') {
		s = declare_string(p, name, val + 1, n - 2);
	} else if (dim > 0) {
		struct nb_symbol *vs = declare_global(p, name);
		if (!vs)
			return nomem(p);
		vs->value = (struct nb_value){.kind = NB_VAL_VECTOR, .dim = dim};
		memcpy(vs->value.v, v, sizeof v);
		s = NB_OK;
	} else {
		char *end;
		double x = strtod(val, &end);
		if (end == val || *end != '\0') {
			p->err->status = NB_ERR_INVALID;
			snprintf(p->err->message, sizeof p->err->message,
				 "Invalid declaration '%s': the value must be a number, a \"string\" "
				 "or a vector <x, y, z>", decl);
			return NB_ERR_INVALID;
		}
		s = declare_float(p, name, x);
	}
	struct nb_lang *c = nb_lang_of(p);
	const char *iname = s ? NULL : nb_strtab_intern(&c->strs, name, strlen(name));
	if (iname)
		*sym = nb_symtab_find(&c->syms, iname);
	return s;
}

/* What POV-Ray 3.7 declares before the scene starts (the animation values from the
 * options; all 0 for a still image, as POV-Ray has them), plus nimbus_version, so `#ifdef (nimbus_version)` tells nimbus from POV-Ray. */
static int predeclare(struct nb_parser *p, const char *name)
{
	const struct nb_parse_options *o = &nb_lang_of(p)->opts;
	const struct { const char *name; double v; } anim[] = {
		{"clock_delta", o->clock_delta},     {"frame_number", o->frame_number},
		{"initial_frame", o->initial_frame}, {"final_frame", o->final_frame},
		{"initial_clock", o->initial_clock}, {"final_clock", o->final_clock}};
	int s = NB_OK;
	for (size_t i = 0; i < sizeof anim / sizeof anim[0] && !s; i++)
		s = declare_float(p, anim[i].name, anim[i].v);
	if (!s)
		s = declare_float(p, "image_width", o->image_width);
	if (!s)
		s = declare_float(p, "image_height", o->image_height);
	if (!s)
		s = declare_string(p, "input_file_name", name, strlen(name));
	if (!s)
		s = declare_float(p, "nimbus_version", NB_VERSION_MAJOR + NB_VERSION_MINOR / 10.0);
	struct nb_lang *c = nb_lang_of(p);
	if (o->n_declares > 0) {
		c->declared = nb_arena_alloc(&c->arena, (size_t)o->n_declares * sizeof *c->declared);
		if (!c->declared)
			return nomem(p);
	}
	for (int i = 0; i < o->n_declares && !s; i++) {
		c->declared[i] = NULL;
		s = declare_option(p, o->declares[i], &c->declared[i]);
	}
	if (!s && o->n_declares > 0) {
		/* the values as declared, to tell at the end whether the scene replaced them */
		c->declared_values = nb_arena_alloc(&c->arena, (size_t)o->n_declares *
								       sizeof *c->declared_values);
		if (!c->declared_values)
			return nomem(p);
		for (int i = 0; i < o->n_declares; i++)
			c->declared_values[i] = c->declared[i]->value;
	}
	return s;
}

/* ---- parser lifetime ---- */

int nb_parser_init(struct nb_parser *p, struct nb_scene *scene, const char *text, size_t len,
		   const char *name, const struct nb_parse_options *opts, struct nb_error *err)
{
	*p = (struct nb_parser){.scene = scene, .arena = scene ? &scene->arena : NULL, .err = err};
	struct nb_lang *c = calloc(1, sizeof *c);
	if (!c)
		return nomem(p);
	p->lang = c;
	nb_arena_init(&c->arena);
	if (opts)
		c->opts = *opts;
	else
		nb_parse_options_init(&c->opts);
	c->version = 3.7;
	c->max_iterations = NB_MAX_LOOP_ITERATIONS;
	if (nb_strtab_init(&c->strs, &c->arena) || nb_symtab_init(&c->syms, &c->arena))
		return nomem(p);
	char *copy = copy_text(text, len);
	const struct nb_source *src = copy ? add_source(p, name, copy, len) : NULL;
	if (!src)
		return nomem(p);
	c->scene_dir = src->dir;
	nb_lexer_init(&c->files[0], src);
	c->n_files = 1;
	c->n_includes = 1;
	if (scene)
		scene->language_version = c->version;
	return predeclare(p, name);
}

void nb_parser_release(struct nb_parser *p)
{
	struct nb_lang *c = p->lang;
	if (!c)
		return;
	nb_fileio_finish(p, 0);
	for (int i = 0; c->opts.declares_used && c->declared_values && i < c->opts.n_declares;
	     i++) {
		const struct nb_symbol *sym = c->declared[i];
		const struct nb_value *was = &c->declared_values[i];
		int same = sym->value.kind == was->kind && sym->value.dim == was->dim &&
			   sym->value.str == was->str &&
			   !memcmp(sym->value.v, was->v, sizeof was->v);
		c->opts.declares_used[i] = !sym->used ? 0 : same ? 1 : 2;
	}
	free(c->rand_state);
	for (int i = 0; i < c->n_sources; i++)
		free(c->sources[i]->text);
	free(c->sources);
	nb_symtab_release(&c->syms);
	nb_strtab_release(&c->strs);
	nb_arena_release(&c->arena);
	free(c);
	p->lang = NULL;
}

/* ---- messages and errors ---- */

void nb_lang_message(struct nb_parser *p, enum nb_message_kind kind, const char *text)
{
	const struct nb_parse_options *o = &nb_lang_of(p)->opts;
	if (o->message)
		o->message(o->message_user, kind, text);
}

static void verror_at(struct nb_parser *p, const struct nb_token *at, int status,
		      const char *fmt, va_list ap)
{
	struct nb_lang *c = nb_lang_of(p);
	const struct nb_token *t = at ? at : &c->last;
	const struct nb_source *src = t->pos.file ? find_source(c, t->pos.file) : NULL;
	char msg[sizeof p->err->message];
	vsnprintf(msg, sizeof msg, fmt, ap);
	nb_source_error(p->err, status, src, t->pos.line, t->pos.column, "%s", msg);
	if (!src && t->pos.file)
		snprintf(p->err->file, sizeof p->err->file, "%s", t->pos.file);
}

int nb_parser_error(struct nb_parser *p, const struct nb_token *at, int status, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	verror_at(p, at, status ? status : NB_ERR_PARSE, fmt, ap);
	va_end(ap);
	return status ? status : NB_ERR_PARSE;
}

void nb_parser_warning(struct nb_parser *p, const struct nb_token *at, const char *fmt, ...)
{
	struct nb_lang *c = nb_lang_of(p);
	const struct nb_token *t = at ? at : &c->last;
	char msg[1024], line[1200];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	snprintf(line, sizeof line, "File '%s' line %d: %s", t->pos.file ? t->pos.file : "",
		 t->pos.line, msg);
	nb_lang_message(p, NB_MSG_WARNING, line);
}

void nb_lang_describe(const struct nb_token *t, char *buf, size_t n)
{
	switch (t->kind) {
	case NB_TOK_EOF:
		snprintf(buf, n, "End of File");
		return;
	case NB_TOK_NUMBER:
		snprintf(buf, n, "float function 'float constant'");
		return;
	case NB_TOK_STRING:
		snprintf(buf, n, "string literal");
		return;
	case NB_TOK_PUNCT:
		/* POV-Ray's own names for these two. */
		snprintf(buf, n, "%s", t->punct == ',' ? ", " : t->punct == '.' ? ". (period)" : t->text);
		return;
	case NB_TOK_KEYWORD: {
		const struct nb_keyword *k = nb_keyword_find(t->text, strlen(t->text));
		static const char *const cls[] = {"", "float function", "vector function",
						  "color keyword"};
		if (k && k->cls != NB_KWC_PLAIN)
			snprintf(buf, n, "%s '%s'", cls[k->cls], t->text);
		else
			snprintf(buf, n, "%s", t->text);
		return;
	}
	case NB_TOK_IDENT:
		break;
	}
	const struct nb_value *v = t->value;
	if (!v) {
		snprintf(buf, n, "undeclared identifier '%s'", t->text);
		return;
	}
	const char *what = "identifier";
	switch (v->kind) {
	case NB_VAL_FLOAT: what = "float function 'float identifier'"; break;
	case NB_VAL_VECTOR:
		what = v->dim == 2 ? "uv vector identifier"
		     : v->dim == 4 ? "4d-vector identifier" : "vector function 'vector identifier'";
		break;
	case NB_VAL_COLOR: what = "colour identifier"; break;
	case NB_VAL_STRING: what = "string identifier"; break;
	case NB_VAL_OBJECT:
	case NB_VAL_LIGHT: what = "object identifier"; break;
	case NB_VAL_TEXTURE: what = "texture identifier"; break;
	case NB_VAL_PIGMENT: what = "pigment identifier"; break;
	case NB_VAL_FINISH: what = "finish identifier"; break;
	case NB_VAL_INTERIOR: what = "interior identifier"; break;
	case NB_VAL_CAMERA: what = "camera identifier"; break;
	case NB_VAL_TRANSFORM: what = "transform identifier"; break;
	case NB_VAL_MACRO: what = "macro identifier"; break;
	case NB_VAL_ARRAY: what = "array identifier"; break;
	case NB_VAL_NORMAL: what = "normal identifier"; break;
	case NB_VAL_MAP: what = "map identifier"; break;
	case NB_VAL_MATERIAL: what = "material identifier"; break;
	case NB_VAL_FUNCTION: what = "function identifier"; break;
	case NB_VAL_SPLINE: what = "spline identifier"; break;
	case NB_VAL_FILE: what = "file identifier"; break;
	case NB_VAL_SKY_SPHERE: what = "sky_sphere identifier"; break;
	case NB_VAL_FOG: what = "fog identifier"; break;
	case NB_VAL_MEDIA: what = "media identifier"; break;
	case NB_VAL_DENSITY: what = "density identifier"; break;
	case NB_VAL_RAINBOW: what = "rainbow identifier"; break;
	}
	snprintf(buf, n, "%s", what);
}

int nb_lang_expected(struct nb_parser *p, const struct nb_token *t, const char *what)
{
	char found[300];
	nb_lang_describe(t, found, sizeof found);
	return nb_parser_error(p, t, NB_ERR_PARSE, "Expected '%s', %s found instead", what, found);
}

int nb_parser_expected(struct nb_parser *p, const struct nb_token *t, const char *what)
{
	return nb_lang_expected(p, t, what);
}

/* ---- versions ---- */

void nb_lang_set_version(struct nb_parser *p, double v)
{
	struct nb_lang *c = nb_lang_of(p);
	/* POV-Ray keeps the version as an integer number of hundredths. */
	double h = floor(v * 100.0 + 0.5);
	if (!(h > -1e9 && h < 1e9))
		h = h > 0 ? 1e9 : -1e9;
	c->version = h / 100.0;
	c->version_given = 1;
	if (p->scene) {
		p->scene->language_version = c->version;
		p->scene->version_given = 1;
	}
}

double nb_parser_version(struct nb_parser *p) { return nb_lang_of(p)->version; }

/* ---- tokens ---- */

void nb_lang_resolve(struct nb_parser *p, struct nb_token *t)
{
	if (t->kind != NB_TOK_IDENT || t->is_element)
		return;
	struct nb_symbol *s = nb_symtab_target(nb_symtab_find(&nb_lang_of(p)->syms, t->text));
	t->value = s ? &s->value : NULL;
	if (s)
		s->used = 1;
}

int nb_lang_pop_file(struct nb_parser *p)
{
	struct nb_lang *c = nb_lang_of(p);
	if (c->n_files <= 1)
		return 0;
	c->n_files--;
	c->n_includes--;
	nb_symtab_pop(&c->syms); /* the include file's #local identifiers */
	return 1;
}

int nb_lang_lex(struct nb_parser *p, struct nb_token *t, enum nb_lex_mode mode)
{
	struct nb_lang *c = nb_lang_of(p);
	for (;;) {
		int s = nb_lexer_next(&c->files[c->n_files - 1], &c->strs, mode, t, p->err);
		if (s || t->kind != NB_TOK_EOF)
			return s;
		if (mode == NB_LEX_SKIP || !nb_lang_pop_file(p))
			return NB_OK;
	}
}

static int take_token(struct nb_parser *p, struct nb_token *t)
{
	struct nb_lang *c = nb_lang_of(p);
	if (c->n_pending > 0) {
		*t = c->pending[--c->n_pending];
		/* Looked up again: a #declare may have run since it was read ahead. */
		nb_lang_resolve(p, t);
		return NB_OK;
	}
	int s, ended;
	do {
		if ((s = nb_lang_lex(p, t, NB_LEX_NORMAL)))
			return s;
		/* A macro's #end returns from it wherever it is met, even by a look-ahead for an
		 * operator: `#declare A = M(1);` reads on to the ';' after the call. The ends of
		 * #if branches are carried out the same way (language.h). */
		ended = 0;
		if (nb_tok_is_punct(t, '#') && (s = nb_directive_closing(p, &ended)))
			return s;
		if (ended && c->n_pending > 0) {
			*t = c->pending[--c->n_pending];
			nb_lang_resolve(p, t);
			return NB_OK;
		}
	} while (ended);
	if (t->kind == NB_TOK_EOF && c->n_conds > 0)
		return nb_parser_error(p, t, NB_ERR_PARSE, "End of file reached but #end expected.");
	nb_lang_resolve(p, t);
	return NB_OK;
}

static void put_back(struct nb_lang *c, const struct nb_token *t)
{
	if (c->n_pending == NB_MAX_PENDING)
		memmove(c->pending, c->pending + 1, (NB_MAX_PENDING - 1) * sizeof *c->pending);
	else
		c->n_pending++;
	c->pending[c->n_pending - 1] = *t;
}

/* A use of an identifier declared `deprecated`: POV-Ray's warning is the message itself. */
static void warn_deprecated(struct nb_parser *p, const struct nb_token *t)
{
	struct nb_symbol *s = nb_symtab_target(nb_symtab_find(&nb_lang_of(p)->syms, t->text));
	if (!s || !s->deprecated || (s->deprecated_once && s->warned))
		return;
	s->warned = 1;
	nb_parser_warning(p, t, "%s", s->deprecated);
}

int nb_lang_next(struct nb_parser *p, struct nb_token *t, int directives)
{
	struct nb_lang *c = nb_lang_of(p);
	for (;;) {
		int s = take_token(p, t);
		if (s)
			return s;
		if (t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_MACRO &&
		    !c->no_expand) {
			if ((s = nb_directive_call(p, t)))
				return s;
			continue;
		}
		if (t->kind == NB_TOK_IDENT && t->value && t->value->kind == NB_VAL_ARRAY &&
		    !c->no_expand) {
			struct nb_token b, a = *t;
			if ((s = nb_lang_peek_raw(p, &b)))
				return s;
			if (nb_tok_is_punct(&b, '[') && (s = nb_array_element(p, &a)))
				return s;
			*t = a;
		}
		if (nb_tok_is_punct(t, '#') && directives &&
		    (!c->no_directives || (c->cond_files && c->n_files > c->cond_files))) {
			s = nb_directive(p, t);
			if (s)
				return s;
			continue;
		}
		if (nb_tok_is_punct(t, '#')) {
			put_back(c, t); /* still to be carried out */
			return NB_OK;
		}
		c->last = *t;
		if (c->watching)
			nb_directive_watch(c, t);
		if (c->n_deprecated && t->kind == NB_TOK_IDENT && t->value && !t->is_element)
			warn_deprecated(p, t);
		return NB_OK;
	}
}

int nb_lang_peek_raw(struct nb_parser *p, struct nb_token *t)
{
	int s = take_token(p, t);
	if (!s)
		put_back(nb_lang_of(p), t);
	return s;
}

int nb_parser_peek_raw(struct nb_parser *p, struct nb_token *t) { return nb_lang_peek_raw(p, t); }

int nb_parser_next(struct nb_parser *p, struct nb_token *t) { return nb_lang_next(p, t, 1); }

void nb_parser_unget(struct nb_parser *p, const struct nb_token *t)
{
	put_back(nb_lang_of(p), t);
}

int nb_parser_peek(struct nb_parser *p, struct nb_token *t)
{
	int s = nb_parser_next(p, t);
	if (!s)
		nb_parser_unget(p, t);
	return s;
}

int nb_tok_is_kw(const struct nb_token *t, const char *kw)
{
	return t->kind == NB_TOK_KEYWORD && strcmp(t->text, kw) == 0;
}

int nb_tok_is_punct(const struct nb_token *t, int punct)
{
	return t->kind == NB_TOK_PUNCT && t->punct == punct;
}

int nb_parser_accept_punct(struct nb_parser *p, int punct)
{
	struct nb_token t;
	int s = nb_parser_next(p, &t);
	if (s)
		return -s;
	if (nb_tok_is_punct(&t, punct))
		return 1;
	nb_parser_unget(p, &t);
	return 0;
}

int nb_parser_accept_kw(struct nb_parser *p, const char *kw)
{
	struct nb_token t;
	int s = nb_parser_next(p, &t);
	if (s)
		return -s;
	if (nb_tok_is_kw(&t, kw))
		return 1;
	nb_parser_unget(p, &t);
	return 0;
}

static const char *punct_name(int punct, char *buf)
{
	if (punct == NB_PUNCT_LE)
		return "<=";
	if (punct == NB_PUNCT_GE)
		return ">=";
	if (punct == NB_PUNCT_NE)
		return "!=";
	buf[0] = (char)punct;
	buf[1] = '\0';
	return buf;
}

int nb_parser_expect_punct(struct nb_parser *p, int punct)
{
	struct nb_token t;
	int s = nb_parser_next(p, &t);
	if (s)
		return s;
	if (nb_tok_is_punct(&t, punct))
		return NB_OK;
	char buf[2];
	return nb_lang_expected(p, &t, punct_name(punct, buf));
}

int nb_parser_expect_kw(struct nb_parser *p, const char *kw)
{
	struct nb_token t;
	int s = nb_parser_next(p, &t);
	if (s)
		return s;
	if (nb_tok_is_kw(&t, kw))
		return NB_OK;
	return nb_lang_expected(p, &t, kw);
}

/* ---- include files ---- */

/* Tries dir/name; on success *out is the new or already loaded source. Returns 1 when
 * found, 0 when not there, negative status on error. */
static int try_open(struct nb_parser *p, const char *dir, const char *name, void *ctx)
{
	const struct nb_source **out = ctx;
	struct nb_lang *c = nb_lang_of(p);
	char path[4096];
	int n = dir && dir[0] && name[0] != '/' ? snprintf(path, sizeof path, "%s/%s", dir, name)
						 : snprintf(path, sizeof path, "%s", name);
	if (n < 0 || (size_t)n >= sizeof path)
		return 0;
	const char *iname = nb_strtab_intern(&c->strs, path, (size_t)n);
	if (!iname)
		return -nomem(p);
	/* A file read once is kept: #include in a loop reads the disk only the first time. */
	const struct nb_source *src = find_source(c, iname);
	if (!src) {
		char *text;
		size_t len;
		if (read_file(path, &text, &len) != 0)
			return 0;
		src = add_source(p, path, text, len);
		if (!src)
			return -nomem(p);
	}
	*out = src;
	return 1;
}

/* Calls fn for each folder of the include search, in order, until it returns nonzero. */
static int each_include_dir(struct nb_parser *p, int (*fn)(struct nb_parser *, const char *,
							   const char *, void *),
			    const char *name, void *out)
{
	struct nb_lang *c = nb_lang_of(p);
	int r;
	if (name[0] == '/')
		return fn(p, "", name, out);
	if ((r = fn(p, c->scene_dir, name, out)))
		return r;
	const char *cur = c->files[c->n_files - 1].src->dir;
	if (cur != c->scene_dir && (r = fn(p, cur, name, out)))
		return r;
	for (int i = 0; i < c->opts.n_include_dirs; i++)
		if (c->opts.include_dirs[i] && (r = fn(p, c->opts.include_dirs[i], name, out)))
			return r;
	const char *env = getenv("NIMBUS_INCLUDE");
	while (env && *env) {
		const char *colon = strchr(env, ':');
		size_t n = colon ? (size_t)(colon - env) : strlen(env);
		char dir[4096];
		if (n > 0 && n < sizeof dir) {
			memcpy(dir, env, n);
			dir[n] = '\0';
			if ((r = fn(p, dir, name, out)))
				return r;
		}
		env = colon ? colon + 1 : NULL;
	}
#ifdef NB_PKGDATADIR
	if ((r = fn(p, NB_PKGDATADIR "/textures", name, out)))
		return r;
#endif
#ifdef NB_SRCDIR
	if ((r = fn(p, NB_SRCDIR "/textures", name, out)))
		return r;
#endif
	struct stat st;
	if (stat("/usr/share/povray-3.7/include", &st) == 0 &&
	    (r = fn(p, "/usr/share/povray-3.7/include", name, out)))
		return r;
	return 0;
}

/* The search, then the same with ".inc" appended, as POV-Ray retries. */
static int find_include(struct nb_parser *p, const char *name, const struct nb_source **out)
{
	int r = each_include_dir(p, try_open, name, out);
	if (r)
		return r;
	char alt[4096];
	if (snprintf(alt, sizeof alt, "%s.inc", name) >= (int)sizeof alt)
		return 0;
	return each_include_dir(p, try_open, alt, out);
}

int nb_lang_include(struct nb_parser *p, const char *name, const struct nb_token *at)
{
	struct nb_lang *c = nb_lang_of(p);
	if (c->n_includes >= NB_MAX_INCLUDE_DEPTH || c->n_files >= NB_MAX_FRAMES)
		return nb_parser_error(p, at, NB_ERR_PARSE, "Too many nested include files.");
	const struct nb_source *src = NULL;
	int r = name[0] ? find_include(p, name, &src) : 0;
	if (r < 0)
		return -r;
	if (!r)
		return nb_parser_error(p, at, NB_ERR_IO, "Cannot open include file %s.", name);
	if (nb_symtab_push(&c->syms))
		return nomem(p);
	nb_lexer_init(&c->files[c->n_files++], src);
	c->n_includes++;
	return NB_OK;
}

/* Where try_path writes the path it found. */
struct found_path {
	char *out;
	size_t n;
};

static int try_path(struct nb_parser *p, const char *dir, const char *name, void *ctx)
{
	struct found_path *f = ctx;
	struct stat st;
	(void)p;
	int n = dir && dir[0] && name[0] != '/' ? snprintf(f->out, f->n, "%s/%s", dir, name)
						 : snprintf(f->out, f->n, "%s", name);
	if (n < 0 || (size_t)n >= f->n)
		return 0;
	return stat(f->out, &st) == 0 && S_ISREG(st.st_mode);
}

int nb_parser_find_file(struct nb_parser *p, const char *name, char *out, size_t n)
{
	struct found_path f = {out, n};
	if (!name[0] || n == 0)
		return 0;
	if (each_include_dir(p, try_path, name, &f) > 0)
		return 1;
	out[0] = '\0';
	return 0;
}

int nb_lang_file_exists(struct nb_parser *p, const char *name)
{
	const struct nb_source *src;
	return name[0] && find_include(p, name, &src) > 0;
}
/* The directives POV-Ray 3.7 still accepts without '#' at the top level of a scene. */
static int legacy_directive(const struct nb_token *t)
{
	static const char *const words[] = {"declare", "default", "include", "version"};
	for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
		if (nb_tok_is_kw(t, words[i]))
			return 1;
	return 0;
}


/* ---- loading a scene ---- */

static int load(const char *text, size_t len, const char *name,
		const struct nb_parse_options *opts, struct nb_scene **out, struct nb_error *err)
{
	struct nb_scene *scene = nb_scene_new();
	if (!scene) {
		err->status = NB_ERR_NOMEM;
		snprintf(err->message, sizeof err->message, "out of memory");
		return NB_ERR_NOMEM;
	}
	scene->version_given = 0; /* until the scene says #version */
	struct nb_parser p;
	int s = nb_parser_init(&p, scene, text, len, name, opts, err);
	while (!s) {
		struct nb_token t;
		s = nb_parser_next(&p, &t);
		if (s || t.kind == NB_TOK_EOF)
			break;
		if (legacy_directive(&t)) {
			/* POV-Ray still reads these four without their '#' between statements, with
			 * this warning (measured). */
			nb_parser_warning(&p, &t, "Should have '#' before '%s'.", t.text);
			nb_parser_unget(&p, &t);
			s = nb_directive(&p, &t);
			continue;
		}
		s = nb_grammar_statement(&p, &t);
	}
	if (!s && !nb_lang_of(&p)->version_given)
		nb_lang_message(&p, NB_MSG_WARNING,
				"This scene did not contain a #version directive. Please be aware that "
				"as of POV-Ray 3.7, unless already specified via an INI option, a "
				"#version is expected as the first declaration in a scene file.");
	if (!s)
		s = nb_grammar_finish(&p);
	int fs = nb_fileio_finish(&p, s == NB_OK);
	if (!s)
		s = fs;
	if (!s)
		s = nb_scene_prepare(scene, err);
	nb_parser_release(&p);
	if (s) {
		if (!err->status)
			err->status = s;
		if (!err->message[0])
			snprintf(err->message, sizeof err->message, "%s", nb_status_string(s));
		nb_scene_free(scene);
		return s;
	}
	*out = scene;
	return NB_OK;
}

int nb_scene_load_string(const char *text, const char *name, const struct nb_parse_options *opts,
			 struct nb_scene **out, struct nb_error *err)
{
	struct nb_error local;
	if (!err)
		err = &local;
	nb_error_clear(err);
	*out = NULL;
	if (!text)
		text = "";
	return load(text, strlen(text), name && name[0] ? name : "scene.pov", opts, out, err);
}

int nb_scene_load(const char *path, const struct nb_parse_options *opts,
		  struct nb_scene **out, struct nb_error *err)
{
	struct nb_error local;
	if (!err)
		err = &local;
	nb_error_clear(err);
	*out = NULL;
	char *text;
	size_t len;
	if (!path || read_file(path, &text, &len) != 0) {
		err->status = NB_ERR_IO;
		snprintf(err->file, sizeof err->file, "%s", path ? path : "");
		snprintf(err->message, sizeof err->message, "Cannot open input file %s: %s",
			 path ? path : "(null)", strerror(errno));
		return NB_ERR_IO;
	}
	int s = load(text, len, path, opts, out, err);
	free(text);
	return s;
}
