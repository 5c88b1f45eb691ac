/* xdmf.h — XDMF 3 index of an HDF5 file so that ParaView and meshio open it.
 * Two grids: "particles" (Polyvertex at /mesh/particles/x) and "facets" (Triangle rows
 * of /mesh/facets/triangles indexing the points /mesh/facets/vertices).  Static fields
 * appear once per grid; per-step fields are found by formatting h5_pattern with the step
 * index (e.g. "/steps/%06d/displacement").  The HDF5 file (h5_file_name, relative to the
 * folder of xdmf_path) must be complete and closed by its writer: dimensions and number
 * types are read from it, fields whose dataset is absent are left out, and its mesh must
 * have m's particle and facet counts. */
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

/* xdmf_path (STEM.xdmf): ParaView's multiblock of both grids (a Spatial collection, or
 * with n_steps > 0 a Temporal collection of Spatial ones).  Beside it STEM_particles.xdmf
 * and STEM_facets.xdmf hold one grid each: a single Uniform grid without steps (what
 * meshio.read opens), the grid's time series with steps (as lasr_xdmf_write_series). */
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
