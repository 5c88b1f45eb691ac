/* test_larive_fit.c — the Larive fit (larive.h) recovers known ε∞, τ_c, τ_l from
 * synthetic curves, exact and with small deterministic noise, and reports curves it
 * cannot fit instead of returning garbage. */
#include "lasr/larive.h"
#include "lasr/context.h"
#include "testlib.h"

#include <math.h>

#define N 53

static void curve(const lasr_larive *p, double t_end, double noise, double *t, double *y)
{
    for (int i = 0; i < N; i++) {
        t[i] = t_end * i / (N - 1);
        /* deterministic noise: a fixed pseudo-random sequence in [−1, 1] (sin of a large
         * multiple) scaled to `noise` × ε∞ */
        y[i] = lasr_larive_eval(p, t[i]) + noise * p->eps_inf * sin(12.9898 * (i + 1) * 78.233);
    }
}

int main(void)
{
    lasr_ctx *ctx; /* switches GSL's aborting error handler off, as in lasr */
    CHECK(lasr_ctx_create(&ctx) == LASR_OK);
    double t[N], y[N];
    /* Closed-form checks of the model: ε(0) = 0, ε → ε∞, and at t = τ_l the logistic
     * factor is exactly 1/2. */
    lasr_larive p = {2.5e-3, 40.0, 90.0};
    CHECK_CLOSE(lasr_larive_eval(&p, 0.0), 0.0, 0, 1e-18);
    CHECK_CLOSE(lasr_larive_eval(&p, 1e5), p.eps_inf, 1e-12, 0);
    CHECK_CLOSE(lasr_larive_eval(&p, 90.0), p.eps_inf * (1 - exp(-90.0 / 40.0)) * 0.5, 1e-14, 0);

    const lasr_larive cases[] = {
        {2.5e-3, 40.0, 90.0},   /* a typical 38 degC free expansion, 0.25 % */
        {1.0e-3, 12.0, 30.0},   /* fast, accelerated test */
        {0.8, 60.0, 5.0},       /* a reaction-degree-like curve, short latency */
    };
    for (int c = 0; c < 3; c++) {
        const lasr_larive *q = &cases[c];
        double t_end = 8.0 * (q->tau_l + q->tau_c); /* well past saturation */
        curve(q, t_end, 0.0, t, y);
        lasr_larive_fit f;
        int st = lasr_larive_fit_curve(N, t, y, &f);
        CHECK(st == LASR_LARIVE_OK);
        /* Exact data: the minimum is at the true parameters; 1e-6 relative covers the
         * solver's stopping tolerances (xtol 1e-12 in log-parameters, well below). */
        CHECK_CLOSE(f.p.eps_inf, q->eps_inf, 1e-6, 0);
        CHECK_CLOSE(f.p.tau_c, q->tau_c, 1e-6, 0);
        CHECK_CLOSE(f.p.tau_l, q->tau_l, 1e-6, 0);
        CHECK(f.rel_rms < 1e-8);

        /* 1 % noise of ε∞ on 53 points: the parameter errors scale like noise/√N times a
         * sensitivity factor of order a few, so 3 % (ε∞) and 10 % (times) are a 3-5 sigma
         * margin; the rms residual must come back near the noise level (rms of the
         * sequence ≈ 0.7 %). */
        curve(q, t_end, 0.01, t, y);
        st = lasr_larive_fit_curve(N, t, y, &f);
        CHECK(st == LASR_LARIVE_OK);
        CHECK_CLOSE(f.p.eps_inf, q->eps_inf, 0.03, 0);
        CHECK_CLOSE(f.p.tau_c, q->tau_c, 0.10, 0);
        /* When τ_l ≪ τ_c (case 3) the curve hardly depends on τ_l (∂ε/∂ln τ_l ∝
         * s(1 − s) τ_l/τ_c ≈ τ_l/(4 τ_c)), so the same noise moves it ~4x more: 30 %. */
        CHECK_CLOSE(f.p.tau_l, q->tau_l, q->tau_l < 0.2 * q->tau_c ? 0.30 : 0.10, 0);
        CHECK(f.rel_rms > 0.003 && f.rel_rms < 0.012);
    }

    /* A curve cut before saturation (t_end = τ_l + τ_c): ε∞ is not yet reached, but the
     * exact model is still identifiable from the shape. */
    curve(&cases[0], cases[0].tau_l + cases[0].tau_c, 0.0, t, y);
    lasr_larive_fit f;
    CHECK(lasr_larive_fit_curve(N, t, y, &f) == LASR_LARIVE_OK);
    CHECK_CLOSE(f.p.eps_inf, cases[0].eps_inf, 1e-4, 0);

    /* Unfittable curves are reported, not fitted. */
    for (int i = 0; i < N; i++)
        y[i] = 0.0;
    CHECK(lasr_larive_fit_curve(N, t, y, &f) == LASR_LARIVE_NO_GROWTH);
    CHECK(lasr_larive_fit_curve(3, t, y, &f) == LASR_LARIVE_TOO_FEW);
    y[5] = NAN;
    CHECK(lasr_larive_fit_curve(N, t, y, &f) == LASR_LARIVE_TOO_FEW);

    /* The initial guess of the half-max crossing is linear interpolation: exact for a
     * linear ramp y = t. */
    for (int i = 0; i < N; i++)
        t[i] = i, y[i] = i;
    lasr_larive g;
    CHECK(lasr_larive_guess(N, t, y, &g) == LASR_LARIVE_OK);
    CHECK_CLOSE(g.tau_l, 26.0, 1e-12, 0);
    CHECK_CLOSE(g.eps_inf, 52.0, 1e-12, 0);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
