/* testmat.c — synthetic LDPM-like and Laplacian matrices (see testmat.h).
 *
 * Facet kinematics of ldpm.md §4: the displacement jump at the facet centroid c is
 *     [u] = u_j + θ_j × (c − x_j) − u_i − θ_i × (c − x_i) = P_j q_j − P_i q_i,
 * with P = [I | −[c − x]×] (θ × r = −[r]× θ); the facet strains are R[u]/ℓ with R's
 * rows (n, m, l); the elastic facet energy ½ A ℓ εᵀ D ε gives
 *     K_f = (A/ℓ) B̃ᵀ D B̃,  B̃ = R [−P_i, P_j] (3×12),  D = diag(E0, αE0, αE0).
 * Facet area A = ℓ²/4 (the order of an LDPM facet on an edge of length ℓ).
 * Neighbours: all pairs closer than r with (4/3)π r³ / h³ = mean degree, found on a
 * cell grid of cell size r; or the edges of the Delaunay tetrahedralization of the
 * points (lasr_delaunay, the CGAL shim), as in an LDPM mesh.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_rng.h>

#include "lasr/geom.h"
#include "testmat.h"

lasr_testmat_ldpm_cfg lasr_testmat_ldpm_default(int64_t nodes, uint64_t seed)
{
    lasr_testmat_ldpm_cfg c = {nodes, seed, 5.0, 15.0, 60000.0, 0.25, 0.0, 0};
    return c;
}

void lasr_testmat_free(lasr_csc *A)
{
    if (!A) return;
    free(A->colptr);
    free(A->rowind);
    free(A->val);
    memset(A, 0, sizeof *A);
}

int lasr_testmat_laplace1d(lasr_ctx *ctx, int64_t n, lasr_csc *A)
{
    memset(A, 0, sizeof *A);
    if (n < 1) return lasr_error(ctx, LASR_ERR_INPUT, "testmat: n = %lld < 1", (long long)n);
    int64_t nnz = 3 * n - 2;
    A->n = n;
    A->colptr = malloc((size_t)(n + 1) * sizeof(int64_t));
    A->rowind = malloc((size_t)nnz * sizeof(int64_t));
    A->val = malloc((size_t)nnz * sizeof(double));
    if (!A->colptr || !A->rowind || !A->val) {
        lasr_testmat_free(A);
        return lasr_error(ctx, LASR_ERR_NOMEM, "testmat: out of memory");
    }
    int64_t p = 0;
    for (int64_t j = 0; j < n; j++) {
        A->colptr[j] = p;
        if (j > 0) { A->rowind[p] = j - 1; A->val[p++] = -1.0; }
        A->rowind[p] = j; A->val[p++] = 2.0;
        if (j < n - 1) { A->rowind[p] = j + 1; A->val[p++] = -1.0; }
    }
    A->colptr[n] = p;
    return LASR_OK;
}

static int cmp_i64(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

/* Position of k in the sorted list a[0..m). */
static int64_t find(const int64_t *a, int64_t m, int64_t k)
{
    int64_t lo = 0, hi = m - 1;
    while (lo <= hi) {
        int64_t mid = lo + (hi - lo) / 2;
        if (a[mid] == k) return mid;
        if (a[mid] < k) lo = mid + 1; else hi = mid - 1;
    }
    return -1;
}

