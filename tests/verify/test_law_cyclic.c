/* test_law_cyclic.c — verification item 14 for the Cusatis 2011 facet law: the strain paths
 * of reference/ldpm.md §7.4-4 (cyclic tension of growing amplitude, compression with and
 * without volumetric strain, compression + shear, cyclic shear free, under compression and
 * under constant tension).  Checks: stresses stay within their closed-form boundaries;
 * unloading follows the documented moduli (E0 in the effective variables of the fracture
 * branch, E0 or E_d normal in compression, αE0 in shear); the law's dissipation tally never
 * decreases and matches the closed-form plastic work where there is one; the independent
 * trapezoid measure ∫σ·dε − ψ (ψ = ½σ·C⁻¹σ, C the elastic moduli) stays ≥ 0 up to its
 * quadrature error.  Grids are chosen so that every waypoint and elastic limit is a grid
 * point where a closed form is compared (then the comparisons are exact to round-off). */
#include "facet_cusatis2011.h"
#include "testlib.h"

#include <math.h>
#include <string.h>

#define MAXS 40000

typedef struct {
    int n;
    double eN[MAXS], eM[MAXS], eV[MAXS];
    double sN[MAXS], sM[MAXS];
    double D[MAXS];    /* law tally, N/mm */
    double Dext[MAXS]; /* ℓ(∫σ·dε − ψ) by the trapezoid, N/mm */
    double eNmax[MAXS];
} series;

static series S;
static long n_bad_status;

/* Waypoints (eN, eM, eV) linearly joined, `per` steps per segment; point 0 is the start. */
static void run(const lasr_facet_cusatis_params *p, double ell, int nw, const double (*wp)[3],
                int per)
{
    double h[LASR_CUSATIS_NHIST] = {0}, hn[LASR_CUSATIS_NHIST];
    const double E0 = p->E0, G = p->alpha * p->E0;
    memset(&S, 0, sizeof S);
    S.n = 1;
    double W = 0;
    for (int w = 1; w < nw; w++)
        for (int k = 1; k <= per; k++) {
            const double t = (double)k / per;
            int i = S.n;
            if (i >= MAXS)
                return;
            double eN = wp[w - 1][0] + t * (wp[w][0] - wp[w - 1][0]);
            double eM = wp[w - 1][1] + t * (wp[w][1] - wp[w - 1][1]);
            double eV = wp[w - 1][2] + t * (wp[w][2] - wp[w - 1][2]);
            double eL = 0, sig[3];
            lasr_facet_batch b = {0};
            b.n = 1;
            b.eps_N = &eN;
            b.eps_M = &eM;
            b.eps_L = &eL;
            b.eps_V = &eV;
            b.length = &ell;
            b.sig_N = &sig[0];
            b.sig_M = &sig[1];
            b.sig_L = &sig[2];
            b.hist_old = h;
            b.hist_new = hn;
            b.hist_stride = 1;
            if (lasr_facet_law_cusatis2011.eval(p, &b) != 0)
                n_bad_status++;
            S.eN[i] = eN;
            S.eM[i] = eM;
            S.eV[i] = eV;
            S.sN[i] = sig[0];
            S.sM[i] = sig[1];
            S.D[i] = hn[LASR_CUSATIS_H_DISS];
            S.eNmax[i] = hn[LASR_CUSATIS_H_EPS_NMAX];
            W += ell * 0.5 * ((S.sN[i] + S.sN[i - 1]) * (eN - S.eN[i - 1]) +
                              (S.sM[i] + S.sM[i - 1]) * (eM - S.eM[i - 1]));
            S.Dext[i] = W - ell * 0.5 * (sig[0] * sig[0] / E0 + sig[1] * sig[1] / G);
            memcpy(h, hn, sizeof h);
            S.n++;
        }
}

/* The tally never decreases (its increments are ≥ 0 by construction: round-off only).
 * Returns the smallest increment of the trapezoid measure ℓ(∫σ·dε − ψ). */
