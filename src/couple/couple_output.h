/* couple_output.h — per-step fields of a coupled run in result.h5 and their XDMF time
 * series (result.xdmf: particles; result_facets.xdmf: facets), kept valid on disk at
 * every checkpoint (issue 8). */
#ifndef LASR_COUPLE_OUTPUT_H
#define LASR_COUPLE_OUTPUT_H

#include <stdint.h>
#include "lasr/mesh.h"
#include "lasr/scenario.h"

typedef struct lasr_couple_output {
    struct lasr_h5 *live; /* the live file result.h5.tmp, NULL when closed */
    char dir[4096];
    const lasr_mesh *m;
    int n_steps, cap;
    double *t;          /* [cap] times of the written steps, days */
    double *buf;        /* scratch, 3 × max(n_particles, n_facets) */
} lasr_couple_output;

/* Publish dir/result.h5 holding the mesh and provenance, and open the live copy
 * dir/result.h5.tmp that the steps go to. */
int lasr_couple_output_open(lasr_ctx *ctx, lasr_couple_output *o, const char *dir,
                            const lasr_mesh *m, const lasr_scenario *s);
/* Continue a run from a checkpoint: the live copy is made from dir/result.h5 (published
 * at or after the checkpoint), keeping its first n_steps steps (times t_days) and
 * dropping later ones and the series.  LASR_ERR_INPUT if result.h5 has fewer steps. */
int lasr_couple_output_resume(lasr_ctx *ctx, lasr_couple_output *o, const char *dir,
                              const lasr_mesh *m, int n_steps, const double *t_days);
/* Fields of one output time.  q [6 n_particles]; alpha, water [n_particles] (0 at boundary
 * nodes); eps0, sig_N, sig_M, sig_L [n_facets]; crack_opening [n_facets] or NULL when the
 * law cannot crack (then the field is left out of every step). */
int lasr_couple_output_step(lasr_ctx *ctx, lasr_couple_output *o, double t_days, const double *q,
                            const double *alpha, const double *water, const double *eps0,
                            const double *sig_N, const double *sig_M, const double *sig_L,
                            const double *crack_opening);
/* Write the series so far under /series (as lasr_couple_output_close) and replace dir/result.h5 by a complete copy of
 * the live file (via result.h5.pub, fsync, rename), and the XDMF files for the steps so
 * far.  The live file stays open.  Used at checkpoints. */
int lasr_couple_output_publish(lasr_ctx *ctx, lasr_couple_output *o, int n_rows, int n_cols,
                               const char *const *cols, const unsigned char *show, const double *rows,
                               int with_crack);
/* Write the series (n_rows × n_cols, column names; the columns c with show[c], every one
 * when show is NULL) under /series, close the live file and rename it to result.h5, and write
 * result.xdmf / result_facets.xdmf for the steps written so far.  Called on success and
 * on numerical failure alike, so that what was computed stays readable.  The step times
 * (n_steps, t) stay for a final checkpoint; lasr_couple_output_abort frees them. */
int lasr_couple_output_close(lasr_ctx *ctx, lasr_couple_output *o, int n_rows, int n_cols,
                             const char *const *cols, const unsigned char *show, const double *rows,
                             int with_crack);
/* Drop the live file if still open (error path: result.h5 stays as last published) and
 * free everything.  NULL-safe members; also the last call after close. */
void lasr_couple_output_abort(lasr_couple_output *o);

#endif
