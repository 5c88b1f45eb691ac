/* testmat.h — synthetic matrices for the linear-solver tests and benchmark.
 *
 * Test code (tests/common), not part of the simulator's library.  lasr_testmat_ldpm
 * builds an LDPM-like stiffness: random points in a cube, an edge between every pair closer than the
 * radius that gives a target mean degree (≈ 15, the mean vertex degree of a 3-D
 * Delaunay tetrahedralization of random points) or the Delaunay edges themselves,
 * one facet per edge at the edge midpoint with the elastic facet stiffness of ldpm.md §4,
 *     K_f = (A/ℓ) B̃ᵀ diag(E0, αE0, αE0) B̃,   B̃ = R [−P_i, P_j],  P = [I | −[c − x]×],
 * 6 DOF per node, ≈ 96 non-zeros per row.  The free body has exactly six zero
 * eigenvalues (rigid-body modes); `shift` adds shift·mean(diag) to the diagonal
 * (shift > 0: SPD, shift < 0: indefinite, 0: singular).
 */
#ifndef LASR_TESTMAT_H
#define LASR_TESTMAT_H

#include <stdint.h>
#include "lasr/context.h"
#include "lasr/linsolve.h"

typedef struct lasr_testmat_ldpm_cfg {
    int64_t nodes;
    uint64_t seed;
    double spacing;     /* mean node spacing h, mm (cube side h·nodes^(1/3)) */
    double mean_degree; /* target mean neighbour count of an interior node */
    double E0, alpha;   /* facet normal modulus (MPa) and shear ratio */
    double shift;       /* diagonal shift relative to the mean diagonal */
    int delaunay;       /* 1: edges of the Delaunay tetrahedralization (mean_degree unused) */
} lasr_testmat_ldpm_cfg;

/* Defaults: spacing 5 mm, degree 15, E0 60000 MPa, α 0.25, shift 0, radius graph. */
lasr_testmat_ldpm_cfg lasr_testmat_ldpm_default(int64_t nodes, uint64_t seed);
/* Build the matrix (arrays malloc'ed; free with lasr_testmat_free). *n_edges may be NULL. */
int lasr_testmat_ldpm(lasr_ctx *ctx, const lasr_testmat_ldpm_cfg *cfg, lasr_csc *A,
                      int64_t *n_edges);
/* Tridiagonal (−1, 2, −1) of order n: the 1-D Laplacian with Dirichlet ends. */
int lasr_testmat_laplace1d(lasr_ctx *ctx, int64_t n, lasr_csc *A);
void lasr_testmat_free(lasr_csc *A);

#endif
