/* context.h — the run context: error message, logging, library error handlers.
 *
 * There are no mutable globals in lasr; everything that would be global hangs off
 * a lasr_ctx.  Creating a context switches off GSL's aborting error handler and
 * HDF5's automatic error-stack printing, so that failures come back as status codes.
 */
#ifndef LASR_CONTEXT_H
#define LASR_CONTEXT_H

#include <stdarg.h>
#include <stdio.h>
#include "lasr/status.h"

#define LASR_MSG_MAX 2048

typedef enum { LASR_LOG_QUIET = 0, LASR_LOG_INFO = 1, LASR_LOG_DEBUG = 2 } lasr_log_level;

typedef struct lasr_ctx {
    int status;                 /* last error status set by lasr_error() */
    char message[LASR_MSG_MAX]; /* last error message (one line, no trailing newline) */
    lasr_log_level log_level;
    FILE *log;                  /* where lasr_log() writes (stderr by default) */
} lasr_ctx;

int lasr_ctx_create(lasr_ctx **out);
void lasr_ctx_destroy(lasr_ctx **ctx);

/* Record an error (printf-style message) and return `status` so that callers can
 * write `return lasr_error(ctx, LASR_ERR_INPUT, "...")`.  The first error wins:
 * a later call does not overwrite a message already set, so the root cause is kept. */
int lasr_error(lasr_ctx *ctx, int status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Forget the recorded error (after a recoverable failure was handled). */
void lasr_error_clear(lasr_ctx *ctx);

/* Informational log line (prefixed "lasr: "), suppressed at LASR_LOG_QUIET. */
void lasr_log(lasr_ctx *ctx, lasr_log_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Warning line (prefixed "lasr: warning: "): about results the user must not take at face
 * value, so printed at every log level, --quiet included. */
void lasr_warn(lasr_ctx *ctx, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Wall-clock seconds from a monotonic clock. */
double lasr_wtime(void);

#endif
