/* test_mech_moduli.c — verification.md item 11: macroscopic E and ν of generated cubes in
 * uniaxial stress (sliding platens, prescribed platen displacement, elastic facets
 * E0, α = 0.25), over seeds and two sizes, with both linear solvers.
 *
 * Reference values (ldpm.md §7): the affine (uniform-strain) estimate for isotropic facet
 * orientations E_aff = E0(2+3α)/(4+α) = 0.647 E0, ν_aff = (1−α)/(4+α) = 0.176; relaxed random
 * LDPM meshes are quoted ≈ 8–9 % softer (E ≈ 0.59 E0, ν ≈ 0.18).
 *
 * A rigorous bound on each mesh (minimum potential energy): the affine field u = ε (x − x_a),
 * θ = 0, with ε_zz the platen strain and ε_xx, ε_yy, ε_xy free, is kinematically admissible for
 * sliding platens plus the anchor, so the computed E is at most the mesh's own Voigt value
 *   E_V = min over (ε_xx, ε_yy, ε_xy) of 2W/ε_zz²,  W = (1/2V) Σ_f A ℓ [E0 ε_N² + α E0 |ε_T|²],
 * ε_N = n·εn, ε_T = (I − nn) εn.  E_V equals E_aff only for isotropic facet orientations;
 * on these meshes it is 3–7 % higher (the surface nodes sit on an axis-aligned grid), while
 * the bulk part is exact: 2W/e² = 3E0 for ε = e I because Σ A ℓ = 3V.
 *
 * Measured on these meshes (d 8–16 mm, 100 and 150 mm cubes): E ≈ 0.62–0.645 E0 and
 * ν ≈ 0.171–0.178, i.e. 6–7 % below the mesh's own E_V but stiffer than the quoted 0.59
 * (the surface nodes, on a regular grid, are about half of the particles at this resolution;
 * a 100 mm cube with d 4–12 mm still gives 0.626).  The bands therefore are: E < E_V (rigorous, to the solver's
 * backward error), E/E_V > 0.90 (relaxation of more than 10 % would mean a wrong kinematics
 * or tessellation), E within [0.56, 0.647] E0 (0.59 minus 5 % up to the isotropic affine
 * value), ν within [0.15, 0.21] (0.18 ± 0.03), and the seed scatter of E shrinking from the
 * 100 mm to the 150 mm cube. */
#include "facet_elastic.h"
#include "lasr/geom.h"
#include "lasr/mech.h"
#include "testlib.h"
#include <stdlib.h>

/* The mesh's Voigt (affine) modulus under sliding-platen uniaxial stress, see above. */
static double voigt_E(const lasr_mesh *m, double E0, double alpha)
{
    /* v = (ε_xx, ε_yy, ε_zz, ε_xy); εn = G v; ε_N = gN·v; 2W V = vᵀ M v */
    double M[4][4] = {{0}};
    for (int64_t f = 0; f < m->n_facets; f++) {
        const double *n = m->facet_frame + 9 * f;
        double G[3][4] = {{n[0], 0, 0, n[1]}, {0, n[1], 0, n[0]}, {0, 0, n[2], 0}};
        double gN[4] = {n[0] * n[0], n[1] * n[1], n[2] * n[2], 2 * n[0] * n[1]};
        double w = m->facet_area[f] * m->facet_length[f];
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++) {
                double gg = G[0][a] * G[0][b] + G[1][a] * G[1][b] + G[2][a] * G[2][b];
                M[a][b] += w * ((1 - alpha) * E0 * gN[a] * gN[b] + alpha * E0 * gg);
            }
    }
    /* Schur complement on ε_zz (index 2) of the free block {0, 1, 3} */
    const int fr[3] = {0, 1, 3};
    double A[3][3], bvec[3];
    for (int a = 0; a < 3; a++) {
        bvec[a] = M[fr[a]][2];
        for (int b = 0; b < 3; b++)
            A[a][b] = M[fr[a]][fr[b]];
    }
    /* solve A y = b by Gaussian elimination (3x3, SPD) */
    for (int k = 0; k < 3; k++)
        for (int r = k + 1; r < 3; r++) {
            double l = A[r][k] / A[k][k];
            for (int c = k; c < 3; c++)
                A[r][c] -= l * A[k][c];
            bvec[r] -= l * bvec[k];
        }
    double y[3];
    for (int k = 2; k >= 0; k--) {
        double s = bvec[k];
        for (int c = k + 1; c < 3; c++)
            s -= A[k][c] * y[c];
        y[k] = s / A[k][k];
    }
    double schur = M[2][2];
    for (int a = 0; a < 3; a++)
        schur -= M[2][fr[a]] * y[a];
    return schur / m->volume_specimen;
}

/* 2W V / e² under ε = e I: Σ A ℓ E0 (ε_N = e, ε_T = 0 on every facet). */
static double bulk_2W(const lasr_mesh *m, double E0)
{
    double s = 0;
    for (int64_t f = 0; f < m->n_facets; f++)
        s += m->facet_area[f] * m->facet_length[f] * E0;
    return s;
}

