/* xdmf.c — XDMF 3 index of an HDF5 file (xdmf.h).
 *
 * Layout: one Domain.  Without steps: a Spatial collection "mesh" of two Uniform grids,
 * "particles" (Polyvertex, one point per particle) and "facets" (Triangle over the
 * facet vertex list, 3 points per facet).  With steps: a Temporal collection whose
 * every step is such a Spatial collection (geometry shared, fields of that step).
 * ParaView opens both as multiblock data sets.  Particles and facets are separate grids
 * so that no per-particle field has to be padded to the facet vertex count.
 * Written as "<path>.tmp" and renamed into place, so a kill never leaves a truncated
 * index; a failed write (full disk) is LASR_ERR_IO with the system's reason.
 */
#include "lasr/xdmf.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void data_item(FILE *f, int indent, int64_t rows, int cols, const char *numtype, int prec,
                      const char *h5, const char *path)
{
    if (cols > 1)
        fprintf(f, "%*s<DataItem Dimensions=\"%lld %d\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">%s:%s</DataItem>\n",
                indent, "", (long long)rows, cols, numtype, prec, h5, path);
    else
        fprintf(f, "%*s<DataItem Dimensions=\"%lld\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">%s:%s</DataItem>\n",
                indent, "", (long long)rows, numtype, prec, h5, path);
}

static void attribute(FILE *f, int indent, const lasr_xdmf_field *fl, int64_t n, const char *h5,
                      const char *path)
{
    fprintf(f, "%*s<Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"%s\">\n", indent, "", fl->name,
            fl->ncomp == 3 ? "Vector" : "Scalar", fl->on_facets ? "Cell" : "Node");
    /* Flags such as "boundary" are stored as bytes; everything else as float64. */
    int is_u8 = strstr(path, "/boundary") != NULL || strstr(path, "/surface") != NULL;
    data_item(f, indent + 2, n, fl->ncomp, is_u8 ? "UChar" : "Float", is_u8 ? 1 : 8, h5, path);
    fprintf(f, "%*s</Attribute>\n", indent, "");
}

/* The grids selected by mask (1 particles, 2 facets); with time >= 0 (step >= 0) each
 * grid carries its Time element. */
static void grids(FILE *f, int indent, const char *h5, const lasr_mesh *m, int n_static,
                  const lasr_xdmf_field *stat, int step, int n_fields, const lasr_xdmf_field *fields,
                  int mask, double time)
{
    char path[512];
    for (int g = 0; g < 2; g++) {
        int facets = g == 1;
        if (!(mask & (1 << g)))
            continue;
        int64_t n = facets ? m->n_facets : m->n_particles;
        fprintf(f, "%*s<Grid Name=\"%s\" GridType=\"Uniform\">\n", indent, "", facets ? "facets" : "particles");
        if (facets) {
            fprintf(f, "%*s<Topology TopologyType=\"Triangle\" NumberOfElements=\"%lld\">\n", indent + 2, "",
                    (long long)n);
            data_item(f, indent + 4, n, 3, "Int", 8, h5, "/mesh/facets/triangles");
            fprintf(f, "%*s</Topology>\n", indent + 2, "");
            fprintf(f, "%*s<Geometry GeometryType=\"XYZ\">\n", indent + 2, "");
            data_item(f, indent + 4, 3 * n, 3, "Float", 8, h5, "/mesh/facets/vertices");
        } else {
            fprintf(f, "%*s<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%lld\" NodesPerElement=\"1\">\n",
                    indent + 2, "", (long long)n);
            data_item(f, indent + 4, n, 1, "Int", 8, h5, "/mesh/particles/vertices");
            fprintf(f, "%*s</Topology>\n", indent + 2, "");
            fprintf(f, "%*s<Geometry GeometryType=\"XYZ\">\n", indent + 2, "");
            data_item(f, indent + 4, n, 3, "Float", 8, h5, "/mesh/particles/x");
        }
        fprintf(f, "%*s</Geometry>\n", indent + 2, "");
        if (time >= 0.0)
            fprintf(f, "%*s<Time Value=\"%.10g\"/>\n", indent + 2, "", time);
        for (int k = 0; k < n_static; k++)
            if (stat[k].on_facets == facets)
                attribute(f, indent + 2, &stat[k], n, h5, stat[k].h5_pattern);
        for (int k = 0; step >= 0 && k < n_fields; k++)
            if (fields[k].on_facets == facets) {
                snprintf(path, sizeof path, fields[k].h5_pattern, step);
                attribute(f, indent + 2, &fields[k], n, h5, path);
            }
        fprintf(f, "%*s</Grid>\n", indent, "");
    }
}

