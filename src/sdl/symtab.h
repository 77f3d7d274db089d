/* symtab.h (internal to src/sdl/): the identifiers a scene declares, in nested scopes.
 * Included by symtab.c and by language.h, through which the language layer's files use it.
 *
 * Scope 0 holds #declare'd (global) identifiers; each include file opens a scope of its
 * own for #local, closed at the end of the file, as in POV-Ray. Lookups see the innermost
 * declaration of a name. Names must be interned in one nb_strtab: they compare by pointer.
 *
 * Symbols live in the parse arena and are never freed before the parse ends, even after
 * #undef or the end of their scope: a token that points at a symbol's value stays valid
 * memory. The symbols of a macro call's scope are recycled when it returns
 * (nb_symtab_pop_free), so a loop that calls a macro does not grow the arena; by then no
 * token that is still to be used points at them (the language layer looks tokens up again
 * when it hands them out).
 */
#ifndef NB_SDL_SYMTAB_H
#define NB_SDL_SYMTAB_H

#include "core/arena.h"
#include "sdl/parser.h"

struct nb_symbol {
	const char *name;              /* interned */
	struct nb_value value;
	int level;                     /* scope it belongs to, 0 = global */
	struct nb_symbol *next;        /* hash chain */
	struct nb_symbol *scope_next;  /* next symbol of the same scope */
	struct nb_symbol *alias;       /* a macro parameter passed by reference: the caller's
	                                  symbol, which reads and assignments go to */
	const char *deprecated;        /* `#declare deprecated [once] "message" X = ...`: the
	                                  warning each use gives (once: only the first) */
	int deprecated_once, warned;
	int used;                      /* the scene has named it since it was declared
	                                  (nb_lang_resolve): reported for Declare= options */
};

struct nb_symtab {
	struct nb_arena *arena;
	struct nb_symbol **buckets;
	size_t n_buckets;
	struct nb_symbol **scopes; /* scopes[level]: that scope's symbols */
	int n_scopes, cap_scopes;
	struct nb_symbol *free_list; /* recycled symbols, chained by scope_next */
};

/* Starts with the global scope only. Returns 0, or -1 when out of memory. */
int nb_symtab_init(struct nb_symtab *st, struct nb_arena *arena);
void nb_symtab_release(struct nb_symtab *st);

/* Opens a scope (returns 0, or -1 when out of memory) / closes the innermost one, which
 * forgets its symbols. The global scope is never closed. */
int nb_symtab_push(struct nb_symtab *st);
void nb_symtab_pop(struct nb_symtab *st);
/* Closes the innermost scope like nb_symtab_pop and keeps its symbols for reuse by
 * nb_symtab_add (a macro call returning). */
void nb_symtab_pop_free(struct nb_symtab *st);
/* The innermost scope's level (0 when only the global scope is open). */
int nb_symtab_level(const struct nb_symtab *st);

/* The innermost visible symbol called `name`, or NULL. */
struct nb_symbol *nb_symtab_find(const struct nb_symtab *st, const char *name);
/* Adds a new symbol to scope `level` (which must be open), shadowing any other of that
 * name; its value is a float 0 until the caller sets it. NULL when out of memory. */
struct nb_symbol *nb_symtab_add(struct nb_symtab *st, int level, const char *name);
/* The symbol reads and assignments of `sym` reach: itself, or what its alias chain ends at. */
struct nb_symbol *nb_symtab_target(struct nb_symbol *sym);
/* Forgets one symbol (#undef). */
void nb_symtab_remove(struct nb_symtab *st, struct nb_symbol *sym);

#endif
