/* cholmod.c — CHOLMOD backend of the linear-solver layer (SuiteSparse CHOLMOD 3.0).
 *
 * Supernodal Cholesky A = L Lᵀ (Chen, Davis, Hager & Rajamanickam 2008) with dense
 * BLAS-3 kernels on the supernodes (OpenBLAS; toolchain.md: the reference BLAS is much
 * slower).  cholmod_l_* = 64-bit indices, the caller's CSC
 * arrays are wrapped, not copied: the both-triangles matrix is viewed with
 * stype = −1, so CHOLMOD reads its lower triangle only and ignores the rest.
 * Life cycle: cholmod_l_analyze once per pattern (ordering + supernodal symbolic
 * factor), cholmod_l_factorize for every (re)factorization — it reuses the symbolic
 * factor — and cholmod_l_solve2 with workspace kept across solves.
 *
 * Ordering: METIS nested dissection (nmethods = 1, CHOLMOD_METIS; Debian's CHOLMOD
 * links METIS 5.1) by default, or AMD.
 *
 * Status mapping (only here): CHOLMOD_NOT_POSDEF is a POSITIVE status (warning) with
 * L->minor < n: "not positive definite at column k" → LASR_ERR_NUMERIC (a singular
 * PSD stiffness normally ends here or in the rcond test);
 * CHOLMOD_OUT_OF_MEMORY → LASR_ERR_NOMEM; everything else → LASR_ERR_INTERNAL.
 * rcond = cholmod_l_rcond = (min L_jj / max L_jj)², the pivot ratio of the
 * equivalent LDLᵀ, the same measure as KLU's min|U_kk|/max|U_kk| for an SPD matrix.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cholmod.h>

#include "linsolve/linsolve_impl.h"

typedef struct cholmod_state {
    cholmod_common cm;
    cholmod_factor *L;
    cholmod_dense *X, *Y, *E; /* solve2 result and workspace, kept */
    int64_t n;
} cholmod_state;

static const char *cholmod_status_name(int s)
{
    switch (s) {
    case CHOLMOD_OK: return "CHOLMOD_OK";
    case CHOLMOD_NOT_POSDEF: return "CHOLMOD_NOT_POSDEF";
    case CHOLMOD_DSMALL: return "CHOLMOD_DSMALL";
    case CHOLMOD_NOT_INSTALLED: return "CHOLMOD_NOT_INSTALLED";
    case CHOLMOD_OUT_OF_MEMORY: return "CHOLMOD_OUT_OF_MEMORY";
    case CHOLMOD_TOO_LARGE: return "CHOLMOD_TOO_LARGE";
    case CHOLMOD_INVALID: return "CHOLMOD_INVALID";
    case CHOLMOD_GPU_PROBLEM: return "CHOLMOD_GPU_PROBLEM";
    default: return "unknown CHOLMOD status";
    }
}

static int cholmod_fail(lasr_ctx *ctx, cholmod_state *s, const char *what)
{
    int st = s->cm.status;
    int code = st == CHOLMOD_OUT_OF_MEMORY ? LASR_ERR_NOMEM
               : st > 0                    ? LASR_ERR_NUMERIC
                                           : LASR_ERR_INTERNAL;
    return lasr_error(ctx, code, "linsolve cholmod: %s failed (%s = %d)", what,
                      cholmod_status_name(st), st);
}

/* A view of the caller's matrix: no copy, lower triangle used (stype = −1). */
static cholmod_sparse view(const lasr_csc *A)
{
    cholmod_sparse v;
    memset(&v, 0, sizeof v);
    v.nrow = v.ncol = (size_t)A->n;
    v.nzmax = (size_t)A->colptr[A->n];
    v.p = A->colptr;
    v.i = A->rowind;
    v.x = A->val;
    v.stype = -1;
    v.itype = CHOLMOD_LONG;
    v.xtype = A->val ? CHOLMOD_REAL : CHOLMOD_PATTERN;
    v.dtype = CHOLMOD_DOUBLE;
    v.sorted = 1;
    v.packed = 1;
    return v;
}

