/* coupled_eigenstrain.c — the facet eigenstrain map of a coupled run (coupled_impl.h).
 *
 * The chemistry's observables per aggregate (reaction degree, imbibed water, ΔD) become
 * particle fields, ΔD = 0 on boundary nodes (they are not aggregates); every facet between
 * particles i, j gets the model's eigenstrain rule (asr_model.h; alnaggar2013:
 * ε_N⁰ = ⟨ΔD_i/2 + ΔD_j/2 − δ_c⟩₊ / ℓ) plus loading.imposed_eigenstrain, and the
 * increment's Aℓ-weighted mean is the free linear expansion the rigid platen predicts from.
 */
#include "coupled_impl.h"

#include <math.h>

double lasr_coupled_eigenstrain(coupled *c)
{
    const lasr_mesh *m = c->mesh;
    double *alpha = c->buf, *M = c->buf + c->sc.n, *dD = c->buf + 2 * c->sc.n;
    lasr_chem_observe(c->chem, alpha, M, dD);
    for (int64_t k = 0; k < c->sc.n; k++) {
        int64_t i = c->agg[k];
        c->dD[i] = dD[k];
        c->alpha[i] = alpha[k];
        c->water[i] = M[k];
    }
    const lasr_asr_ops *model = c->sc.model;
    double dmax = 0.0, w = 0.0, dw = 0.0;
    for (int64_t f = 0; f < m->n_facets; f++) {
        int64_t i = m->facet_node[2 * f], j = m->facet_node[2 * f + 1];
        c->eps0[f] = c->imposed + model->facet_eigenstrain(c->sc.par, m->d[i], c->dD[i], m->d[j], c->dD[j],
                                                           m->facet_length[f]);
        dmax = fmax(dmax, fabs(c->eps0[f] - c->eps0_last[f]));
        const double al = m->facet_area[f] * m->facet_length[f];
        w += al;
        dw += al * (c->eps0[f] - c->eps0_last[f]);
    }
    /* Σ Aℓ ε⁰ / Σ Aℓ: the free linear expansion of the increment (Σ_f Aℓ = 3V, ldpm.md §3;
     * exact for a uniform eigenstrain) */
    c->free_strain_inc = w > 0.0 ? dw / w : 0.0;
    return dmax;
}