static double check_tally_monotone(const char *what)
{
    int bad = 0;
    double ext_min = 0;
    for (int i = 1; i < S.n; i++) {
        if (S.D[i] < S.D[i - 1] * (1 - 1e-15))
            bad++;
        ext_min = fmin(ext_min, S.Dext[i] - S.Dext[i - 1]);
    }
    printf("%s: %d steps, final dissipation %.6e N/mm (trapezoid %.6e), min trapezoid "
           "increment %.2e\n", what, S.n - 1, S.D[S.n - 1], S.Dext[S.n - 1], ext_min);
    CHECK(bad == 0);
    return ext_min;
}

/* ---- (a) cyclic tension with growing amplitude, through compression and back --------- */
static void cyclic_tension(void)
{
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, "benchmark");
    const double ell = 12.0, et = p.sigma_t / p.E0; /* ℓ = 12 mm as the Chrono test */
    double st, Ht;
    lasr_facet_cusatis_strength(&p, ell, &st, &Ht);
    /* waypoints in units of ε_t on a grid of ε_t/100 (per = 100 per ε_t of travel) */
    const double pts[] = {0, 3, 1, 6, 0, 10, -2, 12};
    const int per_unit = 100;
    /* the waypoints subdivided into pieces of length ε_t, 100 steps each */
    double fine[64][3];
    int nf = 0;
    fine[nf][0] = 0, fine[nf][1] = 0, fine[nf][2] = 0, nf++;
    for (int i = 1; i < 8; i++) {
        int m = (int)lround(fabs(pts[i] - pts[i - 1]));
        for (int k = 1; k <= m; k++) {
            fine[nf][0] = (pts[i - 1] + (pts[i] - pts[i - 1]) * k / m) * et;
            fine[nf][1] = fine[nf][2] = 0;
            nf++;
        }
    }
    run(&p, ell, nf, (const double(*)[3])fine, per_unit);
    check_tally_monotone("cyclic tension");
    int env_bad = 0, slope_bad = 0, unload_diss_bad = 0, sign_bad = 0, comp_bad = 0;
    double ext_min = 0;
    const double tol_s = 1e-12 * p.E0 * 12 * et; /* round-off of stresses of size ≤ E0·12ε_t */
    for (int i = 1; i < S.n; i++) {
        const double e = S.eN[i], s = S.sN[i], de = e - S.eN[i - 1];
        if (e > 0) {
            /* envelope of pure tension (ω = π/2, H0 = H_t) at the current ε_N,max */
            double x = S.eNmax[i] - st / p.E0;
            double env = st * exp(-Ht * (x > 0 ? x : 0) / st);
            if (s > env + tol_s)
                env_bad++;
            if (s < 0)
                sign_bad++;
        } else if (S.eNmax[i] > 0 && fabs(s - p.E0 * e) > tol_s) {
            /* closed crack: compression restarts from σ = 0 at ε_N = 0 (choice 1) */
            comp_bad++;
        }
        /* unloading (de < 0) with σ > 0 at both ends, same branch: slope E0, no dissipation */
        if (de < 0 && s > 0 && S.sN[i - 1] > 0 && S.eN[i - 1] > 0 && e > 0) {
            if (fabs((s - S.sN[i - 1]) - p.E0 * de) > tol_s)
                slope_bad++;
            if (S.D[i] != S.D[i - 1])
                unload_diss_bad++;
        }
        ext_min = fmin(ext_min, S.Dext[i] - S.Dext[i - 1]);
    }
    /* Re-opening after closure (last segment −2 → 12 ε_t, 1400 steps): elastic from the
     * origin with E0 (choice 1) until the damaged boundary σ_bt(ε_N,max = 10 ε_t). */
    int reopen_bad = 0, n_reopen = 0;
    for (int i = S.n - 1400; i < S.n; i++) {
        double x = S.eNmax[i] - st / p.E0, env = st * exp(-Ht * (x > 0 ? x : 0) / st);
        if (S.eN[i] > 0 && p.E0 * S.eN[i] < env * (1 - 1e-9)) {
            n_reopen++;
            if (fabs(S.sN[i] - p.E0 * S.eN[i]) > tol_s)
                reopen_bad++;
        }
    }
    CHECK(n_reopen > 0);
    CHECK(reopen_bad == 0);
    CHECK(env_bad == 0);
    CHECK(sign_bad == 0);
    CHECK(slope_bad == 0);
    CHECK(unload_diss_bad == 0);
    CHECK(comp_bad == 0);
    /* Reloading returns to the envelope where it left it: at ε = 3ε_t (step 300) and at the
     * reload through 3ε_t (steps 300 + 200 + 200) the stress is the same (σ_bt depends on
     * ε_N,max only on this ray, and reloading is elastic with the unloading slope). */
    CHECK_CLOSE(S.sN[700], S.sN[300], 1e-12, 0);
    /* The trapezoid dissipation increment is ≥ 0 except for the quadrature error of a
     * step in which the stress reaches zero (unloading) or the envelope (reloading):
     * the kink inside one step costs at most E0·de²·ℓ/8 per step. */
    const double de = et / per_unit;
    printf("  min trapezoid increment %.3e (bound %.3e)\n", ext_min, -p.E0 * de * de * ell / 8);
    CHECK(ext_min >= -p.E0 * de * de * ell / 8 * 1.0001);
    /* the tally and the trapezoid measure agree to the quadrature error of the kinks */
    CHECK_CLOSE(S.D[S.n - 1], S.Dext[S.n - 1], 1e-3, 0);
}

