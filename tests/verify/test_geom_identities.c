/* test_geom_identities.c — exact geometric identities of generated meshes
 * (verification.md items 1 and 2) on a 100 mm cube and a 75 × 150 mm cylinder with
 * d0/da = 8/16 mm (a few hundred aggregates: fast).
 *
 * Item 1: per facet V_i + V_j = Aℓ/3; per tet Σ_12 (V_i + V_j) = V_tet; Σ_f Aℓ = 3 V_hull;
 *   Σ cells = V_hull; prism hull = abc (the 8 corners are nodes); cylinder hull between
 *   the inscribed n_θ-gon prism and πR²h.
 * Item 2: Σ ±a0 = 0 over the facets of every interior cell (+ when the particle is i,
 *   the facet normal then points out of its cell; − when it is j).
 * All tolerances are round-off: relative 1e-12 per facet/tet (a handful of flops on
 * O(1) values), 1e-10 on sums over ~10⁴ facets.
 */
#include "lasr/geom.h"
#include "testlib.h"

#include <stdlib.h>

static lasr_geom_config config(lasr_shape shape, uint64_t seed)
{
    lasr_geom_config c = {0};
    c.specimen.shape = shape;
    c.specimen.size[0] = c.specimen.size[1] = c.specimen.size[2] = 100.0;
    c.specimen.diameter = 75.0;
    c.specimen.height = 150.0;
    c.mix = (lasr_mix){.cement_kg_m3 = 300, .water_cement = 0.5, .air_fraction = 0.03,
                       .rho_cement = 3150, .rho_water = 1000, .d_min = 8, .d_max = 16,
                       .fuller_n = 0.5};
    c.seed = seed;
    c.gap_kappa = 0.2;
    c.surface_clearance = 0.5;
    c.boundary_spacing = 1.5;
    c.max_attempts_per_particle = 100000;
    return c;
}

