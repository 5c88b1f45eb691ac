/* linsolve.c — dispatch of the sparse direct solvers (include/lasr/linsolve.h).
 *
 * One handle, two backends behind an ops table (klu.c, cholmod.c).  This file does
 * what is backend-independent:
 *  - life cycle create → analyze → factor/refactor → solve, with the backend state
 *    created at analyze (AUTO decides there, when the pattern is known: auto.c);
 *  - timing and statistics;
 *  - the rcond test: the backend's crude reciprocal condition (min/max pivot
 *    magnitude) below rcond_min → LASR_ERR_NUMERIC, so a singular stiffness (a free
 *    rigid-body mode) never yields a NaN or garbage solution;
 *  - the check after each solve (or the first and every check_every-th solve of a
 *    factorization): x finite (always), and the normwise backward error
 *        η = ‖A x − b‖∞ / (‖A‖∞ ‖x‖∞ + ‖b‖∞)
 *    (Rigal & Gaches 1967; Higham, Accuracy and Stability, §7.1) below a bound.
 *    η, not ‖r‖/‖b‖, is the bound because a backward-stable solver guarantees η ≈ ε
 *    regardless of conditioning, while ‖r‖/‖b‖ can legitimately reach cond·ε;
 *    ‖r‖₂/‖b‖₂ is still recorded in the stats;
 *  - a 1-norm condition estimate (Hager 1984, Higham 1988) from a few solves.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "linsolve/linsolve_impl.h"

struct lasr_linsolve {
    lasr_linsolve_kind requested;   /* KLU, CHOLMOD or AUTO */
    const lasr_linsolve_ops *ops;   /* backend in use (provisional before analyze for AUTO) */
    void *state;                    /* backend state, NULL before analyze */
    lasr_linsolve_ordering ordering;
    double rcond_min;
    double check_tol;               /* <= 0: no residual check */
    int check_every;                /* check every k-th solve of a factorization (the first always) */
    int64_t solves_since_factor;
    int analyzed, factored;
    int64_t n, nnz;                 /* of the analyzed pattern */
    /* Copy of the factored matrix for the residual check and condest. */
    lasr_csc Acopy;
    double anorm_inf, anorm_1;      /* of the factored matrix */
    double *work;                   /* [n] residual / estimator workspace */
    double *work2;                  /* [n] */
    double *work3;                  /* [n] */
    lasr_linsolve_stats stats;
};

static const lasr_linsolve_ops *ops_of(lasr_linsolve_kind k)
{
    return k == LASR_LINSOLVE_KLU ? &lasr_linsolve_klu_ops : &lasr_linsolve_cholmod_ops;
}

int lasr_linsolve_kind_parse(const char *name)
{
    if (!name) return -1;
    if (strcmp(name, "klu") == 0) return LASR_LINSOLVE_KLU;
    if (strcmp(name, "cholmod") == 0) return LASR_LINSOLVE_CHOLMOD;
    if (strcmp(name, "auto") == 0) return LASR_LINSOLVE_AUTO;
    return -1;
}

int lasr_linsolve_create(lasr_ctx *ctx, lasr_linsolve_kind kind, lasr_linsolve **out)
{
    if (!out) return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: NULL output handle");
    *out = NULL;
    if (kind != LASR_LINSOLVE_KLU && kind != LASR_LINSOLVE_CHOLMOD && kind != LASR_LINSOLVE_AUTO)
        return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: unknown solver kind %d", (int)kind);
    lasr_linsolve *ls = calloc(1, sizeof *ls);
    if (!ls) return lasr_error(ctx, LASR_ERR_NOMEM, "linsolve: out of memory");
    ls->requested = kind;
    /* AUTO's provisional choice is the rule for a large symmetric matrix; analyze
     * makes it final. */
    ls->ops = ops_of(kind == LASR_LINSOLVE_AUTO ? lasr_linsolve_auto_pick(INT64_MAX, 1) : kind);
    ls->ordering = LASR_LINSOLVE_ORDER_DEFAULT;
    ls->rcond_min = 1e-12;
    ls->check_tol = 1e-9;
    ls->check_every = 1;
    ls->stats.rcond_last = NAN;
    ls->stats.backward_error_last = NAN;
    ls->stats.residual_last = NAN;
    *out = ls;
    return LASR_OK;
}

