/* preprocessor_read.c — read a mesh written by the FreeCAD/Chrono LDPM pre-processor
 * and tessellate it with lasr's own code (an independent check of tessellate.c).
 *
 * Files (tests/data/ldpm-preprocessor/README.md): "<prefix>-data-particles.dat" with
 * rows `n x y z d` (zero-based n, d = 0 for surface nodes) and "<prefix>-data-tets.dat"
 * with four zero-based node indices per row; lines starting with // or # are comments.
 * Surface nodes get the fictitious diameter 1.1·d0.  Particles are reordered to the
 * mesh.h rule (aggregates first, largest first, then surface nodes in file order) and
 * source_index keeps the file's numbering; each tet keeps its local vertex order, so
 * the facets come out in the file's facet order.
 */
#include "lasr/geom.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct rows {
    int64_t n, cap;
    double *v; /* `width` values per row */
} rows;

/* Read every non-comment row of `path` as `width` numbers. */
static int read_rows(lasr_ctx *ctx, const char *path, int width, rows *out)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return lasr_error(ctx, LASR_ERR_INPUT, "%s: cannot open (%s)", path, strerror(errno));
    char line[1024];
    long lineno = 0;
    int status = LASR_OK;
    out->n = out->cap = 0;
    out->v = NULL;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        char *s = line;
        while (isspace((unsigned char)*s))
            s++;
        if (!*s || *s == '#' || (s[0] == '/' && s[1] == '/'))
            continue;
        if (!strchr(line, '\n') && !feof(f)) {
            status = lasr_error(ctx, LASR_ERR_INPUT, "%s:%ld: line too long", path, lineno);
            break;
        }
        if (out->n == out->cap) {
            int64_t cap = out->cap ? 2 * out->cap : 256;
            double *nv = realloc(out->v, (size_t)(cap * width) * sizeof *nv);
            if (!nv) {
                status = lasr_error(ctx, LASR_ERR_NOMEM, "%s: out of memory", path);
                break;
            }
            out->v = nv;
            out->cap = cap;
        }
        double *r = out->v + out->n * width;
        for (int k = 0; k < width && status == LASR_OK; k++) {
            char *end;
            errno = 0;
            r[k] = strtod(s, &end);
            if (end == s || errno || !isfinite(r[k]))
                status = lasr_error(ctx, LASR_ERR_INPUT, "%s:%ld: expected %d numbers per row",
                                    path, lineno, width);
            s = end;
        }
        if (status)
            break;
        while (isspace((unsigned char)*s))
            s++;
        if (*s) {
            status = lasr_error(ctx, LASR_ERR_INPUT, "%s:%ld: expected %d numbers per row, got more",
                                path, lineno, width);
            break;
        }
        out->n++;
    }
    if (!status && ferror(f))
        status = lasr_error(ctx, LASR_ERR_IO, "%s: read error", path);
    fclose(f);
    if (status) {
        free(out->v);
        out->v = NULL;
    }
    return status;
}

/* Sort key for the reordering: aggregates by decreasing d, ties by file index. */
typedef struct key {
    double d;
    int64_t i;
} key;

static int by_size(const void *a, const void *b)
{
    const key *x = a, *y = b;
    if (x->d != y->d)
        return (x->d < y->d) - (x->d > y->d);
    return (x->i > y->i) - (x->i < y->i);
}

