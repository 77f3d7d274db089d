/* test_lexer.c: POV-Ray tokens from src/sdl/lexer.c and the reserved-word table.
 * Error wordings are POV-Ray 3.7.0's, copied from its messages for the same input. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sdl/lexer.h"
#include "tap.h"

struct lex {
	struct nb_arena arena;
	struct nb_strtab strs;
	struct nb_source src;
	struct nb_lexer lx;
	struct nb_error err;
};

static void lex_open(struct lex *l, const char *text)
{
	nb_arena_init(&l->arena);
	nb_strtab_init(&l->strs, &l->arena);
	l->src = (struct nb_source){.name = "t.pov", .dir = "", .text = (char *)text,
				    .len = strlen(text)};
	nb_lexer_init(&l->lx, &l->src);
	nb_error_clear(&l->err);
}

static void lex_close(struct lex *l)
{
	nb_strtab_release(&l->strs);
	nb_arena_release(&l->arena);
}

static int next(struct lex *l, struct nb_token *t)
{
	return nb_lexer_next(&l->lx, &l->strs, NB_LEX_NORMAL, t, &l->err);
}

/* The last lex_all's tokens point into its arena, so it stays open until the next call. */
static struct lex cur;
static int cur_open;

/* Lexes all of `text`; returns the status of the first error (or NB_OK). */
static int lex_all(const char *text, struct nb_token *toks, int max, int *n, struct nb_error *err)
{
	if (cur_open)
		lex_close(&cur);
	lex_open(&cur, text);
	cur_open = 1;
	int s = NB_OK;
	*n = 0;
	while (*n < max) {
		s = next(&cur, &toks[*n]);
		if (s || toks[*n].kind == NB_TOK_EOF)
			break;
		(*n)++;
	}
	*err = cur.err;
	return s;
}

static void test_keyword_table(void)
{
	int sorted = 1, found = 1;
	for (size_t i = 1; i < nb_n_keywords; i++)
		if (strcmp(nb_keywords[i - 1].name, nb_keywords[i].name) >= 0)
			sorted = 0;
	for (size_t i = 0; i < nb_n_keywords; i++)
		if (nb_keyword_find(nb_keywords[i].name, strlen(nb_keywords[i].name)) != &nb_keywords[i])
			found = 0;
	tap_ok(sorted, "reserved words sorted and unique");
	tap_ok(found, "every reserved word is found");
	/* 498 words make `#declare word = 1;` fail in POV-Ray 3.7.0.10. */
	tap_ok(nb_n_keywords == 498, "498 reserved words (got %zu)", nb_n_keywords);
	tap_ok(nb_keyword_find("isosurface", 10) && nb_keyword_find("aa_level", 8) &&
	       nb_keyword_find("z", 1) && nb_keyword_find("xyz", 3), "isosurface, aa_level, z, xyz are reserved");
	/* POV-Ray predeclares these as identifiers; they are not reserved words. */
	tap_ok(!nb_keyword_find("clock_delta", 11) && !nb_keyword_find("image_width", 11) &&
	       !nb_keyword_find("blend_mode", 10) && !nb_keyword_find("sphere_", 7) &&
	       !nb_keyword_find("spher", 5), "clock_delta, image_width, blend_mode, sphere_ are not");
	const struct nb_keyword *k = nb_keyword_find("sin", 3);
	tap_ok(k && k->cls == NB_KWC_FLOAT_FN && k->id == NB_KW_SIN, "sin is a float function");
	k = nb_keyword_find("vcross", 6);
	tap_ok(k && k->cls == NB_KWC_VECTOR_FN, "vcross is a vector function");
	k = nb_keyword_find("rgbt", 4);
	tap_ok(k && k->cls == NB_KWC_COLOR, "rgbt is a color keyword");
	k = nb_keyword_find("sqr", 3);
	tap_ok(k && k->cls == NB_KWC_PLAIN, "sqr is a plain keyword in 3.7 (not usable in expressions)");
}

