/* test_mech_viscosity.c — the Kelvin–Voigt viscous facet stress of the Newton driver
 * (lasr_newton_set_viscosity, newton.c banner), on a jittered lattice with the elastic law,
 * where the viscous problem has closed-form solutions:
 *  - pressure on the top face, sliding bottom: with viscosity c and reference q_ref the
 *    equilibrium K q + c K (q − q_ref) = f gives q = (q_s + c q_ref)/(1 + c), q_s the static
 *    solution; checked for q_ref = 0 and q_ref = q_s/2 to 1e-9, in one iteration (residual
 *    and matrix are consistent: the law is linear);
 *  - a free body under a uniform eigenstrain e on every facet: the stress-free motion
 *    u = e·x is the static solution and has no mechanical strain, so the viscous problem
 *    (reference q = 0, ε⁰_ref = 0) has the same solution (to 1e-9) and zero tractions:
 *    the viscous stress acts on the mechanical strain ε − ε⁰, not on the expansion;
 *  - the reported viscous force (the static residual of a viscous state) is c/(1+c)|f|
 *    for q_ref = 0, zero for the free expansion and after c = 0;
 *  - c = 0 afterwards gives back the static solution bit for bit;
 *  - a negative or non-finite c is refused.
 */
#include "facet_elastic.h"
#include "lasr/mech.h"
#include "test_mech_mesh.h"
#include "testlib.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double max_abs_diff(const double *a, const double *b, double s, int64_t n, double *amax)
{
    double d = 0;
    *amax = 0;
    for (int64_t i = 0; i < n; i++) {
        d = fmax(d, fabs(a[i] - s * b[i]));
        *amax = fmax(*amax, fabs(a[i]));
    }
    return d;
}

static void pressure_case(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me, lasr_newton *nt)
{
    const int64_t nd = lasr_mech_ndof(me);
    lasr_bc *bc = NULL;
    CHECK(lasr_bc_create(ctx, nd, &bc) == 0);
    CHECK(lasr_bc_pressure(ctx, bc, m, LASR_SURF_ZMAX, 5.0, NULL) == 0);
    lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMIN, LASR_PLATEN_SLIDING, 0.0);
    CHECK(lasr_bc_remove_rigid_modes(ctx, bc, m, NULL) == 0);
    double *qs = calloc((size_t)nd, sizeof *qs), *qv = calloc((size_t)nd, sizeof *qv);
    double *qref = calloc((size_t)nd, sizeof *qref), *q0 = calloc((size_t)nd, sizeof *q0);
    lasr_newton_outcome out = LASR_NEWTON_NOT_CONVERGED;
    CHECK(lasr_newton_solve(ctx, nt, bc, NULL, qs, &out) == 0 && out == LASR_NEWTON_CONVERGED);
    const double c = 0.5;
    for (int k = 0; k < 2; k++) {
        for (int64_t d = 0; d < nd; d++) {
            qref[d] = 0.5 * k * qs[d];
            qv[d] = 0;
        }
        CHECK(lasr_newton_set_viscosity(ctx, nt, c, qref, NULL) == 0);
        out = LASR_NEWTON_NOT_CONVERGED;
        CHECK(lasr_newton_solve(ctx, nt, bc, NULL, qv, &out) == 0 && out == LASR_NEWTON_CONVERGED);
        CHECK(lasr_newton_get_stats(nt)->last_iterations == 1);
        /* expected (q_s + c q_ref)/(1 + c) = q_s (1 + c k/2)/(1 + c) */
        double amax, d = max_abs_diff(qv, qs, (1.0 + 0.5 * c * k) / (1.0 + c), nd, &amax);
        printf("pressure, q_ref = %g q_s: max |q - closed form| = %.3g of %.3g\n", 0.5 * k, d, amax);
        CHECK(amax > 0 && d <= 1e-9 * amax);
        if (k == 0) {
            /* the viscous force c K q_v = c/(1+c) f is what the state lacks of static equilibrium */
            const double *fe = lasr_bc_force(bc);
            double f2 = 0;
            for (int64_t dd = 0; dd < nd; dd++)
                if (!lasr_bc_is_fixed(bc, dd))
                    f2 += fe[dd] * fe[dd];
            const double want = c / (1.0 + c) * sqrt(f2), got = lasr_newton_viscous_force(nt);
            printf("viscous force %.12g, expected c/(1+c) |f| = %.12g\n", got, want);
            CHECK(want > 0 && fabs(got - want) <= 1e-9 * want);
        }
    }
    CHECK(lasr_newton_set_viscosity(ctx, nt, 0.0, NULL, NULL) == 0);
    CHECK(lasr_newton_solve(ctx, nt, bc, NULL, q0, &out) == 0 && out == LASR_NEWTON_CONVERGED);
    CHECK(lasr_newton_viscous_force(nt) == 0.0);
    CHECK(memcmp(q0, qs, (size_t)nd * sizeof *qs) == 0);
    CHECK(lasr_newton_set_viscosity(ctx, nt, -1.0, qref, NULL) != 0);
    lasr_error_clear(ctx);
    CHECK(lasr_newton_set_viscosity(ctx, nt, NAN, qref, NULL) != 0);
    lasr_error_clear(ctx);
    free(qs);
    free(qv);
    free(qref);
    free(q0);
    lasr_bc_destroy(&bc);
}