static void free_copy(lasr_linsolve *ls)
{
    free(ls->Acopy.colptr);
    free(ls->Acopy.rowind);
    free(ls->Acopy.val);
    memset(&ls->Acopy, 0, sizeof ls->Acopy);
}

void lasr_linsolve_destroy(lasr_linsolve **ls)
{
    if (!ls || !*ls) return;
    lasr_linsolve *s = *ls;
    if (s->state) s->ops->destroy(&s->state);
    free_copy(s);
    free(s->work);
    free(s->work2);
    free(s->work3);
    free(s);
    *ls = NULL;
}

const char *lasr_linsolve_name(const lasr_linsolve *ls)
{
    return ls ? ls->ops->name : "none";
}

const lasr_linsolve_stats *lasr_linsolve_get_stats(const lasr_linsolve *ls)
{
    return ls ? &ls->stats : NULL;
}

int lasr_linsolve_set_ordering(lasr_ctx *ctx, lasr_linsolve *ls, lasr_linsolve_ordering ord)
{
    if (!ls) return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: NULL handle");
    if (ord != LASR_LINSOLVE_ORDER_DEFAULT && ord != LASR_LINSOLVE_ORDER_AMD &&
        ord != LASR_LINSOLVE_ORDER_METIS)
        return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: unknown ordering %d", (int)ord);
    if (ls->analyzed)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "linsolve: the ordering must be set before the symbolic analysis");
    ls->ordering = ord;
    return LASR_OK;
}

void lasr_linsolve_set_rcond_min(lasr_linsolve *ls, double rcond_min)
{
    if (ls) ls->rcond_min = rcond_min;
}

void lasr_linsolve_set_check_every(lasr_linsolve *ls, int every)
{
    if (ls) ls->check_every = every > 0 ? every : 0;
}

void lasr_linsolve_set_check(lasr_linsolve *ls, double tol)
{
    if (!ls) return;
    ls->check_tol = tol;
    if (tol <= 0) free_copy(ls);
}

/* Validate the CSC structure: what the libraries would otherwise reject with a
 * less specific message (or, for CHOLMOD with stype, silently misread). */
static int check_csc(lasr_ctx *ctx, const lasr_csc *A, int need_values)
{
    if (!A || A->n <= 0 || !A->colptr || !A->rowind)
        return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: empty or incomplete matrix");
    if (need_values && !A->val)
        return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: matrix without values");
    if (A->colptr[0] != 0)
        return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: colptr[0] = %lld, must be 0",
                          (long long)A->colptr[0]);
    for (int64_t j = 0; j < A->n; j++) {
        if (A->colptr[j + 1] < A->colptr[j])
            return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: colptr decreases at column %lld",
                              (long long)j);
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            int64_t i = A->rowind[p];
            if (i < 0 || i >= A->n)
                return lasr_error(ctx, LASR_ERR_INPUT,
                                  "linsolve: row index %lld out of range in column %lld",
                                  (long long)i, (long long)j);
            if (p > A->colptr[j] && i <= A->rowind[p - 1])
                return lasr_error(ctx, LASR_ERR_INPUT,
                                  "linsolve: row indices not sorted/unique in column %lld",
                                  (long long)j);
        }
    }
    return LASR_OK;
}

/* Structural symmetry: every (i, j) has a (j, i).  Binary search in the sorted
 * columns: O(nnz log(nnz per column)). */
static int structurally_symmetric(const lasr_csc *A)
{
    for (int64_t j = 0; j < A->n; j++)
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            int64_t i = A->rowind[p];
            int64_t lo = A->colptr[i], hi = A->colptr[i + 1] - 1;
            int found = 0;
            while (lo <= hi) {
                int64_t mid = lo + (hi - lo) / 2;
                if (A->rowind[mid] == j) { found = 1; break; }
                if (A->rowind[mid] < j) lo = mid + 1; else hi = mid - 1;
            }
            if (!found) return 0;
        }
    return 1;
}

