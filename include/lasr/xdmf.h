/* xdmf.h — XDMF 3 index of an HDF5 file so that ParaView (and meshio) open it.
 * Two grids: "particles" (Polyvertex at /mesh/particles/x) and "facets" (Triangle over
 * /mesh/facets/vertices with /mesh/facets/triangles).  Static fields appear once; with
 * n_steps > 0 the file is a temporal collection and per-step fields are found by
 * formatting h5_pattern with the step index (e.g. "/steps/%06d/displacement"). */
#ifndef LASR_XDMF_H
#define LASR_XDMF_H

#include <stdint.h>
#include "lasr/context.h"
#include "lasr/mesh.h"

typedef struct lasr_xdmf_field {
    const char *name;       /* name shown in ParaView */
    int on_facets;          /* 0: per particle (grid "particles"), 1: per facet ("facets") */
    int ncomp;              /* 1 (scalar) or 3 (vector) */
    const char *h5_pattern; /* dataset path; for per-step fields a printf pattern with %d-type conversion */
} lasr_xdmf_field;

int lasr_xdmf_write(lasr_ctx *ctx, const char *xdmf_path, const char *h5_file_name,
                    const lasr_mesh *m, int n_static, const lasr_xdmf_field *stat,
                    int n_steps, const double *t_days, int n_fields, const lasr_xdmf_field *fields);

/* Time series of ONE grid (particles: on_facets = 0, or facets: 1): a Temporal collection
 * of Uniform grids, each with the shared topology/geometry, a Time and its fields — the
 * layout meshio's TimeSeriesReader and ParaView both read.  Static fields of that grid
 * are repeated in every step (they are references into the HDF5 file, not copies). */
int lasr_xdmf_write_series(lasr_ctx *ctx, const char *xdmf_path, const char *h5_file_name,
                           const lasr_mesh *m, int on_facets, int n_static,
                           const lasr_xdmf_field *stat, int n_steps, const double *t_days,
                           int n_fields, const lasr_xdmf_field *fields);

#endif
