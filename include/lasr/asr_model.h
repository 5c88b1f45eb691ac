/* asr_model.h — the ops table of an ASR kinetics model (asr.md §1–4).
 *
 * A kinetics model owns a small state vector per aggregate (n_state doubles, 1 ≤ n_state ≤
 * LASR_ASR_MAX_STATE, stored aggregate after aggregate: y[i*n_state + k]) and gives CVODE
 * its batched right-hand side and the analytic n_state × n_state Jacobian block of every
 * aggregate (the Jacobian of the whole system is block diagonal: aggregates are
 * independent given the environment).  Kernels are pure: they take arrays, allocate
 * nothing, print nothing.  Per-aggregate constants (functions of the diameter only) are
 * computed once by `prepare` into n_aux doubles per aggregate.
 *
 * The table also carries the model's parameter life cycle (its scenario keys, the size of
 * its parameter struct, filling and checking it) and what the coupling needs from it:
 * the observables and the facet eigenstrain rule.  A new model is one file in models/
 * plus one line in models/registry.c; scenes pick it by `asr.model: NAME`.
 */
#ifndef LASR_ASR_MODEL_H
#define LASR_ASR_MODEL_H

#include <stddef.h>
#include <stdint.h>

#include "lasr/schema.h"

/* Largest number of states per aggregate the chemistry's block solver handles. */
#define LASR_ASR_MAX_STATE 4

/* Observables a model computes beyond the reaction degree and ΔD (bit flags). */
#define LASR_ASR_OBS_WATER 0x1u /* imbibed water M_i */
#define LASR_ASR_OBS_GEL 0x2u   /* gel mass M_g */

/* Environment at one instant, shared by all aggregates. */
typedef struct lasr_asr_env {
    double T_K; /* temperature, K */
    double h;   /* relative humidity, 0..1 */
} lasr_asr_env;

typedef struct lasr_asr_ops {
    const char *name; /* the value of asr.model */
    const char *doc;  /* one line for `lasr describe` */

    /* ---- parameters ---- */
    const lasr_key_def *keys; /* this model's scenario keys (NULL-key terminated) */
    size_t params_size;       /* bytes of the parameter struct */
    /* Fill par (params_size bytes) from the model's keys and the shared key
     * asr.alkali_kg_m3.  Returns 0, or −1 if a key of the table is not mapped (a bug). */
    int (*params_from)(void *par, const lasr_param_reader *r);
    /* Cross-parameter checks: 0, or 1 with *key the key to blame and msg the reason. */
    int (*check)(const void *par, const char **key, char *msg, size_t len);

    /* ---- kinetics ---- */
    int n_aux; /* constants per aggregate */
    /* States per aggregate for these parameters (1 … LASR_ASR_MAX_STATE). */
    int (*n_state)(const void *par);
    /* aux[i*n_aux + ...] from the diameters D[i] (mm). */
    void (*prepare)(const void *par, int64_t n, const double *D, double *aux);
    /* Initial state y(0). */
    void (*initial)(const void *par, int64_t n, const double *aux, double *y);
    /* Absolute tolerance per state, from the scalar `atol` on the normalised states. */
    void (*abstol)(const void *par, double atol, int64_t n, const double *aux, double *atolv);
    /* ydot = f(t, y) at the environment env.  Returns 0, > 0 if the state is outside the
     * model's domain (CVODE retries with a smaller step), < 0 on an unrecoverable failure. */
    int (*rhs)(const void *par, const lasr_asr_env *env, int64_t n, const double *aux,
               const double *y, double *ydot);
    /* Jacobian blocks, row-major n_state × n_state per aggregate: blk[i*b*b + r*b + c].
     * Returns as rhs. */
    int (*jac)(const void *par, const lasr_asr_env *env, int64_t n, const double *aux,
               const double *y, double *blk);

    /* ---- observables and coupling ---- */
    unsigned observables; /* LASR_ASR_OBS_* this model computes */
    /* Per aggregate (any output may be NULL): reaction degree α ∈ [0, 1], imbibed water
     * M_i (kg), diameter increase ΔD (mm), gel mass M_g (kg).  Outputs the model does not
     * compute (observables) are written as 0. */
    void (*observe)(const void *par, const lasr_asr_env *env, int64_t n, const double *D,
                    const double *aux, const double *y, double *alpha, double *M_kg,
                    double *dD_mm, double *gel_kg);
    /* Normal eigenstrain of a facet of length ℓ (mm) between aggregates i and j of
     * diameters D (mm) that have grown by ΔD (mm). */
    double (*facet_eigenstrain)(const void *par, double D_i, double dD_i, double D_j, double dD_j,
                                double ell);
} lasr_asr_ops;

#endif