int lasr_mesh_read_preprocessor(lasr_ctx *ctx, const char *prefix, double d0, lasr_mesh **out)
{
    char path[4096];
    rows P = {0, 0, NULL}, T = {0, 0, NULL};
    key *order = NULL;
    int64_t *where = NULL;
    lasr_mesh *m = NULL;
    int status;
    if (!(d0 > 0))
        return lasr_error(ctx, LASR_ERR_INPUT, "pre-processor mesh: d0 must be > 0 (got %g)", d0);

    snprintf(path, sizeof path, "%s-data-particles.dat", prefix);
    if ((status = read_rows(ctx, path, 5, &P)))
        goto done;
    if (P.n < 4) {
        status = lasr_error(ctx, LASR_ERR_INPUT, "%s: %lld particles, need at least 4", path,
                            (long long)P.n);
        goto done;
    }
    for (int64_t i = 0; i < P.n; i++)
        if (P.v[5 * i] != (double)i || P.v[5 * i + 4] < 0) {
            status = lasr_error(ctx, LASR_ERR_INPUT,
                                "%s: particle row %lld must be numbered %lld with d >= 0", path,
                                (long long)(i + 1), (long long)i);
            goto done;
        }
    snprintf(path, sizeof path, "%s-data-tets.dat", prefix);
    if ((status = read_rows(ctx, path, 4, &T)))
        goto done;
    if (T.n < 1) {
        status = lasr_error(ctx, LASR_ERR_INPUT, "%s: no tetrahedra", path);
        goto done;
    }

    order = malloc((size_t)P.n * sizeof *order);
    where = malloc((size_t)P.n * sizeof *where);
    if (!order || !where || lasr_mesh_alloc_particles(&m, P.n)) {
        status = lasr_error(ctx, LASR_ERR_NOMEM, "pre-processor mesh: out of memory");
        goto done;
    }
    m->source_index = malloc((size_t)P.n * sizeof *m->source_index);
    m->tet = malloc((size_t)(4 * T.n) * sizeof *m->tet);
    if (!m->source_index || !m->tet) {
        status = lasr_error(ctx, LASR_ERR_NOMEM, "pre-processor mesh: out of memory");
        goto done;
    }
    int64_t na = 0;
    for (int64_t i = 0; i < P.n; i++)
        if (P.v[5 * i + 4] > 0)
            order[na++] = (key){P.v[5 * i + 4], i};
    qsort(order, (size_t)na, sizeof *order, by_size);
    for (int64_t i = 0, k = na; i < P.n; i++)
        if (!(P.v[5 * i + 4] > 0))
            order[k++] = (key){0.0, i};

    double lo[3], hi[3];
    for (int a = 0; a < 3; a++) {
        lo[a] = HUGE_VAL;
        hi[a] = -HUGE_VAL;
    }
    for (int64_t i = 0; i < P.n; i++)
        for (int a = 0; a < 3; a++) {
            lo[a] = fmin(lo[a], P.v[5 * i + 1 + a]);
            hi[a] = fmax(hi[a], P.v[5 * i + 1 + a]);
        }
    /* The files carry single-precision coordinates: 1e-5 of the box is well above that. */
    double tol[3];
    for (int a = 0; a < 3; a++)
        tol[a] = 1e-5 * (hi[a] - lo[a]);
    static const uint8_t blo[3] = {LASR_SURF_XMIN, LASR_SURF_YMIN, LASR_SURF_ZMIN};
    static const uint8_t bhi[3] = {LASR_SURF_XMAX, LASR_SURF_YMAX, LASR_SURF_ZMAX};

    m->n_aggregates = na;
    m->d0 = d0;
    m->specimen.shape = LASR_SHAPE_EXTERNAL;
    for (int a = 0; a < 3; a++)
        m->specimen.size[a] = hi[a] - lo[a];
    for (int64_t k = 0; k < P.n; k++) {
        int64_t i = order[k].i;
        const double *r = P.v + 5 * i;
        where[i] = k;
        m->source_index[k] = i;
        memcpy(m->x + 3 * k, r + 1, 3 * sizeof *m->x);
        if (k < na) {
            m->d[k] = r[4];
            continue;
        }
        m->d[k] = 1.1 * d0;
        uint8_t bits = 0;
        for (int a = 0; a < 3; a++) {
            if (fabs(r[1 + a] - lo[a]) <= tol[a])
                bits |= blo[a];
            if (fabs(r[1 + a] - hi[a]) <= tol[a])
                bits |= bhi[a];
        }
        m->surface[k] = bits ? bits : LASR_SURF_LATERAL;
    }

    m->n_tets = T.n;
    for (int64_t t = 0; t < T.n; t++)
        for (int a = 0; a < 4; a++) {
            double v = T.v[4 * t + a];
            if (!(v >= 0 && v < (double)P.n && v == floor(v))) {
                status = lasr_error(ctx, LASR_ERR_INPUT,
                                    "%s: tetrahedron %lld refers to node %g of %lld", path,
                                    (long long)t, v, (long long)P.n);
                goto done;
            }
            m->tet[4 * t + a] = where[(int64_t)v];
        }
    for (int64_t t = 0; t < T.n; t++) { /* mesh.h: tets positively oriented */
        int64_t *v = m->tet + 4 * t;
        if (lasr_tet_volume(m->x + 3 * v[0], m->x + 3 * v[1], m->x + 3 * v[2], m->x + 3 * v[3]) < 0) {
            int64_t s = v[2];
            v[2] = v[3];
            v[3] = s;
        }
    }
    if ((status = lasr_tessellate(ctx, m)))
        goto done;
    double vol = 0.0;
    for (int64_t t = 0; t < m->n_tets; t++) {
        const int64_t *v = m->tet + 4 * t;
        vol += lasr_tet_volume(m->x + 3 * v[0], m->x + 3 * v[1], m->x + 3 * v[2], m->x + 3 * v[3]);
    }
    m->volume_specimen = vol;
    *out = m;
    m = NULL;

done:
    lasr_mesh_destroy(&m);
    free(P.v);
    free(T.v);
    free(order);
    free(where);
    return status;
}
