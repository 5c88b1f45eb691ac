/* xdmf.c — XDMF 3 index of an HDF5 file (xdmf.h).
 *
 * Two grids: "particles" (Polyvertex, one point per particle) and "facets" (Triangle
 * rows of /mesh/facets/triangles indexing the shared points /mesh/facets/vertices).
 * They are separate grids so that no per-particle field has to be padded to the facet
 * point count.  lasr_xdmf_write writes
 *   STEM.xdmf           ParaView's multiblock: a Spatial collection of both grids, or
 *                       with steps a Temporal collection of such Spatial collections;
 *   STEM_particles.xdmf one grid per file, the layout meshio reads: a single Uniform
 *   STEM_facets.xdmf    grid without steps (meshio.read), a Temporal collection of
 *                       Uniform grids with steps (meshio's TimeSeriesReader).
 * Every DataItem takes its dimensions and number type from the HDF5 dataset it names
 * (the file is opened read-only), so the index always matches the file; a field whose
 * dataset is absent is left out; a missing mesh dataset, or one whose row count is not
 * the caller's mesh's particle or facet count, is LASR_ERR_IO.
 * Each file is written as "<path>.tmp" and renamed into place, so a kill never leaves a
 * truncated index; a failed write (full disk) is LASR_ERR_IO with the system's reason.
 */
#include "lasr/xdmf.h"

#include <errno.h>
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The HDF5 file an index refers to: its handle and its name as written in the index. */
typedef struct h5src {
    hid_t file;
    const char *name;
    int64_t n_particles, n_facets; /* of the mesh the caller holds, checked against the file */
} h5src;

/* XDMF number type and precision of an HDF5 dataset type; 0 if not representable. */
static int number_type(hid_t type, const char **numtype, size_t *prec)
{
    *prec = H5Tget_size(type);
    switch (H5Tget_class(type)) {
    case H5T_FLOAT:
        *numtype = "Float";
        return 1;
    case H5T_INTEGER:
        if (*prec == 1)
            *numtype = H5Tget_sign(type) == H5T_SGN_NONE ? "UChar" : "Char";
        else
            *numtype = H5Tget_sign(type) == H5T_SGN_NONE ? "UInt" : "Int";
        return 1;
    default:
        return 0;
    }
}

/* Shape and number type of dataset `path`; 0 if absent or not a 1-D/2-D number array. */
static int probe(const h5src *src, const char *path, hsize_t dims[2], int *rank, const char **numtype,
                 size_t *prec)
{
    if (H5Lexists(src->file, path, H5P_DEFAULT) <= 0)
        return 0;
    hid_t d = H5Dopen2(src->file, path, H5P_DEFAULT);
    if (d < 0)
        return 0;
    hid_t sp = H5Dget_space(d), ty = H5Dget_type(d);
    *rank = sp >= 0 ? H5Sget_simple_extent_ndims(sp) : -1;
    int ok = *rank >= 1 && *rank <= 2 && H5Sget_simple_extent_dims(sp, dims, NULL) >= 0 && ty >= 0 &&
             number_type(ty, numtype, prec);
    if (ty >= 0)
        H5Tclose(ty);
    if (sp >= 0)
        H5Sclose(sp);
    H5Dclose(d);
    return ok;
}

/* A DataItem referring to dataset `path`; the dataset's row count in *rows (if given)
 * and its column count in *cols.  0 if the dataset is absent. */
static int data_item(FILE *f, int indent, const h5src *src, const char *path, hsize_t *rows, int *cols)
{
    hsize_t dims[2] = {0, 1};
    int rank;
    const char *numtype;
    size_t prec;
    if (!probe(src, path, dims, &rank, &numtype, &prec))
        return 0;
    if (rank > 1)
        fprintf(f, "%*s<DataItem Dimensions=\"%llu %llu\" NumberType=\"%s\" Precision=\"%zu\" Format=\"HDF\">%s:%s</DataItem>\n",
                indent, "", (unsigned long long)dims[0], (unsigned long long)dims[1], numtype, prec, src->name, path);
    else
        fprintf(f, "%*s<DataItem Dimensions=\"%llu\" NumberType=\"%s\" Precision=\"%zu\" Format=\"HDF\">%s:%s</DataItem>\n",
                indent, "", (unsigned long long)dims[0], numtype, prec, src->name, path);
    if (rows)
        *rows = dims[0];
    if (cols)
        *cols = rank > 1 ? (int)dims[1] : 1;
    return 1;
}

