/* status.c: status names and error records (see nimbus/nimbus.h). */
#include "core/error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const char *nb_status_string(int status)
{
	switch (status) {
	case NB_OK: return "ok";
	case NB_ERR_NOMEM: return "out of memory";
	case NB_ERR_IO: return "I/O error";
	case NB_ERR_PARSE: return "parse error";
	case NB_ERR_UNSUPPORTED: return "not supported";
	case NB_ERR_INVALID: return "invalid argument";
	case NB_ERR_FORMAT: return "bad file format";
	case NB_ERR_USER: return "stopped by the scene";
	}
	return "unknown error";
}

void nb_error_clear(struct nb_error *err)
{
	if (err)
		memset(err, 0, sizeof *err);
}

const char *nb_version(void) { return NB_VERSION_STRING; }

int nb_error_set(struct nb_error *err, int status, const char *fmt, ...)
{
	if (err) {
		va_list ap;
		nb_error_clear(err);
		err->status = status;
		va_start(ap, fmt);
		vsnprintf(err->message, sizeof err->message, fmt, ap);
		va_end(ap);
	}
	return status;
}
