/* test_mech_eigenstrain.c — verification.md item 10: a free body with the uniform normal
 * eigenstrain ε⁰_N = e on every facet and only the rigid-body modes removed is stress-free
 * with u = e (x − x_anchor), θ = 0, and its measured volumetric strain is 3e.
 *
 * Why exact: u = e x gives [u] = e ℓ n on every facet, so ε_N = e, ε_M = ε_L = 0 and every
 * traction vanishes (ldpm.md §7).  The anchor (all 6 DOFs of one particle fixed) is
 * statically determinate, so nothing restrains the expansion.  Meshes: a jittered Kuhn
 * lattice, the pre-processor cube, a generated prism and a generated cylinder; solvers KLU
 * and CHOLMOD. */
#include "facet_elastic.h"
#include "lasr/geom.h"
#include "lasr/mech.h"
#include "../unit/test_mech_mesh.h"
#include "testlib.h"
#include <stdlib.h>

static void run(lasr_ctx *ctx, const lasr_mesh *m, const char *what, lasr_linsolve_kind kind)
{
    const double e = 1e-3, E0 = 43748;
    lasr_mech *me = NULL;
    CHECK(lasr_mech_create(ctx, m, &me) == 0);
    if (!me)
        return;
    const int64_t nd = lasr_mech_ndof(me), nf = m->n_facets;
    lasr_facet_elastic_params P = {E0, 0.25};
    lasr_facet_law law = {&lasr_facet_law_elastic, &P};
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    lasr_newton *nt = NULL;
    lasr_bc *bc = NULL;
    CHECK(lasr_newton_create(ctx, me, &law, kind, &o, &nt) == 0);
    CHECK(lasr_bc_create(ctx, nd, &bc) == 0);
    int64_t a = -1;
    CHECK(lasr_bc_remove_rigid_modes(ctx, bc, m, &a) == 0);
    CHECK(lasr_bc_n_fixed(bc) == 6); /* exactly the six rigid modes */
    double *eps0 = malloc((size_t)nf * sizeof *eps0), *q = calloc((size_t)nd, sizeof *q);
    for (int64_t f = 0; f < nf; f++)
        eps0[f] = e;
    lasr_newton_outcome out = LASR_NEWTON_NOT_CONVERGED;
    int st = lasr_newton_solve(ctx, nt, bc, eps0, q, &out);
    CHECK(st == 0 && out == LASR_NEWTON_CONVERGED);
    if (st)
        fprintf(stderr, "%s\n", ctx->message);
    CHECK(lasr_newton_get_stats(nt)->last_iterations == 1);
    double L = 0, du = 0, th = 0, sig = 0;
    for (int k = 0; k < 3; k++)
        L = fmax(L, m->specimen.size[k]);
    L = fmax(L, fmax(m->specimen.diameter, m->specimen.height));
    for (int64_t p = 0; p < m->n_particles; p++)
        for (int k = 0; k < 3; k++) {
            du = fmax(du, fabs(q[6 * p + k] - e * (m->x[3 * p + k] - m->x[3 * a + k])));
            th = fmax(th, fabs(q[6 * p + 3 + k]));
        }
    for (int k = 0; k < 3; k++)
        for (int64_t f = 0; f < nf; f++)
            sig = fmax(sig, fabs(lasr_newton_traction(nt, k)[f]));
    double eps[3];
    CHECK(lasr_mech_specimen_strain(ctx, m, q, eps) == 0);
    printf("%s (%s): %lld particles, max|u - e(x-xa)|/(eL) = %.1e, max|theta|/e = %.1e, "
           "max|sigma|/(E0 e) = %.1e, eps_vol/3e - 1 = %.1e\n",
           what, lasr_newton_linear_solver(nt), (long long)m->n_particles, du / (e * L), th / e,
           sig / (E0 * e), eps[2] / (3 * e) - 1);
    /* Tolerances: the solve has normwise backward error < 1e-9 (linsolve check) and these
     * matrices have condition numbers up to ~1e6, so the forward error is bounded by about
     * 1e-10 relative in practice (measured ~1e-13); 1e-8 leaves room and would still catch
     * any systematic error (a wrong sign or lever arm gives O(1)). */
    CHECK(du <= 1e-8 * e * L);
    CHECK(th <= 1e-8 * e);
    CHECK(sig <= 1e-8 * E0 * e);
    CHECK_CLOSE(eps[0], e, 1e-8, 0);
    CHECK_CLOSE(eps[1], e, 1e-8, 0);
    CHECK_CLOSE(eps[2], 3 * e, 1e-8, 0);
    free(eps0);
    free(q);
    lasr_bc_destroy(&bc);
    lasr_newton_destroy(&nt);
    lasr_mech_destroy(&me);
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    lasr_mesh *meshes[4] = {NULL, NULL, NULL, NULL};
    const char *names[4] = {"Kuhn lattice", "pre-processor cube20", "generated prism 100x100x150",
                            "generated cylinder D100x150"};
    meshes[0] = mm_lattice(4, 3, 5, 10.0, 0.2, 23);
    if (lasr_mesh_read_preprocessor(ctx, lasr_test_source_path("tests/data/ldpm-preprocessor/cube20/LDPMgeo000"),
                                    3.0, &meshes[1]))
        fprintf(stderr, "%s\n", ctx->message);
    lasr_geom_config cfg = {
        .specimen = {.shape = LASR_SHAPE_PRISM, .size = {100, 100, 150}},
        .mix = {.cement_kg_m3 = 300, .water_cement = 0.5, .air_fraction = 0.03, .rho_cement = 3150,
                .rho_water = 1000, .d_min = 8, .d_max = 16, .fuller_n = 0.5},
        .seed = 3, .gap_kappa = 0.2, .surface_clearance = 0.5, .boundary_spacing = 1.5,
        .max_attempts_per_particle = 100000};
    if (lasr_mesh_generate(ctx, &cfg, NULL, &meshes[2]))
        fprintf(stderr, "%s\n", ctx->message);
    /* cylinder: the lateral strain is the mean radial displacement over the radius */
    cfg.specimen = (lasr_specimen){.shape = LASR_SHAPE_CYLINDER, .diameter = 100, .height = 150};
    if (lasr_mesh_generate(ctx, &cfg, NULL, &meshes[3]))
        fprintf(stderr, "%s\n", ctx->message);
    for (int k = 0; k < 4; k++) {
        CHECK(meshes[k] != NULL);
        if (!meshes[k])
            continue;
        run(ctx, meshes[k], names[k], LASR_LINSOLVE_KLU);
        run(ctx, meshes[k], names[k], LASR_LINSOLVE_CHOLMOD);
        lasr_mesh_destroy(&meshes[k]);
    }
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
