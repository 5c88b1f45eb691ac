/* measure.c — macroscopic measurements of a specimen from its boundary nodes (mech.h):
 * mean face displacements, platen reactions, and the axial / lateral / volumetric strains
 * of interface.md (eps_axial along z, eps_lateral the mean of x and y, eps_vol their sum in
 * small strain: eps_axial + 2 eps_lateral).  A strain is the difference of the mean normal
 * displacements of two opposite faces over the difference of their mean coordinates.
 * Also the nominal specimen height and end-face area that stresses are referred to. */
#include "lasr/mech.h"
#include <math.h>

double lasr_mech_face_mean(const lasr_mesh *m, const double *q, unsigned face, int comp,
                           int64_t *count)
{
    double s = 0;
    int64_t n = 0;
    for (int64_t p = 0; p < m->n_particles; p++)
        if (m->surface[p] & face) {
            s += q[6 * p + comp];
            n++;
        }
    if (count)
        *count = n;
    return n ? s / (double)n : 0.0;
}

double lasr_mech_face_sum(const lasr_mesh *m, const double *v, unsigned face, int comp)
{
    double s = 0;
    for (int64_t p = 0; p < m->n_particles; p++)
        if (m->surface[p] & face)
            s += v[6 * p + comp];
    return s;
}

/* (mean u_ax on hi − mean u_ax on lo) / (mean x_ax on hi − mean x_ax on lo). */
static int face_pair_strain(lasr_ctx *ctx, const lasr_mesh *m, const double *q, unsigned lo,
                            unsigned hi, int ax, double *eps)
{
    double u[2] = {0, 0}, x[2] = {0, 0};
    int64_t n[2] = {0, 0};
    for (int64_t p = 0; p < m->n_particles; p++) {
        for (int s = 0; s < 2; s++)
            if (m->surface[p] & (s ? hi : lo)) {
                u[s] += q[6 * p + ax];
                x[s] += m->x[3 * p + ax];
                n[s]++;
            }
    }
    if (!n[0] || !n[1])
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "strain measurement: no boundary nodes on faces 0x%x / 0x%x", lo, hi);
    double h = x[1] / (double)n[1] - x[0] / (double)n[0];
    if (!(h > 0))
        return lasr_error(ctx, LASR_ERR_INPUT, "strain measurement: faces 0x%x / 0x%x do not face each other",
                          lo, hi);
    *eps = (u[1] / (double)n[1] - u[0] / (double)n[0]) / h;
    return LASR_OK;
}

int lasr_mech_specimen_strain(lasr_ctx *ctx, const lasr_mesh *m, const double *q, double eps[3])
{
    int st = face_pair_strain(ctx, m, q, LASR_SURF_ZMIN, LASR_SURF_ZMAX, 2, &eps[0]);
    if (st)
        return st;
    if (m->specimen.shape == LASR_SHAPE_CYLINDER) {
        const double R = 0.5 * m->specimen.diameter;
        double s = 0;
        int64_t n = 0;
        for (int64_t p = 0; p < m->n_particles; p++) {
            if (!(m->surface[p] & LASR_SURF_LATERAL))
                continue;
            double dx = m->x[3 * p] - R, dy = m->x[3 * p + 1] - R, r = hypot(dx, dy);
            if (!(r > 0))
                continue;
            s += (q[6 * p] * dx + q[6 * p + 1] * dy) / (r * r);
            n++;
        }
        if (!n)
            return lasr_error(ctx, LASR_ERR_INPUT, "strain measurement: the cylinder has no lateral nodes");
        eps[1] = s / (double)n;
    } else {
        double ex, ey;
        if ((st = face_pair_strain(ctx, m, q, LASR_SURF_XMIN, LASR_SURF_XMAX, 0, &ex)) ||
            (st = face_pair_strain(ctx, m, q, LASR_SURF_YMIN, LASR_SURF_YMAX, 1, &ey)))
            return st;
        eps[1] = 0.5 * (ex + ey);
    }
    eps[2] = eps[0] + 2 * eps[1];
    return LASR_OK;
}

double lasr_mech_specimen_height(const lasr_mesh *m)
{
    return m->specimen.shape == LASR_SHAPE_CYLINDER ? m->specimen.height : m->specimen.size[2];
}

double lasr_mech_end_face_area(const lasr_mesh *m)
{
    if (m->specimen.shape == LASR_SHAPE_CYLINDER)
        return M_PI * 0.25 * m->specimen.diameter * m->specimen.diameter;
    return m->specimen.size[0] * m->specimen.size[1];
}
