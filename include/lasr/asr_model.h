/* asr_model.h — the ops table of an ASR kinetics model (asr.md §1–4).
 *
 * A kinetics model owns a small state vector per aggregate (n_state doubles, stored
 * aggregate after aggregate: y[i*n_state + k]) and gives CVODE its batched right-hand
 * side and the analytic n_state × n_state Jacobian block of every aggregate (the
 * Jacobian of the whole system is block diagonal: aggregates are independent given
 * the environment).  Kernels are pure: they take arrays, allocate nothing, print
 * nothing.  Per-aggregate constants (functions of the diameter only) are computed
 * once by `prepare` into n_aux doubles per aggregate.
 */
#ifndef LASR_ASR_MODEL_H
#define LASR_ASR_MODEL_H

#include <stdint.h>

/* Environment at one instant, shared by all aggregates. */
typedef struct lasr_asr_env {
    double T_K; /* temperature, K */
    double h;   /* relative humidity, 0..1 */
} lasr_asr_env;

typedef struct lasr_asr_ops {
    const char *name;
    int n_aux; /* constants per aggregate */
    /* States per aggregate for these parameters (1 or 2). */
    int (*n_state)(const void *par);
    /* aux[i*n_aux + ...] from the diameters D[i] (mm). */
    void (*prepare)(const void *par, int64_t n, const double *D, double *aux);
    /* Initial state y(0). */
    void (*initial)(const void *par, int64_t n, const double *aux, double *y);
    /* Absolute tolerance per state, from the scalar `atol` on the normalised states. */
    void (*abstol)(const void *par, double atol, int64_t n, const double *aux, double *atolv);
    /* ydot = f(t, y) at the environment env. */
    void (*rhs)(const void *par, const lasr_asr_env *env, int64_t n, const double *aux,
                const double *y, double *ydot);
    /* Jacobian blocks, row-major n_state × n_state per aggregate: blk[i*b*b + r*b + c]. */
    void (*jac)(const void *par, const lasr_asr_env *env, int64_t n, const double *aux,
                const double *y, double *blk);
    /* Observables per aggregate (any output may be NULL): reaction degree 1 − ζ³,
     * imbibed water M_i (kg), diameter increase ΔD (mm). */
    void (*observe)(const void *par, const lasr_asr_env *env, int64_t n, const double *D,
                    const double *aux, const double *y, double *alpha, double *M_kg,
                    double *dD_mm);
} lasr_asr_ops;

#endif
