/* test_mech_volstrain.c — the tet volumetric strain ε_V = (V − V0)/(3V0) fed to the facet
 * law's pore collapse (lasr_mech_tet_volumetric_strain, lasr_mech_facet_volumetric_strain;
 * ldpm.md §4):
 *  1. a uniform strain field u = ε x (+ arbitrary particle rotations, which must not enter)
 *     gives tr(ε)/3 on every tet, to round-off;
 *  2. a rigid motion (translation + small rotation, the linearized one) gives 0;
 *  3. for a random small field the linearized value matches the exact (V − V0)/(3V0) of the
 *     displaced vertices to second order in the displacement;
 *  4. the per-facet version copies the tet's value to its 12 facets and removes a uniform
 *     eigenstrain ε⁰ exactly (ε_V − ε⁰). */
#include "lasr/mech.h"
#include "test_mech_mesh.h"
#include "testlib.h"
#include <stdlib.h>

static double det6(const double *a, const double *b, const double *c, const double *d)
{
    double e1[3], e2[3], e3[3], g[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = b[k] - a[k];
        e2[k] = c[k] - a[k];
        e3[k] = d[k] - a[k];
    }
    mm_cross(e2, e3, g);
    return e1[0] * g[0] + e1[1] * g[1] + e1[2] * g[2];
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    lasr_mesh *m = mm_lattice(3, 3, 4, 10.0, 0.25, 5);
    lasr_mech *me = NULL;
    CHECK(m && lasr_mech_create(ctx, m, &me) == 0);
    if (!me)
        return lasr_test_finish();
    const int64_t np = m->n_particles, nt = m->n_tets, nf = m->n_facets, nd = 6 * np;
    double *q = calloc((size_t)nd, sizeof *q), *ev = calloc((size_t)nt, sizeof *ev);
    double *evf = calloc((size_t)nf, sizeof *evf), *e0 = calloc((size_t)nf, sizeof *e0);
    double *xp = calloc((size_t)(3 * np), sizeof *xp);
    CHECK(q && ev && evf && e0 && xp);
    if (!q || !ev || !evf || !e0 || !xp)
        return lasr_test_finish();
    /* every tet positively oriented (the formula's sign convention) */
    int pos = 1;
    for (int64_t t = 0; t < nt; t++) {
        const int64_t *v = m->tet + 4 * t;
        pos &= det6(m->x + 3 * v[0], m->x + 3 * v[1], m->x + 3 * v[2], m->x + 3 * v[3]) > 0;
    }
    CHECK(pos);

    /* 1. uniform (non-symmetric) strain ε, trace 1.7e-3, plus arbitrary rotations */
    const double E[3][3] = {{1e-3, 2e-4, -3e-4}, {-1e-4, -5e-4, 4e-4}, {6e-4, 1e-4, 1.2e-3}};
    const double tr = E[0][0] + E[1][1] + E[2][2];
    for (int64_t p = 0; p < np; p++)
        for (int a = 0; a < 3; a++) {
            q[6 * p + a] = E[a][0] * m->x[3 * p] + E[a][1] * m->x[3 * p + 1] + E[a][2] * m->x[3 * p + 2];
            q[6 * p + 3 + a] = 1e-3 * (double)((p * 7 + a * 3) % 5); /* must not enter */
        }
    lasr_mech_tet_volumetric_strain(me, q, ev);
    double err = 0;
    for (int64_t t = 0; t < nt; t++)
        err = fmax(err, fabs(ev[t] - tr / 3));
    /* round-off: sums of O(10) terms of size |ε| h³ over 6V0 ~ h³: a few ulp of 1e-3 */
    CHECK_CLOSE(err, 0.0, 0, 1e-15);

    /* 4. per facet: the same value on the tet's 12 facets, a uniform eigenstrain removed */
    for (int64_t f = 0; f < nf; f++)
        e0[f] = 4e-4;
    lasr_mech_facet_volumetric_strain(me, q, e0, evf);
    double errf = 0;
    for (int64_t f = 0; f < nf; f++)
        errf = fmax(errf, fabs(evf[f] - (tr / 3 - 4e-4)));
    CHECK_CLOSE(errf, 0.0, 0, 1e-15); /* round-off as above, plus the weighted mean of a constant */
    lasr_mech_facet_volumetric_strain(me, q, NULL, evf);
    errf = 0;
    for (int64_t f = 0; f < nf; f++)
        errf = fmax(errf, fabs(evf[f] - ev[f / 12]));
    CHECK(errf == 0.0); /* a copy */

    /* 2. rigid motion: translation c + θ × x (linearized rotation) */
    const double c[3] = {0.3, -0.2, 0.5}, th[3] = {2e-3, -1e-3, 3e-3};
    for (int64_t p = 0; p < np; p++) {
        double r[3];
        mm_cross(th, m->x + 3 * p, r);
        for (int a = 0; a < 3; a++) {
            q[6 * p + a] = c[a] + r[a];
            q[6 * p + 3 + a] = th[a];
        }
    }
    lasr_mech_tet_volumetric_strain(me, q, ev);
    err = 0;
    for (int64_t t = 0; t < nt; t++)
        err = fmax(err, fabs(ev[t]));
    /* round-off: displacements up to |θ| 40 mm + |c| ~ 0.2 mm against h = 10 mm: 1e-15 relative */
    CHECK_CLOSE(err, 0.0, 0, 1e-15);

    /* 3. random field of amplitude a = 1e-4 h: linearized against exact, error O((a/h)²) */
    unsigned long long seed = 99;
    const double amp = 1e-3;
    for (int64_t p = 0; p < np; p++)
        for (int a = 0; a < 3; a++) {
            q[6 * p + a] = amp * (2 * mm_uniform(&seed) - 1);
            xp[3 * p + a] = m->x[3 * p + a] + q[6 * p + a];
        }
    lasr_mech_tet_volumetric_strain(me, q, ev);
    double emax = 0, dmax = 0;
    for (int64_t t = 0; t < nt; t++) {
        const int64_t *v = m->tet + 4 * t;
        double V0 = det6(m->x + 3 * v[0], m->x + 3 * v[1], m->x + 3 * v[2], m->x + 3 * v[3]);
        double V = det6(xp + 3 * v[0], xp + 3 * v[1], xp + 3 * v[2], xp + 3 * v[3]);
        double exact = (V - V0) / (3 * V0);
        emax = fmax(emax, fabs(ev[t] - exact));
        dmax = fmax(dmax, fabs(exact));
    }
    CHECK(dmax > 1e-6); /* the field does change the volumes (first order, amp/h = 1e-4) */
    /* second order: (amp/h_min)² with h_min ≥ 0.5 h = 5 mm (jitter 0.25) times a factor 10 for
     * the number of quadratic terms over the volume's sliver factor */
    CHECK(emax < 10 * (amp / 5.0) * (amp / 5.0) * 100);
    CHECK(emax < 1e-3 * dmax);

    free(q);
    free(ev);
    free(evf);
    free(e0);
    free(xp);
    lasr_mech_destroy(&me);
    lasr_mesh_destroy(&m);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
