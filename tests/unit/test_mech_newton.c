/* test_mech_newton.c — boundary conditions, rigid-mode detection and the Newton driver, on a
 * jittered Kuhn lattice, with both linear-solver backends:
 *  - under-constrained systems are reported with the names of the free modes;
 *  - the greedy anchor removes exactly the free modes (statically determinate: zero
 *    reactions at the anchor);
 *  - the elastic law converges in one iteration; modified Newton keeps one factorization
 *    over calls, full Newton refactorizes; KLU and CHOLMOD agree;
 *  - pressure resultant = p · face area; platen reactions balance;
 *  - a nonlinear test law: modified Newton stops with outcome NOT_CONVERGED (status 0) at a
 *    small iteration limit and converges with a larger one; full Newton needs fewer;
 *  - the stall rule (opts.stall_iter) stops exactly where the residual history of the same
 *    iterations says it must;
 *  - a singular stiffness is LASR_ERR_NUMERIC, never NaN. */
#include "facet_elastic.h"
#include "lasr/mech.h"
#include "test_mech_mesh.h"
#include "testlib.h"
#include <stdlib.h>
#include <string.h>

/* Test law: σ_N = E0 (ε_N + k ε_N³) (ε⁰ = 0), σ_T = α E0 ε_T; exact tangent. */
typedef struct { double E0, alpha, k; int fail; } cubic_params;
static int cubic_eval(const void *pp, const lasr_facet_batch *b)
{
    const cubic_params *p = pp;
    if (p->fail)
        return LASR_RETRY;
    for (int64_t f = 0; f < b->n; f++) {
        double e = b->eps_N[f];
        b->sig_N[f] = p->E0 * (e + p->k * e * e * e);
        b->sig_M[f] = p->alpha * p->E0 * b->eps_M[f];
        b->sig_L[f] = p->alpha * p->E0 * b->eps_L[f];
        if (b->tangent) {
            for (int c = 0; c < 9; c++)
                b->tangent[c * b->tangent_stride + f] = 0;
            b->tangent[f] = p->E0 * (1 + 3 * p->k * e * e);
            b->tangent[4 * b->tangent_stride + f] = p->alpha * p->E0;
            b->tangent[8 * b->tangent_stride + f] = p->alpha * p->E0;
        }
    }
    return 0;
}
static void cubic_moduli(const void *pp, double *EN, double *ET)
{
    const cubic_params *p = pp;
    *EN = p->E0;
    *ET = p->alpha * p->E0;
}
static const lasr_facet_law_ops cubic_ops = {
    .name = "cubic-test", .n_hist = 0, .eval = cubic_eval, .init_history = NULL, .elastic_moduli = cubic_moduli};

static void rigid_detection(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me)
{
    lasr_bc *bc = NULL;
    CHECK(lasr_bc_create(ctx, lasr_mech_ndof(me), &bc) == 0);
    char names[1024];
    int nfree = -1;
    CHECK(lasr_bc_free_rigid_modes(ctx, bc, m, &nfree, names, sizeof names) == 0);
    CHECK(nfree == 6);
    CHECK(strcmp(names, "translation x, translation y, translation z, rotation about x, "
                        "rotation about y, rotation about z") == 0);
    /* sliding platens leave the in-plane modes */
    CHECK(lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMIN, LASR_PLATEN_SLIDING, 0.0) == 0);
    CHECK(lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMAX, LASR_PLATEN_SLIDING, -0.01) == 0);
    CHECK(lasr_bc_free_rigid_modes(ctx, bc, m, &nfree, names, sizeof names) == 0);
    CHECK(nfree == 3);
    CHECK(strcmp(names, "translation x, translation y, rotation about z") == 0);
    CHECK(lasr_bc_check_rigid(ctx, bc, m) == LASR_ERR_INPUT);
    CHECK(strstr(ctx->message, "under-constrained") && strstr(ctx->message, "rotation about z"));
    printf("message: %s\n", ctx->message);
    lasr_error_clear(ctx);
    /* the Newton driver refuses it before factorizing */
    lasr_facet_elastic_params P = {43748, 0.25};
    lasr_facet_law law = {&lasr_facet_law_elastic, &P};
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    lasr_newton *nt = NULL;
    CHECK(lasr_newton_create(ctx, me, &law, LASR_LINSOLVE_AUTO, &o, &nt) == 0);
    double *q = calloc((size_t)lasr_mech_ndof(me), sizeof *q);
    lasr_newton_outcome out;
    CHECK(lasr_newton_solve(ctx, nt, bc, NULL, q, &out) == LASR_ERR_INPUT);
    CHECK(strstr(ctx->message, "translation y") != NULL);
    CHECK(lasr_newton_get_stats(nt)->factorizations == 0);
    lasr_error_clear(ctx);
    /* the anchor adds exactly one DOF per free mode */
    int64_t n0 = lasr_bc_n_fixed(bc), anchor = -1;
    CHECK(lasr_bc_remove_rigid_modes(ctx, bc, m, &anchor) == 0);
    CHECK(lasr_bc_n_fixed(bc) == n0 + 3);
    CHECK(anchor >= 0 && m->surface[anchor] == 0);
    CHECK(lasr_bc_free_rigid_modes(ctx, bc, m, &nfree, NULL, 0) == 0 && nfree == 0);
    /* translations of one corner only: three rotations about that corner stay free, and
     * they are not the canonical rotations about the centroid */
    lasr_bc_clear(bc);
    for (int k = 0; k < 3; k++)
        lasr_bc_fix(ctx, bc, k, 0.0);
    CHECK(lasr_bc_free_rigid_modes(ctx, bc, m, &nfree, names, sizeof names) == 0);
    CHECK(nfree == 3);
    CHECK(strstr(names, "rotation about axis") != NULL);
    printf("one corner: %s\n", names);
    lasr_bc_clear(bc);
    CHECK(lasr_bc_remove_rigid_modes(ctx, bc, m, &anchor) == 0 && lasr_bc_n_fixed(bc) == 6);
    free(q);
    lasr_newton_destroy(&nt);
    lasr_bc_destroy(&bc);
}

