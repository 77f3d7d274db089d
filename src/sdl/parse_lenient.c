/* parse_lenient.c: nimbus --lenient (nb_parse_options.lenient): unsupported objects, object
 * modifiers and blocks are skipped with a located warning instead of stopping the parse. */
#include <stdio.h>
#include <string.h>

#include "sdl/grammar.h"
#include "sdl/language.h"

/* Bounds the nesting of a skipped block on hostile input. */
#define MAX_SKIP_DEPTH 10000

int nb_grammar_lenient(struct nb_parser *p)
{
	return nb_lang_of(p)->opts.lenient != 0;
}

/* The block that starts with the next token, '{' to its matching '}'. */
static int skip_block(struct nb_parser *p, const struct nb_token *kw)
{
	int depth = 0, rc;
	do {
		struct nb_token t;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (t.kind == NB_TOK_EOF)
			return nb_grammar_error(p, kw, NB_ERR_PARSE, "No matching } in '%s', End of File found instead.",
						kw->text);
		if (nb_tok_is_punct(&t, '{'))
			depth++;
		else if (nb_tok_is_punct(&t, '}'))
			depth--;
		if (depth > MAX_SKIP_DEPTH)
			return nb_grammar_error(p, &t, NB_ERR_PARSE, "Blocks nested too deeply.");
	} while (depth > 0);
	return NB_OK;
}

/* One warning per keyword, at its first place. */
static int warn_once(struct nb_parser *p, const struct nb_token *t)
{
	struct nb_grammar_state *g = nb_grammar_state_of(p);
	if (!g)
		return nb_grammar_nomem(p);
	for (int i = 0; i < g->n_lenient_warned; i++)
		if (strcmp(g->lenient_warned[i], t->text) == 0)
			return NB_OK;
	const char **a = nb_arena_alloc(p->arena, (size_t)(g->n_lenient_warned + 1) * sizeof *a);
	char *name = nb_arena_alloc(p->arena, strlen(t->text) + 1);
	if (!a || !name)
		return nb_grammar_nomem(p);
	if (g->n_lenient_warned)
		memcpy(a, g->lenient_warned, (size_t)g->n_lenient_warned * sizeof *a);
	strcpy(name, t->text);
	a[g->n_lenient_warned++] = name;
	g->lenient_warned = a;
	char msg[1200];
	snprintf(msg, sizeof msg, "%s:%d:%d: warning: %s is not supported; skipped",
		 t->pos.file ? t->pos.file : "", t->pos.line, t->pos.column, t->text);
	nb_lang_message(p, NB_MSG_WARNING, msg);
	return NB_OK;
}

int nb_grammar_skip_unsupported(struct nb_parser *p, const struct nb_token *t, int bare)
{
	struct nb_token next;
	int rc;
	if (!nb_grammar_lenient(p))
		return nb_grammar_unsupported(p, t);
	if ((rc = nb_parser_peek(p, &next)))
		return rc;
	if (nb_tok_is_punct(&next, '{'))
		rc = skip_block(p, t);
	else if (!bare)
		return nb_grammar_unsupported(p, t);
	return rc ? rc : warn_once(p, t);
}
