/* test_law_kernel.c — the batch kernel and the parameter interface of the Cusatis 2011
 * facet law (models/facet_cusatis2011.h): eigenstrain identity σ(ε, ε⁰) = σ(ε − ε⁰, 0),
 * batch = facet-by-facet singles (strides > n, mixed states), equality with the elastic
 * law in the elastic range, error statuses, virgin history, output helpers, parameter sets
 * and overrides, and the key table as the schema sees it. */
#include "facet_cusatis2011.h"
#include "facet_elastic.h"
#include "lasr/schema.h"
#include "lasr/status.h"
#include "testlib.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NH LASR_CUSATIS_NHIST

static unsigned long long rng = 88172645463325252ull;
static double urand(void) /* xorshift64, uniform in [0, 1) */
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static int eval1(const lasr_facet_cusatis_params *p, double eN, double eM, double eL,
                 const double *e0, const double *eV, double ell, const double *ho, double *hn,
                 double sig[3], double *K)
{
    lasr_facet_batch b = {0};
    b.n = 1;
    b.eps_N = &eN;
    b.eps_M = &eM;
    b.eps_L = &eL;
    b.eps0_N = e0;
    b.eps_V = eV;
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

/* Strain path of facet f at step k: a different mix of tension, compression and shear
 * per facet, amplitudes up to several times the elastic limits. */
static void path(int f, int k, double et, double ec0, double *eN, double *eM, double *eL,
                 double *eV, double *e0)
{
    const double t = 0.01 * k;
    const double ph = 0.7 * f;
    const int kind = f % 4;
    double aN = kind == 0 ? 6 * et : kind == 1 ? -3 * ec0 : kind == 2 ? 2 * et : 0.3 * et;
    *eN = aN * sin(3 * t + ph) + (kind == 1 ? -ec0 : 0) * t;
    *eM = (kind == 3 ? 40 : 5) * et * sin(2 * t + 2 * ph);
    *eL = 2 * et * cos(5 * t + ph);
    *eV = kind == 1 ? *eN : 0.3 * *eN;
    *e0 = 0.5 * et * t * (f % 3);
}

static void test_eigenstrain_and_batch(void)
{
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, "part2");
    p.tangent = LASR_CUSATIS_TANGENT_CONSISTENT;
    const double et = p.sigma_t / p.E0, ec0 = p.sigma_c0 / p.E0;
    enum { NF = 37, HS = 41, TS = 43, NSTEP = 400 };
    double ell[NF];
    for (int f = 0; f < NF; f++)
        ell[f] = f % 9 == 0 ? 1.3 * p.l_t : 3 + 20 * urand(); /* long facets included */
    /* batch state */
    static double hb_old[NH * HS], hb_new[NH * HS], Kb[9 * TS];
    double eN[NF], eM[NF], eL[NF], eV[NF], e0[NF], sN[NF], sM[NF], sL[NF];
    /* single-facet states, with eigenstrain and with ε − ε⁰ and no eigenstrain */
    static double hs_a[NF][NH], hs_b[NF][NH];
    memset(hb_old, 0, sizeof hb_old);
    memset(hs_a, 0, sizeof hs_a);
    memset(hs_b, 0, sizeof hs_b);
    lasr_facet_law_cusatis2011.init_history(&p, NF, hb_old, HS);
    long batch_bad = 0, eig_bad = 0, nstate[3] = {0, 0, 0};
    for (int k = 1; k <= NSTEP; k++) {
        for (int f = 0; f < NF; f++)
            path(f, k, et, ec0, &eN[f], &eM[f], &eL[f], &eV[f], &e0[f]);
        lasr_facet_batch b = {0};
        b.n = NF;
        b.eps_N = eN;
        b.eps_M = eM;
        b.eps_L = eL;
        b.eps0_N = e0;
        b.eps_V = eV;
        b.length = ell;
        b.sig_N = sN;
        b.sig_M = sM;
        b.sig_L = sL;
        b.tangent = Kb;
        b.tangent_stride = TS;
        b.hist_old = hb_old;
        b.hist_new = hb_new;
        b.hist_stride = HS;
        CHECK(lasr_facet_law_cusatis2011.eval(&p, &b) == 0);
        for (int f = 0; f < NF; f++) {
            double hn[NH], sig[3], K[9], hn2[NH], sig2[3], K2[9];
            eval1(&p, eN[f], eM[f], eL[f], &e0[f], &eV[f], ell[f], hs_a[f], hn, sig, K);
            /* batch = single, bit for bit */
            if (sig[0] != sN[f] || sig[1] != sM[f] || sig[2] != sL[f])
                batch_bad++;
            for (int i = 0; i < NH; i++)
                if (hn[i] != hb_new[i * HS + f])
                    batch_bad++;
            for (int i = 0; i < 9; i++)
                if (K[i] != Kb[i * TS + f])
                    batch_bad++;
            /* eigenstrain identity: (ε, ε⁰) ≡ (ε − ε⁰, none), bit for bit */
            double em = eN[f] - e0[f];
            eval1(&p, em, eM[f], eL[f], NULL, &eV[f], ell[f], hs_b[f], hn2, sig2, K2);
            if (memcmp(sig, sig2, sizeof sig) || memcmp(hn, hn2, sizeof hn) ||
                memcmp(K, K2, sizeof K))
                eig_bad++;
            memcpy(hs_a[f], hn, sizeof hn);
            memcpy(hs_b[f], hn2, sizeof hn2);
            nstate[em > 0 ? (hn[LASR_CUSATIS_H_DISS] > 0 ? 0 : 1) : 2]++;
        }
        memcpy(hb_old, hb_new, sizeof hb_old);
    }
    printf("batch of %d facets x %d steps: %ld tension-damaged, %ld tension-intact, %ld "
           "compressive evaluations\n", NF, NSTEP, nstate[0], nstate[1], nstate[2]);
    CHECK(nstate[0] > 1000 && nstate[2] > 1000); /* the paths do reach the inelastic ranges */
    CHECK(batch_bad == 0);
    CHECK(eig_bad == 0);
}

