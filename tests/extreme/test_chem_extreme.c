/* test_chem_extreme.c — verification item 22: stiff and extreme chemistry.  Every case
 * must finish with finite, bounded, physically ordered results (raw states s ≥ 0 and
 * M_i ≥ 0 from the constraints, α ∈ [0, 1], α and M_i non-decreasing in time at
 * constant or temperature-only histories, ordering between cases) or stop with
 * LASR_ERR_NUMERIC and a message naming the CVODE flag.  CVODE statistics are printed.
 * Sizes: 1e5 aggregates for the two-year 38 °C and the 80 °C cases (default WRMS norm),
 * 5e3 for the others, which use the max norm so that every aggregate is held to the
 * tolerance the monotonicity checks rely on
 * (the suite stays well under 30 s on two cores). */
#include "asr_alnaggar2013.h"
#include "lasr/chem.h"
#include "lasr/geom.h"
#include "testlib.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    int64_t n;
    const double *D;
    double *alpha, *M; /* final values per aggregate */
} result;

/* Sizes 0.5–32 mm from the Fuller number distribution (n_F = 0.5), on a fixed grid of
 * probabilities (deterministic, no generator needed). */
static void sizes(int64_t n, double *D)
{
    lasr_mix mix = {.d_min = 0.5, .d_max = 32.0, .fuller_n = 0.5};
    for (int64_t i = 0; i < n; i++)
        D[i] = lasr_sieve_diameter(&mix, (i + 0.5) / (double)n);
}

/* Run one case; the history T (K) and h, the end time and the output interval.
 * Returns the status; checks bounds and monotonicity (if `monotone`) on the way. */
static int run_case(lasr_ctx *ctx, const char *name, const lasr_asr_alnaggar_params *p,
                    const lasr_history *T, const lasr_history *H, double t_end, double dt,
                    int monotone, int norm_max, result *r)
{
    lasr_env *env = NULL;
    lasr_chem *c = NULL;
    lasr_chem_config cfg = {.ops = &lasr_asr_alnaggar2013_ops, .par = p, .rtol = 1e-6,
                            .atol = 1e-9, .max_step_days = dt, .jacobian = LASR_CHEM_JAC_BLOCK,
                            .norm_max = norm_max};
    int64_t n = r->n;
    double *a_prev = malloc(2 * (size_t)n * sizeof(double)), *M_prev = a_prev + n;
    double w0 = lasr_wtime();
    int rc = lasr_env_create(ctx, T, 0.0, H, &env);
    if (!rc)
        rc = lasr_chem_create(ctx, &cfg, env, n, r->D, &c);
    int finite = 1, bounded = 1, mono = 1;
    for (int i = 0; i < n; i++)
        a_prev[i] = M_prev[i] = 0.0;
    for (double t = dt; !rc && t <= t_end * (1 + 1e-12); t += dt) {
        rc = lasr_chem_advance(ctx, c, fmin(t, t_end));
        if (rc)
            break;
        const double *y = lasr_chem_state(c);
        int b = lasr_chem_n_state(c);
        lasr_chem_observe(c, r->alpha, r->M, NULL);
        for (int64_t i = 0; i < n; i++) {
            for (int k = 0; k < b; k++) {
                finite &= isfinite(y[b * i + k]);
                bounded &= y[b * i + k] >= 0.0;
            }
            bounded &= r->alpha[i] >= 0.0 && r->alpha[i] <= 1.0;
            bounded &= lasr_asr_zeta(y[b * i]) >= 0.0 && lasr_asr_zeta(y[b * i]) <= 1.0;
            if (monotone) {
                /* non-decreasing up to the integration tolerance: with the max norm 10 rtol
                 * of the value plus 10 atol of the normalised water m = M/(K_i0 D³); with the
                 * default WRMS norm over 2e5 states one aggregate may be ~√(2e5) ≈ 450 times
                 * its local tolerance, so 1e-3 of the value */
                double Mtol = (norm_max ? 1e-5 : 1e-3) * M_prev[i] + 1e-8 * p->K_i0 * pow(r->D[i], 3);
                mono &= r->alpha[i] >= a_prev[i] * (1 - 1e-12);
                if (r->M[i] < M_prev[i] - Mtol && mono && getenv("CHEM_DEBUG"))
                    printf("  i=%lld D=%g t=%g M %.17g -> %.17g (m %.3g)\n", (long long)i, r->D[i], t,
                           M_prev[i], r->M[i], r->M[i] / (p->K_i0 * pow(r->D[i], 3)));
                mono &= r->M[i] >= M_prev[i] - Mtol;
            }
            a_prev[i] = r->alpha[i];
            M_prev[i] = r->M[i];
        }
    }
    lasr_chem_stats st = {0};
    if (c)
        lasr_chem_get_stats(c, &st);
    printf("%-34s %s n=%-7lld rc=%d  nst=%ld nfe=%ld nni=%ld ncfn=%ld netf=%ld nsetups=%ld restarts=%ld  %.2f s\n",
           name, mono ? "" : "NOT MONOTONE", (long long)n, rc, st.nst, st.nfe, st.nni, st.ncfn, st.netf, st.nsetups, st.nreinit,
           lasr_wtime() - w0);
    if (rc) {
        /* a failure must be the numeric kind and name the CVODE flag and the time */
        printf("  -> %s\n", ctx->message);
        CHECK(rc == LASR_ERR_NUMERIC && strstr(ctx->message, "CV_") && strstr(ctx->message, "t ="));
    }
    CHECK(finite);
    CHECK(bounded);
    CHECK(mono);
    lasr_chem_destroy(&c);
    lasr_env_destroy(&env);
    free(a_prev);
    return rc;
}