static void test_numbers(void)
{
	struct nb_token t[16];
	struct nb_error err;
	int n;
	int s = lex_all("1 1.5 .5 1e-3 1.e3 2E+2 007 12.25e1 3. 1e", t, 16, &n, &err);
	static const double want[] = {1, 1.5, .5, 1e-3, 1e3, 200, 7, 122.5, 3, 1};
	int ok = s == NB_OK && n == 10;
	for (int i = 0; ok && i < 10; i++)
		ok = t[i].kind == NB_TOK_NUMBER && t[i].number == want[i];
	tap_ok(ok, "numbers 1 1.5 .5 1e-3 1.e3 2E+2 007 12.25e1 3. 1e");

	s = lex_all("0x10", t, 16, &n, &err);
	tap_ok(s == NB_OK && n == 2 && t[0].number == 0 && t[1].kind == NB_TOK_IDENT,
	       "0x10 is 0 then the identifier x10 (no hex)");
	s = lex_all("1e400 .x", t, 16, &n, &err);
	tap_ok(s == NB_OK && n == 3 && t[0].number > 1e308 && nb_tok_is_punct(&t[1], '.'),
	       "1e400 is infinite; '.' before a letter is the period");

	s = lex_all("a = 1.5.3;", t, 16, &n, &err);
	tap_ok(s == NB_ERR_PARSE &&
	       !strcmp(err.message, "Unexpected additional '.' in floating-point number") &&
	       err.line == 1 && err.column == 8, "1.5.3: POV-Ray's error at the second '.' (col %d)",
	       err.column);
}

static void test_strings(void)
{
	struct lex l;
	struct nb_token t;
	lex_open(&l, "\"a\\tb\\\\c\\\"d\\'e\\nf\" \"\\u0041\\u00e9\" \"two\nlines\"");
	int s = next(&l, &t);
	tap_ok(!s && t.kind == NB_TOK_STRING && !strcmp(t.text, "a\tb\\c\"d'e\nf"),
	       "escapes \\t \\\\ \\\" \\' \\n decoded");
	s = next(&l, &t);
	tap_ok(!s && !strcmp(t.text, "A\xc3\xa9"), "\\u0041\\u00e9 is A and UTF-8 e-acute");
	s = next(&l, &t);
	tap_ok(!s && !strcmp(t.text, "two\nlines"), "a string may span lines");
	lex_close(&l);

	lex_open(&l, "\"C:\\dir\\x.inc\"");
	s = nb_lexer_next(&l.lx, &l.strs, NB_LEX_PATH, &t, &l.err);
	tap_ok(!s && !strcmp(t.text, "C:\\dir\\x.inc"), "file names keep their backslashes");
	lex_close(&l);

	lex_open(&l, "x \"bad \\q escape\"");
	next(&l, &t);
	s = next(&l, &t);
	tap_ok(s == NB_ERR_PARSE && !strcmp(l.err.message, "Illegal escape sequence in string.") &&
	       l.err.column == 3, "\\q: Illegal escape sequence in string.");
	lex_close(&l);

	lex_open(&l, "\"bad \\q escape\" \"open");
	s = nb_lexer_next(&l.lx, &l.strs, NB_LEX_SKIP, &t, &l.err);
	tap_ok(!s && t.kind == NB_TOK_STRING, "a bad escape is no error while skipping");
	s = nb_lexer_next(&l.lx, &l.strs, NB_LEX_SKIP, &t, &l.err);
	tap_ok(s == NB_ERR_PARSE && !strcmp(l.err.message, "No end quote for string.") &&
	       l.err.line == 1 && l.err.column == 17, "an unclosed string is an error even then");
	lex_close(&l);

	lex_open(&l, "\"ab\\\ncd\"");
	s = next(&l, &t);
	tap_ok(s == NB_ERR_PARSE && !strcmp(l.err.message, "Unterminated string literal."),
	       "backslash-newline: Unterminated string literal.");
	lex_close(&l);
}

