/* facet_elastic.c — linear elastic facet law (ldpm.md §4; Cusatis, Pelessone & Mencarelli
 * 2011, Part I, eq. for the elastic regime):
 *   σ_N = E0 (ε_N − ε⁰_N),  σ_M = α E0 ε_M,  σ_L = α E0 ε_L,
 * tangent dσ/dε = diag(E0, α E0, α E0).  The eigenstrain acts on the normal direction only
 * (ASR gel pressure).  Batched over facets, no history, allocation-free. */
#include "facet_elastic.h"
#include <stddef.h>
#include <stdio.h>

static int elastic_eval(const void *params, const lasr_facet_batch *b)
{
    const lasr_facet_elastic_params *p = params;
    const double EN = p->E0, ET = p->alpha * p->E0;
    const int64_t n = b->n;
    if (b->eps0_N) {
        for (int64_t f = 0; f < n; f++)
            b->sig_N[f] = EN * (b->eps_N[f] - b->eps0_N[f]);
    } else {
        for (int64_t f = 0; f < n; f++)
            b->sig_N[f] = EN * b->eps_N[f];
    }
    for (int64_t f = 0; f < n; f++) {
        b->sig_M[f] = ET * b->eps_M[f];
        b->sig_L[f] = ET * b->eps_L[f];
    }
    if (b->tangent) {
        const int64_t s = b->tangent_stride;
        for (int k = 0; k < 9; k++) {
            double v = k == 0 ? EN : (k == 4 || k == 8) ? ET : 0.0;
            double *t = b->tangent + (int64_t)k * s;
            for (int64_t f = 0; f < n; f++)
                t[f] = v;
        }
    }
    return 0;
}

static void elastic_moduli(const void *params, double *E_N, double *E_T)
{
    const lasr_facet_elastic_params *p = params;
    *E_N = p->E0;
    *E_T = p->alpha * p->E0;
}

static int elastic_params_from(void *par, const lasr_param_reader *r, const char **key)
{
    (void)key;
    lasr_facet_elastic_params *p = par;
    p->E0 = r->num(r->src, "material.E0_MPa");
    p->alpha = r->num(r->src, "material.alpha");
    return 0;
}

static int elastic_check(const void *par, const char **key, char *msg, size_t len)
{
    const lasr_facet_elastic_params *p = par;
    if (!(p->E0 > 0.0)) {
        *key = "material.E0_MPa";
        snprintf(msg, len, "the elastic law needs E0 > 0 (got %g)", p->E0);
        return 1;
    }
    return 0;
}

const lasr_facet_law_ops lasr_facet_law_elastic = {
    .name = "elastic",
    .doc = "linear elastic facets: sigma_N = E0 (eps_N - eps0_N), sigma_T = alpha E0 eps_T (no history)",
    .n_hist = 0,
    .keys = NULL,
    .params_size = sizeof(lasr_facet_elastic_params),
    .params_from = elastic_params_from,
    .check = elastic_check,
    .eval = elastic_eval,
    .init_history = NULL,
    .elastic_moduli = elastic_moduli,
};
