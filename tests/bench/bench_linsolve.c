/* bench_linsolve.c — KLU vs CHOLMOD on LDPM-like stiffness matrices (issue 3).
 *
 * Usage: bench_linsolve BACKEND NODES [ORDERING [GRAPH [SEED]]]
 *   BACKEND  klu | cholmod
 *   NODES    number of particles (6 DOF each)
 *   ORDERING metis (default) | amd
 *   GRAPH    delaunay (default: edges of the Delaunay tetrahedralization of random
 *            points, like an LDPM mesh) | radius
 *   SEED     default 1
 * One backend per process, so that the peak RSS (getrusage ru_maxrss) belongs to one
 * backend; tests/bench/bench_linsolve.sh runs the table.  The matrix is SPD: the free
 * LDPM-like stiffness (tests/common/testmat.c) + 1e-4·mean(diag)·I, so its
 * factorization work is the one of a constrained specimen.  Timed: symbolic analysis,
 * first factorization, refactorization with new values (α 0.25 → 0.3) on the same
 * pattern, one solve (the layer's residual check included, as in production); wall
 * and process-CPU seconds of each.  Prints one line of key=value pairs.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "lasr/linsolve.h"
#include "testmat.h"

/* 1-minute load average at the end: the other jobs sharing the 2 cores. */
static double load1(void)
{
    double l = -1;
    FILE *f = fopen("/proc/loadavg", "r");
    if (f) {
        if (fscanf(f, "%lf", &l) != 1) l = -1;
        fclose(f);
    }
    return l;
}

static double peak_rss_mb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_maxrss / 1024.0; /* ru_maxrss is in KiB on Linux */
}

/* Process CPU seconds (all threads): robust to other jobs on the machine, and for
 * CHOLMOD with multithreaded BLAS it shows the work, not the wall time. */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s klu|cholmod NODES [metis|amd [delaunay|radius [SEED]]]\n", argv[0]);
        return 2;
    }
    int kind = lasr_linsolve_kind_parse(argv[1]);
    int64_t nodes = atoll(argv[2]);
    const char *ord_s = argc > 3 ? argv[3] : "metis";
    const char *graph = argc > 4 ? argv[4] : "delaunay";
    uint64_t seed = argc > 5 ? (uint64_t)atoll(argv[5]) : 1;
    if (kind < 0 || kind == LASR_LINSOLVE_AUTO || nodes < 5 ||
        (strcmp(ord_s, "metis") && strcmp(ord_s, "amd")) ||
        (strcmp(graph, "delaunay") && strcmp(graph, "radius"))) {
        fprintf(stderr, "bench_linsolve: bad arguments\n");
        return 2;
    }
    lasr_ctx *ctx = NULL;
    if (lasr_ctx_create(&ctx)) return 3;
    lasr_testmat_ldpm_cfg cfg = lasr_testmat_ldpm_default(nodes, seed);
    cfg.shift = 1e-4;
    cfg.delaunay = strcmp(graph, "delaunay") == 0;
    lasr_csc A, A2;
    int64_t ne = 0;
    double t0 = lasr_wtime();
    int rc = lasr_testmat_ldpm(ctx, &cfg, &A, &ne);
    cfg.alpha = 0.3;
    if (!rc) rc = lasr_testmat_ldpm(ctx, &cfg, &A2, NULL);
    double t_gen = lasr_wtime() - t0;
    if (rc) {
        fprintf(stderr, "bench_linsolve: %s\n", ctx->message);
        return 3;
    }
    const int64_t n = A.n;
    double *b = malloc((size_t)n * sizeof *b), *x = malloc((size_t)n * sizeof *x);
    for (int64_t i = 0; i < n; i++) b[i] = 1.0 + (double)(i % 7);

    lasr_linsolve *ls = NULL;
    double ta = 0, tf = 0, tr = 0, ts = 0, c0 = 0, ca = 0, cf = 0, cr = 0, cs = 0;
    rc = lasr_linsolve_create(ctx, (lasr_linsolve_kind)kind, &ls);
    if (!rc)
        rc = lasr_linsolve_set_ordering(ctx, ls, strcmp(ord_s, "amd") ? LASR_LINSOLVE_ORDER_METIS
                                                                     : LASR_LINSOLVE_ORDER_AMD);
#define TIMED(call, tw, tc)                  \
    if (!rc) {                               \
        t0 = lasr_wtime();                   \
        c0 = cpu_s();                        \
        rc = (call);                         \
        tw = lasr_wtime() - t0;              \
        tc = cpu_s() - c0;                   \
    }
    TIMED(lasr_linsolve_analyze(ctx, ls, &A), ta, ca)
    TIMED(lasr_linsolve_factor(ctx, ls, &A), tf, cf)
    TIMED(lasr_linsolve_factor(ctx, ls, &A2), tr, cr)
    TIMED(lasr_linsolve_solve(ctx, ls, b, x), ts, cs)
#undef TIMED
    if (rc) {
        fprintf(stderr, "bench_linsolve: %s\n", ctx->message);
        return 3;
    }
    const lasr_linsolve_stats *st = lasr_linsolve_get_stats(ls);
    printf("backend=%s ordering=%s graph=%s nodes=%lld dof=%lld edges=%lld nnz=%lld "
           "nnz_per_row=%.1f t_gen=%.3f t_analyze=%.3f t_factor=%.3f t_refactor=%.3f "
           "t_solve=%.4f cpu_analyze=%.3f cpu_factor=%.3f cpu_refactor=%.3f cpu_solve=%.4f "
           "load1=%.2f factor_nnz=%.0f lib_mem_peak_mb=%.0f peak_rss_mb=%.0f "
           "rcond=%.3g backward_error=%.2g\n",
           lasr_linsolve_name(ls), ord_s, graph, (long long)nodes, (long long)n, (long long)ne,
           (long long)A.colptr[n], (double)A.colptr[n] / (double)n, t_gen, ta, tf, tr, ts, ca, cf, cr, cs, load1(),
           st->factor_nnz, st->mem_peak / 1048576.0, peak_rss_mb(), st->rcond_last,
           st->backward_error_last);
    lasr_linsolve_destroy(&ls);
    lasr_testmat_free(&A);
    lasr_testmat_free(&A2);
    free(b);
    free(x);
    lasr_ctx_destroy(&ctx);
    return 0;
}
