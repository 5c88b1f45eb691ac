/* kinematics.c — facet strains and internal forces of rigid particles (ldpm.md §4).
 *
 *   [u] = u_j + θ_j × (c − x_j) − u_i − θ_i × (c − x_i),   ε_{N,M,L} = (n, m, l)·[u] / ℓ;
 *   F = A (σ_N n + σ_M m + σ_L l);  f_int,i = −(F, (c − x_i) × F),  f_int,j = +(F, (c − x_j) × F).
 * f_int = Σ A ℓ Bᵀ σ is the gradient of the facet work Σ A ℓ ∫σ·dε with respect to q, i.e.
 * minus the force the facets exert on the particles (positive σ_N pulls i toward j).
 */
#include "mech_impl.h"
#include <string.h>

static inline void cross(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

void lasr_mech_strains(const lasr_mech *me, const double *q, double *eps_N, double *eps_M,
                       double *eps_L)
{
    const lasr_mesh *m = me->m;
    for (int64_t f = 0; f < me->n_facets; f++) {
        const int64_t i = m->facet_node[2 * f], j = m->facet_node[2 * f + 1];
        const double *c = m->facet_centroid + 3 * f, *R = m->facet_frame + 9 * f;
        const double *xi = m->x + 3 * i, *xj = m->x + 3 * j;
        const double *qi = q + 6 * i, *qj = q + 6 * j;
        double ri[3] = {c[0] - xi[0], c[1] - xi[1], c[2] - xi[2]};
        double rj[3] = {c[0] - xj[0], c[1] - xj[1], c[2] - xj[2]};
        double ti[3], tj[3], jump[3];
        cross(qi + 3, ri, ti);
        cross(qj + 3, rj, tj);
        for (int k = 0; k < 3; k++)
            jump[k] = qj[k] + tj[k] - qi[k] - ti[k];
        const double inv_l = 1.0 / m->facet_length[f];
        eps_N[f] = (R[0] * jump[0] + R[1] * jump[1] + R[2] * jump[2]) * inv_l;
        eps_M[f] = (R[3] * jump[0] + R[4] * jump[1] + R[5] * jump[2]) * inv_l;
        eps_L[f] = (R[6] * jump[0] + R[7] * jump[1] + R[8] * jump[2]) * inv_l;
    }
}

void lasr_mech_internal_force(const lasr_mech *me, const double *sig_N, const double *sig_M,
                              const double *sig_L, double *fo)
{
    const lasr_mesh *m = me->m;
    memset(fo, 0, (size_t)me->ndof * sizeof *fo);
    for (int64_t f = 0; f < me->n_facets; f++) {
        const int64_t i = m->facet_node[2 * f], j = m->facet_node[2 * f + 1];
        const double *c = m->facet_centroid + 3 * f, *R = m->facet_frame + 9 * f;
        const double *xi = m->x + 3 * i, *xj = m->x + 3 * j;
        const double A = m->facet_area[f];
        double F[3];
        for (int k = 0; k < 3; k++)
            F[k] = A * (sig_N[f] * R[k] + sig_M[f] * R[3 + k] + sig_L[f] * R[6 + k]);
        double ri[3] = {c[0] - xi[0], c[1] - xi[1], c[2] - xi[2]};
        double rj[3] = {c[0] - xj[0], c[1] - xj[1], c[2] - xj[2]};
        double Mi[3], Mj[3];
        cross(ri, F, Mi);
        cross(rj, F, Mj);
        double *fi = fo + 6 * i, *fj = fo + 6 * j;
        for (int k = 0; k < 3; k++) {
            fi[k] -= F[k];
            fi[3 + k] -= Mi[k];
            fj[k] += F[k];
            fj[3 + k] += Mj[k];
        }
    }
}
