/* facet_cusatis2011.c — the LDPM facet law of Cusatis, Pelessone & Mencarelli (2011),
 * Cem. Concr. Compos. 33:881–890 (Part I), with the parameter sets of Cusatis et al. (2011)
 * Part II, in the form implemented by today's public codes (Abaqus umatLDPM, its JAX port,
 * Chrono ChMaterialVECT); design notes ldpm.md §5–6, reference/ldpm.md §6.
 *
 * Input per facet: mechanical strains e = (ε_N − ε⁰_N, ε_M, ε_L), the tet volumetric strain
 * ε_V (NULL → 0), the length ℓ; the committed history (facet_cusatis2011.h).  One pass, no
 * local iterations; the update is incremental from the committed state.
 *   ε_T = √(ε_M² + ε_L²), ε = √(ε_N² + α ε_T²), sin ω = ε_N/ε, cos ω = √α ε_T/ε,
 *   ε_N,max, ε_T,max: maxima over time, ε_max = √(ε_N,max² + α ε_T,max²).
 * Fracture (ε_N > 0), effective variables σ_eff = √(σ_N² + σ_T²/α):
 *   σ0(ω) = 2σ_t'/[sin ω + √(sin²ω + 4α cos²ω / r_st²)]  (peak envelope = the parabola
 *           (σ_T/σ_s)² + σ_N/σ_t' = 1, σ_s = r_st σ_t'),
 *   H_t = 2E0/(l_t/ℓ − 1),  H0(ω) = H_s/α + (H_t − H_s/α)(2ω/π)^n_t,  H_s = r_s E0,
 *   σ_bt = σ0 exp(−H0 ⟨ε_max − σ0/E0⟩/σ0),
 *   σ_eff = clamp(σ_eff,ref + E0(ε − ε_ref), 0, σ_bt),
 *   σ = σ_eff (ε_N, α ε_M, α ε_L)/ε   (the direction follows the strain).
 * Long-facet guard (Abaqus/jax; Chrono has none): for ℓ ≥ χ l_t, χ = 0.99,
 *   H_t = 2E0 χ/(1 − χ) (the value at ℓ = χ l_t) and σ_t' = σ_t √(χ l_t/ℓ), so that the
 *   energy per area of pure tension ℓσ_t'²[1/(2E0) + 1/H_t] stays G_t = l_t σ_t²/(2E0);
 *   otherwise σ_t' = σ_t.  σ_t' replaces σ_t everywhere on that facet (σ_s = r_st σ_t' too,
 *   so that the pure-shear strength is the same on both sides of ε_N = 0).
 * Compression (ε_N ≤ 0): ε_c0 = σ_c0/E0, ε_c1 = κ_c0 ε_c0, ε_V0 = κ_c3 ε_c0,
 *   ε_D = ε_N − ε_V, ε_DV = ε_V + β ε_D, r_DV = −|ε_D|/(ε_V − ε_V0) (ε_V ≤ 0), |ε_D|/ε_V0 (ε_V > 0),
 *   H_c = (H_c0 − H_c1)/(1 + κ_c2 ⟨r_DV − κ_c1⟩) + H_c1,  σ_c1 = σ_c0 + (ε_c1 − ε_c0) H_c,
 *   σ_bc = σ_c0 + ⟨−ε_DV − ε_c0⟩ H_c for −ε_DV ≤ ε_c1 (pore collapse),
 *          σ_c1 exp[(−ε_DV − ε_c1) H_c/σ_c1] beyond (densification),
 *   E_Nc = E0 if −σ_N,ref < σ_c0 else E_d;  σ_N = clamp(σ_N,ref + E_Nc(ε_N − ε_N,ref), −σ_bc, 0).
 * Friction: σ_bs = σ_s − μ∞σ_N − (μ0 − μ∞)σ_N0 (exp(σ_N/σ_N0) − 1) with the NEW σ_N,
 *   elastic predictor τ_tr = τ_old + αE0 Δ(ε_M, ε_L), radial return |τ| ≤ σ_bs.
 *
 * Choices where the public codes differ (reference/ldpm.md §6.7), all deliberate:
 *  1. Branch switch tension → compression: the normal stress restarts from the closure point
 *     (σ_N,ref = 0 at ε_N,ref = 0) instead of σ_N,old + E0 Δε_N.  The codes' rule jumps an open
 *     crack straight to a compressive stress of E0 times the whole opening; ours makes σ_N
 *     continuous in ε_N (σ_N → 0 as ε_N → 0⁺ in the fracture branch).  Compression → tension:
 *     the reference effective state is the closure point too, σ_eff,ref = |τ_old|/√α and
 *     ε_ref = √α ε_T,old (the compressive normal parts dropped), which avoids the codes'
 *     instantaneous tensile stress made of compressive σ_N,old.  Within one branch the
 *     reference is the committed state, as in all codes.
 *  2. ω is never formed from tan ω: sin ω and cos ω come from the strains and σ0 uses the
 *     rationalized form (no 0/0 at ω = π/2, no cos ω switch); atan2 gives ω only for H0.
 *  3. The long-facet guard above (Abaqus/jax rule).
 *  4. ε_V is whatever the caller passes (ldpm.md §4: (V − V0)/(3V0), with the 1/3); NULL
 *     means 0, so the compressive boundary stays at σ_c0 (perfectly plastic).
 *  5. σ_bs uses the new σ_N (Abaqus/jax), not the old one (Chrono).
 *  6. Not implemented (off in every public parameter set): the tensile unloading rule k_t,
 *     the cohesive shear damage of the friction branch (Abaqus 2019, needs r_s > 0), the
 *     strain-rate effect and the facet deletion at ε_V > 0.2.  A closed crack regains the
 *     full cohesion σ_s in the friction branch, as in all the codes.
 * Dissipation (per volume, times ℓ for per area; the tally in history): only where a
 * boundary clips the trial state, with the trapezoid of the plastic increment,
 *   fracture:   ½(σ_eff,ref + σ_eff)·(Δε_eff − Δσ_eff/E0),
 *   normal:     ½(|σ_N,ref| + |σ_N|)·|σ_N,tr − σ_N|/E_Nc,
 *   friction:   ½(|τ_old| + |τ|)·|τ_tr − τ|/(αE0),
 * each ≥ 0 by construction, second order where the step starts and ends on the boundary;
 * elastic steps and the clamps at σ = 0 dissipate nothing (the path reaches zero stress
 * elastically).  With E_d ≠ E0 the densified unloading branch is elastic with modulus E_d.
 * Tangent: see facet_cusatis2011.h (secant: symmetric; consistent: not symmetric on the
 * boundaries; hybrid: consistent inside the fracture envelope, secant elsewhere).
 */
