/* checkpoint.h — the state of a coupled run at the end of a coupling step, in
 * DIR/checkpoint.h5 (issue 8): enough to continue the run bit-identically
 * (`lasr run --restart DIR`) or to start another computation from it (issue 6: a
 * mechanical test on the expanded specimen of a finished ASR run reads the final one).
 *
 * What is not saved is rebuilt: the mesh is regenerated from the saved scenario (its seed
 * is the only random state; the coupled loop draws no random numbers) and checked against
 * mesh_hash; CVODE's and the Newton driver's internal histories are restarted at the
 * checkpoint by the run itself as well (run_coupled.c), so they need no saving.
 *
 * Written to "<path>.tmp", fsync'ed, then renamed over <path>: a kill or a failed write
 * at any moment leaves the previous checkpoint intact.  Layout (every dataset has a
 * "units" attribute; scalars are attributes of the root group): see src/io/checkpoint.c.
 *
 * Array layouts:
 *   q        [6 n_particles]  DOFs of the last converged equilibrium, particle after
 *                             particle: u_x, u_y, u_z (mm), θ_x, θ_y, θ_z (rad) (mech.h)
 *   history  [n_hist n_facets] committed facet-law history, component c of facet f at
 *                             history[c n_facets + f] (the stride-n_facets layout of
 *                             facet_law.h); NULL when the law keeps none (elastic)
 *   eps0     [n_facets]       normal eigenstrain of that equilibrium (gel + imposed)
 *   velocity, momentum [6 n_particles] the pseudo-dynamic driver's committed velocity
 *                             (displacement per pseudo step) and momentum P v, same layout as q
 *                             (only when dynamic = 1; zero otherwise)
 *   chem_state [n_aggregates n_chem_state] CVODE state, aggregate after aggregate (chem.h)
 *   rows     [n_rows n_cols]  the series rows so far (the columns of series.csv with the
 *                             cracked_facet_fraction column always present, 0 for the
 *                             elastic law; col_names gives them)
 */
#ifndef LASR_CHECKPOINT_H
#define LASR_CHECKPOINT_H

#include <stdint.h>
#include "lasr/chem.h"
#include "lasr/context.h"
#include "lasr/mech.h"
#include "lasr/mesh.h"
#include "lasr/run.h"

#define LASR_CHECKPOINT_VERSION 1

typedef struct lasr_checkpoint {
    int version;              /* LASR_CHECKPOINT_VERSION of the writer */
    int final;                /* 1: written at the end of a finished run (t_days = time.end_days) */
    double t_days;            /* time of the state */
    char *scenario_yaml;      /* resolved scenario (lasr_scn_resolved_yaml) */
    char *scenario_name;      /* its name (lasr_scn_name) */
    /* mesh identity: a restart regenerates the mesh and refuses another one */
    int64_t n_particles, n_facets;
    uint64_t mesh_hash;       /* lasr_checkpoint_mesh_hash */
    /* mechanics */
    int n_hist;               /* history components per facet (0: elastic law) */
    double *q, *history, *eps0;
    double eps_ref[3];        /* specimen strain of the loaded state at t = 0 (axial, lateral, vol) */
    lasr_newton_stats newton_stats;
    /* pseudo-dynamic equilibrium (solver.equilibrium other than static; else dynamic = 0):
     * the committed velocity and momentum [6 n_particles] and the slowest-mode estimate */
    int dynamic;
    double *velocity, *momentum;
    double slowest_mode;
    /* chemistry */
    int64_t n_aggregates;
    int n_chem_state;
    double *chem_state;
    lasr_chem_stats chem_stats;
    /* step control and outputs */
    double dt_days;           /* the next coupling step before clipping to output times */
    int64_t steps, substeps;  /* coupling steps and equilibria so far */
    int64_t k_out, n_out;     /* index of the next output time; output times written */
    int n_rows, n_cols;
    double *rows;
    char **col_names;         /* [n_cols] */
    int n_field_steps;        /* /steps/NNNNNN groups written to result.h5 */
    double *field_t;          /* [n_field_steps] their times, days */
} lasr_checkpoint;

/* Allocate an empty checkpoint with the arrays sized for the given counts (zeroed;
 * history only if n_hist > 0; rows for n_rows × n_cols; field_t for n_field_steps). */
int lasr_checkpoint_alloc(lasr_ctx *ctx, int64_t n_particles, int64_t n_facets, int n_hist,
                          int64_t n_aggregates, int n_chem_state, int n_rows, int n_cols,
                          int n_field_steps, lasr_checkpoint **out);
/* Write `cp` to path (via path.tmp, fsync, rename).  LASR_ERR_IO on failure, the previous
 * file at path then untouched. */
int lasr_checkpoint_write(lasr_ctx *ctx, const char *path, const lasr_checkpoint *cp);
/* Read a checkpoint file.  LASR_ERR_IO if it cannot be read, LASR_ERR_INPUT if it is not
 * a lasr checkpoint of this version or its arrays are inconsistent. */
int lasr_checkpoint_read(lasr_ctx *ctx, const char *path, lasr_checkpoint **out);
/* NULL-safe; sets *cp to NULL. */
void lasr_checkpoint_destroy(lasr_checkpoint **cp);
/* FNV-1a 64-bit hash of the mesh's particle positions and diameters, surface flags and
 * facet node pairs: a regenerated mesh must give the same value. */
uint64_t lasr_checkpoint_mesh_hash(const lasr_mesh *m);

/* Continue a coupled run (src/couple/run_coupled.c) in outdir from `cp`, whose scenario
 * `s` was loaded from cp->scenario_yaml: the mesh is regenerated and checked
 * (LASR_ERR_INPUT if it differs), series.csv is rewritten up to the checkpoint and
 * appended, result.h5 continues from the checkpoint's steps.  Same outputs and return
 * as lasr_run_coupled. */
int lasr_run_coupled_restart(lasr_ctx *ctx, const lasr_scenario *s, const char *outdir,
                             const lasr_checkpoint *cp, lasr_summary *sum, lasr_timings *t,
                             lasr_progress *p);

#endif
