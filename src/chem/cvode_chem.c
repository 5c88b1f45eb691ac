/* cvode_chem.c — CVODE adapter of the per-aggregate ASR kinetics (asr.md §8).
 *
 * One CVODE instance (SUNDIALS 6.4.1) integrates the states of all aggregates with BDF
 * and Newton.  The model's Jacobian is block diagonal (b × b per aggregate, b = 1 or 2),
 * given analytically.  Two linear solvers:
 *   block  a custom SUNMatrix holding the n blocks and a custom SUNLinearSolver that
 *          inverts each block of I − γJ exactly (O(n), no fill, no ordering);
 *   klu    a SUNSparseMatrix (CSC) with the fixed pattern of the full blocks, refilled at
 *          every Jacobian evaluation (SUNMatZero clears the pattern), factorised by
 *          SUNLinSol_KLU with AMD ordering.
 * Constraints y ≥ 0 (CVodeSetConstraints: s ≥ 0, M_i ≥ 0; s ≤ 1 is the model's cap),
 * a vector absolute tolerance from the model, CVodeSetMaxStep ≤ the output interval.
 * Table breakpoints of the environment: CVodeSetStopTime there and CVodeReInit, so that
 * BDF does not carry its history across a kink of the right-hand side.
 * Independent variable τ = √t (days^½): every aggregate starts with an infinite
 * reaction rate (α ∝ √t, the parabolic law), so in t the imbibed water grows like t^{3/2}
 * with unbounded second derivative and BDF needs a geometric ladder of tiny steps from
 * t = 0 (88 of 354 steps of chem_ctp_38C fell in the first week).  In τ the solution is
 * analytic at the start (s = cτ², α a power series in τ): dy/dτ = 2τ f(τ², y), Jacobian
 * 2τ J.  Output and break times are exact in t (τ = √t is only the integration variable);
 * the maximum step in t is imposed as CVodeSetMaxStep(√(t_b + Δt_max) − √t_b) at the end
 * t_b of each stretch, which bounds every t-step of that stretch.  Every CVODE
 * return value is checked; failures name the flag (CVodeGetReturnFlagName) and the time.
 */
#include "lasr/chem.h"

#include <cvode/cvode.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

struct lasr_chem {
    lasr_chem_config cfg;
    const lasr_env *env;
    int64_t n;
    int b;
    double *D, *aux, *blk; /* blk: n b² Jacobian blocks (KLU path only) */
    double t, tau;          /* current time (days) and the integration variable √t */
    SUNContext sunctx;
    void *cv;
    N_Vector y, atolv, constr;
    SUNMatrix A;
    SUNLinearSolver LS;
    lasr_chem_stats base; /* statistics of the CVODE runs before the last ReInit */
};

/* ---- the block-diagonal matrix and its exact solver ------------------------------ */

typedef struct {
    int64_t n;
    int b;
    double *data; /* n b² values, row-major per block */
} block_mat;

#define BM(A) ((block_mat *)(A)->content)

static SUNMatrix block_mat_new(SUNContext sunctx, int64_t n, int b);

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

static SUNMatrix bm_clone(SUNMatrix A) { return block_mat_new(A->sunctx, BM(A)->n, BM(A)->b); }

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
    int b = BM(A)->b, bb = b * b;
    double *d = BM(A)->data;
    for (int64_t i = 0; i < n * bb; i++)
        d[i] *= c;
    for (int64_t i = 0; i < n; i++)
        for (int k = 0; k < b; k++)
            d[i * bb + k * b + k] += 1.0;
    return 0;
}

static int bm_space(SUNMatrix A, long *lrw, long *liw)
{
    *lrw = (long)(BM(A)->n * BM(A)->b * BM(A)->b);
    *liw = 2;
    return 0;
}