#include "facet_cusatis2011.h"

#include "lasr/status.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

/* ---- parameter sets (reference/ldpm.md §6.9) ------------------------------------------ */

typedef struct {
    const char *name;
    lasr_facet_cusatis_params p;
} named_set;

/* Fields: E0, α, σ_t, l_t, r_st, n_t, r_s, σ_c0, H_c0/E0, H_c1/E0, κ_c0, κ_c1, κ_c2, κ_c3,
 * μ0, μ∞, σ_N0, E_d/E0, β, χ, tangent. */
static const named_set sets[] = {
    /* Part II §3 (the pre-processor's default, ldpm.md §6) */
    {"part2", {43748, 0.25, 4.03, 120, 2.7, 0.2, 0, 150, 0.4, 0.1, 2, 1, 5, 0.1, 0.2, 0, 600, 1, 0,
               0.99, LASR_CUSATIS_TANGENT_HYBRID}},
    /* Part II §4 */
    {"part2_sec4", {46260, 0.25, 3.04, 100, 5.75, 0.2, 0, 35, 0.1, 0.1, 4, 1, 5, 0.1, 0.05, 0, 600,
                    1, 0, 0.99, LASR_CUSATIS_TANGENT_HYBRID}},
    /* Part II §5.1 */
    {"part2_sec51", {38636, 0.25, 4.16, 100, 2.7, 0.2, 0, 120, 0.67, 0.1, 3.8, 1.2, 5, 0.1, 0.4, 0,
                     600, 1.81, 0, 0.99, LASR_CUSATIS_TANGENT_HYBRID}},
    /* Chrono unit tests, jax-ldpm benchmarks, the 2026 comparison (the seed's E_N) */
    {"benchmark", {60273, 0.25, 3.44, 500, 2.6, 0.4, 0, 150, 0.4, 0.1, 4, 1, 5, 0.1, 0.4, 0, 600, 1,
                   0, 0.99, LASR_CUSATIS_TANGENT_HYBRID}},
};
#define N_SETS (sizeof sets / sizeof sets[0])

/* Keys of this law.  Numbers have no default text: their value comes from
 * material.parameter_set unless the scenario gives the key (lasr_scn_is_set); the same rule
 * holds for material.E0_MPa and material.alpha (declared by the mechanics table). */
