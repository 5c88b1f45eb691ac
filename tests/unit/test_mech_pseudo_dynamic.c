/* test_mech_pseudo_dynamic.c — the pseudo-dynamic equilibrium paths of the driver
 * (mech.h lasr_equilibrium_kind, src/mech/pseudo_dynamic.c) on a jittered 3×3×3-cell
 * lattice (64 particles, 1 944 facets) with the elastic law.
 *
 * 1. Uniaxial compression by sliding platens (strain −1e-4): both paths (stiffness_relaxation,
 *    dynamic_relaxation) reach the static solution of the Newton path (exact for the linear
 *    law): max |q − q_static| ≤ 1e-7 max |q_static| at dyn_rtol 1e-10 (the residual bound
 *    times the conditioning of this small lattice, with margin); the accepted state's
 *    static residual ratio is ≤ dyn_rtol and its kinetic/strain energy ratio ≥ 0; the K0
 *    mass needs fewer pseudo steps than the lumped one (the point of P = K0: every elastic
 *    mode at one pseudo-frequency, and its elastic predictor is exact for this linear
 *    law); the prescribed platen values are met exactly.
 * 2. Free expansion under a uniform eigenstrain e = 1e-4 on every facet, only the rigid modes
 *    removed: the exact stress-free state u = e (x − x_anchor), θ = 0 (ldpm.md §7) within
 *    1e-8 e L, after at least the ramp's pseudo steps.
 * 3. A call that is given up (3 pseudo steps of the lumped path allowed) leaves the
 *    committed state alone: the same call again gives bit-identical DOFs and residual.
 * 4. Restart: a second driver given the first one's committed velocity, momentum,
 *    slowest-mode estimate and eigenstrain (what a checkpoint holds) solves the next
 *    increment bit-identically to the first.
 */
#include "testlib.h"
#include "test_mech_mesh.h"

#include "facet_elastic.h"
#include "lasr/mech.h"

#include <stdio.h>
#include <string.h>

static lasr_facet_elastic_params P = {43748, 0.25};

static lasr_newton *driver(lasr_ctx *ctx, const lasr_mech *me, lasr_equilibrium_kind eq, int max_steps, double rtol)
{
    lasr_facet_law law = {&lasr_facet_law_elastic, &P};
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    o.equilibrium = eq;
    o.dyn_max_steps = max_steps;
    o.dyn_rtol = rtol;
    if (eq == LASR_EQ_STATIC)
        o.rtol = 1e-12;
    lasr_newton *nt = NULL;
    CHECK(lasr_newton_create(ctx, me, &law, LASR_LINSOLVE_CHOLMOD, &o, &nt) == 0);
    return nt;
}

static lasr_bc *platens(lasr_ctx *ctx, const lasr_mesh *m, int64_t nd, double u_top)
{
    lasr_bc *bc = NULL;
    CHECK(lasr_bc_create(ctx, nd, &bc) == 0);
    lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMIN, LASR_PLATEN_SLIDING, 0.0);
    lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMAX, LASR_PLATEN_SLIDING, u_top);
    CHECK(lasr_bc_remove_rigid_modes(ctx, bc, m, NULL) == 0);
    return bc;
}

static double max_abs_diff(const double *a, const double *b, int64_t n, double *amax)
{
    double d = 0;
    *amax = 0;
    for (int64_t k = 0; k < n; k++) {
        d = fmax(d, fabs(a[k] - b[k]));
        *amax = fmax(*amax, fabs(b[k]));
    }
    return d;
}

static void compression(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me)
{
    const int64_t nd = lasr_mech_ndof(me);
    const double u_top = -1e-4 * m->specimen.size[2];
    lasr_bc *bc = platens(ctx, m, nd, u_top);
    double *qs = calloc((size_t)nd, sizeof *qs), *q = calloc((size_t)nd, sizeof *q);
    lasr_newton *ns = driver(ctx, me, LASR_EQ_STATIC, 1, 1e-10);
    lasr_newton_outcome out = LASR_NEWTON_NOT_CONVERGED;
    CHECK(lasr_newton_solve(ctx, ns, bc, NULL, qs, &out) == 0 && out == LASR_NEWTON_CONVERGED);
    int steps[2] = {0, 0};
    const lasr_equilibrium_kind kinds[2] = {LASR_EQ_STIFFNESS_RELAXATION, LASR_EQ_DYNAMIC_RELAXATION};
    for (int i = 0; i < 2; i++) {
        lasr_newton *nt = driver(ctx, me, kinds[i], 200000, 1e-10);
        memset(q, 0, (size_t)nd * sizeof *q);
        out = LASR_NEWTON_NOT_CONVERGED;
        CHECK(lasr_newton_solve(ctx, nt, bc, NULL, q, &out) == 0 && out == LASR_NEWTON_CONVERGED);
        double qmax, d = max_abs_diff(q, qs, nd, &qmax);
        const lasr_newton_stats *st = lasr_newton_get_stats(nt);
        steps[i] = st->last_iterations;
        printf("%s: %d pseudo steps, |q - q_static| = %.3g of %.3g, static residual %.3g, kinetic/strain %.3g\n",
               lasr_newton_equilibrium_name(nt), steps[i], d, qmax, st->last_static_ratio, st->last_ke_ratio);
        CHECK(d <= 1e-7 * qmax);
        CHECK(st->last_static_ratio <= 1e-10 && st->last_ke_ratio >= 0);
        CHECK(lasr_newton_velocity(nt) != NULL);
        int exact = 1;
        for (int64_t p = 0; p < m->n_particles; p++)
            if (m->surface[p] & LASR_SURF_ZMAX)
                exact &= q[6 * p + 2] == u_top;
        CHECK(exact);
        lasr_newton_destroy(&nt);
    }
    CHECK(steps[0] < steps[1]);
    free(qs);
    free(q);
    lasr_newton_destroy(&ns);
    lasr_bc_destroy(&bc);
}

