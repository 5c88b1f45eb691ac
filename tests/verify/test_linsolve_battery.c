/* test_linsolve_battery.c — the same battery on both linear-solver backends (issue 3).
 *
 * For each backend (klu, cholmod) and ordering (AMD, METIS), on the same matrices:
 *  (a) 1-D Laplacian (−1, 2, −1), Dirichlet ends, b = 1: exact solution
 *      x_i = i(N − i)/2 (1-based i, N = n + 1), exactly representable; closed-form
 *      1-norm condition 4·max_i x_i for the condition estimate;
 *  (b) LDPM-like SPD 6-DOF-per-node stiffness (tests/common/testmat.c), random x_true;
 *  (c) refactor with new values on the same pattern gives the new solution;
 *  (d) singular matrices — a free LDPM-like body (six rigid-body modes, no constraint)
 *      and the Neumann Laplacian (exact zero pivot) — return LASR_ERR_NUMERIC with a
 *      message, no solution is produced, and the handle recovers on a good matrix;
 *  (e) an indefinite symmetric matrix: cholmod → LASR_ERR_NUMERIC (not positive
 *      definite), klu solves it.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lasr/linsolve.h"
#include "testmat.h"
#include "testlib.h"

static const double EPS = DBL_EPSILON;

static lasr_linsolve *make(lasr_ctx *ctx, lasr_linsolve_kind kind, lasr_linsolve_ordering ord)
{
    lasr_linsolve *ls = NULL;
    CHECK(lasr_linsolve_create(ctx, kind, &ls) == LASR_OK);
    CHECK(lasr_linsolve_set_ordering(ctx, ls, ord) == LASR_OK);
    return ls;
}

static double max_abs_diff(int64_t n, const double *a, const double *b)
{
    double m = 0;
    for (int64_t i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]));
    return m;
}

static double max_abs(int64_t n, const double *a)
{
    double m = 0;
    for (int64_t i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
    return m;
}

static void test_laplace(lasr_ctx *ctx, lasr_linsolve_kind kind, lasr_linsolve_ordering ord)
{
    const int64_t n = 200, N = n + 1;
    lasr_csc A;
    CHECK(lasr_testmat_laplace1d(ctx, n, &A) == LASR_OK);
    double *b = malloc(n * sizeof *b), *x = malloc(n * sizeof *x), *xe = malloc(n * sizeof *xe);
    double xmax = 0;
    for (int64_t i = 0; i < n; i++) {
        b[i] = 1.0;
        xe[i] = 0.5 * (double)(i + 1) * (double)(N - (i + 1));
        xmax = fmax(xmax, xe[i]);
    }
    lasr_linsolve *ls = make(ctx, kind, ord);
    CHECK(lasr_linsolve_analyze(ctx, ls, &A) == LASR_OK);
    CHECK(lasr_linsolve_factor(ctx, ls, &A) == LASR_OK);
    CHECK(lasr_linsolve_solve(ctx, ls, b, x) == LASR_OK);
    /* Forward error ≤ κ∞ · (backward error of a stable factorization ≲ 3nε)
     * (Higham, Thm 7.2 with Thm 9.3/10.4); κ∞ = κ₁ = 4·max x_i for this matrix. */
    const double kappa = 4.0 * xmax;
    CHECK(max_abs_diff(n, x, xe) / xmax <= kappa * 3.0 * (double)n * EPS);
    const lasr_linsolve_stats *st = lasr_linsolve_get_stats(ls);
    /* Backward error of one stable solve: a small multiple of ε (bound 100ε, far
     * below the γ_3n ≈ 600ε worst case, far above the ≈ε observed). */
    CHECK(st->backward_error_last <= 100 * EPS);
    /* The estimator is a lower bound, exact to rounding for this M-matrix-like
     * inverse (all entries positive), and never below a third of the truth. */
    double c1 = 0;
    CHECK(lasr_linsolve_condest(ctx, ls, &c1) == LASR_OK);
    CHECK(c1 <= kappa * (1 + 1e-10) && c1 >= kappa / 3);
    /* Pivot ratio: the LDLᵀ pivots of an SPD matrix lie in [λ_min, max a_ii] for any
     * symmetric ordering, so rcond ≥ λ_min / 2 = 2 sin²(π/(2N)). */
    CHECK(st->rcond_last >= 2.0 * pow(sin(M_PI / (2.0 * (double)N)), 2) * (1 - 1e-10) &&
          st->rcond_last <= 1.0);
    /* b and x may alias. */
    CHECK(lasr_linsolve_solve(ctx, ls, b, b) == LASR_OK);
    CHECK(max_abs_diff(n, b, xe) / xmax <= kappa * 3.0 * (double)n * EPS);
    lasr_linsolve_destroy(&ls);
    CHECK(ls == NULL);
    lasr_testmat_free(&A);
    free(b);
    free(x);
    free(xe);
}

