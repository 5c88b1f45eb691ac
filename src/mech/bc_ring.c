/* bc_ring.c — passive lateral restraint of a cylinder by a thin elastic ring (mech.h).
 *
 * A ring of thickness t and modulus E_s around a cylinder of radius R carries the hoop
 * stress σ_θ = E_s u_r / R, which gives the contact pressure p = σ_θ t / R = (E_s t / R²) u_r:
 * a radial foundation of stiffness E_s t / R² per unit of mantle area (Multon & Toutlemonde
 * 2006).  Each mantle node gets a radial spring of that stiffness times its share of the
 * mantle area 2πRH; the nodes of the two end circles count half a share (the mantle rings
 * are evenly spaced, boundary.c).
 */
#include "lasr/mech.h"

#include <math.h>

int lasr_bc_ring(lasr_ctx *ctx, lasr_bc *bc, const lasr_mesh *m, double t, double E_s)
{
    const double R = 0.5 * m->specimen.diameter, H = m->specimen.height;
    double wsum = 0.0;
    for (int64_t i = 0; i < m->n_particles; i++)
        if (m->surface[i] & LASR_SURF_LATERAL)
            wsum += (m->surface[i] & (LASR_SURF_ZMIN | LASR_SURF_ZMAX)) ? 0.5 : 1.0;
    if (!(wsum > 0.0))
        return lasr_error(ctx, LASR_ERR_INPUT, "ring restraint: the mesh has no mantle nodes");
    const double k_area = E_s * t / (R * R), area = 2.0 * M_PI * R * H;
    for (int64_t i = 0; i < m->n_particles; i++) {
        if (!(m->surface[i] & LASR_SURF_LATERAL))
            continue;
        double w = (m->surface[i] & (LASR_SURF_ZMIN | LASR_SURF_ZMAX)) ? 0.5 : 1.0;
        double n[3] = {m->x[3 * i] - R, m->x[3 * i + 1] - R, 0.0};
        int rc = lasr_bc_add_spring(ctx, bc, i, n, k_area * area * w / wsum);
        if (rc)
            return rc;
    }
    return LASR_OK;
}
