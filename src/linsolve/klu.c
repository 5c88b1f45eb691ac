/* klu.c — KLU backend of the linear-solver layer (SuiteSparse KLU 1.3, klu_l_*).
 *
 * KLU: left-looking sparse LU with partial (threshold) pivoting, BTF pre-ordering and
 * a fill-reducing ordering of each diagonal block (Davis & Palamadai Natarajan 2010).
 * Index type SuiteSparse_long = int64_t, so the caller's CSC arrays are passed with no
 * copy.  Life cycle: klu_l_analyze once per pattern; klu_l_factor the first time, then
 * klu_l_refactor (same pivot sequence, no new pivoting) — and, if the refactor hits a
 * zero pivot or its pivot ratio collapses below the first one's by 1e6, a fresh
 * klu_l_factor (the old pivot order no longer suits the new values).
 *
 * No BTF pre-ordering (btf = 0): see klu_create.
 * Ordering: AMD (Common.ordering = 0) or METIS through the user_order hook
 * (ordering = 3), with CHOLMOD's cholmod_l_metis computing the permutation of each
 * symmetric block — that keeps 64-bit indices (Debian's METIS idx_t is 32-bit) and
 * CHOLMOD's permutation convention, which is KLU's (Perm[k] = original index of the
 * k-th pivot).  Never COLAMD: it orders AᵀA, wasteful on a symmetric matrix.
 *
 * Status mapping (only here): KLU_SINGULAR is a POSITIVE status (a warning) and is an
 * error for us; KLU_OUT_OF_MEMORY → LASR_ERR_NOMEM; KLU_INVALID/KLU_TOO_LARGE →
 * LASR_ERR_INTERNAL.  rcond = klu_l_rcond = min|U_kk| / max|U_kk|.
 */
#include <math.h>
#include <stdlib.h>

#include <klu.h>
#include <cholmod.h>

#include "linsolve/linsolve_impl.h"

typedef struct klu_state {
    klu_l_common common;
    klu_l_symbolic *sym;
    klu_l_numeric *num;
    cholmod_common cm;    /* for cholmod_l_metis in the user_order hook */
    int cm_started;
    double rcond_first;   /* pivot ratio of the last full factorization */
    int64_t n;
} klu_state;

static const char *klu_status_name(SuiteSparse_long s)
{
    switch (s) {
    case KLU_OK: return "KLU_OK";
    case KLU_SINGULAR: return "KLU_SINGULAR";
    case KLU_OUT_OF_MEMORY: return "KLU_OUT_OF_MEMORY";
    case KLU_INVALID: return "KLU_INVALID";
    case KLU_TOO_LARGE: return "KLU_TOO_LARGE";
    default: return "unknown KLU status";
    }
}

/* Map a KLU status to a lasr status with a message naming the backend. */
static int klu_fail(lasr_ctx *ctx, klu_state *s, const char *what)
{
    SuiteSparse_long st = s->common.status;
    int code = st == KLU_SINGULAR      ? LASR_ERR_NUMERIC
               : st == KLU_OUT_OF_MEMORY ? LASR_ERR_NOMEM
                                         : LASR_ERR_INTERNAL;
    if (st == KLU_SINGULAR)
        return lasr_error(ctx, code,
                          "linsolve klu: %s: matrix singular (%s, zero pivot in column %lld "
                          "of %lld; rcond 0)",
                          what, klu_status_name(st), (long long)s->common.singular_col,
                          (long long)s->n);
    return lasr_error(ctx, code, "linsolve klu: %s failed (%s = %lld)", what,
                      klu_status_name(st), (long long)st);
}

/* user_order hook: METIS nested dissection of one (symmetric) BTF block.  Returns
 * -1 ("nnz(L) unknown", KLU's EMPTY) on success, 0 on failure. */
static SuiteSparse_long metis_order(SuiteSparse_long n, SuiteSparse_long *Ap,
                                    SuiteSparse_long *Ai, SuiteSparse_long *Perm,
                                    klu_l_common *common)
{
    klu_state *s = common->user_data;
    if (n <= 1) {
        if (n == 1) Perm[0] = 0;
        return -1;
    }
    cholmod_sparse A = {0};
    A.nrow = A.ncol = (size_t)n;
    A.nzmax = (size_t)Ap[n];
    A.p = Ap;
    A.i = Ai;
    A.stype = 1; /* the block of a symmetric matrix: its upper triangle suffices */
    A.itype = CHOLMOD_LONG;
    A.xtype = CHOLMOD_PATTERN;
    A.dtype = CHOLMOD_DOUBLE;
    A.sorted = 0;
    A.packed = 1;
    if (!cholmod_l_metis(&A, NULL, 0, 1, Perm, &s->cm)) return 0;
    return -1;
}