const lasr_key_def lasr_keys_facet_cusatis2011[] = {
    {"material.parameter_set", LASR_T_ENUM, "part2", 0, 0, 0, "", LASR_CUSATIS_SETS,
     "named Cusatis 2011 parameter set of the facet law (part2 = Part II section 3); every key "
     "of the law given explicitly overrides the set, E0_MPa and alpha included"},
    {"material.sigma_t_MPa", LASR_T_DOUBLE, NULL, 0, 1e3, LASR_KEY_MIN_EXCLUSIVE, "MPa", NULL,
     "facet tensile strength sigma_t (default: from material.parameter_set)"},
    {"material.l_t_mm", LASR_T_DOUBLE, NULL, 0, 1e6, LASR_KEY_MIN_EXCLUSIVE, "mm", NULL,
     "tensile characteristic length l_t = 2 E0 G_t / sigma_t^2 (default: from the set)"},
    {"material.sigma_s_ratio", LASR_T_DOUBLE, NULL, 0, 100, LASR_KEY_MIN_EXCLUSIVE, "-", NULL,
     "shear strength ratio sigma_s/sigma_t (default: from the set)"},
    {"material.n_t", LASR_T_DOUBLE, NULL, 0, 10, 0, "-", NULL,
     "softening exponent n_t of H0(omega) (default: from the set)"},
    {"material.r_s", LASR_T_DOUBLE, NULL, 0, 10, 0, "-", NULL,
     "shear softening ratio H_s/E0 of H0(omega) (default: from the set, 0 in all)"},
    {"material.sigma_c0_MPa", LASR_T_DOUBLE, NULL, 0, 1e4, LASR_KEY_MIN_EXCLUSIVE, "MPa", NULL,
     "compressive yield stress sigma_c0 (default: from the set)"},
    {"material.Hc0_ratio", LASR_T_DOUBLE, NULL, 0, 100, 0, "-", NULL,
     "initial compressive hardening modulus H_c0/E0 (default: from the set)"},
    {"material.Hc1_ratio", LASR_T_DOUBLE, NULL, 0, 100, 0, "-", NULL,
     "final compressive hardening modulus H_c1/E0 (default: from the set)"},
    {"material.kappa_c0", LASR_T_DOUBLE, NULL, 1, 1e3, 0, "-", NULL,
     "densification strain ratio eps_c1/eps_c0 (default: from the set)"},
    {"material.kappa_c1", LASR_T_DOUBLE, NULL, 0, 1e3, 0, "-", NULL,
     "deviatoric threshold of r_DV in H_c (default: from the set)"},
    {"material.kappa_c2", LASR_T_DOUBLE, NULL, 0, 1e3, 0, "-", NULL,
     "deviatoric damage parameter of H_c (default: from the set)"},
    {"material.kappa_c3", LASR_T_DOUBLE, NULL, 0, 1e3, LASR_KEY_MIN_EXCLUSIVE, "-", NULL,
     "eps_V0 = kappa_c3 eps_c0 in r_DV (default 0.1, hard-coded in the public codes)"},
    {"material.mu0", LASR_T_DOUBLE, NULL, 0, 10, 0, "-", NULL,
     "initial friction coefficient mu0 (default: from the set)"},
    {"material.mu_inf", LASR_T_DOUBLE, NULL, 0, 10, 0, "-", NULL,
     "asymptotic friction coefficient mu_inf (default: from the set)"},
    {"material.sigma_N0_MPa", LASR_T_DOUBLE, NULL, 0, 1e5, LASR_KEY_MIN_EXCLUSIVE, "MPa", NULL,
     "transitional normal stress sigma_N0 of the friction law (default: from the set)"},
    {"material.Ed_ratio", LASR_T_DOUBLE, NULL, 0, 100, LASR_KEY_MIN_EXCLUSIVE, "-", NULL,
     "densified normal modulus E_d/E0, used once -sigma_N >= sigma_c0 (default: from the set)"},
    {"material.beta", LASR_T_DOUBLE, NULL, 0, 1, 0, "-", NULL,
     "volumetric-deviatoric coupling beta of eps_DV (default: from the set, 0 in all)"},
    {"material.long_facet_chi", LASR_T_DOUBLE, NULL, 0, 1,
     LASR_KEY_MIN_EXCLUSIVE | LASR_KEY_MAX_EXCLUSIVE, "-", NULL,
     "long-facet guard threshold chi: facets with length >= chi l_t keep G_t by a lower "
     "strength (default 0.99)"},
    {"material.tangent", LASR_T_ENUM, "hybrid", 0, 0, 0, "", "secant|consistent|hybrid",
     "matrix the facet law hands to the Newton driver: secant (symmetric), consistent "
     "(exact derivative of the update, not symmetric on the boundaries) or hybrid (consistent "
     "inside the fracture envelope, where a partly closed crack reloads with E0; secant on the "
     "boundaries: symmetric)"},
    {NULL, 0, NULL, 0, 0, 0, NULL, NULL, NULL},
};

static const struct {
    const char *key;
    size_t off;
} num_fields[] = {
    {"material.E0_MPa", offsetof(lasr_facet_cusatis_params, E0)},
    {"material.alpha", offsetof(lasr_facet_cusatis_params, alpha)},
    {"material.sigma_t_MPa", offsetof(lasr_facet_cusatis_params, sigma_t)},
    {"material.l_t_mm", offsetof(lasr_facet_cusatis_params, l_t)},
    {"material.sigma_s_ratio", offsetof(lasr_facet_cusatis_params, r_st)},
    {"material.n_t", offsetof(lasr_facet_cusatis_params, n_t)},
    {"material.r_s", offsetof(lasr_facet_cusatis_params, r_s)},
    {"material.sigma_c0_MPa", offsetof(lasr_facet_cusatis_params, sigma_c0)},
    {"material.Hc0_ratio", offsetof(lasr_facet_cusatis_params, Hc0_ratio)},
    {"material.Hc1_ratio", offsetof(lasr_facet_cusatis_params, Hc1_ratio)},
    {"material.kappa_c0", offsetof(lasr_facet_cusatis_params, kappa_c0)},
    {"material.kappa_c1", offsetof(lasr_facet_cusatis_params, kappa_c1)},
    {"material.kappa_c2", offsetof(lasr_facet_cusatis_params, kappa_c2)},
    {"material.kappa_c3", offsetof(lasr_facet_cusatis_params, kappa_c3)},
    {"material.mu0", offsetof(lasr_facet_cusatis_params, mu0)},
    {"material.mu_inf", offsetof(lasr_facet_cusatis_params, mu_inf)},
    {"material.sigma_N0_MPa", offsetof(lasr_facet_cusatis_params, sigma_N0)},
    {"material.Ed_ratio", offsetof(lasr_facet_cusatis_params, Ed_ratio)},
    {"material.beta", offsetof(lasr_facet_cusatis_params, beta)},
    {"material.long_facet_chi", offsetof(lasr_facet_cusatis_params, chi_long)},
};
#define N_NUM_FIELDS (sizeof num_fields / sizeof num_fields[0])

