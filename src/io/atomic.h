/* atomic.h (internal to src/io/): writing a file so that readers only ever see a complete
 * file or none.
 *
 * nb_atomic_open creates a temporary file in the target's own folder (so the final rename
 * stays on one file system and is atomic); the writer fills it through `fp`;
 * nb_atomic_commit closes it, checking every error a buffered or delayed write can report,
 * and renames it over the target. On any failure, and on nb_atomic_abort, the temporary is
 * removed, so a failed write leaves neither a partial target nor a stray temporary.
 *
 * The temporary is created with mode 0666 filtered by the umask, like fopen(path, "w"),
 * so the final file has the permissions a user expects. Not thread-safe per object; any
 * number of objects may be in use at once.
 */
#ifndef NB_IO_ATOMIC_H
#define NB_IO_ATOMIC_H

#include <stdio.h>
#include "nimbus/nimbus.h"

struct nb_atomic {
	FILE *fp;  /* open for binary writing between open and commit/abort */
	char *path; /* the target; owned */
	char *tmp;  /* the temporary beside it; owned */
};

/* Creates the temporary for `path`. On success a->fp is ready; on failure nothing is left
 * on disk, `a` holds no resources and `err` names the folder or file (NB_ERR_IO or
 * NB_ERR_NOMEM). */
int nb_atomic_open(struct nb_atomic *a, const char *path, struct nb_error *err);

/* Flushes, syncs and closes a->fp, then renames the temporary to the target. Whatever the
 * outcome, `a` holds no resources afterwards; on failure the temporary is removed and the
 * target is untouched. A writer that closed a->fp itself must set it to NULL first. */
int nb_atomic_commit(struct nb_atomic *a, struct nb_error *err);

/* Closes and removes the temporary. Safe to call on a committed or never-opened (zeroed)
 * object. */
void nb_atomic_abort(struct nb_atomic *a);

/* Removes the temporaries left beside `path` by writers that died before committing (a
 * killed process): files named as nb_atomic_open names them for `path` whose process id
 * no longer belongs to a running process. Temporaries of running processes, this one
 * included, are left alone. Returns how many were removed (0 when the folder cannot be
 * read). */
int nb_atomic_remove_stale(const char *path);

#endif
