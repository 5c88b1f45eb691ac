/* tessellate.c — LDPM tessellation: 12 facets per tetrahedron (ldpm.md §3).
 *
 * Gap-midpoint operator for a sphere (x_a, r_a) and a target y at distance L with
 * radius r_y (0 for a geometric point):
 *     g(a→y) = x_a + (y − x_a)/L · [r_a + ½(L − r_a − r_y)]
 * edge point E_ab = g(a→x_b) with r_y = r_b (symmetric in a, b);
 * face point F = ⅓[g(a→E_bc) + g(b→E_ac) + g(c→E_ab)];
 * tet point  T = ¼ Σ_a g(a→F_a), F_a the face opposite vertex a.
 * Facet (T, F_k, E_ab) for each edge (a,b) and each of its two faces, in the
 * pre-processor's order (mesh.h).  With n = (x_b − x_a)/ℓ:
 *     a0 = ±½ (F − T) × (E − T),  A = a0·n,  c = (T + F + E)/3,
 *     V_i = a0·(T − x_a)/3,  V_j = a0·(x_b − T)/3   (so V_i + V_j = Aℓ/3 exactly).
 * The sign of a0 is fixed by the combinatorics of the tet (the sign the barycentric
 * dual facet of the same local edge/face has in the reference simplex, times the
 * orientation of the tet): the facets of a cell are then consistently oriented, the
 * area vectors of an interior cell close exactly and the signed sub-volumes tile the
 * tet.  Where the fictitious radii are large against the edges (slivers of surface
 * nodes), the gap-midpoint points can fold a facet so that this a0 has a0·n < 0.  Such a
 * facet is flipped (a0, A, V_i, V_j → −a0, −A, −V_i, −V_j) so that A = |a0·n| > 0 as in
 * the pre-processor and the public LDPM codes, and counted in m->n_folded_facets; each
 * one adds 2(V_i + V_j) to the tessellated volume and breaks closure of its two cells.
 * Frame: m = e_k − (e_k·n) n normalised, e_k the axis with the smallest |n_k|
 * (deterministic, never parallel to n), l = n × m.
 * One pass over the tets with no allocation inside the loop: O(n_tets).
 * Sources: Cusatis, Pelessone & Mencarelli (2011) Part I §2; pre-processor file layout
 * in tests/data/ldpm-preprocessor/README.md.
 */
#include "lasr/geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

/* Local (a, b, k): edge a-b, face opposite k; 0-based version of mesh.h's table. */
static const int FACET[12][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 1}, {0, 2, 3},
                                 {0, 3, 1}, {0, 3, 2}, {1, 2, 0}, {1, 2, 3},
                                 {1, 3, 0}, {1, 3, 2}, {2, 3, 0}, {2, 3, 1}};
/* Local edge index of (a, b), a < b: (0,1) (0,2) (0,3) (1,2) (1,3) (2,3). */
static const int EDGE[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};

static void sub3(const double *a, const double *b, double *c)
{
    c[0] = a[0] - b[0];
    c[1] = a[1] - b[1];
    c[2] = a[2] - b[2];
}

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

double lasr_tet_volume(const double *p0, const double *p1, const double *p2, const double *p3)
{
    double u[3], v[3], w[3], c[3];
    sub3(p1, p0, u);
    sub3(p2, p0, v);
    sub3(p3, p0, w);
    cross3(v, w, c);
    return dot3(u, c) / 6.0;
}

/* g(a→y): returns the fraction t of the way from x_a to y. */
static double gap_point(const double *xa, double ra, const double *y, double ry, double *out)
{
    double v[3];
    sub3(y, xa, v);
    double L = sqrt(dot3(v, v)), t = 0.5 + 0.5 * (ra - ry) / L;
    for (int k = 0; k < 3; k++)
        out[k] = xa[k] + t * v[k];
    return t;
}

/* Facet points of one tet: E[6], F[4], T. Returns the offending local edge if an edge
 * point leaves its edge (t ∉ (0,1): one sphere swallows the other's centre), else −1. */
