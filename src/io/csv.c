/* csv.c — series.csv writer (csv.h): each row is formatted in memory and written with
 * one write() call, so a run killed at any moment leaves only complete rows.  A write
 * that fails part-way (disk full) is undone with ftruncate() to the end of the last
 * complete row, so that also a full disk leaves only complete rows; the error is
 * LASR_ERR_IO naming the file and the system's reason (strerror). */
#include "lasr/csv.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct lasr_csv {
    int fd;
    int n_cols;
    off_t size; /* bytes of complete lines written so far */
    char path[4096];
};

/* Write len bytes at the end of the file; on failure cut the file back to c->size
 * and return -1 with errno of the failure. */
static int write_all(lasr_csv *c, const char *buf, size_t len)
{
    size_t done = 0;
    while (done < len) {
        ssize_t w = write(c->fd, buf + done, len - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            int err = w < 0 ? errno : ENOSPC; /* write() returning 0 for len > 0: no room */
            if (done && ftruncate(c->fd, c->size) == 0)
                lseek(c->fd, c->size, SEEK_SET);
            errno = err;
            return -1;
        }
        done += (size_t)w;
    }
    c->size += (off_t)len;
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
    c->fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (c->fd < 0) {
        int err = errno;
        free(c);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot create: %s", path, strerror(err));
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
    int bad = write_all(c, hdr, o);
    int err = errno;
    free(hdr);
    if (bad) {
        close(c->fd);
        free(c);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", path, strerror(err));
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
    if (write_all(c, buf, o))
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write a row: %s", c->path, strerror(errno));
    return LASR_OK;
}

int lasr_csv_close(lasr_ctx *ctx, lasr_csv **cp)
{
    if (!cp || !*cp)
        return LASR_OK;
    lasr_csv *c = *cp;
    int bad = close(c->fd) != 0;
    int rc = bad ? lasr_error(ctx, LASR_ERR_IO, "%s: cannot close: %s", c->path, strerror(errno)) : LASR_OK;
    free(c);
    *cp = NULL;
    return rc;
}