static void identities(const lasr_mesh *m, const char *name)
{
    double e_facet = 0, e_tet = 0, sum_al = 0, sum_cells = 0, vhull = 0, min_a = HUGE_VAL;
    for (int64_t t = 0; t < m->n_tets; t++) {
        const int64_t *v = m->tet + 4 * t;
        double vt = lasr_tet_volume(m->x + 3 * v[0], m->x + 3 * v[1], m->x + 3 * v[2],
                                    m->x + 3 * v[3]);
        CHECK(vt > 0);
        vhull += vt;
        double s = 0;
        for (int64_t f = 12 * t; f < 12 * t + 12; f++) {
            double al3 = m->facet_area[f] * m->facet_length[f] / 3.0;
            double vv = m->facet_vol[2 * f] + m->facet_vol[2 * f + 1];
            e_facet = fmax(e_facet, fabs(vv - al3) / al3);
            s += vv;
            sum_al += 3.0 * al3;
            min_a = fmin(min_a, m->facet_area[f]);
        }
        e_tet = fmax(e_tet, fabs(s - vt) / vt);
    }
    for (int64_t i = 0; i < m->n_particles; i++)
        sum_cells += m->cell_volume[i];
    printf("%s: %lld particles (%lld aggregates), %lld tets, %lld folded; max facet err %.2g, "
           "max tet err %.2g, hull %.10g, exact %.10g\n",
           name, (long long)m->n_particles, (long long)m->n_aggregates, (long long)m->n_tets,
           (long long)m->n_folded_facets, e_facet, e_tet, vhull, m->volume_specimen);
    CHECK(m->n_facets == 12 * m->n_tets);
    /* Generated meshes keep the surface nodes apart (spacing 1.5 d0) and the aggregates
     * 0.5 d0 from the surface: no facet folds, so the identities below are exact. */
    CHECK(m->n_folded_facets == 0);
    CHECK(min_a > 0);
    CHECK(e_facet < 1e-12);
    CHECK(e_tet < 1e-12);
    CHECK_CLOSE(sum_al, 3.0 * vhull, 1e-10, 0.0);
    CHECK_CLOSE(sum_cells, vhull, 1e-10, 0.0);

    /* Item 2: closure of every interior (aggregate) cell, relative to Σ|a0| of the cell. */
    int64_t n = m->n_particles;
    double *acc = calloc((size_t)(3 * n), sizeof *acc), *mag = calloc((size_t)n, sizeof *mag);
    for (int64_t f = 0; f < m->n_facets; f++) {
        int64_t i = m->facet_node[2 * f], j = m->facet_node[2 * f + 1];
        const double *a = m->facet_area_vec + 3 * f;
        double na = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        for (int k = 0; k < 3; k++) {
            acc[3 * i + k] += a[k];
            acc[3 * j + k] -= a[k];
        }
        mag[i] += na;
        mag[j] += na;
        /* the stored a0 is the one whose projection is A */
        const double *nv = m->facet_frame + 9 * f;
        if (fabs(a[0] * nv[0] + a[1] * nv[1] + a[2] * nv[2] - m->facet_area[f])
            > 1e-12 * na) {
            CHECK(!"a0 . n == A");
            break;
        }
    }
    double e_close = 0, e_open = 0;
    for (int64_t i = 0; i < n; i++) {
        double r = sqrt(acc[3 * i] * acc[3 * i] + acc[3 * i + 1] * acc[3 * i + 1]
                        + acc[3 * i + 2] * acc[3 * i + 2]) / mag[i];
        if (m->surface[i] == 0)
            e_close = fmax(e_close, r);
        else
            e_open = fmax(e_open, r);
    }
    printf("%s: max closure error of interior cells %.2g (surface cells, open: up to %.2g)\n",
           name, e_close, e_open);
    CHECK(e_close < 1e-12);
    /* Control: surface cells are open (their missing face lies on the specimen surface),
     * so the closure test can fail. */
    CHECK(e_open > 1e-3);
    free(acc);
    free(mag);

    /* Frames: orthonormal, right-handed, n along x_j − x_i. */
    double e_frame = 0;
    for (int64_t f = 0; f < m->n_facets; f++) {
        const double *F = m->facet_frame + 9 * f, *xi = m->x + 3 * m->facet_node[2 * f],
                     *xj = m->x + 3 * m->facet_node[2 * f + 1];
        double nn = F[0] * F[0] + F[1] * F[1] + F[2] * F[2];
        double mm = F[3] * F[3] + F[4] * F[4] + F[5] * F[5];
        double nm = F[0] * F[3] + F[1] * F[4] + F[2] * F[5];
        double l0 = F[1] * F[5] - F[2] * F[4], l1 = F[2] * F[3] - F[0] * F[5],
               l2 = F[0] * F[4] - F[1] * F[3];
        double dl = fabs(l0 - F[6]) + fabs(l1 - F[7]) + fabs(l2 - F[8]);
        double dn = 0;
        for (int k = 0; k < 3; k++)
            dn += fabs(F[k] - (xj[k] - xi[k]) / m->facet_length[f]);
        e_frame = fmax(e_frame, fmax(fabs(nn - 1) + fabs(mm - 1) + fabs(nm), dl + dn));
    }
    CHECK(e_frame < 1e-13);
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    ctx->log_level = LASR_LOG_QUIET;
    lasr_timings tm = {0};

    lasr_geom_config c = config(LASR_SHAPE_PRISM, 42);
    lasr_mesh *m = NULL;
    int st = lasr_mesh_generate(ctx, &c, &tm, &m);
    if (st)
        fprintf(stderr, "%s\n", ctx->message);
    CHECK(st == LASR_OK);
    if (m) {
        identities(m, "cube");
        double vh = 0;
        for (int64_t i = 0; i < m->n_particles; i++)
            vh += m->cell_volume[i];
        /* the 8 corners are boundary nodes, so the hull is the cube to round-off */
        CHECK_CLOSE(vh, 1e6, 1e-10, 0.0);
        CHECK_CLOSE(m->volume_specimen, 1e6, 1e-15, 0.0);
    }
    const char *stages[] = {"sieve", "placement", "boundary", "delaunay", "tessellation"};
    for (int k = 0; k < 5; k++)
        CHECK(lasr_timings_get(&tm, stages[k]) >= 0);
    lasr_mesh_destroy(&m);

    c = config(LASR_SHAPE_CYLINDER, 7);
    st = lasr_mesh_generate(ctx, &c, NULL, &m);
    if (st)
        fprintf(stderr, "%s\n", ctx->message);
    CHECK(st == LASR_OK);
    if (m) {
        identities(m, "cylinder");
        double R = 37.5, h = 150.0, vh = 0;
        int64_t nring = 0;
        for (int64_t i = 0; i < m->n_particles; i++) {
            vh += m->cell_volume[i];
            nring += m->surface[i] == (LASR_SURF_LATERAL | LASR_SURF_ZMIN);
        }
        CHECK_CLOSE(m->volume_specimen, M_PI * R * R * h, 1e-15, 0.0);
        /* The hull contains the prism on the inscribed n-gon of the edge circles and is
         * contained in the cylinder (round-off margin 1e-10). */
        double vpoly = 0.5 * (double)nring * sin(2.0 * M_PI / (double)nring) * R * R * h;
        printf("cylinder: hull/exact %.6f, inscribed %d-gon prism/exact %.6f\n",
               vh / m->volume_specimen, (int)nring, vpoly / m->volume_specimen);
        CHECK(vh >= vpoly * (1 - 1e-10));
        CHECK(vh <= m->volume_specimen * (1 + 1e-10));
    }
    lasr_mesh_destroy(&m);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