int lasr_facet_cusatis_params_init(lasr_facet_cusatis_params *p, const char *set)
{
    *p = sets[0].p;
    if (!set || !set[0])
        return 0;
    for (size_t i = 0; i < N_SETS; i++)
        if (strcmp(sets[i].name, set) == 0) {
            *p = sets[i].p;
            return 0;
        }
    return -1;
}

int lasr_facet_cusatis_set_num(lasr_facet_cusatis_params *p, const char *key, double v)
{
    for (size_t i = 0; i < N_NUM_FIELDS; i++)
        if (strcmp(num_fields[i].key, key) == 0) {
            *(double *)((char *)p + num_fields[i].off) = v;
            return 0;
        }
    return -1;
}

int lasr_facet_cusatis_set_choice(lasr_facet_cusatis_params *p, const char *key, const char *v)
{
    if (strcmp(key, "material.tangent") != 0)
        return -1;
    if (strcmp(v, "secant") == 0)
        p->tangent = LASR_CUSATIS_TANGENT_SECANT;
    else if (strcmp(v, "consistent") == 0)
        p->tangent = LASR_CUSATIS_TANGENT_CONSISTENT;
    else if (strcmp(v, "hybrid") == 0)
        p->tangent = LASR_CUSATIS_TANGENT_HYBRID;
    else
        return -1;
    return 0;
}

int lasr_facet_cusatis_params_from(lasr_facet_cusatis_params *p, const char *set, int n,
                                   const char *const *keys, const double *values, int *bad)
{
    if (lasr_facet_cusatis_params_init(p, set)) {
        if (bad)
            *bad = -1;
        return -1;
    }
    for (int i = 0; i < n; i++)
        if (lasr_facet_cusatis_set_num(p, keys[i], values[i])) {
            if (bad)
                *bad = i;
            return -1;
        }
    return 0;
}

int lasr_facet_cusatis_params_check(const lasr_facet_cusatis_params *p, char *msg, int msg_size)
{
    const char *why = NULL;
    if (!(p->E0 > 0))
        why = "E0 must be > 0";
    else if (!(p->alpha > 0))
        why = "alpha must be > 0 for the Cusatis law (the effective strain divides by it)";
    else if (!(p->sigma_t > 0) || !(p->l_t > 0) || !(p->r_st > 0))
        why = "sigma_t, l_t and sigma_s_ratio must be > 0";
    else if (!(p->n_t >= 0) || !(p->r_s >= 0))
        why = "n_t and r_s must be >= 0";
    else if (!(p->sigma_c0 > 0) || !(p->Hc0_ratio >= 0) || !(p->Hc1_ratio >= 0))
        why = "sigma_c0 must be > 0, Hc0_ratio and Hc1_ratio >= 0";
    else if (!(p->kappa_c0 >= 1) || !(p->kappa_c1 >= 0) || !(p->kappa_c2 >= 0) ||
             !(p->kappa_c3 > 0))
        why = "kappa_c0 must be >= 1, kappa_c1, kappa_c2 >= 0, kappa_c3 > 0";
    else if (!(p->mu0 >= 0) || !(p->mu_inf >= 0) || !(p->sigma_N0 > 0))
        why = "mu0, mu_inf must be >= 0 and sigma_N0 > 0";
    else if (!(p->Ed_ratio > 0) || !(p->beta >= 0 && p->beta <= 1))
        why = "Ed_ratio must be > 0 and beta in [0, 1]";
    else if (!(p->chi_long > 0 && p->chi_long < 1))
        why = "long_facet_chi must be in (0, 1)";
    else if (!(p->tangent == LASR_CUSATIS_TANGENT_SECANT || p->tangent == LASR_CUSATIS_TANGENT_CONSISTENT ||
               p->tangent == LASR_CUSATIS_TANGENT_HYBRID))
        why = "unknown tangent kind";
    if (why && msg && msg_size > 0)
        snprintf(msg, (size_t)msg_size, "facet law cusatis2011: %s", why);
    return why ? -1 : 0;
}

void lasr_facet_cusatis_strength(const lasr_facet_cusatis_params *p, double ell,
                                 double *sigma_t_eff, double *H_t)
{
    const double chi = p->chi_long;
    if (ell >= chi * p->l_t) {
        *H_t = 2.0 * p->E0 * chi / (1.0 - chi);
        *sigma_t_eff = p->sigma_t * sqrt(chi * p->l_t / ell);
    } else {
        *H_t = 2.0 * p->E0 / (p->l_t / ell - 1.0);
        *sigma_t_eff = p->sigma_t;
    }
}

double lasr_facet_cusatis_sigma0(const lasr_facet_cusatis_params *p, double sigma_t, double omega)
{
    const double s = sin(omega), c = cos(omega);
    const double c4 = 4.0 * p->alpha / (p->r_st * p->r_st);
    return 2.0 * sigma_t / (s + sqrt(s * s + c4 * c * c));
}

double lasr_facet_cusatis_Gt(const lasr_facet_cusatis_params *p)
{
    return p->l_t * p->sigma_t * p->sigma_t / (2.0 * p->E0);
}

double lasr_facet_cusatis_crack_opening(const lasr_facet_cusatis_params *p, double eps_N,
                                        double eps_M, double eps_L, double sig_N, double sig_M,
                                        double sig_L, double ell, double w[3])
{
    const double ET = p->alpha * p->E0;
    w[0] = ell * (eps_N - sig_N / p->E0);
    w[1] = ell * (eps_M - sig_M / ET);
    w[2] = ell * (eps_L - sig_L / ET);
    return sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}