static SUNMatrix block_mat_new(SUNContext sunctx, int64_t n, int b)
{
    SUNMatrix A = SUNMatNewEmpty(sunctx);
    if (!A)
        return NULL;
    block_mat *c = calloc(1, sizeof *c);
    if (!c) {
        SUNMatFreeEmpty(A);
        return NULL;
    }
    A->content = c;
    c->n = n;
    c->b = b;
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

/* Replace every block of A = I − γJ by its inverse. */
static int bs_setup(SUNLinearSolver S, SUNMatrix A)
{
    (void)S;
    int64_t n = BM(A)->n;
    double *d = BM(A)->data;
    if (BM(A)->b == 1) {
        for (int64_t i = 0; i < n; i++) {
            if (!(fabs(d[i]) > 0.0) || !isfinite(d[i]))
                return SUNLS_PACKAGE_FAIL_REC;
            d[i] = 1.0 / d[i];
        }
        return 0;
    }
    for (int64_t i = 0; i < n; i++) {
        double *a = d + 4 * i;
        double det = a[0] * a[3] - a[1] * a[2];
        if (!(fabs(det) > 0.0) || !isfinite(det))
            return SUNLS_PACKAGE_FAIL_REC;
        double inv = 1.0 / det, a0 = a[0];
        a[0] = a[3] * inv;
        a[1] = -a[1] * inv;
        a[2] = -a[2] * inv;
        a[3] = a0 * inv;
    }
    return 0;
}

static int bs_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector bvec, realtype tol)
{
    (void)S;
    (void)tol;
    int64_t n = BM(A)->n;
    const double *d = BM(A)->data, *b = NV_DATA_S(bvec);
    double *xv = NV_DATA_S(x);
    if (BM(A)->b == 1) {
        for (int64_t i = 0; i < n; i++)
            xv[i] = d[i] * b[i];
        return 0;
    }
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

static SUNLinearSolver block_solver_new(SUNContext sunctx)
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

/* Weighted max norm max_i |x_i w_i|, installed in place of the WRMS norm when
 * cfg.norm_max is set.  The RMS over all states divides one aggregate's error by √(n b):
 * with 1e4 aggregates a single one may be 100 times off its tolerance and pass (measured:
 * a 12 mm aggregate at 90 °C overshot its equilibrium water by 1.4e-4 at rtol 1e-6).  The
 * aggregates are independent, so each one is held to its own tolerance. */
static realtype wmax_norm(N_Vector x, N_Vector w)
{
    const double *xv = NV_DATA_S(x), *wv = NV_DATA_S(w);
    double m = 0.0;
    for (sunindextype i = 0, n = NV_LENGTH_S(x); i < n; i++) {
        double v = fabs(xv[i] * wv[i]);
        m = v > m ? v : m;
    }
    return m;
}

/* ---- CVODE callbacks ------------------------------------------------------------- */

/* dy/dτ = 2τ f(τ², y) */
static int rhs_cb(realtype tau, N_Vector y, N_Vector ydot, void *user)
{
    lasr_chem *c = user;
    lasr_asr_env e;
    lasr_env_at(c->env, tau * tau, &e);
    double *yd = NV_DATA_S(ydot);
    c->cfg.ops->rhs(c->cfg.par, &e, c->n, c->aux, NV_DATA_S(y), yd);
    for (int64_t i = 0, N = c->n * c->b; i < N; i++)
        yd[i] *= 2.0 * tau;
    return 0;
}

static int jac_block_cb(realtype tau, N_Vector y, N_Vector fy, SUNMatrix J, void *user,
                        N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)fy, (void)t1, (void)t2, (void)t3;
    lasr_chem *c = user;
    lasr_asr_env e;
    lasr_env_at(c->env, tau * tau, &e);
    double *d = BM(J)->data;
    c->cfg.ops->jac(c->cfg.par, &e, c->n, c->aux, NV_DATA_S(y), d);
    for (int64_t i = 0, N = c->n * c->b * c->b; i < N; i++)
        d[i] *= 2.0 * tau;
    return 0;
}

static int jac_klu_cb(realtype tau, N_Vector y, N_Vector fy, SUNMatrix J, void *user,
                      N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)fy, (void)t1, (void)t2, (void)t3;
    lasr_chem *c = user;
    lasr_asr_env e;
    lasr_env_at(c->env, tau * tau, &e);
    int b = c->b, bb = b * b;
    c->cfg.ops->jac(c->cfg.par, &e, c->n, c->aux, NV_DATA_S(y), c->blk);
    /* CSC of the full blocks: column j = b i + col holds rows b i .. b i + b − 1. */
    sunindextype *ptr = SUNSparseMatrix_IndexPointers(J), *row = SUNSparseMatrix_IndexValues(J);
    double *val = SUNSparseMatrix_Data(J);
    int64_t N = c->n * b;
    for (int64_t j = 0; j <= N; j++)
        ptr[j] = (sunindextype)(b * j);
    for (int64_t i = 0; i < c->n; i++)
        for (int col = 0; col < b; col++) {
            int64_t k = (b * i + col) * b;
            for (int r = 0; r < b; r++) {
                row[k + r] = (sunindextype)(b * i + r);
                val[k + r] = 2.0 * tau * c->blk[i * bb + r * b + col];
            }
        }
    return 0;
}