static int cholmod_create(lasr_ctx *ctx, lasr_linsolve_ordering ordering, void **state)
{
    cholmod_state *s = calloc(1, sizeof *s);
    if (!s) return lasr_error(ctx, LASR_ERR_NOMEM, "linsolve cholmod: out of memory");
    if (!cholmod_l_start(&s->cm)) {
        free(s);
        return lasr_error(ctx, LASR_ERR_INTERNAL, "linsolve cholmod: cholmod_l_start failed");
    }
    s->cm.print = 0; /* errors come back as lasr status with our own message */
    s->cm.supernodal = CHOLMOD_SUPERNODAL;
    s->cm.nmethods = 1;
    s->cm.method[0].ordering = ordering == LASR_LINSOLVE_ORDER_AMD ? CHOLMOD_AMD : CHOLMOD_METIS;
    s->cm.postorder = 1;
    /* Stop at the first non-positive pivot instead of finishing the supernode. */
    s->cm.quick_return_if_not_posdef = 1;
    *state = s;
    return LASR_OK;
}

static void cholmod_destroy(void **state)
{
    cholmod_state *s = *state;
    if (!s) return;
    cholmod_l_free_factor(&s->L, &s->cm);
    cholmod_l_free_dense(&s->X, &s->cm);
    cholmod_l_free_dense(&s->Y, &s->cm);
    cholmod_l_free_dense(&s->E, &s->cm);
    cholmod_l_finish(&s->cm);
    free(s);
    *state = NULL;
}

static int cholmod_analyze_(lasr_ctx *ctx, void *state, const lasr_csc *A)
{
    cholmod_state *s = state;
    cholmod_l_free_factor(&s->L, &s->cm);
    s->n = A->n;
    cholmod_sparse v = view(A);
    v.xtype = CHOLMOD_PATTERN;
    v.x = NULL;
    s->L = cholmod_l_analyze(&v, &s->cm);
    if (!s->L || s->cm.status < 0) return cholmod_fail(ctx, s, "symbolic analysis (cholmod_l_analyze)");
    return LASR_OK;
}

static int cholmod_factor_(lasr_ctx *ctx, void *state, const lasr_csc *A, int refactor,
                           lasr_linsolve_factor_info *info)
{
    (void)refactor; /* cholmod_l_factorize always reuses the symbolic factor */
    cholmod_state *s = state;
    cholmod_sparse v = view(A);
    int ok = cholmod_l_factorize(&v, s->L, &s->cm);
    info->mem_peak = (double)s->cm.memory_usage;
    if (!ok || s->cm.status < 0) return cholmod_fail(ctx, s, "factorization (cholmod_l_factorize)");
    if (s->cm.status == CHOLMOD_NOT_POSDEF || s->L->minor < s->L->n) {
        info->rcond = 0.0;
        return lasr_error(ctx, LASR_ERR_NUMERIC,
                          "linsolve cholmod: matrix not positive definite at column %lld "
                          "of %lld (%s; a free rigid-body mode, a missing constraint or an "
                          "indefinite tangent)",
                          (long long)s->L->minor, (long long)s->n,
                          cholmod_status_name(s->cm.status));
    }
    info->rcond = cholmod_l_rcond(s->L, &s->cm);
    info->factor_nnz = s->cm.lnz;
    return LASR_OK;
}

static int cholmod_solve_(lasr_ctx *ctx, void *state, int transpose, const double *b, double *x)
{
    (void)transpose; /* A = Aᵀ */
    cholmod_state *s = state;
    cholmod_dense B;
    memset(&B, 0, sizeof B);
    B.nrow = (size_t)s->n;
    B.ncol = 1;
    B.nzmax = (size_t)s->n;
    B.d = (size_t)s->n;
    B.x = (void *)b; /* read only by cholmod_l_solve2 */
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_l_solve2(CHOLMOD_A, s->L, &B, NULL, &s->X, NULL, &s->Y, &s->E, &s->cm) ||
        s->cm.status < 0)
        return cholmod_fail(ctx, s, "solve (cholmod_l_solve2)");
    memcpy(x, s->X->x, (size_t)s->n * sizeof(double));
    return LASR_OK;
}

const lasr_linsolve_ops lasr_linsolve_cholmod_ops = {
    .name = "cholmod",
    .create = cholmod_create,
    .destroy = cholmod_destroy,
    .analyze = cholmod_analyze_,
    .factor = cholmod_factor_,
    .solve = cholmod_solve_,
};
