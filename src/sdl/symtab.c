/* symtab.c: scoped identifiers (see symtab.h). */
#include "sdl/symtab.h"

#include <stdint.h>
#include <stdlib.h>

enum { N_BUCKETS = 4096 };

static size_t bucket_of(const struct nb_symtab *st, const char *name)
{
	uintptr_t h = (uintptr_t)name;
	h ^= h >> 17;
	h *= 0x9E3779B97F4A7C15u;
	return (size_t)(h >> 20) & (st->n_buckets - 1);
}

int nb_symtab_init(struct nb_symtab *st, struct nb_arena *arena)
{
	st->arena = arena;
	st->n_buckets = N_BUCKETS;
	st->buckets = calloc(st->n_buckets, sizeof *st->buckets);
	st->cap_scopes = 8;
	st->scopes = calloc((size_t)st->cap_scopes, sizeof *st->scopes);
	st->n_scopes = 1;
	st->free_list = NULL;
	if (!st->buckets || !st->scopes) {
		nb_symtab_release(st);
		return -1;
	}
	return 0;
}

void nb_symtab_release(struct nb_symtab *st)
{
	free(st->buckets);
	free(st->scopes);
	st->buckets = NULL;
	st->scopes = NULL;
	st->n_scopes = st->cap_scopes = 0;
}

int nb_symtab_push(struct nb_symtab *st)
{
	if (st->n_scopes == st->cap_scopes) {
		int cap = st->cap_scopes * 2;
		struct nb_symbol **s = realloc(st->scopes, (size_t)cap * sizeof *s);
		if (!s)
			return -1;
		st->scopes = s;
		st->cap_scopes = cap;
	}
	st->scopes[st->n_scopes++] = NULL;
	return 0;
}

static void unlink_symbol(struct nb_symtab *st, struct nb_symbol *sym)
{
	struct nb_symbol **pp = &st->buckets[bucket_of(st, sym->name)];
	while (*pp && *pp != sym)
		pp = &(*pp)->next;
	if (*pp)
		*pp = sym->next;
	sym->next = NULL;
}

static void pop(struct nb_symtab *st, int recycle)
{
	if (st->n_scopes <= 1)
		return;
	struct nb_symbol *s = st->scopes[--st->n_scopes], *next;
	for (; s; s = next) {
		next = s->scope_next;
		if (s->level >= 0)
			unlink_symbol(st, s);
		if (recycle) {
			s->scope_next = st->free_list;
			st->free_list = s;
		}
	}
}

void nb_symtab_pop(struct nb_symtab *st) { pop(st, 0); }

void nb_symtab_pop_free(struct nb_symtab *st) { pop(st, 1); }

int nb_symtab_level(const struct nb_symtab *st) { return st->n_scopes - 1; }

struct nb_symbol *nb_symtab_find(const struct nb_symtab *st, const char *name)
{
	/* Newer symbols sit first in a chain, and a new one is only ever added to the
	 * innermost scope or, for a name not yet visible at all, to the global one, so the
	 * first match is the innermost declaration. */
	for (struct nb_symbol *s = st->buckets[bucket_of(st, name)]; s; s = s->next)
		if (s->name == name)
			return s;
	return NULL;
}

struct nb_symbol *nb_symtab_add(struct nb_symtab *st, int level, const char *name)
{
	if (level < 0 || level >= st->n_scopes)
		return NULL;
	struct nb_symbol *s = st->free_list;
	if (s) {
		st->free_list = s->scope_next;
		*s = (struct nb_symbol){0};
	} else if (!(s = nb_arena_alloc(st->arena, sizeof *s))) {
		return NULL;
	}
	size_t b = bucket_of(st, name);
	s->name = name;
	s->level = level;
	s->value.kind = NB_VAL_FLOAT;
	s->alias = NULL;
	s->next = st->buckets[b];
	st->buckets[b] = s;
	s->scope_next = st->scopes[level];
	st->scopes[level] = s;
	return s;
}

struct nb_symbol *nb_symtab_target(struct nb_symbol *sym)
{
	while (sym && sym->alias)
		sym = sym->alias;
	return sym;
}

void nb_symtab_remove(struct nb_symtab *st, struct nb_symbol *sym)
{
	unlink_symbol(st, sym);
	sym->level = -1; /* so closing its scope does not look for it again */
}
