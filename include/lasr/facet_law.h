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
 * Sign convention: positive σ_N is tension.  Units: strains dimensionless, MPa.
 */
#ifndef LASR_FACET_LAW_H
#define LASR_FACET_LAW_H

#include <stdint.h>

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
    const char *name; /* "elastic", "cusatis2011" */
    int n_hist;       /* history doubles per facet; 0 = history-free */
    /* Tractions (and the tangent if b->tangent) of the batch.  Returns 0, or > 0 if the
     * state is inadmissible for this increment (the caller may cut the step). */
    int (*eval)(const void *params, const lasr_facet_batch *b);
    /* Initial (virgin) history of n facets; NULL when n_hist = 0. */
    void (*init_history)(const void *params, int64_t n, double *hist, int64_t hist_stride);
    /* Elastic moduli: normal E_N and shear E_T = α E0 (the initial stiffness used by the
     * modified Newton method). */
    void (*elastic_moduli)(const void *params, double *E_N, double *E_T);
} lasr_facet_law_ops;

/* A law with its parameters (borrowed). */
typedef struct lasr_facet_law {
    const lasr_facet_law_ops *ops;
    const void *params;
} lasr_facet_law;

#endif
