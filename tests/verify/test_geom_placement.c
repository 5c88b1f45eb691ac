/* test_geom_placement.c — placement and sampling statistics (verification.md items 4, 5)
 * and the jamming failure path.
 *
 * Item 4: no two aggregates closer than (d_i + d_j)/2 + κ d0 (brute force over all
 *   pairs); every aggregate keeps surface_clearance·d0 from the surface; the placed
 *   volume is within half the largest particle volume of v_a0·V (the sieve keeps the
 *   last draw only if it brings the total closer); the size sample passes a
 *   Kolmogorov–Smirnov test against lasr_sieve_cdf at the 1 % level (D < 1.63/√N).
 * Item 5: same seed → identical bytes; another seed → different positions, but the
 *   aggregate count within 5 standard deviations of the first (σ_N ≈ N·CV(v)/√N, CV(v)
 *   the coefficient of variation of the particle volume in the sample).
 * Jamming: a mix with v_a0 ≈ 0.7 cannot be packed by random sequential addition; with
 *   a low attempt limit the generator must stop quickly with LASR_ERR_INPUT and name the
 *   achieved fraction.
 */
#include "lasr/geom.h"
#include "testlib.h"

#include <stdlib.h>
#include <string.h>

static lasr_geom_config config(lasr_shape shape, uint64_t seed)
{
    lasr_geom_config c = {0};
    c.specimen.shape = shape;
    c.specimen.size[0] = 80.0;
    c.specimen.size[1] = 60.0;
    c.specimen.size[2] = 70.0;
    c.specimen.diameter = 60.0;
    c.specimen.height = 90.0;
    c.mix = (lasr_mix){.cement_kg_m3 = 300, .water_cement = 0.5, .air_fraction = 0.03,
                       .rho_cement = 3150, .rho_water = 1000, .d_min = 5, .d_max = 12,
                       .fuller_n = 0.5};
    c.seed = seed;
    c.gap_kappa = 0.2;
    c.surface_clearance = 0.5;
    c.boundary_spacing = 1.5;
    c.max_attempts_per_particle = 100000;
    return c;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Kolmogorov–Smirnov statistic of n diameters against the sieve CDF. */
static double ks(const lasr_mix *mix, const double *d_in, int64_t n)
{
    double *d = malloc((size_t)n * sizeof *d);
    memcpy(d, d_in, (size_t)n * sizeof *d);
    qsort(d, (size_t)n, sizeof *d, cmp_double);
    double D = 0;
    for (int64_t k = 0; k < n; k++) {
        double F = lasr_sieve_cdf(mix, d[k]);
        D = fmax(D, fmax((double)(k + 1) / (double)n - F, F - (double)k / (double)n));
    }
    free(d);
    return D;
}

static void item4(const lasr_mesh *m, const lasr_geom_config *c, const char *name)
{
    double d0 = c->mix.d_min, gap = c->gap_kappa * d0, clear = c->surface_clearance * d0;
    int64_t na = m->n_aggregates;
    double worst_gap = HUGE_VAL, worst_clear = HUGE_VAL, vol = 0;
    int order_ok = 1;
    for (int64_t i = 0; i < na; i++) {
        const double *x = m->x + 3 * i;
        double r = 0.5 * m->d[i];
        vol += M_PI / 6.0 * m->d[i] * m->d[i] * m->d[i];
        order_ok &= m->surface[i] == 0 && (i == 0 || m->d[i] <= m->d[i - 1]);
        order_ok &= m->d[i] >= c->mix.d_min && m->d[i] <= c->mix.d_max;
        for (int64_t j = i + 1; j < na; j++) {
            const double *y = m->x + 3 * j;
            double dist = sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1])
                               + (x[2] - y[2]) * (x[2] - y[2]));
            worst_gap = fmin(worst_gap, dist - 0.5 * (m->d[i] + m->d[j]));
        }
        double s;
        if (c->specimen.shape == LASR_SHAPE_PRISM) {
            s = HUGE_VAL;
            for (int k = 0; k < 3; k++)
                s = fmin(s, fmin(x[k] - r, c->specimen.size[k] - x[k] - r));
        } else {
            double R = 0.5 * c->specimen.diameter;
            double rho = sqrt((x[0] - R) * (x[0] - R) + (x[1] - R) * (x[1] - R));
            s = fmin(R - rho - r, fmin(x[2] - r, c->specimen.height - x[2] - r));
        }
        worst_clear = fmin(worst_clear, s);
    }
    double V = lasr_specimen_volume(&c->specimen), target = lasr_mix_simulated_fraction(&c->mix);
    double dmax = c->mix.d_max, slack = M_PI / 12.0 * dmax * dmax * dmax / V;
    double D = ks(&c->mix, m->d, na), crit = 1.63 / sqrt((double)na);
    printf("%s: %lld aggregates, smallest gap %.4g mm (κd0 = %g), smallest clearance %.4g mm "
           "(%g), fraction %.4f (target %.4f ± %.4f), KS D = %.4f (1%% critical %.4f)\n",
           name, (long long)na, worst_gap, gap, worst_clear, clear, vol / V, target, slack, D,
           crit);
    CHECK(order_ok);
    /* round-off margin on distances of O(100) mm: 1e-9 mm */
    CHECK(worst_gap >= gap - 1e-9);
    CHECK(worst_clear >= clear - 1e-9);
    CHECK(fabs(vol / V - target) <= slack);
    CHECK(D < crit);
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    ctx->log_level = LASR_LOG_QUIET;

    lasr_geom_config c = config(LASR_SHAPE_PRISM, 2026);
    lasr_mesh *a = NULL, *b = NULL, *e = NULL;
    CHECK(lasr_mesh_generate(ctx, &c, NULL, &a) == LASR_OK);
    if (!a)
        fprintf(stderr, "%s\n", ctx->message);
    CHECK(lasr_mesh_generate(ctx, &c, NULL, &b) == LASR_OK);
    lasr_geom_config c2 = config(LASR_SHAPE_PRISM, 2027);
    CHECK(lasr_mesh_generate(ctx, &c2, NULL, &e) == LASR_OK);
    if (a && b && e) {
        item4(a, &c, "prism seed 2026");
        item4(e, &c2, "prism seed 2027");
        /* item 5: same seed, same bytes */
        CHECK(a->n_particles == b->n_particles && a->n_tets == b->n_tets);
        if (a->n_particles == b->n_particles && a->n_tets == b->n_tets) {
            size_t np = (size_t)a->n_particles, nf = (size_t)a->n_facets;
            CHECK(memcmp(a->x, b->x, 3 * np * sizeof(double)) == 0);
            CHECK(memcmp(a->d, b->d, np * sizeof(double)) == 0);
            CHECK(memcmp(a->surface, b->surface, np) == 0);
            CHECK(memcmp(a->tet, b->tet, 4 * (size_t)a->n_tets * sizeof(int64_t)) == 0);
            CHECK(memcmp(a->facet_area, b->facet_area, nf * sizeof(double)) == 0);
            CHECK(memcmp(a->facet_vertex, b->facet_vertex, 9 * nf * sizeof(double)) == 0);
            CHECK(memcmp(a->cell_volume, b->cell_volume, np * sizeof(double)) == 0);
        }
        /* another seed: different aggregates, same statistics */
        int64_t n = a->n_aggregates < e->n_aggregates ? a->n_aggregates : e->n_aggregates;
        CHECK(memcmp(a->x, e->x, 3 * (size_t)n * sizeof(double)) != 0);
        double s1 = 0, s2 = 0;
        for (int64_t i = 0; i < a->n_aggregates; i++) {
            double v = pow(a->d[i], 3);
            s1 += v;
            s2 += v * v;
        }
        double na = (double)a->n_aggregates, mean = s1 / na, cv = sqrt(s2 / na - mean * mean) / mean;
        double sigma = cv * sqrt(na);
        printf("counts %lld vs %lld, sigma %.3g\n", (long long)a->n_aggregates,
               (long long)e->n_aggregates, sigma);
        CHECK(fabs((double)(a->n_aggregates - e->n_aggregates)) < 5.0 * sigma);
        /* boundary nodes: same lattice, jitter from the seed */
        CHECK(a->n_particles - a->n_aggregates == e->n_particles - e->n_aggregates);
    }
    lasr_mesh_destroy(&a);
    lasr_mesh_destroy(&b);
    lasr_mesh_destroy(&e);

    c = config(LASR_SHAPE_CYLINDER, 99);
    CHECK(lasr_mesh_generate(ctx, &c, NULL, &a) == LASR_OK);
    if (a)
        item4(a, &c, "cylinder seed 99");
    lasr_mesh_destroy(&a);

    /* KS on a large sieve sample alone (≈ 2·10⁴ sizes): a sharper test of the sampler
     * with the generator the pipeline uses. */
    {
        gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
        gsl_rng_set(r, 12345);
        double *d = NULL;
        int64_t n = 0;
        CHECK(lasr_sieve_sample(ctx, &c.mix, 1e7, r, &d, &n) == LASR_OK);
        double D = ks(&c.mix, d, n), crit = 1.63 / sqrt((double)n);
        printf("sieve alone: %lld sizes, KS D = %.4f (1%% critical %.4f)\n", (long long)n, D, crit);
        CHECK(n > 10000);
        CHECK(D < crit);
        free(d);
        gsl_rng_free(r);
    }

    /* Jamming: no air and w/c 0.05 give v_a ≈ 0.89 and, with d0/da = 5/32,
     * v_a0 = 0.89 (1 − √(5/32)) ≈ 0.54, beyond what random sequential addition with gaps
     * reaches (≈ 0.4–0.5 of effective volume). */
    {
        c = config(LASR_SHAPE_PRISM, 5);
        c.mix.air_fraction = 0.0;
        c.mix.water_cement = 0.05;
        c.mix.d_max = 32;
        c.max_attempts_per_particle = 20000;
        lasr_ctx *ec = NULL;
        lasr_ctx_create(&ec);
        ec->log_level = LASR_LOG_QUIET;
        double t0 = lasr_wtime();
        lasr_mesh *j = NULL;
        int st = lasr_mesh_generate(ec, &c, NULL, &j);
        double dt = lasr_wtime() - t0;
        printf("jamming: status %d after %.2f s: %s\n", st, dt, ec->message);
        CHECK(st == LASR_ERR_INPUT);
        CHECK(j == NULL);
        CHECK(strstr(ec->message, "achieved aggregate volume fraction") != NULL);
        CHECK(strstr(ec->message, "target") != NULL);
        /* no time assertion: a hang is caught by the test's ctest timeout */
        lasr_ctx_destroy(&ec);
    }
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
