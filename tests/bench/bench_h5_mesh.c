/* bench_h5_mesh.c — filters and chunking of the mesh in HDF5, side by side.
 *
 * usage: bench_h5_mesh a b c d0 da [seed [dir]]
 * Generates the prism's mesostructure once (mix as bench_mesh), then writes /mesh
 * (lasr_h5_write_mesh) into DIR (default /tmp) once per filter setting and detail level,
 * and prints one table row per write: detail, integer filters, floating-point filters,
 * chunk rows, wall and CPU seconds of the write (close included, no fsync: what
 * `lasr mesh` does; CPU = user + system of the process, the figure that a machine shared
 * with other jobs disturbs least), file MB.  Each file is deleted after it is measured.  Not a test: BENCHMARKS.md
 * records its numbers with the command that produced them.
 */
#include "lasr/geom.h"
#include "lasr/h5.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *filter_name(int shuffle, int deflate, char *buf, size_t size)
{
    if (!deflate)
        return shuffle ? "shuffle" : "none";
    snprintf(buf, size, "%sdeflate %d", shuffle ? "shuffle + " : "", deflate);
    return buf;
}

static double cpu_seconds(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
}

/* Write the mesh with filters f; wall seconds (CPU seconds in *cpu, file size in MB in
 * *mb), or a negative time on error. */
static double write_once(lasr_ctx *ctx, const lasr_mesh *m, const char *path, const lasr_h5_filters *f, int full,
                         double *cpu, double *mb)
{
    lasr_h5 *h5 = NULL;
    double t0 = lasr_wtime(), c0 = cpu_seconds();
    if (lasr_h5_create(ctx, path, &h5) != LASR_OK)
        return -1.0;
    lasr_h5_set_filters(h5, f);
    if (lasr_h5_write_mesh(ctx, h5, m, full) != LASR_OK) {
        lasr_h5_abort(&h5);
        return -1.0;
    }
    if (lasr_h5_close(ctx, &h5) != LASR_OK)
        return -1.0;
    double t = lasr_wtime() - t0;
    *cpu = cpu_seconds() - c0;
    struct stat sb;
    *mb = stat(path, &sb) == 0 ? (double)sb.st_size / 1e6 : -1.0;
    unlink(path);
    return t;
}

int main(int argc, char **argv)
{
    if (argc < 6) {
        fprintf(stderr, "usage: %s a b c d0 da [seed [dir]]\n", argv[0]);
        return 2;
    }
    lasr_geom_config c = {0};
    c.specimen.shape = LASR_SHAPE_PRISM;
    for (int a = 0; a < 3; a++)
        c.specimen.size[a] = atof(argv[1 + a]);
    c.mix = (lasr_mix){.cement_kg_m3 = 300, .water_cement = 0.5, .air_fraction = 0.03,
                       .rho_cement = 3150, .rho_water = 1000, .fuller_n = 0.5};
    c.mix.d_min = atof(argv[4]);
    c.mix.d_max = atof(argv[5]);
    c.seed = argc > 6 ? strtoull(argv[6], NULL, 10) : 1;
    const char *dir = argc > 7 ? argv[7] : "/tmp";
    c.gap_kappa = 0.2;
    c.surface_clearance = 0.5;
    c.boundary_spacing = 1.5;
    c.max_attempts_per_particle = 100000;

    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    ctx->log_level = LASR_LOG_QUIET;
    lasr_timings t = {0};
    lasr_mesh *m = NULL;
    double t0 = lasr_wtime();
    if (lasr_mesh_generate(ctx, &c, &t, &m) != LASR_OK) {
        fprintf(stderr, "error: %s\n", ctx->message);
        lasr_ctx_destroy(&ctx);
        return 1;
    }
    printf("mesh: %lld particles, %lld facets, generated in %.2f s\n", (long long)m->n_particles,
           (long long)m->n_facets, lasr_wtime() - t0);
    enum { R16 = 1 << 16, R18 = 1 << 18 };
    /* {int shuffle, int deflate, float shuffle, float deflate, chunk rows} */
    const lasr_h5_filters settings[] = {
        {0, 0, 0, 0, R16}, {0, 1, 0, 1, R16}, {1, 1, 1, 1, R16},
        {1, 1, 0, 0, R16}, {1, 1, 0, 0, R18}, {1, 4, 0, 0, R16},
    };
    char path[4200], b1[64], b2[64];
    snprintf(path, sizeof path, "%s/bench_h5_mesh.%ld.h5", dir, (long)getpid());
    printf("| detail | integers | floating point | chunk rows | write s | CPU s | file MB |\n"
           "|---|---|---|---|---|---|---|\n");
    for (int full = 0; full < 2; full++)
        for (size_t k = 0; k < sizeof settings / sizeof settings[0]; k++) {
            const lasr_h5_filters *f = &settings[k];
            double mb = 0.0, cpu = 0.0, s = write_once(ctx, m, path, f, full, &cpu, &mb);
            if (s < 0) {
                fprintf(stderr, "error: %s\n", ctx->message);
                break;
            }
            printf("| %s | %s | %s | %d | %.2f | %.2f | %.0f |\n", full ? "full" : "lean",
                   filter_name(f->int_shuffle, f->int_deflate, b1, sizeof b1),
                   filter_name(f->float_shuffle, f->float_deflate, b2, sizeof b2), f->chunk_rows, s, cpu, mb);
            fflush(stdout);
        }
    lasr_mesh_destroy(&m);
    lasr_ctx_destroy(&ctx);
    return 0;
}