int lasr_linsolve_analyze(lasr_ctx *ctx, lasr_linsolve *ls, const lasr_csc *A)
{
    if (!ls) return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: NULL handle");
    int rc = check_csc(ctx, A, 0);
    if (rc) return rc;
    int sym = structurally_symmetric(A);
    lasr_linsolve_kind kind = ls->requested;
    if (kind == LASR_LINSOLVE_AUTO) kind = lasr_linsolve_auto_pick(A->n, sym);
    if (kind == LASR_LINSOLVE_CHOLMOD && !sym)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "linsolve: cholmod needs a structurally symmetric matrix "
                          "(both triangles stored); use klu");
    const lasr_linsolve_ops *ops = ops_of(kind);
    /* A new analysis starts from a fresh backend state (the ordering may differ). */
    if (ls->state) ls->ops->destroy(&ls->state);
    ls->ops = ops;
    ls->analyzed = ls->factored = 0;

    double t0 = lasr_wtime();
    {
        /* METIS orders the upper triangle (klu.c); for a structurally nonsymmetric
         * matrix KLU's AMD, which orders the pattern of A + Aᵀ, is the right choice. */
        lasr_linsolve_ordering ord = ls->ordering;
        if (!sym) ord = LASR_LINSOLVE_ORDER_AMD;
        rc = ls->ops->create(ctx, ord, &ls->state);
        if (rc) return rc;
    }
    rc = ls->ops->analyze(ctx, ls->state, A);
    if (rc) return rc;
    ls->stats.t_analyze += lasr_wtime() - t0;
    ls->stats.analyses++;

    /* Pattern copy for the residual check; values are copied at each factor. */
    free_copy(ls);
    free(ls->work);
    free(ls->work2);
    free(ls->work3);
    ls->n = A->n;
    ls->nnz = A->colptr[A->n];
    ls->work = malloc((size_t)A->n * sizeof(double));
    ls->work2 = malloc((size_t)A->n * sizeof(double));
    ls->work3 = malloc((size_t)A->n * sizeof(double));
    if (!ls->work || !ls->work2 || !ls->work3)
        return lasr_error(ctx, LASR_ERR_NOMEM, "linsolve: out of memory");
    if (ls->check_tol > 0) {
        ls->Acopy.n = A->n;
        ls->Acopy.colptr = malloc((size_t)(A->n + 1) * sizeof(int64_t));
        ls->Acopy.rowind = malloc((size_t)(ls->nnz > 0 ? ls->nnz : 1) * sizeof(int64_t));
        ls->Acopy.val = malloc((size_t)(ls->nnz > 0 ? ls->nnz : 1) * sizeof(double));
        if (!ls->Acopy.colptr || !ls->Acopy.rowind || !ls->Acopy.val) {
            free_copy(ls);
            return lasr_error(ctx, LASR_ERR_NOMEM,
                              "linsolve: out of memory for the residual-check copy "
                              "(switch it off with lasr_linsolve_set_check(ls, 0))");
        }
        memcpy(ls->Acopy.colptr, A->colptr, (size_t)(A->n + 1) * sizeof(int64_t));
        memcpy(ls->Acopy.rowind, A->rowind, (size_t)ls->nnz * sizeof(int64_t));
    }
    ls->analyzed = 1;
    return LASR_OK;
}

/* ‖A‖∞ (max row sum, accumulated in w) and ‖A‖₁ (max column sum). */
static void norms(const lasr_csc *A, double *w, double *ninf, double *n1)
{
    double c = 0.0;
    for (int64_t i = 0; i < A->n; i++) w[i] = 0.0;
    for (int64_t j = 0; j < A->n; j++) {
        double s = 0.0;
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            w[A->rowind[p]] += fabs(A->val[p]);
            s += fabs(A->val[p]);
        }
        c = fmax(c, s);
    }
    double r = 0.0;
    for (int64_t i = 0; i < A->n; i++) r = fmax(r, w[i]);
    *ninf = r;
    *n1 = c;
}