/* b = A x for a reproducible random x (LCG in [−1, 1]). */
static void random_vec(int64_t n, uint64_t seed, double *v)
{
    uint64_t s = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    for (int64_t i = 0; i < n; i++) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        v[i] = 2.0 * (double)(s >> 11) / 9007199254740992.0 - 1.0;
    }
}

static void test_ldpm(lasr_ctx *ctx, lasr_linsolve_kind kind, lasr_linsolve_ordering ord,
                      double *x_out)
{
    lasr_testmat_ldpm_cfg cfg = lasr_testmat_ldpm_default(300, 7);
    cfg.shift = 1e-4;
    lasr_csc A, A2;
    int64_t ne = 0;
    CHECK(lasr_testmat_ldpm(ctx, &cfg, &A, &ne) == LASR_OK);
    const int64_t n = A.n;
    /* The generator's purpose: ≈ 96 non-zeros per row (6·(1 + degree 15)); the
     * surface nodes of a 300-node cube have fewer neighbours, hence the low bound. */
    double per_row = (double)A.colptr[n] / (double)n;
    CHECK(per_row > 60 && per_row < 110);
    double *xt = malloc(n * sizeof *xt), *b = malloc(n * sizeof *b), *x = malloc(n * sizeof *x);
    random_vec(n, 11, xt);
    lasr_csc_matvec(&A, xt, b);

    lasr_linsolve *ls = make(ctx, kind, ord);
    CHECK(lasr_linsolve_analyze(ctx, ls, &A) == LASR_OK);
    CHECK(lasr_linsolve_factor(ctx, ls, &A) == LASR_OK);
    CHECK(lasr_linsolve_solve(ctx, ls, b, x) == LASR_OK);
    const lasr_linsolve_stats *st = lasr_linsolve_get_stats(ls);
    double eta = 0, rel = 0;
    lasr_csc_residual(&A, x, b, &eta, &rel);
    /* Brief's bound: ‖Ax − b‖/‖b‖ < 1e-10 (condest ≈ 3e5 here, so ε·cond ≈ 7e-11 is the
     * worst case; a backward-stable solve gives ‖r‖/‖b‖ ≈ η‖A‖‖x‖/‖b‖ ≪ that). */
    CHECK(rel < 1e-10);
    /* Stable factorization: η ≲ a small multiple of ε (bound 100ε, see test_laplace). */
    CHECK(eta <= 100 * EPS);
    CHECK_CLOSE(st->backward_error_last, eta, 1e-6, 1e-30);
    double c1 = 0;
    CHECK(lasr_linsolve_condest(ctx, ls, &c1) == LASR_OK);
    CHECK(c1 > 1.0 && isfinite(c1));
    if (getenv("LASR_LINSOLVE_VERBOSE"))
        fprintf(stderr, "%s ord %d: rcond %.3g condest %.3g eta %.3g rel %.3g ferr %.3g nnz/row %.1f\n",
                lasr_linsolve_name(ls), (int)ord, st->rcond_last, c1, eta, rel,
                max_abs_diff(n, x, xt) / max_abs(n, xt), per_row);
    /* Forward error ≤ κ·η to first order; κ∞ = κ₁ (symmetric), condest is a lower
     * bound within a factor ≈ 3, hence the factor 10. */
    double ferr = max_abs_diff(n, x, xt) / max_abs(n, xt);
    CHECK(ferr <= 10.0 * c1 * fmax(eta, EPS));
    CHECK(st->factor_nnz > (double)A.colptr[n] / 2); /* L holds at least the lower triangle */
    memcpy(x_out, x, n * sizeof *x);

    /* (c) refactor: new values on the same pattern (α and the shift change). */
    cfg.alpha = 0.5;
    cfg.shift = 3e-4;
    CHECK(lasr_testmat_ldpm(ctx, &cfg, &A2, NULL) == LASR_OK);
    CHECK(A2.n == n && memcmp(A2.colptr, A.colptr, (n + 1) * sizeof(int64_t)) == 0 &&
          memcmp(A2.rowind, A.rowind, A.colptr[n] * sizeof(int64_t)) == 0);
    double *b2 = malloc(n * sizeof *b2), *x2 = malloc(n * sizeof *x2);
    lasr_csc_matvec(&A2, xt, b2);
    CHECK(lasr_linsolve_factor(ctx, ls, &A2) == LASR_OK);
    CHECK(st->refactorizations == 1 && st->factorizations == 2 && st->analyses == 1);
    CHECK(lasr_linsolve_solve(ctx, ls, b2, x2) == LASR_OK);
    CHECK(max_abs_diff(n, x2, xt) / max_abs(n, xt) <= 10.0 * c1 * fmax(st->backward_error_last, EPS));
    /* The old right-hand side with the new factor is a different solution: the
     * refactor really replaced the values (A x = b and A2 x = b differ by O(1)). */
    CHECK(lasr_linsolve_solve(ctx, ls, b, x2) == LASR_OK);
    CHECK(max_abs_diff(n, x2, xt) / max_abs(n, xt) > 1e-3);
    lasr_linsolve_destroy(&ls);

    lasr_testmat_free(&A);
    lasr_testmat_free(&A2);
    free(xt);
    free(b);
    free(x);
    free(b2);
    free(x2);
}

