/* couple_output.h — per-step fields of a coupled run in result.h5 and their XDMF time
 * series (result.xdmf: particles; result_facets.xdmf: facets). */
#ifndef LASR_COUPLE_OUTPUT_H
#define LASR_COUPLE_OUTPUT_H

#include "lasr/h5.h"
#include "lasr/mesh.h"
#include "lasr/scenario.h"

typedef struct lasr_couple_output {
    lasr_h5 *h5;
    char dir[4096];
    const lasr_mesh *m;
    int n_steps, cap;
    double *t;          /* [cap] times of the written steps, days */
    double *buf;        /* scratch, 3 × max(n_particles, n_facets) */
} lasr_couple_output;

/* Create dir/result.h5 (as a temporary until finished) with the mesh and provenance. */
int lasr_couple_output_open(lasr_ctx *ctx, lasr_couple_output *o, const char *dir,
                            const lasr_mesh *m, const lasr_scenario *s);
/* Fields of one output time.  q [6 n_particles]; alpha, water [n_particles] (0 at boundary
 * nodes); eps0, sig_N, sig_M, sig_L [n_facets]; crack_opening [n_facets] or NULL when the
 * law cannot crack (then the field is left out of every step). */
int lasr_couple_output_step(lasr_ctx *ctx, lasr_couple_output *o, double t_days, const double *q,
                            const double *alpha, const double *water, const double *eps0,
                            const double *sig_N, const double *sig_M, const double *sig_L,
                            const double *crack_opening);
/* Write the series (n_rows × n_cols, column names; cracked_facet_fraction only if
 * with_crack) under /series, close result.h5 and write
 * result.xdmf / result_facets.xdmf for the steps written so far.  Called on success and
 * on numerical failure alike, so that what was computed stays readable. */
int lasr_couple_output_close(lasr_ctx *ctx, lasr_couple_output *o, int n_rows, int n_cols,
                             const char *const *cols, const double *rows, int with_crack);
/* Error path without a usable state: drop the temporary file. */
void lasr_couple_output_abort(lasr_couple_output *o);

#endif
