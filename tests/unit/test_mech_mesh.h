/* test_mech_mesh.h — small hand-built meshes for the mechanics tests (header only).
 *
 * mm_lattice(): a prism [0,nx h]×[0,ny h]×[0,nz h] of (nx+1)(ny+1)(nz+1) particles on a grid,
 * jittered by up to `jitter`·h inside (surface particles stay on their faces), each cube
 * split into the 6 Kuhn tetrahedra around its main diagonal (a conforming triangulation),
 * and tessellated with the zero-radius gap-midpoint rule of ldpm.md §3 (edge midpoints,
 * face and tet centroids: the barycentric dual), 12 facets per tet in mesh.h order.
 * This is independent of src/geom, so the mechanics tests do not depend on the generator.
 *
 * mm_two_particles(): two particles and one facet with a given frame and centroid.
 */
#ifndef TEST_MECH_MESH_H
#define TEST_MECH_MESH_H

#include "lasr/mesh.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static inline void mm_cross(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* Unit m ⟂ n from the coordinate axis least aligned with n; l = n × m. */
static inline void mm_frame(const double n[3], double *R)
{
    int k = 0;
    for (int a = 1; a < 3; a++)
        if (fabs(n[a]) < fabs(n[k]))
            k = a;
    double e[3] = {0, 0, 0};
    e[k] = 1;
    double d = e[0] * n[0] + e[1] * n[1] + e[2] * n[2];
    double m[3] = {e[0] - d * n[0], e[1] - d * n[1], e[2] - d * n[2]};
    double mn = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    for (int a = 0; a < 3; a++)
        m[a] /= mn;
    double l[3];
    mm_cross(n, m, l);
    memcpy(R, n, 3 * sizeof *R);
    memcpy(R + 3, m, 3 * sizeof *R);
    memcpy(R + 6, l, 3 * sizeof *R);
}

static inline int mm_alloc_facets(lasr_mesh *m)
{
    size_t nf = (size_t)m->n_facets;
    m->facet_node = calloc(2 * nf, sizeof(int64_t));
    m->facet_vertex = calloc(9 * nf, sizeof(double));
    m->facet_area = calloc(nf, sizeof(double));
    m->facet_area_vec = calloc(3 * nf, sizeof(double));
    m->facet_centroid = calloc(3 * nf, sizeof(double));
    m->facet_frame = calloc(9 * nf, sizeof(double));
    m->facet_length = calloc(nf, sizeof(double));
    m->facet_vol = calloc(2 * nf, sizeof(double));
    return m->facet_node && m->facet_vertex && m->facet_area && m->facet_area_vec &&
           m->facet_centroid && m->facet_frame && m->facet_length && m->facet_vol;
}

/* Facet f of tet (a,b,c,d) between local vertices u < v with face point from face `fc`. */
static inline void mm_tessellate(lasr_mesh *m)
{
    static const int edge[12][2] = {{0, 1}, {0, 1}, {0, 2}, {0, 2}, {0, 3}, {0, 3},
                                    {1, 2}, {1, 2}, {1, 3}, {1, 3}, {2, 3}, {2, 3}};
    static const int face[12] = {2, 3, 1, 3, 1, 2, 0, 3, 0, 2, 0, 1}; /* F_k opposite vertex k */
    for (int64_t t = 0; t < m->n_tets; t++) {
        const int64_t *v = m->tet + 4 * t;
        double T[3] = {0, 0, 0};
        for (int k = 0; k < 4; k++)
            for (int a = 0; a < 3; a++)
                T[a] += 0.25 * m->x[3 * v[k] + a];
        for (int e = 0; e < 12; e++) {
            int64_t f = 12 * t + e;
            int64_t i = v[edge[e][0]], j = v[edge[e][1]];
            const double *xi = m->x + 3 * i, *xj = m->x + 3 * j;
            double E[3], F[3] = {0, 0, 0}, n[3], len = 0;
            for (int a = 0; a < 3; a++) {
                E[a] = 0.5 * (xi[a] + xj[a]);
                n[a] = xj[a] - xi[a];
                len += n[a] * n[a];
            }
            len = sqrt(len);
            for (int a = 0; a < 3; a++)
                n[a] /= len;
            for (int k = 0; k < 4; k++)
                if (k != face[e])
                    for (int a = 0; a < 3; a++)
                        F[a] += m->x[3 * v[k] + a] / 3.0;
            double FT[3], ET[3], a0[3];
            for (int a = 0; a < 3; a++) {
                FT[a] = F[a] - T[a];
                ET[a] = E[a] - T[a];
            }
            mm_cross(FT, ET, a0);
            double s = 0;
            for (int a = 0; a < 3; a++)
                s += 0.5 * a0[a] * n[a];
            double sg = s < 0 ? -1 : 1;
            m->facet_node[2 * f] = i;
            m->facet_node[2 * f + 1] = j;
            for (int a = 0; a < 3; a++) {
                m->facet_vertex[9 * f + a] = T[a];
                m->facet_vertex[9 * f + 3 + a] = F[a];
                m->facet_vertex[9 * f + 6 + a] = E[a];
                m->facet_area_vec[3 * f + a] = sg * 0.5 * a0[a];
                m->facet_centroid[3 * f + a] = (T[a] + F[a] + E[a]) / 3.0;
            }
            m->facet_area[f] = fabs(s);
            m->facet_length[f] = len;
            mm_frame(n, m->facet_frame + 9 * f);
        }
    }
}