/* Pairs i < j closer than r, found on a cell grid of cell size ≥ r. */
static int radius_edges(int64_t nn, const double *x, double L, double r, double mean_degree,
                        int64_t *ne_out, int64_t **ei_out, int64_t **ej_out)
{
    int rc = LASR_OK;
    const int64_t nc = (int64_t)fmax(1.0, floor(L / r));
    const double cs = L / (double)nc;
    int64_t *cell = malloc((size_t)nn * sizeof(int64_t));
    int64_t *cstart = calloc((size_t)(nc * nc * nc + 1), sizeof(int64_t));
    int64_t *corder = malloc((size_t)nn * sizeof(int64_t));
    int64_t *fill = malloc((size_t)(nc * nc * nc) * sizeof(int64_t));
    int64_t ne = 0, cap = nn * (int64_t)(mean_degree + 4);
    int64_t *ei = malloc((size_t)cap * sizeof(int64_t));
    int64_t *ej = malloc((size_t)cap * sizeof(int64_t));
    if (!cell || !cstart || !corder || !fill || !ei || !ej) { rc = LASR_ERR_NOMEM; goto done; }
    for (int64_t i = 0; i < nn; i++) {
        int64_t c[3];
        for (int d = 0; d < 3; d++) {
            c[d] = (int64_t)(x[3 * i + d] / cs);
            if (c[d] >= nc) c[d] = nc - 1;
        }
        cell[i] = (c[0] * nc + c[1]) * nc + c[2];
        cstart[cell[i] + 1]++;
    }
    for (int64_t c = 0; c < nc * nc * nc; c++) cstart[c + 1] += cstart[c];
    memcpy(fill, cstart, (size_t)(nc * nc * nc) * sizeof(int64_t));
    for (int64_t i = 0; i < nn; i++) corder[fill[cell[i]]++] = i;
    for (int64_t i = 0; i < nn; i++) {
        int64_t ci = cell[i], c0 = ci / (nc * nc), c1 = (ci / nc) % nc, c2 = ci % nc;
        for (int64_t a = c0 - 1; a <= c0 + 1; a++)
            for (int64_t b = c1 - 1; b <= c1 + 1; b++)
                for (int64_t c = c2 - 1; c <= c2 + 1; c++) {
                    if (a < 0 || b < 0 || c < 0 || a >= nc || b >= nc || c >= nc) continue;
                    int64_t cc = (a * nc + b) * nc + c;
                    for (int64_t q = cstart[cc]; q < cstart[cc + 1]; q++) {
                        int64_t j = corder[q];
                        if (j <= i) continue;
                        double d2 = 0;
                        for (int d = 0; d < 3; d++) {
                            double t = x[3 * j + d] - x[3 * i + d];
                            d2 += t * t;
                        }
                        if (d2 >= r * r) continue;
                        if (ne == cap) {
                            cap *= 2;
                            int64_t *t1 = realloc(ei, (size_t)cap * sizeof(int64_t));
                            if (!t1) { rc = LASR_ERR_NOMEM; goto done; }
                            ei = t1;
                            int64_t *t2 = realloc(ej, (size_t)cap * sizeof(int64_t));
                            if (!t2) { rc = LASR_ERR_NOMEM; goto done; }
                            ej = t2;
                        }
                        ei[ne] = i;
                        ej[ne] = j;
                        ne++;
                    }
                }
    }
done:
    free(cell);
    free(cstart);
    free(corder);
    free(fill);
    if (rc) {
        free(ei);
        free(ej);
        return rc;
    }
    *ne_out = ne;
    *ei_out = ei;
    *ej_out = ej;
    return LASR_OK;
}

static int cmp_pair(const void *a, const void *b)
{
    const int64_t *x = a, *y = b;
    if (x[0] != y[0]) return (x[0] > y[0]) - (x[0] < y[0]);
    return (x[1] > y[1]) - (x[1] < y[1]);
}

/* The unique edges of a Delaunay tetrahedralization (6 per tet, deduplicated). */
static int delaunay_edges(lasr_ctx *ctx, int64_t nn, const double *x, int64_t *ne_out,
                          int64_t **ei_out, int64_t **ej_out)
{
    int64_t nt = 0, *tet = NULL;
    int rc = lasr_delaunay(ctx, nn, x, &nt, &tet);
    if (rc) return rc;
    int64_t *pr = malloc((size_t)(12 * nt) * sizeof(int64_t));
    if (!pr) { free(tet); return LASR_ERR_NOMEM; }
    static const int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (int64_t t = 0; t < nt; t++)
        for (int e = 0; e < 6; e++) {
            int64_t a = tet[4 * t + E[e][0]], b = tet[4 * t + E[e][1]];
            pr[2 * (6 * t + e)] = a < b ? a : b;
            pr[2 * (6 * t + e) + 1] = a < b ? b : a;
        }
    free(tet);
    qsort(pr, (size_t)(6 * nt), 2 * sizeof(int64_t), cmp_pair);
    int64_t ne = 0;
    int64_t *ei = malloc((size_t)(6 * nt + 1) * sizeof(int64_t));
    int64_t *ej = malloc((size_t)(6 * nt + 1) * sizeof(int64_t));
    if (!ei || !ej) { free(pr); free(ei); free(ej); return LASR_ERR_NOMEM; }
    for (int64_t k = 0; k < 6 * nt; k++) {
        if (k > 0 && pr[2 * k] == pr[2 * k - 2] && pr[2 * k + 1] == pr[2 * k - 1]) continue;
        ei[ne] = pr[2 * k];
        ej[ne] = pr[2 * k + 1];
        ne++;
    }
    free(pr);
    *ne_out = ne;
    *ei_out = ei;
    *ej_out = ej;
    return LASR_OK;
}