/* ---- life cycle ------------------------------------------------------------------ */

/* CVODE's own messages are silenced: every failure comes back as a flag, which
 * lasr_chem_advance reports by name (kernels and adapters print nothing). */
static void silent_err(int code, const char *module, const char *function, char *msg, void *user)
{
    (void)code, (void)module, (void)function, (void)msg, (void)user;
}

static int cv_fail(lasr_ctx *ctx, const char *what, int flag, double t)
{
    char *name = CVodeGetReturnFlagName(flag);
    int rc = lasr_error(ctx, LASR_ERR_NUMERIC, "chemistry: %s failed at t = %.6g d: %s (%d)", what,
                        t, name ? name : "?", flag);
    free(name);
    return rc;
}

int lasr_chem_create(lasr_ctx *ctx, const lasr_chem_config *cfg, const lasr_env *env, int64_t n,
                     const double *D, lasr_chem **out)
{
    *out = NULL;
    if (n < 1)
        return lasr_error(ctx, LASR_ERR_INPUT, "chemistry: no aggregates to integrate");
    if (!(cfg->rtol > 0.0) || !(cfg->atol > 0.0))
        return lasr_error(ctx, LASR_ERR_INPUT, "chemistry: tolerances must be positive");
    lasr_chem *c = calloc(1, sizeof *c);
    if (!c)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory creating the chemistry");
    c->cfg = *cfg;
    c->env = env;
    c->n = n;
    c->b = cfg->ops->n_state(cfg->par);
    int rc = LASR_OK, flag = 0;
    int64_t N = n * c->b;
    c->D = malloc((size_t)n * sizeof(double));
    c->aux = malloc((size_t)(n * cfg->ops->n_aux + 1) * sizeof(double));
    if (cfg->jacobian == LASR_CHEM_JAC_KLU)
        c->blk = malloc((size_t)(n * c->b * c->b) * sizeof(double));
    if (!c->D || !c->aux || (cfg->jacobian == LASR_CHEM_JAC_KLU && !c->blk)) {
        rc = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for %lld aggregates", (long long)n);
        goto fail;
    }
    memcpy(c->D, D, (size_t)n * sizeof(double));
    cfg->ops->prepare(cfg->par, n, c->D, c->aux);

    if (SUNContext_Create(NULL, &c->sunctx) != 0) {
        rc = lasr_error(ctx, LASR_ERR_INTERNAL, "chemistry: SUNContext_Create failed");
        goto fail;
    }
    c->y = N_VNew_Serial((sunindextype)N, c->sunctx);
    c->atolv = N_VNew_Serial((sunindextype)N, c->sunctx);
    c->constr = N_VNew_Serial((sunindextype)N, c->sunctx);
    if (!c->y || !c->atolv || !c->constr) {
        rc = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for %lld chemistry states", (long long)N);
        goto fail;
    }
    if (cfg->norm_max)
        c->y->ops->nvwrmsnorm = wmax_norm; /* cloned into every CVODE work vector */
    cfg->ops->initial(cfg->par, n, c->aux, NV_DATA_S(c->y));
    cfg->ops->abstol(cfg->par, cfg->atol, n, c->aux, NV_DATA_S(c->atolv));
    N_VConst(1.0, c->constr); /* every state >= 0 */

    c->cv = CVodeCreate(CV_BDF, c->sunctx);
    if (!c->cv) {
        rc = lasr_error(ctx, LASR_ERR_NOMEM, "chemistry: CVodeCreate failed");
        goto fail;
    }
    c->t = c->tau = 0.0;
    if ((flag = CVodeInit(c->cv, rhs_cb, 0.0, c->y)) < 0) {
        rc = cv_fail(ctx, "CVodeInit", flag, 0.0);
        goto fail;
    }
    if ((flag = CVodeSVtolerances(c->cv, cfg->rtol, c->atolv)) < 0 ||
        (flag = CVodeSetUserData(c->cv, c)) < 0 ||
        (flag = CVodeSetErrHandlerFn(c->cv, silent_err, NULL)) < 0 ||
        (flag = CVodeSetConstraints(c->cv, c->constr)) < 0 ||
        (flag = CVodeSetMaxNumSteps(c->cv, cfg->max_steps > 0 ? (long)cfg->max_steps : 100000)) < 0) {
        rc = cv_fail(ctx, "CVODE set-up", flag, 0.0);
        goto fail;
    }
    if (cfg->jacobian == LASR_CHEM_JAC_KLU) {
        int64_t nnz = n * c->b * c->b;
        c->A = SUNSparseMatrix((sunindextype)N, (sunindextype)N, (sunindextype)nnz, CSC_MAT,
                               c->sunctx);
        if (c->A)
            c->LS = SUNLinSol_KLU(c->y, c->A, c->sunctx);
        if (!c->A || !c->LS) {
            rc = lasr_error(ctx, LASR_ERR_NOMEM, "chemistry: cannot create the KLU solver");
            goto fail;
        }
        if (SUNLinSol_KLUSetOrdering(c->LS, 0) != 0) { /* 0 = AMD */
            rc = lasr_error(ctx, LASR_ERR_INTERNAL, "chemistry: SUNLinSol_KLUSetOrdering failed");
            goto fail;
        }
    } else {
        c->A = block_mat_new(c->sunctx, n, c->b);
        c->LS = c->A ? block_solver_new(c->sunctx) : NULL;
        if (!c->A || !c->LS) {
            rc = lasr_error(ctx, LASR_ERR_NOMEM, "chemistry: cannot create the block solver");
            goto fail;
        }
    }
    if ((flag = CVodeSetLinearSolver(c->cv, c->LS, c->A)) < 0 ||
        (flag = CVodeSetJacFn(c->cv, cfg->jacobian == LASR_CHEM_JAC_KLU ? jac_klu_cb
                                                                         : jac_block_cb)) < 0) {
        char *name = CVodeGetLinReturnFlagName(flag);
        rc = lasr_error(ctx, LASR_ERR_INTERNAL, "chemistry: linear solver set-up failed: %s (%d)",
                        name ? name : "?", flag);
        free(name);
        goto fail;
    }
    *out = c;
    return LASR_OK;
fail:
    lasr_chem_destroy(&c);
    return rc;
}

