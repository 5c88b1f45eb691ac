/* linsolve_impl.h — internal backend interface of the linear-solver layer.
 *
 * Each backend (klu.c, cholmod.c) fills one ops table; linsolve.c dispatches through
 * it and owns everything backend-independent: timing, statistics, the rcond test,
 * the backward-error check after a solve and the condition estimate.  Only the
 * backend files include SuiteSparse headers and translate library status codes.
 */
#ifndef LASR_LINSOLVE_IMPL_H
#define LASR_LINSOLVE_IMPL_H

#include "lasr/linsolve.h"

/* What a numeric factorization reports back to the dispatcher. */
typedef struct lasr_linsolve_factor_info {
    double rcond;      /* crude reciprocal condition: min/max pivot magnitude */
    double factor_nnz; /* non-zeros of the factor(s) */
    double mem_peak;   /* bytes, the library's own peak-memory counter */
} lasr_linsolve_factor_info;

typedef struct lasr_linsolve_ops {
    const char *name;
    int (*create)(lasr_ctx *ctx, lasr_linsolve_ordering ordering, void **state);
    void (*destroy)(void **state);
    /* Symbolic analysis of the pattern of A (values are not read). */
    int (*analyze)(lasr_ctx *ctx, void *state, const lasr_csc *A);
    /* Numeric factorization; `refactor` = a previous factorization of this pattern
     * exists and may be reused.  Returns LASR_ERR_NUMERIC for a zero pivot or a
     * matrix that is not positive definite (CHOLMOD); the rcond test is done by the
     * dispatcher. */
    int (*factor)(lasr_ctx *ctx, void *state, const lasr_csc *A, int refactor,
                  lasr_linsolve_factor_info *info);
    /* x = A⁻¹ b (transpose = 0) or A⁻ᵀ b (transpose = 1); b and x may alias. */
    int (*solve)(lasr_ctx *ctx, void *state, int transpose, const double *b, double *x);
} lasr_linsolve_ops;

extern const lasr_linsolve_ops lasr_linsolve_klu_ops;
extern const lasr_linsolve_ops lasr_linsolve_cholmod_ops;

/* The AUTO rule (auto.c): the backend for a matrix of order n whose pattern is
 * structurally symmetric or not. */
lasr_linsolve_kind lasr_linsolve_auto_pick(int64_t n, int structurally_symmetric);

#endif