static int klu_create(lasr_ctx *ctx, lasr_linsolve_ordering ordering, void **state)
{
    klu_state *s = calloc(1, sizeof *s);
    if (!s) return lasr_error(ctx, LASR_ERR_NOMEM, "linsolve klu: out of memory");
    klu_l_defaults(&s->common);
    /* No BTF: the stiffness of a connected body is irreducible (one block), and the
     * maximum transversal could move pivots off the diagonal, destroying the symmetric
     * structure that the ordering relies on. */
    s->common.btf = 0;
    /* halt_if_singular stays TRUE (default): a zero pivot stops the factorization. */
    if (ordering == LASR_LINSOLVE_ORDER_AMD) {
        s->common.ordering = 0;
    } else {
        cholmod_l_start(&s->cm);
        s->cm.print = 0;
        s->cm_started = 1;
        s->common.ordering = 3;
        s->common.user_order = metis_order;
        s->common.user_data = s;
    }
    *state = s;
    return LASR_OK;
}

static void klu_destroy(void **state)
{
    klu_state *s = *state;
    if (!s) return;
    if (s->num) klu_l_free_numeric(&s->num, &s->common);
    if (s->sym) klu_l_free_symbolic(&s->sym, &s->common);
    if (s->cm_started) cholmod_l_finish(&s->cm);
    free(s);
    *state = NULL;
}

static int klu_analyze_(lasr_ctx *ctx, void *state, const lasr_csc *A)
{
    klu_state *s = state;
    if (s->num) klu_l_free_numeric(&s->num, &s->common);
    if (s->sym) klu_l_free_symbolic(&s->sym, &s->common);
    s->n = A->n;
    s->sym = klu_l_analyze(A->n, A->colptr, A->rowind, &s->common);
    if (!s->sym) return klu_fail(ctx, s, "symbolic analysis (klu_l_analyze)");
    return LASR_OK;
}

static int fresh_factor(lasr_ctx *ctx, klu_state *s, const lasr_csc *A)
{
    if (s->num) klu_l_free_numeric(&s->num, &s->common);
    s->num = klu_l_factor(A->colptr, A->rowind, A->val, s->sym, &s->common);
    if (!s->num || s->common.status != KLU_OK)
        return klu_fail(ctx, s, "factorization (klu_l_factor)");
    return LASR_OK;
}

static int klu_rcond_(lasr_ctx *ctx, klu_state *s, double *rcond)
{
    if (!klu_l_rcond(s->sym, s->num, &s->common))
        return klu_fail(ctx, s, "rcond (klu_l_rcond)");
    *rcond = s->common.rcond;
    return LASR_OK;
}

static int klu_factor_(lasr_ctx *ctx, void *state, const lasr_csc *A, int refactor,
                       lasr_linsolve_factor_info *info)
{
    klu_state *s = state;
    int rc;
    double rcond = NAN;
    int fresh = !(refactor && s->num);
    if (!fresh) {
        int ok = (int)klu_l_refactor(A->colptr, A->rowind, A->val, s->sym, s->num, &s->common);
        /* A failed or degraded refactor falls back to a factorization with new pivots. */
        if (!ok || s->common.status != KLU_OK) {
            fresh = 1;
        } else {
            rc = klu_rcond_(ctx, s, &rcond);
            if (rc) return rc;
            if (!(rcond >= 1e-6 * s->rcond_first)) fresh = 1;
        }
    }
    if (fresh) {
        rc = fresh_factor(ctx, s, A);
        if (rc) {
            info->rcond = 0.0;
            return rc;
        }
        rc = klu_rcond_(ctx, s, &rcond);
        if (rc) return rc;
        s->rcond_first = rcond;
    }
    info->rcond = rcond;
    info->factor_nnz = (double)s->num->lnz + (double)s->num->unz + (double)s->num->nzoff;
    info->mem_peak = (double)s->common.mempeak;
    return LASR_OK;
}

static int klu_solve_(lasr_ctx *ctx, void *state, int transpose, const double *b, double *x)
{
    klu_state *s = state;
    /* KLU solves in place. */
    if (x != b)
        for (int64_t i = 0; i < s->n; i++) x[i] = b[i];
    SuiteSparse_long ok = transpose ? klu_l_tsolve(s->sym, s->num, s->n, 1, x, &s->common)
                                    : klu_l_solve(s->sym, s->num, s->n, 1, x, &s->common);
    if (!ok || s->common.status != KLU_OK) return klu_fail(ctx, s, "solve (klu_l_solve)");
    return LASR_OK;
}

const lasr_linsolve_ops lasr_linsolve_klu_ops = {
    .name = "klu",
    .create = klu_create,
    .destroy = klu_destroy,
    .analyze = klu_analyze_,
    .factor = klu_factor_,
    .solve = klu_solve_,
};
