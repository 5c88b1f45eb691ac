/* json_read.c — a small reader for the JSON files lasr writes itself (summary.json,
 * sweep_status.json), read back by `lasr sweep` to collect its variants (json_read.h).
 *
 * Recursive descent over objects, strings and scalars; every leaf is kept under its
 * dotted path ("final.eps_axial").  Arrays are skipped whole (lasr's summaries hold none
 * that a reader of this kind needs), nesting is limited to 16 levels, and a file is read
 * up to 1 MiB.  Strings are unescaped; \u escapes are decoded for the control
 * characters lasr writes (\u00XX) only. */
#include "lasr/json_read.h"
#include "lasr/status.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *skip_ws(const char *p)
{
    while (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r')
        p++;
    return p;
}

static const char *read_string(const char *p, char *out, size_t size)
{
    size_t n = 0;
    if (*p != '"')
        return NULL;
    for (p++; *p && *p != '"'; p++) {
        char c = *p;
        if (c == '\\') {
            p++;
            switch (*p) {
            case 'n': c = '\n'; break;
            case 't': c = '\t'; break;
            case 'r': c = '\r'; break;
            case 'b': c = '\b'; break;
            case 'f': c = '\f'; break;
            case 'u': /* lasr writes \u00XX for control characters only */
                if (!p[1] || !p[2] || !p[3] || !p[4])
                    return NULL;
                c = (char)strtol((char[]){p[3], p[4], 0}, NULL, 16);
                p += 4;
                break;
            case '\0': return NULL;
            default: c = *p;
            }
        }
        if (n + 1 < size)
            out[n++] = c;
    }
    if (*p != '"')
        return NULL;
    out[n] = '\0';
    return p + 1;
}

static int push(lasr_json_doc *d, const char *key, const char *val, size_t vlen, int is_str)
{
    if (d->n == d->cap) {
        int cap = d->cap ? 2 * d->cap : 32;
        lasr_json_leaf *n = realloc(d->l, (size_t)cap * sizeof *n);
        if (!n)
            return -1;
        d->l = n;
        d->cap = cap;
    }
    lasr_json_leaf *l = &d->l[d->n++];
    snprintf(l->key, sizeof l->key, "%s", key);
    if (vlen >= sizeof l->val)
        vlen = sizeof l->val - 1;
    memcpy(l->val, val, vlen);
    l->val[vlen] = '\0';
    l->is_str = is_str;
    return 0;
}

static const char *read_value(lasr_json_doc *d, const char *p, const char *key, int depth)
{
    p = skip_ws(p);
    if (depth > 16)
        return NULL;
    if (*p == '{') {
        p = skip_ws(p + 1);
        if (*p == '}')
            return p + 1;
        for (;;) {
            char name[128], full[128];
            p = read_string(skip_ws(p), name, sizeof name);
            if (!p)
                return NULL;
            p = skip_ws(p);
            if (*p != ':')
                return NULL;
            if (snprintf(full, sizeof full, "%s%s%s", key, *key ? "." : "", name) >= (int)sizeof full)
                return NULL;
            p = read_value(d, p + 1, full, depth + 1);
            if (!p)
                return NULL;
            p = skip_ws(p);
            if (*p == ',') {
                p++;
                continue;
            }
            return *p == '}' ? p + 1 : NULL;
        }
    }
    if (*p == '[') { /* arrays are skipped: lasr's summaries hold none that the sweep reads */
        int lvl = 0;
        for (; *p; p++) {
            if (*p == '"') {
                char tmp[2048];
                p = read_string(p, tmp, sizeof tmp);
                if (!p)
                    return NULL;
                p--;
            } else if (*p == '[')
                lvl++;
            else if (*p == ']' && --lvl == 0)
                return p + 1;
        }
        return NULL;
    }
    if (*p == '"') {
        char buf[2048];
        const char *q = read_string(p, buf, sizeof buf);
        if (!q || push(d, key, buf, strlen(buf), 1))
            return NULL;
        return q;
    }
    const char *s = p;
    while (*p && *p != ',' && *p != '}' && *p != ']' && *p != ' ' && *p != '\n')
        p++;
    if (p == s || push(d, key, s, (size_t)(p - s), 0))
        return NULL;
    return p;
}

static char *slurp(const char *path, size_t max)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = malloc(max + 1);
    size_t n = buf ? fread(buf, 1, max, f) : 0;
    fclose(f);
    if (!buf)
        return NULL;
    buf[n] = '\0';
    return buf;
}

int lasr_json_read(const char *path, lasr_json_doc *d)
{
    memset(d, 0, sizeof *d);
    char *text = slurp(path, 1 << 20);
    if (!text)
        return LASR_ERR_IO;
    const char *p = read_value(d, text, "", 0);
    free(text);
    if (!p) {
        free(d->l);
        memset(d, 0, sizeof *d);
        return LASR_ERR_INPUT;
    }
    return LASR_OK;
}

const lasr_json_leaf *lasr_json_get(const lasr_json_doc *d, const char *key)
{
    for (int i = 0; i < d->n; i++)
        if (strcmp(d->l[i].key, key) == 0)
            return &d->l[i];
    return NULL;
}

void lasr_json_free(lasr_json_doc *d)
{
    if (!d)
        return;
    free(d->l);
    memset(d, 0, sizeof *d);
}
