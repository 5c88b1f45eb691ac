/* linsolve.h — one interface to the sparse direct solvers of the mechanics.
 *
 * Matrices are compressed-column (CSC), 0-based, int64_t indices (SuiteSparse_long,
 * the index type of Debian's SUNDIALS build), square n×n.  The symmetric positive
 * (semi)definite stiffness is passed with BOTH triangles stored; a backend that needs
 * only one (CHOLMOD) takes what it needs.
 * Life cycle per mesh: create → analyze(pattern) once → factor(values) → solve …;
 * refactor(values) with the same pattern reuses the symbolic analysis.
 * Every call checks the library status; a singular or ill-conditioned matrix returns
 * LASR_ERR_NUMERIC with the estimated rcond in the message.
 */
#ifndef LASR_LINSOLVE_H
#define LASR_LINSOLVE_H

#include <stdint.h>
#include "lasr/context.h"

typedef struct lasr_csc {
    int64_t n;       /* rows = columns */
    int64_t *colptr; /* [n+1] */
    int64_t *rowind; /* [nnz] sorted within each column */
    double *val;     /* [nnz] */
} lasr_csc;

typedef enum { LASR_LINSOLVE_KLU = 0, LASR_LINSOLVE_CHOLMOD = 1, LASR_LINSOLVE_AUTO = 2 } lasr_linsolve_kind;

typedef struct lasr_linsolve lasr_linsolve;

/* Statistics accumulated over the solver's life (summary.json "stats"). */
typedef struct lasr_linsolve_stats {
    int64_t analyses, factorizations, solves;
    double t_analyze, t_factor, t_solve; /* seconds */
    double rcond_last;                  /* last reciprocal condition estimate */
    double factor_nnz;                  /* non-zeros of the factor(s) */
    /* Additions (issue 3): */
    int64_t refactorizations;           /* factorizations that reused a previous one */
    double backward_error_last;         /* ‖Ax−b‖∞ / (‖A‖∞‖x‖∞ + ‖b‖∞) of the last checked solve */
    double residual_last;               /* ‖Ax−b‖₂ / ‖b‖₂ of the last checked solve */
    double mem_peak;                    /* bytes, peak of the library's own memory counter */
} lasr_linsolve_stats;

/* kind AUTO picks a backend by the documented rule (see linsolve/auto.c). */
int lasr_linsolve_create(lasr_ctx *ctx, lasr_linsolve_kind kind, lasr_linsolve **out);
void lasr_linsolve_destroy(lasr_linsolve **ls);
/* Name of the backend actually used: "klu" or "cholmod". */
const char *lasr_linsolve_name(const lasr_linsolve *ls);
int lasr_linsolve_analyze(lasr_ctx *ctx, lasr_linsolve *ls, const lasr_csc *A);
/* Numeric factorization (the first one, or a refactor with the same pattern). */
int lasr_linsolve_factor(lasr_ctx *ctx, lasr_linsolve *ls, const lasr_csc *A);
/* Solve A x = b with the kept factorization; b and x may alias. */
int lasr_linsolve_solve(lasr_ctx *ctx, lasr_linsolve *ls, const double *b, double *x);
const lasr_linsolve_stats *lasr_linsolve_get_stats(const lasr_linsolve *ls);
/* Parse "klu" | "cholmod" | "auto"; -1 if unknown. */
int lasr_linsolve_kind_parse(const char *name);

/* ---- Additions (issue 3) ---------------------------------------------------------
 * Fill-reducing ordering, set before analyze.  DEFAULT = METIS for both backends
 * (measured: less fill and faster factorization than AMD on LDPM-like matrices, see
 * BENCHMARKS.md); AMD is the alternative.  COLAMD is never used (nonsymmetric
 * ordering on a symmetric matrix). */
typedef enum {
    LASR_LINSOLVE_ORDER_DEFAULT = 0,
    LASR_LINSOLVE_ORDER_AMD = 1,
    LASR_LINSOLVE_ORDER_METIS = 2
} lasr_linsolve_ordering;
int lasr_linsolve_set_ordering(lasr_ctx *ctx, lasr_linsolve *ls, lasr_linsolve_ordering ord);
/* A factorization whose pivot ratio (min/max |pivot|, the backend's crude rcond) is
 * below rcond_min is rejected with LASR_ERR_NUMERIC.  Default 1e-12. */
void lasr_linsolve_set_rcond_min(lasr_linsolve *ls, double rcond_min);
/* After every solve the normwise backward error ‖Ax−b‖∞/(‖A‖∞‖x‖∞+‖b‖∞) is computed
 * against the factored matrix (a copy of A is kept for that, nnz doubles + indices) and
 * a value above `tol` returns LASR_ERR_NUMERIC; x is also checked to be finite.
 * Default tol 1e-9.  tol <= 0 switches the residual check (and the copy) off; the
 * finiteness check stays.  Call before analyze: the copy is made by analyze, so
 * switching the check back on after it takes effect at the next analyze. */
void lasr_linsolve_set_check(lasr_linsolve *ls, double tol);
/* With the check on: compute the backward error at the first solve after each
 * factorization and then at every `every`-th (0: the first only).  Default 1 (every
 * solve).  For a factorization reused thousands of times (the pseudo-dynamic path), the
 * first solve shows it backward stable and the check's product with A would cost as
 * much as half a solve each time. */
void lasr_linsolve_set_check_every(lasr_linsolve *ls, int every);
/* Estimate of the 1-norm condition number ‖A‖₁‖A⁻¹‖₁ of the factored matrix
 * (Hager–Higham estimator: a few solves; a lower bound, usually within a factor 3).
 * Needs the residual check on (it uses the kept copy of A). */
int lasr_linsolve_condest(lasr_ctx *ctx, lasr_linsolve *ls, double *cond1);
/* Normwise backward error and relative 2-norm residual of x for A x = b (A with both
 * triangles stored).  Either output pointer may be NULL.  b = 0 and x = 0 gives 0. */
void lasr_csc_residual(const lasr_csc *A, const double *x, const double *b,
                       double *backward_error, double *rel_residual);
/* y = A x. */
void lasr_csc_matvec(const lasr_csc *A, const double *x, double *y);

#endif
