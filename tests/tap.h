/* tap.h: a minimal TAP producer for the test programs (automake's tap-driver reads it). */
#ifndef NB_TAP_H
#define NB_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int tap_count, tap_failed;

/* Reports one test; returns `ok` so callers can chain diagnostics. */
static int tap_ok(int ok, const char *fmt, ...) __attribute__((format(printf, 2, 3), unused));
static int tap_ok(int ok, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	printf("%s %d - ", ok ? "ok" : "not ok", ++tap_count);
	vprintf(fmt, ap);
	printf("\n");
	va_end(ap);
	if (!ok)
		tap_failed++;
	fflush(stdout);
	return ok;
}

/* |got - want| <= tol, printing both on failure. */
static int tap_near(double got, double want, double tol, const char *what) __attribute__((unused));
static int tap_near(double got, double want, double tol, const char *what)
{
	int ok = fabs(got - want) <= tol || (isinf(got) && isinf(want) && (got > 0) == (want > 0));
	if (!tap_ok(ok, "%s", what))
		printf("# got %.17g, want %.17g (tolerance %g)\n", got, want, tol);
	return ok;
}

/* Prints the plan at the end; returns the process exit status. */
static int tap_done(void) __attribute__((unused));
static int tap_done(void)
{
	printf("1..%d\n", tap_count);
	return tap_failed ? 1 : 0;
}

#endif
