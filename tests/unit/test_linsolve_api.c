/* test_linsolve_api.c — the linear-solver interface: parsing, the AUTO rule, input
 * validation, the life-cycle errors and the residual check, every solve or only the first
 * of a factorization (include/lasr/linsolve.h). */
#include <math.h>
#include <string.h>

#include "lasr/linsolve.h"
#include "testlib.h"

/* 3×3 structurally nonsymmetric:  [4 1 0; 0 3 0; 2 0 5], x = (1, 2, 3) → b = (6, 6, 17).
 * CSC columns: col0 rows {0, 2}, col1 rows {0, 1}, col2 row {2}. */
static int64_t ns_p[4] = {0, 2, 4, 5}, ns_i[5] = {0, 2, 0, 1, 2};
static double ns_x[5] = {4, 2, 1, 3, 5};

/* 3×3 symmetric pattern, nonsymmetric values: [4 1 0; 2 4 1; 0 1 4] (a10 = 2 ≠ a01 = 1). */
static int64_t s_p[4] = {0, 2, 5, 7}, s_i[7] = {0, 1, 0, 1, 2, 1, 2};
static double s_x[7] = {4, 2, 1, 4, 1, 1, 4};

int main(void)
{
    lasr_ctx *ctx = NULL;
    if (lasr_ctx_create(&ctx) != LASR_OK) return 1;

    CHECK(lasr_linsolve_kind_parse("klu") == LASR_LINSOLVE_KLU);
    CHECK(lasr_linsolve_kind_parse("cholmod") == LASR_LINSOLVE_CHOLMOD);
    CHECK(lasr_linsolve_kind_parse("auto") == LASR_LINSOLVE_AUTO);
    CHECK(lasr_linsolve_kind_parse("umfpack") == -1);
    CHECK(lasr_linsolve_kind_parse(NULL) == -1);

    lasr_linsolve *ls = NULL;
    CHECK(lasr_linsolve_create(ctx, (lasr_linsolve_kind)7, &ls) == LASR_ERR_INPUT && ls == NULL);
    lasr_error_clear(ctx);
    lasr_linsolve_destroy(&ls); /* NULL-safe */

    /* AUTO: cholmod for a symmetric pattern, klu for a nonsymmetric one (auto.c). */
    lasr_csc ns = {3, ns_p, ns_i, ns_x};
    double b[3] = {6, 6, 17}, x[3] = {0, 0, 0};
    CHECK(lasr_linsolve_create(ctx, LASR_LINSOLVE_AUTO, &ls) == LASR_OK);
    CHECK(strcmp(lasr_linsolve_name(ls), "cholmod") == 0); /* provisional */
    CHECK(lasr_linsolve_analyze(ctx, ls, &ns) == LASR_OK);
    CHECK(strcmp(lasr_linsolve_name(ls), "klu") == 0);
    CHECK(lasr_linsolve_solve(ctx, ls, b, x) == LASR_ERR_INPUT); /* before factor */
    lasr_error_clear(ctx);
    CHECK(lasr_linsolve_factor(ctx, ls, &ns) == LASR_OK);
    CHECK(lasr_linsolve_solve(ctx, ls, b, x) == LASR_OK);
    /* 3×3 with integer data: exact to a few ulps. */
    CHECK_CLOSE(x[0], 1.0, 1e-14, 0);
    CHECK_CLOSE(x[1], 2.0, 1e-14, 0);
    CHECK_CLOSE(x[2], 3.0, 1e-14, 0);
    CHECK(lasr_linsolve_set_ordering(ctx, ls, LASR_LINSOLVE_ORDER_AMD) == LASR_ERR_INPUT);
    lasr_error_clear(ctx);
    lasr_linsolve_destroy(&ls);

    /* cholmod refuses a structurally nonsymmetric matrix (it would read half of it). */
    CHECK(lasr_linsolve_create(ctx, LASR_LINSOLVE_CHOLMOD, &ls) == LASR_OK);
    CHECK(lasr_linsolve_analyze(ctx, ls, &ns) == LASR_ERR_INPUT);
    CHECK(strstr(ctx->message, "symmetric") != NULL);
    lasr_error_clear(ctx);

    /* Numerically nonsymmetric on a symmetric pattern: cholmod factors the lower
     * triangle, and the residual check reports the wrong solution. */
    lasr_csc sy = {3, s_p, s_i, s_x};
    CHECK(lasr_linsolve_analyze(ctx, ls, &sy) == LASR_OK);
    CHECK(strcmp(lasr_linsolve_name(ls), "cholmod") == 0);
    CHECK(lasr_linsolve_factor(ctx, ls, &sy) == LASR_OK);
    double bs[3] = {1, 2, 3};
    CHECK(lasr_linsolve_solve(ctx, ls, bs, x) == LASR_ERR_NUMERIC);
    CHECK(strstr(ctx->message, "residual check") != NULL);
    lasr_error_clear(ctx);
    lasr_linsolve_destroy(&ls);
    /* klu solves the same matrix correctly: residual at rounding level. */
    CHECK(lasr_linsolve_create(ctx, LASR_LINSOLVE_KLU, &ls) == LASR_OK);
    CHECK(lasr_linsolve_analyze(ctx, ls, &sy) == LASR_OK);
    CHECK(lasr_linsolve_factor(ctx, ls, &sy) == LASR_OK);
    CHECK(lasr_linsolve_solve(ctx, ls, bs, x) == LASR_OK);
    double eta = 1, rel = 1;
    lasr_csc_residual(&sy, x, bs, &eta, &rel);
    CHECK(eta < 1e-15 && rel < 1e-14); /* a 3×3 LU: a few ε */

    /* Input validation: unsorted rows, out-of-range index, wrong nnz at factor. */
    int64_t bad_i[7] = {1, 0, 0, 1, 2, 1, 2};
    lasr_csc bad = {3, s_p, bad_i, s_x};
    CHECK(lasr_linsolve_analyze(ctx, ls, &bad) == LASR_ERR_INPUT);
    lasr_error_clear(ctx);
    int64_t oob_i[7] = {0, 1, 0, 1, 3, 1, 2};
    bad.rowind = oob_i;
    CHECK(lasr_linsolve_analyze(ctx, ls, &bad) == LASR_ERR_INPUT);
    lasr_error_clear(ctx);
    CHECK(lasr_linsolve_analyze(ctx, ls, &sy) == LASR_OK);
    CHECK(lasr_linsolve_factor(ctx, ls, &ns) == LASR_ERR_INPUT); /* nnz 5 ≠ 7 */
    lasr_error_clear(ctx);
    /* A NaN entry: rejected at the factorization (rcond NaN) or by the check, never
     * returned as a solution. */
    double nan_x[7] = {4, 2, 1, NAN, 1, 1, 4};
    lasr_csc nanm = {3, s_p, s_i, nan_x};
    int rc = lasr_linsolve_factor(ctx, ls, &nanm);
    if (rc == LASR_OK) rc = lasr_linsolve_solve(ctx, ls, bs, x);
    CHECK(rc == LASR_ERR_NUMERIC);
    lasr_error_clear(ctx);
    const lasr_linsolve_stats *st = lasr_linsolve_get_stats(ls);
    CHECK(st->analyses == 2 && st->solves >= 1 && st->t_factor >= 0);
    lasr_linsolve_destroy(&ls);
    CHECK(ls == NULL);

    /* With the check off, condest is refused (no copy of A) — documented. */
    CHECK(lasr_linsolve_create(ctx, LASR_LINSOLVE_CHOLMOD, &ls) == LASR_OK);
    lasr_linsolve_set_check(ls, 0);
    double spd_x[7] = {4, 1, 1, 4, 1, 1, 4};
    lasr_csc spd = {3, s_p, s_i, spd_x};
    CHECK(lasr_linsolve_analyze(ctx, ls, &spd) == LASR_OK);
    CHECK(lasr_linsolve_factor(ctx, ls, &spd) == LASR_OK);
    /* [4 1 0; 1 4 1; 0 1 4] x = (5, 6, 5) → x = (1, 1, 1). */
    double b1[3] = {5, 6, 5};
    CHECK(lasr_linsolve_solve(ctx, ls, b1, b1) == LASR_OK);
    CHECK_CLOSE(b1[0], 1.0, 1e-14, 0);
    CHECK_CLOSE(b1[1], 1.0, 1e-14, 0);
    CHECK(isnan(lasr_linsolve_get_stats(ls)->backward_error_last));
    double c1 = 0;
    CHECK(lasr_linsolve_condest(ctx, ls, &c1) == LASR_ERR_INPUT);
    lasr_error_clear(ctx);
    lasr_linsolve_destroy(&ls);

    /* check_every 0: the backward error is computed at the first solve after a
     * factorization only (the stats keep that value), then again after a refactorization. */
    CHECK(lasr_linsolve_create(ctx, LASR_LINSOLVE_CHOLMOD, &ls) == LASR_OK);
    lasr_linsolve_set_check_every(ls, 0);
    CHECK(lasr_linsolve_analyze(ctx, ls, &spd) == LASR_OK);
    CHECK(lasr_linsolve_factor(ctx, ls, &spd) == LASR_OK);
    double b2[3] = {5, 6, 5}, b3[3] = {0, 1, 0}; /* b3: a backward error unlike b2's (exact: 0) */
    CHECK(lasr_linsolve_solve(ctx, ls, b2, b2) == LASR_OK);
    const double eta1 = lasr_linsolve_get_stats(ls)->backward_error_last;
    CHECK(isfinite(eta1) && eta1 <= 1e-9);
    CHECK(lasr_linsolve_solve(ctx, ls, b3, b3) == LASR_OK);
    CHECK(memcmp(&eta1, &lasr_linsolve_get_stats(ls)->backward_error_last, sizeof eta1) == 0);
    CHECK(lasr_linsolve_factor(ctx, ls, &spd) == LASR_OK);
    double b4[3] = {0, 1, 0};
    CHECK(lasr_linsolve_solve(ctx, ls, b4, b4) == LASR_OK);
    CHECK(memcmp(&eta1, &lasr_linsolve_get_stats(ls)->backward_error_last, sizeof eta1) != 0);
    lasr_linsolve_destroy(&ls);

    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
