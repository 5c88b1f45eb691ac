/* placement.c — try-and-reject placement of aggregates (ldpm.md §2).
 *
 * Diameters arrive sorted largest first.  For each one a centre is drawn uniformly in
 * the region where the sphere keeps the clearance c = surface_clearance·d0 from the
 * specimen surface (prism: r + c ≤ x_k ≤ L_k − r − c; cylinder: ρ ≤ R − r − c,
 * r + c ≤ z ≤ h − r − c), so the surface test never rejects.  A draw is rejected if
 *     |x − x_j| < (d + d_j)/2 + κ·d0
 * for any placed particle j.  Neighbours come from a uniform grid with cells no smaller
 * than d_max + κ·d0 (the largest interaction distance), so only the 27 surrounding
 * cells are searched and the whole placement is O(N).  Random sequential addition jams
 * near a volume fraction of 0.4–0.5; a particle rejected more than the attempt limit
 * ends the placement with LASR_ERR_INPUT and the achieved vs. target fraction.
 */
#include "lasr/geom.h"

#include <math.h>
#include <stdlib.h>

#define DEFAULT_MAX_ATTEMPTS 100000
/* Grid size cap: beyond this the cell array alone would dwarf the particles. */
#define MAX_GRID_CELLS 50000000LL

typedef struct grid {
    double h[3];      /* cell edge per axis */
    int64_t n[3];     /* cells per axis */
    int64_t *head;    /* first particle in each cell, −1 if empty */
    int64_t *next;    /* next particle in the same cell */
} grid;

static int64_t cell_coord(const grid *g, int k, double x)
{
    int64_t c = (int64_t)floor(x / g->h[k]);
    return c < 0 ? 0 : (c >= g->n[k] ? g->n[k] - 1 : c);
}

static int64_t cell_index(const grid *g, const double *x)
{
    return (cell_coord(g, 2, x[2]) * g->n[1] + cell_coord(g, 1, x[1])) * g->n[0]
           + cell_coord(g, 0, x[0]);
}

/* 1 if a sphere of diameter di at p keeps the gap to every placed particle. */
static int is_free(const grid *g, const double *x, const double *d, const double *p, double di,
                   double gap)
{
    int64_t c[3];
    for (int k = 0; k < 3; k++)
        c[k] = cell_coord(g, k, p[k]);
    for (int64_t iz = c[2] - 1; iz <= c[2] + 1; iz++) {
        if (iz < 0 || iz >= g->n[2])
            continue;
        for (int64_t iy = c[1] - 1; iy <= c[1] + 1; iy++) {
            if (iy < 0 || iy >= g->n[1])
                continue;
            for (int64_t ix = c[0] - 1; ix <= c[0] + 1; ix++) {
                if (ix < 0 || ix >= g->n[0])
                    continue;
                for (int64_t j = g->head[(iz * g->n[1] + iy) * g->n[0] + ix]; j >= 0;
                     j = g->next[j]) {
                    double dx = p[0] - x[3 * j], dy = p[1] - x[3 * j + 1], dz = p[2] - x[3 * j + 2];
                    double s = 0.5 * (di + d[j]) + gap;
                    if (dx * dx + dy * dy + dz * dz < s * s)
                        return 0;
                }
            }
        }
    }
    return 1;
}

/* Uniform draw of a centre in the admissible region of a sphere of radius r. */
static void draw_centre(const lasr_specimen *s, double r, double clear, gsl_rng *rng, double *p)
{
    double u0 = gsl_rng_uniform(rng), u1 = gsl_rng_uniform(rng), u2 = gsl_rng_uniform(rng);
    if (s->shape == LASR_SHAPE_CYLINDER) {
        double R = 0.5 * s->diameter, rho = (R - r - clear) * sqrt(u0), th = 2.0 * M_PI * u1;
        p[0] = R + rho * cos(th);
        p[1] = R + rho * sin(th);
        p[2] = r + clear + u2 * (s->height - 2.0 * (r + clear));
    } else {
        double u[3] = {u0, u1, u2};
        for (int k = 0; k < 3; k++)
            p[k] = r + clear + u[k] * (s->size[k] - 2.0 * (r + clear));
    }
}

