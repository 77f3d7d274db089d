/* lexer.c: POV-Ray 3.7 tokens from a source text (see lexer.h).
 *
 * The rules follow POV-Ray's tokenizer as measured with POV-Ray 3.7.0: numbers are
 * digits [. digits] [e [+-] digits] or . digits; a '.' not followed by a digit is the
 * period operator; `//` runs to the end of the line and `/ * ... * /` comments nest;
 * strings may span lines; tab, CR, ^Z and NUL are blanks; any other control character or
 * byte above 127 outside strings and comments is an error.
 */
#include "sdl/lexer.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- string table ---- */

struct nb_strent {
	struct nb_strent *next;
	size_t len;
	char text[]; /* NUL-terminated */
};

static size_t hash_bytes(const char *s, size_t n)
{
	size_t h = 1469598103934665603u; /* FNV-1a */
	for (size_t i = 0; i < n; i++)
		h = (h ^ (unsigned char)s[i]) * 1099511628211u;
	return h;
}

int nb_strtab_init(struct nb_strtab *t, struct nb_arena *arena)
{
	t->arena = arena;
	t->count = 0;
	t->n_buckets = 1024;
	t->buckets = calloc(t->n_buckets, sizeof *t->buckets);
	return t->buckets ? 0 : -1;
}

void nb_strtab_release(struct nb_strtab *t)
{
	free(t->buckets);
	t->buckets = NULL;
	t->n_buckets = t->count = 0;
}

/* Doubles the bucket array when the table gets crowded; failure only costs speed. */
static void strtab_grow(struct nb_strtab *t)
{
	size_t n = t->n_buckets * 2;
	struct nb_strent **b = calloc(n, sizeof *b);
	if (!b)
		return;
	for (size_t i = 0; i < t->n_buckets; i++) {
		struct nb_strent *e = t->buckets[i];
		while (e) {
			struct nb_strent *next = e->next;
			size_t h = hash_bytes(e->text, e->len) & (n - 1);
			e->next = b[h];
			b[h] = e;
			e = next;
		}
	}
	free(t->buckets);
	t->buckets = b;
	t->n_buckets = n;
}

const char *nb_strtab_intern(struct nb_strtab *t, const char *s, size_t n)
{
	size_t h = hash_bytes(s, n) & (t->n_buckets - 1);
	for (struct nb_strent *e = t->buckets[h]; e; e = e->next)
		if (e->len == n && memcmp(e->text, s, n) == 0)
			return e->text;
	struct nb_strent *e = nb_arena_alloc(t->arena, sizeof *e + n + 1);
	if (!e)
		return NULL;
	e->len = n;
	memcpy(e->text, s, n);
	e->text[n] = '\0';
	e->next = t->buckets[h];
	t->buckets[h] = e;
	if (++t->count > t->n_buckets * 2)
		strtab_grow(t);
	return e->text;
}

/* ---- positions and errors ---- */

void nb_source_line(const struct nb_source *src, int line, char *buf, size_t n)
{
	if (n == 0)
		return;
	buf[0] = '\0';
	if (!src || line < 1)
		return;
	const char *p = src->text, *end = src->text + src->len;
	for (int l = 1; l < line && p < end; p++)
		if (*p == '\n')
			l++;
	size_t k = 0;
	while (p < end && *p != '\n' && *p != '\r' && k + 1 < n) {
		buf[k++] = *p ? *p : ' ';
		p++;
	}
	buf[k] = '\0';
}

int nb_source_error(struct nb_error *err, int status, const struct nb_source *src, int line,
		    int col, const char *fmt, ...)
{
	err->status = status;
	snprintf(err->file, sizeof err->file, "%s", src ? src->name : "");
	err->line = line;
	err->column = col;
	nb_source_line(src, line, err->source_line, sizeof err->source_line);
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(err->message, sizeof err->message, fmt, ap);
	va_end(ap);
	return status;
}

/* ---- reading characters ---- */

static int peekc(const struct nb_lexer *lx, size_t ahead)
{
	size_t i = lx->pos + ahead;
	return i < lx->src->len ? (unsigned char)lx->src->text[i] : EOF;
}

static int getc_lx(struct nb_lexer *lx)
{
	if (lx->pos >= lx->src->len)
		return EOF;
	int c = (unsigned char)lx->src->text[lx->pos++];
	if (c == '\n') {
		lx->line++;
		lx->col = 1;
	} else {
		lx->col++;
	}
	return c;
}

void nb_lexer_init(struct nb_lexer *lx, const struct nb_source *src)
{
	lx->src = src;
	lx->pos = 0;
	lx->line = 1;
	lx->col = 1;
	/* POV-Ray skips bytes above 127 at the very start (a UTF-8 byte-order mark). */
	while (lx->pos < src->len && (unsigned char)src->text[lx->pos] > 127)
		lx->pos++;
}

static int lex_error(struct nb_lexer *lx, struct nb_error *err, int line, int col,
		     const char *msg)
{
	return nb_source_error(err, NB_ERR_PARSE, lx->src, line, col, "%s", msg);
}