static void test_elastic_range(void)
{
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, "part2");
    const lasr_facet_elastic_params pe = {p.E0, p.alpha};
    const double et = p.sigma_t / p.E0;
    /* Within |ε_N| ≤ 0.3 ε_t, |ε_T| ≤ 0.3 ε_t the effective strain stays below σ0(ω)/E0
     * (≥ σ_t/E0 for every ω) and |σ_N|, |τ| below σ_c0 and σ_s: the law is elastic. */
    double h[NH] = {0}, hn[NH];
    int bad = 0;
    for (int k = 0; k < 2000; k++) {
        double eN = 0.6 * et * (urand() - 0.5), eM = 0.42 * et * (urand() - 0.5);
        double eL = 0.42 * et * (urand() - 0.5), e0 = 0.2 * et * (urand() - 0.5);
        double eV = 0.3 * eN, sig[3], se[3];
        /* from the virgin state, and incrementally along a random elastic walk */
        const double h0[NH] = {0};
        eval1(&p, eN, eM, eL, &e0, &eV, 10.0, h0, hn, sig, NULL);
        lasr_facet_batch b = {0};
        b.n = 1;
        b.eps_N = &eN;
        b.eps_M = &eM;
        b.eps_L = &eL;
        b.eps0_N = &e0;
        b.sig_N = &se[0];
        b.sig_M = &se[1];
        b.sig_L = &se[2];
        lasr_facet_law_elastic.eval(&pe, &b);
        for (int i = 0; i < 3; i++)
            if (fabs(sig[i] - se[i]) > 1e-14 * p.sigma_t)
                bad++;
        eval1(&p, eN, eM, eL, &e0, &eV, 10.0, h, hn, sig, NULL);
        for (int i = 0; i < 3; i++) /* the walk accumulates round-off of 2000 increments */
            if (fabs(sig[i] - se[i]) > 1e-11 * p.sigma_t)
                bad++;
        if (hn[LASR_CUSATIS_H_DISS] != 0)
            bad++;
        memcpy(h, hn, sizeof h);
    }
    CHECK(bad == 0);
    double EN, ET, ENe, ETe;
    lasr_facet_law_cusatis2011.elastic_moduli(&p, &EN, &ET);
    lasr_facet_law_elastic.elastic_moduli(&pe, &ENe, &ETe);
    CHECK(EN == ENe && ET == ETe);
}