int lasr_place_aggregates(lasr_ctx *ctx, const lasr_geom_config *cfg, int64_t n,
                          const double *d, gsl_rng *rng, double *x)
{
    const lasr_specimen *s = &cfg->specimen;
    double d0 = cfg->mix.d_min, gap = cfg->gap_kappa * d0, clear = cfg->surface_clearance * d0;
    int64_t max_attempts = cfg->max_attempts_per_particle > 0 ? cfg->max_attempts_per_particle
                                                              : DEFAULT_MAX_ATTEMPTS;
    if (n <= 0)
        return LASR_OK;
    if (s->shape != LASR_SHAPE_PRISM && s->shape != LASR_SHAPE_CYLINDER)
        return lasr_error(ctx, LASR_ERR_INPUT, "placement: specimen shape %d cannot be generated",
                          (int)s->shape);

    double box[3];
    if (s->shape == LASR_SHAPE_CYLINDER) {
        box[0] = box[1] = s->diameter;
        box[2] = s->height;
    } else {
        for (int k = 0; k < 3; k++)
            box[k] = s->size[k];
    }
    /* The largest particle must fit with its clearance. */
    double rmax = 0.5 * d[0];
    double room = s->shape == LASR_SHAPE_CYLINDER
                      ? fmin(0.5 * s->diameter, 0.5 * s->height)
                      : 0.5 * fmin(box[0], fmin(box[1], box[2]));
    if (!(rmax + clear < room))
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "placement: an aggregate of %g mm with clearance %g mm does not fit in "
                          "the specimen",
                          d[0], clear);

    grid g = {{0}, {0}, NULL, NULL};
    double hmin = d[0] + gap;
    int64_t cells = 1;
    for (int k = 0; k < 3; k++) {
        g.n[k] = (int64_t)floor(box[k] / hmin);
        if (g.n[k] < 1)
            g.n[k] = 1;
        g.h[k] = box[k] / (double)g.n[k];
        cells *= g.n[k];
        if (cells > MAX_GRID_CELLS)
            return lasr_error(ctx, LASR_ERR_INPUT,
                              "placement: the neighbour grid would need more than %lld cells",
                              (long long)MAX_GRID_CELLS);
    }
    g.head = malloc((size_t)cells * sizeof *g.head);
    g.next = malloc((size_t)n * sizeof *g.next);
    if (!g.head || !g.next) {
        free(g.head);
        free(g.next);
        return lasr_error(ctx, LASR_ERR_NOMEM, "placement: out of memory for the neighbour grid");
    }
    for (int64_t c = 0; c < cells; c++)
        g.head[c] = -1;

    int status = LASR_OK;
    double vol_placed = 0.0, vol_target = 0.0, vspec = lasr_specimen_volume(s);
    for (int64_t i = 0; i < n; i++)
        vol_target += M_PI / 6.0 * d[i] * d[i] * d[i];
    for (int64_t i = 0; i < n; i++) {
        double p[3];
        int64_t attempt = 0;
        for (;;) {
            draw_centre(s, 0.5 * d[i], clear, rng, p);
            if (is_free(&g, x, d, p, d[i], gap))
                break;
            if (++attempt >= max_attempts) {
                status = lasr_error(
                    ctx, LASR_ERR_INPUT,
                    "placement jammed: aggregate %lld of %lld (d = %.3g mm) rejected %lld times; "
                    "achieved aggregate volume fraction %.4f of target %.4f (random sequential "
                    "addition jams near 0.4-0.5: lower the aggregate content or the gap)",
                    (long long)(i + 1), (long long)n, d[i], (long long)attempt,
                    vol_placed / vspec, vol_target / vspec);
                goto done;
            }
        }
        x[3 * i] = p[0];
        x[3 * i + 1] = p[1];
        x[3 * i + 2] = p[2];
        int64_t c = cell_index(&g, p);
        g.next[i] = g.head[c];
        g.head[c] = i;
        vol_placed += M_PI / 6.0 * d[i] * d[i] * d[i];
    }
done:
    free(g.head);
    free(g.next);
    return status;
}
