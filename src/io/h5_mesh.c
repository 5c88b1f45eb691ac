/* h5_mesh.c — the mesh under /mesh of an HDF5 file (layout in h5.h and README.md).
 * Facet triangles are written as their own vertex list (3 points per facet) with a
 * trivial connectivity, so that ParaView shows every facet as a separate triangle. */
#include "lasr/h5.h"

#include <stdlib.h>

#define TRY(x)                                                                                \
    do {                                                                                      \
        int rc_ = (x);                                                                        \
        if (rc_ != LASR_OK) {                                                                 \
            free(tri);                                                                        \
            return rc_;                                                                       \
        }                                                                                     \
    } while (0)

int lasr_h5_write_mesh(lasr_ctx *ctx, lasr_h5 *h5, const lasr_mesh *m, int with_facet_detail)
{
    int64_t np = m->n_particles, nf = m->n_facets, nt = m->n_tets;
    int64_t ntri = 3 * nf > np ? 3 * nf : np;
    int64_t *tri = malloc((size_t)(ntri + 1) * sizeof *tri);
    if (!tri)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory writing the mesh");
    for (int64_t k = 0; k < ntri; k++)
        tri[k] = k;
    int64_t d_p3[2] = {np, 3}, d_p[1] = {np};
    TRY(lasr_h5_write_f64(ctx, h5, "/mesh/particles/x", 2, d_p3, m->x, "mm"));
    TRY(lasr_h5_write_f64(ctx, h5, "/mesh/particles/diameter", 1, d_p, m->d, "mm"));
    uint8_t *boundary = malloc((size_t)np + 1);
    if (!boundary)
        TRY(lasr_error(ctx, LASR_ERR_NOMEM, "out of memory writing the mesh"));
    for (int64_t i = 0; i < np; i++)
        boundary[i] = m->surface[i] != 0;
    int rc = lasr_h5_write_u8(ctx, h5, "/mesh/particles/boundary", np, boundary, "-");
    free(boundary);
    TRY(rc);
    TRY(lasr_h5_write_u8(ctx, h5, "/mesh/particles/surface", np, m->surface, "bitmask"));
    TRY(lasr_h5_write_f64(ctx, h5, "/mesh/particles/cell_volume", 1, d_p, m->cell_volume, "mm3"));
    /* Connectivity of the Polyvertex grid: particle k is vertex cell k (the facet
     * triangle list below reuses the first n_particles entries of `tri`). */
    TRY(lasr_h5_write_i64(ctx, h5, "/mesh/particles/vertices", 1, d_p, tri, "-"));
    int64_t d_t4[2] = {nt, 4}, d_f3[2] = {nf, 3}, d_f2[2] = {nf, 2}, d_f[1] = {nf}, d_v[2] = {3 * nf, 3};
    TRY(lasr_h5_write_i64(ctx, h5, "/mesh/tets/nodes", 2, d_t4, m->tet, "-"));
    TRY(lasr_h5_write_f64(ctx, h5, "/mesh/facets/vertices", 2, d_v, m->facet_vertex, "mm"));
    TRY(lasr_h5_write_i64(ctx, h5, "/mesh/facets/triangles", 2, d_f3, tri, "-"));
    TRY(lasr_h5_write_f64(ctx, h5, "/mesh/facets/area", 1, d_f, m->facet_area, "mm2"));
    if (with_facet_detail) {
        int64_t *ftet = tri; /* reuse the buffer: facet f lies in tet f/12 */
        for (int64_t f = 0; f < nf; f++)
            ftet[f] = f / 12;
        TRY(lasr_h5_write_i64(ctx, h5, "/mesh/facets/tet", 1, d_f, ftet, "-"));
        TRY(lasr_h5_write_i64(ctx, h5, "/mesh/facets/nodes", 2, d_f2, m->facet_node, "-"));
        TRY(lasr_h5_write_f64(ctx, h5, "/mesh/facets/area_vector", 2, d_f3, m->facet_area_vec, "mm2"));
        TRY(lasr_h5_write_f64(ctx, h5, "/mesh/facets/centroid", 2, d_f3, m->facet_centroid, "mm"));
        TRY(lasr_h5_write_f64(ctx, h5, "/mesh/facets/length", 1, d_f, m->facet_length, "mm"));
        TRY(lasr_h5_write_f64(ctx, h5, "/mesh/facets/volumes", 2, d_f2, m->facet_vol, "mm3"));
        /* The frame (n, m, l) is stored per facet as 9 numbers; split for readers. */
        double *buf = malloc((size_t)(3 * nf + 1) * sizeof *buf);
        if (!buf)
            TRY(lasr_error(ctx, LASR_ERR_NOMEM, "out of memory writing the mesh"));
        static const char *const names[3] = {"/mesh/facets/n", "/mesh/facets/m", "/mesh/facets/l"};
        for (int a = 0; a < 3; a++) {
            for (int64_t f = 0; f < nf; f++)
                for (int c = 0; c < 3; c++)
                    buf[3 * f + c] = m->facet_frame[9 * f + 3 * a + c];
            rc = lasr_h5_write_f64(ctx, h5, names[a], 2, d_f3, buf, "-");
            if (rc != LASR_OK)
                break;
        }
        free(buf);
        TRY(rc);
    }
    TRY(lasr_h5_attr_f64(ctx, h5, "/mesh", "volume_specimen_mm3", m->volume_specimen));
    TRY(lasr_h5_attr_f64(ctx, h5, "/mesh", "d0_mm", m->d0));
    free(tri);
    return LASR_OK;
}
