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

#endif
