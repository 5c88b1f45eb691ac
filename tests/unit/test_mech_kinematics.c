/* test_mech_kinematics.c — verification.md items 6, 7, 9: single-facet strains, rigid-body
 * motions, internal force = K·q and a finite-difference check of the assembled tangent. */
#include "facet_elastic.h"
#include "lasr/mech.h"
#include "test_mech_mesh.h"
#include "testlib.h"
#include <stdlib.h>

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* K·v from the CSC pattern and values. */
static void matvec(const lasr_csc *K, const double *v, double *y)
{
    for (int64_t r = 0; r < K->n; r++)
        y[r] = 0;
    for (int64_t c = 0; c < K->n; c++)
        for (int64_t p = K->colptr[c]; p < K->colptr[c + 1]; p++)
            y[K->rowind[p]] += K->val[p] * v[c];
}

static void item6_single_facet(lasr_ctx *ctx)
{
    const double xi[3] = {0.1, -0.2, 0.3}, n[3] = {0.3, -0.5, 0.8}, len = 2.5;
    const double c[3] = {1.0, -0.7, 1.5}; /* off-axis centroid: lever arms matter */
    lasr_mesh *m = mm_two_particles(xi, n, len, c, 0.7);
    lasr_mech *me = NULL;
    CHECK(m && lasr_mech_create(ctx, m, &me) == 0);
    if (!me)
        return;
    const double *R = m->facet_frame;
    /* frame orthonormal and right-handed (test-mesh sanity) */
    double l[3];
    mm_cross(R, R + 3, l);
    CHECK_CLOSE(dot3(l, R + 6), 1.0, 0, 1e-14);
    const double delta = 1e-3;
    for (int side = 0; side < 2; side++)
        for (int k = 0; k < 3; k++) {
            double q[12] = {0}, e[3];
            for (int a = 0; a < 3; a++)
                q[6 * side + a] = delta * R[3 * k + a];
            lasr_mech_strains(me, q, &e[0], &e[1], &e[2]);
            for (int s = 0; s < 3; s++) {
                double expect = (s == k) ? (side ? 1 : -1) * delta / len : 0.0;
                /* round-off of a 3-term dot product of O(δ) numbers */
                CHECK_CLOSE(e[s], expect, 1e-13, 1e-18);
            }
        }
    /* rotations: ε = −R(θ × (c − x_i))/ℓ at i and +R(θ × (c − x_j))/ℓ at j */
    const double th[3] = {2e-4, -1e-4, 3e-4};
    for (int side = 0; side < 2; side++) {
        double q[12] = {0}, e[3], r[3], txr[3];
        for (int a = 0; a < 3; a++) {
            q[6 * side + 3 + a] = th[a];
            r[a] = c[a] - m->x[3 * side + a];
        }
        mm_cross(th, r, txr);
        lasr_mech_strains(me, q, &e[0], &e[1], &e[2]);
        for (int s = 0; s < 3; s++)
            CHECK_CLOSE(e[s], (side ? 1 : -1) * dot3(R + 3 * s, txr) / len, 1e-12, 1e-18);
    }
    /* Sign convention: pulling j away along n gives tension, and the facet then pushes i
     * toward j (force on i = −f_int,i has a positive n component) and j toward i. */
    {
        double q[12] = {0}, e[3], f[12];
        for (int a = 0; a < 3; a++)
            q[6 + a] = delta * R[a];
        lasr_mech_strains(me, q, &e[0], &e[1], &e[2]);
        lasr_facet_elastic_params P = {30000, 0.25};
        double sN, sM, sL;
        lasr_facet_batch b = {.n = 1, .eps_N = &e[0], .eps_M = &e[1], .eps_L = &e[2],
                              .sig_N = &sN, .sig_M = &sM, .sig_L = &sL};
        CHECK(lasr_facet_law_elastic.eval(&P, &b) == 0);
        CHECK(sN > 0);
        CHECK_CLOSE(sN, P.E0 * delta / len, 1e-12, 0);
        lasr_mech_internal_force(me, &sN, &sM, &sL, f);
        CHECK(-dot3(f, R) > 0);
        CHECK(-dot3(f + 6, R) < 0);
        /* |F| = A σ_N; moment on i = (c − x_i) × F with F = −f_int,i */
        CHECK_CLOSE(-dot3(f, R), 0.7 * sN, 1e-13, 0);
        double ri[3] = {c[0] - xi[0], c[1] - xi[1], c[2] - xi[2]}, Fi[3] = {-f[0], -f[1], -f[2]}, Mi[3];
        mm_cross(ri, Fi, Mi);
        for (int a = 0; a < 3; a++)
            CHECK_CLOSE(-f[3 + a], Mi[a], 1e-12, 1e-15);
    }
    lasr_mech_destroy(&me);
    lasr_mesh_destroy(&m);
}

