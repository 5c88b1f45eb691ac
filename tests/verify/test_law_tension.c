/* test_law_tension.c — verification item 12 for the Cusatis 2011 facet law
 * (models/facet_cusatis2011.c; reference/ldpm.md §6.3, §7.4-4): monotonic pure tension of
 * one facet.  The peak is σ_t at ε = σ_t/E0, and the energy dissipated per facet area
 * tends to G_t = l_t σ_t²/(2E0) as the strain step shrinks — for a facet shorter than the
 * long-facet threshold (ℓ < 0.99 l_t, H_t = 2E0/(l_t/ℓ − 1)) and for longer ones, where the
 * guard lowers the strength to σ_t √(0.99 l_t/ℓ) to keep G_t.
 * Closed forms (exponential softening from the peak (σ', σ'/E0) with slope H_t):
 *   ℓ ∫σ dε = ℓσ'²[1/(2E0) + 1/H_t] = G_t; the tail beyond ε_end is ℓσ(ε_end)²/H_t. */
#include "facet_cusatis2011.h"
#include "testlib.h"

#include <math.h>

static long n_bad_status; /* eval calls that did not return 0 */

/* One facet, one strain state, history in → out (stride 1). */
static double step1(const lasr_facet_cusatis_params *p, double eN, double eM, double eL,
                    double ell, const double *ho, double *hn, double sig[3])
{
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
    return sig[0];
}

typedef struct {
    double peak, eps_peak, diss, work, stored_end, sig_end;
    int neg_steps;
} run_out;

/* Drive ε_N = 0 → eps_end in steps of de (ε_M = ε_L = 0). */
static run_out run(const lasr_facet_cusatis_params *p, double ell, double de, double eps_end)
{
    run_out r = {0};
    double h[LASR_CUSATIS_NHIST] = {0}, hn[LASR_CUSATIS_NHIST], sig[3];
    double s_old = 0, e_old = 0, d_old = 0;
    long n = (long)ceil(eps_end / de);
    for (long k = 1; k <= n; k++) {
        double e = k * de;
        double s = step1(p, e, 0, 0, ell, h, hn, sig);
        if (s > r.peak) {
            r.peak = s;
            r.eps_peak = e;
        }
        r.work += ell * 0.5 * (s + s_old) * (e - e_old); /* trapezoid ℓ∫σ dε */
        if (hn[LASR_CUSATIS_H_DISS] < d_old - 1e-15 * fabs(d_old))
            r.neg_steps++;
        d_old = hn[LASR_CUSATIS_H_DISS];
        for (int i = 0; i < LASR_CUSATIS_NHIST; i++)
            h[i] = hn[i];
        s_old = s;
        e_old = e;
    }
    r.diss = h[LASR_CUSATIS_H_DISS];
    r.sig_end = s_old;
    r.stored_end = ell * 0.5 * s_old * s_old / p->E0;
    return r;
}

static void check_length(const lasr_facet_cusatis_params *p, double ell)
{
    double st, Ht;
    lasr_facet_cusatis_strength(p, ell, &st, &Ht);
    const double Gt = lasr_facet_cusatis_Gt(p);
    const double eps_t = st / p->E0, w = st / Ht; /* softening strain scale σ'/H_t */
    /* End the path 40 softening scales past the peak: the tail ℓσ_end²/H_t is
     * G_t e^{−80}-small. */
    const double eps_end = eps_t + 40 * w;
    printf("l = %g mm: sigma_t' = %.6g MPa, H_t = %.6g MPa, G_t = %.6g N/mm\n", ell, st, Ht, Gt);
    /* energy identity of the guard: ℓσ'²(1/(2E0) + 1/H_t) = G_t exactly (round-off) */
    CHECK_CLOSE(ell * st * st * (0.5 / p->E0 + 1.0 / Ht), Gt, 1e-12, 0);
    double err_prev = INFINITY;
    for (int lev = 0; lev < 3; lev++) {
        /* Steps: the finer of (ε_t/200, w/50) at level 0, halved per level; both the
         * elastic rise and the softening decay are resolved.  The factor 1/1.0137 keeps
         * the peak strain off the step grid, so that the kink at the peak lies inside a
         * step as it would in a structure. */
        double de = fmin(eps_t / 200, w / 50) / pow(2.0, lev) / 1.0137;
        run_out r = run(p, ell, de, eps_end);
        double err = fabs(r.diss - Gt) / Gt;
        printf("  de = %.3e: peak %.6f at eps %.6e (sigma'/E0 = %.6e), dissipated %.8g, "
               "trapezoid work %.8g, rel. error %.2e, end stress %.2e\n",
               de, r.peak, r.eps_peak, eps_t, r.diss, r.work, err, r.sig_end);
        /* Peak: the elastic rise has slope E0 and the softening slope H_t, so the largest
         * sampled stress is within max(E0, H_t)·de of σ' and lies within one step of ε_t. */
        CHECK(r.peak <= st * (1 + 1e-14));
        CHECK(r.peak >= st - fmax(p->E0, Ht) * de);
        CHECK(fabs(r.eps_peak - eps_t) <= de * (1 + 1e-9));
        /* The tally never decreases (its increments are ≥ 0 by construction). */
        CHECK(r.neg_steps == 0);
        /* Everything is dissipated at the end: stored energy and stress vanish (the
         * e^{−40} factor of the softening curve). */
        CHECK(r.stored_end <= 1e-12 * Gt);
        /* The tally and the independent trapezoid work of the test agree: both are
         * second-order quadratures of the same curve; 1e-3 relative at these steps. */
        CHECK_CLOSE(r.diss, r.work, 1e-3, 0);
        /* G_t: the only first-order quadrature error is the step containing the kink at
         * the peak, bounded by the strip ℓσ'·de (relative: ℓσ'de/G_t); the smooth parts
         * are second order.  At the finest level the error must also be below 1e-6 (the
         * measured errors are 1e-9–2e-7 at these steps, shrinking with the step). */
        CHECK(err <= ell * st * de / Gt);
        if (lev == 2)
            CHECK(err < 1e-6);
        CHECK(err_prev == INFINITY || err < err_prev * 1.01 + 1e-9);
        err_prev = err;
    }
}

int main(void)
{
    lasr_facet_cusatis_params p;
    CHECK(lasr_facet_cusatis_params_init(&p, "part2") == 0);
    /* a typical LDPM facet (ℓ ≈ d_a) well below the guard, one near it, two above */
    check_length(&p, 10.0);
    check_length(&p, 0.98 * p.l_t);
    check_length(&p, 0.995 * p.l_t);
    check_length(&p, 2.0 * p.l_t);
    /* the same with the benchmark set (different E0, σ_t, l_t, n_t) */
    CHECK(lasr_facet_cusatis_params_init(&p, "benchmark") == 0);
    check_length(&p, 12.0);
    check_length(&p, 600.0);
    CHECK(n_bad_status == 0);
    return lasr_test_finish();
}