int lasr_testmat_ldpm(lasr_ctx *ctx, const lasr_testmat_ldpm_cfg *cfg, lasr_csc *A,
                      int64_t *n_edges)
{
    memset(A, 0, sizeof *A);
    const int64_t nn = cfg->nodes;
    if (nn < 5) return lasr_error(ctx, LASR_ERR_INPUT, "testmat: need at least 5 nodes");
    int rc = LASR_OK;
    const double h = cfg->spacing;
    const double L = h * cbrt((double)nn);
    const double r = h * cbrt(3.0 * cfg->mean_degree / (4.0 * M_PI));
    int64_t ne = 0, *ei = NULL, *ej = NULL, *deg = NULL, *adjp = NULL, *adj = NULL;
    double *x = malloc((size_t)nn * 3 * sizeof(double));
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!x || !rng) { rc = LASR_ERR_NOMEM; goto done; }
    gsl_rng_set(rng, (unsigned long)cfg->seed);
    for (int64_t i = 0; i < 3 * nn; i++) x[i] = L * gsl_rng_uniform(rng);
    if (cfg->delaunay) {
        rc = delaunay_edges(ctx, nn, x, &ne, &ei, &ej);
        if (rc) {
            free(x);
            gsl_rng_free(rng);
            return rc == LASR_ERR_NOMEM ? lasr_error(ctx, rc, "testmat: out of memory") : rc;
        }
    } else {
        rc = radius_edges(nn, x, L, r, cfg->mean_degree, &ne, &ei, &ej);
        if (rc) goto done;
    }
    /* Node adjacency including self, sorted. */
    deg = calloc((size_t)nn, sizeof(int64_t));
    adjp = malloc((size_t)(nn + 1) * sizeof(int64_t));
    adj = malloc((size_t)(nn + 2 * ne) * sizeof(int64_t));
    if (!deg || !adjp || !adj) { rc = LASR_ERR_NOMEM; goto done; }
    for (int64_t i = 0; i < nn; i++) deg[i] = 1;
    for (int64_t e = 0; e < ne; e++) { deg[ei[e]]++; deg[ej[e]]++; }
    adjp[0] = 0;
    for (int64_t i = 0; i < nn; i++) adjp[i + 1] = adjp[i] + deg[i];
    for (int64_t i = 0; i < nn; i++) { adj[adjp[i]] = i; deg[i] = 1; }
    for (int64_t e = 0; e < ne; e++) {
        adj[adjp[ei[e]] + deg[ei[e]]++] = ej[e];
        adj[adjp[ej[e]] + deg[ej[e]]++] = ei[e];
    }
    for (int64_t i = 0; i < nn; i++) qsort(adj + adjp[i], (size_t)deg[i], sizeof(int64_t), cmp_i64);

    /* CSC: column 6j+b holds, for each neighbour k of j in order, rows 6k..6k+5. */
    const int64_t n = 6 * nn, nnz = 36 * adjp[nn];
    A->n = n;
    A->colptr = malloc((size_t)(n + 1) * sizeof(int64_t));
    A->rowind = malloc((size_t)nnz * sizeof(int64_t));
    A->val = calloc((size_t)nnz, sizeof(double));
    if (!A->colptr || !A->rowind || !A->val) { rc = LASR_ERR_NOMEM; goto done; }
    for (int64_t j = 0; j < nn; j++) {
        int64_t base = 36 * adjp[j];
        for (int b = 0; b < 6; b++) {
            int64_t p = base + (int64_t)b * 6 * deg[j];
            A->colptr[6 * j + b] = p;
            for (int64_t q = 0; q < deg[j]; q++)
                for (int a = 0; a < 6; a++) A->rowind[p++] = 6 * adj[adjp[j] + q] + a;
        }
    }
    A->colptr[n] = nnz;

    const double Dm[3] = {cfg->E0, cfg->alpha * cfg->E0, cfg->alpha * cfg->E0};
    for (int64_t e = 0; e < ne; e++) {
        int64_t nd[2] = {ei[e], ej[e]};
        const double *xi = x + 3 * nd[0], *xj = x + 3 * nd[1];
        double nv[3], c[3], ell = 0;
        for (int d = 0; d < 3; d++) {
            nv[d] = xj[d] - xi[d];
            c[d] = 0.5 * (xi[d] + xj[d]);
            ell += nv[d] * nv[d];
        }
        ell = sqrt(ell);
        for (int d = 0; d < 3; d++) nv[d] /= ell;
        /* m ⟂ n from the coordinate axis least aligned with n; l = n × m. */
        int ax = fabs(nv[0]) < fabs(nv[1]) ? (fabs(nv[0]) < fabs(nv[2]) ? 0 : 2)
                                           : (fabs(nv[1]) < fabs(nv[2]) ? 1 : 2);
        double ea[3] = {0, 0, 0}, m[3], l[3];
        ea[ax] = 1.0;
        double dot = nv[ax];
        double mn = 0;
        for (int d = 0; d < 3; d++) { m[d] = ea[d] - dot * nv[d]; mn += m[d] * m[d]; }
        mn = sqrt(mn);
        for (int d = 0; d < 3; d++) m[d] /= mn;
        l[0] = nv[1] * m[2] - nv[2] * m[1];
        l[1] = nv[2] * m[0] - nv[0] * m[2];
        l[2] = nv[0] * m[1] - nv[1] * m[0];
        const double *R[3] = {nv, m, l};
        /* Bt[k][col], col 0..11: R P for node j (+) and node i (−). */
        double Bt[3][12];
        for (int s = 0; s < 2; s++) {
            const double *xs = s == 0 ? xi : xj;
            double rr[3] = {c[0] - xs[0], c[1] - xs[1], c[2] - xs[2]};
            /* −[r]× = [[0, r3, −r2], [−r3, 0, r1], [r2, −r1, 0]] */
            double P[3][6] = {{1, 0, 0, 0, rr[2], -rr[1]},
                              {0, 1, 0, -rr[2], 0, rr[0]},
                              {0, 0, 1, rr[1], -rr[0], 0}};
            double sg = s == 0 ? -1.0 : 1.0;
            for (int k = 0; k < 3; k++)
                for (int q = 0; q < 6; q++) {
                    double v = 0;
                    for (int d = 0; d < 3; d++) v += R[k][d] * P[d][q];
                    Bt[k][6 * s + q] = sg * v;
                }
        }
        const double Af = 0.25 * ell * ell, f = Af / ell;
        for (int sa = 0; sa < 2; sa++)
            for (int sb = 0; sb < 2; sb++) {
                int64_t row_node = nd[sa], col_node = nd[sb];
                int64_t pos = find(adj + adjp[col_node], deg[col_node], row_node);
                for (int b = 0; b < 6; b++) {
                    int64_t p = A->colptr[6 * col_node + b] + 6 * pos;
                    for (int a = 0; a < 6; a++) {
                        double v = 0;
                        for (int k = 0; k < 3; k++) v += Bt[k][6 * sa + a] * Dm[k] * Bt[k][6 * sb + b];
                        A->val[p + a] += f * v;
                    }
                }
            }
    }
    if (cfg->shift != 0.0) {
        double sum = 0;
        int64_t *dpos = malloc((size_t)n * sizeof(int64_t));
        if (!dpos) { rc = LASR_ERR_NOMEM; goto done; }
        for (int64_t j = 0; j < n; j++) {
            dpos[j] = -1;
            for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++)
                if (A->rowind[p] == j) { dpos[j] = p; sum += A->val[p]; }
        }
        double s = cfg->shift * sum / (double)n;
        for (int64_t j = 0; j < n; j++) A->val[dpos[j]] += s;
        free(dpos);
    }
    if (n_edges) *n_edges = ne;

done:
    free(x);
    free(ei);
    free(ej);
    free(deg);
    free(adjp);
    free(adj);
    if (rng) gsl_rng_free(rng);
    if (rc) {
        lasr_testmat_free(A);
        return lasr_error(ctx, rc, "testmat: out of memory for %lld nodes", (long long)nn);
    }
    return LASR_OK;
}
