/* facet_elastic.h — the linear elastic facet law (ldpm.md §4):
 *   σ_N = E0 (ε_N − ε⁰_N),  σ_M = α E0 ε_M,  σ_L = α E0 ε_L;  tangent diag(E0, αE0, αE0).
 * No history. */
#ifndef LASR_FACET_ELASTIC_H
#define LASR_FACET_ELASTIC_H

#include "lasr/facet_law.h"

typedef struct lasr_facet_elastic_params {
    double E0;    /* facet normal modulus, MPa (> 0) */
    double alpha; /* shear-normal coupling, shear modulus = α E0 (≥ 0) */
} lasr_facet_elastic_params;

extern const lasr_facet_law_ops lasr_facet_law_elastic;

#endif
