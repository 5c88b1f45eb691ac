/* coupled_checkpoint.c — checkpoints of a coupled run (checkpoint.h, coupled_impl.h).
 *
 * Written: the state at a synchronisation point of the loop, which determines everything
 * after it (DOFs, eigenstrains, facet history, pseudo-dynamic state, CVODE state and
 * counters, step size, output counters, series rows), into DIR/checkpoint.h5.  Read back:
 * the check that a checkpoint belongs to the scene regenerated from its scenario (same
 * mesh, sizes and series columns), then its state into the freshly set-up run
 * (lasr_run_coupled_restart).
 */
#include "coupled_impl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Everything a restart needs, into DIR/checkpoint.h5 (checkpoint.h). */
int lasr_coupled_write_checkpoint(lasr_ctx *ctx, const coupled *c, const lasr_scenario *s, const loop_state *ls,
                                  const lasr_couple_output *out, const char *outdir, int final)
{
    const lasr_mesh *m = c->mesh;
    int n_hist = lasr_newton_n_hist(c->nt);
    int nb = lasr_chem_n_state(c->chem);
    lasr_checkpoint *cp = NULL;
    int rc = lasr_checkpoint_alloc(ctx, m->n_particles, m->n_facets, n_hist, c->sc.n, nb, c->n_rows, N_COLS,
                                   out->n_steps, &cp);
    if (rc)
        return rc;
    cp->final = final;
    cp->t_days = ls->time;
    cp->scenario_yaml = lasr_scn_resolved_yaml(s);
    cp->scenario_name = strdup(lasr_scn_name(s));
    int bad = !cp->scenario_yaml || !cp->scenario_name;
    for (int k = 0; k < N_COLS; k++)
        bad |= !(cp->col_names[k] = strdup(lasr_coupled_cols[k]));
    if (bad) {
        lasr_checkpoint_destroy(&cp);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    }
    cp->mesh_hash = lasr_checkpoint_mesh_hash(m);
    memcpy(cp->q, c->q_last, (size_t)lasr_mech_ndof(c->me) * sizeof(double));
    if (n_hist > 0)
        memcpy(cp->history, lasr_newton_history(c->nt), (size_t)n_hist * (size_t)m->n_facets * sizeof(double));
    memcpy(cp->eps0, c->eps0_last, (size_t)m->n_facets * sizeof(double));
    memcpy(cp->eps_ref, c->eps_ref, sizeof c->eps_ref);
    cp->newton_stats = *lasr_newton_get_stats(c->nt);
    if (lasr_newton_velocity(c->nt)) {
        cp->dynamic = 1;
        memcpy(cp->velocity, lasr_newton_velocity(c->nt), (size_t)lasr_mech_ndof(c->me) * sizeof(double));
        memcpy(cp->momentum, lasr_newton_momentum(c->nt), (size_t)lasr_mech_ndof(c->me) * sizeof(double));
        cp->slowest_mode = lasr_newton_slowest_mode(c->nt);
    }
    memcpy(cp->chem_state, lasr_chem_state(c->chem), (size_t)c->sc.n * (size_t)nb * sizeof(double));
    lasr_chem_get_stats(c->chem, &cp->chem_stats);
    cp->dt_days = ls->dt;
    cp->steps = c->steps;
    cp->substeps = c->substeps;
    cp->k_out = ls->k_out;
    cp->n_out = ls->n_out;
    memcpy(cp->rows, c->rows, (size_t)c->n_rows * N_COLS * sizeof(double));
    memcpy(cp->field_t, out->t, (size_t)out->n_steps * sizeof(double));
    char path[4200];
    snprintf(path, sizeof path, "%s/checkpoint.h5", outdir);
    rc = lasr_checkpoint_write(ctx, path, cp);
    lasr_checkpoint_destroy(&cp);
    return rc;
}

/* Does the checkpoint belong to this freshly set-up scene?  The mesh, regenerated from
 * the saved scenario, must be the one of the checkpoint (same build, same input). */