/* Open "<path>.tmp" and write the XML header and <Domain>; NULL with ctx set on error. */
static FILE *begin(lasr_ctx *ctx, const char *xdmf_path, char *tmp, size_t size)
{
    snprintf(tmp, size, "%s.tmp", xdmf_path);
    FILE *f = fopen(tmp, "w");
    if (!f) {
        lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", tmp, strerror(errno));
        return NULL;
    }
    fprintf(f, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n");
    return f;
}

/* Close </Domain>, the file, and rename it into place. */
static int finish(lasr_ctx *ctx, FILE *f, const char *tmp, const char *xdmf_path)
{
    fprintf(f, "  </Domain>\n</Xdmf>\n");
    /* stdio buffers: a full disk shows at the latest in fclose; the first errno wins */
    int err = ferror(f) ? (errno ? errno : EIO) : 0;
    if (fclose(f) != 0 && !err)
        err = errno;
    if (!err && rename(tmp, xdmf_path) != 0)
        err = errno;
    if (err) {
        unlink(tmp);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", xdmf_path, strerror(err));
    }
    return LASR_OK;
}

int lasr_xdmf_write(lasr_ctx *ctx, const char *xdmf_path, const char *h5_file_name, const lasr_mesh *m,
                    int n_static, const lasr_xdmf_field *stat, int n_steps, const double *t_days,
                    int n_fields, const lasr_xdmf_field *fields)
{
    char tmp[4200];
    FILE *f = begin(ctx, xdmf_path, tmp, sizeof tmp);
    if (!f)
        return ctx->status;
    if (n_steps <= 0) {
        fprintf(f, "    <Grid Name=\"mesh\" GridType=\"Collection\" CollectionType=\"Spatial\">\n");
        grids(f, 6, h5_file_name, m, n_static, stat, -1, 0, NULL, 3, -1.0);
        fprintf(f, "    </Grid>\n");
    } else {
        fprintf(f, "    <Grid Name=\"steps\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
        for (int s = 0; s < n_steps; s++) {
            fprintf(f, "      <Grid Name=\"step%d\" GridType=\"Collection\" CollectionType=\"Spatial\">\n", s);
            fprintf(f, "        <Time Value=\"%.10g\"/>\n", t_days[s]);
            grids(f, 8, h5_file_name, m, n_static, stat, s, n_fields, fields, 3, -1.0);
            fprintf(f, "      </Grid>\n");
        }
        fprintf(f, "    </Grid>\n");
    }
    return finish(ctx, f, tmp, xdmf_path);
}

int lasr_xdmf_write_series(lasr_ctx *ctx, const char *xdmf_path, const char *h5_file_name,
                           const lasr_mesh *m, int on_facets, int n_static,
                           const lasr_xdmf_field *stat, int n_steps, const double *t_days,
                           int n_fields, const lasr_xdmf_field *fields)
{
    char tmp[4200];
    FILE *f = begin(ctx, xdmf_path, tmp, sizeof tmp);
    if (!f)
        return ctx->status;
    fprintf(f, "    <Grid Name=\"%s\" GridType=\"Collection\" CollectionType=\"Temporal\">\n",
            on_facets ? "facets" : "particles");
    for (int s = 0; s < n_steps; s++)
        grids(f, 6, h5_file_name, m, n_static, stat, s, n_fields, fields, on_facets ? 2 : 1, t_days[s]);
    fprintf(f, "    </Grid>\n");
    return finish(ctx, f, tmp, xdmf_path);
}