void lasr_chem_destroy(lasr_chem **cp)
{
    if (!cp || !*cp)
        return;
    lasr_chem *c = *cp;
    if (c->cv)
        CVodeFree(&c->cv);
    if (c->LS)
        SUNLinSolFree(c->LS);
    if (c->A)
        SUNMatDestroy(c->A);
    if (c->y)
        N_VDestroy(c->y);
    if (c->atolv)
        N_VDestroy(c->atolv);
    if (c->constr)
        N_VDestroy(c->constr);
    if (c->sunctx)
        SUNContext_Free(&c->sunctx);
    free(c->D);
    free(c->aux);
    free(c->blk);
    free(c);
    *cp = NULL;
}

static void current_stats(const lasr_chem *c, lasr_chem_stats *st)
{
    long v;
    memset(st, 0, sizeof *st);
    if (CVodeGetNumSteps(c->cv, &v) == CV_SUCCESS)
        st->nst = v;
    if (CVodeGetNumRhsEvals(c->cv, &v) == CV_SUCCESS)
        st->nfe = v;
    if (CVodeGetNumNonlinSolvIters(c->cv, &v) == CV_SUCCESS)
        st->nni = v;
    if (CVodeGetNumNonlinSolvConvFails(c->cv, &v) == CV_SUCCESS)
        st->ncfn = v;
    if (CVodeGetNumErrTestFails(c->cv, &v) == CV_SUCCESS)
        st->netf = v;
    if (CVodeGetNumLinSolvSetups(c->cv, &v) == CV_SUCCESS)
        st->nsetups = v;
    if (CVodeGetNumJacEvals(c->cv, &v) == CV_SUCCESS)
        st->njev = v;
}

void lasr_chem_get_stats(const lasr_chem *c, lasr_chem_stats *st)
{
    lasr_chem_stats cur;
    current_stats(c, &cur);
    st->nst = c->base.nst + cur.nst;
    st->nfe = c->base.nfe + cur.nfe;
    st->nni = c->base.nni + cur.nni;
    st->ncfn = c->base.ncfn + cur.ncfn;
    st->netf = c->base.netf + cur.netf;
    st->nsetups = c->base.nsetups + cur.nsetups;
    st->njev = c->base.njev + cur.njev;
    st->nreinit = c->base.nreinit;
}