int lasr_coupled_check_fit(lasr_ctx *ctx, const coupled *c, const lasr_checkpoint *cp)
{
    const lasr_mesh *m = c->mesh;
    if (cp->n_particles != m->n_particles || cp->n_facets != m->n_facets ||
        cp->mesh_hash != lasr_checkpoint_mesh_hash(m))
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "the checkpoint's mesh (%lld particles, %lld facets) is not the one regenerated from "
                          "its scenario (%lld particles, %lld facets%s): another build or mesostructure input?",
                          (long long)cp->n_particles, (long long)cp->n_facets, (long long)m->n_particles,
                          (long long)m->n_facets,
                          cp->n_particles == m->n_particles && cp->n_facets == m->n_facets ? ", other positions"
                                                                                          : "");
    if (cp->n_aggregates != c->sc.n || cp->n_chem_state != lasr_chem_n_state(c->chem) ||
        cp->n_hist != lasr_newton_n_hist(c->nt) || cp->n_cols != N_COLS || cp->n_rows < 1 ||
        cp->n_field_steps < 1 || !(cp->dt_days > 0) || cp->k_out < 1)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "the checkpoint does not fit this scene (%lld aggregates × %d states, %d history "
                          "values per facet, %d series columns; the scene has %lld × %d, %d, %d)",
                          (long long)cp->n_aggregates, cp->n_chem_state, cp->n_hist, cp->n_cols, (long long)c->sc.n,
                          lasr_chem_n_state(c->chem), lasr_newton_n_hist(c->nt), N_COLS);
    for (int k = 0; k < N_COLS; k++)
        if (strcmp(cp->col_names[k], lasr_coupled_cols[k]) != 0)
            return lasr_error(ctx, LASR_ERR_INPUT, "the checkpoint's series column %d is %s, expected %s", k,
                              cp->col_names[k], lasr_coupled_cols[k]);
    return LASR_OK;
}

/* The state of a checkpoint (lasr_coupled_check_fit passed) into the run; series.csv is
 * rewritten up to it. */
int lasr_coupled_restore(lasr_ctx *ctx, coupled *c, const lasr_checkpoint *cp, lasr_csv *csv, loop_state *ls)
{
    const lasr_mesh *m = c->mesh;
    int64_t ndof = lasr_mech_ndof(c->me);
    memcpy(c->q, cp->q, (size_t)ndof * sizeof(double));
    memcpy(c->q_last, cp->q, (size_t)ndof * sizeof(double));
    memcpy(c->eps0, cp->eps0, (size_t)m->n_facets * sizeof(double));
    memcpy(c->eps0_last, cp->eps0, (size_t)m->n_facets * sizeof(double));
    memcpy(c->eps_ref, cp->eps_ref, sizeof c->eps_ref);
    if (cp->n_hist > 0)
        lasr_newton_set_history(c->nt, cp->history);
    lasr_newton_set_stats(c->nt, &cp->newton_stats);
    /* the pseudo-dynamic ramp starts from the saved eigenstrain; a checkpoint of the static
     * path (or of an earlier build) restarts the pseudo-dynamics at rest */
    lasr_newton_set_committed_eigenstrain(c->nt, cp->eps0);
    if (cp->dynamic)
        lasr_newton_set_dynamic_state(c->nt, cp->velocity, cp->momentum, cp->slowest_mode);
    else
        lasr_newton_set_dynamic_state(c->nt, NULL, NULL, 1.0);
    int rc = lasr_chem_set_state(ctx, c->chem, cp->t_days, cp->chem_state, &cp->chem_stats);
    if (rc)
        return rc;
    if ((rc = lasr_coupled_grow_rows(ctx, c, cp->n_rows)))
        return rc;
    memcpy(c->rows, cp->rows, (size_t)cp->n_rows * N_COLS * sizeof(double));
    c->n_rows = cp->n_rows;
    for (int r = 0; r < c->n_rows && rc == LASR_OK; r++)
        rc = lasr_coupled_csv_row(ctx, c, csv, c->rows + (size_t)r * N_COLS);
    c->steps = cp->steps;
    c->substeps = cp->substeps;
    ls->time = cp->t_days;
    ls->dt = cp->dt_days;
    ls->k_out = cp->k_out;
    ls->n_out = cp->n_out;
    return rc;
}
