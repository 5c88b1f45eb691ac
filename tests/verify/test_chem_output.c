/* test_chem_output.c — outputs by interpolation (cfg.output_interp) against exact stops
 * and against a tight reference, over a temperature table whose kinks must still be
 * stopped at exactly:
 *   - every output comes back at its time, with lasr_chem_time = t_out;
 *   - one restart (nreinit) per breakpoint in both modes: the kinks are not stepped over;
 *   - interpolated states agree with a reference (exact stops, rtol 1e-10) to a bound tied
 *     to rtol, like the exact stops do;
 *   - interpolation takes fewer steps than exact stops (the point of it);
 *   - the checkpoint contract: a run restarted from the (interpolated) state at t1 with
 *     lasr_chem_set_state takes bitwise the same steps as a run that ReInits at t1. */
#include "asr_alnaggar2013.h"
#include "lasr/chem.h"
#include "testlib.h"

#include <math.h>
#include <string.h>

enum { N = 60, NOUT = 40 };

/* Outputs every 7 days to 280 d; max |Δ| over outputs and states of y against ref. */
static double run(lasr_ctx *ctx, const lasr_chem_config *cfg, const lasr_env *env,
                  const double *D, double out[NOUT][2 * N], lasr_chem_stats *st)
{
    lasr_chem *c;
    if (lasr_chem_create(ctx, cfg, env, N, D, &c) != 0)
        return -1.0;
    int ok = 1;
    for (int k = 0; k < NOUT && ok; k++) {
        double t = 7.0 * (k + 1);
        ok = lasr_chem_advance(ctx, c, t) == 0 && lasr_chem_time(c) == t;
        memcpy(out[k], lasr_chem_state(c), sizeof out[k]);
    }
    lasr_chem_get_stats(c, st);
    lasr_chem_destroy(&c);
    return ok ? 0.0 : -1.0;
}

static double max_dev(double a[NOUT][2 * N], double b[NOUT][2 * N])
{
    double d = 0.0;
    for (int k = 0; k < NOUT; k++)
        for (int i = 0; i < 2 * N; i++)
            d = fmax(d, fabs(a[k][i] - b[k][i]));
    return d;
}

static double ref[NOUT][2 * N], y_stop[NOUT][2 * N], y_int[NOUT][2 * N], y_max[NOUT][2 * N];

int main(void)
{
    lasr_ctx *ctx;
    lasr_ctx_create(&ctx);
    /* 38 °C with a cold spell: kinks at 0, 60, 61, 100.5 and 101.5 d (none at an output) */
    double Tt[5] = {0, 60, 61, 100.5, 101.5}, Tv[5] = {38, 38, 20, 20, 38};
    lasr_history T = {.kind = LASR_HIST_TABLE, .n = 5, .t = Tt, .v = Tv};
    lasr_history H = {.kind = LASR_HIST_CONST, .value = 1.0};
    lasr_env *env;
    CHECK(lasr_env_create(ctx, &T, 273.15, &H, &env) == 0);
    lasr_asr_alnaggar_params p;
    lasr_asr_alnaggar_defaults(&p);
    double D[N];
    for (int i = 0; i < N; i++)
        D[i] = 4.0 + 0.15 * i;

    lasr_chem_config cfg = {.ops = &lasr_asr_alnaggar2013_ops, .par = &p, .rtol = 1e-10,
                            .atol = 1e-13, .max_step_days = 7.0};
    lasr_chem_stats s_ref, s_stop, s_int, s_max;
    CHECK(run(ctx, &cfg, env, D, ref, &s_ref) == 0.0);
    const double rtol = 1e-6;
    cfg.rtol = rtol;
    cfg.atol = 1e-3 * rtol;
    CHECK(run(ctx, &cfg, env, D, y_stop, &s_stop) == 0.0);
    cfg.output_interp = 1;
    cfg.max_step_days = 0.0; /* interpolation needs no cap: CVODE never passes a kink */
    CHECK(run(ctx, &cfg, env, D, y_int, &s_int) == 0.0);
    cfg.norm_max = 1;
    CHECK(run(ctx, &cfg, env, D, y_max, &s_max) == 0.0);
    cfg.norm_max = 0;

    /* the four kinks after t = 0 inside (0, 280]: one restart each, in every mode */
    CHECK(s_ref.nreinit == 4 && s_stop.nreinit == 4 && s_int.nreinit == 4 && s_max.nreinit == 4);
    CHECK(s_int.nst < s_stop.nst);
    /* The states are normalised (clock s and water m of order 1).  BDF's global error is
     * not bounded by rtol itself: over this run it is a few rtol (measured 2e-6 for the
     * exact stops); both modes must stay within 50 rtol of the reference.  The 4th-order
     * interpolant of CVODE's last step adds an error of the order of that step's local
     * error, i.e. of the tolerance, not more. */
    double e_stop = max_dev(y_stop, ref), e_int = max_dev(y_int, ref), e_max = max_dev(y_max, ref);
    printf("max deviation from the reference: stop %.2e (%ld steps), interpolate %.2e (%ld steps), "
           "interpolate+max norm %.2e (%ld steps)\n",
           e_stop, s_stop.nst, e_int, s_int.nst, e_max, s_max.nst);
    CHECK(e_stop < 50 * rtol);
    CHECK(e_int < 50 * rtol);
    CHECK(e_max < 50 * rtol);

    /* Checkpoint contract with interpolated outputs: A advances to t1 = 98 d (between two
     * kinks, CVODE's step past it), ReInits there and goes on to 200 d; B starts fresh,
     * takes A's state and statistics at t1, goes on to 200 d.  Same steps, same bits. */
    lasr_chem *a, *b;
    CHECK(lasr_chem_create(ctx, &cfg, env, N, D, &a) == 0);
    CHECK(lasr_chem_create(ctx, &cfg, env, N, D, &b) == 0);
    for (int k = 1; k <= 14; k++)
        CHECK(lasr_chem_advance(ctx, a, 7.0 * k) == 0);
    lasr_chem_stats st_a, st_b;
    CHECK(lasr_chem_reinit(ctx, a) == 0);
    lasr_chem_get_stats(a, &st_a);
    CHECK(lasr_chem_set_state(ctx, b, 98.0, lasr_chem_state(a), &st_a) == 0);
    for (int k = 15; k <= 28; k++) {
        CHECK(lasr_chem_advance(ctx, a, 7.0 * k) == 0);
        CHECK(lasr_chem_advance(ctx, b, 7.0 * k) == 0);
    }
    CHECK(memcmp(lasr_chem_state(a), lasr_chem_state(b), 2 * N * sizeof(double)) == 0);
    lasr_chem_get_stats(a, &st_a);
    lasr_chem_get_stats(b, &st_b);
    CHECK(st_a.nst == st_b.nst && st_a.nfe == st_b.nfe && st_a.nreinit == st_b.nreinit);
    lasr_chem_destroy(&a);
    lasr_chem_destroy(&b);

    lasr_env_destroy(&env);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
