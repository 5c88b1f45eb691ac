/* test_law_tangent.c — the 3×3 tangents of the Cusatis 2011 facet law
 * (models/facet_cusatis2011.h): the consistent tangent equals central finite differences of
 * the update σ(ε; committed history) where the update is smooth — elastic ranges of both
 * branches, damaged elastic unloading, the softening boundary while the maxima grow, pore
 * collapse and densification hardening (with β = 0 and β > 0), the friction boundary —
 * and the secant tangent is symmetric and positive semi-definite in every state; the hybrid
 * tangent is symmetric positive semi-definite too, equals the consistent one inside the
 * fracture envelope (elastic unloading–reloading, where it is stiffer than the secant) and
 * the secant elsewhere.
 * FD step h = 1e-6 × the strain scale: truncation O(h²·σ''') ≈ 1e-12 relative and
 * round-off ≈ 1e-16·σ/h ≈ 1e-10 relative, so 1e-6 relative to max|K| is a safe bound. */
#include "facet_cusatis2011.h"
#include "testlib.h"

#include <math.h>
#include <string.h>

static int eval1(const lasr_facet_cusatis_params *p, const double e[3], double eV, double ell,
                 const double *ho, double sig[3], double K[9])
{
    double hn[LASR_CUSATIS_NHIST];
    lasr_facet_batch b = {0};
    b.n = 1;
    b.eps_N = &e[0];
    b.eps_M = &e[1];
    b.eps_L = &e[2];
    b.eps_V = &eV;
    b.length = &ell;
    b.sig_N = &sig[0];
    b.sig_M = &sig[1];
    b.sig_L = &sig[2];
    b.tangent = K;
    b.tangent_stride = 1;
    b.hist_old = ho;
    b.hist_new = hn;
    b.hist_stride = 1;
    return lasr_facet_law_cusatis2011.eval(p, &b);
}

/* History of a committed state reached by a straight path from the virgin state. */
static void history_after(const lasr_facet_cusatis_params *p, const double e[3], double eV,
                          double ell, int nstep, double *h)
{
    double ho[LASR_CUSATIS_NHIST] = {0}, hn[LASR_CUSATIS_NHIST], sig[3];
    memset(h, 0, LASR_CUSATIS_NHIST * sizeof *h);
    for (int k = 1; k <= nstep; k++) {
        double t = (double)k / nstep, ek[3] = {t * e[0], t * e[1], t * e[2]};
        lasr_facet_batch b = {0};
        b.n = 1;
        b.eps_N = &ek[0];
        b.eps_M = &ek[1];
        b.eps_L = &ek[2];
        double ev = t * eV;
        b.eps_V = &ev;
        b.length = &ell;
        b.sig_N = &sig[0];
        b.sig_M = &sig[1];
        b.sig_L = &sig[2];
        b.hist_old = ho;
        b.hist_new = hn;
        b.hist_stride = 1;
        CHECK(lasr_facet_law_cusatis2011.eval(p, &b) == 0);
        memcpy(ho, hn, sizeof ho);
    }
    memcpy(h, ho, sizeof ho);
}

/* Hybrid tangent of the state: symmetric and positive semi-definite (every principal minor
 * ≥ 0, to round-off of |K|); equal to the consistent tangent Kc inside the fracture envelope
 * (inside = 1), to the secant Ks elsewhere. */
static void hybrid_check(lasr_facet_cusatis_params p, const double e[3], double eV, double ell,
                         const double *ho, const double *Kc, const double *Ks, int inside)
{
    double sig[3], K[9];
    p.tangent = LASR_CUSATIS_TANGENT_HYBRID;
    CHECK(eval1(&p, e, eV, ell, ho, sig, K) == 0);
    const double *want = inside ? Kc : Ks;
    double kmax = 0, dev = 0;
    for (int i = 0; i < 9; i++) {
        kmax = fmax(kmax, fabs(K[i]));
        dev = fmax(dev, fabs(K[i] - want[i]));
    }
    CHECK(dev <= 1e-14 * kmax);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            CHECK(K[3 * i + j] == K[3 * j + i]);
    const double tol = 1e-12 * kmax * kmax;
    for (int i = 0; i < 3; i++) {
        CHECK(K[4 * i] >= 0);
        const int j = (i + 1) % 3;
        CHECK(K[4 * i] * K[4 * j] - K[3 * i + j] * K[3 * i + j] >= -tol);
    }
    const double det = K[0] * (K[4] * K[8] - K[5] * K[7]) - K[1] * (K[3] * K[8] - K[5] * K[6]) +
                       K[2] * (K[3] * K[7] - K[4] * K[6]);
    CHECK(det >= -1e-12 * kmax * kmax * kmax);
    printf("%-46s hybrid = %s to %.1e of |K|\n", "", inside ? "consistent" : "secant", dev / kmax);
}

