/* bytes.h (internal): a whole file read into memory, for the small image readers (tga.c,
 * pnm.c, hdr.c) that parse their formats from a byte buffer. */
#ifndef NB_IO_BYTES_H
#define NB_IO_BYTES_H

#include <stddef.h>

#include "core/error.h"

/* Reads the file at path into *data (malloc'ed, the caller frees it; one spare 0 byte after
 * the end so text parsers may stop on it) and its length into *size. Returns NB_OK, or
 * NB_ERR_IO / NB_ERR_NOMEM with err filled and *data NULL. */
int nb_bytes_read_file(const char *path, unsigned char **data, size_t *size,
		       struct nb_error *err);

struct nb_image;
/* A reader's decoder: the file's bytes (d, n) into *out, or an error naming `path`. */
typedef int nb_bytes_decoder(const unsigned char *d, size_t n, struct nb_image **out,
			     struct nb_error *err, const char *path);
/* Reads the file at path and decodes it with `decode`; *out is NULL on failure. */
int nb_bytes_decode_file(const char *path, nb_bytes_decoder *decode, struct nb_image **out,
			 struct nb_error *err);

#endif
