/* boundary.c — boundary nodes on the specimen surface (ldpm.md §2).
 *
 * The Delaunay tetrahedralization of the aggregate centres alone would leave a ragged
 * hull; nodes on the surface make the tessellated volume the specimen's.  They are
 * ordinary particles (fictitious diameter 1.1·d0, set by the caller) tagged with the
 * LASR_SURF_* bits of every surface they lie on.
 *
 * Prism [0,a]×[0,b]×[0,c]: n_k = max(1, round(L_k/s)) segments per axis; the surface
 * points of the (n_x+1)(n_y+1)(n_z+1) lattice are kept.  Vertices and edge nodes stay
 * exactly on the lattice; face-interior nodes are jittered in the face plane by up to
 * ±JITTER of their lattice step (the grid stays at spacing within [d0, 2 d0], nodes
 * at least (1 − 2·JITTER) steps apart, and exact co-sphericity is avoided).
 * Cylinder (axis z through (R,R), height h): n_z = max(1, round(h/s)) rings on the
 * mantle at z_k = k h/n_z with n_θ = max(6, round(2πR/s)) nodes, odd rings turned by
 * half a step; the rings k = 0 and n_z are the edge circles.  Each end disc carries a
 * centre node and the concentric rings ρ_j = j R/n_r (j = 1..n_r − 1, n_r = round(R/s))
 * with max(3, round(2πρ_j/s)) nodes, alternate rings turned by half a step.
 */
#include "lasr/geom.h"

#include <math.h>
#include <stdlib.h>

#define JITTER 0.2

typedef struct nodes {
    int64_t n, cap;
    double *x;
    uint8_t *surface;
} nodes;

static int push(nodes *b, double x, double y, double z, uint8_t bits)
{
    if (b->n == b->cap) {
        int64_t cap = b->cap ? 2 * b->cap : 1024;
        double *nx = realloc(b->x, (size_t)(3 * cap) * sizeof *nx);
        if (!nx)
            return LASR_ERR_NOMEM;
        b->x = nx;
        uint8_t *ns = realloc(b->surface, (size_t)cap * sizeof *ns);
        if (!ns)
            return LASR_ERR_NOMEM;
        b->surface = ns;
        b->cap = cap;
    }
    b->x[3 * b->n] = x;
    b->x[3 * b->n + 1] = y;
    b->x[3 * b->n + 2] = z;
    b->surface[b->n] = bits;
    b->n++;
    return LASR_OK;
}

static int64_t segments(double length, double spacing, int64_t min)
{
    int64_t n = (int64_t)llround(length / spacing);
    return n < min ? min : n;
}

static int prism_nodes(const lasr_specimen *s, double sp, gsl_rng *rng, nodes *b)
{
    int64_t n[3];
    double h[3];
    for (int k = 0; k < 3; k++) {
        n[k] = segments(s->size[k], sp, 1);
        h[k] = s->size[k] / (double)n[k];
    }
    static const uint8_t lo[3] = {LASR_SURF_XMIN, LASR_SURF_YMIN, LASR_SURF_ZMIN};
    static const uint8_t hi[3] = {LASR_SURF_XMAX, LASR_SURF_YMAX, LASR_SURF_ZMAX};
    for (int64_t k = 0; k <= n[2]; k++)
        for (int64_t j = 0; j <= n[1]; j++)
            for (int64_t i = 0; i <= n[0]; i++) {
                int64_t idx[3] = {i, j, k};
                uint8_t bits = 0;
                int on = 0;
                double p[3];
                for (int a = 0; a < 3; a++) {
                    if (idx[a] == 0) {
                        bits |= lo[a];
                        on++;
                    } else if (idx[a] == n[a]) {
                        bits |= hi[a];
                        on++;
                    }
                    /* Exact end values: the bits and the hull must agree bit for bit. */
                    p[a] = idx[a] == n[a] ? s->size[a] : (double)idx[a] * h[a];
                }
                if (!on)
                    continue;
                if (on == 1) /* face-interior node: jitter in the face plane */
                    for (int a = 0; a < 3; a++)
                        if (idx[a] != 0 && idx[a] != n[a])
                            p[a] += JITTER * h[a] * (2.0 * gsl_rng_uniform(rng) - 1.0);
                if (push(b, p[0], p[1], p[2], bits))
                    return LASR_ERR_NOMEM;
            }
    return LASR_OK;
}

static int ring(nodes *b, double R, double rho, double z, int64_t m, double turn, uint8_t bits)
{
    for (int64_t i = 0; i < m; i++) {
        double th = 2.0 * M_PI * ((double)i + turn) / (double)m;
        if (push(b, R + rho * cos(th), R + rho * sin(th), z, bits))
            return LASR_ERR_NOMEM;
    }
    return LASR_OK;
}

static int cylinder_nodes(const lasr_specimen *s, double sp, nodes *b)
{
    double R = 0.5 * s->diameter, h = s->height;
    int64_t nz = segments(h, sp, 1), nth = segments(2.0 * M_PI * R, sp, 6);
    for (int64_t k = 0; k <= nz; k++) {
        uint8_t bits = LASR_SURF_LATERAL | (k == 0 ? LASR_SURF_ZMIN : 0)
                       | (k == nz ? LASR_SURF_ZMAX : 0);
        double z = k == nz ? h : (double)k * h / (double)nz;
        if (ring(b, R, R, z, nth, 0.5 * (double)(k % 2), bits))
            return LASR_ERR_NOMEM;
    }
    int64_t nr = segments(R, sp, 1);
    for (int end = 0; end < 2; end++) {
        double z = end ? h : 0.0;
        uint8_t bits = end ? LASR_SURF_ZMAX : LASR_SURF_ZMIN;
        if (push(b, R, R, z, bits))
            return LASR_ERR_NOMEM;
        for (int64_t j = 1; j < nr; j++) {
            double rho = (double)j * R / (double)nr;
            if (ring(b, R, rho, z, segments(2.0 * M_PI * rho, sp, 3), 0.5 * (double)(j % 2), bits))
                return LASR_ERR_NOMEM;
        }
    }
    return LASR_OK;
}

int lasr_boundary_nodes(lasr_ctx *ctx, const lasr_specimen *s, double spacing, gsl_rng *rng,
                        int64_t *n, double **x, uint8_t **surface)
{
    nodes b = {0, 0, NULL, NULL};
    int status;
    *n = 0;
    *x = NULL;
    *surface = NULL;
    if (!(spacing > 0.0))
        return lasr_error(ctx, LASR_ERR_INPUT, "boundary nodes: spacing must be > 0 (got %g)",
                          spacing);
    if (s->shape == LASR_SHAPE_PRISM)
        status = prism_nodes(s, spacing, rng, &b);
    else if (s->shape == LASR_SHAPE_CYLINDER)
        status = cylinder_nodes(s, spacing, &b);
    else
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "boundary nodes: specimen shape %d has no generator", (int)s->shape);
    if (status) {
        free(b.x);
        free(b.surface);
        return lasr_error(ctx, LASR_ERR_NOMEM, "boundary nodes: out of memory");
    }
    *n = b.n;
    *x = b.x;
    *surface = b.surface;
    return LASR_OK;
}