/* Uniaxial compression by sliding platens; returns the solution in q (caller frees). */
static double *compress(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me,
                        lasr_linsolve_kind kind, lasr_newton_method meth)
{
    const int64_t nd = lasr_mech_ndof(me);
    const double H = m->specimen.size[2], strain = -1e-4;
    lasr_facet_elastic_params P = {43748, 0.25};
    lasr_facet_law law = {&lasr_facet_law_elastic, &P};
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    o.method = meth;
    o.refactor_every = 0; /* MODIFIED here means the elastic factorization kept over calls */
    lasr_newton *nt = NULL;
    lasr_bc *bc = NULL;
    double *q = calloc((size_t)nd, sizeof *q), *q2 = calloc((size_t)nd, sizeof *q2);
    CHECK(lasr_newton_create(ctx, me, &law, kind, &o, &nt) == 0);
    CHECK(lasr_bc_create(ctx, nd, &bc) == 0);
    lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMIN, LASR_PLATEN_SLIDING, 0.0);
    lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMAX, LASR_PLATEN_SLIDING, strain * H);
    int64_t anchor;
    CHECK(lasr_bc_remove_rigid_modes(ctx, bc, m, &anchor) == 0);
    lasr_newton_outcome out = LASR_NEWTON_NOT_CONVERGED;
    int st = lasr_newton_solve(ctx, nt, bc, NULL, q, &out);
    CHECK(st == 0 && out == LASR_NEWTON_CONVERGED);
    if (st)
        fprintf(stderr, "%s\n", ctx->message);
    const lasr_newton_stats *s = lasr_newton_get_stats(nt);
    CHECK(s->last_iterations == 1); /* linear law: one solve */
    CHECK(s->factorizations == 1);
    /* reactions: platen forces balance, the anchor carries nothing (determinate) */
    const double *fi = lasr_newton_internal_force(nt);
    double top = lasr_mech_face_sum(m, fi, LASR_SURF_ZMAX, 2), bot = lasr_mech_face_sum(m, fi, LASR_SURF_ZMIN, 2);
    /* f_int at a fixed DOF is the support reaction on the specimen: the top platen pushes
     * down (compression) */
    CHECK(top < 0);
    CHECK_CLOSE(bot, -top, 1e-9, 0);
    CHECK(fabs(fi[6 * anchor]) + fabs(fi[6 * anchor + 1]) + fabs(fi[6 * anchor + 5]) < 1e-8 * fabs(top));
    /* second call at twice the displacement: linear answer, factorization kept (MODIFIED) */
    for (int64_t p = 0; p < m->n_particles; p++)
        if (m->surface[p] & LASR_SURF_ZMAX)
            lasr_bc_fix(ctx, bc, 6 * p + 2, 2 * strain * H);
    st = lasr_newton_solve(ctx, nt, bc, NULL, q2, &out);
    CHECK(st == 0 && out == LASR_NEWTON_CONVERGED && s->last_iterations == 1);
    CHECK(s->factorizations == (meth == LASR_NEWTON_MODIFIED ? 1 : 2));
    CHECK(s->solves == 2 && s->calls == 2);
    double dmax = 0, qmax = 0;
    for (int64_t d = 0; d < nd; d++) {
        dmax = fmax(dmax, fabs(q2[d] - 2 * q[d]));
        qmax = fmax(qmax, fabs(q[d]));
    }
    CHECK(dmax <= 1e-9 * qmax); /* direct solves with backward error < 1e-9 */
    printf("%s %s: iterations %d, residual %.2e / ref %.2e, linear solver %s\n",
           meth == LASR_NEWTON_FULL ? "full" : "modified", lasr_newton_linear_solver(nt),
           s->last_iterations, s->last_residual, s->last_reference, lasr_newton_linear_solver(nt));
    free(q2);
    lasr_bc_destroy(&bc);
    lasr_newton_destroy(&nt);
    return q;
}

