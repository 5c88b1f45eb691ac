/* test_chem_limits.c — verification item 19: the quasi-static limit δ → 0, the alkali
 * threshold and saturation of κ_a, the humidity threshold and h = 1 as the saturated
 * model. */
#include "asr_alnaggar2013.h"
#include "lasr/chem.h"
#include "testlib.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define NA 3
static const double Dset[NA] = {6.0, 9.0, 12.0};

/* M_i (kg) and ΔD (mm) of the three sizes after t days at constant T and h. */
static int run_const(lasr_ctx *ctx, const lasr_asr_alnaggar_params *p, double T_K, double h,
                     double t, double rtol, double *M, double *dD)
{
    lasr_history T = {.kind = LASR_HIST_CONST, .value = T_K};
    lasr_history H = {.kind = LASR_HIST_CONST, .value = h};
    lasr_env *env = NULL;
    lasr_chem *c = NULL;
    lasr_chem_config cfg = {.ops = &lasr_asr_alnaggar2013_ops, .par = p, .rtol = rtol,
                            .atol = rtol * 1e-3, .max_step_days = 10.0,
                            .jacobian = LASR_CHEM_JAC_BLOCK};
    int rc = lasr_env_create(ctx, &T, 0.0, &H, &env);
    if (!rc)
        rc = lasr_chem_create(ctx, &cfg, env, NA, Dset, &c);
    if (!rc)
        rc = lasr_chem_advance(ctx, c, t);
    if (!rc)
        lasr_chem_observe(c, NULL, M, dD);
    lasr_chem_destroy(&c);
    lasr_env_destroy(&env);
    return rc;
}

int main(void)
{
    lasr_ctx *ctx;
    lasr_ctx_create(&ctx);
    lasr_asr_alnaggar_params p;
    lasr_asr_alnaggar_defaults(&p);
    const double T0 = p.T0_K;
    double M[NA], Mq[NA], dD[NA];

    /* δ → 0: the ODE converges to the equilibrium M_i = M_∞.  The lag of a first-order
     * relaxation behind a slowly moving target is τ dM_∞/dt with τ = δ²/C_i0, so the
     * error falls like δ²: each factor 1/√10 in δ must gain at least a factor 5 (ideal 10),
     * and δ = 0.003 mm is within 1e-4 relative (C_i0 = 0.02 mm²/day: τ from 4.5 d down to
     * 4.5e-4 d, all in the asymptotic regime τ ≪ 60 d).  At rtol 1e-10 the integration
     * error is far below these differences. */
    p.Ci0 = 0.02;
    lasr_asr_alnaggar_params q = p;
    q.quasi_static = 1;
    CHECK(run_const(ctx, &q, T0, 1.0, 60.0, 1e-10, Mq, NULL) == 0);
    CHECK(Mq[0] > 0.0);
    double prev = INFINITY;
    int falls = 1;
    double last = 0.0;
    for (double delta = 0.3; delta >= 0.0029; delta /= sqrt(10.0)) {
        q = p;
        q.delta = delta;
        CHECK(run_const(ctx, &q, T0, 1.0, 60.0, 1e-10, M, NULL) == 0);
        double err = 0.0;
        for (int i = 0; i < NA; i++)
            err = fmax(err, fabs(M[i] - Mq[i]) / Mq[i]);
        falls &= err < prev / 5.0;
        printf("delta = %.4f mm: max relative |M_ode - M_eq| = %.3e\n", delta, err);
        prev = err;
        last = err;
    }
    CHECK(falls);
    CHECK(last < 1e-4);

    /* alkali at or below c_a0: exactly no gel, no water, no swelling */
    for (int k = 0; k < 2; k++) {
        q = p;
        q.c_a = k == 0 ? 0.0 : p.c_a0;
        CHECK(run_const(ctx, &q, T0, 1.0, 365.0, 1e-6, M, dD) == 0);
        for (int i = 0; i < NA; i++) {
            CHECK(M[i] == 0.0);
            CHECK(dD[i] == 0.0);
            CHECK(lasr_asr_gel_mass(&q, Dset[i], 0.7) == 0.0);
        }
    }
    /* at and above c_a1: κ_a = 1 exactly, the same bits at 1× and 10× saturation */
    double Msat[NA];
    q = p;
    q.c_a = p.c_a1;
    CHECK(lasr_asr_kappa_a(q.c_a, q.c_a0, q.c_a1) == 1.0);
    CHECK(run_const(ctx, &q, T0, 1.0, 365.0, 1e-6, Msat, NULL) == 0);
    q.c_a = 10.0 * p.c_a1;
    CHECK(run_const(ctx, &q, T0, 1.0, 365.0, 1e-6, M, NULL) == 0);
    CHECK(memcmp(M, Msat, sizeof M) == 0);
    /* κ_a monotone and within [0, 1] in between */
    int mono = 1;
    double kprev = 0.0;
    for (double ca = 0.0; ca <= 12.0; ca += 0.01) {
        double k = lasr_asr_kappa_a(ca, p.c_a0, p.c_a1);
        mono &= k >= kprev && k >= 0.0 && k <= 1.0;
        kprev = k;
    }
    CHECK(mono);
    /* gel mass (Eq. 4) at κ_a = 1, full reaction: (π D³/6) c_s m_g/m_s, D³ in m³ */
    q.c_a = p.c_a1;
    CHECK_CLOSE(lasr_asr_gel_mass(&q, 10.0, 1.0), M_PI / 6.0 * 1e-6 * q.c_s * 94.1 / 60.09, 1e-14, 0.0);

    /* humidity below the threshold: no imbibition, for both laws */
    for (int law = 0; law < 2; law++) {
        q = p;
        q.humidity_law = law ? LASR_HUMIDITY_POWER : LASR_HUMIDITY_THRESHOLD;
        q.h_exponent = law ? 4.0 : 1.0;
        CHECK(run_const(ctx, &q, T0, p.h0 - 0.01, 365.0, 1e-6, M, dD) == 0);
        for (int i = 0; i < NA; i++)
            CHECK(M[i] == 0.0 && dD[i] == 0.0);
        CHECK(lasr_asr_humidity(&q, p.h0 - 1e-9) == 0.0);
        CHECK(lasr_asr_humidity(&q, 1.0) == 1.0);
    }
    /* h = 1 reproduces the saturated model (g ≡ 1: h0 = 0, exponent 0) bit for bit, for
     * both laws; a drier h = 0.9 expands less */
    double Mref[NA];
    q = p;
    q.h0 = 0.0;
    q.h_exponent = 0.0;
    CHECK(run_const(ctx, &q, T0, 0.5, 200.0, 1e-6, Mref, NULL) == 0);
    for (int law = 0; law < 2; law++) {
        q = p;
        q.humidity_law = law ? LASR_HUMIDITY_POWER : LASR_HUMIDITY_THRESHOLD;
        CHECK(run_const(ctx, &q, T0, 1.0, 200.0, 1e-6, M, NULL) == 0);
        CHECK(memcmp(M, Mref, sizeof M) == 0);
        CHECK(run_const(ctx, &q, T0, 0.9, 200.0, 1e-6, Mq, NULL) == 0);
        for (int i = 0; i < NA; i++)
            CHECK(Mq[i] < M[i] && Mq[i] > 0.0);
    }
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
