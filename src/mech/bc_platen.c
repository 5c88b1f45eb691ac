/* bc_platen.c — a rigid frictionless top platen under a sustained axial stress σ (mech.h).
 *
 * Every node of the top face (ZMAX) gets the same prescribed u_z = U (a sliding platen;
 * the caller supports the bottom face), and U solves
 *   g(U) = R(U) + σA = 0,   R = Σ_top f_int,z the face's reaction,
 * A the face's tributary area (lasr_bc_pressure's, so that the load is the resultant of the
 * pressure load).  Secant iterations of whole equilibria (the facet history stays the
 * committed one until the caller commits): U ← U − g/k, k the slope of the last two
 * iterates when it is positive and finite (g rises with U), else the last good one; the
 * first slope is k0 = 0.6 E0 A / H, a guess of the lattice's macroscopic stiffness.
 * Converged when |g| ≤ tol, given up after 30 equilibria.
 */
#include "lasr/mech.h"

#include <math.h>

#define PLATEN_MAX_IT 30

int lasr_bc_rigid_platen(lasr_ctx *ctx, lasr_bc *bc, const lasr_mesh *m, double sigma, double E0,
                         lasr_rigid_platen *pl)
{
    lasr_bc *scratch = NULL;
    double area = 0.0;
    int rc = lasr_bc_create(ctx, LASR_DOF_PER_PARTICLE * m->n_particles, &scratch);
    if (rc == LASR_OK)
        rc = lasr_bc_pressure(ctx, scratch, m, LASR_SURF_ZMAX, sigma, &area);
    lasr_bc_destroy(&scratch);
    if (rc)
        return rc;
    double H = lasr_mech_specimen_height(m);
    pl->F = -sigma * area;
    pl->k0 = 0.6 * E0 * area / H;
    pl->node = -1;
    for (int64_t p = 0; p < m->n_particles && pl->node < 0; p++)
        if (m->surface[p] & LASR_SURF_ZMAX)
            pl->node = p;
    return lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMAX, LASR_PLATEN_SLIDING, 0.0);
}

int lasr_rigid_platen_solve(lasr_ctx *ctx, const lasr_rigid_platen *pl, lasr_newton *nt, lasr_bc *bc,
                            const lasr_mesh *m, const double *eps0_N, double U, double tol, double *q,
                            lasr_newton_outcome *out)
{
    double k = pl->k0, U_prev = 0.0, g_prev = 0.0;
    for (int it = 0; it < PLATEN_MAX_IT; it++) {
        int rc = lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMAX, LASR_PLATEN_SLIDING, U);
        if (rc == LASR_OK)
            rc = lasr_newton_solve(ctx, nt, bc, eps0_N, q, out);
        if (rc != LASR_OK || *out != LASR_NEWTON_CONVERGED)
            return rc;
        double g = lasr_mech_face_sum(m, lasr_newton_internal_force(nt), LASR_SURF_ZMAX, 2) - pl->F;
        if (fabs(g) <= tol)
            return LASR_OK;
        if (it > 0 && U != U_prev) {
            double ks = (g - g_prev) / (U - U_prev);
            if (ks > 0.0 && isfinite(ks))
                k = ks;
        }
        U_prev = U;
        g_prev = g;
        U -= g / k;
    }
    *out = LASR_NEWTON_NOT_CONVERGED;
    return LASR_OK;
}