static void pressure(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me, lasr_linsolve_kind kind)
{
    const int64_t nd = lasr_mech_ndof(me);
    lasr_bc *bc = NULL;
    CHECK(lasr_bc_create(ctx, nd, &bc) == 0);
    double area = 0, p = 5.0;
    CHECK(lasr_bc_pressure(ctx, bc, m, LASR_SURF_ZMAX, p, &area) == 0);
    CHECK_CLOSE(area, m->specimen.size[0] * m->specimen.size[1], 1e-13, 0);
    CHECK_CLOSE(lasr_mech_face_sum(m, lasr_bc_force(bc), LASR_SURF_ZMAX, 2), -p * area, 1e-13, 0);
    CHECK(lasr_bc_pressure(ctx, bc, m, LASR_SURF_LATERAL, p, NULL) == LASR_ERR_INPUT);
    lasr_error_clear(ctx);
    lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMIN, LASR_PLATEN_SLIDING, 0.0);
    CHECK(lasr_bc_remove_rigid_modes(ctx, bc, m, NULL) == 0);
    lasr_facet_elastic_params P = {43748, 0.25};
    lasr_facet_law law = {&lasr_facet_law_elastic, &P};
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    lasr_newton *nt = NULL;
    CHECK(lasr_newton_create(ctx, me, &law, kind, &o, &nt) == 0);
    double *q = calloc((size_t)nd, sizeof *q);
    lasr_newton_outcome out;
    CHECK(lasr_newton_solve(ctx, nt, bc, NULL, q, &out) == 0 && out == LASR_NEWTON_CONVERGED);
    /* the bottom platen carries the whole load */
    CHECK_CLOSE(lasr_mech_face_sum(m, lasr_newton_internal_force(nt), LASR_SURF_ZMIN, 2), p * area, 1e-9, 0);
    double eps[3];
    CHECK(lasr_mech_specimen_strain(ctx, m, q, eps) == 0);
    CHECK(eps[0] < 0 && eps[1] > 0); /* shortens, bulges */
    free(q);
    lasr_newton_destroy(&nt);
    lasr_bc_destroy(&bc);
}

/* opts.stall_iter = S gives up at the first iteration k with k − k_best ≥ S, k_best the last
 * iteration whose residual was at most half the best before it (0 = the start): predicted
 * from the residual history of the same modified-Newton iterations (calls with max_iter =
 * 1, 2, … from the same start retrace them), then run. */
/* ‖R‖ on the free DOFs of the start point of a solve: prescribed values, zero elsewhere. */
static double start_residual(const lasr_mesh *m, const lasr_mech *me, const lasr_facet_law *law,
                             const lasr_bc *bc)
{
    const int64_t nd = lasr_mech_ndof(me), nf = m->n_facets;
    double *q = calloc((size_t)nd, sizeof(double)), *f = calloc((size_t)nd, sizeof(double));
    double *w = calloc((size_t)(6 * nf), sizeof(double));
    for (int64_t d = 0; d < nd; d++)
        if (lasr_bc_is_fixed(bc, d))
            q[d] = lasr_bc_value(bc, d);
    lasr_mech_strains(me, q, w, w + nf, w + 2 * nf);
    lasr_facet_batch b = {.n = nf, .eps_N = w, .eps_M = w + nf, .eps_L = w + 2 * nf,
                          .sig_N = w + 3 * nf, .sig_M = w + 4 * nf, .sig_L = w + 5 * nf};
    CHECK(law->ops->eval(law->params, &b) == 0);
    lasr_mech_internal_force(me, b.sig_N, b.sig_M, b.sig_L, f);
    double r2 = 0;
    for (int64_t d = 0; d < nd; d++)
        if (!lasr_bc_is_fixed(bc, d))
            r2 += (lasr_bc_force(bc)[d] - f[d]) * (lasr_bc_force(bc)[d] - f[d]);
    free(q);
    free(f);
    free(w);
    return sqrt(r2);
}