/* Skips blanks and comments. Returns NB_OK or an error for an unclosed comment. */
static int skip_blanks(struct nb_lexer *lx, struct nb_error *err)
{
	for (;;) {
		int c = peekc(lx, 0);
		if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f' ||
		    c == 0 || c == 0x1a) {
			getc_lx(lx);
		} else if (c == '/' && peekc(lx, 1) == '/') {
			while ((c = getc_lx(lx)) != EOF && c != '\n')
				;
		} else if (c == '/' && peekc(lx, 1) == '*') {
			int line = lx->line, col = lx->col, depth = 0;
			do {
				c = getc_lx(lx);
				if (c == EOF)
					return lex_error(lx, err, line, col, "No */ closing comment found.");
				if (c == '/' && peekc(lx, 0) == '*') {
					getc_lx(lx);
					depth++;
				} else if (c == '*' && peekc(lx, 0) == '/') {
					getc_lx(lx);
					depth--;
				}
			} while (depth > 0);
		} else {
			return NB_OK;
		}
	}
}

/* ---- tokens ---- */

static int lex_number(struct nb_lexer *lx, struct nb_strtab *strs, struct nb_token *t,
		      struct nb_error *err)
{
	size_t start = lx->pos;
	int phase = 1;
	/* POV-Ray's phases: 1 integer part, 2 fraction, 3 after 'e', 4 exponent digits. */
	for (;;) {
		int c = peekc(lx, 0);
		if (c == '.' && phase > 1)
			return lex_error(lx, err, lx->line, lx->col,
					 "Unexpected additional '.' in floating-point number");
		if (isdigit(c))
			phase = phase == 3 ? 4 : phase;
		else if (c == '.' && phase == 1)
			phase = 2;
		else if ((c == 'e' || c == 'E') && phase <= 2)
			phase = 3;
		else if ((c == '+' || c == '-') && phase == 3)
			phase = 4;
		else
			break;
		getc_lx(lx);
	}
	t->kind = NB_TOK_NUMBER;
	t->text = nb_strtab_intern(strs, lx->src->text + start, lx->pos - start);
	if (!t->text)
		return nb_source_error(err, NB_ERR_NOMEM, lx->src, t->pos.line, t->pos.column,
				       "out of memory");
	/* The interned copy ends at the token, so strtod cannot read on into "0x..." text. */
	t->number = strtod(t->text, NULL);
	return NB_OK;
}

/* Appends the UTF-8 encoding of code point u. */
static size_t put_utf8(char *o, unsigned u)
{
	if (u < 0x80) {
		o[0] = (char)u;
		return 1;
	}
	if (u < 0x800) {
		o[0] = (char)(0xC0 | (u >> 6));
		o[1] = (char)(0x80 | (u & 0x3F));
		return 2;
	}
	o[0] = (char)(0xE0 | (u >> 12));
	o[1] = (char)(0x80 | ((u >> 6) & 0x3F));
	o[2] = (char)(0x80 | (u & 0x3F));
	return 3;
}

/* Decodes the escape whose letter is s[i] (the backslash is s[i-1]) into o. Returns the
 * bytes written, or -1 for an escape POV-Ray rejects; *used = letters consumed. */
static int decode_escape(const char *s, size_t n, size_t i, char *o, size_t *used)
{
	static const char from[] = "abfnrtv\\'\"", to[] = "\a\b\f\n\r\t\v\\'\"";
	*used = 1;
	if (i >= n)
		return -1;
	const char *k = s[i] ? strchr(from, s[i]) : NULL;
	if (k) {
		o[0] = to[k - from];
		return 1;
	}
	if (s[i] != 'u' || n - i < 5)
		return -1;
	unsigned u = 0;
	for (size_t d = 1; d <= 4; d++) {
		int c = (unsigned char)s[i + d];
		if (!isxdigit(c))
			return -1;
		u = u * 16 + (unsigned)(isdigit(c) ? c - '0' : tolower(c) - 'a' + 10);
	}
	*used = 5;
	return (int)put_utf8(o, u);
}

