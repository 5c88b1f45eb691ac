/* bench_mesh.c — wall time per stage and peak RSS of lasr_mesh_generate.
 *
 * usage: bench_mesh [prism a b c | cylinder D h] d0 da [seed [cement w/c air [kappa]]]
 * Prints one table row: particles, aggregates, tets, facets, seconds per stage
 * (sieve, placement, boundary, delaunay, tessellation), total wall seconds, process CPU
 * seconds (user + system, getrusage), peak RSS (MiB, ru_maxrss) and the achieved vs.
 * target aggregate fraction.  Not a test: BENCHMARKS.md
 * records its numbers with the command that produced them.
 */
#include "lasr/geom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

int main(int argc, char **argv)
{
    lasr_geom_config c = {0};
    int k = 1;
    if (argc < 6) {
        fprintf(stderr, "usage: %s prism a b c | cylinder D h  d0 da [seed [cement w/c air [kappa]]]\n",
                argv[0]);
        return 2;
    }
    if (strcmp(argv[k], "cylinder") == 0) {
        c.specimen.shape = LASR_SHAPE_CYLINDER;
        c.specimen.diameter = atof(argv[k + 1]);
        c.specimen.height = atof(argv[k + 2]);
        k += 3;
    } else {
        c.specimen.shape = LASR_SHAPE_PRISM;
        if (argc < 7)
            return 2;
        for (int a = 0; a < 3; a++)
            c.specimen.size[a] = atof(argv[k + 1 + a]);
        k += 4;
    }
    c.mix = (lasr_mix){.cement_kg_m3 = 300, .water_cement = 0.5, .air_fraction = 0.03,
                       .rho_cement = 3150, .rho_water = 1000, .fuller_n = 0.5};
    c.mix.d_min = atof(argv[k++]);
    c.mix.d_max = atof(argv[k++]);
    c.seed = argc > k ? strtoull(argv[k++], NULL, 10) : 1;
    if (argc > k + 2) {
        c.mix.cement_kg_m3 = atof(argv[k++]);
        c.mix.water_cement = atof(argv[k++]);
        c.mix.air_fraction = atof(argv[k++]);
    }
    c.gap_kappa = argc > k ? atof(argv[k++]) : 0.2;
    c.surface_clearance = 0.5;
    c.boundary_spacing = 1.5;
    c.max_attempts_per_particle = 100000;

    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    ctx->log_level = getenv("LASR_BENCH_DEBUG") ? LASR_LOG_DEBUG : LASR_LOG_QUIET;
    lasr_timings t = {0};
    lasr_mesh *m = NULL;
    double t0 = lasr_wtime();
    int st = lasr_mesh_generate(ctx, &c, &t, &m);
    double total = lasr_wtime() - t0;
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    if (st) {
        fprintf(stderr, "error: %s\n", ctx->message);
        lasr_ctx_destroy(&ctx);
        return 1;
    }
    double va = 0;
    for (int64_t i = 0; i < m->n_aggregates; i++)
        va += M_PI / 6 * pow(m->d[i], 3);
    printf("| %lld | %lld | %lld | %lld |", (long long)m->n_particles, (long long)m->n_aggregates,
           (long long)m->n_tets, (long long)m->n_facets);
    const char *stage[] = {"sieve", "placement", "boundary", "delaunay", "tessellation"};
    for (int s = 0; s < 5; s++)
        printf(" %.3f |", lasr_timings_get(&t, stage[s]));
    double cpu = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec
                 + 1e-6 * ru.ru_stime.tv_usec;
    printf(" %.2f | %.2f | %.0f | %.4f / %.4f |\n", total, cpu, ru.ru_maxrss / 1024.0,
           va / m->volume_specimen, lasr_mix_simulated_fraction(&c.mix));
    lasr_mesh_destroy(&m);
    lasr_ctx_destroy(&ctx);
    return 0;
}