void lasr_facet_cusatis_outputs(const lasr_facet_cusatis_params *p, int64_t n,
                                const double *hist, int64_t hs, const double *length,
                                double *w_N, double *w_M, double *w_L, double *w_mag,
                                double *dissipated)
{
    for (int64_t f = 0; f < n; f++) {
        double w[3];
        double m = lasr_facet_cusatis_crack_opening(
            p, hist[LASR_CUSATIS_H_EPS_N * hs + f], hist[LASR_CUSATIS_H_EPS_M * hs + f],
            hist[LASR_CUSATIS_H_EPS_L * hs + f], hist[LASR_CUSATIS_H_SIG_N * hs + f],
            hist[LASR_CUSATIS_H_SIG_M * hs + f], hist[LASR_CUSATIS_H_SIG_L * hs + f], length[f], w);
        if (w_N)
            w_N[f] = w[0];
        if (w_M)
            w_M[f] = w[1];
        if (w_L)
            w_L[f] = w[2];
        if (w_mag)
            w_mag[f] = m;
        if (dissipated)
            dissipated[f] = hist[LASR_CUSATIS_H_DISS * hs + f];
    }
}

/* ---- the kernel ----------------------------------------------------------------------- */

/* Constants of a batch, derived once from the parameters. */
typedef struct {
    double E0, alpha, sqa, G, c4, n_t, Hs_a;
    double sig_c0, eps_c0, eps_c1, eps_V0, Hc0, Hc1, kc1, kc2, beta, Ed;
    double mu0, mu_inf, sN0;
    int consistent, hybrid;
} law_consts;

static void consts_of(const lasr_facet_cusatis_params *p, law_consts *c)
{
    c->E0 = p->E0;
    c->alpha = p->alpha;
    c->sqa = sqrt(p->alpha);
    c->G = p->alpha * p->E0;
    c->c4 = 4.0 * p->alpha / (p->r_st * p->r_st);
    c->n_t = p->n_t;
    c->Hs_a = p->r_s * p->E0 / p->alpha;
    c->sig_c0 = p->sigma_c0;
    c->eps_c0 = p->sigma_c0 / p->E0;
    c->eps_c1 = p->kappa_c0 * c->eps_c0;
    c->eps_V0 = p->kappa_c3 * c->eps_c0;
    c->Hc0 = p->Hc0_ratio * p->E0;
    c->Hc1 = p->Hc1_ratio * p->E0;
    c->kc1 = p->kappa_c1;
    c->kc2 = p->kappa_c2;
    c->beta = p->beta;
    c->Ed = p->Ed_ratio * p->E0;
    c->mu0 = p->mu0;
    c->mu_inf = p->mu_inf;
    c->sN0 = p->sigma_N0;
    c->consistent = p->tangent == LASR_CUSATIS_TANGENT_CONSISTENT;
    c->hybrid = p->tangent == LASR_CUSATIS_TANGENT_HYBRID;
}

/* Fracture branch (ε_N > 0).  ho: committed history; sig[3] and K[9] (row-major N, M, L;
 * NULL = no tangent) out; returns the dissipation per volume of the step. */