/* ---- (b) compression without volumetric strain: perfectly plastic at σ_c0 ------------- */
static void compression_no_volume(void)
{
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, "benchmark");
    const double ell = 12.0, ec0 = p.sigma_c0 / p.E0;
    /* 0 → −10 ε_c0 → −8 ε_c0 → −11 ε_c0, ε_V = 0; 100 steps per ε_c0 */
    double fine[64][3];
    int nf = 0;
    const double pts[] = {0, -10, -8, -11};
    fine[nf][0] = fine[nf][1] = fine[nf][2] = 0, nf++;
    for (int i = 1; i < 4; i++) {
        int m = (int)lround(fabs(pts[i] - pts[i - 1]));
        for (int k = 1; k <= m; k++, nf++) {
            fine[nf][0] = (pts[i - 1] + (pts[i] - pts[i - 1]) * k / m) * ec0;
            fine[nf][1] = fine[nf][2] = 0;
        }
    }
    run(&p, ell, nf, (const double(*)[3])fine, 100);
    /* ∫σ·dε − ψ never decreases beyond round-off here: every step is elastic or starts
     * and ends on the flat boundary (the grid hits ε_c0), where the trapezoid is exact */
    CHECK(check_tally_monotone("compression, eps_V = 0") >= -1e-13 * S.D[S.n - 1]);
    const double tol_s = 1e-12 * p.sigma_c0;
    int bad = 0;
    for (int i = 1; i <= 1000; i++) {
        double e = S.eN[i];
        double expect = e >= -ec0 ? p.E0 * e : -p.sigma_c0; /* yield at −ε_c0, no hardening */
        if (fabs(S.sN[i] - expect) > tol_s * 10)
            bad++;
    }
    CHECK(bad == 0);
    /* plastic work of the monotonic part: σ_c0 (10 − 1) ε_c0 ℓ (the yield point is a grid
     * point, so the trapezoid tally is exact to round-off) */
    CHECK_CLOSE(S.D[1000], p.sigma_c0 * 9 * ec0 * ell, 1e-10, 0);
    /* unloading −10 → −8 ε_c0: elastic, slope E0 (E_d = E0 in this set), no dissipation */
    for (int i = 1001; i <= 1200; i++) {
        double expect = fmin(-p.sigma_c0 + p.E0 * (S.eN[i] + 10 * ec0), 0.0);
        if (fabs(S.sN[i] - expect) > tol_s * 10)
            bad++;
    }
    CHECK(bad == 0);
    CHECK(S.D[1200] == S.D[1000]);
    /* reloading yields again at σ_c0 once back at −10 ε_c0 */
    CHECK_CLOSE(S.sN[1400], -p.sigma_c0, 1e-12, 0);
    CHECK_CLOSE(S.sN[S.n - 1], -p.sigma_c0, 1e-12, 0);
}