static lasr_history konst(double v) { return (lasr_history){.kind = LASR_HIST_CONST, .value = v}; }

int main(void)
{
    lasr_ctx *ctx;
    lasr_ctx_create(&ctx);
    lasr_asr_alnaggar_params p0;
    lasr_asr_alnaggar_defaults(&p0);
    const int64_t NBIG = 100000, NSMALL = 5000;
    double *Dbig = malloc(NBIG * sizeof(double)), *Dsmall = malloc(NSMALL * sizeof(double));
    double *buf = malloc(8 * (size_t)NBIG * sizeof(double));
    sizes(NBIG, Dbig);
    sizes(NSMALL, Dsmall);
    lasr_history T38 = konst(311.15), T80 = konst(353.15), H1 = konst(1.0);
    result big = {NBIG, Dbig, buf, buf + NBIG};
    result sm[4];
    for (int k = 0; k < 4; k++)
        sm[k] = (result){NSMALL, Dsmall, buf + 2 * NBIG + 2 * k * NSMALL, buf + 2 * NBIG + (2 * k + 1) * NSMALL};

    /* 1e5 aggregates, 0.5–32 mm, two years at 38 °C */
    CHECK(run_case(ctx, "38 C, 2 years (wrms norm)", &p0, &T38, &H1, 730, 7, 1, 0, &big) == 0);
    /* the smallest complete, the largest (t_end = 32²/(24 G) ≈ 7100 d) do not */
    CHECK(big.alpha[0] > 0.999999 && big.alpha[NBIG - 1] < 0.9);

    /* 14 days at 80 °C with κ_a = 1 (alkali far above saturation) */
    lasr_asr_alnaggar_params p = p0;
    p.c_a = 10.0 * p.c_a1;
    CHECK(run_case(ctx, "80 C, 14 days, kappa_a = 1 (wrms)", &p, &T80, &H1, 14, 1, 1, 0, &big) == 0);

    /* stepped history 20 <-> 38 °C every 30 days for two years (ramps of 0.01 d) */
    enum { NSTEP = 24 };
    double tt[2 * NSTEP], tv[2 * NSTEP];
    for (int k = 0; k < NSTEP; k++) {
        double v = k % 2 ? 311.15 : 293.15, v2 = k % 2 ? 293.15 : 311.15;
        tt[2 * k] = 30.0 * k + (k ? 0.01 : 0.0);
        tv[2 * k] = v;
        tt[2 * k + 1] = 30.0 * (k + 1);
        tv[2 * k + 1] = v;
        (void)v2;
    }
    lasr_history Tstep = {.kind = LASR_HIST_TABLE, .n = 2 * NSTEP, .t = tt, .v = tv};
    CHECK(run_case(ctx, "stepped 20/38 C every 30 d", &p0, &Tstep, &H1, 720, 5, 1, 1, &sm[0]) == 0);

    /* 0 °C and 90 °C: both finish; hotter reacts further for every size */
    lasr_history T0C = konst(273.15), T90 = konst(363.15);
    CHECK(run_case(ctx, "0 C, 2 years", &p0, &T0C, &H1, 730, 7, 1, 1, &sm[1]) == 0);
    CHECK(run_case(ctx, "90 C, 2 years", &p0, &T90, &H1, 730, 7, 1, 1, &sm[2]) == 0);
    int ordered = 1;
    for (int64_t i = 0; i < NSMALL; i++)
        ordered &= sm[2].alpha[i] >= sm[1].alpha[i] && sm[2].M[i] >= sm[1].M[i];
    CHECK(ordered);

    /* tiny δ (relaxation rate C_i0/δ² = 2e6 /day): locks onto the equilibrium.  1000
     * aggregates: with the max norm each completion (α only C¹ at s = 1) limits the step. */
    enum { NTINY = 1000 };
    double Dtiny[NTINY];
    sizes(NTINY, Dtiny);
    result tiny[2] = {{NTINY, Dtiny, sm[1].alpha, sm[1].M}, {NTINY, Dtiny, sm[2].alpha, sm[2].M}};
    p = p0;
    p.delta = 1e-4;
    CHECK(run_case(ctx, "delta = 1e-4 mm", &p, &T38, &H1, 730, 7, 1, 1, &tiny[0]) == 0);
    p.quasi_static = 1;
    CHECK(run_case(ctx, "equilibrium imbibition", &p, &T38, &H1, 730, 7, 1, 1, &tiny[1]) == 0);
    double dev = 0.0;
    for (int64_t i = 0; i < NTINY; i++)
        dev = fmax(dev, fabs(sm[1].M[i] - sm[2].M[i]) / fmax(sm[2].M[i], 1e-30));
    /* lag τ dM∞/dt with τ = 5e-7 d: far below the integration tolerance; 1e-4 */
    CHECK(dev < 1e-4);

    /* η M_∞ ≥ 50 for the largest aggregate: very slow, logarithmic tail */
    p = p0;
    p.eta = 50.0 / (p.K_i0 * 32.0 * 32.0 * 32.0 * 0.5);
    CHECK(run_case(ctx, "eta M_inf >= 50", &p, &T38, &H1, 730, 7, 1, 1, &sm[3]) == 0);
    /* with η the water never exceeds the η = 0 result (rate reduced by exp(−ηM) ≤ 1) */
    CHECK(run_case(ctx, "eta = 0 reference", &p0, &T38, &H1, 730, 7, 1, 1, &sm[1]) == 0);
    ordered = 1;
    for (int64_t i = 0; i < NSMALL; i++)
        ordered &= sm[3].M[i] <= sm[1].M[i] * (1 + 1e-5) + 1e-8 * p0.K_i0 * pow(Dsmall[i], 3);
    CHECK(ordered);

    /* alkali from 0 to 10x saturation: M_i non-decreasing in c_a for every size */
    const double ca[5] = {0.0, 3.0, 4.5, 6.0, 60.0};
    double *Mca = malloc(5 * (size_t)NSMALL * sizeof(double));
    for (int k = 0; k < 5; k++) {
        p = p0;
        p.c_a = ca[k];
        char name[64];
        snprintf(name, sizeof name, "alkali %.1f kg/m3", ca[k]);
        CHECK(run_case(ctx, name, &p, &T38, &H1, 365, 7, 1, 1, &sm[0]) == 0);
        memcpy(Mca + k * NSMALL, sm[0].M, NSMALL * sizeof(double));
    }
    ordered = 1;
    int zero = 1;
    for (int64_t i = 0; i < NSMALL; i++) {
        zero &= Mca[i] == 0.0 && Mca[NSMALL + i] == 0.0;
        for (int k = 0; k < 4; k++)
            ordered &= Mca[(k + 1) * NSMALL + i] >= Mca[k * NSMALL + i] * (1 - 1e-5);
    }
    CHECK(zero);
    CHECK(ordered);
    free(Mca);

    /* 100 years at 38 °C: everything completes and saturates at M_∞ = K_i0 κ_a D³ */
    CHECK(run_case(ctx, "38 C, 100 years", &p0, &T38, &H1, 36500, 365, 1, 1, &sm[0]) == 0);
    double kappa = lasr_asr_kappa_a(p0.c_a, p0.c_a0, p0.c_a1), worst = 0.0;
    for (int64_t i = 0; i < NSMALL; i++) {
        double Minf = p0.K_i0 * kappa * pow(Dsmall[i], 3);
        worst = fmax(worst, fabs(sm[0].M[i] - Minf) / Minf);
    }
    CHECK(worst < 1e-4);

    free(Dbig);
    free(Dsmall);
    free(buf);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