static void stall_rule(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me, const lasr_bc *bc)
{
    const int64_t nd = lasr_mech_ndof(me);
    /* strongly stiffening (tangent up to 4 E0 at the imposed strain): on the kept elastic
     * matrix the iterations converge slowly, and not monotonically */
    cubic_params P = {43748, 0.25, 1e6, 0};
    const lasr_facet_law law_s = {&cubic_ops, &P}, *law = &law_s;
    int n_conv = 0;
    double *q = calloc((size_t)nd, sizeof(double)), r[64];
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    o.method = LASR_NEWTON_MODIFIED;
    o.refactor_every = 0;
    r[0] = start_residual(m, me, law, bc);
    for (int j = 1; j < 64; j++) {
        lasr_newton *nt = NULL;
        o.max_iter = j;
        CHECK(lasr_newton_create(ctx, me, law, LASR_LINSOLVE_CHOLMOD, &o, &nt) == 0);
        memset(q, 0, (size_t)nd * sizeof(double));
        lasr_newton_outcome out;
        CHECK(lasr_newton_solve(ctx, nt, bc, NULL, q, &out) == 0);
        const lasr_newton_stats *st = lasr_newton_get_stats(nt);
        r[j] = st->last_residual;
        lasr_newton_destroy(&nt);
        if (out == LASR_NEWTON_CONVERGED) {
            n_conv = j;
            break;
        }
    }
    CHECK(n_conv > 0);
    int checked_stop = 0;
    for (int S = 1; S <= 3; S++) {
        int k_best = 0, stop = n_conv;
        double best = r[0];
        for (int k = 1; k <= n_conv; k++) {
            if (r[k] <= 0.5 * best) {
                best = r[k];
                k_best = k;
            }
            if (k < n_conv && k - k_best >= S) {
                stop = k;
                break;
            }
        }
        o.max_iter = 60;
        o.stall_iter = S;
        lasr_newton *nt = NULL;
        CHECK(lasr_newton_create(ctx, me, law, LASR_LINSOLVE_CHOLMOD, &o, &nt) == 0);
        memset(q, 0, (size_t)nd * sizeof(double));
        lasr_newton_outcome out;
        CHECK(lasr_newton_solve(ctx, nt, bc, NULL, q, &out) == 0);
        const int got = lasr_newton_get_stats(nt)->last_iterations;
        printf("stall_iter %d: predicted stop at iteration %d of %d, got %d (%s)\n", S, stop, n_conv, got,
               out == LASR_NEWTON_CONVERGED ? "converged" : "given up");
        CHECK(got == stop);
        CHECK((out == LASR_NEWTON_CONVERGED) == (stop == n_conv));
        checked_stop += stop < n_conv;
        lasr_newton_destroy(&nt);
    }
    CHECK(checked_stop > 0); /* the modified iterations converge slowly enough to be given up */
    free(q);
}

