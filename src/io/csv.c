/* csv.c — series.csv writer (csv.h): each row is formatted in memory and written with
 * one write() call, so a run killed at any moment leaves only complete rows. */
#include "lasr/csv.h"

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct lasr_csv {
    int fd;
    int n_cols;
    char path[4096];
};

static int write_all(int fd, const char *buf, size_t len)
{
    while (len) {
        ssize_t w = write(fd, buf, len);
        if (w < 0)
            return -1;
        buf += w;
        len -= (size_t)w;
    }
    return 0;
}

int lasr_csv_open(lasr_ctx *ctx, const char *path, int n_cols, const char *const *columns,
                  lasr_csv **out)
{
    lasr_csv *c = calloc(1, sizeof *c);
    if (!c)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    snprintf(c->path, sizeof c->path, "%s", path);
    c->n_cols = n_cols;
    c->fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (c->fd < 0) {
        free(c);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot create: %m", path);
    }
    size_t len = 1;
    for (int i = 0; i < n_cols; i++)
        len += strlen(columns[i]) + 1;
    char *hdr = malloc(len + 1);
    if (!hdr) {
        close(c->fd);
        free(c);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    }
    size_t o = 0;
    for (int i = 0; i < n_cols; i++)
        o += (size_t)sprintf(hdr + o, "%s%s", i ? "," : "", columns[i]);
    hdr[o++] = '\n';
    int bad = write_all(c->fd, hdr, o);
    free(hdr);
    if (bad) {
        close(c->fd);
        free(c);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write (disk full?): %m", path);
    }
    *out = c;
    return LASR_OK;
}

int lasr_csv_row(lasr_ctx *ctx, lasr_csv *c, const double *values)
{
    char buf[64 * 64];
    size_t o = 0;
    for (int i = 0; i < c->n_cols; i++) {
        if (!isfinite(values[i]))
            return lasr_error(ctx, LASR_ERR_NUMERIC, "%s: column %d of a row is not finite (%g)",
                              c->path, i + 1, values[i]);
        if (o + 32 >= sizeof buf)
            return lasr_error(ctx, LASR_ERR_INTERNAL, "%s: too many columns", c->path);
        o += (size_t)snprintf(buf + o, sizeof buf - o, "%s%.10g", i ? "," : "", values[i]);
    }
    buf[o++] = '\n';
    if (write_all(c->fd, buf, o))
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write (disk full?): %m", c->path);
    return LASR_OK;
}

int lasr_csv_close(lasr_ctx *ctx, lasr_csv **cp)
{
    if (!cp || !*cp)
        return LASR_OK;
    lasr_csv *c = *cp;
    int bad = close(c->fd) != 0;
    int rc = bad ? lasr_error(ctx, LASR_ERR_IO, "%s: cannot close: %m", c->path) : LASR_OK;
    free(c);
    *cp = NULL;
    return rc;
}