static void test_status_history_outputs(void)
{
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, "part2");
    double h[NH] = {0}, hn[NH], sig[3];
    /* no length → fatal input error; ℓ ≤ 0 too; a NaN strain is recoverable (> 0) */
    double eN = 1e-5, eM = 0, eL = 0, ell = 0;
    lasr_facet_batch b = {0};
    b.n = 1;
    b.eps_N = &eN;
    b.eps_M = &eM;
    b.eps_L = &eL;
    b.sig_N = &sig[0];
    b.sig_M = &sig[1];
    b.sig_L = &sig[2];
    b.hist_old = h;
    b.hist_new = hn;
    b.hist_stride = 1;
    CHECK(lasr_facet_law_cusatis2011.eval(&p, &b) == LASR_ERR_INPUT);
    b.length = &ell;
    CHECK(lasr_facet_law_cusatis2011.eval(&p, &b) < 0);
    ell = 10;
    eN = NAN;
    CHECK(lasr_facet_law_cusatis2011.eval(&p, &b) > 0);
    /* extreme but finite strains give finite results or a recoverable status, never NaN */
    {
        const double ex[][4] = {{1e-170, 0, 0, 0},   {1e-170, 1e-171, 0, 0}, {1e-300, 1e-300, 1e-300, 0},
                                {1, 0, 0, 0},        {0.5, 2, -1, 0},        {-0.5, 0, 0, -0.5},
                                {-0.05, 1, 1, -0.05}, {-1e-170, 1e-170, 0, 0}, {-50, 0, 0, -50}};
        int nonfinite = 0, nretry = 0;
        for (size_t i = 0; i < 2 * sizeof ex / sizeof ex[0]; i++) {
            p.tangent = i % 2 ? LASR_CUSATIS_TANGENT_CONSISTENT : LASR_CUSATIS_TANGENT_SECANT;
            const double h0[NH] = {0};
            double s3[3], K[9], hx[NH];
            const double *x = ex[i / 2];
            int st = eval1(&p, x[0], x[1], x[2], NULL, &x[3], 10.0, h0, hx, s3, K);
            if (st == 0) {
                for (int k = 0; k < 3; k++)
                    nonfinite += !isfinite(s3[k]);
                for (int k = 0; k < 9; k++)
                    nonfinite += !isfinite(K[k]);
                for (int k = 0; k < NH; k++)
                    nonfinite += !isfinite(hx[k]);
            } else {
                CHECK(st > 0);
                nretry++;
            }
        }
        CHECK(nonfinite == 0);
        /* none of these is inadmissible: an infinite σ_bc (the densification exponential
         * at ε_V = −50) only means that the bound is not active */
        CHECK(nretry == 0);
        p.tangent = LASR_CUSATIS_TANGENT_SECANT;
    }
    /* virgin history: zeros, with a stride */
    double hist[NH * 7];
    for (int i = 0; i < NH * 7; i++)
        hist[i] = 1;
    lasr_facet_law_cusatis2011.init_history(&p, 5, hist, 7);
    int nz = 0;
    for (int k = 0; k < NH; k++)
        for (int f = 0; f < 5; f++)
            nz += hist[k * 7 + f] != 0;
    CHECK(nz == 0);
    CHECK(lasr_facet_law_cusatis2011.n_hist == NH);
    /* crack opening: crack a facet in tension to 20 ε_t, then read w from the history */
    const double et = p.sigma_t / p.E0;
    for (int k = 1; k <= 2000; k++) {
        eval1(&p, 20 * et * k / 2000, 2 * et * k / 2000, 0, NULL, NULL, ell, h, hn, sig, NULL);
        memcpy(h, hn, sizeof h);
    }
    double w[3], wN, wM, wL, wm, d;
    double m = lasr_facet_cusatis_crack_opening(&p, 20 * et, 2 * et, 0, sig[0], sig[1], sig[2], ell, w);
    CHECK_CLOSE(w[0], ell * (20 * et - sig[0] / p.E0), 1e-15, 0);
    CHECK_CLOSE(w[1], ell * (2 * et - sig[1] / (p.alpha * p.E0)), 1e-15, 0);
    CHECK_CLOSE(m, sqrt(w[0] * w[0] + w[1] * w[1]), 1e-15, 0);
    CHECK(w[0] > 0.9 * ell * 20 * et); /* the facet is open: almost all strain is opening */
    lasr_facet_cusatis_outputs(&p, 1, h, 1, &ell, &wN, &wM, &wL, &wm, &d);
    CHECK(wN == w[0] && wM == w[1] && wL == w[2] && wm == m);
    CHECK(d == h[LASR_CUSATIS_H_DISS] && d > 0);
    /* an elastic state has no opening */
    const double h0[NH] = {0};
    eval1(&p, 0.2 * et, 0.1 * et, 0, NULL, NULL, ell, h0, hn, sig, NULL);
    lasr_facet_cusatis_outputs(&p, 1, hn, 1, &ell, NULL, NULL, NULL, &wm, NULL);
    CHECK(wm < 1e-15 * ell * et);
}

