/* atomic.c: temporary file beside the target, renamed into place on success (atomic.h). */
#include "io/atomic.h"
#include "core/error.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>


/* The folder part of `path` for messages: "." when it has none. */
static void folder_of(const char *path, char *out, size_t n)
{
	const char *slash = strrchr(path, '/');
	if (!slash)
		snprintf(out, n, ".");
	else if (slash == path)
		snprintf(out, n, "/");
	else
		snprintf(out, n, "%.*s", (int)(slash - path), path);
}

/* "dir/.name.tmp-PID-N" beside "dir/name": hidden, so a half-written file does not show up
 * in a listing of rendered images, and unique per process and attempt. */
static char *temp_name(const char *path, unsigned long salt)
{
	const char *slash = strrchr(path, '/');
	size_t dir_len = slash ? (size_t)(slash - path) + 1 : 0;
	size_t n = strlen(path) + 64;
	char *tmp = malloc(n);
	if (tmp)
		snprintf(tmp, n, "%.*s.%s.tmp-%ld-%lx", (int)dir_len, path, path + dir_len,
			 (long)getpid(), salt);
	return tmp;
}

static unsigned long make_salt(const void *obj, int attempt)
{
	struct timespec ts;
	clock_gettime(CLOCK_REALTIME, &ts);
	return (unsigned long)ts.tv_nsec ^ ((unsigned long)(uintptr_t)obj << 8) ^
	       ((unsigned long)attempt * 2654435761u);
}

int nb_atomic_open(struct nb_atomic *a, const char *path, struct nb_error *err)
{
	memset(a, 0, sizeof *a);
	if (!path || !*path)
		return nb_error_set(err, NB_ERR_INVALID, "no output file name given");
	if (path[strlen(path) - 1] == '/')
		return nb_error_set(err, NB_ERR_INVALID, "'%s' names a folder, not a file", path);
	a->path = strdup(path);
	if (!a->path)
		return nb_error_set(err, NB_ERR_NOMEM, "out of memory");
	int fd = -1;
	for (int attempt = 0; attempt < 100 && fd < 0; attempt++) {
		free(a->tmp);
		a->tmp = temp_name(path, make_salt(a, attempt));
		if (!a->tmp)
			break;
		fd = open(a->tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
		if (fd < 0 && errno != EEXIST)
			break;
	}
	if (fd < 0) {
		int e = errno;
		char dir[512];
		folder_of(path, dir, sizeof dir);
		int status = a->tmp ? NB_ERR_IO : NB_ERR_NOMEM;
		free(a->tmp);
		free(a->path);
		memset(a, 0, sizeof *a);
		if (status == NB_ERR_NOMEM)
			return nb_error_set(err, status, "out of memory");
		return nb_error_set(err, status, "cannot write to folder '%s': %s", dir, strerror(e));
	}
	a->fp = fdopen(fd, "wb");
	if (!a->fp) {
		int e = errno;
		close(fd);
		nb_atomic_abort(a);
		return nb_error_set(err, NB_ERR_IO, "cannot write '%s': %s", path, strerror(e));
	}
	return NB_OK;
}

static void release(struct nb_atomic *a)
{
	free(a->tmp);
	free(a->path);
	memset(a, 0, sizeof *a);
}

int nb_atomic_commit(struct nb_atomic *a, struct nb_error *err)
{
	int e = 0;
	if (a->fp) {
		/* A full disk often shows only at flush, fsync or close time, so each is checked. */
		if (fflush(a->fp) != 0 || ferror(a->fp))
			e = errno ? errno : EIO;
		else if (fsync(fileno(a->fp)) != 0 && errno != EINVAL && errno != EROFS)
			e = errno;
		if (fclose(a->fp) != 0 && !e)
			e = errno ? errno : EIO;
		a->fp = NULL;
	}
	if (!e && rename(a->tmp, a->path) != 0)
		e = errno;
	if (e) {
		int status = nb_error_set(err, NB_ERR_IO, "cannot write '%s': %s", a->path, strerror(e));
		unlink(a->tmp);
		release(a);
		return status;
	}
	release(a);
	return NB_OK;
}

void nb_atomic_abort(struct nb_atomic *a)
{
	if (a->fp)
		fclose(a->fp);
	if (a->tmp)
		unlink(a->tmp);
	release(a);
}

/* Whether `entry` is one of temp_name's names for the file `base`, made by a process that
 * no longer runs. */
static int is_stale_temporary(const char *entry, const char *base)
{
	size_t n = strlen(base);
	if (entry[0] != '.' || strncmp(entry + 1, base, n) != 0 ||
	    strncmp(entry + 1 + n, ".tmp-", 5) != 0)
		return 0;
	char *end;
	long pid = strtol(entry + n + 6, &end, 10);
	if (pid <= 0 || *end != '-')
		return 0;
	return kill((pid_t)pid, 0) != 0 && errno == ESRCH;
}

int nb_atomic_remove_stale(const char *path)
{
	char dir[4096];
	const char *slash = strrchr(path, '/');
	const char *base = slash ? slash + 1 : path;
	if (slash)
		snprintf(dir, sizeof dir, "%.*s", slash == path ? 1 : (int)(slash - path), path);
	else
		snprintf(dir, sizeof dir, ".");
	DIR *d = opendir(dir);
	if (!d)
		return 0;
	int removed = 0;
	for (struct dirent *e = readdir(d); e; e = readdir(d)) {
		if (!is_stale_temporary(e->d_name, base))
			continue;
		char victim[8192];
		snprintf(victim, sizeof victim, "%s/%s", dir, e->d_name);
		removed += unlink(victim) == 0;
	}
	closedir(d);
	return removed;
}
