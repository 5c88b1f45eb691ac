/* test_geom_unit.c — geometry stages in isolation and their failure paths:
 * Delaunay shim, boundary nodes, configuration checks, tessellation errors and the
 * pre-processor reader's error messages.
 */
#include "lasr/geom.h"
#include "testlib.h"

#include <stdlib.h>
#include <string.h>

static lasr_geom_config config(void)
{
    lasr_geom_config c = {0};
    c.specimen.shape = LASR_SHAPE_PRISM;
    c.specimen.size[0] = c.specimen.size[1] = c.specimen.size[2] = 80.0;
    c.mix = (lasr_mix){.cement_kg_m3 = 300, .water_cement = 0.5, .air_fraction = 0.03,
                       .rho_cement = 3150, .rho_water = 1000, .d_min = 6, .d_max = 12,
                       .fuller_n = 0.5};
    c.seed = 3;
    c.gap_kappa = 0.2;
    c.surface_clearance = 0.5;
    c.boundary_spacing = 1.5;
    return c;
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    ctx->log_level = LASR_LOG_QUIET;
    int64_t nt = 0, *tet = NULL;

    /* --- Delaunay -------------------------------------------------------------- */
    {
        /* unit cube corners (co-spherical: any split is Delaunay) plus an inner point */
        double x[27] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1,
                        0.4, 0.45, 0.55};
        CHECK(lasr_delaunay(ctx, 9, x, &nt, &tet) == LASR_OK);
        double v = 0;
        int pos = 1, used[9] = {0};
        for (int64_t t = 0; t < nt; t++) {
            const int64_t *q = tet + 4 * t;
            double vt = lasr_tet_volume(x + 3 * q[0], x + 3 * q[1], x + 3 * q[2], x + 3 * q[3]);
            pos &= vt > 0;
            v += vt;
            for (int a = 0; a < 4; a++)
                used[q[a]] = 1;
        }
        CHECK(pos);
        /* the cells tile the hull, the unit cube: round-off */
        CHECK_CLOSE(v, 1.0, 1e-14, 0.0);
        int all = 1;
        for (int i = 0; i < 9; i++)
            all &= used[i];
        CHECK(all);
        free(tet);
        tet = NULL;

        lasr_error_clear(ctx);
        CHECK(lasr_delaunay(ctx, 3, x, &nt, &tet) == LASR_ERR_INPUT);
        CHECK(tet == NULL);
        double flat[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0.3, 0.6, 0};
        lasr_error_clear(ctx);
        CHECK(lasr_delaunay(ctx, 5, flat, &nt, &tet) == LASR_ERR_INPUT);
        CHECK(strstr(ctx->message, "dimension") != NULL);
        double dup[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0};
        lasr_error_clear(ctx);
        CHECK(lasr_delaunay(ctx, 5, dup, &nt, &tet) == LASR_ERR_INPUT);
        CHECK(strstr(ctx->message, "duplicate") != NULL);
    }

    /* --- boundary nodes -------------------------------------------------------- */
    {
        gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
        lasr_specimen s = {.shape = LASR_SHAPE_PRISM, .size = {30, 20, 10}};
        int64_t n = 0;
        double *x = NULL;
        uint8_t *sb = NULL;
        CHECK(lasr_boundary_nodes(ctx, &s, 4.0, r, &n, &x, &sb) == LASR_OK);
        /* lattice 8×5×3 segments (round(30/4), round(20/4), round(10/4)): surface points
         * of the 9×6×4 lattice = 216 − 7·4·2 = 160 */
        CHECK(n == 160);
        int bits_ok = 1, corners = 0;
        double dmin = HUGE_VAL;
        for (int64_t i = 0; i < n; i++) {
            const double *p = x + 3 * i;
            uint8_t b = 0;
            for (int a = 0; a < 3; a++) {
                if (p[a] == 0.0)
                    b |= (uint8_t)(LASR_SURF_XMIN << (2 * a));
                if (p[a] == s.size[a])
                    b |= (uint8_t)(LASR_SURF_XMAX << (2 * a));
                bits_ok &= p[a] >= 0.0 && p[a] <= s.size[a];
            }
            bits_ok &= b == sb[i] && b != 0;
            corners += __builtin_popcount(b) == 3;
            for (int64_t j = 0; j < i; j++) {
                const double *q = x + 3 * j;
                dmin = fmin(dmin, sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1])
                                       + (p[2] - q[2]) * (p[2] - q[2])));
            }
        }
        CHECK(bits_ok);
        CHECK(corners == 8);
        /* jitter ≤ 0.2 of a step (steps 3.75, 4, 3.33): nodes ≥ 0.6 of the smallest step
         * apart along any axis */
        CHECK(dmin >= 0.6 * 10.0 / 3.0 - 1e-12);
        free(x);
        free(sb);

        lasr_specimen cy = {.shape = LASR_SHAPE_CYLINDER, .diameter = 40, .height = 30};
        CHECK(lasr_boundary_nodes(ctx, &cy, 4.0, r, &n, &x, &sb) == LASR_OK);
        int on = 1, ring0 = 0, ring1 = 0;
        for (int64_t i = 0; i < n; i++) {
            const double *p = x + 3 * i;
            double rho = sqrt((p[0] - 20) * (p[0] - 20) + (p[1] - 20) * (p[1] - 20));
            int lat = fabs(rho - 20) < 1e-12, bot = p[2] == 0.0, top = p[2] == 30.0;
            uint8_t b = (uint8_t)((lat ? LASR_SURF_LATERAL : 0) | (bot ? LASR_SURF_ZMIN : 0)
                                  | (top ? LASR_SURF_ZMAX : 0));
            on &= b == sb[i] && b != 0 && rho <= 20 + 1e-12;
            ring0 += b == (LASR_SURF_LATERAL | LASR_SURF_ZMIN);
            ring1 += b == (LASR_SURF_LATERAL | LASR_SURF_ZMAX);
        }
        CHECK(on);
        /* round(2π·20/4) = 31 nodes on each edge circle */
        CHECK(ring0 == 31 && ring1 == 31);
        free(x);
        free(sb);
        gsl_rng_free(r);
    }

    /* --- configuration and specimen volume ----------------------------------------- */
    {
        lasr_specimen cy = {.shape = LASR_SHAPE_CYLINDER, .diameter = 10, .height = 3};
        CHECK_CLOSE(lasr_specimen_volume(&cy), M_PI * 25 * 3, 1e-15, 0);
        lasr_geom_config c = config();
        lasr_mesh *m = NULL;
        c.boundary_spacing = 2.5;
        lasr_error_clear(ctx);
        CHECK(lasr_mesh_generate(ctx, &c, NULL, &m) == LASR_ERR_INPUT && m == NULL);
        c = config();
        c.mix.d_max = c.mix.d_min;
        lasr_error_clear(ctx);
        CHECK(lasr_mesh_generate(ctx, &c, NULL, &m) == LASR_ERR_INPUT && m == NULL);
        c = config();
        c.specimen.shape = LASR_SHAPE_EXTERNAL;
        lasr_error_clear(ctx);
        CHECK(lasr_mesh_generate(ctx, &c, NULL, &m) == LASR_ERR_INPUT && m == NULL);
        c = config();
        c.mix.d_max = 78; /* a 78 mm aggregate with 3 mm clearance cannot fit in 80 mm */
        lasr_error_clear(ctx);
        CHECK(lasr_mesh_generate(ctx, &c, NULL, &m) == LASR_ERR_INPUT && m == NULL);
        c = config();
        lasr_error_clear(ctx);
        CHECK(lasr_mesh_generate(ctx, &c, NULL, &m) == LASR_OK);
        if (m) {
            /* particle layout of mesh.h: aggregates first (no surface bits), largest first */
            int ok = 1;
            for (int64_t i = 0; i < m->n_particles; i++)
                ok &= (i < m->n_aggregates) == (m->surface[i] == 0)
                      && (i >= m->n_aggregates ? m->d[i] == 1.1 * 6.0
                                               : (i == 0 || m->d[i] <= m->d[i - 1]));
            CHECK(ok);
            CHECK(m->source_index == NULL);
            /* re-tessellating replaces the facet arrays and gives the same cells */
            double v0 = m->cell_volume[0];
            CHECK(lasr_tessellate(ctx, m) == LASR_OK);
            CHECK(m->cell_volume[0] == v0);
        }
        lasr_mesh_destroy(&m);
        CHECK(m == NULL);
        lasr_mesh_destroy(&m); /* NULL-safe */
    }

    /* --- tessellation errors ---------------------------------------------------- */
    {
        lasr_mesh *m = NULL;
        CHECK(lasr_mesh_alloc_particles(&m, 4) == LASR_OK);
        double x[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}; /* flat */
        memcpy(m->x, x, sizeof x);
        m->n_tets = 1;
        m->tet = malloc(4 * sizeof *m->tet);
        for (int a = 0; a < 4; a++) {
            m->tet[a] = a;
            m->d[a] = 0.1;
        }
        lasr_error_clear(ctx);
        CHECK(lasr_tessellate(ctx, m) == LASR_ERR_NUMERIC);
        CHECK(strstr(ctx->message, "flat") != NULL);
        m->x[11] = 1.0;     /* now a proper tet ... */
        m->d[0] = 3.0;      /* ... but particle 0 swallows particle 1's centre */
        lasr_error_clear(ctx);
        CHECK(lasr_tessellate(ctx, m) == LASR_ERR_INPUT);
        m->d[0] = 0.1;
        m->tet[3] = 7;
        lasr_error_clear(ctx);
        CHECK(lasr_tessellate(ctx, m) == LASR_ERR_INPUT);
        lasr_mesh_destroy(&m);
    }

    /* --- pre-processor reader errors ------------------------------------------------ */
    {
        const char *dir = lasr_test_tmpdir();
        char prefix[4200], path[4300];
        snprintf(prefix, sizeof prefix, "%s/bad", dir);
        lasr_mesh *m = NULL;
        lasr_error_clear(ctx);
        CHECK(lasr_mesh_read_preprocessor(ctx, prefix, 3.0, &m) == LASR_ERR_INPUT);
        CHECK(strstr(ctx->message, "bad-data-particles.dat") != NULL);
        snprintf(path, sizeof path, "%s-data-particles.dat", prefix);
        write_file(path, "// comment\n# n x y z d\n0 0 0 0 0\n1 1 0 0 0\n2 0 1 0 0\n"
                         "3 0 0 1 0\n4 0.2 0.2 zz 0.1\n");
        lasr_error_clear(ctx);
        CHECK(lasr_mesh_read_preprocessor(ctx, prefix, 3.0, &m) == LASR_ERR_INPUT);
        CHECK(strstr(ctx->message, "bad-data-particles.dat:7:") != NULL);
        write_file(path, "0 0 0 0 0\n1 1 0 0 0\n2 0 1 0 0\n3 0 0 1 0\n4 0.2 0.2 0.2 0.1\n");
        lasr_error_clear(ctx);
        CHECK(lasr_mesh_read_preprocessor(ctx, prefix, 3.0, &m) == LASR_ERR_INPUT);
        CHECK(strstr(ctx->message, "bad-data-tets.dat") != NULL);
        snprintf(path, sizeof path, "%s-data-tets.dat", prefix);
        write_file(path, "0 1 2 4\n0 1 9 3\n");
        lasr_error_clear(ctx);
        CHECK(lasr_mesh_read_preprocessor(ctx, prefix, 3.0, &m) == LASR_ERR_INPUT);
        CHECK(m == NULL);
        /* A valid file: 4 surface nodes and one aggregate, 4 tets around it, the last one
         * given negatively oriented (reoriented on reading). */
        write_file(path, "0 1 2 4\n0 1 4 3\n0 2 3 4\n1 2 3 4\n");
        lasr_error_clear(ctx);
        int st = lasr_mesh_read_preprocessor(ctx, prefix, 0.1, &m);
        if (st)
            fprintf(stderr, "%s\n", ctx->message);
        CHECK(st == LASR_OK);
        if (m) {
            CHECK(m->n_aggregates == 1 && m->d[0] == 0.1 && m->source_index[0] == 4);
            CHECK(m->specimen.shape == LASR_SHAPE_EXTERNAL);
            /* the hull is the tet (0,0,0),(1,0,0),(0,1,0),(0,0,1): volume 1/6 */
            CHECK_CLOSE(m->volume_specimen, 1.0 / 6.0, 1e-15, 0);
            int pos = 1;
            for (int64_t t = 0; t < m->n_tets; t++) {
                const int64_t *q = m->tet + 4 * t;
                pos &= lasr_tet_volume(m->x + 3 * q[0], m->x + 3 * q[1], m->x + 3 * q[2],
                                       m->x + 3 * q[3]) > 0;
            }
            CHECK(pos);
            /* node 0 at the origin lies on three box faces; node 3 (0,0,1) on xmin, ymin, zmax */
            CHECK(m->surface[1] == (LASR_SURF_XMIN | LASR_SURF_YMIN | LASR_SURF_ZMIN));
            CHECK(m->surface[4] == (LASR_SURF_XMIN | LASR_SURF_YMIN | LASR_SURF_ZMAX));
            double vc = 0;
            for (int64_t i = 0; i < m->n_particles; i++)
                vc += m->cell_volume[i];
            CHECK_CLOSE(vc, 1.0 / 6.0, 1e-14, 0);
        }
        lasr_mesh_destroy(&m);
    }
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