static void expect_numeric(lasr_ctx *ctx, int rc, const char *backend)
{
    CHECK(rc == LASR_ERR_NUMERIC);
    CHECK(ctx->message[0] != '\0' && strstr(ctx->message, backend) != NULL);
    if (rc != LASR_ERR_NUMERIC) fprintf(stderr, "rc %d: %s\n", rc, ctx->message);
    lasr_error_clear(ctx);
}

static void test_singular(lasr_ctx *ctx, lasr_linsolve_kind kind, lasr_linsolve_ordering ord)
{
    const char *name = kind == LASR_LINSOLVE_KLU ? "klu" : "cholmod";
    /* Free body: six exact zero eigenvalues, rounding makes the pivots tiny (or
     * negative) instead of zero; the rcond test or CHOLMOD's positivity test catches it. */
    lasr_testmat_ldpm_cfg cfg = lasr_testmat_ldpm_default(100, 3);
    lasr_csc A, G;
    CHECK(lasr_testmat_ldpm(ctx, &cfg, &A, NULL) == LASR_OK);
    const int64_t n = A.n;
    double *b = malloc(n * sizeof *b), *x = malloc(n * sizeof *x);
    random_vec(n, 5, b);
    for (int64_t i = 0; i < n; i++) x[i] = 12345.0;
    lasr_linsolve *ls = make(ctx, kind, ord);
    CHECK(lasr_linsolve_analyze(ctx, ls, &A) == LASR_OK);
    expect_numeric(ctx, lasr_linsolve_factor(ctx, ls, &A), name);
    const lasr_linsolve_stats *st = lasr_linsolve_get_stats(ls);
    CHECK(st->rcond_last < 1e-12);
    if (getenv("LASR_LINSOLVE_VERBOSE"))
        fprintf(stderr, "%s ord %d: free body rcond %.3g\n", name, (int)ord, st->rcond_last);
    /* No solution from a failed factorization: an error, x untouched (no NaN). */
    CHECK(lasr_linsolve_solve(ctx, ls, b, x) != LASR_OK);
    lasr_error_clear(ctx);
    CHECK(x[0] == 12345.0 && x[n - 1] == 12345.0);
    /* The same handle recovers with a constrained (shifted) matrix on the pattern. */
    cfg.shift = 1e-3;
    CHECK(lasr_testmat_ldpm(ctx, &cfg, &G, NULL) == LASR_OK);
    CHECK(lasr_linsolve_factor(ctx, ls, &G) == LASR_OK);
    CHECK(lasr_linsolve_solve(ctx, ls, b, x) == LASR_OK);
    for (int64_t i = 0; i < n; i++) CHECK(isfinite(x[i]));
    lasr_linsolve_destroy(&ls);
    lasr_testmat_free(&A);
    lasr_testmat_free(&G);

    /* Neumann Laplacian: row sums 0, pivots 1, 1, …, 1, 0 exactly. */
    const int64_t m = 50;
    CHECK(lasr_testmat_laplace1d(ctx, m, &A) == LASR_OK);
    A.val[0] = 1.0;                     /* (0,0): first column starts with the diagonal */
    A.val[A.colptr[m] - 1] = 1.0;       /* (m−1,m−1): last entry of the last column */
    ls = make(ctx, kind, ord);
    CHECK(lasr_linsolve_analyze(ctx, ls, &A) == LASR_OK);
    expect_numeric(ctx, lasr_linsolve_factor(ctx, ls, &A), name);
    lasr_linsolve_destroy(&ls);
    lasr_testmat_free(&A);
    free(b);
    free(x);
}

