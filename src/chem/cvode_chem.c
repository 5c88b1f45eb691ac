/* cvode_chem.c — CVODE adapter of the per-aggregate ASR kinetics (asr.md §8).
 *
 * One CVODE instance (SUNDIALS 6.4.1) integrates the states of all aggregates with BDF
 * and Newton.  The model's Jacobian is block diagonal (b × b per aggregate,
 * 1 ≤ b ≤ LASR_ASR_MAX_STATE), given analytically.  Two linear solvers:
 *   block  a custom SUNMatrix holding the n blocks (block_matrix.c) and a custom
 *          SUNLinearSolver that inverts each block of I − γJ exactly (block_solver.c);
 *   klu    a SUNSparseMatrix (CSC) with the fixed pattern of the full blocks, refilled at
 *          every Jacobian evaluation (SUNMatZero clears the pattern), factorised by
 *          SUNLinSol_KLU with AMD ordering.
 * Constraints y ≥ 0 (CVodeSetConstraints: s ≥ 0, M_i ≥ 0; s ≤ 1 is the model's cap),
 * a vector absolute tolerance from the model (error weights in one pass, CVodeWFtolerances),
 * an optional CVodeSetMaxStep.
 * Table breakpoints of the environment: CVodeSetStopTime there and CVodeReInit, so that
 * BDF does not carry its history across a kink of the right-hand side.  Output times:
 * exact stops, or (cfg.output_interp) CVODE steps past them and returns its interpolant
 * at t_out (CV_NORMAL), so that dense outputs or coupling steps cost no extra steps.
 * Vector operations: our own (chem_vector.c; the distribution's SUNDIALS is built without
 * optimisation), optionally threaded with OpenMP (cfg.threads, SUNDIALS'
 * OpenMP vector for the storage), bitwise identical for any thread count.
 * Independent variable τ = √t (days^½): every aggregate starts with an infinite
 * reaction rate (α ∝ √t, the parabolic law), so in t the imbibed water grows like t^{3/2}
 * with unbounded second derivative and BDF needs a geometric ladder of tiny steps from
 * t = 0 (models/README.md "Numerics worth knowing").  In τ the solution is
 * analytic at the start (s = cτ², α a power series in τ): dy/dτ = 2τ f(τ², y), Jacobian
 * 2τ J.  Output and break times are exact in t (τ = √t is only the integration variable);
 * the maximum step in t is imposed as CVodeSetMaxStep(√(t_b + Δt_max) − √t_b) at the end
 * t_b of each stretch, which bounds every t-step of that stretch (with interpolated
 * outputs the last step of a stretch may end past t_b, still within that bound in τ).  Every CVODE
 * return value is checked; failures name the flag (CVodeGetReturnFlagName) and the time.
 */
#include "lasr/chem.h"

#include "chem_impl.h"

#include <cvode/cvode.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#ifdef LASR_HAVE_NVECOPENMP
#include <nvector/nvector_openmp.h>
#endif
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

/* A stop time in τ (days^½) that no run reaches (t = 1e100 days). */
#define NO_STOP_TAU 1e50

struct lasr_chem {
    lasr_chem_config cfg;
    const lasr_env *env;
    int64_t n;
    int b, threads;
    double *D, *aux, *blk; /* blk: n b² Jacobian blocks (KLU path only) */
    double t, tau;          /* current time (days) and the integration variable √t */
    SUNContext sunctx;
    void *cv;
    N_Vector y, atolv, constr;
    SUNMatrix A;
    SUNLinearSolver LS;
    lasr_chem_stats base; /* statistics of the CVODE runs before the last ReInit */
};

/* Error weights w_i = 1/(rtol |y_i| + atol_i) in one pass (CVodeWFtolerances), the same
 * arithmetic as CVODE's vector-tolerance weights, which take five passes (abs, scale, add,
 * min, inverse).  A weight that is not positive and finite fails the step like CVODE's. */
static int ewt_cb(N_Vector y, N_Vector ewt, void *user)
{
    const lasr_chem *c = user;
    const double *yv = N_VGetArrayPointer(y), *av = N_VGetArrayPointer(c->atolv);
    double *wv = N_VGetArrayPointer(ewt), rtol = c->cfg.rtol;
    int64_t n = c->n * c->b;
    int nt = c->threads, bad = 0;
    (void)nt;
#pragma omp parallel for num_threads(nt) schedule(static) reduction(| : bad) if (nt > 1 && n > PAR_MIN)
    for (int64_t i = 0; i < n; i++) {
        double d = rtol * fabs(yv[i]) + av[i];
        if (!(d > 0.0))
            bad = 1;
        wv[i] = 1.0 / d;
    }
    return bad ? -1 : 0;
}