static inline double mm_uniform(unsigned long long *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 9007199254740992.0;
}

static inline lasr_mesh *mm_lattice(int nx, int ny, int nz, double h, double jitter, unsigned long long seed)
{
    lasr_mesh *m = NULL;
    const int64_t np = (int64_t)(nx + 1) * (ny + 1) * (nz + 1);
    if (lasr_mesh_alloc_particles(&m, np))
        return NULL;
    m->specimen.shape = LASR_SHAPE_PRISM;
    m->specimen.size[0] = nx * h;
    m->specimen.size[1] = ny * h;
    m->specimen.size[2] = nz * h;
    m->volume_specimen = nx * ny * nz * h * h * h;
    m->d0 = h;
    m->n_aggregates = 0;
    const int nn[3] = {nx, ny, nz};
#define MM_ID(a, b, c) ((int64_t)(a) + (int64_t)(nx + 1) * ((int64_t)(b) + (int64_t)(ny + 1) * (c)))
    for (int c = 0; c <= nz; c++)
        for (int b = 0; b <= ny; b++)
            for (int a = 0; a <= nx; a++) {
                int64_t p = MM_ID(a, b, c);
                int ijk[3] = {a, b, c};
                uint8_t s = 0;
                for (int ax = 0; ax < 3; ax++) {
                    double x = ijk[ax] * h;
                    if (ijk[ax] == 0)
                        s |= (uint8_t)(1u << (2 * ax));
                    else if (ijk[ax] == nn[ax])
                        s |= (uint8_t)(2u << (2 * ax));
                    else
                        x += jitter * h * (2 * mm_uniform(&seed) - 1);
                    m->x[3 * p + ax] = x;
                }
                m->surface[p] = s;
                m->d[p] = 0.5 * h;
                if (!s)
                    m->n_aggregates++;
            }
    m->n_tets = 6 * (int64_t)nx * ny * nz;
    m->tet = malloc(4 * (size_t)m->n_tets * sizeof *m->tet);
    static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    int64_t t = 0;
    for (int c = 0; c < nz; c++)
        for (int b = 0; b < ny; b++)
            for (int a = 0; a < nx; a++)
                for (int k = 0; k < 6; k++) {
                    int ijk[3] = {a, b, c};
                    int64_t *v = m->tet + 4 * t;
                    v[0] = MM_ID(ijk[0], ijk[1], ijk[2]);
                    for (int s = 0; s < 3; s++) {
                        ijk[perm[k][s]]++;
                        v[s + 1] = MM_ID(ijk[0], ijk[1], ijk[2]);
                    }
                    /* positive orientation */
                    const double *x0 = m->x + 3 * v[0];
                    double e1[3], e2[3], e3[3], cr[3];
                    for (int ax = 0; ax < 3; ax++) {
                        e1[ax] = m->x[3 * v[1] + ax] - x0[ax];
                        e2[ax] = m->x[3 * v[2] + ax] - x0[ax];
                        e3[ax] = m->x[3 * v[3] + ax] - x0[ax];
                    }
                    mm_cross(e1, e2, cr);
                    if (cr[0] * e3[0] + cr[1] * e3[1] + cr[2] * e3[2] < 0) {
                        int64_t tmp = v[1];
                        v[1] = v[2];
                        v[2] = tmp;
                    }
                    t++;
                }
#undef MM_ID
    m->n_facets = 12 * m->n_tets;
    if (!m->tet || !mm_alloc_facets(m)) {
        lasr_mesh_destroy(&m);
        return NULL;
    }
    mm_tessellate(m);
    return m;
}

/* Two particles i = 0 at xi, j = 1 at xi + len·n, one facet with centroid c and frame
 * (n, m, l) built from n. */
static inline lasr_mesh *mm_two_particles(const double xi[3], const double n_in[3], double len,
                                   const double c[3], double area)
{
    lasr_mesh *m = NULL;
    if (lasr_mesh_alloc_particles(&m, 2))
        return NULL;
    double nn = sqrt(n_in[0] * n_in[0] + n_in[1] * n_in[1] + n_in[2] * n_in[2]);
    double n[3] = {n_in[0] / nn, n_in[1] / nn, n_in[2] / nn};
    for (int a = 0; a < 3; a++) {
        m->x[a] = xi[a];
        m->x[3 + a] = xi[a] + len * n[a];
    }
    m->n_aggregates = 2;
    m->d[0] = m->d[1] = 1;
    m->n_facets = 1;
    if (!mm_alloc_facets(m)) {
        lasr_mesh_destroy(&m);
        return NULL;
    }
    m->facet_node[0] = 0;
    m->facet_node[1] = 1;
    m->facet_area[0] = area;
    m->facet_length[0] = len;
    for (int a = 0; a < 3; a++) {
        m->facet_centroid[a] = c[a];
        m->facet_area_vec[a] = area * n[a];
    }
    mm_frame(n, m->facet_frame);
    return m;
}

#endif