static int tet_points(const double p[4][3], const double r[4], double E[6][3], double F[4][3],
                      double T[3])
{
    int bad = -1;
    for (int a = 0; a < 4; a++)
        for (int b = a + 1; b < 4; b++) {
            double t = gap_point(p[a], r[a], p[b], r[b], E[EDGE[a][b]]);
            if (!(t > 0.0 && t < 1.0))
                bad = EDGE[a][b];
        }
    for (int k = 0; k < 4; k++) {
        int v[3], m = 0;
        for (int a = 0; a < 4; a++)
            if (a != k)
                v[m++] = a;
        double s[3] = {0, 0, 0}, q[3];
        for (int c = 0; c < 3; c++) {
            int a = v[c], b1 = v[(c + 1) % 3], b2 = v[(c + 2) % 3];
            gap_point(p[a], r[a], E[EDGE[b1][b2]], 0.0, q);
            for (int d = 0; d < 3; d++)
                s[d] += q[d];
        }
        for (int d = 0; d < 3; d++)
            F[k][d] = s[d] / 3.0;
    }
    double s[3] = {0, 0, 0}, q[3];
    for (int a = 0; a < 4; a++) {
        gap_point(p[a], r[a], F[a], 0.0, q);
        for (int d = 0; d < 3; d++)
            s[d] += q[d];
    }
    for (int d = 0; d < 3; d++)
        T[d] = 0.25 * s[d];
    return bad;
}

/* Sign of each facet's ½(F−T)×(E−T)·(x_b − x_a) in the barycentric dual of the
 * positively oriented reference simplex: the combinatorial orientation. */
static void reference_signs(double sign[12])
{
    const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const double r[4] = {0, 0, 0, 0};
    double E[6][3], F[4][3], T[3];
    tet_points(p, r, E, F, T);
    for (int f = 0; f < 12; f++) {
        int a = FACET[f][0], b = FACET[f][1], k = FACET[f][2];
        double u[3], v[3], c[3], n[3];
        sub3(F[k], T, u);
        sub3(E[EDGE[a][b]], T, v);
        cross3(u, v, c);
        sub3(p[b], p[a], n);
        sign[f] = dot3(c, n) > 0.0 ? 1.0 : -1.0;
    }
}

static void frame(const double *n, double *m, double *l)
{
    int k = 0;
    for (int a = 1; a < 3; a++)
        if (fabs(n[a]) < fabs(n[k]))
            k = a;
    double e[3] = {0, 0, 0};
    e[k] = 1.0;
    for (int a = 0; a < 3; a++)
        m[a] = e[a] - n[k] * n[a];
    double s = 1.0 / sqrt(dot3(m, m));
    for (int a = 0; a < 3; a++)
        m[a] *= s;
    cross3(n, m, l);
}

/* Facet arrays of large meshes run to gigabytes, and filling them is bound by the
 * first-touch page faults (expensive under virtualisation).  Arrays above 8 MiB are
 * aligned to 2 MiB and offered to transparent huge pages (512× fewer faults); the
 * memory is released with free() as usual. */
static void *big_alloc(size_t bytes)
{
    const size_t huge = (size_t)2 << 20;
    if (bytes < 4 * huge)
        return malloc(bytes ? bytes : 1);
    size_t rounded = (bytes + huge - 1) / huge * huge;
    void *p = aligned_alloc(huge, rounded);
#ifdef MADV_HUGEPAGE
    if (p)
        madvise(p, rounded, MADV_HUGEPAGE); /* advice only: failure changes nothing */
#endif
    return p;
}

static void free_facets(lasr_mesh *m)
{
    free(m->facet_node);
    free(m->facet_vertex);
    free(m->facet_area);
    free(m->facet_area_vec);
    free(m->facet_centroid);
    free(m->facet_frame);
    free(m->facet_length);
    free(m->facet_vol);
    m->facet_node = NULL;
    m->facet_vertex = m->facet_area = m->facet_area_vec = m->facet_centroid = NULL;
    m->facet_frame = m->facet_length = m->facet_vol = NULL;
    m->n_facets = 0;
}