/* ---- CVODE callbacks ------------------------------------------------------------- */

/* The model statuses of the kernel slices are reduced by min over the codes 0 (ok),
 * −1 (recoverable) and −2 (fatal), so that the worst slice decides. */
static int st_worse(int worst, int st)
{
    int code = st < 0 ? -2 : st > 0 ? -1 : 0;
    return code < worst ? code : worst;
}

/* CVODE's convention: 0 ok, > 0 recoverable (retry with a smaller step), < 0 fatal. */
static int cv_status(int worst) { return worst == -2 ? -1 : worst == -1 ? 1 : 0; }

/* dy/dτ = 2τ f(τ², y), by slices of KERNEL_CHUNK aggregates: the factor 2τ is applied
 * while the slice is still in cache, and the slices are the unit of the threads (the
 * model is per aggregate, so slicing does not change a single bit). */
#define KERNEL_CHUNK 512
static int rhs_cb(realtype tau, N_Vector y, N_Vector ydot, void *user)
{
    lasr_chem *c = user;
    lasr_asr_env e;
    lasr_env_at(c->env, tau * tau, &e);
    const double *yv = N_VGetArrayPointer(y);
    double *yd = N_VGetArrayPointer(ydot), f = 2.0 * tau;
    int64_t nch = (c->n + KERNEL_CHUNK - 1) / KERNEL_CHUNK;
    int b = c->b, na = c->cfg.ops->n_aux, nt = c->threads, worst = 0;
    (void)nt;
#pragma omp parallel for num_threads(nt) schedule(static) reduction(min : worst) if (nt > 1 && nch > 1)
    for (int64_t k = 0; k < nch; k++) {
        int64_t i0 = k * KERNEL_CHUNK, m = c->n - i0 < KERNEL_CHUNK ? c->n - i0 : KERNEL_CHUNK;
        double *ydk = yd + i0 * b;
        int st = c->cfg.ops->rhs(c->cfg.par, &e, m, c->aux + i0 * na, yv + i0 * b, ydk);
        worst = st_worse(worst, st);
        for (int64_t i = 0; i < m * b; i++)
            ydk[i] *= f;
    }
    return cv_status(worst);
}

static int jac_block_cb(realtype tau, N_Vector y, N_Vector fy, SUNMatrix J, void *user,
                        N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)fy, (void)t1, (void)t2, (void)t3;
    lasr_chem *c = user;
    lasr_asr_env e;
    lasr_env_at(c->env, tau * tau, &e);
    const double *yv = N_VGetArrayPointer(y);
    double *d = lasr_block_mat_data(J), f = 2.0 * tau;
    int64_t nch = (c->n + KERNEL_CHUNK - 1) / KERNEL_CHUNK;
    int b = c->b, bb = b * b, na = c->cfg.ops->n_aux, nt = c->threads, worst = 0;
    (void)nt;
#pragma omp parallel for num_threads(nt) schedule(static) reduction(min : worst) if (nt > 1 && nch > 1)
    for (int64_t k = 0; k < nch; k++) {
        int64_t i0 = k * KERNEL_CHUNK, m = c->n - i0 < KERNEL_CHUNK ? c->n - i0 : KERNEL_CHUNK;
        double *dk = d + i0 * bb;
        int st = c->cfg.ops->jac(c->cfg.par, &e, m, c->aux + i0 * na, yv + i0 * b, dk);
        worst = st_worse(worst, st);
        for (int64_t i = 0; i < m * bb; i++)
            dk[i] *= f;
    }
    return cv_status(worst);
}

static int jac_klu_cb(realtype tau, N_Vector y, N_Vector fy, SUNMatrix J, void *user,
                      N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)fy, (void)t1, (void)t2, (void)t3;
    lasr_chem *c = user;
    lasr_asr_env e;
    lasr_env_at(c->env, tau * tau, &e);
    int b = c->b, bb = b * b;
    int st = c->cfg.ops->jac(c->cfg.par, &e, c->n, c->aux, N_VGetArrayPointer(y), c->blk);
    if (st != 0)
        return cv_status(st_worse(0, st));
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
    if (c->b < 1 || c->b > LASR_ASR_MAX_STATE) {
        int b = c->b;
        free(c);
        return lasr_error(ctx, LASR_ERR_INTERNAL,
                          "chemistry: model %s has %d states per aggregate; the block solver takes 1 to %d",
                          cfg->ops->name, b, LASR_ASR_MAX_STATE);
    }
    c->threads = cfg->threads > 1 ? cfg->threads : 1;