static int lex_string(struct nb_lexer *lx, struct nb_strtab *strs, enum nb_lex_mode mode,
		      struct nb_token *t, struct nb_error *err)
{
	getc_lx(lx); /* the opening quote */
	size_t start = lx->pos;
	int c;
	while ((c = getc_lx(lx)) != '"') {
		if (c == EOF)
			return lex_error(lx, err, t->pos.line, t->pos.column, "No end quote for string.");
		if (c == '\\') {
			int d = getc_lx(lx);
			if (d == EOF)
				return lex_error(lx, err, t->pos.line, t->pos.column,
						 "No end quote for string.");
			if (d == '\n' || d == '\r')
				return lex_error(lx, err, t->pos.line, t->pos.column,
						 "Unterminated string literal.");
		}
	}
	t->kind = NB_TOK_STRING;
	const char *s = lx->src->text + start;
	size_t n = lx->pos - 1 - start;
	if (mode == NB_LEX_SKIP) {
		t->text = "";
		return NB_OK;
	}
	/* Decoded text is never longer than the literal. */
	char *buf = malloc(n + 1);
	if (!buf)
		return nb_source_error(err, NB_ERR_NOMEM, lx->src, t->pos.line, t->pos.column,
				       "out of memory");
	size_t k = 0;
	for (size_t i = 0; i < n; i++) {
		if (s[i] != '\\') {
			buf[k++] = s[i] ? s[i] : ' ';
		} else if (mode == NB_LEX_PATH) {
			/* POV-Ray keeps backslashes in file names, except before a quote. */
			if (s[i + 1] == '"')
				i++;
			buf[k++] = s[i];
		} else {
			size_t used;
			int w = decode_escape(s, n, i + 1, buf + k, &used);
			if (w < 0) {
				free(buf);
				return lex_error(lx, err, t->pos.line, t->pos.column,
						 "Illegal escape sequence in string.");
			}
			k += (size_t)w;
			i += used;
		}
	}
	t->text = nb_strtab_intern(strs, buf, k);
	free(buf);
	if (!t->text)
		return nb_source_error(err, NB_ERR_NOMEM, lx->src, t->pos.line, t->pos.column,
				       "out of memory");
	return NB_OK;
}

static int lex_word(struct nb_lexer *lx, struct nb_strtab *strs, enum nb_lex_mode mode,
		    struct nb_token *t, struct nb_error *err)
{
	size_t start = lx->pos;
	while (isalnum(peekc(lx, 0)) || peekc(lx, 0) == '_')
		getc_lx(lx);
	const char *s = lx->src->text + start;
	size_t n = lx->pos - start;
	const struct nb_keyword *k = nb_keyword_find(s, n);
	if (k) {
		t->kind = NB_TOK_KEYWORD;
		t->text = k->name;
		return NB_OK;
	}
	t->kind = NB_TOK_IDENT;
	if (mode == NB_LEX_SKIP) {
		t->text = "";
		return NB_OK;
	}
	t->text = nb_strtab_intern(strs, s, n);
	if (!t->text)
		return nb_source_error(err, NB_ERR_NOMEM, lx->src, t->pos.line, t->pos.column,
				       "out of memory");
	return NB_OK;
}

/* Punctuation that POV-Ray tokenizes; the less usual ones (@ $ ` \ ^ % ~ ') only ever
 * reach the grammar as "found instead" errors, as in POV-Ray. */
static const char *punct_text(int c)
{
	static const char chars[] = "{}<>()[],;=+-*/?:!.&|#@$`\\^%~'";
	static const char *const texts[] = {
		"{", "}", "<", ">", "(", ")", "[", "]", ",", ";", "=", "+", "-", "*", "/", "?",
		":", "!", ".", "&", "|", "#", "@", "$", "`", "\\", "^", "%", "~", "'"};
	const char *k = c ? strchr(chars, c) : NULL;
	return k ? texts[k - chars] : NULL;
}

static int lex_punct(struct nb_lexer *lx, struct nb_token *t, struct nb_error *err)
{
	int c = peekc(lx, 0), c2 = peekc(lx, 1);
	t->kind = NB_TOK_PUNCT;
	if (c2 == '=' && (c == '<' || c == '>' || c == '!')) {
		getc_lx(lx);
		getc_lx(lx);
		t->punct = c == '<' ? NB_PUNCT_LE : c == '>' ? NB_PUNCT_GE : NB_PUNCT_NE;
		t->text = c == '<' ? "<=" : c == '>' ? ">=" : "!=";
		return NB_OK;
	}
	const char *s = punct_text(c);
	if (!s) {
		char msg[64];
		snprintf(msg, sizeof msg, "Illegal character in input file, value is %02x.", c);
		return lex_error(lx, err, lx->line, lx->col, msg);
	}
	getc_lx(lx);
	t->punct = c;
	t->text = s;
	return NB_OK;
}

int nb_lexer_next(struct nb_lexer *lx, struct nb_strtab *strs, enum nb_lex_mode mode,
		  struct nb_token *t, struct nb_error *err)
{
	int status = skip_blanks(lx, err);
	*t = (struct nb_token){0};
	t->pos.file = lx->src->name;
	t->pos.line = lx->line;
	t->pos.column = lx->col;
	if (status)
		return status;
	int c = peekc(lx, 0);
	if (c == EOF) {
		t->kind = NB_TOK_EOF;
		t->text = "";
		return NB_OK;
	}
	if (isdigit(c) || (c == '.' && isdigit(peekc(lx, 1))))
		return lex_number(lx, strs, t, err);
	if (isalpha(c) || c == '_')
		return lex_word(lx, strs, mode, t, err);
	if (c == '"')
		return lex_string(lx, strs, mode, t, err);
	return lex_punct(lx, t, err);
}