static void eigenstrain_case(lasr_ctx *ctx, const lasr_mesh *m, const lasr_mech *me, lasr_newton *nt)
{
    const int64_t nd = lasr_mech_ndof(me), nf = m->n_facets;
    lasr_bc *bc = NULL;
    CHECK(lasr_bc_create(ctx, nd, &bc) == 0);
    int64_t anchor;
    CHECK(lasr_bc_remove_rigid_modes(ctx, bc, m, &anchor) == 0);
    double *e0 = malloc((size_t)nf * sizeof *e0);
    for (int64_t f = 0; f < nf; f++)
        e0[f] = 1e-3;
    double *qs = calloc((size_t)nd, sizeof *qs), *qv = calloc((size_t)nd, sizeof *qv);
    double *qref = calloc((size_t)nd, sizeof *qref);
    lasr_newton_outcome out = LASR_NEWTON_NOT_CONVERGED;
    CHECK(lasr_newton_solve(ctx, nt, bc, e0, qs, &out) == 0 && out == LASR_NEWTON_CONVERGED);
    CHECK(lasr_newton_set_viscosity(ctx, nt, 2.0, qref, NULL) == 0);
    out = LASR_NEWTON_NOT_CONVERGED;
    CHECK(lasr_newton_solve(ctx, nt, bc, e0, qv, &out) == 0 && out == LASR_NEWTON_CONVERGED);
    double amax, d = max_abs_diff(qv, qs, 1.0, nd, &amax);
    double tmax = 0;
    for (int k = 0; k < 3; k++)
        for (int64_t f = 0; f < nf; f++)
            tmax = fmax(tmax, fabs(lasr_newton_traction(nt, k)[f]));
    printf("free expansion: max |q_visc - q_static| = %.3g of %.3g, max traction %.3g MPa\n", d, amax, tmax);
    CHECK(amax > 0 && d <= 1e-9 * amax);
    /* E0 e = 44 MPa would be the traction of the fully restrained expansion */
    CHECK(tmax <= 1e-9 * 43748 * 1e-3);
    CHECK(lasr_newton_viscous_force(nt) <= 1e-9 * lasr_newton_get_stats(nt)->last_reference + 1e-12);
    CHECK(lasr_newton_set_viscosity(ctx, nt, 0.0, NULL, NULL) == 0);
    free(e0);
    free(qs);
    free(qv);
    free(qref);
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
    lasr_facet_elastic_params P = {43748, 0.25};
    lasr_facet_law law = {&lasr_facet_law_elastic, &P};
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    lasr_newton *nt = NULL;
    CHECK(lasr_newton_create(ctx, me, &law, LASR_LINSOLVE_CHOLMOD, &o, &nt) == 0);
    if (nt) {
        pressure_case(ctx, m, me, nt);
        eigenstrain_case(ctx, m, me, nt);
    }
    lasr_newton_destroy(&nt);
    lasr_mech_destroy(&me);
    lasr_mesh_destroy(&m);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