#ifndef LASR_HAVE_NVECOPENMP
    if (c->threads > 1) {
        free(c);
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "chemistry: %d threads asked, but this build has no OpenMP (SUNDIALS "
                          "nvecopenmp); use 1", cfg->threads);
    }
#endif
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
#ifdef LASR_HAVE_NVECOPENMP
    if (c->threads > 1)
        c->y = N_VNew_OpenMP((sunindextype)N, c->threads, c->sunctx);
    else
#endif
        c->y = N_VNew_Serial((sunindextype)N, c->sunctx);
    if (c->y) {
        lasr_chem_vec_install(c->y, cfg->norm_max); /* inherited by every clone, CVODE's included */
        c->atolv = N_VClone(c->y);
        c->constr = N_VClone(c->y);
    }
    if (!c->y || !c->atolv || !c->constr) {
        rc = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for %lld chemistry states", (long long)N);
        goto fail;
    }
    cfg->ops->initial(cfg->par, n, c->aux, N_VGetArrayPointer(c->y));
    cfg->ops->abstol(cfg->par, cfg->atol, n, c->aux, N_VGetArrayPointer(c->atolv));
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
    if ((flag = CVodeWFtolerances(c->cv, ewt_cb)) < 0 ||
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
        c->A = lasr_block_mat_new(c->sunctx, n, c->b, c->threads);
        c->LS = c->A ? lasr_block_solver_new(c->sunctx) : NULL;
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
    memcpy(N_VGetArrayPointer(c->y), state, (size_t)(c->n * c->b) * sizeof(double));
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
        int at_break = target == tb;
        if (sqrt(target) - c->tau <= 1e-12 * fmax(1.0, sqrt(target))) {
            /* Closer than CVODE can step (CV_TOO_CLOSE): the state moves by O(1e-12 rate). */
            c->t = target;
            c->tau = sqrt(target);
            continue;
        }
        double tau_target = sqrt(target);
        /* Interpolated outputs: CVODE steps freely up to the next breakpoint (or, with
         * none left, a stop time it never reaches: SUNDIALS 6.4 cannot clear one). */
        double tau_stop = tau_target;
        if (c->cfg.output_interp && !at_break)
            tau_stop = isfinite(tb) ? sqrt(tb) : NO_STOP_TAU;
        int flag = CVodeSetStopTime(c->cv, tau_stop);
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
        const double *yv = N_VGetArrayPointer(c->y);
        for (int64_t i = 0; i < c->n * c->b; i++)
            if (!isfinite(yv[i]))
                return lasr_error(ctx, LASR_ERR_NUMERIC,
                                  "chemistry: non-finite state of aggregate %lld at t = %.6g d",
                                  (long long)(i / c->b), target);
        /* A kink of the environment: restart BDF from order 1 past it. */
        if (at_break && (rc = lasr_chem_reinit(ctx, c)) != LASR_OK)
            return rc;
    }
    return LASR_OK;
}

double lasr_chem_time(const lasr_chem *c) { return c->t; }
int64_t lasr_chem_n(const lasr_chem *c) { return c->n; }
int lasr_chem_n_state(const lasr_chem *c) { return c->b; }
const double *lasr_chem_state(const lasr_chem *c) { return N_VGetArrayPointer(c->y); }

void lasr_chem_observe_all(const lasr_chem *c, double *alpha, double *M_kg, double *dD_mm,
                           double *gel_kg)
{
    lasr_asr_env e;
    lasr_env_at(c->env, c->t, &e);
    c->cfg.ops->observe(c->cfg.par, &e, c->n, c->D, c->aux, N_VGetArrayPointer(c->y), alpha, M_kg,
                        dD_mm, gel_kg);
}

void lasr_chem_observe(const lasr_chem *c, double *alpha, double *M_kg, double *dD_mm)
{
    lasr_chem_observe_all(c, alpha, M_kg, dD_mm, NULL);
}
