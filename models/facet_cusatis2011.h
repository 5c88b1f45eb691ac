/* facet_cusatis2011.h — the inelastic LDPM facet law of Cusatis, Pelessone & Mencarelli
 * (2011, Part I) in the form of today's public codes (ldpm.md §5, reference/ldpm.md §6):
 * tension–shear fracture with the l_t-regularized exponential boundary and the long-facet
 * guard, pore collapse and densification driven by the tet volumetric strain, friction.
 * Equations, history layout and every choice where the public codes differ: the banner of
 * facet_cusatis2011.c and models/README.md.
 *
 * History: LASR_CUSATIS_NHIST doubles per facet, component k of facet f at
 * hist[k*hist_stride + f] (facet_law.h), the indices below.  Strains stored are the
 * mechanical strains ε − ε⁰ (ε⁰ on N only).  The virgin history is all zeros.
 *
 * Tangent (batch->tangent): the kind is chosen by params->tangent:
 *   SECANT      symmetric and positive semi-definite: (σ_eff/ε_eff)·diag(1, α, α) in tension,
 *               diag(E_Nc, G_s, G_s) in compression with E_Nc the normal unloading
 *               modulus (0 where σ_N is clamped at 0) and G_s = αE0 (elastic shear) or
 *               αE0·σ_bs/|τ_trial| (on the friction boundary).  Exact in the virgin
 *               elastic range.
 *   CONSISTENT  the derivative of the discrete update with respect to the facet strains at
 *               fixed committed history (exact where the update is smooth).  NOT symmetric
 *               on the fracture boundary (dσ_bt/dω, dσ_bt/dε_max) and on the friction
 *               boundary (dτ/dε_N); symmetric in the elastic ranges.  The dependence of
 *               the compressive boundary on the tet volumetric strain ε_V is not part of
 *               the 3×3 (ε_V is not a facet strain).
 *   HYBRID      CONSISTENT where that is symmetric and positive semi-definite (the elastic
 *               unloading–reloading range of the fracture branch under the envelope:
 *               r·diag(1, α, α) + (E0 − r)·ĝĝᵀ, r = σ_eff/ε_eff, ĝ = (ε_N, αε_M, αε_L)/ε_eff),
 *               SECANT elsewhere (on the boundaries, clamped at zero, in compression).  A
 *               partly closed crack reloads with E0 along ε_eff, which the secant
 *               r ≪ E0 underestimates by the ratio of its strain to its stress.
 */
#ifndef LASR_FACET_CUSATIS2011_H
#define LASR_FACET_CUSATIS2011_H

#include "lasr/facet_law.h"
#include "lasr/schema.h"

#include <stdint.h>

/* History layout (indices into the per-facet block). */
enum {
    LASR_CUSATIS_H_EPS_N = 0,  /* committed mechanical strain ε_N − ε⁰_N */
    LASR_CUSATIS_H_EPS_M = 1,  /* committed ε_M */
    LASR_CUSATIS_H_EPS_L = 2,  /* committed ε_L */
    LASR_CUSATIS_H_SIG_N = 3,  /* committed σ_N, MPa */
    LASR_CUSATIS_H_SIG_M = 4,  /* committed σ_M, MPa */
    LASR_CUSATIS_H_SIG_L = 5,  /* committed σ_L, MPa */
    LASR_CUSATIS_H_EPS_NMAX = 6, /* max over time of ε_N − ε⁰_N (starts at 0) */
    LASR_CUSATIS_H_EPS_TMAX = 7, /* max over time of ε_T = √(ε_M² + ε_L²) (starts at 0) */
    LASR_CUSATIS_H_DISS = 8,   /* dissipated energy per facet area, N/mm (= MPa·mm) */
    LASR_CUSATIS_NHIST = 9
};

typedef enum {
    LASR_CUSATIS_TANGENT_SECANT = 0,
    LASR_CUSATIS_TANGENT_CONSISTENT = 1,
    LASR_CUSATIS_TANGENT_HYBRID = 2
} lasr_facet_cusatis_tangent;