/* An Attribute for field fl at dataset `path`, if the dataset exists. */
static void attribute(FILE *f, int indent, const h5src *src, const lasr_xdmf_field *fl, const char *path)
{
    hsize_t dims[2];
    int rank;
    const char *numtype;
    size_t prec;
    if (!probe(src, path, dims, &rank, &numtype, &prec))
        return;
    int vector = rank == 2 && dims[1] == 3;
    fprintf(f, "%*s<Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"%s\">\n", indent, "", fl->name,
            vector ? "Vector" : "Scalar", fl->on_facets ? "Cell" : "Node");
    data_item(f, indent + 2, src, path, NULL, NULL);
    fprintf(f, "%*s</Attribute>\n", indent, "");
}

/* Topology and geometry of one grid; 0 if a mesh dataset is missing or its cell count
 * is not the caller's mesh's. */
static int topology_geometry(FILE *f, int indent, const h5src *src, int facets)
{
    const char *conn = facets ? "/mesh/facets/triangles" : "/mesh/particles/vertices";
    const char *pts = facets ? "/mesh/facets/vertices" : "/mesh/particles/x";
    hsize_t n;
    int cols;
    hsize_t dims[2];
    int rank;
    const char *numtype;
    size_t prec;
    if (!probe(src, conn, dims, &rank, &numtype, &prec) ||
        dims[0] != (hsize_t)(facets ? src->n_facets : src->n_particles))
        return 0;
    if (facets)
        fprintf(f, "%*s<Topology TopologyType=\"Triangle\" NumberOfElements=\"%llu\">\n", indent, "",
                (unsigned long long)dims[0]);
    else
        fprintf(f, "%*s<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%llu\" NodesPerElement=\"1\">\n",
                indent, "", (unsigned long long)dims[0]);
    data_item(f, indent + 2, src, conn, &n, &cols);
    fprintf(f, "%*s</Topology>\n%*s<Geometry GeometryType=\"XYZ\">\n", indent, "", indent, "");
    int ok = data_item(f, indent + 2, src, pts, &n, &cols) && cols == 3;
    fprintf(f, "%*s</Geometry>\n", indent, "");
    return ok;
}

/* One Uniform grid (facets or particles) with its static fields and, for step >= 0, the
 * fields of that step; with time >= 0 the grid carries its Time element.  0 if a mesh
 * dataset is missing. */