static void test_indefinite(lasr_ctx *ctx, lasr_linsolve_kind kind, lasr_linsolve_ordering ord)
{
    /* K − 1e-3·mean(diag)·I: the six rigid-body modes become negative eigenvalues,
     * the rest stays positive: symmetric, nonsingular, indefinite. */
    lasr_testmat_ldpm_cfg cfg = lasr_testmat_ldpm_default(100, 3);
    cfg.shift = -1e-3;
    lasr_csc A;
    CHECK(lasr_testmat_ldpm(ctx, &cfg, &A, NULL) == LASR_OK);
    const int64_t n = A.n;
    double *xt = malloc(n * sizeof *xt), *b = malloc(n * sizeof *b), *x = malloc(n * sizeof *x);
    random_vec(n, 9, xt);
    lasr_csc_matvec(&A, xt, b);
    lasr_linsolve *ls = make(ctx, kind, ord);
    CHECK(lasr_linsolve_analyze(ctx, ls, &A) == LASR_OK);
    int rc = lasr_linsolve_factor(ctx, ls, &A);
    if (kind == LASR_LINSOLVE_CHOLMOD) {
        CHECK(strstr(ctx->message, "not positive definite") != NULL);
        expect_numeric(ctx, rc, "cholmod");
    } else {
        CHECK(rc == LASR_OK);
        CHECK(lasr_linsolve_solve(ctx, ls, b, x) == LASR_OK);
        double c1 = 0;
        CHECK(lasr_linsolve_condest(ctx, ls, &c1) == LASR_OK);
        const lasr_linsolve_stats *st = lasr_linsolve_get_stats(ls);
        /* Threshold partial pivoting is backward stable in practice: 1e3ε allows
         * for growth, still 1e6 below the default check bound. */
        CHECK(st->backward_error_last <= 1e3 * EPS);
        CHECK(max_abs_diff(n, x, xt) / max_abs(n, xt) <= 10.0 * c1 * fmax(st->backward_error_last, EPS));
    }
    lasr_linsolve_destroy(&ls);
    lasr_testmat_free(&A);
    free(xt);
    free(b);
    free(x);
}

