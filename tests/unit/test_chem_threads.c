/* test_chem_threads.c — cfg.threads: the threaded integration gives bitwise the same
 * states and the same CVODE statistics as the serial one (our vector operations compute
 * every entry alike however the range is split, and the sums use a slicing fixed
 * independently of the thread count), and repeated threaded runs are bitwise identical.
 * 2100 aggregates (4200 states): above the size below which the loops stay serial, so
 * the threads really share the work.  Both norms, both output modes.  A build without
 * OpenMP must refuse threads > 1 with LASR_ERR_INPUT.
 * The test re-executes itself with OMP_WAIT_POLICY=passive unless the variable is set:
 * with libgomp's default (spinning at every barrier) two threads on a loaded machine
 * waited for each other's time slices (measured 94 s against 3.3 s wall for 1e5
 * aggregates at load 11 on 2 cores, keys doc of solver.threads); libgomp reads the
 * variable when it loads, so it must be in the environment before the program starts. */
#include "asr_alnaggar2013.h"
#include "lasr/chem.h"
#include "testlib.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { N = 2100 };

static int run(lasr_ctx *ctx, lasr_chem_config *cfg, const lasr_env *env, const double *D,
               double *y, lasr_chem_stats *st)
{
    lasr_chem *c;
    int rc = lasr_chem_create(ctx, cfg, env, N, D, &c);
    if (rc)
        return rc;
    for (int k = 1; k <= 12 && rc == 0; k++)
        rc = lasr_chem_advance(ctx, c, 10.0 * k);
    memcpy(y, lasr_chem_state(c), 2 * N * sizeof(double));
    lasr_chem_get_stats(c, st);
    lasr_chem_destroy(&c);
    return rc;
}

static int same_stats(const lasr_chem_stats *a, const lasr_chem_stats *b)
{
    return a->nst == b->nst && a->nfe == b->nfe && a->nni == b->nni && a->netf == b->netf &&
           a->ncfn == b->ncfn && a->nsetups == b->nsetups && a->nreinit == b->nreinit;
}

int main(int argc, char **argv)
{
    (void)argc;
    if (!getenv("OMP_WAIT_POLICY")) {
        setenv("OMP_WAIT_POLICY", "passive", 1);
        execv("/proc/self/exe", argv);
        printf("re-executing with OMP_WAIT_POLICY=passive failed; going on without\n");
    }
    lasr_ctx *ctx;
    lasr_ctx_create(&ctx);
    double Tt[3] = {0, 80, 81}, Tv[3] = {38, 38, 60};
    lasr_history T = {.kind = LASR_HIST_TABLE, .n = 3, .t = Tt, .v = Tv};
    lasr_history H = {.kind = LASR_HIST_CONST, .value = 1.0};
    lasr_env *env;
    CHECK(lasr_env_create(ctx, &T, 273.15, &H, &env) == 0);
    lasr_asr_alnaggar_params p;
    lasr_asr_alnaggar_defaults(&p);
    double *D = malloc(N * sizeof(double));
    double *y1 = malloc(2 * N * sizeof(double)), *y2 = malloc(2 * N * sizeof(double));
    double *y3 = malloc(2 * N * sizeof(double));
    for (int i = 0; i < N; i++)
        D[i] = 1.0 + 15.0 * (i + 0.5) / N;

    lasr_chem_config cfg = {.ops = &lasr_asr_alnaggar2013_ops, .par = &p, .rtol = 1e-6,
                            .atol = 1e-9};
    cfg.threads = 2;
    lasr_chem *probe;
    int rc = lasr_chem_create(ctx, &cfg, env, N, D, &probe);
    if (rc != 0) {
        /* a build without OpenMP refuses threads with an input error: the capability
         * this test is about is absent, so it is skipped (exit 77), not passed */
        printf("no threads in this build: %s\n", ctx->message);
        CHECK(rc == LASR_ERR_INPUT && probe == NULL);
        free(D), free(y1), free(y2), free(y3);
        lasr_env_destroy(&env);
        lasr_ctx_destroy(&ctx);
        if (lasr_test_finish() != 0)
            return 1;
        return 77;
    } else {
        lasr_chem_destroy(&probe);
        for (int mode = 0; mode < 4; mode++) {
            cfg.output_interp = mode & 1;
            cfg.norm_max = mode >> 1;
            cfg.max_step_days = cfg.output_interp ? 0.0 : 10.0;
            lasr_chem_stats s1, s2, s3;
            cfg.threads = 1;
            CHECK(run(ctx, &cfg, env, D, y1, &s1) == 0);
            cfg.threads = 2;
            CHECK(run(ctx, &cfg, env, D, y2, &s2) == 0);
            CHECK(run(ctx, &cfg, env, D, y3, &s3) == 0);
            printf("mode %d: %ld steps\n", mode, s1.nst);
            CHECK(s1.nst > 10 && s1.nreinit == 2);
            CHECK(memcmp(y1, y2, 2 * N * sizeof(double)) == 0);
            CHECK(memcmp(y2, y3, 2 * N * sizeof(double)) == 0);
            CHECK(same_stats(&s1, &s2) && same_stats(&s2, &s3));
        }
    }
    /* a thread count of 0 or 1 is the serial path */
    cfg.threads = 0;
    lasr_chem_stats s0;
    CHECK(run(ctx, &cfg, env, D, y1, &s0) == 0 && s0.nst > 0);

    free(D), free(y1), free(y2), free(y3);
    lasr_env_destroy(&env);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