/* ---- (c) compression with ε_V = ε_N: pore collapse and densification ------------------ */
static double sigma_bc_closed(const lasr_facet_cusatis_params *p, double y, double Hc)
{
    const double ec0 = p->sigma_c0 / p->E0, ec1 = p->kappa_c0 * ec0;
    if (y <= ec0)
        return p->sigma_c0;
    if (y <= ec1)
        return p->sigma_c0 + (y - ec0) * Hc;
    double sc1 = p->sigma_c0 + (ec1 - ec0) * Hc;
    return sc1 * exp((y - ec1) * Hc / sc1);
}

static void compression_with_volume(const char *set, double unload_at)
{
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, set);
    const double ell = 12.0, ec0 = p.sigma_c0 / p.E0;
    const double Hc0 = p.Hc0_ratio * p.E0; /* ε_D = 0 → r_DV = 0 ≤ κ_c1 → H_c = H_c0 */
    /* 0 → −unload_at ε_c0 → −(unload_at − 0.5) ε_c0 → −(κ_c0 + 2) ε_c0, ε_V = ε_N */
    const double top = p.kappa_c0 + 2;
    const double pts[] = {0, -unload_at, -(unload_at - 0.5), -top};
    double fine[64][3];
    int nf = 0;
    fine[nf][0] = fine[nf][1] = fine[nf][2] = 0, nf++;
    for (int i = 1; i < 4; i++) {
        int m = (int)ceil(fabs(pts[i] - pts[i - 1]) * 2 - 1e-9);
        for (int k = 1; k <= m; k++, nf++) {
            fine[nf][0] = (pts[i - 1] + (pts[i] - pts[i - 1]) * k / m) * ec0;
            fine[nf][1] = 0;
            fine[nf][2] = fine[nf][0];
        }
    }
    run(&p, ell, nf, (const double(*)[3])fine, 200);
    char what[96];
    snprintf(what, sizeof what, "compression, eps_V = eps_N (%s)", set);
    double ext_min = check_tally_monotone(what);
    if (p.Ed_ratio == 1) /* ψ = ½σ²/E0 is the recoverable energy only when E_d = E0 */
        CHECK(ext_min >= -1e-13 * S.D[S.n - 1]);
    int n_bound = 0, bound_bad = 0, over = 0, slope_bad = 0, n_unload = 0;
    const double Ed = p.Ed_ratio * p.E0;
    for (int i = 1; i < S.n; i++) {
        double y = -S.eV[i];
        double sbc = sigma_bc_closed(&p, y, Hc0);
        if (-S.sN[i] > sbc * (1 + 1e-12))
            over++;
        const double de = S.eN[i] - S.eN[i - 1];
        if (de > 0) { /* unloading: modulus E_d while −σ_N,old ≥ σ_c0, else E0 */
            double E = -S.sN[i - 1] >= p.sigma_c0 ? Ed : p.E0;
            double expect = S.sN[i - 1] + E * de;
            if (expect <= 0 && -expect <= sbc) {
                n_unload++;
                if (fabs(S.sN[i] - expect) > 1e-10 * p.sigma_c0)
                    slope_bad++;
            }
        } else if (y > ec0 && fabs(-S.sN[i] - sbc) < 1e-9 * sbc) {
            n_bound++;
        } else if (y > ec0 && -S.sN[i - 1] >= sigma_bc_closed(&p, -S.eV[i - 1], Hc0) * (1 - 1e-12)) {
            bound_bad++; /* loading from the boundary must stay on it (E0 > slope of σ_bc) */
        }
    }
    printf("  %d steps on the pore-collapse/densification boundary, %d unloading steps\n",
           n_bound, n_unload);
    CHECK(over == 0);
    CHECK(bound_bad == 0);
    CHECK(slope_bad == 0);
    CHECK(n_bound > 300);
    CHECK(n_unload > 50);
    /* 400 steps per ε_c0.  Yield at σ_c0 when −ε_V reaches ε_c0 (step 400, a grid
     * point): elastic up to there */
    CHECK_CLOSE(S.sN[400], -p.sigma_c0, 1e-12, 0);
    CHECK_CLOSE(S.sN[200], -0.5 * p.sigma_c0, 1e-12, 0);
    /* hardening slope H_c0 in pore collapse: σ at −2 ε_c0 (step 800) */
    CHECK_CLOSE(-S.sN[800], p.sigma_c0 + ec0 * Hc0, 1e-12, 0);
    /* densification at the end: the exponential branch */
    CHECK_CLOSE(-S.sN[S.n - 1], sigma_bc_closed(&p, top * ec0, Hc0), 1e-12, 0);
    /* Energy balance with the documented unloading moduli: the elastic (recoverable) energy
     * of a compressive state is σ_c0²/(2E0) + (σ² − σ_c0²)/(2E_d) above σ_c0 (unloading
     * with E_d down to σ_c0, then E0), so tally = ∫σ dε − that, up to the quadrature error
     * of the step entering the boundary (1e-6 relative at 400 steps per ε_c0). */
    const double sf = -S.sN[S.n - 1];
    const double psi = ell * (p.sigma_c0 * p.sigma_c0 / (2 * p.E0) +
                              (sf * sf - p.sigma_c0 * p.sigma_c0) / (2 * Ed));
    const double Wend = S.Dext[S.n - 1] + ell * 0.5 * sf * sf / p.E0;
    printf("  tally %.8e, work - recoverable energy %.8e\n", S.D[S.n - 1], Wend - psi);
    CHECK_CLOSE(S.D[S.n - 1], Wend - psi, 1e-6, 0);
}