static void item7_rigid(lasr_ctx *ctx)
{
    lasr_mesh *m = mm_lattice(3, 3, 3, 10.0, 0.2, 7);
    lasr_mech *me = NULL;
    CHECK(m && lasr_mech_create(ctx, m, &me) == 0);
    if (!me)
        return;
    int64_t nd = lasr_mech_ndof(me), nf = m->n_facets;
    double *q = calloc((size_t)nd, sizeof *q), *f = calloc((size_t)nd, sizeof *f);
    double *e[3], *s[3];
    for (int k = 0; k < 3; k++) {
        e[k] = calloc((size_t)nf, sizeof(double));
        s[k] = calloc((size_t)nf, sizeof(double));
    }
    const double w[3] = {0.3, -0.2, 0.1}, om[3] = {1e-3, -2e-3, 1.5e-3};
    for (int64_t p = 0; p < m->n_particles; p++) {
        double oxx[3];
        mm_cross(om, m->x + 3 * p, oxx);
        for (int a = 0; a < 3; a++) {
            q[6 * p + a] = w[a] + oxx[a];
            q[6 * p + 3 + a] = om[a];
        }
    }
    lasr_mech_strains(me, q, e[0], e[1], e[2]);
    double emax = 0;
    for (int k = 0; k < 3; k++)
        for (int64_t i = 0; i < nf; i++)
            emax = fmax(emax, fabs(e[k][i]));
    /* round-off: displacements O(|w| + |ω| L) = O(0.4 mm) over ℓ ≥ 5 mm → ~1e-16·0.1 */
    CHECK(emax < 1e-14);
    lasr_facet_elastic_params P = {43748, 0.25};
    lasr_facet_batch b = {.n = nf, .eps_N = e[0], .eps_M = e[1], .eps_L = e[2],
                          .sig_N = s[0], .sig_M = s[1], .sig_L = s[2]};
    CHECK(lasr_facet_law_elastic.eval(&P, &b) == 0);
    lasr_mech_internal_force(me, s[0], s[1], s[2], f);
    double fmaxv = 0;
    for (int64_t d = 0; d < nd; d++)
        fmaxv = fmax(fmaxv, fabs(f[d]));
    /* E0·1e-14 strain × area O(10 mm²) → 1e-8 N would be round-off level */
    CHECK(fmaxv < 1e-8);
    printf("item 7: rigid motion max |eps| = %.2e, max |f| = %.2e N\n", emax, fmaxv);
    free(q);
    free(f);
    for (int k = 0; k < 3; k++) {
        free(e[k]);
        free(s[k]);
    }
    lasr_mech_destroy(&me);
    lasr_mesh_destroy(&m);
}

