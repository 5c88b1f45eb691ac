/* bench_chem.c — chemistry benchmark (BENCHMARKS.md, "Chemistry (issue 4)"): for N
 * aggregates (Fuller 6–12 mm, the chem_ctp_38C mix) over two years at 38 °C and rtol 1e-6,
 * the run time, peak memory and CVODE statistics of each Jacobian strategy, the cost per
 * aggregate per right-hand-side evaluation inside the run (run CPU time / (nfe N)) against
 * the RHS arithmetic alone (the kernel timed in a loop), and the cost of one N_Vector
 * norm for scale (both in process CPU time).  Wall and process CPU seconds are both
 * printed: on a shared machine the wall time includes waiting for a core.
 * Usage: bench_chem N [block|klu] [wrms|max] [stop|interp] [THREADS] [MAX_STEP_DAYS]
 *   stop|interp    output times by exact CVODE stops, or by interpolation (default stop)
 *   THREADS        solver threads (default 1)
 *   MAX_STEP_DAYS  CVODE's largest step in days, 0 = none (default 7)
 *   RTOL           relative tolerance (default 1e-6; atol = 1e-3 rtol)
 * BENCH_MICRO=0 in the environment skips the RHS and norm micro-benchmarks (for
 * instruction counts of the integration alone). */
#include "asr_alnaggar2013.h"
#include "lasr/chem.h"
#include "lasr/geom.h"