/* ---- (d) compression + shear: friction raises the shear strength ---------------------- */
static double sigma_bs_closed(const lasr_facet_cusatis_params *p, double sN)
{
    double ss = p->r_st * p->sigma_t;
    return ss + (p->mu0 - p->mu_inf) * p->sigma_N0 - p->mu_inf * sN -
           (p->mu0 - p->mu_inf) * p->sigma_N0 * exp(sN / p->sigma_N0);
}

static void compression_shear(int with_volume)
{
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, "benchmark");
    const double ell = 12.0, G = p.alpha * p.E0;
    const double sNs[] = {0.0, -1.0, -10.0, -50.0, -100.0};
    double prev = 0;
    for (int j = 0; j < 5; j++) {
        double eN = sNs[j] / p.E0; /* elastic: |σ_N| < σ_c0 */
        double sbs = sigma_bs_closed(&p, sNs[j]);
        double gy = sbs / G;
        /* ε_N first, then shear to 4 γ_y and back to −4 γ_y (cyclic) and to 0 */
        double wp[5][3] = {{0, 0, 0}, {eN, 0, 0}, {eN, 4 * gy, 0}, {eN, -4 * gy, 0}, {eN, 0, 0}};
        if (with_volume)
            for (int i = 0; i < 5; i++)
                wp[i][2] = wp[i][0];
        run(&p, ell, 5, (const double(*)[3])wp, 400); /* γ_y/100 per step */
        char what[80];
        snprintf(what, sizeof what, "compression %g MPa + cyclic shear%s", sNs[j],
                 with_volume ? " (eps_V = eps_N)" : "");
        /* constant σ_bs, every step elastic or on the boundary: ≥ −round-off */
        CHECK(check_tally_monotone(what) >= -1e-13 * S.D[S.n - 1]);
        int over = 0, slope_bad = 0, nsl = 0;
        for (int i = 401; i < S.n; i++) {
            if (fabs(S.sM[i]) > sbs * (1 + 1e-12))
                over++;
            CHECK(fabs(S.sN[i] - sNs[j]) <= 1e-12 * 100);
            double de = S.eM[i] - S.eM[i - 1];
            double expect = S.sM[i - 1] + G * de;
            if (fabs(expect) <= sbs) { /* elastic step: slope αE0 */
                nsl++;
                if (fabs(S.sM[i] - expect) > 1e-12 * sbs)
                    slope_bad++;
            }
        }
        CHECK(over == 0);
        CHECK(slope_bad == 0);
        CHECK(nsl > 300); /* 100 + 100 + 200 elastic steps on this path */
        /* plateau: τ = σ_bs(σ_N) at 4 γ_y (step 800) and −σ_bs at −4 γ_y (step 1200) */
        CHECK_CLOSE(S.sM[800], sbs, 1e-12, 0);
        CHECK_CLOSE(S.sM[1200], -sbs, 1e-12, 0);
        /* slip 3γ_y, then 6γ_y, then 3γ_y − ... : plastic work σ_bs·slip·ℓ exactly at the
         * reversal points (γ_y is a grid point: every step starts and ends on the boundary
         * or is elastic) */
        CHECK_CLOSE(S.D[1200], sbs * (3 * gy + 6 * gy) * ell, 1e-9, 0);
        /* friction increases the strength; σ_s at σ_N = 0 */
        if (j == 0)
            CHECK_CLOSE(sbs, p.r_st * p.sigma_t, 1e-13, 0); /* cancellation μ0σ_N0 − μ0σ_N0 */
        else
            CHECK(sbs > prev);
        prev = sbs;
    }
}

