/* arena.h: bump allocation for data that lives exactly as long as its owner (a scene, a
 * parse). Everything allocated from an arena is freed at once by nb_arena_release. */
#ifndef NB_ARENA_H
#define NB_ARENA_H

#include <stddef.h>

struct nb_arena_block;

struct nb_arena {
	struct nb_arena_block *head;
};

void nb_arena_init(struct nb_arena *a);
void nb_arena_release(struct nb_arena *a);
/* Returns zeroed memory aligned for any type, or NULL when out of memory. */
void *nb_arena_alloc(struct nb_arena *a, size_t size);
/* Copies `size` bytes into the arena. */
void *nb_arena_dup(struct nb_arena *a, const void *p, size_t size);
char *nb_arena_strdup(struct nb_arena *a, const char *s);

#endif