static void free_expansion(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me)
{
    const int64_t nd = lasr_mech_ndof(me), nf = m->n_facets;
    const double e = 1e-4;
    lasr_bc *bc = NULL;
    int64_t anchor = -1;
    CHECK(lasr_bc_create(ctx, nd, &bc) == 0 && lasr_bc_remove_rigid_modes(ctx, bc, m, &anchor) == 0);
    double *eps0 = malloc((size_t)nf * sizeof *eps0), *q = calloc((size_t)nd, sizeof *q);
    for (int64_t f = 0; f < nf; f++)
        eps0[f] = e;
    lasr_newton *nt = driver(ctx, me, LASR_EQ_STIFFNESS_RELAXATION, 20000, 1e-12);
    lasr_newton_outcome out = LASR_NEWTON_NOT_CONVERGED;
    CHECK(lasr_newton_solve(ctx, nt, bc, eps0, q, &out) == 0 && out == LASR_NEWTON_CONVERGED);
    const double *xa = m->x + 3 * anchor;
    double err = 0, L = 0;
    for (int64_t p = 0; p < m->n_particles; p++)
        for (int k = 0; k < 3; k++) {
            err = fmax(err, fabs(q[6 * p + k] - e * (m->x[3 * p + k] - xa[k])));
            err = fmax(err, fabs(q[6 * p + 3 + k]));
            L = fmax(L, fabs(m->x[3 * p + k] - xa[k]));
        }
    printf("free expansion: %d pseudo steps, max error %.3g (e L = %.3g)\n", lasr_newton_get_stats(nt)->last_iterations,
           err, e * L);
    CHECK(err <= 1e-8 * e * L);
    CHECK(lasr_newton_get_stats(nt)->last_iterations >= 7); /* the ramp: one period 2π at λ = 1 */
    free(eps0);
    free(q);
    lasr_newton_destroy(&nt);
    lasr_bc_destroy(&bc);
}

static void rollback_and_restart(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me)
{
    const int64_t nd = lasr_mech_ndof(me);
    const double H = m->specimen.size[2];
    lasr_bc *bc = platens(ctx, m, nd, -1e-4 * H);
    double *q1 = calloc((size_t)nd, sizeof *q1), *q2 = calloc((size_t)nd, sizeof *q2);
    /* the lumped path: the K0 path's elastic predictor would solve this in one step */
    lasr_newton *nt = driver(ctx, me, LASR_EQ_DYNAMIC_RELAXATION, 3, 1e-10);
    lasr_newton_outcome o1 = LASR_NEWTON_CONVERGED, o2 = LASR_NEWTON_CONVERGED;
    CHECK(lasr_newton_solve(ctx, nt, bc, NULL, q1, &o1) == 0 && o1 == LASR_NEWTON_NOT_CONVERGED);
    const double r1 = lasr_newton_get_stats(nt)->last_residual;
    CHECK(lasr_newton_solve(ctx, nt, bc, NULL, q2, &o2) == 0 && o2 == LASR_NEWTON_NOT_CONVERGED);
    CHECK(memcmp(q1, q2, (size_t)nd * sizeof *q1) == 0 && lasr_newton_get_stats(nt)->last_residual == r1);
    lasr_newton_destroy(&nt);

    /* first increment on driver a, committed; driver b gets a's committed state */
    lasr_newton *a = driver(ctx, me, LASR_EQ_STIFFNESS_RELAXATION, 20000, 1e-8);
    lasr_newton *b = driver(ctx, me, LASR_EQ_STIFFNESS_RELAXATION, 20000, 1e-8);
    memset(q1, 0, (size_t)nd * sizeof *q1);
    CHECK(lasr_newton_solve(ctx, a, bc, NULL, q1, &o1) == 0 && o1 == LASR_NEWTON_CONVERGED);
    lasr_newton_commit(a);
    lasr_newton_set_dynamic_state(b, lasr_newton_velocity(a), lasr_newton_momentum(a), lasr_newton_slowest_mode(a));
    lasr_newton_set_committed_eigenstrain(b, NULL);
    memcpy(q2, q1, (size_t)nd * sizeof *q2);
    for (int64_t p = 0; p < m->n_particles; p++)
        if (m->surface[p] & LASR_SURF_ZMAX)
            lasr_bc_fix(ctx, bc, 6 * p + 2, -2e-4 * H);
    CHECK(lasr_newton_solve(ctx, a, bc, NULL, q1, &o1) == 0 && o1 == LASR_NEWTON_CONVERGED);
    CHECK(lasr_newton_solve(ctx, b, bc, NULL, q2, &o2) == 0 && o2 == LASR_NEWTON_CONVERGED);
    CHECK(memcmp(q1, q2, (size_t)nd * sizeof *q1) == 0);
    CHECK(lasr_newton_get_stats(a)->last_iterations == lasr_newton_get_stats(b)->last_iterations);
    free(q1);
    free(q2);
    lasr_newton_destroy(&a);
    lasr_newton_destroy(&b);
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
    compression(ctx, m, me);
    free_expansion(ctx, m, me);
    rollback_and_restart(ctx, m, me);
    lasr_mech_destroy(&me);
    lasr_mesh_destroy(&m);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