static int moduli(lasr_ctx *ctx, const lasr_mesh *m, lasr_linsolve_kind kind, double E0, double *E,
                  double *nu)
{
    lasr_mech *me = NULL;
    lasr_newton *nt = NULL;
    lasr_bc *bc = NULL;
    double *q = NULL;
    int st = lasr_mech_create(ctx, m, &me);
    if (st)
        return st;
    const int64_t nd = lasr_mech_ndof(me);
    lasr_facet_elastic_params P = {E0, 0.25};
    lasr_facet_law law = {&lasr_facet_law_elastic, &P};
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    const double H = m->specimen.size[2], strain = -1e-4;
    lasr_newton_outcome out;
    if ((st = lasr_newton_create(ctx, me, &law, kind, &o, &nt)) || (st = lasr_bc_create(ctx, nd, &bc)) ||
        (st = lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMIN, LASR_PLATEN_SLIDING, 0.0)) ||
        (st = lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMAX, LASR_PLATEN_SLIDING, strain * H)) ||
        (st = lasr_bc_remove_rigid_modes(ctx, bc, m, NULL)))
        goto done;
    q = calloc((size_t)nd, sizeof *q);
    if ((st = lasr_newton_solve(ctx, nt, bc, NULL, q, &out)))
        goto done;
    if (out != LASR_NEWTON_CONVERGED) {
        st = LASR_ERR_NUMERIC;
        goto done;
    }
    double eps[3];
    if ((st = lasr_mech_specimen_strain(ctx, m, q, eps)))
        goto done;
    const double area = m->specimen.size[0] * m->specimen.size[1];
    const double sigma = lasr_mech_face_sum(m, lasr_newton_internal_force(nt), LASR_SURF_ZMAX, 2) / area;
    *E = sigma / eps[0];
    *nu = -eps[1] / eps[0];
done:
    free(q);
    lasr_bc_destroy(&bc);
    lasr_newton_destroy(&nt);
    lasr_mech_destroy(&me);
    return st;
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    const double E0 = 43748, alpha = 0.25;
    const double Eaff = (2 + 3 * alpha) / (4 + alpha), nuaff = (1 - alpha) / (4 + alpha);
    const double sizes[2] = {100, 150};
    enum { NSEED = 4 };
    double mean[2], sd[2];
    for (int s = 0; s < 2; s++) {
        double Es[NSEED], sum = 0;
        for (int seed = 0; seed < NSEED; seed++) {
            lasr_geom_config cfg = {
                .specimen = {.shape = LASR_SHAPE_PRISM, .size = {sizes[s], sizes[s], sizes[s]}},
                .mix = {.cement_kg_m3 = 300, .water_cement = 0.5, .air_fraction = 0.03,
                        .rho_cement = 3150, .rho_water = 1000, .d_min = 8, .d_max = 16, .fuller_n = 0.5},
                .seed = (uint64_t)(seed + 1), .gap_kappa = 0.2, .surface_clearance = 0.5,
                .boundary_spacing = 1.5, .max_attempts_per_particle = 100000};
            lasr_mesh *m = NULL;
            int st = lasr_mesh_generate(ctx, &cfg, NULL, &m);
            CHECK(st == 0);
            if (st) {
                fprintf(stderr, "%s\n", ctx->message);
                lasr_error_clear(ctx);
                Es[seed] = NAN;
                continue;
            }
            double E[2] = {0, 0}, nu[2] = {0, 0};
            /* KLU (no BLAS, ~20x slower here) on the smaller cube only */
            for (int k = s == 0 ? 0 : 1; k < 2; k++) {
                st = moduli(ctx, m, k ? LASR_LINSOLVE_CHOLMOD : LASR_LINSOLVE_KLU, E0, &E[k], &nu[k]);
                CHECK(st == 0);
                if (st) {
                    fprintf(stderr, "%s\n", ctx->message);
                    lasr_error_clear(ctx);
                }
            }
            if (s == 0) { /* both backends solve the same system: agree to the backward error */
                CHECK_CLOSE(E[1], E[0], 1e-8, 0);
                CHECK_CLOSE(nu[1], nu[0], 1e-8, 0);
            }
            const double EV = voigt_E(m, E0, alpha);
            printf("cube %g mm seed %d: %lld particles (%lld aggregates): E/E0 = %.4f  nu = %.4f  "
                   "E_V/E0 = %.4f  E/E_V = %.4f\n",
                   sizes[s], seed + 1, (long long)m->n_particles, (long long)m->n_aggregates, E[1] / E0, nu[1],
                   EV / E0, E[1] / EV);
            CHECK(E[1] <= EV * (1 + 1e-8)); /* minimum potential energy */
            CHECK(E[1] / EV > 0.90);
            /* E_V exceeds the isotropic E_aff by the anisotropy of the facet orientations (the
             * axis-aligned grid of surface nodes; measured +3..+7 %) */
            CHECK(EV >= Eaff * E0 && EV < 1.10 * Eaff * E0);
            /* exact identity: under ε = e I every facet has ε_N = e, ε_T = 0, so
             * 2W/e² = 3 E0 Σ Aℓ/(3V) = 9K with K = E0/3, since Σ Aℓ = 3V (item 1) */
            CHECK_CLOSE(bulk_2W(m, E0) / m->volume_specimen, 3 * E0, 1e-9, 0);
            CHECK(E[1] > 0.56 * E0 && E[1] < Eaff * E0);
            CHECK(nu[1] > 0.15 && nu[1] < 0.21);
            Es[seed] = E[1] / E0;
            sum += Es[seed];
            lasr_mesh_destroy(&m);
        }
        mean[s] = sum / NSEED;
        double v = 0;
        for (int seed = 0; seed < NSEED; seed++)
            v += (Es[seed] - mean[s]) * (Es[seed] - mean[s]);
        sd[s] = sqrt(v / (NSEED - 1));
        printf("cube %g mm: mean E/E0 = %.4f, seed sd = %.4f (affine %.4f, nu_aff %.4f)\n", sizes[s], mean[s],
               sd[s], Eaff, nuaff);
    }
    CHECK(sd[1] < sd[0]); /* scatter shrinks with size */
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
