/* newton.c — quasi-static equilibrium f_int(q) = f_ext by Newton's method over the facet-law
 * interface (mech.h, facet_law.h; ldpm.md §8).
 *
 * Dirichlet DOFs: q[d] is set to its prescribed value before the first evaluation, so every
 * correction Δq vanishes there; the matrix keeps its pattern and symmetry by zeroing row and
 * column d and keeping the original diagonal entry K_dd (1 if it is zero), which leaves the
 * conditioning of the free block untouched; the residual is zeroed at fixed DOFs.
 *
 * Iteration k: solve K Δq_k = R_{k−1}, q += Δq_k, re-evaluate R_k = f_ext − f_int(q) (free DOFs).
 * Converged when  ‖R_k‖ ≤ max(rtol · ref, atol),  ref = max(‖R_0‖, ‖f_ext‖, ‖f_int at fixed
 * DOFs‖, ‖A σ‖_facets) (the force scale of the problem: applied loads, reactions, or the
 * facet forces themselves — a free specimen under eigenstrain has no load and no reaction,
 * and its residual can only fall to the round-off of its self-equilibrated facet forces),
 * or when the energy
 * norm of the correction |Δq_k·R_{k−1}| ≤ etol · |Δq_1·R_0| (the classic energy criterion,
 * which stops iterations whose residual stalls at round-off of large reactions).
 * Grounded springs of the boundary conditions (passive restraint) add k (n·u) n to f_int
 * and k n nᵀ to the particle's diagonal block.
 * FULL assembles the law's tangent and refactorizes every iteration; MODIFIED factorizes the
 * elastic stiffness once and keeps the factorization across iterations and calls until the
 * set of fixed DOFs changes.  For the elastic law both converge after one iteration.
 * The linear-solver layer checks status and rcond; a failed factorization or a non-finite
 * residual is LASR_ERR_NUMERIC, never a NaN in the results.
 */
#include "lasr/mech.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct lasr_newton {
    const lasr_mech *me;
    const lasr_mesh *m;
    lasr_facet_law law;
    lasr_newton_opts o;
    int64_t ndof, nf;
    lasr_linsolve *ls;
    lasr_csc K;
    double *eps[3], *sig[3];
    double *tangent;           /* [9 nf], FULL only */
    double *hist_old, *hist_new; /* n_hist > 0 only */
    double *fint, *R, *dq;
    int analyzed, factor_valid;
    const lasr_bc *bc_seen;
    int64_t bc_version;
    lasr_newton_stats st;
};

void lasr_newton_opts_default(lasr_newton_opts *o)
{
    o->method = LASR_NEWTON_MODIFIED;
    o->max_iter = 50;
    o->rtol = 1e-8;
    o->atol = 1e-10;
    o->etol = 1e-16;
}

