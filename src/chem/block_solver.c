/* block_solver.c — the exact direct solver of a block matrix (chem_impl.h): setup replaces
 * every block of M = I − γJ by M⁻¹ (closed forms for 1 × 1 and 2 × 2, Gauss–Jordan
 * elimination with partial pivoting up to LASR_ASR_MAX_STATE), solve forms x = M⁻¹b block by
 * block.  O(n b³), no fill, no ordering; a singular or non-finite block is a recoverable
 * failure, so CVODE retries with a smaller step. */
#include "chem_impl.h"
#include "lasr/asr_model.h"

#include <math.h>
#include <nvector/nvector_serial.h>

static SUNLinearSolver_Type bs_gettype(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID bs_getid(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}

/* In-place inverse of one b × b row-major block by Gauss–Jordan elimination with partial
 * pivoting (b ≤ LASR_ASR_MAX_STATE); 1 if singular. */
static int invert_block(double *a, int b)
{
    double m[LASR_ASR_MAX_STATE][2 * LASR_ASR_MAX_STATE];
    for (int r = 0; r < b; r++)
        for (int c = 0; c < 2 * b; c++)
            m[r][c] = c < b ? a[r * b + c] : (c - b == r ? 1.0 : 0.0);
    for (int k = 0; k < b; k++) {
        int p = k;
        for (int r = k + 1; r < b; r++)
            if (fabs(m[r][k]) > fabs(m[p][k]))
                p = r;
        if (!(fabs(m[p][k]) > 0.0) || !isfinite(m[p][k]))
            return 1;
        for (int c = 0; c < 2 * b; c++) {
            double t = m[k][c];
            m[k][c] = m[p][c];
            m[p][c] = t;
        }
        double inv = 1.0 / m[k][k];
        for (int c = 0; c < 2 * b; c++)
            m[k][c] *= inv;
        for (int r = 0; r < b; r++) {
            if (r == k || m[r][k] == 0.0)
                continue;
            double f = m[r][k];
            for (int c = 0; c < 2 * b; c++)
                m[r][c] -= f * m[k][c];
        }
    }
    for (int r = 0; r < b; r++)
        for (int c = 0; c < b; c++)
            a[r * b + c] = m[r][b + c];
    return 0;
}

/* Replace every block of A = I − γJ by its inverse: closed forms for 1 × 1 and 2 × 2 (the
 * common models), Gauss–Jordan above. */
static int bs_setup(SUNLinearSolver S, SUNMatrix A)
{
    (void)S;
    int64_t n = BM(A)->n;
    int nt = BM(A)->threads, bad = 0;
    double *d = BM(A)->data;
    (void)nt;
    if (BM(A)->b == 1) {
#pragma omp parallel for num_threads(nt) schedule(static) reduction(| : bad) if (nt > 1 && n > PAR_MIN)
        for (int64_t i = 0; i < n; i++) {
            if (!(fabs(d[i]) > 0.0) || !isfinite(d[i]))
                bad = 1;
            d[i] = 1.0 / d[i];
        }
        return bad ? SUNLS_PACKAGE_FAIL_REC : 0;
    }
    const int bsz = BM(A)->b;
    if (bsz > 2) {
#pragma omp parallel for num_threads(nt) schedule(static) reduction(| : bad) if (nt > 1 && n > PAR_MIN)
        for (int64_t i = 0; i < n; i++)
            bad |= invert_block(d + (int64_t)bsz * bsz * i, bsz);
        return bad ? SUNLS_PACKAGE_FAIL_REC : 0;
    }
#pragma omp parallel for num_threads(nt) schedule(static) reduction(| : bad) if (nt > 1 && n > PAR_MIN)
    for (int64_t i = 0; i < n; i++) {
        double *a = d + 4 * i;
        double det = a[0] * a[3] - a[1] * a[2];
        if (!(fabs(det) > 0.0) || !isfinite(det))
            bad = 1;
        double inv = 1.0 / det, a0 = a[0];
        a[0] = a[3] * inv;
        a[1] = -a[1] * inv;
        a[2] = -a[2] * inv;
        a[3] = a0 * inv;
    }
    return bad ? SUNLS_PACKAGE_FAIL_REC : 0;
}

static int bs_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector bvec, realtype tol)
{
    (void)S;
    (void)tol;
    int64_t n = BM(A)->n;
    int nt = BM(A)->threads;
    const double *d = BM(A)->data, *b = N_VGetArrayPointer(bvec);
    double *xv = N_VGetArrayPointer(x);
    (void)nt;
    if (BM(A)->b == 1) {
#pragma omp parallel for num_threads(nt) schedule(static) if (nt > 1 && n > PAR_MIN)
        for (int64_t i = 0; i < n; i++)
            xv[i] = d[i] * b[i];
        return 0;
    }
    const int bsz = BM(A)->b;
    if (bsz > 2) {
#pragma omp parallel for num_threads(nt) schedule(static) if (nt > 1 && n > PAR_MIN)
        for (int64_t i = 0; i < n; i++) {
            const double *a = d + (int64_t)bsz * bsz * i, *bi = b + (int64_t)bsz * i;
            double *xi = xv + (int64_t)bsz * i;
            for (int r = 0; r < bsz; r++) {
                double acc = 0.0;
                for (int c = 0; c < bsz; c++)
                    acc += a[r * bsz + c] * bi[c];
                xi[r] = acc;
            }
        }
        return 0;
    }
#pragma omp parallel for num_threads(nt) schedule(static) if (nt > 1 && n > PAR_MIN)
    for (int64_t i = 0; i < n; i++) {
        const double *a = d + 4 * i;
        double b0 = b[2 * i], b1 = b[2 * i + 1];
        xv[2 * i] = a[0] * b0 + a[1] * b1;
        xv[2 * i + 1] = a[2] * b0 + a[3] * b1;
    }
    return 0;
}

static sunindextype bs_lastflag(SUNLinearSolver S)
{
    (void)S;
    return 0;
}

static int bs_free(SUNLinearSolver S)
{
    SUNLinSolFreeEmpty(S);
    return 0;
}

SUNLinearSolver lasr_block_solver_new(SUNContext sunctx)
{
    SUNLinearSolver S = SUNLinSolNewEmpty(sunctx);
    if (!S)
        return NULL;
    S->ops->gettype = bs_gettype;
    S->ops->getid = bs_getid;
    S->ops->setup = bs_setup;
    S->ops->solve = bs_solve;
    S->ops->lastflag = bs_lastflag;
    S->ops->free = bs_free;
    return S;
}
