/* bytes.c: whole files read into memory (bytes.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/bytes.h"

int nb_bytes_read_file(const char *path, unsigned char **data, size_t *size,
		       struct nb_error *err)
{
	*data = NULL;
	*size = 0;
	FILE *fp = fopen(path, "rb");
	if (!fp)
		return nb_error_set(err, NB_ERR_IO, "cannot open '%s': %s", path, strerror(errno));
	size_t cap = 1 << 16, n = 0;
	unsigned char *buf = malloc(cap + 1);
	while (buf) {
		n += fread(buf + n, 1, cap - n, fp);
		if (n < cap)
			break;
		unsigned char *bigger = cap < (size_t)1 << 31 ? realloc(buf, 2 * cap + 1) : NULL;
		if (!bigger) {
			free(buf);
			buf = NULL;
			break;
		}
		buf = bigger;
		cap *= 2;
	}
	int failed = ferror(fp);
	fclose(fp);
	if (!buf)
		return nb_error_set(err, NB_ERR_NOMEM, "out of memory reading '%s'", path);
	if (failed) {
		free(buf);
		return nb_error_set(err, NB_ERR_IO, "cannot read '%s'", path);
	}
	buf[n] = 0;
	*data = buf;
	*size = n;
	return NB_OK;
}

int nb_bytes_decode_file(const char *path, nb_bytes_decoder *decode, struct nb_image **out,
			 struct nb_error *err)
{
	unsigned char *d;
	size_t n;
	*out = NULL;
	int rc = nb_bytes_read_file(path, &d, &n, err);
	if (rc == NB_OK)
		rc = decode(d, n, out, err, path);
	free(d);
	return rc;
}