int lasr_linsolve_factor(lasr_ctx *ctx, lasr_linsolve *ls, const lasr_csc *A)
{
    if (!ls) return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: NULL handle");
    if (!ls->analyzed)
        return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: factor called before analyze");
    if (!A || !A->val || !A->colptr || A->n != ls->n || A->colptr[A->n] != ls->nnz)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "linsolve: factor needs values on the analyzed pattern (n %lld, nnz %lld)",
                          (long long)ls->n, (long long)ls->nnz);
    int refactor = ls->factored;
    ls->factored = 0;
    double t0 = lasr_wtime();
    lasr_linsolve_factor_info info = {NAN, 0, 0};
    int rc = ls->ops->factor(ctx, ls->state, A, refactor, &info);
    ls->stats.t_factor += lasr_wtime() - t0;
    ls->stats.rcond_last = info.rcond;
    if (info.factor_nnz > 0) ls->stats.factor_nnz = info.factor_nnz;
    if (info.mem_peak > ls->stats.mem_peak) ls->stats.mem_peak = info.mem_peak;
    if (rc) return rc;
    ls->stats.factorizations++;
    if (refactor) ls->stats.refactorizations++;
    /* NaN rcond (a NaN entry in A) fails this test too. */
    if (!(info.rcond >= ls->rcond_min))
        return lasr_error(ctx, LASR_ERR_NUMERIC,
                          "linsolve %s: matrix singular or ill-conditioned to working "
                          "precision (rcond %.3g < %.3g; a free rigid-body mode or a "
                          "missing constraint?)",
                          ls->ops->name, info.rcond, ls->rcond_min);
    if (ls->Acopy.val) {
        memcpy(ls->Acopy.val, A->val, (size_t)ls->nnz * sizeof(double));
        norms(&ls->Acopy, ls->work, &ls->anorm_inf, &ls->anorm_1);
    }
    ls->factored = 1;
    ls->solves_since_factor = 0;
    return LASR_OK;
}

void lasr_csc_matvec(const lasr_csc *A, const double *x, double *y)
{
    for (int64_t i = 0; i < A->n; i++) y[i] = 0.0;
    for (int64_t j = 0; j < A->n; j++) {
        double xj = x[j];
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++)
            y[A->rowind[p]] += A->val[p] * xj;
    }
}

/* η and ‖r‖₂/‖b‖₂ for given ‖A‖∞; r is [n] workspace. */
static void residual_ws(const lasr_csc *A, double anorm_inf, const double *x, const double *b,
                        double *r, double *eta, double *rel)
{
    lasr_csc_matvec(A, x, r);
    double rinf = 0, r2 = 0, binf = 0, b2 = 0, xinf = 0;
    for (int64_t i = 0; i < A->n; i++) {
        double ri = r[i] - b[i];
        rinf = fmax(rinf, fabs(ri));
        r2 += ri * ri;
        binf = fmax(binf, fabs(b[i]));
        b2 += b[i] * b[i];
        xinf = fmax(xinf, fabs(x[i]));
    }
    double den = anorm_inf * xinf + binf;
    if (eta) *eta = den > 0 ? rinf / den : (rinf > 0 ? INFINITY : 0.0);
    if (rel) *rel = b2 > 0 ? sqrt(r2 / b2) : (r2 > 0 ? INFINITY : 0.0);
}

void lasr_csc_residual(const lasr_csc *A, const double *x, const double *b,
                       double *backward_error, double *rel_residual)
{
    double *r = malloc((size_t)A->n * sizeof(double));
    if (!r) {
        if (backward_error) *backward_error = NAN;
        if (rel_residual) *rel_residual = NAN;
        return;
    }
    double ninf, n1;
    norms(A, r, &ninf, &n1);
    residual_ws(A, ninf, x, b, r, backward_error, rel_residual);
    free(r);
}

