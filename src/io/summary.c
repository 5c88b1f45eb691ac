/* summary.c — summary.json from dotted keys (summary.h).  The object tree is rebuilt
 * from the key prefixes at write time; values are written in insertion order.
 * Written as summary.json.tmp, synced and renamed into place (rename is atomic within
 * a file system, POSIX), so summary.json is either absent or complete even after a
 * kill or a full disk; any failure is LASR_ERR_IO with the system's reason. */
#include "lasr/summary.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef enum { V_NUM, V_INT, V_STR, V_BOOL } vkind;
typedef struct {
    char *key;
    vkind kind;
    double num;
    int64_t i;
    char *str;
} entry;

struct lasr_summary {
    int n, cap;
    entry *e;
};

int lasr_summary_create(lasr_summary **out)
{
    *out = calloc(1, sizeof **out);
    return *out ? LASR_OK : LASR_ERR_NOMEM;
}

void lasr_summary_destroy(lasr_summary **sp)
{
    if (!sp || !*sp)
        return;
    for (int i = 0; i < (*sp)->n; i++) {
        free((*sp)->e[i].key);
        free((*sp)->e[i].str);
    }
    free((*sp)->e);
    free(*sp);
    *sp = NULL;
}

static entry *slot(lasr_summary *s, const char *key)
{
    if (!s)
        return NULL;
    for (int i = 0; i < s->n; i++)
        if (strcmp(s->e[i].key, key) == 0) {
            free(s->e[i].str);
            s->e[i].str = NULL;
            return &s->e[i];
        }
    if (s->n == s->cap) {
        int cap = s->cap ? 2 * s->cap : 32;
        entry *e = realloc(s->e, (size_t)cap * sizeof *e);
        if (!e)
            return NULL;
        s->e = e;
        s->cap = cap;
    }
    entry *e = &s->e[s->n];
    memset(e, 0, sizeof *e);
    e->key = strdup(key);
    if (!e->key)
        return NULL;
    s->n++;
    return e;
}

void lasr_summary_num(lasr_summary *s, const char *key, double v)
{
    entry *e = slot(s, key);
    if (e) {
        e->kind = V_NUM;
        e->num = v;
    }
}

void lasr_summary_int(lasr_summary *s, const char *key, int64_t v)
{
    entry *e = slot(s, key);
    if (e) {
        e->kind = V_INT;
        e->i = v;
    }
}

void lasr_summary_str(lasr_summary *s, const char *key, const char *v)
{
    entry *e = slot(s, key);
    if (e) {
        e->kind = V_STR;
        e->str = strdup(v ? v : "");
    }
}

void lasr_summary_bool(lasr_summary *s, const char *key, int v)
{
    entry *e = slot(s, key);
    if (e) {
        e->kind = V_BOOL;
        e->i = v != 0;
    }
}

void lasr_summary_timings(lasr_summary *s, const lasr_timings *t)
{
    char key[128];
    for (int i = 0; t && i < t->n; i++) {
        snprintf(key, sizeof key, "timings.%s", t->name[i]);
        lasr_summary_num(s, key, t->seconds[i]);
    }
}

static void write_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\')
            fprintf(f, "\\%c", *p);
        else if (*p == '\n')
            fputs("\\n", f);
        else if (*p == '\t')
            fputs("\\t", f);
        else if (*p < 0x20)
            fprintf(f, "\\u%04x", *p);
        else
            fputc(*p, f);
    }
    fputc('"', f);
}

static void write_value(FILE *f, const entry *e)
{
    switch (e->kind) {
    case V_NUM:
        if (isfinite(e->num))
            fprintf(f, "%.10g", e->num);
        else
            fputs("null", f);
        break;
    case V_INT:
        fprintf(f, "%lld", (long long)e->i);
        break;
    case V_STR:
        write_string(f, e->str ? e->str : "");
        break;
    case V_BOOL:
        fputs(e->i ? "true" : "false", f);
        break;
    }
}

/* Length of the first `depth` dotted components of key ("stats.nst", 1 → 5). */
static size_t prefix_len(const char *key, int depth)
{
    const char *p = key;
    for (int d = 0; d < depth; d++) {
        const char *dot = strchr(p, '.');
        if (!dot)
            return strlen(key);
        p = dot + 1;
    }
    return (size_t)(p - key) - 1;
}

static int n_parts(const char *key)
{
    int n = 1;
    for (const char *p = key; *p; p++)
        n += *p == '.';
    return n;
}

/* Component `depth` (0-based) of key into buf. */
static void part(const char *key, int depth, char *buf, size_t size)
{
    const char *p = key;
    for (int d = 0; d < depth; d++)
        p = strchr(p, '.') + 1;
    const char *dot = strchr(p, '.');
    size_t l = dot ? (size_t)(dot - p) : strlen(p);
    if (l >= size)
        l = size - 1;
    memcpy(buf, p, l);
    buf[l] = '\0';
}

/* Write the object of all entries whose key starts with prefix[0, plen) followed by a
 * dot (all entries when plen = 0); marks written entries in `done`. */
static void write_object(FILE *f, const lasr_summary *s, int depth, const char *prefix, size_t plen,
                         char *done, int indent)
{
    fputs("{", f);
    int count = 0;
    for (int i = 0; i < s->n; i++) {
        const entry *e = &s->e[i];
        if (done[i] || (plen && (strncmp(e->key, prefix, plen) != 0 || e->key[plen] != '.')))
            continue;
        char name[128];
        part(e->key, depth, name, sizeof name);
        fprintf(f, "%s\n%*s", count++ ? "," : "", indent + 2, "");
        write_string(f, name);
        fputs(": ", f);
        if (n_parts(e->key) == depth + 1) {
            write_value(f, e);
            done[i] = 1;
        } else {
            size_t l = prefix_len(e->key, depth + 1);
            write_object(f, s, depth + 1, e->key, l, done, indent + 2);
        }
    }
    fprintf(f, "\n%*s}", indent, "");
}

/* fsync the folder holding path, so that the rename is on disk too (best effort:
 * some file systems refuse fsync on a folder, which is not a failure of the write). */
static void sync_parent(const char *path)
{
    char dir[4200];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (slash == dir)
        slash[1] = '\0';
    else if (slash)
        *slash = '\0';
    else
        snprintf(dir, sizeof dir, ".");
    int fd = open(dir, O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
}

int lasr_summary_write(lasr_ctx *ctx, const lasr_summary *s, const char *path)
{
    char tmp[4200];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "w");
    if (!f)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", tmp, strerror(errno));
    char *done = calloc((size_t)s->n + 1, 1);
    if (!done) {
        fclose(f);
        unlink(tmp);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    }
    write_object(f, s, 0, "", 0, done, 0);
    fputc('\n', f);
    free(done);
    /* The first failing call's errno is the reason reported (ENOSPC, EIO, EDQUOT...). */
    int err = ferror(f) ? (errno ? errno : EIO) : 0;
    if (fflush(f) != 0 && !err)
        err = errno;
    if (fsync(fileno(f)) != 0 && !err && errno != EINVAL && errno != EROFS)
        err = errno; /* EINVAL: the file system cannot sync (pipes, some fuse), not a loss */
    if (fclose(f) != 0 && !err)
        err = errno;
    if (!err && rename(tmp, path) != 0)
        err = errno;
    if (err) {
        unlink(tmp);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write the summary: %s", path, strerror(err));
    }
    sync_parent(path);
    return LASR_OK;
}
