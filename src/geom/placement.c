/* placement.c — try-and-reject placement of aggregates (ldpm.md §2).
 *
 * Diameters arrive sorted largest first.  For each one a centre is drawn uniformly in
 * the region where the sphere keeps the clearance c = surface_clearance·d0 from the
 * specimen surface (prism: r + c ≤ x_k ≤ L_k − r − c; cylinder: ρ ≤ R − r − c,
 * r + c ≤ z ≤ h − r − c; specimen.c), so the surface test never rejects.  A draw is rejected if
 *     |x − x_j| < (d + d_j)/2 + κ·d0
 * for any placed particle j.  Neighbours come from a uniform grid with cells no smaller
 * than d_max + κ·d0 (the largest interaction distance), so only the 27 surrounding
 * cells are searched and the whole placement is O(N).
 *
 * Late in the packing almost every uniform draw lands in an excluded zone.  A second,
 * finer grid (cells of about d_min/2) keeps the list of cells that may still receive a
 * centre: a cell is struck off for good once it lies entirely inside the exclusion ball
 * (d_s + d_j)/2 + κ·d0 of a placed particle j, d_s the smallest diameter of the sample
 * (diameters only decrease, so no later particle can use it), or entirely outside the
 * admissible region of d_s.  When the free cells hold less volume than the admissible
 * region of the current particle, draws pick a free cell uniformly and a uniform point in
 * it (cells have equal volume) and are then tested exactly as before.  Both ways sample
 * uniformly the same admissible set, so the process is the same random sequential
 * addition, only with fewer wasted draws.  It still jams (near 0.4–0.5 of effective
 * volume); a particle rejected more than the attempt limit ends the placement with
 * LASR_ERR_INPUT and the achieved vs. target fraction.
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

/* The 27 neighbour offsets, nearest first: most draws late in the packing are rejected,
 * and the conflict is usually in the draw's own cell, so it is found early. */
