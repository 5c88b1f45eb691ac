/* block_matrix.c — a SUNMatrix of n dense b × b blocks on the diagonal (the Jacobian of
 * independent aggregates): the operations CVODE's linear-solver interface calls (clone,
 * zero, copy, A = cA + I, space), threaded over blocks with OpenMP when asked. */
#include "chem_impl.h"

#include <stdlib.h>
#include <string.h>
static SUNMatrix_ID bm_getid(SUNMatrix A)
{
    (void)A;
    return SUNMATRIX_CUSTOM;
}

static void bm_destroy(SUNMatrix A)
{
    if (!A)
        return;
    if (A->content) {
        free(BM(A)->data);
        free(A->content);
    }
    SUNMatFreeEmpty(A);
}

static SUNMatrix bm_clone(SUNMatrix A)
{
    return lasr_block_mat_new(A->sunctx, BM(A)->n, BM(A)->b, BM(A)->threads);
}

static int bm_zero(SUNMatrix A)
{
    memset(BM(A)->data, 0, (size_t)(BM(A)->n * BM(A)->b * BM(A)->b) * sizeof(double));
    return 0;
}

static int bm_copy(SUNMatrix A, SUNMatrix B)
{
    memcpy(BM(B)->data, BM(A)->data, (size_t)(BM(A)->n * BM(A)->b * BM(A)->b) * sizeof(double));
    return 0;
}

/* A = c A + I */
static int bm_scaleaddi(realtype c, SUNMatrix A)
{
    int64_t n = BM(A)->n;
    int b = BM(A)->b, bb = b * b, nt = BM(A)->threads;
    double *d = BM(A)->data;
    (void)nt;
#pragma omp parallel for num_threads(nt) schedule(static) if (nt > 1 && n > PAR_MIN)
    for (int64_t i = 0; i < n; i++)
        for (int k = 0; k < bb; k++)
            d[i * bb + k] = c * d[i * bb + k] + (k % (b + 1) == 0 ? 1.0 : 0.0);
    return 0;
}

static int bm_space(SUNMatrix A, long *lrw, long *liw)
{
    *lrw = (long)(BM(A)->n * BM(A)->b * BM(A)->b);
    *liw = 2;
    return 0;
}

SUNMatrix lasr_block_mat_new(SUNContext sunctx, int64_t n, int b, int threads)
{
    SUNMatrix A = SUNMatNewEmpty(sunctx);
    if (!A)
        return NULL;
    lasr_block_mat *c = calloc(1, sizeof *c);
    if (!c) {
        SUNMatFreeEmpty(A);
        return NULL;
    }
    A->content = c;
    c->n = n;
    c->b = b;
    c->threads = threads;
    c->data = calloc((size_t)(n * b * b), sizeof(double));
    A->ops->getid = bm_getid;
    A->ops->clone = bm_clone;
    A->ops->destroy = bm_destroy;
    A->ops->zero = bm_zero;
    A->ops->copy = bm_copy;
    A->ops->scaleaddi = bm_scaleaddi;
    A->ops->space = bm_space;
    if (!c->data) {
        bm_destroy(A);
        return NULL;
    }
    return A;
}