int lasr_chem_reinit(lasr_ctx *ctx, lasr_chem *c)
{
    lasr_chem_stats cur;
    current_stats(c, &cur);
    c->base.nst += cur.nst;
    c->base.nfe += cur.nfe;
    c->base.nni += cur.nni;
    c->base.ncfn += cur.ncfn;
    c->base.netf += cur.netf;
    c->base.nsetups += cur.nsetups;
    c->base.njev += cur.njev;
    c->base.nreinit++;
    int flag = CVodeReInit(c->cv, c->tau, c->y);
    return flag < 0 ? cv_fail(ctx, "CVodeReInit", flag, c->t) : LASR_OK;
}

int lasr_chem_set_state(lasr_ctx *ctx, lasr_chem *c, double t_days, const double *state,
                        const lasr_chem_stats *st)
{
    if (!(t_days >= 0.0) || !isfinite(t_days))
        return lasr_error(ctx, LASR_ERR_INPUT, "chemistry: restart time %g is not a time", t_days);
    for (int64_t i = 0; i < c->n * c->b; i++)
        if (!isfinite(state[i]))
            return lasr_error(ctx, LASR_ERR_INPUT,
                              "chemistry: restart state of aggregate %lld is not finite",
                              (long long)(i / c->b));
    memcpy(NV_DATA_S(c->y), state, (size_t)(c->n * c->b) * sizeof(double));
    c->t = t_days;
    c->tau = sqrt(t_days);
    /* ReInit zeroes CVODE's counters: the saved totals become the base. */
    c->base = *st;
    int flag = CVodeReInit(c->cv, c->tau, c->y);
    return flag < 0 ? cv_fail(ctx, "CVodeReInit", flag, c->t) : LASR_OK;
}

int lasr_chem_advance(lasr_ctx *ctx, lasr_chem *c, double t_out)
{
    int rc;
    if (!(t_out > c->t))
        return lasr_error(ctx, LASR_ERR_INTERNAL, "chemistry: output time %g is not after %g",
                          t_out, c->t);
    while (c->t < t_out) {
        double tb = lasr_env_next_break(c->env, c->t);
        double target = fmin(t_out, tb);
        if (sqrt(target) - c->tau <= 1e-12 * fmax(1.0, sqrt(target))) {
            /* Closer than CVODE can step (CV_TOO_CLOSE): the state moves by O(1e-12 rate). */
            c->t = target;
            c->tau = sqrt(target);
            continue;
        }
        double tau_target = sqrt(target);
        int flag = CVodeSetStopTime(c->cv, tau_target);
        if (flag < 0)
            return cv_fail(ctx, "CVodeSetStopTime", flag, c->t);
        if (c->cfg.max_step_days > 0.0 &&
            (flag = CVodeSetMaxStep(c->cv, sqrt(target + c->cfg.max_step_days) - tau_target)) < 0)
            return cv_fail(ctx, "CVodeSetMaxStep", flag, c->t);
        realtype tret = c->tau;
        flag = CVode(c->cv, tau_target, c->y, &tret, CV_NORMAL);
        if (flag < 0) {
            /* y holds the solution at tret, the last time CVODE reached successfully. */
            c->tau = tret;
            c->t = tret * tret;
            return cv_fail(ctx, "CVode", flag, c->t);
        }
        c->tau = tau_target;
        c->t = target;
        for (int64_t i = 0; i < c->n * c->b; i++)
            if (!isfinite(NV_DATA_S(c->y)[i]))
                return lasr_error(ctx, LASR_ERR_NUMERIC,
                                  "chemistry: non-finite state of aggregate %lld at t = %.6g d",
                                  (long long)(i / c->b), target);
        /* A kink of the environment: restart BDF from order 1 past it. */
        if (target == tb && (rc = lasr_chem_reinit(ctx, c)) != LASR_OK)
            return rc;
    }
    return LASR_OK;
}

double lasr_chem_time(const lasr_chem *c) { return c->t; }
int64_t lasr_chem_n(const lasr_chem *c) { return c->n; }
int lasr_chem_n_state(const lasr_chem *c) { return c->b; }
const double *lasr_chem_state(const lasr_chem *c) { return NV_DATA_S(c->y); }

void lasr_chem_observe(const lasr_chem *c, double *alpha, double *M_kg, double *dD_mm)
{
    lasr_asr_env e;
    lasr_env_at(c->env, c->t, &e);
    c->cfg.ops->observe(c->cfg.par, &e, c->n, c->D, c->aux, NV_DATA_S(c->y), alpha, M_kg, dD_mm);
}