static int grid(FILE *f, int indent, const h5src *src, int facets, int n_static, const lasr_xdmf_field *stat,
                int step, int n_fields, const lasr_xdmf_field *fields, double time)
{
    char path[512];
    fprintf(f, "%*s<Grid Name=\"%s\" GridType=\"Uniform\">\n", indent, "", facets ? "facets" : "particles");
    int ok = topology_geometry(f, indent + 2, src, facets);
    if (time >= 0.0)
        fprintf(f, "%*s<Time Value=\"%.10g\"/>\n", indent + 2, "", time);
    for (int k = 0; k < n_static; k++)
        if (stat[k].on_facets == facets)
            attribute(f, indent + 2, src, &stat[k], stat[k].h5_pattern);
    for (int k = 0; step >= 0 && k < n_fields; k++)
        if (fields[k].on_facets == facets) {
            snprintf(path, sizeof path, fields[k].h5_pattern, step);
            attribute(f, indent + 2, src, &fields[k], path);
        }
    fprintf(f, "%*s</Grid>\n", indent, "");
    return ok;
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

/* Close </Domain>, the file, and rename it into place; `complete` = 0 (a mesh dataset
 * was missing) discards it. */
static int finish(lasr_ctx *ctx, FILE *f, const char *tmp, const char *xdmf_path, const h5src *src,
                  int complete)
{
    fprintf(f, "  </Domain>\n</Xdmf>\n");
    /* stdio buffers: a full disk shows at the latest in fclose; the first errno wins */
    int err = ferror(f) ? (errno ? errno : EIO) : 0;
    if (fclose(f) != 0 && !err)
        err = errno;
    if (!err && complete && rename(tmp, xdmf_path) != 0)
        err = errno;
    if (err || !complete) {
        unlink(tmp);
        if (!complete)
            return lasr_error(ctx, LASR_ERR_IO, "%s: %s lacks the mesh datasets of this mesh", xdmf_path,
                              src->name);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", xdmf_path, strerror(err));
    }
    return LASR_OK;
}

/* Open the HDF5 file h5_file_name, relative to the folder of xdmf_path unless absolute. */
static int open_source(lasr_ctx *ctx, const char *xdmf_path, const char *h5_file_name, const lasr_mesh *m,
                       h5src *src)
{
    src->n_particles = m->n_particles;
    src->n_facets = m->n_facets;
    char path[4200];
    const char *slash = strrchr(xdmf_path, '/');
    if (h5_file_name[0] == '/' || !slash)
        snprintf(path, sizeof path, "%s", h5_file_name);
    else
        snprintf(path, sizeof path, "%.*s/%s", (int)(slash - xdmf_path), xdmf_path, h5_file_name);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    src->file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    src->name = h5_file_name;
    if (src->file < 0)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot open to index it in %s", path, xdmf_path);
    return LASR_OK;
}

/* STEM_particles.xdmf or STEM_facets.xdmf beside STEM.xdmf. */
static void sibling(char *out, size_t size, const char *xdmf_path, int facets)
{
    size_t n = strlen(xdmf_path);
    if (n > 5 && strcmp(xdmf_path + n - 5, ".xdmf") == 0)
        n -= 5;
    snprintf(out, size, "%.*s_%s.xdmf", (int)n, xdmf_path, facets ? "facets" : "particles");
}

/* The multiblock file for ParaView. */
static int write_collection(lasr_ctx *ctx, const char *xdmf_path, const h5src *src, int n_static,
                            const lasr_xdmf_field *stat, int n_steps, const double *t_days, int n_fields,
                            const lasr_xdmf_field *fields)
{
    char tmp[4200];
    FILE *f = begin(ctx, xdmf_path, tmp, sizeof tmp);
    if (!f)
        return ctx->status;
    int ok = 1;
    if (n_steps <= 0) {
        fprintf(f, "    <Grid Name=\"mesh\" GridType=\"Collection\" CollectionType=\"Spatial\">\n");
        for (int g = 0; g < 2; g++)
            ok &= grid(f, 6, src, g, n_static, stat, -1, 0, NULL, -1.0);
        fprintf(f, "    </Grid>\n");
    } else {
        fprintf(f, "    <Grid Name=\"steps\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
        for (int s = 0; s < n_steps; s++) {
            fprintf(f, "      <Grid Name=\"step%d\" GridType=\"Collection\" CollectionType=\"Spatial\">\n", s);
            fprintf(f, "        <Time Value=\"%.10g\"/>\n", t_days[s]);
            for (int g = 0; g < 2; g++)
                ok &= grid(f, 8, src, g, n_static, stat, s, n_fields, fields, -1.0);
            fprintf(f, "      </Grid>\n");
        }
        fprintf(f, "    </Grid>\n");
    }
    return finish(ctx, f, tmp, xdmf_path, src, ok);
}

/* One grid per file: a single Uniform grid, or (series) its time series. */
static int write_one_grid(lasr_ctx *ctx, const char *xdmf_path, const h5src *src, int on_facets, int n_static,
                          const lasr_xdmf_field *stat, int series, int n_steps, const double *t_days,
                          int n_fields, const lasr_xdmf_field *fields)
{
    char tmp[4200];
    FILE *f = begin(ctx, xdmf_path, tmp, sizeof tmp);
    if (!f)
        return ctx->status;
    int ok = 1;
    if (!series) {
        ok = grid(f, 4, src, on_facets, n_static, stat, -1, 0, NULL, -1.0);
    } else {
        fprintf(f, "    <Grid Name=\"%s\" GridType=\"Collection\" CollectionType=\"Temporal\">\n",
                on_facets ? "facets" : "particles");
        for (int s = 0; s < n_steps; s++)
            ok &= grid(f, 6, src, on_facets, n_static, stat, s, n_fields, fields, t_days[s]);
        fprintf(f, "    </Grid>\n");
    }
    return finish(ctx, f, tmp, xdmf_path, src, ok);
}

int lasr_xdmf_write(lasr_ctx *ctx, const char *xdmf_path, const char *h5_file_name, const lasr_mesh *m,
                    int n_static, const lasr_xdmf_field *stat, int n_steps, const double *t_days,
                    int n_fields, const lasr_xdmf_field *fields)
{
    h5src src;
    int rc = open_source(ctx, xdmf_path, h5_file_name, m, &src);
    if (rc != LASR_OK)
        return rc;
    rc = write_collection(ctx, xdmf_path, &src, n_static, stat, n_steps, t_days, n_fields, fields);
    char path[4200];
    for (int g = 0; rc == LASR_OK && g < 2; g++) {
        sibling(path, sizeof path, xdmf_path, g);
        rc = write_one_grid(ctx, path, &src, g, n_static, stat, n_steps > 0, n_steps, t_days, n_fields, fields);
    }
    H5Fclose(src.file);
    return rc;
}

int lasr_xdmf_write_series(lasr_ctx *ctx, const char *xdmf_path, const char *h5_file_name,
                           const lasr_mesh *m, int on_facets, int n_static,
                           const lasr_xdmf_field *stat, int n_steps, const double *t_days,
                           int n_fields, const lasr_xdmf_field *fields)
{
    h5src src;
    int rc = open_source(ctx, xdmf_path, h5_file_name, m, &src);
    if (rc != LASR_OK)
        return rc;
    rc = write_one_grid(ctx, xdmf_path, &src, on_facets, n_static, stat, 1, n_steps, t_days, n_fields, fields);
    H5Fclose(src.file);
    return rc;
}