static void item9_force_is_Kq(lasr_ctx *ctx)
{
    lasr_mesh *m = mm_lattice(3, 2, 4, 8.0, 0.25, 11);
    lasr_mech *me = NULL;
    CHECK(m && lasr_mech_create(ctx, m, &me) == 0);
    if (!me)
        return;
    int64_t nd = lasr_mech_ndof(me), nf = m->n_facets;
    lasr_csc K;
    lasr_mech_pattern(me, &K);
    K.val = malloc((size_t)lasr_mech_nnz(me) * sizeof(double));
    double *Kt = malloc((size_t)lasr_mech_nnz(me) * sizeof(double));
    double *q = malloc((size_t)nd * sizeof *q), *f = malloc((size_t)nd * sizeof *f);
    double *y = malloc((size_t)nd * sizeof *y), *fp = malloc((size_t)nd * sizeof *fp);
    double *fm = malloc((size_t)nd * sizeof *fm), *v = malloc((size_t)nd * sizeof *v);
    double *tan = malloc(9 * (size_t)nf * sizeof *tan);
    double *e[3], *s[3];
    for (int k = 0; k < 3; k++) {
        e[k] = malloc((size_t)nf * sizeof(double));
        s[k] = malloc((size_t)nf * sizeof(double));
    }
    unsigned long long seed = 5;
    for (int64_t d = 0; d < nd; d++) {
        q[d] = 1e-3 * (2 * mm_uniform(&seed) - 1) * (d % 6 < 3 ? 1.0 : 0.1);
        v[d] = (2 * mm_uniform(&seed) - 1) * (d % 6 < 3 ? 1.0 : 0.1);
    }
    lasr_facet_elastic_params P = {43748, 0.25};
    lasr_facet_batch b = {.n = nf, .eps_N = e[0], .eps_M = e[1], .eps_L = e[2],
                          .sig_N = s[0], .sig_M = s[1], .sig_L = s[2],
                          .tangent = tan, .tangent_stride = nf};
    lasr_mech_strains(me, q, e[0], e[1], e[2]);
    CHECK(lasr_facet_law_elastic.eval(&P, &b) == 0);
    lasr_mech_internal_force(me, s[0], s[1], s[2], f);
    lasr_mech_assemble(me, NULL, P.E0, P.alpha * P.E0, K.val);
    matvec(&K, q, y);
    double num = 0, den = 0;
    for (int64_t d = 0; d < nd; d++) {
        num = fmax(num, fabs(f[d] - y[d]));
        den = fmax(den, fabs(f[d]));
    }
    /* linear law: identical up to summation-order round-off */
    CHECK(num <= 1e-12 * den);
    printf("item 9: max|f - Kq| / max|f| = %.2e\n", num / den);
    /* Tangent path (SoA 3x3 per facet) equals the constant-moduli path. */
    lasr_mech_assemble(me, tan, 0, 0, Kt);
    double dk = 0, kmax = 0;
    for (int64_t p = 0; p < lasr_mech_nnz(me); p++) {
        dk = fmax(dk, fabs(Kt[p] - K.val[p]));
        kmax = fmax(kmax, fabs(K.val[p]));
    }
    CHECK(dk <= 1e-14 * kmax);
    /* Central finite difference of f_int along v against K v (exact for a linear law up to
     * cancellation: h = 1e-6 relative to q ~ 1e-3 leaves ~1e-10 relative error). */
    const double h = 1e-6;
    for (int sg = -1; sg <= 1; sg += 2) {
        for (int64_t d = 0; d < nd; d++)
            y[d] = q[d] + sg * h * v[d];
        lasr_mech_strains(me, y, e[0], e[1], e[2]);
        lasr_facet_law_elastic.eval(&P, &b);
        lasr_mech_internal_force(me, s[0], s[1], s[2], sg < 0 ? fm : fp);
    }
    matvec(&K, v, y);
    num = 0;
    den = 0;
    for (int64_t d = 0; d < nd; d++) {
        num = fmax(num, fabs((fp[d] - fm[d]) / (2 * h) - y[d]));
        den = fmax(den, fabs(y[d]));
    }
    CHECK(num <= 1e-7 * den);
    printf("item 9: finite-difference tangent error %.2e\n", num / den);
    free(K.val);
    free(Kt);
    free(q);
    free(f);
    free(y);
    free(fp);
    free(fm);
    free(v);
    free(tan);
    for (int k = 0; k < 3; k++) {
        free(e[k]);
        free(s[k]);
    }
    lasr_mech_destroy(&me);
    lasr_mesh_destroy(&m);
}

static void bad_mesh(lasr_ctx *ctx)
{
    const double xi[3] = {0, 0, 0}, n[3] = {1, 0, 0}, c[3] = {0.5, 0, 0};
    lasr_mesh *m = mm_two_particles(xi, n, 1.0, c, 1.0);
    lasr_mech *me = NULL;
    m->facet_length[0] = 0;
    CHECK(lasr_mech_create(ctx, m, &me) == LASR_ERR_INPUT && me == NULL);
    lasr_error_clear(ctx);
    m->facet_length[0] = 1;
    m->facet_node[1] = 0; /* facet from a particle to itself */
    CHECK(lasr_mech_create(ctx, m, &me) == LASR_ERR_INPUT);
    lasr_error_clear(ctx);
    lasr_mesh_destroy(&m);
    lasr_mech_destroy(&me); /* NULL-safe */
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    item6_single_facet(ctx);
    item7_rigid(ctx);
    item9_force_is_Kq(ctx);
    bad_mesh(ctx);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
