/* context.c — run context: first-error-wins message, logging, library handlers.
 * GSL's default handler aborts the process and HDF5 prints its error stack on every
 * failure; both are switched off here so that errors reach the user once, through us. */
#include "lasr/context.h"

#include <gsl/gsl_errno.h>
#include <hdf5.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

int lasr_ctx_create(lasr_ctx **out)
{
    lasr_ctx *c = calloc(1, sizeof *c);
    if (!c)
        return LASR_ERR_NOMEM;
    /* LASR_LOG=debug: solver traces (one line per equilibrium) on top of the info lines */
    const char *lv = getenv("LASR_LOG");
    c->log_level = lv && strcmp(lv, "debug") == 0 ? LASR_LOG_DEBUG : LASR_LOG_INFO;
    c->log = stderr;
    gsl_set_error_handler_off();
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    *out = c;
    return LASR_OK;
}

void lasr_ctx_destroy(lasr_ctx **ctx)
{
    if (!ctx || !*ctx)
        return;
    free(*ctx);
    *ctx = NULL;
}

int lasr_error(lasr_ctx *ctx, int status, const char *fmt, ...)
{
    if (ctx && ctx->message[0] == '\0') {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(ctx->message, sizeof ctx->message, fmt, ap);
        va_end(ap);
        ctx->status = status;
    }
    return status;
}

void lasr_error_clear(lasr_ctx *ctx)
{
    if (!ctx)
        return;
    ctx->message[0] = '\0';
    ctx->status = LASR_OK;
}

/* One line "lasr: <prefix><message>" on the context's log stream. */
static void emit(lasr_ctx *ctx, const char *prefix, const char *fmt, va_list ap)
{
    fputs("lasr: ", ctx->log);
    fputs(prefix, ctx->log);
    vfprintf(ctx->log, fmt, ap);
    fputc('\n', ctx->log);
}

void lasr_log(lasr_ctx *ctx, lasr_log_level level, const char *fmt, ...)
{
    if (!ctx || level > ctx->log_level || ctx->log_level == LASR_LOG_QUIET)
        return;
    va_list ap;
    va_start(ap, fmt);
    emit(ctx, "", fmt, ap);
    va_end(ap);
}

void lasr_warn(lasr_ctx *ctx, const char *fmt, ...)
{
    if (!ctx)
        return;
    va_list ap;
    va_start(ap, fmt);
    emit(ctx, "warning: ", fmt, ap);
    va_end(ap);
}

double lasr_wtime(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