typedef struct lasr_facet_cusatis_params {
    double E0;        /* normal modulus, MPa (> 0) */
    double alpha;     /* shear–normal coupling (> 0 for this law) */
    double sigma_t;   /* tensile strength σ_t, MPa */
    double l_t;       /* tensile characteristic length, mm: G_t = l_t σ_t²/(2E0) */
    double r_st;      /* σ_s/σ_t */
    double n_t;       /* softening exponent of H0(ω) */
    double r_s;       /* shear softening ratio H_s = r_s E0 (0 in every public set) */
    double sigma_c0;  /* compressive yield stress, MPa */
    double Hc0_ratio; /* H_c0/E0 */
    double Hc1_ratio; /* H_c1/E0 */
    double kappa_c0;  /* ε_c1/ε_c0 */
    double kappa_c1;  /* deviatoric threshold of r_DV */
    double kappa_c2;  /* deviatoric damage of H_c */
    double kappa_c3;  /* ε_V0 = κ_c3 ε_c0 (0.1 in every public code) */
    double mu0, mu_inf; /* initial and asymptotic friction */
    double sigma_N0;  /* transitional normal stress of friction, MPa */
    double Ed_ratio;  /* E_d/E0, normal modulus once −σ_N,old ≥ σ_c0 (densified) */
    double beta;      /* volumetric–deviatoric coupling of ε_DV */
    double chi_long;  /* long-facet threshold χ: the guard acts for ℓ ≥ χ l_t (0.99) */
    lasr_facet_cusatis_tangent tangent;
} lasr_facet_cusatis_params;

/* Names of the parameter sets, "|"-separated (the ENUM choices of material.parameter_set). */
#define LASR_CUSATIS_SETS "part2|part2_sec4|part2_sec51|benchmark"

/* Fill *p with the named set (NULL or "" = "part2"); -1 if the name is unknown (p is then
 * filled with "part2"). */
int lasr_facet_cusatis_params_init(lasr_facet_cusatis_params *p, const char *set);
/* Set one parameter by its scenario key, value in the key's unit ("material.E0_MPa" and
 * "material.alpha" included).  -1 if the key is not a numeric parameter of this law. */
int lasr_facet_cusatis_set_num(lasr_facet_cusatis_params *p, const char *key, double v);
/* ENUM keys: "material.tangent" = secant|consistent|hybrid.  -1 if unknown key or value. */
int lasr_facet_cusatis_set_choice(lasr_facet_cusatis_params *p, const char *key, const char *v);
/* The set gives every value, then the n explicit (key, value) overrides apply in order —
 * the rule the scenario layer follows: a key given in the scenario overrides its set.
 * Returns 0, or -1 for an unknown set or key (first offending index in *bad if bad). */
int lasr_facet_cusatis_params_from(lasr_facet_cusatis_params *p, const char *set, int n,
                                   const char *const *keys, const double *values, int *bad);
/* Consistency of a parameter struct (positive moduli and strengths, α > 0, κ_c0 ≥ 1,
 * 0 < χ < 1 ...); 0 if usable, else -1 and a message in msg (may be NULL). */
int lasr_facet_cusatis_params_check(const lasr_facet_cusatis_params *p, char *msg, int msg_size);

/* Per-facet tensile strength σ_t' and softening modulus H_t for facet length ℓ:
 * H_t = 2E0/(l_t/ℓ − 1) for ℓ < χ l_t; the long-facet guard for ℓ ≥ χ l_t gives
 * H_t = 2E0 χ/(1 − χ) and σ_t' = σ_t √(χ l_t/ℓ), so that ℓσ_t'²(1/(2E0) + 1/H_t) = l_t σ_t²/(2E0). */
void lasr_facet_cusatis_strength(const lasr_facet_cusatis_params *p, double ell,
                                 double *sigma_t_eff, double *H_t);
/* Peak effective stress σ0(ω) = 2σ_t/[sin ω + √(sin²ω + 4α cos²ω / r_st²)]. */
double lasr_facet_cusatis_sigma0(const lasr_facet_cusatis_params *p, double sigma_t, double omega);
/* Facet fracture energy per area G_t = l_t σ_t²/(2E0), N/mm. */
double lasr_facet_cusatis_Gt(const lasr_facet_cusatis_params *p);

/* Crack opening w = ℓ(ε_N − σ_N/E0, ε_M − σ_M/(αE0), ε_L − σ_L/(αE0)) (mechanical strains
 * ε − ε⁰) into w[3], returns |w| (mm).  In compression w_N ≤ 0 is compaction, not opening. */
double lasr_facet_cusatis_crack_opening(const lasr_facet_cusatis_params *p, double eps_N,
                                        double eps_M, double eps_L, double sig_N, double sig_M,
                                        double sig_L, double ell, double w[3]);
/* The same from a committed history block of n facets, plus the dissipated energy per
 * area (N/mm); every output array may be NULL. */
void lasr_facet_cusatis_outputs(const lasr_facet_cusatis_params *p, int64_t n,
                                const double *hist, int64_t hist_stride, const double *length,
                                double *w_N, double *w_M, double *w_L, double *w_mag,
                                double *dissipated);

extern const lasr_facet_law_ops lasr_facet_law_cusatis2011;
extern const lasr_key_def lasr_keys_facet_cusatis2011[];

#endif