int lasr_linsolve_solve(lasr_ctx *ctx, lasr_linsolve *ls, const double *b, double *x)
{
    if (!ls) return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: NULL handle");
    if (!ls->factored)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "linsolve: solve without a valid factorization "
                          "(factor not called, or it failed)");
    if (!b || !x) return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: NULL vector");
    int64_t n = ls->n;
    double t0 = lasr_wtime();
    /* x may alias b: keep b for the residual. */
    const int check = ls->Acopy.val != NULL &&
                      (ls->solves_since_factor == 0 ||
                       (ls->check_every > 0 && ls->solves_since_factor % ls->check_every == 0));
    ls->solves_since_factor++;
    if (check) memcpy(ls->work3, b, (size_t)n * sizeof(double));
    int rc = ls->ops->solve(ctx, ls->state, 0, b, x);
    ls->stats.t_solve += lasr_wtime() - t0;
    if (rc) return rc;
    ls->stats.solves++;
    for (int64_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return lasr_error(ctx, LASR_ERR_NUMERIC,
                              "linsolve %s: non-finite solution component %lld (rcond %.3g)",
                              ls->ops->name, (long long)i, ls->stats.rcond_last);
    if (check) {
        double eta, rel;
        residual_ws(&ls->Acopy, ls->anorm_inf, x, ls->work3, ls->work, &eta, &rel);
        ls->stats.backward_error_last = eta;
        ls->stats.residual_last = rel;
        if (!(eta <= ls->check_tol))
            return lasr_error(ctx, LASR_ERR_NUMERIC,
                              "linsolve %s: solution failed the residual check (backward "
                              "error %.3g > %.3g, relative residual %.3g, rcond %.3g)",
                              ls->ops->name, eta, ls->check_tol, rel, ls->stats.rcond_last);
    }
    return LASR_OK;
}

/* Hager–Higham estimate of ‖A⁻¹‖₁ (Higham 1988, Alg. 4.1 with the extra
 * alternating-sign test vector), times ‖A‖₁. */
int lasr_linsolve_condest(lasr_ctx *ctx, lasr_linsolve *ls, double *cond1)
{
    if (!ls || !cond1) return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: NULL argument");
    if (!ls->factored)
        return lasr_error(ctx, LASR_ERR_INPUT, "linsolve: condest without a factorization");
    if (!ls->Acopy.val)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "linsolve: condest needs the residual check on (kept copy of A)");
    int64_t n = ls->n;
    double *v = ls->work, *xi = ls->work2;
    double est = 0.0;
    for (int64_t i = 0; i < n; i++) v[i] = 1.0 / (double)n;
    int64_t jlast = -1;
    for (int it = 0; it < 5; it++) {
        int rc = ls->ops->solve(ctx, ls->state, 0, v, v); /* v = A⁻¹ v */
        if (rc) return rc;
        double e = 0.0;
        for (int64_t i = 0; i < n; i++) e += fabs(v[i]);
        if (it > 0 && e <= est) break;
        est = e;
        for (int64_t i = 0; i < n; i++) xi[i] = v[i] >= 0 ? 1.0 : -1.0;
        rc = ls->ops->solve(ctx, ls->state, 1, xi, xi); /* z = A⁻ᵀ ξ */
        if (rc) return rc;
        int64_t j = 0;
        for (int64_t i = 1; i < n; i++)
            if (fabs(xi[i]) > fabs(xi[j])) j = i;
        if (j == jlast) break;
        jlast = j;
        for (int64_t i = 0; i < n; i++) v[i] = 0.0;
        v[j] = 1.0;
    }
    /* Alternating-sign vector guards against the estimator's known failure cases. */
    for (int64_t i = 0; i < n; i++)
        v[i] = (i % 2 ? -1.0 : 1.0) * (1.0 + (n > 1 ? (double)i / (double)(n - 1) : 0.0));
    int rc = ls->ops->solve(ctx, ls->state, 0, v, v);
    if (rc) return rc;
    double e2 = 0.0;
    for (int64_t i = 0; i < n; i++) e2 += fabs(v[i]);
    e2 *= 2.0 / (3.0 * (double)n);
    *cond1 = ls->anorm_1 * fmax(est, e2);
    return LASR_OK;
}