static double fracture(const law_consts *c, double st, double Ht, double eN, double eM, double eL,
                       double eT, double eNmax, double eTmax, const double *ho, double *sig,
                       double *K)
{
    const double a = c->alpha, E0 = c->E0;
    double e = sqrt(eN * eN + a * eT * eT); /* > 0 since eN > 0, unless the squares underflow */
    if (e < 1e-150) {
        const double m = fmax(eN, sqrt(a) * eT);
        const double u = eN / m, v = sqrt(a) * eT / m;
        e = m * sqrt(u * u + v * v);
    }
    const double sM_o = ho[LASR_CUSATIS_H_SIG_M], sL_o = ho[LASR_CUSATIS_H_SIG_L];
    const double eN_o = ho[LASR_CUSATIS_H_EPS_N];
    const double eM_o = ho[LASR_CUSATIS_H_EPS_M], eL_o = ho[LASR_CUSATIS_H_EPS_L];
    const double tau2_o = (sM_o * sM_o + sL_o * sL_o) / a;
    const double gam2_o = a * (eM_o * eM_o + eL_o * eL_o);
    double s_ref, e_ref;
    if (eN_o > 0) {
        const double sN_o = ho[LASR_CUSATIS_H_SIG_N];
        s_ref = sqrt(sN_o * sN_o + tau2_o);
        e_ref = sqrt(eN_o * eN_o + gam2_o);
    } else { /* from compression: the closure point (choice 1) */
        s_ref = sqrt(tau2_o);
        e_ref = sqrt(gam2_o);
    }
    const double s_tr = s_ref + E0 * (e - e_ref);
    const double sinw = eN / e, cosw = c->sqa * eT / e;
    const double R = sqrt(sinw * sinw + c->c4 * cosw * cosw);
    const double Dn = sinw + R;
    const double sig0 = 2.0 * st / Dn;
    const double emax = sqrt(eNmax * eNmax + a * eTmax * eTmax);
    const double x = emax - sig0 / E0;
    double sbt = sig0, H0 = 0.0, tw = 1.0, omega = 0.5 * M_PI;
    if (x > 0) {
        omega = atan2(eN, c->sqa * eT);
        tw = omega * (2.0 / M_PI);
        H0 = c->Hs_a + (Ht - c->Hs_a) * pow(tw, c->n_t);
        sbt = sig0 * exp(-H0 * x / sig0);
    }
    double s, diss = 0.0;
    int reg; /* 0 elastic, 1 clamped at zero, 2 on the boundary */
    if (s_tr <= 0) {
        s = 0.0;
        reg = 1;
    } else if (s_tr >= sbt) {
        s = sbt;
        reg = 2;
        diss = 0.5 * (s_ref + s) * ((e - e_ref) - (s - s_ref) / E0);
    } else {
        s = s_tr;
        reg = 0;
    }
    const double r = s / e;
    const double g[3] = {eN, a * eM, a * eL};
    sig[0] = r * g[0];
    sig[1] = r * g[1];
    sig[2] = r * g[2];
    if (!K)
        return diss;
    const double Ad[3] = {1.0, a, a};
    for (int i = 0; i < 9; i++)
        K[i] = 0.0;
    /* hybrid: the consistent tangent inside the envelope, where it is symmetric */
    if (!(c->consistent || (c->hybrid && reg == 0)) || reg == 1) {
        for (int i = 0; i < 3; i++)
            K[4 * i] = r * Ad[i];
        return diss;
    }
    const double gn[3] = {g[0] / e, g[1] / e, g[2] / e}; /* no ε² (underflow of tiny strains) */
    if (reg == 0) {
        /* inside the envelope ds/dε_j = E0 g_j/ε: r A + (E0 − r) ĝĝᵀ, symmetric to the bit */
        const double w = E0 - r;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                K[3 * i + j] = (i == j ? r * Ad[i] : 0.0) + w * (gn[i] * gn[j]);
        return diss;
    }
    /* dσ_i/dε_j = r A_ij − r g_i g_j/ε² + (g_i/ε) ds/dε_j */
    /* on the boundary: ds/dε_j = σ_bt [dlnσ_bt/dω ∂ω/∂ε_j + dlnσ_bt/dε_max ∂ε_max/∂ε_j] */
    const double dR = sinw * cosw * (1.0 - c->c4) / R;
    const double dl0 = -(cosw + dR) / Dn; /* dlnσ0/dω */
    double dlw = dl0, dle = 0.0;
    if (x > 0) {
        double dH0 = 0.0;
        /* dH0/dω ∝ (2ω/π)^(n_t − 1) is unbounded at ω → 0 for n_t < 1: evaluated at
         * ω ≥ 1.6e-12 rad so that the tangent stays finite */
        if (c->n_t != 0.0)
            dH0 = (Ht - c->Hs_a) * c->n_t * (2.0 / M_PI) * pow(fmax(tw, 1e-12), c->n_t - 1.0);
        /* lnσ_bt = lnσ0 − H0 (ε_max − σ0/E0)/σ0 */
        dlw = dl0 - (dH0 * x / sig0 - H0 * dl0 / E0 - H0 * x * dl0 / sig0);
        dle = -H0 / sig0;
    }
    /* ω = atan2(ε_N, √α ε_T): ∂ω/∂ε_N = √α ε_T/ε², ∂ω/∂ε_T = −√α ε_N/ε² */
    const double dwN = (c->sqa * eT / e) / e, dwT = -(c->sqa * eN / e) / e;
    const double deN = (emax > 0 && eN >= ho[LASR_CUSATIS_H_EPS_NMAX]) ? eNmax / emax : 0.0;
    const double deT =
        (emax > 0 && eT > 0 && eT >= ho[LASR_CUSATIS_H_EPS_TMAX]) ? a * eTmax / emax : 0.0;
    const double uM = eT > 0 ? eM / eT : 0.0, uL = eT > 0 ? eL / eT : 0.0;
    const double dsT = s * (dlw * dwT + dle * deT);
    const double ds[3] = {s * (dlw * dwN + dle * deN), dsT * uM, dsT * uL};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            K[3 * i + j] = (i == j ? r * Ad[i] : 0.0) - r * gn[i] * gn[j] + gn[i] * ds[j];
    return diss;
}