int lasr_newton_create(lasr_ctx *ctx, const lasr_mech *me, const lasr_facet_law *law,
                       lasr_linsolve_kind solver, const lasr_newton_opts *o, lasr_newton **out)
{
    if (!law || !law->ops || !law->ops->eval || !law->ops->elastic_moduli)
        return lasr_error(ctx, LASR_ERR_INPUT, "newton: incomplete facet law");
    if (o->max_iter < 1 || !(o->rtol >= 0) || !(o->atol >= 0) || !(o->etol >= 0))
        return lasr_error(ctx, LASR_ERR_INPUT, "newton: invalid options (max_iter %d, rtol %g, atol %g, etol %g)",
                          o->max_iter, o->rtol, o->atol, o->etol);
    lasr_newton *nt = calloc(1, sizeof *nt);
    if (!nt)
        return lasr_error(ctx, LASR_ERR_NOMEM, "newton: out of memory");
    nt->me = me;
    nt->m = lasr_mech_mesh(me);
    nt->law = *law;
    nt->o = *o;
    nt->ndof = lasr_mech_ndof(me);
    nt->nf = nt->m->n_facets;
    int st = lasr_linsolve_create(ctx, solver, &nt->ls);
    if (st) {
        free(nt);
        return st;
    }
    lasr_mech_pattern(me, &nt->K);
    size_t nf = (size_t)nt->nf, nd = (size_t)nt->ndof;
    nt->K.val = malloc((size_t)lasr_mech_nnz(me) * sizeof(double));
    int bad = !nt->K.val;
    for (int k = 0; k < 3; k++) {
        nt->eps[k] = calloc(nf, sizeof(double));
        nt->sig[k] = calloc(nf, sizeof(double));
        bad |= !nt->eps[k] || !nt->sig[k];
    }
    if (o->method == LASR_NEWTON_FULL)
        bad |= !(nt->tangent = malloc(9 * nf * sizeof(double)));
    if (law->ops->n_hist > 0) {
        size_t nh = (size_t)law->ops->n_hist * nf;
        nt->hist_old = malloc(nh * sizeof(double));
        nt->hist_new = malloc(nh * sizeof(double));
        bad |= !nt->hist_old || !nt->hist_new;
        if (!bad && law->ops->init_history) {
            law->ops->init_history(law->params, nt->nf, nt->hist_old, nt->nf);
            memcpy(nt->hist_new, nt->hist_old, nh * sizeof(double));
        }
    }
    nt->fint = calloc(nd, sizeof(double));
    nt->R = calloc(nd, sizeof(double));
    nt->dq = calloc(nd, sizeof(double));
    bad |= !nt->fint || !nt->R || !nt->dq;
    if (bad) {
        lasr_newton_destroy(&nt);
        return lasr_error(ctx, LASR_ERR_NOMEM, "newton: out of memory (%lld DOFs, %lld facets)",
                          (long long)nd, (long long)nf);
    }
    *out = nt;
    return LASR_OK;
}

void lasr_newton_destroy(lasr_newton **np)
{
    if (!np || !*np)
        return;
    lasr_newton *nt = *np;
    lasr_linsolve_destroy(&nt->ls);
    free(nt->K.val);
    for (int k = 0; k < 3; k++) {
        free(nt->eps[k]);
        free(nt->sig[k]);
    }
    free(nt->tangent);
    free(nt->hist_old);
    free(nt->hist_new);
    free(nt->fint);
    free(nt->R);
    free(nt->dq);
    free(nt);
    *np = NULL;
}

/* Strains, tractions (and tangent if asked), f_int and the free residual at q. */
/* Grounded springs (passive restraint): f_int += k (n·u_p) n on the translations of p. */
static void add_spring_forces(const lasr_bc *bc, const double *q, double *fint)
{
    for (int64_t i = 0; i < lasr_bc_n_springs(bc); i++) {
        int64_t p;
        double n[3], k;
        lasr_bc_spring(bc, i, &p, n, &k);
        const double *u = q + 6 * p;
        double un = k * (n[0] * u[0] + n[1] * u[1] + n[2] * u[2]);
        for (int a = 0; a < 3; a++)
            fint[6 * p + a] += un * n[a];
    }
}

