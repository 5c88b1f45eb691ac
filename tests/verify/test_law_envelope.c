/* test_law_envelope.c — verification item 13 for the Cusatis 2011 facet law: the peak
 * stress of proportional strain paths lies on the parabola (σ_T/σ_s)² + σ_N/σ_t = 1 of
 * the (σ_N, σ_T) plane (reference/ldpm.md §6.3: σ0(ω) is that parabola in polar form).
 * Path: ε_N = t sin ω, ε_M = t cos ω/√α (so that tan ω = ε_N/(√α ε_T)), t increasing in
 * uniform steps; the peak is the largest effective stress σ_eff = √(σ_N² + σ_T²/α) met. */
#include "facet_cusatis2011.h"
#include "testlib.h"

#include <math.h>

static long n_bad_status;

static void step1(const lasr_facet_cusatis_params *p, double eN, double eM, double ell,
                  const double *ho, double *hn, double sig[3])
{
    double eL = 0;
    lasr_facet_batch b = {0};
    b.n = 1;
    b.eps_N = &eN;
    b.eps_M = &eM;
    b.eps_L = &eL;
    b.length = &ell;
    b.sig_N = &sig[0];
    b.sig_M = &sig[1];
    b.sig_L = &sig[2];
    b.hist_old = ho;
    b.hist_new = hn;
    b.hist_stride = 1;
    if (lasr_facet_law_cusatis2011.eval(p, &b) != 0)
        n_bad_status++;
}

/* Peak of the path at angle ω; returns the parabola value F = (σ_T/σ_s)² + σ_N/σ_t at the
 * peak and the bound on |F − 1| from the step. */
static double peak_on_path(const lasr_facet_cusatis_params *p, double omega, double ell,
                           double *bound, double *direction_err)
{
    const double a = p->alpha, ss = p->r_st * p->sigma_t;
    const double s0 = lasr_facet_cusatis_sigma0(p, p->sigma_t, omega);
    const double t_peak = s0 / p->E0; /* effective strain at the peak */
    const double dt = t_peak / 997.3; /* off-grid: the peak falls inside a step */
    double h[LASR_CUSATIS_NHIST] = {0}, hn[LASR_CUSATIS_NHIST], sig[3];
    double best = -1, bN = 0, bT = 0;
    *direction_err = 0;
    for (int k = 1; k <= 2000; k++) {
        double t = k * dt;
        double eN = t * sin(omega), eM = t * cos(omega) / sqrt(a);
        step1(p, eN, eM, ell, h, hn, sig);
        double seff = sqrt(sig[0] * sig[0] + sig[1] * sig[1] / a);
        if (seff > best) {
            best = seff;
            bN = sig[0];
            bT = fabs(sig[1]);
        }
        /* the stress follows the strain direction: σ_N/σ_eff = sin ω exactly */
        if (seff > 0)
            *direction_err = fmax(*direction_err, fabs(sig[0] / seff - sin(omega)));
        for (int i = 0; i < LASR_CUSATIS_NHIST; i++)
            h[i] = hn[i];
    }
    /* The sampled peak effective stress is within max(E0, H0) dt of σ0 (elastic rise slope
     * E0, softening slope ≤ H_t); F changes with σ_eff at the rate
     * dF/dσ_eff = 2σ_eff α cos²ω/σ_s² + sin ω/σ_t along the ray. */
    double st, Ht;
    lasr_facet_cusatis_strength(p, ell, &st, &Ht);
    double dF = 2 * s0 * a * cos(omega) * cos(omega) / (ss * ss) + sin(omega) / p->sigma_t;
    *bound = dF * fmax(p->E0, Ht) * dt + 1e-12;
    CHECK(best <= s0 * (1 + 1e-13));
    printf("omega = %.4f: peak sigma_N = %.5f, sigma_T = %.5f MPa, F - 1 = %.2e (bound %.2e)\n",
           omega, bN, bT, (bT / ss) * (bT / ss) + bN / p->sigma_t - 1, *bound);
    return (bT / ss) * (bT / ss) + bN / p->sigma_t;
}

int main(void)
{
    const char *set_names[] = {"part2", "benchmark", "part2_sec4"};
    for (int s = 0; s < 3; s++) {
        lasr_facet_cusatis_params p;
        CHECK(lasr_facet_cusatis_params_init(&p, set_names[s]) == 0);
        printf("set %s\n", set_names[s]);
        const double omegas[] = {M_PI / 2, 1.2, M_PI / 4, M_PI / 6, M_PI / 12, 0.05, 1e-3};
        for (size_t i = 0; i < sizeof omegas / sizeof omegas[0]; i++) {
            double bound, derr;
            double F = peak_on_path(&p, omegas[i], 10.0, &bound, &derr);
            CHECK(fabs(F - 1) <= bound);
            CHECK(derr < 1e-13); /* round-off of the direction rule */
        }
        /* closed-form ends: σ0(π/2) = σ_t, σ0(0) = σ_t r_st/√α (pure shear gives σ_s) */
        CHECK_CLOSE(lasr_facet_cusatis_sigma0(&p, p.sigma_t, M_PI / 2), p.sigma_t, 1e-15, 0);
        CHECK_CLOSE(lasr_facet_cusatis_sigma0(&p, p.sigma_t, 0.0), p.sigma_t * p.r_st / sqrt(p.alpha),
                    1e-15, 0);
    }
    CHECK(n_bad_status == 0);
    return lasr_test_finish();
}
