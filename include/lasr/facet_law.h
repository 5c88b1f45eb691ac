/* facet_law.h — the facet constitutive law behind an ops table (ldpm.md §4–5).
 *
 * A facet law maps the facet strains (ε_N, ε_M, ε_L) and the imposed normal eigenstrain
 * ε⁰_N to the tractions (σ_N, σ_M, σ_L) and, on request, the 3×3 tangent dσ/dε.  It is
 * a pure, batched kernel: it works on struct-of-arrays over a batch of facets, allocates
 * nothing, prints nothing, and reports through its return status only.
 *
 * History (path-dependent laws such as Cusatis 2011): `n_hist` doubles per facet, stored
 * component-major with a stride, hist[k*hist_stride + f].  The law reads the last
 * converged (committed) state `hist_old` and writes the trial state `hist_new`; the Newton
 * driver evaluates every iteration from hist_old and copies hist_new to hist_old when the
 * step is accepted.  A law with n_hist = 0 (elastic) gets NULL for both and its caller
 * allocates no history at all.
 *
 * The table also carries the law's parameter life cycle (its keys, the size of its
 * parameter struct, filling and checking it) and the crack openings callers report.  A new
 * law is one file in models/ plus one line in models/registry.c; scenes pick it by
 * `material.law: NAME`.
 *
 * Sign convention: positive σ_N is tension.  Units: strains dimensionless, MPa, mm.
 */
#ifndef LASR_FACET_LAW_H
#define LASR_FACET_LAW_H

#include <stddef.h>
#include <stdint.h>

#include "lasr/schema.h"

/* One batch of n facets.  Inputs are borrowed, outputs are written for all n facets. */
typedef struct lasr_facet_batch {
    int64_t n;
    const double *eps_N, *eps_M, *eps_L; /* [n] total facet strains */
    const double *eps0_N;                /* [n] imposed normal eigenstrain, or NULL (= 0) */
    const double *length;                /* [n] ℓ, mm (size effect of softening laws); may be NULL for elastic */
    const double *eps_V;                 /* [n] tet volumetric strain (pore collapse), or NULL */
    double *sig_N, *sig_M, *sig_L;       /* [n] tractions out, MPa */
    double *tangent;                     /* [9*tangent_stride] dσ/dε out, or NULL:
                                            component (a,b) of facet f at
                                            tangent[(3a+b)*tangent_stride + f], a,b ∈ {N,M,L} */
    int64_t tangent_stride;              /* ≥ n */
    const double *hist_old;              /* [n_hist*hist_stride] committed history, or NULL */
    double *hist_new;                    /* [n_hist*hist_stride] trial history out, or NULL */
    int64_t hist_stride;                 /* ≥ n */
} lasr_facet_batch;

typedef struct lasr_facet_law_ops {
    const char *name; /* "elastic", "cusatis2011": the value of material.law */
    const char *doc;  /* one line for `lasr describe` */
    int n_hist;       /* history doubles per facet; 0 = history-free */

    /* ---- parameters ---- */
    /* The law's own keys, or NULL when its parameters are the mechanics table's shared
     * material.E0_MPa and material.alpha only. */
    const lasr_key_def *keys;
    size_t params_size; /* bytes of the parameter struct */
    /* Fill par from the keys (material.E0_MPa and material.alpha included).  Returns 0,
     * 1 with *key the key to blame (a value the law cannot take, e.g. an unknown named
     * set), or −1 if a key of the table is not mapped (a bug). */
    int (*params_from)(void *par, const lasr_param_reader *r, const char **key);
    /* Cross-parameter checks: 0, or 1 with *key the key to blame and msg the reason. */
    int (*check)(const void *par, const char **key, char *msg, size_t len);

    /* Tractions (and the tangent if b->tangent) of the batch.  Returns 0, or > 0 if the
     * state is inadmissible for this increment (the caller may cut the step). */
    int (*eval)(const void *params, const lasr_facet_batch *b);
    /* Initial (virgin) history of n facets; NULL when n_hist = 0. */
    void (*init_history)(const void *params, int64_t n, double *hist, int64_t hist_stride);
    /* Elastic moduli: normal E_N and shear E_T = α E0 (the initial stiffness used by the
     * modified Newton method). */
    void (*elastic_moduli)(const void *params, double *E_N, double *E_T);

    /* ---- outputs (NULL for a law that does not crack) ---- */
    /* Crack openings w (mm) of n facets from their mechanical strains (ε_N − ε⁰_N, ε_M,
     * ε_L), tractions and lengths: components (may be NULL) and magnitude.  w_N < 0 is
     * compaction, not opening. */
    void (*crack_opening)(const void *params, int64_t n, const double *eps_N, const double *eps_M,
                          const double *eps_L, const double *sig_N, const double *sig_M,
                          const double *sig_L, const double *length, double *w_N, double *w_M,
                          double *w_L, double *w_mag);
    /* The same from a committed history block, plus the dissipated energy per facet area
     * (N/mm); every output may be NULL. */
    void (*history_outputs)(const void *params, int64_t n, const double *hist, int64_t hist_stride,
                            const double *length, double *w_N, double *w_M, double *w_L,
                            double *w_mag, double *dissipated);
} lasr_facet_law_ops;

/* A law with its parameters (borrowed). */
typedef struct lasr_facet_law {
    const lasr_facet_law_ops *ops;
    const void *params;
} lasr_facet_law;

#endif