static void fd_check(const char *what, lasr_facet_cusatis_params p, const double e[3], double eV,
                     double ell, const double *ho, double scale, int inside)
{
    double sig[3], K[9], Kfd[9];
    p.tangent = LASR_CUSATIS_TANGENT_CONSISTENT;
    CHECK(eval1(&p, e, eV, ell, ho, sig, K) == 0);
    const double h = 1e-6 * scale;
    for (int j = 0; j < 3; j++) {
        double ep[3] = {e[0], e[1], e[2]}, em[3] = {e[0], e[1], e[2]}, sp[3], sm[3], Kd[9];
        ep[j] += h;
        em[j] -= h;
        eval1(&p, ep, eV, ell, ho, sp, Kd);
        eval1(&p, em, eV, ell, ho, sm, Kd);
        for (int i = 0; i < 3; i++)
            Kfd[3 * i + j] = (sp[i] - sm[i]) / (2 * h);
    }
    double kmax = 0, err = 0, asym = 0;
    for (int i = 0; i < 9; i++) {
        kmax = fmax(kmax, fabs(Kfd[i]));
        err = fmax(err, fabs(K[i] - Kfd[i]));
    }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            asym = fmax(asym, fabs(K[3 * i + j] - K[3 * j + i]));
    printf("%-46s max|K| %.4e  max|K - K_fd| %.2e  asymmetry %.2e  diag %.4g %.4g %.4g\n", what,
           kmax, err, asym, K[0], K[4], K[8]);
    CHECK(isfinite(err));
    CHECK(kmax > 0);
    CHECK(err <= 1e-6 * kmax);
    /* secant tangent: symmetric, positive semi-definite (diagonal in compression; a
     * positive multiple of diag(1, α, α) in tension) */
    double Ks[9];
    p.tangent = LASR_CUSATIS_TANGENT_SECANT;
    CHECK(eval1(&p, e, eV, ell, ho, sig, Ks) == 0);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            CHECK(Ks[3 * i + j] == Ks[3 * j + i]);
            if (i != j)
                CHECK(Ks[3 * i + j] == 0);
        }
    CHECK(Ks[0] >= 0 && Ks[4] >= 0 && Ks[8] >= 0);
    hybrid_check(p, e, eV, ell, ho, K, Ks, inside);
}