/* Position of entry (row, col) in the CSC pattern (rows sorted per column), or -1. */
static int64_t csc_find(const lasr_csc *K, int64_t row, int64_t col)
{
    int64_t lo = K->colptr[col], hi = K->colptr[col + 1] - 1;
    while (lo <= hi) {
        int64_t mid = lo + (hi - lo) / 2;
        if (K->rowind[mid] == row)
            return mid;
        if (K->rowind[mid] < row)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

/* Spring stiffness k n nᵀ into the particle's diagonal block (always in the pattern). */
static void add_spring_stiffness(const lasr_bc *bc, lasr_csc *K)
{
    for (int64_t i = 0; i < lasr_bc_n_springs(bc); i++) {
        int64_t p;
        double n[3], k;
        lasr_bc_spring(bc, i, &p, n, &k);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                int64_t at = csc_find(K, 6 * p + a, 6 * p + b);
                if (at >= 0)
                    K->val[at] += k * n[a] * n[b];
            }
    }
}

static int evaluate(lasr_ctx *ctx, lasr_newton *nt, const lasr_bc *bc, const double *q,
                    const double *eps0_N, int want_tangent, double *rnorm, double *reac_norm,
                    double *facet_norm)
{
    lasr_mech_strains(nt->me, q, nt->eps[0], nt->eps[1], nt->eps[2]);
    lasr_facet_batch b = {
        .n = nt->nf,
        .eps_N = nt->eps[0], .eps_M = nt->eps[1], .eps_L = nt->eps[2],
        .eps0_N = eps0_N,
        .length = nt->m->facet_length,
        .eps_V = NULL,
        .sig_N = nt->sig[0], .sig_M = nt->sig[1], .sig_L = nt->sig[2],
        .tangent = want_tangent ? nt->tangent : NULL,
        .tangent_stride = nt->nf,
        .hist_old = nt->hist_old,
        .hist_new = nt->hist_new,
        .hist_stride = nt->nf,
    };
    int st = nt->law.ops->eval(nt->law.params, &b);
    if (st < 0)
        return lasr_error(ctx, st, "newton: facet law %s failed", nt->law.ops->name);
    if (st > 0)
        return st; /* recoverable: the caller may cut the step */
    lasr_mech_internal_force(nt->me, nt->sig[0], nt->sig[1], nt->sig[2], nt->fint);
    add_spring_forces(bc, q, nt->fint);
    double f2 = 0;
    for (int64_t f = 0; f < nt->nf; f++) {
        double a = nt->m->facet_area[f];
        f2 += a * a * (nt->sig[0][f] * nt->sig[0][f] + nt->sig[1][f] * nt->sig[1][f] + nt->sig[2][f] * nt->sig[2][f]);
    }
    *facet_norm = sqrt(f2);
    const double *fe = lasr_bc_force(bc);
    double r2 = 0, c2 = 0;
    for (int64_t d = 0; d < nt->ndof; d++) {
        if (lasr_bc_is_fixed(bc, d)) {
            nt->R[d] = 0;
            c2 += nt->fint[d] * nt->fint[d];
        } else {
            nt->R[d] = fe[d] - nt->fint[d];
            r2 += nt->R[d] * nt->R[d];
        }
    }
    *rnorm = sqrt(r2);
    *reac_norm = sqrt(c2);
    if (!isfinite(*rnorm) || !isfinite(*reac_norm))
        return lasr_error(ctx, LASR_ERR_NUMERIC, "newton: non-finite residual (facet law %s)",
                          nt->law.ops->name);
    return LASR_OK;
}

/* Assemble, apply the Dirichlet rows/columns, (analyze once,) factorize. */
static int factorize(lasr_ctx *ctx, lasr_newton *nt, const lasr_bc *bc, int use_tangent)
{
    double t0 = lasr_wtime();
    if (use_tangent) {
        lasr_mech_assemble(nt->me, nt->tangent, 0, 0, nt->K.val);
    } else {
        double EN, ET;
        nt->law.ops->elastic_moduli(nt->law.params, &EN, &ET);
        lasr_mech_assemble(nt->me, NULL, EN, ET, nt->K.val);
    }
    add_spring_stiffness(bc, &nt->K);
    for (int64_t c = 0; c < nt->ndof; c++) {
        const int fc = lasr_bc_is_fixed(bc, c);
        for (int64_t p = nt->K.colptr[c]; p < nt->K.colptr[c + 1]; p++) {
            int64_t r = nt->K.rowind[p];
            if (r == c) {
                if (fc && nt->K.val[p] == 0)
                    nt->K.val[p] = 1;
            } else if (fc || lasr_bc_is_fixed(bc, r)) {
                nt->K.val[p] = 0;
            }
        }
    }
    nt->st.assemblies++;
    double t1 = lasr_wtime();
    nt->st.t_assembly += t1 - t0;
    int st;
    if (!nt->analyzed) {
        if ((st = lasr_linsolve_analyze(ctx, nt->ls, &nt->K)))
            return st;
        nt->analyzed = 1;
    }
    st = lasr_linsolve_factor(ctx, nt->ls, &nt->K);
    nt->st.t_factor += lasr_wtime() - t1;
    if (st) {
        nt->factor_valid = 0;
        return st < 0 ? st : lasr_error(ctx, LASR_ERR_NUMERIC, "newton: factorization failed");
    }
    nt->st.factorizations++;
    nt->factor_valid = 1;
    return LASR_OK;
}

int lasr_newton_solve(lasr_ctx *ctx, lasr_newton *nt, const lasr_bc *bc, const double *eps0_N,
                      double *q, lasr_newton_outcome *outcome)
{
    int st;
    *outcome = LASR_NEWTON_NOT_CONVERGED;
    nt->st.calls++;
    nt->st.last_iterations = 0;
    if (bc != nt->bc_seen || lasr_bc_version(bc) != nt->bc_version) {
        if ((st = lasr_bc_check_rigid(ctx, bc, nt->m)))
            return st;
        nt->bc_seen = bc;
        nt->bc_version = lasr_bc_version(bc);
        nt->factor_valid = 0;
    }
    for (int64_t d = 0; d < nt->ndof; d++)
        if (lasr_bc_is_fixed(bc, d))
            q[d] = lasr_bc_value(bc, d);
    const int full = nt->o.method == LASR_NEWTON_FULL;
    const double *fe = lasr_bc_force(bc);
    double fext = 0;
    for (int64_t d = 0; d < nt->ndof; d++)
        if (!lasr_bc_is_fixed(bc, d))
            fext += fe[d] * fe[d];
    fext = sqrt(fext);

    double r, reac, ffac;
    if ((st = evaluate(ctx, nt, bc, q, eps0_N, full, &r, &reac, &ffac)))
        return st;
    const double r0 = r;
    double ref = fmax(fmax(r0, ffac), fmax(fext, reac));
    double e1 = 0;
    int k = 0;
    int conv = r <= fmax(nt->o.rtol * ref, nt->o.atol);
    while (!conv && k < nt->o.max_iter) {
        if (full || !nt->factor_valid)
            if ((st = factorize(ctx, nt, bc, full)))
                return st;
        double t0 = lasr_wtime();
        st = lasr_linsolve_solve(ctx, nt->ls, nt->R, nt->dq);
        nt->st.t_solve += lasr_wtime() - t0;
        if (st)
            return st < 0 ? st : lasr_error(ctx, LASR_ERR_NUMERIC, "newton: linear solve failed");
        nt->st.solves++;
        k++;
        double e = 0;
        for (int64_t d = 0; d < nt->ndof; d++) {
            if (lasr_bc_is_fixed(bc, d))
                continue;
            if (!isfinite(nt->dq[d]))
                return lasr_error(ctx, LASR_ERR_NUMERIC,
                                  "newton: non-finite correction at DOF %lld (iteration %d)",
                                  (long long)d, k);
            e += nt->dq[d] * nt->R[d];
            q[d] += nt->dq[d];
        }
        e = fabs(e);
        if (k == 1)
            e1 = e;
        if ((st = evaluate(ctx, nt, bc, q, eps0_N, full, &r, &reac, &ffac)))
            return st;
        ref = fmax(fmax(r0, ffac), fmax(fext, reac));
        conv = r <= fmax(nt->o.rtol * ref, nt->o.atol) || (k > 1 && e <= nt->o.etol * e1);
    }
    nt->st.iterations += k;
    nt->st.last_iterations = k;
    nt->st.last_residual = r;
    nt->st.last_reference = ref;
    nt->st.max_residual = fmax(nt->st.max_residual, r);
    *outcome = conv ? LASR_NEWTON_CONVERGED : LASR_NEWTON_NOT_CONVERGED;
    return LASR_OK;
}

void lasr_newton_commit(lasr_newton *nt)
{
    if (nt->hist_old)
        memcpy(nt->hist_old, nt->hist_new,
               (size_t)nt->law.ops->n_hist * (size_t)nt->nf * sizeof(double));
}

const double *lasr_newton_traction(const lasr_newton *nt, int comp) { return nt->sig[comp]; }
const double *lasr_newton_strain(const lasr_newton *nt, int comp) { return nt->eps[comp]; }
const double *lasr_newton_internal_force(const lasr_newton *nt) { return nt->fint; }
const lasr_newton_stats *lasr_newton_get_stats(const lasr_newton *nt) { return &nt->st; }
const char *lasr_newton_linear_solver(const lasr_newton *nt) { return lasr_linsolve_name(nt->ls); }
const lasr_linsolve_stats *lasr_newton_linsolve_stats(const lasr_newton *nt)
{
    return lasr_linsolve_get_stats(nt->ls);
}