#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
    int64_t n = argc > 1 ? atoll(argv[1]) : 100000;
    int klu = argc > 2 && strcmp(argv[2], "klu") == 0;
    int norm_max = argc > 3 && strcmp(argv[3], "max") == 0;
    int interp = argc > 4 && strcmp(argv[4], "interp") == 0;
    int threads = argc > 5 ? atoi(argv[5]) : 1;
    double max_step = argc > 6 ? atof(argv[6]) : 7.0;
    double rtol = argc > 7 ? atof(argv[7]) : 1e-6;
    int micro = !(getenv("BENCH_MICRO") && strcmp(getenv("BENCH_MICRO"), "0") == 0);
    lasr_ctx *ctx;
    lasr_ctx_create(&ctx);
    lasr_asr_alnaggar_params p;
    lasr_asr_alnaggar_defaults(&p);
    lasr_mix mix = {.d_min = 6, .d_max = 12, .fuller_n = 0.5};
    double *D = malloc((size_t)n * sizeof(double));
    for (int64_t i = 0; i < n; i++)
        D[i] = lasr_sieve_diameter(&mix, (i + 0.5) / (double)n);
    lasr_history T = {.kind = LASR_HIST_CONST, .value = 311.15};
    lasr_history H = {.kind = LASR_HIST_CONST, .value = 1.0};
    lasr_env *env;
    lasr_env_create(ctx, &T, 0.0, &H, &env);

    /* RHS arithmetic alone, at a mid-run state */
    const lasr_asr_ops *ops = &lasr_asr_alnaggar2013_ops;
    double *aux = malloc((size_t)(n * ops->n_aux) * sizeof(double));
    double *y = malloc(2 * (size_t)n * sizeof(double)), *yd = malloc(2 * (size_t)n * sizeof(double));
    ops->prepare(&p, n, D, aux);
    for (int64_t i = 0; i < n; i++) {
        y[2 * i] = 0.5 * (double)(i % 1000) / 1000.0;
        y[2 * i + 1] = 0.3;
    }
    lasr_asr_env e = {311.15, 1.0};
    int reps = micro ? (int)(2e7 / (double)n) + 1 : 1;
    double t0 = cpu_s();
    for (int r = 0; r < reps; r++)
        ops->rhs(&p, &e, n, aux, y, yd);
    double ns_rhs = (cpu_s() - t0) / ((double)reps * (double)n) * 1e9;

    /* one WRMS norm over the 2n states */
    SUNContext sctx;
    SUNContext_Create(NULL, &sctx);
    N_Vector v = N_VMake_Serial(2 * n, yd, sctx), w = N_VMake_Serial(2 * n, y, sctx);
    t0 = cpu_s();
    double acc = 0.0;
    for (int r = 0; r < reps; r++)
        acc += N_VWrmsNorm(v, w);
    double ns_norm = (cpu_s() - t0) / ((double)reps * (double)n) * 1e9;

    lasr_chem_config cfg = {.ops = ops, .par = &p, .rtol = rtol, .atol = 1e-3 * rtol,
                            .max_step_days = max_step,
                            .jacobian = klu ? LASR_CHEM_JAC_KLU : LASR_CHEM_JAC_BLOCK,
                            .norm_max = norm_max, .output_interp = interp, .threads = threads};
    lasr_chem *c;
    t0 = lasr_wtime();
    double c0 = cpu_s();
    if (lasr_chem_create(ctx, &cfg, env, n, D, &c)) {
        fprintf(stderr, "%s\n", ctx->message);
        return 1;
    }
    double *alpha = malloc((size_t)n * sizeof(double));
    double *water = malloc((size_t)n * sizeof(double));
    /* BENCH_SERIES=FILE: mean reaction degree and mean imbibed water (kg) at every output,
     * to compare variants (the observation is outside the timed integration only in
     * cost: it is one pass per output). */
    FILE *series = getenv("BENCH_SERIES") ? fopen(getenv("BENCH_SERIES"), "w") : NULL;
    for (int k = 1; k <= 105; k++) {
        if (lasr_chem_advance(ctx, c, k < 105 ? 7.0 * k : 730.0)) {
            fprintf(stderr, "%s\n", ctx->message);
            return 1;
        }
        if (series) {
            lasr_chem_observe(c, alpha, water, NULL);
            double sa = 0.0, sw = 0.0;
            for (int64_t i = 0; i < n; i++)
                sa += alpha[i], sw += water[i];
            fprintf(series, "%g %.17g %.17g\n", lasr_chem_time(c), sa / (double)n, sw / (double)n);
        }
        if (getenv("BENCH_TRACE") && (k & (k - 1)) == 0) {
            lasr_chem_stats s1;
            lasr_chem_get_stats(c, &s1);
            printf("  t=%5.0f d  nst=%ld\n", 7.0 * k, s1.nst);
        }
    }
    if (series)
        fclose(series);
    lasr_chem_observe(c, alpha, NULL, NULL);
    double wall = lasr_wtime() - t0, cpu = cpu_s() - c0;
    lasr_chem_stats st;
    lasr_chem_get_stats(c, &st);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    double sum_alpha = 0.0;
    for (int64_t i = 0; i < n; i++)
        sum_alpha += alpha[i];
    printf("N=%lld jac=%s norm=%s out=%s threads=%d max_step=%g wall=%.3f s cpu=%.3f s  peak_rss=%.1f MB  nst=%ld nfe=%ld nni=%ld nsetups=%ld njev=%ld "
           "netf=%ld ncfn=%ld  cpu/(nfe N)=%.1f ns  rhs_alone=%.1f ns  wrms_norm=%.2f ns per aggregate "
           "(check %g %.17g mean alpha %.17g)\n",
           (long long)n, klu ? "klu" : "block", norm_max ? "max" : "wrms", interp ? "interp" : "stop",
           threads, max_step, wall, cpu, ru.ru_maxrss / 1024.0, st.nst, st.nfe, st.nni,
           st.nsetups, st.njev, st.netf, st.ncfn, cpu / ((double)st.nfe * (double)n) * 1e9, ns_rhs,
           ns_norm, acc > 0 ? 1.0 : 0.0, alpha[0], sum_alpha / (double)n);
    lasr_chem_destroy(&c);
    N_VDestroy(v);
    N_VDestroy(w);
    SUNContext_Free(&sctx);
    lasr_env_destroy(&env);
    lasr_ctx_destroy(&ctx);
    free(D), free(aux), free(y), free(yd), free(alpha), free(water);
    return 0;
}