/* The Delaunay-edge variant of the generator (the benchmark's matrices): ≈ 95
 * non-zeros per row is its purpose; both backends solve it to rounding. */
static void test_delaunay(lasr_ctx *ctx)
{
    lasr_testmat_ldpm_cfg cfg = lasr_testmat_ldpm_default(400, 2);
    cfg.delaunay = 1;
    cfg.shift = 1e-4;
    lasr_csc A;
    int64_t ne = 0;
    CHECK(lasr_testmat_ldpm(ctx, &cfg, &A, &ne) == LASR_OK);
    const int64_t n = A.n;
    /* Euler: a Delaunay tetrahedralization of N random points has ≈ 7.8 N edges in
     * the interior limit (mean degree 15.5), fewer with a surface: between 5 N and 8 N. */
    CHECK(ne > 5 * cfg.nodes && ne < 8 * cfg.nodes);
    CHECK(A.colptr[n] == 36 * (cfg.nodes + 2 * ne));
    double *xt = malloc(n * sizeof *xt), *b = malloc(n * sizeof *b), *x = malloc(n * sizeof *x);
    random_vec(n, 4, xt);
    lasr_csc_matvec(&A, xt, b);
    for (int k = 0; k < 2; k++) {
        lasr_linsolve *ls = make(ctx, k ? LASR_LINSOLVE_CHOLMOD : LASR_LINSOLVE_KLU,
                                 LASR_LINSOLVE_ORDER_DEFAULT);
        CHECK(lasr_linsolve_analyze(ctx, ls, &A) == LASR_OK);
        CHECK(lasr_linsolve_factor(ctx, ls, &A) == LASR_OK);
        CHECK(lasr_linsolve_solve(ctx, ls, b, x) == LASR_OK);
        double c1 = 0;
        CHECK(lasr_linsolve_condest(ctx, ls, &c1) == LASR_OK);
        const lasr_linsolve_stats *st = lasr_linsolve_get_stats(ls);
        CHECK(st->backward_error_last <= 100 * EPS); /* as in test_laplace */
        CHECK(max_abs_diff(n, x, xt) / max_abs(n, xt) <= 10.0 * c1 * fmax(st->backward_error_last, EPS));
        lasr_linsolve_destroy(&ls);
    }
    lasr_testmat_free(&A);
    free(xt);
    free(b);
    free(x);
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    if (lasr_ctx_create(&ctx) != LASR_OK) return 1;
    const lasr_linsolve_kind kinds[2] = {LASR_LINSOLVE_KLU, LASR_LINSOLVE_CHOLMOD};
    const lasr_linsolve_ordering ords[2] = {LASR_LINSOLVE_ORDER_AMD, LASR_LINSOLVE_ORDER_METIS};
    lasr_testmat_ldpm_cfg c = lasr_testmat_ldpm_default(300, 7);
    const int64_t n = 6 * c.nodes;
    double *xs[4];
    for (int k = 0; k < 2; k++)
        for (int o = 0; o < 2; o++) {
            xs[2 * k + o] = malloc(n * sizeof(double));
            test_laplace(ctx, kinds[k], ords[o]);
            test_ldpm(ctx, kinds[k], ords[o], xs[2 * k + o]);
            test_singular(ctx, kinds[k], ords[o]);
            test_indefinite(ctx, kinds[k], ords[o]);
        }
    /* All four backend/ordering pairs agree on the LDPM-like solution (each is within
     * 10·κ·η of x_true; κ ≈ 3e5 and η ≈ ε: 2·10·κ·ε ≈ 3e-9, rounded up to 1e-8). */
    double xm = max_abs(n, xs[0]);
    for (int k = 1; k < 4; k++) CHECK(max_abs_diff(n, xs[k], xs[0]) / xm < 1e-8);
    for (int k = 0; k < 4; k++) free(xs[k]);
    test_delaunay(ctx);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