static void test_words_and_punct(void)
{
	struct nb_token t[40];
	struct nb_error err;
	int n;
	int s = lex_all("sphere Sphere _x x1 union", t, 40, &n, &err);
	tap_ok(!s && n == 5 && t[0].kind == NB_TOK_KEYWORD && !strcmp(t[0].text, "sphere") &&
	       t[1].kind == NB_TOK_IDENT && !strcmp(t[1].text, "Sphere") &&
	       t[2].kind == NB_TOK_IDENT && t[3].kind == NB_TOK_IDENT && t[4].kind == NB_TOK_KEYWORD,
	       "keywords are lower case; others are identifiers");

	s = lex_all("<= >= != < > = ! { } ( ) [ ] , ; + - * / ? : . & | # @", t, 40, &n, &err);
	static const int want[] = {NB_PUNCT_LE, NB_PUNCT_GE, NB_PUNCT_NE, '<', '>', '=', '!', '{',
				   '}', '(', ')', '[', ']', ',', ';', '+', '-', '*', '/', '?',
				   ':', '.', '&', '|', '#', '@'};
	int ok = !s && n == 26;
	for (int i = 0; ok && i < n; i++)
		ok = t[i].kind == NB_TOK_PUNCT && t[i].punct == want[i];
	tap_ok(ok, "punctuation and the two-character operators");
	s = lex_all("a<=b", t, 40, &n, &err);
	tap_ok(!s && n == 3 && t[1].punct == NB_PUNCT_LE && !strcmp(t[1].text, "<="), "a<=b");

	s = lex_all("a \x01", t, 40, &n, &err);
	tap_ok(s == NB_ERR_PARSE && !strcmp(err.message, "Illegal character in input file, value is 01.")
	       && err.column == 3, "control character: POV-Ray's message");
	s = lex_all("a\t\r\x1a b", t, 40, &n, &err);
	tap_ok(!s && n == 2, "tab, CR and ^Z are blanks");
}

static void test_comments_positions(void)
{
	struct nb_token t[16];
	struct nb_error err;
	int n;
	int s = lex_all("a // line comment\n/* block /* nested */ still */ b\n\tc", t, 16, &n, &err);
	tap_ok(!s && n == 3 && !strcmp(t[1].text, "b") && t[1].pos.line == 2 && t[1].pos.column == 32 &&
	       t[2].pos.line == 3 && t[2].pos.column == 2, "comments nest; positions are 1-based");
	s = lex_all("a\n  /* never /* closed */\n b", t, 16, &n, &err);
	tap_ok(s == NB_ERR_PARSE && !strcmp(err.message, "No */ closing comment found.") &&
	       err.line == 2 && err.column == 3 && !strcmp(err.source_line, "  /* never /* closed */"),
	       "unclosed comment: message, position of its start, source line");
	s = lex_all("a // comment to EOF", t, 16, &n, &err);
	tap_ok(!s && n == 1, "a line comment may end the file");

	struct lex l;
	lex_open(&l, "\xEF\xBB\xBF" "foo");
	struct nb_token tk;
	next(&l, &tk);
	tap_ok(tk.kind == NB_TOK_IDENT && tk.pos.column == 1, "UTF-8 byte-order mark skipped");
	next(&l, &tk);
	int eof1 = tk.kind == NB_TOK_EOF;
	next(&l, &tk);
	tap_ok(eof1 && tk.kind == NB_TOK_EOF, "EOF repeats");
	lex_close(&l);

	char buf[16];
	struct nb_source src = {.name = "s", .text = "one\ntwo\r\nthree", .len = 14};
	nb_source_line(&src, 2, buf, sizeof buf);
	int ok = !strcmp(buf, "two");
	nb_source_line(&src, 3, buf, sizeof buf);
	ok = ok && !strcmp(buf, "three");
	nb_source_line(&src, 9, buf, sizeof buf);
	tap_ok(ok && buf[0] == '\0', "source lines by number");
}

static void test_strtab(void)
{
	struct nb_arena a;
	struct nb_strtab st;
	nb_arena_init(&a);
	nb_strtab_init(&st, &a);
	const char *x = nb_strtab_intern(&st, "abc", 3);
	const char *y = nb_strtab_intern(&st, "abcdef", 3);
	int ok = x == y;
	char name[16];
	for (int i = 0; i < 20000 && ok; i++) { /* grows the table */
		snprintf(name, sizeof name, "n%d", i);
		ok = nb_strtab_intern(&st, name, strlen(name)) != NULL;
	}
	ok = ok && nb_strtab_intern(&st, "abc", 3) == x && !strcmp(nb_strtab_intern(&st, "n77", 3), "n77");
	tap_ok(ok, "interned strings compare by pointer, also after growth");
	nb_strtab_release(&st);
	nb_arena_release(&a);
}

int main(void)
{
	test_keyword_table();
	test_numbers();
	test_strings();
	test_words_and_punct();
	test_comments_positions();
	test_strtab();
	if (cur_open)
		lex_close(&cur);
	return tap_done();
}