static void nonlinear(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me)
{
    const int64_t nd = lasr_mech_ndof(me);
    cubic_params P = {43748, 0.25, 2e4, 0};
    lasr_facet_law law = {&cubic_ops, &P};
    lasr_bc *bc = NULL;
    lasr_bc_create(ctx, nd, &bc);
    lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMIN, LASR_PLATEN_FIXED, 0.0);
    lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMAX, LASR_PLATEN_FIXED, -1e-3 * m->specimen.size[2]);
    int iters[2] = {0, 0};
    double *qs[2];
    for (int meth = 0; meth < 2; meth++) {
        lasr_newton_opts o;
        lasr_newton_opts_default(&o);
        o.method = meth == 0 ? LASR_NEWTON_MODIFIED : LASR_NEWTON_FULL;
        o.refactor_every = 0; /* MODIFIED: the elastic factorization, kept */
        o.max_iter = 2;
        lasr_newton *nt = NULL;
        CHECK(lasr_newton_create(ctx, me, &law, LASR_LINSOLVE_CHOLMOD, &o, &nt) == 0);
        qs[meth] = calloc((size_t)nd, sizeof(double));
        lasr_newton_outcome out = LASR_NEWTON_CONVERGED;
        int st = lasr_newton_solve(ctx, nt, bc, NULL, qs[meth], &out);
        CHECK(st == 0 && out == LASR_NEWTON_NOT_CONVERGED); /* an outcome, not an error */
        lasr_newton_destroy(&nt);
        o.max_iter = 60;
        CHECK(lasr_newton_create(ctx, me, &law, LASR_LINSOLVE_CHOLMOD, &o, &nt) == 0);
        memset(qs[meth], 0, (size_t)nd * sizeof(double));
        st = lasr_newton_solve(ctx, nt, bc, NULL, qs[meth], &out);
        CHECK(st == 0 && out == LASR_NEWTON_CONVERGED);
        if (st)
            fprintf(stderr, "%s\n", ctx->message);
        iters[meth] = lasr_newton_get_stats(nt)->last_iterations;
        CHECK(lasr_newton_get_stats(nt)->factorizations == (meth == 0 ? 1 : iters[meth]));
        lasr_newton_destroy(&nt);
    }
    printf("cubic law: modified Newton %d iterations, full Newton %d\n", iters[0], iters[1]);
    stall_rule(ctx, m, me, bc);
    CHECK(iters[1] < iters[0] && iters[1] <= 6 && iters[0] > 2);
    double dmax = 0, qmax = 0;
    for (int64_t d = 0; d < nd; d++) {
        dmax = fmax(dmax, fabs(qs[0][d] - qs[1][d]));
        qmax = fmax(qmax, fabs(qs[1][d]));
    }
    CHECK(dmax <= 1e-6 * qmax); /* both meet rtol 1e-8 on the residual */
    free(qs[0]);
    free(qs[1]);
    /* a recoverable status of the law is passed on */
    P.fail = 1;
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    lasr_newton *nt = NULL;
    lasr_newton_create(ctx, me, &law, LASR_LINSOLVE_CHOLMOD, &o, &nt);
    double *q = calloc((size_t)nd, sizeof *q);
    lasr_newton_outcome out;
    CHECK(lasr_newton_solve(ctx, nt, bc, NULL, q, &out) == LASR_RETRY);
    lasr_newton_destroy(&nt);
    /* singular stiffness (E0 = 0 with a load) → LASR_ERR_NUMERIC, q stays finite */
    for (int kind = 0; kind < 2; kind++) {
        lasr_facet_elastic_params Z = {0.0, 0.25};
        lasr_facet_law zl = {&lasr_facet_law_elastic, &Z};
        lasr_newton_create(ctx, me, &zl, kind ? LASR_LINSOLVE_CHOLMOD : LASR_LINSOLVE_KLU, &o, &nt);
        lasr_bc_add_force(ctx, bc, 6 * 21 + 2, 1.0);
        memset(q, 0, (size_t)nd * sizeof *q);
        int st = lasr_newton_solve(ctx, nt, bc, NULL, q, &out);
        CHECK(st == LASR_ERR_NUMERIC);
        printf("singular (%s): %s\n", kind ? "cholmod" : "klu", ctx->message);
        lasr_error_clear(ctx);
        int finite = 1;
        for (int64_t d = 0; d < nd; d++)
            finite &= isfinite(q[d]);
        CHECK(finite);
        lasr_newton_destroy(&nt);
    }
    free(q);
    lasr_bc_destroy(&bc);
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    lasr_mesh *m = mm_lattice(3, 3, 3, 10.0, 0.2, 17);
    lasr_mech *me = NULL;
    CHECK(m && lasr_mech_create(ctx, m, &me) == 0);
    if (!me)
        return lasr_test_finish();
    rigid_detection(ctx, m, me);
    double *qk = compress(ctx, m, me, LASR_LINSOLVE_KLU, LASR_NEWTON_MODIFIED);
    double *qc = compress(ctx, m, me, LASR_LINSOLVE_CHOLMOD, LASR_NEWTON_MODIFIED);
    double *qf = compress(ctx, m, me, LASR_LINSOLVE_CHOLMOD, LASR_NEWTON_FULL);
    double d1 = 0, d2 = 0, qmax = 0;
    for (int64_t d = 0; d < lasr_mech_ndof(me); d++) {
        d1 = fmax(d1, fabs(qk[d] - qc[d]));
        d2 = fmax(d2, fabs(qf[d] - qc[d]));
        qmax = fmax(qmax, fabs(qc[d]));
    }
    CHECK(d1 <= 1e-9 * qmax && d2 <= 1e-9 * qmax); /* backends and methods agree */
    free(qk);
    free(qc);
    free(qf);
    pressure(ctx, m, me, LASR_LINSOLVE_KLU);
    pressure(ctx, m, me, LASR_LINSOLVE_CHOLMOD);
    nonlinear(ctx, m, me);
    lasr_mech_destroy(&me);
    lasr_mesh_destroy(&m);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