static const signed char NEIGHBOUR[27][3] = {
    {0, 0, 0},    {-1, 0, 0},  {1, 0, 0},   {0, -1, 0},  {0, 1, 0},   {0, 0, -1},  {0, 0, 1},
    {-1, -1, 0},  {1, -1, 0},  {-1, 1, 0},  {1, 1, 0},   {-1, 0, -1}, {1, 0, -1},  {-1, 0, 1},
    {1, 0, 1},    {0, -1, -1}, {0, 1, -1},  {0, -1, 1},  {0, 1, 1},   {-1, -1, -1}, {1, -1, -1},
    {-1, 1, -1},  {1, 1, -1},  {-1, -1, 1}, {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};

/* 1 if a sphere of diameter di at p keeps the gap to every placed particle. */
static int is_free(const grid *g, const double *x, const double *d, const double *p, double di,
                   double gap)
{
    int64_t c[3];
    for (int k = 0; k < 3; k++)
        c[k] = cell_coord(g, k, p[k]);
    for (int q = 0; q < 27; q++) {
        int64_t ix = c[0] + NEIGHBOUR[q][0], iy = c[1] + NEIGHBOUR[q][1], iz = c[2] + NEIGHBOUR[q][2];
        if (ix < 0 || ix >= g->n[0] || iy < 0 || iy >= g->n[1] || iz < 0 || iz >= g->n[2])
            continue;
        for (int64_t j = g->head[(iz * g->n[1] + iy) * g->n[0] + ix]; j >= 0; j = g->next[j]) {
            double dx = p[0] - x[3 * j], dy = p[1] - x[3 * j + 1], dz = p[2] - x[3 * j + 2];
            double s = 0.5 * (di + d[j]) + gap;
            if (dx * dx + dy * dy + dz * dz < s * s)
                return 0;
        }
    }
    return 1;
}

/* The free-cell grid (see the banner). */
typedef struct freegrid {
    double h[3];
    int64_t n[3];
    int64_t *list; /* free cells, [0, nfree) */
    int64_t *pos;  /* position of each cell in list, −1 once struck off */
    int64_t nfree;
} freegrid;

static void strike(freegrid *f, int64_t c)
{
    int64_t k = f->pos[c];
    if (k < 0)
        return;
    int64_t last = f->list[--f->nfree];
    f->list[k] = last;
    f->pos[last] = k;
    f->pos[c] = -1;
}

static int freegrid_init(freegrid *f, const lasr_specimen *s, const double *box, double d_s,
                         double clear, int64_t n_particles)
{
    /* Cells of d_s/2, coarsened if needed to at most max(32 n, 2^21) cells (memory), and
     * never more than 2^31 (gsl_rng_uniform_int draws the cell below 2^32). */
    double h = 0.5 * d_s, vbox = box[0] * box[1] * box[2];
    double cap = fmin(fmax(32.0 * (double)n_particles, 2097152.0), 2147483648.0);
    if (vbox / (h * h * h) > cap)
        h = cbrt(vbox / cap);
    int64_t cells = 1;
    for (int k = 0; k < 3; k++) {
        f->n[k] = (int64_t)ceil(box[k] / h);
        if (f->n[k] < 1)
            f->n[k] = 1;
        f->h[k] = box[k] / (double)f->n[k];
        cells *= f->n[k];
    }
    f->list = malloc((size_t)cells * sizeof *f->list);
    f->pos = malloc((size_t)cells * sizeof *f->pos);
    if (!f->list || !f->pos)
        return LASR_ERR_NOMEM;
    f->nfree = 0;
    for (int64_t iz = 0, c = 0; iz < f->n[2]; iz++)
        for (int64_t iy = 0; iy < f->n[1]; iy++)
            for (int64_t ix = 0; ix < f->n[0]; ix++, c++) {
                double lo[3] = {ix * f->h[0], iy * f->h[1], iz * f->h[2]};
                double hi[3] = {lo[0] + f->h[0], lo[1] + f->h[1], lo[2] + f->h[2]};
                if (lasr_specimen_box_meets(s, 0.5 * d_s, clear, lo, hi)) {
                    f->pos[c] = f->nfree;
                    f->list[f->nfree++] = c;
                } else {
                    f->pos[c] = -1;
                }
            }
    return LASR_OK;
}

/* Strike off the cells lying entirely inside the open ball (p, R). */
static void freegrid_block(freegrid *f, const double *p, double R)
{
    int64_t lo[3], hi[3];
    for (int k = 0; k < 3; k++) {
        lo[k] = (int64_t)floor((p[k] - R) / f->h[k]);
        hi[k] = (int64_t)floor((p[k] + R) / f->h[k]);
        lo[k] = lo[k] < 0 ? 0 : lo[k];
        hi[k] = hi[k] >= f->n[k] ? f->n[k] - 1 : hi[k];
    }
    for (int64_t iz = lo[2]; iz <= hi[2]; iz++) {
        double z0 = iz * f->h[2] - p[2], z1 = z0 + f->h[2], dz = fmax(z0 * z0, z1 * z1);
        for (int64_t iy = lo[1]; iy <= hi[1]; iy++) {
            double y0 = iy * f->h[1] - p[1], y1 = y0 + f->h[1], dy = fmax(y0 * y0, y1 * y1);
            for (int64_t ix = lo[0]; ix <= hi[0]; ix++) {
                double x0 = ix * f->h[0] - p[0], x1 = x0 + f->h[0], dx = fmax(x0 * x0, x1 * x1);
                /* farthest corner inside the ball: the whole (convex) cell is */
                if (dx + dy + dz < R * R)
                    strike(f, (iz * f->n[1] + iy) * f->n[0] + ix);
            }
        }
    }
}

/* Uniform point in a uniformly chosen free cell. */
static void draw_free(const freegrid *f, gsl_rng *rng, double *p)
{
    int64_t c = f->list[(int64_t)gsl_rng_uniform_int(rng, (unsigned long)f->nfree)];
    int64_t ix = c % f->n[0], iy = (c / f->n[0]) % f->n[1], iz = c / (f->n[0] * f->n[1]);
    p[0] = ((double)ix + gsl_rng_uniform(rng)) * f->h[0];
    p[1] = ((double)iy + gsl_rng_uniform(rng)) * f->h[1];
    p[2] = ((double)iz + gsl_rng_uniform(rng)) * f->h[2];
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
    lasr_specimen_box(s, box);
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
    freegrid fg = {{0}, {0}, NULL, NULL, 0};
    if (freegrid_init(&fg, s, box, d[n - 1], clear, n)) {
        free(g.head);
        free(g.next);
        free(fg.list);
        free(fg.pos);
        return lasr_error(ctx, LASR_ERR_NOMEM, "placement: out of memory for the free-cell grid");
    }
    double hcell = fg.h[0] * fg.h[1] * fg.h[2];

    int status = LASR_OK;
    int64_t draws = 0;
    double vol_placed = 0.0, vol_target = 0.0, vspec = lasr_specimen_volume(s);
    for (int64_t i = 0; i < n; i++)
        vol_target += M_PI / 6.0 * d[i] * d[i] * d[i];
    for (int64_t i = 0; i < n; i++) {
        double p[3];
        int64_t attempt = 0;
        double vadm = lasr_specimen_inner_volume(s, 0.5 * d[i], clear);
        for (;;) {
            if (fg.nfree > 0 && (double)fg.nfree * hcell < vadm) {
                draw_free(&fg, rng, p);
                if (lasr_specimen_holds(s, 0.5 * d[i], clear, p) && is_free(&g, x, d, p, d[i], gap))
                    break;
            } else if (fg.nfree > 0) {
                lasr_specimen_draw(s, 0.5 * d[i], clear, rng, p);
                if (is_free(&g, x, d, p, d[i], gap))
                    break;
            }
            if (++attempt >= max_attempts || fg.nfree == 0) {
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
        freegrid_block(&fg, p, 0.5 * (d[n - 1] + d[i]) + gap);
        draws += attempt + 1;
    }
    lasr_log(ctx, LASR_LOG_DEBUG, "placement: %lld draws for %lld aggregates, %lld of %lld fine cells free",
             (long long)draws, (long long)n, (long long)fg.nfree,
             (long long)(fg.n[0] * fg.n[1] * fg.n[2]));
done:
    free(g.head);
    free(g.next);
    free(fg.list);
    free(fg.pos);
    return status;
}