/* Compression branch (ε_N ≤ 0): pore collapse on N, friction on M, L. */
static double compression(const law_consts *c, double ss, double eN, double eM, double eL,
                          double eV, const double *ho, double *sig, double *K)
{
    const double E0 = c->E0, G = c->G;
    double sN_r = ho[LASR_CUSATIS_H_SIG_N], eN_r = ho[LASR_CUSATIS_H_EPS_N];
    if (eN_r > 0) { /* from tension: the closure point (choice 1) */
        sN_r = 0.0;
        eN_r = 0.0;
    }
    /* compressive boundary σ_bc(ε_V, ε_D) */
    const double eD = eN - eV, eDV = eV + c->beta * eD;
    const double aD = fabs(eD);
    double rDV, drDV; /* r_DV and dr_DV/dε_N */
    if (eV <= 0) {
        rDV = -aD / (eV - c->eps_V0);
        drDV = -(eD >= 0 ? 1.0 : -1.0) / (eV - c->eps_V0);
    } else {
        rDV = aD / c->eps_V0;
        drDV = (eD >= 0 ? 1.0 : -1.0) / c->eps_V0;
    }
    const double q = 1.0 + c->kc2 * (rDV > c->kc1 ? rDV - c->kc1 : 0.0);
    const double Hc = (c->Hc0 - c->Hc1) / q + c->Hc1;
    const double dHc = rDV > c->kc1 ? -(c->Hc0 - c->Hc1) * c->kc2 / (q * q) * drDV : 0.0;
    const double y = -eDV, dy = -c->beta; /* dy/dε_N */
    double sbc, dsbc; /* σ_bc and dσ_bc/dε_N */
    if (y <= c->eps_c0) {
        sbc = c->sig_c0;
        dsbc = 0.0;
    } else if (y <= c->eps_c1) {
        sbc = c->sig_c0 + (y - c->eps_c0) * Hc;
        dsbc = Hc * dy + (y - c->eps_c0) * dHc;
    } else {
        const double d10 = c->eps_c1 - c->eps_c0;
        const double sc1 = c->sig_c0 + d10 * Hc;
        const double z = (y - c->eps_c1) * Hc / sc1;
        sbc = sc1 * exp(z);
        const double dz_dy = Hc / sc1;
        const double dz_dH = (y - c->eps_c1) / sc1 - (y - c->eps_c1) * Hc * d10 / (sc1 * sc1);
        dsbc = sbc * dz_dy * dy + (d10 * exp(z) + sbc * dz_dH) * dHc;
    }
    const double ENc = (-sN_r < c->sig_c0) ? E0 : c->Ed;
    const double sN_tr = sN_r + ENc * (eN - eN_r);
    double sN, dsN, diss = 0.0;
    if (sN_tr > 0) {
        sN = 0.0;
        dsN = 0.0;
    } else if (sN_tr < -sbc) {
        sN = -sbc;
        dsN = -dsbc;
        diss = 0.5 * (fabs(sN_r) + sbc) * (sN - sN_tr) / ENc;
    } else {
        sN = sN_tr;
        dsN = ENc;
    }
    /* friction with the new σ_N (choice 5) */
    const double sbs = ss - c->mu_inf * sN - (c->mu0 - c->mu_inf) * c->sN0 * expm1(sN / c->sN0);
    const double dsbs = -c->mu_inf - (c->mu0 - c->mu_inf) * exp(sN / c->sN0); /* dσ_bs/dσ_N */
    const double sM_o = ho[LASR_CUSATIS_H_SIG_M], sL_o = ho[LASR_CUSATIS_H_SIG_L];
    const double tM = sM_o + G * (eM - ho[LASR_CUSATIS_H_EPS_M]);
    const double tL = sL_o + G * (eL - ho[LASR_CUSATIS_H_EPS_L]);
    const double t = sqrt(tM * tM + tL * tL);
    double k = 1.0;
    const int slide = t > sbs;
    if (slide) {
        k = sbs / t;
        diss += 0.5 * (sqrt(sM_o * sM_o + sL_o * sL_o) + sbs) * (t - sbs) / G;
    }
    sig[0] = sN;
    sig[1] = k * tM;
    sig[2] = k * tL;
    if (!K)
        return diss;
    for (int i = 0; i < 9; i++)
        K[i] = 0.0;
    if (!c->consistent) {
        K[0] = sN_tr > 0 ? 0.0 : ENc;
        K[4] = K[8] = k * G;
        return diss;
    }
    K[0] = dsN;
    if (!slide) {
        K[4] = K[8] = G;
        return diss;
    }
    /* τ = σ_bs t̂: dτ/dε_T = (σ_bs/|τ_tr|) G (I − t̂t̂ᵀ), dτ/dε_N = t̂ dσ_bs/dσ_N dσ_N/dε_N */
    const double u[2] = {tM / t, tL / t};
    for (int i = 0; i < 2; i++) {
        K[3 * (i + 1)] = u[i] * dsbs * dsN;
        for (int j = 0; j < 2; j++)
            K[3 * (i + 1) + j + 1] = k * G * ((i == j ? 1.0 : 0.0) - u[i] * u[j]);
    }
    return diss;
}

static int cusatis_eval(const void *params, const lasr_facet_batch *b)
{
    const lasr_facet_cusatis_params *p = params;
    if (!b->length || !b->hist_old || !b->hist_new)
        return LASR_ERR_INPUT; /* the law needs ℓ and its history */
    law_consts c;
    consts_of(p, &c);
    const int64_t n = b->n, hs = b->hist_stride, ts = b->tangent_stride;
    for (int64_t f = 0; f < n; f++) {
        const double ell = b->length[f];
        double ho[LASR_CUSATIS_NHIST];
        for (int k = 0; k < LASR_CUSATIS_NHIST; k++)
            ho[k] = b->hist_old[k * hs + f];
        const double eN = b->eps_N[f] - (b->eps0_N ? b->eps0_N[f] : 0.0);
        const double eM = b->eps_M[f], eL = b->eps_L[f];
        const double eV = b->eps_V ? b->eps_V[f] : 0.0;
        if (!(ell > 0))
            return LASR_ERR_INPUT;
        if (!isfinite(eN) || !isfinite(eM) || !isfinite(eL) || !isfinite(eV))
            return LASR_RETRY; /* a diverging Newton iterate: the caller may cut the step */
        const double eT = sqrt(eM * eM + eL * eL);
        const double eNmax = eN > ho[LASR_CUSATIS_H_EPS_NMAX] ? eN : ho[LASR_CUSATIS_H_EPS_NMAX];
        const double eTmax = eT > ho[LASR_CUSATIS_H_EPS_TMAX] ? eT : ho[LASR_CUSATIS_H_EPS_TMAX];
        double st, Ht;
        lasr_facet_cusatis_strength(p, ell, &st, &Ht);
        double sig[3], K[9], *Kp = b->tangent ? K : NULL, diss;
        if (eN > 0)
            diss = fracture(&c, st, Ht, eN, eM, eL, eT, eNmax, eTmax, ho, sig, Kp);
        else
            diss = compression(&c, p->r_st * st, eN, eM, eL, eV, ho, sig, Kp);
        if (!isfinite(sig[0] + sig[1] + sig[2]))
            return LASR_RETRY; /* e.g. the densification exponential overflowed */
        b->sig_N[f] = sig[0];
        b->sig_M[f] = sig[1];
        b->sig_L[f] = sig[2];
        double *hn = b->hist_new;
        hn[LASR_CUSATIS_H_EPS_N * hs + f] = eN;
        hn[LASR_CUSATIS_H_EPS_M * hs + f] = eM;
        hn[LASR_CUSATIS_H_EPS_L * hs + f] = eL;
        hn[LASR_CUSATIS_H_SIG_N * hs + f] = sig[0];
        hn[LASR_CUSATIS_H_SIG_M * hs + f] = sig[1];
        hn[LASR_CUSATIS_H_SIG_L * hs + f] = sig[2];
        hn[LASR_CUSATIS_H_EPS_NMAX * hs + f] = eNmax;
        hn[LASR_CUSATIS_H_EPS_TMAX * hs + f] = eTmax;
        hn[LASR_CUSATIS_H_DISS * hs + f] = ho[LASR_CUSATIS_H_DISS] + ell * diss;
        if (Kp)
            for (int k = 0; k < 9; k++)
                b->tangent[k * ts + f] = K[k];
    }
    return 0;
}

