/* test_mech_assembly.c — verification.md item 8: the assembled stiffness is symmetric and a
 * free body has exactly six zero eigenvalues (dense gsl_eigen_symm on small meshes); the
 * pattern is the 6×6 block graph of the facets with sorted rows. */
#include "lasr/geom.h"
#include "lasr/mech.h"
#include "test_mech_mesh.h"
#include "testlib.h"
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_sort_vector.h>
#include <stdlib.h>

static void check_pattern_and_spectrum(lasr_ctx *ctx, const lasr_mesh *m, const char *what)
{
    lasr_mech *me = NULL;
    CHECK(lasr_mech_create(ctx, m, &me) == 0);
    if (!me)
        return;
    const int64_t n = lasr_mech_ndof(me);
    lasr_csc K;
    lasr_mech_pattern(me, &K);
    K.val = malloc((size_t)lasr_mech_nnz(me) * sizeof(double));
    lasr_mech_assemble(me, NULL, 43748, 0.25 * 43748, K.val);
    /* rows strictly increasing in every column (linsolve.h contract) */
    int sorted = 1;
    for (int64_t c = 0; c < n; c++)
        for (int64_t p = K.colptr[c] + 1; p < K.colptr[c + 1]; p++)
            sorted &= K.rowind[p] > K.rowind[p - 1];
    CHECK(sorted);
    double *A = calloc((size_t)(n * n), sizeof *A);
    for (int64_t c = 0; c < n; c++)
        for (int64_t p = K.colptr[c]; p < K.colptr[c + 1]; p++)
            A[K.rowind[p] * n + c] = K.val[p];
    double asym = 0, amax = 0;
    for (int64_t r = 0; r < n; r++)
        for (int64_t c = 0; c < n; c++) {
            asym = fmax(asym, fabs(A[r * n + c] - A[c * n + r]));
            amax = fmax(amax, fabs(A[r * n + c]));
        }
    /* K_ij and K_ji are formed by the same products in a different order: round-off only */
    CHECK(asym <= 1e-13 * amax);
    /* every facet pair appears as a block: a particle pair with a facet has a non-zero block */
    int64_t missing = 0;
    for (int64_t f = 0; f < m->n_facets; f++) {
        int64_t i = m->facet_node[2 * f], j = m->facet_node[2 * f + 1];
        missing += A[(6 * i) * n + 6 * j] == 0 && A[(6 * i + 1) * n + 6 * j + 1] == 0 &&
                   A[(6 * i + 2) * n + 6 * j + 2] == 0;
    }
    CHECK(missing == 0);
    gsl_matrix_view Av = gsl_matrix_view_array(A, (size_t)n, (size_t)n);
    gsl_vector *ev = gsl_vector_alloc((size_t)n);
    gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc((size_t)n);
    CHECK(gsl_eigen_symm(&Av.matrix, ev, w) == 0);
    gsl_sort_vector(ev);
    double lmax = gsl_vector_get(ev, (size_t)n - 1);
    int nzero = 0;
    for (int64_t k = 0; k < n; k++)
        nzero += fabs(gsl_vector_get(ev, (size_t)k)) <= 1e-10 * lmax;
    /* Tolerance: the rigid modes sit at round-off, ~1e-16·λ_max·√n; the smallest elastic
     * mode of these meshes is above 1e-6·λ_max (printed), so 1e-10 separates them. */
    CHECK(nzero == 6);
    CHECK(gsl_vector_get(ev, 0) >= -1e-10 * lmax); /* positive semidefinite */
    CHECK(gsl_vector_get(ev, 6) > 1e-8 * lmax);
    printf("%s: %lld DOF, lambda_6/lambda_max = %.2e, lambda_7/lambda_max = %.2e, zero modes %d\n", what,
           (long long)n, gsl_vector_get(ev, 5) / lmax, gsl_vector_get(ev, 6) / lmax, nzero);
    gsl_vector_free(ev);
    gsl_eigen_symm_free(w);
    free(A);
    free(K.val);
    lasr_mech_destroy(&me);
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    lasr_mesh *m = mm_lattice(3, 3, 3, 10.0, 0.2, 3);
    CHECK(m != NULL);
    if (m)
        check_pattern_and_spectrum(ctx, m, "jittered Kuhn lattice 4x4x4");
    lasr_mesh_destroy(&m);
    /* A real LDPM tessellation: the 20 mm pre-processor cube (340 particles). */
    const char *prefix = lasr_test_source_path("tests/data/ldpm-preprocessor/cube20/LDPMgeo000");
    int st = lasr_mesh_read_preprocessor(ctx, prefix, 3.0, &m);
    CHECK(st == 0);
    if (st)
        fprintf(stderr, "%s\n", ctx->message);
    else
        check_pattern_and_spectrum(ctx, m, "pre-processor cube20");
    lasr_mesh_destroy(&m);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
