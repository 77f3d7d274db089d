/* arena.c: bump allocator (see arena.h). */
#include "core/arena.h"

#include <stdlib.h>
#include <string.h>

struct nb_arena_block {
	struct nb_arena_block *next;
	size_t used, cap;
	_Alignas(max_align_t) unsigned char data[];
};

enum { BLOCK_SIZE = 64 * 1024 };

void nb_arena_init(struct nb_arena *a) { a->head = NULL; }

void nb_arena_release(struct nb_arena *a)
{
	struct nb_arena_block *b = a->head;
	while (b) {
		struct nb_arena_block *next = b->next;
		free(b);
		b = next;
	}
	a->head = NULL;
}

void *nb_arena_alloc(struct nb_arena *a, size_t size)
{
	const size_t align = _Alignof(max_align_t);
	size = (size + align - 1) & ~(align - 1);
	if (size == 0)
		size = align;
	struct nb_arena_block *b = a->head;
	if (!b || b->cap - b->used < size) {
		size_t cap = size > BLOCK_SIZE ? size : BLOCK_SIZE;
		b = malloc(sizeof *b + cap);
		if (!b)
			return NULL;
		b->used = 0;
		b->cap = cap;
		b->next = a->head;
		a->head = b;
	}
	void *p = b->data + b->used;
	b->used += size;
	memset(p, 0, size);
	return p;
}

void *nb_arena_dup(struct nb_arena *a, const void *p, size_t size)
{
	void *q = nb_arena_alloc(a, size);
	if (q && size)
		memcpy(q, p, size);
	return q;
}

char *nb_arena_strdup(struct nb_arena *a, const char *s)
{
	return nb_arena_dup(a, s, strlen(s) + 1);
}