int lasr_tessellate(lasr_ctx *ctx, lasr_mesh *m)
{
    if (m->n_tets < 1 || !m->tet)
        return lasr_error(ctx, LASR_ERR_INPUT, "tessellation: the mesh has no tetrahedra");
    free_facets(m);
    size_t nf = (size_t)(12 * m->n_tets);
    m->facet_node = big_alloc(2 * nf * sizeof *m->facet_node);
    m->facet_vertex = big_alloc(9 * nf * sizeof *m->facet_vertex);
    m->facet_area = big_alloc(nf * sizeof *m->facet_area);
    m->facet_area_vec = big_alloc(3 * nf * sizeof *m->facet_area_vec);
    m->facet_centroid = big_alloc(3 * nf * sizeof *m->facet_centroid);
    m->facet_frame = big_alloc(9 * nf * sizeof *m->facet_frame);
    m->facet_length = big_alloc(nf * sizeof *m->facet_length);
    m->facet_vol = big_alloc(2 * nf * sizeof *m->facet_vol);
    if (!m->facet_node || !m->facet_vertex || !m->facet_area || !m->facet_area_vec
        || !m->facet_centroid || !m->facet_frame || !m->facet_length || !m->facet_vol) {
        free_facets(m);
        return lasr_error(ctx, LASR_ERR_NOMEM, "tessellation: out of memory for %zu facets", nf);
    }
    m->n_facets = (int64_t)nf;
    memset(m->cell_volume, 0, (size_t)m->n_particles * sizeof *m->cell_volume);

    double sign[12];
    int64_t nfold = 0;
    reference_signs(sign);
    for (int64_t t = 0; t < m->n_tets; t++) {
        const int64_t *v = m->tet + 4 * t;
        double p[4][3], r[4], E[6][3], F[4][3], T[3];
        for (int a = 0; a < 4; a++) {
            if (v[a] < 0 || v[a] >= m->n_particles) {
                free_facets(m);
                return lasr_error(ctx, LASR_ERR_INPUT,
                                  "tessellation: tet %lld refers to particle %lld of %lld",
                                  (long long)t, (long long)v[a], (long long)m->n_particles);
            }
            memcpy(p[a], m->x + 3 * v[a], sizeof p[a]);
            r[a] = 0.5 * m->d[v[a]];
        }
        double vt = lasr_tet_volume(p[0], p[1], p[2], p[3]);
        double lmax2 = 0.0;
        for (int a = 0; a < 4; a++)
            for (int b = a + 1; b < 4; b++) {
                double u[3];
                sub3(p[b], p[a], u);
                lmax2 = fmax(lmax2, dot3(u, u));
            }
        double scale = lmax2 * sqrt(lmax2);
        /* Relative to the cube of the longest edge, below 1e-12 the tet is flat to
         * round-off (the volume is then mostly cancellation error). */
        if (!(fabs(vt) > 1e-12 * scale)) {
            free_facets(m);
            return lasr_error(ctx, LASR_ERR_NUMERIC,
                              "tessellation: tet %lld (%lld %lld %lld %lld) is flat (volume %g mm^3)",
                              (long long)t, (long long)v[0], (long long)v[1], (long long)v[2],
                              (long long)v[3], vt);
        }
        double orient = vt > 0.0 ? 1.0 : -1.0;
        int bad = tet_points(p, r, E, F, T);
        if (bad >= 0) {
            free_facets(m);
            return lasr_error(ctx, LASR_ERR_INPUT,
                              "tessellation: particles of tet %lld overlap so much that a "
                              "centre lies inside the other sphere (local edge %d)",
                              (long long)t, bad);
        }
        for (int q = 0; q < 12; q++) {
            int64_t f = 12 * t + q;
            int a = FACET[q][0], b = FACET[q][1], k = FACET[q][2];
            const double *e = E[EDGE[a][b]], *fp = F[k];
            double nvec[3], w1[3], w2[3], c[3];
            sub3(p[b], p[a], nvec);
            double len = sqrt(dot3(nvec, nvec));
            for (int d = 0; d < 3; d++)
                nvec[d] /= len;
            sub3(fp, T, w1);
            sub3(e, T, w2);
            cross3(w1, w2, c);
            double *a0 = m->facet_area_vec + 3 * f;
            for (int d = 0; d < 3; d++)
                a0[d] = 0.5 * orient * sign[q] * c[d];
            double A = dot3(a0, nvec);
            double ti[3], tj[3];
            sub3(T, p[a], ti);
            sub3(p[b], T, tj);
            double vi = dot3(a0, ti) / 3.0, vj = dot3(a0, tj) / 3.0;
            if (A < 0.0) { /* folded facet: flip to |A| as the pre-processor does */
                nfold++;
                A = -A;
                vi = -vi;
                vj = -vj;
                for (int d = 0; d < 3; d++)
                    a0[d] = -a0[d];
            }

            m->facet_node[2 * f] = v[a];
            m->facet_node[2 * f + 1] = v[b];
            double *fv = m->facet_vertex + 9 * f;
            memcpy(fv, T, 3 * sizeof *fv);
            memcpy(fv + 3, fp, 3 * sizeof *fv);
            memcpy(fv + 6, e, 3 * sizeof *fv);
            m->facet_area[f] = A;
            for (int d = 0; d < 3; d++)
                m->facet_centroid[3 * f + d] = (T[d] + fp[d] + e[d]) / 3.0;
            double *fr = m->facet_frame + 9 * f;
            memcpy(fr, nvec, 3 * sizeof *fr);
            frame(nvec, fr + 3, fr + 6);
            m->facet_length[f] = len;
            m->facet_vol[2 * f] = vi;
            m->facet_vol[2 * f + 1] = vj;
            m->cell_volume[v[a]] += vi;
            m->cell_volume[v[b]] += vj;
        }
    }
    m->n_folded_facets = nfold;
    return LASR_OK;
}