/* ---- (e) constant tension + cyclic shear ---------------------------------------------- */
static void tension_cyclic_shear(void)
{
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, "benchmark");
    const double ell = 12.0, et = p.sigma_t / p.E0, a = p.alpha;
    /* shear amplitude 10 ε_t/√α: beyond the peak σ0(ω ≈ 0.05) ≈ 5 σ_t of this path */
    const double eN = 0.5 * et, g = 10 * et / sqrt(a);
    double wp[6][3] = {{0, 0, 0}, {eN, 0, 0}, {eN, g, 0}, {eN, -g, 0}, {eN, g, 0}, {eN, 0, 0}};
    run(&p, ell, 6, (const double(*)[3])wp, 2000);
    check_tally_monotone("tension 0.5 sigma_t/E0 + cyclic shear");
    double st, Ht;
    lasr_facet_cusatis_strength(&p, ell, &st, &Ht);
    int over = 0, sign_bad = 0;
    double ext_min = 0, tau_max = 0;
    for (int i = 1; i < S.n; i++) {
        double seff = sqrt(S.sN[i] * S.sN[i] + S.sM[i] * S.sM[i] / a);
        double eT = fabs(S.eM[i]);
        double omega = atan2(S.eN[i], sqrt(a) * eT);
        if (seff > lasr_facet_cusatis_sigma0(&p, st, omega) * (1 + 1e-12))
            over++;
        if (S.sN[i] < 0)
            sign_bad++;
        tau_max = fmax(tau_max, fabs(S.sM[i]));
        ext_min = fmin(ext_min, S.Dext[i] - S.Dext[i - 1]);
    }
    CHECK(over == 0);
    CHECK(sign_bad == 0);
    /* bounded by the pure-shear strength σ_s (the parabola at σ_N ≥ 0) */
    CHECK(tau_max <= p.r_st * p.sigma_t);
    /* Trapezoid increments: negative only through the quadrature of steps that rotate the
     * strain direction in the damaged state, O(σ_t·de·Δω) with de the step in effective
     * strain and Δω ≤ de/ε; bound: σ_t · (de)² / ε_N · ℓ per step. */
    const double de = 2 * g * sqrt(a) / 2000;
    printf("  min trapezoid increment %.3e (bound %.3e)\n", ext_min, -st * de * de / eN * ell);
    CHECK(ext_min >= -st * de * de / eN * ell);
    CHECK(S.D[S.n - 1] > 0);
    CHECK_CLOSE(S.D[S.n - 1], S.Dext[S.n - 1], 1e-2, 0);
}

int main(void)
{
    cyclic_tension();
    compression_no_volume();
    compression_with_volume("benchmark", 3.0);
    compression_with_volume("part2_sec51", 3.0); /* E_d = 1.81 E0 unloading */
    compression_shear(0);
    compression_shear(1);
    tension_cyclic_shear();
    CHECK(n_bad_status == 0);
    return lasr_test_finish();
}