static void test_params(void)
{
    lasr_facet_cusatis_params p, q;
    char msg[200];
    /* every named set exists, is consistent, and default = part2 */
    char names[] = LASR_CUSATIS_SETS;
    int nsets = 0;
    for (char *tok = strtok(names, "|"); tok; tok = strtok(NULL, "|"), nsets++) {
        CHECK(lasr_facet_cusatis_params_init(&p, tok) == 0);
        CHECK(lasr_facet_cusatis_params_check(&p, msg, sizeof msg) == 0);
    }
    CHECK(nsets == 4);
    CHECK(lasr_facet_cusatis_params_init(&p, "nonsense") == -1);
    lasr_facet_cusatis_params_init(&p, NULL);
    lasr_facet_cusatis_params_init(&q, "part2");
    CHECK(memcmp(&p, &q, sizeof p) == 0);
    /* values of ldpm.md §6 */
    CHECK(p.E0 == 43748 && p.sigma_t == 4.03 && p.l_t == 120 && p.r_st == 2.7 && p.mu0 == 0.2);
    lasr_facet_cusatis_params_init(&q, "benchmark");
    CHECK(q.E0 == 60273 && q.sigma_t == 3.44 && q.l_t == 500 && q.n_t == 0.4 && q.kappa_c0 == 4);
    /* G_t numbers of reference/ldpm.md §6.9: 22.3 and 49.1 J/m² (3 digits there) */
    CHECK_CLOSE(lasr_facet_cusatis_Gt(&p) * 1000, 22.3, 2.5e-3, 0);
    CHECK_CLOSE(lasr_facet_cusatis_Gt(&q) * 1000, 49.1, 2.5e-3, 0);
    lasr_facet_cusatis_params_init(&q, "part2_sec51");
    CHECK(q.Ed_ratio == 1.81 && q.kappa_c1 == 1.2 && q.E0 == 38636);
    /* overrides: the set first, then the given keys */
    const char *keys[] = {"material.sigma_t_MPa", "material.E0_MPa", "material.alpha"};
    const double vals[] = {5.0, 50000, 0.3};
    int bad = 99;
    CHECK(lasr_facet_cusatis_params_from(&q, "benchmark", 3, keys, vals, &bad) == 0);
    CHECK(q.sigma_t == 5.0 && q.E0 == 50000 && q.alpha == 0.3 && q.l_t == 500);
    const char *badkeys[] = {"material.l_t_mm", "material.nope"};
    CHECK(lasr_facet_cusatis_params_from(&q, "part2", 2, badkeys, vals, &bad) == -1 && bad == 1);
    CHECK(lasr_facet_cusatis_params_from(&q, "bogus", 0, NULL, NULL, &bad) == -1 && bad == -1);
    CHECK(lasr_facet_cusatis_set_choice(&q, "material.tangent", "consistent") == 0 &&
          q.tangent == LASR_CUSATIS_TANGENT_CONSISTENT);
    CHECK(lasr_facet_cusatis_set_choice(&q, "material.tangent", "exact") == -1);
    /* checks reject what the kernel cannot use */
    lasr_facet_cusatis_params_init(&q, "part2");
    q.alpha = 0;
    CHECK(lasr_facet_cusatis_params_check(&q, msg, sizeof msg) == -1 && strstr(msg, "alpha"));
    lasr_facet_cusatis_params_init(&q, "part2");
    q.chi_long = 1;
    CHECK(lasr_facet_cusatis_params_check(&q, NULL, 0) == -1);
    /* the key table: every DOUBLE key is a parameter, every key is in the schema, the set
     * enum lists the sets; numbers have no default text (they come from the set) */
    int ndouble = 0;
    for (const lasr_key_def *k = lasr_keys_facet_cusatis2011; k->key; k++) {
        CHECK(lasr_schema_find(k->key) == k);
        CHECK(strncmp(k->key, "material.", 9) == 0);
        if (k->type == LASR_T_DOUBLE) {
            ndouble++;
            CHECK(k->def == NULL);
            CHECK(lasr_facet_cusatis_set_num(&q, k->key, 1.5) == 0);
        }
    }
    CHECK(ndouble == 18);
    const lasr_key_def *ks = lasr_schema_find("material.parameter_set");
    CHECK(ks && ks->type == LASR_T_ENUM && strcmp(ks->choices, LASR_CUSATIS_SETS) == 0 &&
          strcmp(ks->def, "part2") == 0);
    /* E0 and alpha are the mechanics table's keys, settable here, not redeclared */
    CHECK(lasr_schema_find("material.E0_MPa") != NULL);
    CHECK(lasr_facet_cusatis_set_num(&q, "material.E0_MPa", 1) == 0);
    for (const lasr_key_def *k = lasr_keys_facet_cusatis2011; k->key; k++)
        CHECK(strcmp(k->key, "material.E0_MPa") != 0 && strcmp(k->key, "material.alpha") != 0);
}

int main(void)
{
    test_eigenstrain_and_batch();
    test_elastic_range();
    test_status_history_outputs();
    test_params();
    return lasr_test_finish();
}
