/* error.h: filling struct nb_error from library code (private to the library). */
#ifndef NB_ERROR_H
#define NB_ERROR_H

#include "nimbus/nimbus.h"

/* Clears `err` (when not NULL), sets its status and a printf-style message, and returns
 * `status`, so call sites read `return nb_error_set(err, NB_ERR_IO, "...", ...);`. */
int nb_error_set(struct nb_error *err, int status, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

#endif