static void cusatis_init_history(const void *params, int64_t n, double *hist, int64_t hs)
{
    (void)params;
    for (int k = 0; k < LASR_CUSATIS_NHIST; k++)
        for (int64_t f = 0; f < n; f++)
            hist[k * hs + f] = 0.0;
}

static void cusatis_moduli(const void *params, double *E_N, double *E_T)
{
    const lasr_facet_cusatis_params *p = params;
    *E_N = p->E0;
    *E_T = p->alpha * p->E0;
}

/* The rule of models/README.md: the named set gives every value, then each key given
 * explicitly (E0 and α of the mechanics table included) overrides it, so that a default
 * of a key table never silently replaces a value of the chosen set. */
static int cusatis_params_from(void *par, const lasr_param_reader *r, const char **key)
{
    lasr_facet_cusatis_params *p = par;
    if (lasr_facet_cusatis_params_init(p, r->text(r->src, "material.parameter_set")) != 0) {
        *key = "material.parameter_set";
        return 1;
    }
    static const char *const shared[] = {"material.E0_MPa", "material.alpha"};
    for (int k = 0; k < 2; k++)
        if (r->is_set(r->src, shared[k]))
            lasr_facet_cusatis_set_num(p, shared[k], r->num(r->src, shared[k]));
    for (const lasr_key_def *k = lasr_keys_facet_cusatis2011; k->key; k++) {
        if (!r->is_set(r->src, k->key) || strcmp(k->key, "material.parameter_set") == 0)
            continue;
        int bad = k->type == LASR_T_DOUBLE ? lasr_facet_cusatis_set_num(p, k->key, r->num(r->src, k->key))
                                           : lasr_facet_cusatis_set_choice(p, k->key, r->text(r->src, k->key));
        if (bad)
            return -1;
    }
    return 0;
}

static int cusatis_check(const void *par, const char **key, char *msg, size_t len)
{
    if (lasr_facet_cusatis_params_check(par, msg, (int)len) == 0)
        return 0;
    *key = "material.parameter_set";
    return 1;
}

static void cusatis_crack_opening(const void *par, int64_t n, const double *eps_N, const double *eps_M,
                                  const double *eps_L, const double *sig_N, const double *sig_M,
                                  const double *sig_L, const double *length, double *w_N, double *w_M,
                                  double *w_L, double *w_mag)
{
    for (int64_t f = 0; f < n; f++) {
        double w[3];
        w_mag[f] = lasr_facet_cusatis_crack_opening(par, eps_N[f], eps_M[f], eps_L[f], sig_N[f], sig_M[f],
                                                    sig_L[f], length[f], w);
        if (w_N)
            w_N[f] = w[0];
        if (w_M)
            w_M[f] = w[1];
        if (w_L)
            w_L[f] = w[2];
    }
}

static void cusatis_history_outputs(const void *par, int64_t n, const double *hist, int64_t hs,
                                    const double *length, double *w_N, double *w_M, double *w_L,
                                    double *w_mag, double *dissipated)
{
    lasr_facet_cusatis_outputs(par, n, hist, hs, length, w_N, w_M, w_L, w_mag, dissipated);
}

const lasr_facet_law_ops lasr_facet_law_cusatis2011 = {
    .name = "cusatis2011",
    .doc = "LDPM facets of Cusatis, Pelessone & Mencarelli 2011: tension-shear fracture, pore "
           "collapse and densification, friction",
    .n_hist = LASR_CUSATIS_NHIST,
    .keys = lasr_keys_facet_cusatis2011,
    .params_size = sizeof(lasr_facet_cusatis_params),
    .params_from = cusatis_params_from,
    .check = cusatis_check,
    .eval = cusatis_eval,
    .init_history = cusatis_init_history,
    .elastic_moduli = cusatis_moduli,
    .crack_opening = cusatis_crack_opening,
    .history_outputs = cusatis_history_outputs,
};