int main(void)
{
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, "benchmark");
    const double ell = 12.0, et = p.sigma_t / p.E0, ec0 = p.sigma_c0 / p.E0;
    const double h0[LASR_CUSATIS_NHIST] = {0};
    double h[LASR_CUSATIS_NHIST];

    /* elastic ranges from the virgin state (K = diag(E0, αE0, αE0) there) */
    const double e1[3] = {0.3 * et, 0.2 * et, -0.1 * et};
    fd_check("elastic tension", p, e1, 0, ell, h0, et, 1);
    const double e2[3] = {-0.5 * ec0, 0.3 * et, 0.2 * et};
    fd_check("elastic compression", p, e2, -0.2 * ec0, ell, h0, et, 0);

    /* damaged, then elastic unloading in the effective variables (symmetric, not E0·A) */
    const double ed[3] = {4 * et, 1 * et, 0.5 * et};
    history_after(&p, ed, 0, ell, 400, h);
    const double e3[3] = {3.85 * et, 0.95 * et, 0.48 * et}; /* 4 % below: σ_eff > 0 */
    fd_check("damaged elastic unloading", p, e3, 0, ell, h, et, 1);
    {
        /* there the secant r·diag(1, α, α) is far softer than the reloading stiffness */
        double sig[3], Ks[9], Kh[9];
        lasr_facet_cusatis_params q = p;
        q.tangent = LASR_CUSATIS_TANGENT_SECANT;
        eval1(&q, e3, 0, ell, h, sig, Ks);
        q.tangent = LASR_CUSATIS_TANGENT_HYBRID;
        eval1(&q, e3, 0, ell, h, sig, Kh);
        printf("damaged elastic unloading: K_NN secant %.4g, hybrid %.4g MPa\n", Ks[0], Kh[0]);
        CHECK(Kh[0] > 2 * Ks[0]);
    }

    /* softening boundary, both maxima growing: ε beyond the committed maxima by ≫ h */
    const double e4[3] = {4.2 * et, 1.1 * et, 0.55 * et};
    fd_check("softening boundary (mixed mode)", p, e4, 0, ell, h, et, 0);
    /* softening, pure-tension-like direction with small shear */
    const double ed2[3] = {2 * et, 0.01 * et, 0};
    history_after(&p, ed2, 0, ell, 400, h);
    const double e5[3] = {2.2 * et, 0.011 * et, 0.0005 * et};
    fd_check("softening boundary (near pure tension)", p, e5, 0, ell, h, et, 0);
    /* softening with the shear max frozen (ε_T below its committed max) */
    const double ed3[3] = {2 * et, 2 * et, 0};
    history_after(&p, ed3, 0, ell, 400, h);
    const double e6[3] = {2.4 * et, 1.5 * et, 0.2 * et};
    fd_check("softening boundary (eps_T below its max)", p, e6, 0, ell, h, et, 0);

    /* pore collapse: compressed with ε_V = ε_N beyond ε_c0 (hardening H_c0), loading */
    const double ec[3] = {-1.5 * ec0, 0, 0};
    history_after(&p, ec, -1.5 * ec0, ell, 300, h);
    const double e7[3] = {-1.6 * ec0, 0, 0};
    fd_check("pore collapse, eps_V = eps_N (beta = 0)", p, e7, -1.6 * ec0, ell, h, ec0, 0);
    /* deviatoric part (ε_D ≠ 0 → r_DV > κ_c1 changes H_c) and β > 0 */
    lasr_facet_cusatis_params pb = p;
    pb.beta = 0.3;
    const double ecb[3] = {-2.5 * ec0, 0, 0};
    history_after(&pb, ecb, -1.4 * ec0, ell, 300, h);
    const double e8[3] = {-2.6 * ec0, 0, 0};
    fd_check("pore collapse, deviatoric, beta = 0.3", pb, e8, -1.4 * ec0, ell, h, ec0, 0);
    /* densification (−ε_DV > ε_c1 = κ_c0 ε_c0) */
    const double ecd[3] = {-4.5 * ec0, 0, 0};
    history_after(&pb, ecd, -4.6 * ec0, ell, 600, h);
    const double e9[3] = {-4.6 * ec0, 0, 0};
    fd_check("densification, beta = 0.3", pb, e9, -4.6 * ec0, ell, h, ec0, 0);

    /* friction boundary under compression (σ_N elastic, τ sliding, dτ/dε_N ≠ 0) */
    const double ef[3] = {-0.3 * ec0, 60 * et, 30 * et}; /* |τ_tr| ≈ 2.3 σ_bs */
    history_after(&p, ef, 0, ell, 400, h);
    const double e10[3] = {-0.31 * ec0, 63 * et, 32 * et};
    fd_check("friction boundary", p, e10, 0, ell, h, et, 0);
    /* friction boundary with σ_N on the pore-collapse boundary too */
    const double eg[3] = {-1.5 * ec0, 150 * et, 25 * et};
    history_after(&pb, eg, -1.5 * ec0, ell, 400, h);
    const double e11[3] = {-1.55 * ec0, 155 * et, 27 * et};
    fd_check("friction + pore collapse (beta = 0.3)", pb, e11, -1.5 * ec0, ell, h, et, 0);

    /* the virgin elastic tangents are exactly diag(E0, αE0, αE0) in every kind */
    const lasr_facet_cusatis_tangent kinds[3] = {LASR_CUSATIS_TANGENT_SECANT, LASR_CUSATIS_TANGENT_CONSISTENT,
                                                 LASR_CUSATIS_TANGENT_HYBRID};
    for (int kind = 0; kind < 3; kind++) {
        double sig[3], K[9];
        p.tangent = kinds[kind];
        const double ee[3] = {0.2 * et, 0.1 * et, 0.05 * et};
        eval1(&p, ee, 0, ell, h0, sig, K);
        CHECK_CLOSE(K[0], p.E0, 1e-13, 0);
        CHECK_CLOSE(K[4], p.alpha * p.E0, 1e-13, 0);
        CHECK_CLOSE(K[8], p.alpha * p.E0, 1e-13, 0);
        CHECK(fabs(K[1]) + fabs(K[2]) + fabs(K[5]) < 1e-11 * p.E0);
    }
    return lasr_test_finish();
}
