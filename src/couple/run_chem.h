/* run_chem.h — a chemistry-only scene, shared by `lasr run` (run_chem.c) and
 * `lasr study` (study_chem.c): the scenario translated into the model parameters, the
 * environment, the sampled aggregate sizes and the integration of the output series. */
#ifndef LASR_RUN_CHEM_H
#define LASR_RUN_CHEM_H

#include "lasr/chem.h"
#include "lasr/csv.h"
#include "lasr/run.h"

typedef struct lasr_chem_scene {
    const lasr_asr_ops *model; /* asr.model from the models registry */
    void *par;                 /* its parameters (owned) */
    lasr_env *env;
    lasr_chem_config cfg;
    int64_t n;
    double *D;            /* aggregate diameters, mm */
    double volume_mm3;    /* specimen volume */
    double v_a0;          /* simulated aggregate volume fraction */
    double t_end, dt_out; /* days */
} lasr_chem_scene;

/* Columns of a chemistry series row (series.csv without wall_s); water and gel are shown
 * only for a model that computes them (lasr_chem_scene_shows). */
enum {
    LASR_CHEM_COL_T, LASR_CHEM_COL_TC, LASR_CHEM_COL_RH, LASR_CHEM_COL_ALPHA,
    LASR_CHEM_COL_WATER, LASR_CHEM_COL_GEL, LASR_CHEM_COL_DD, LASR_CHEM_COL_EPS,
    LASR_CHEM_N_COLS
};

int lasr_chem_scene_setup(lasr_ctx *ctx, const lasr_scenario *s, lasr_timings *t,
                          lasr_chem_scene *sc);
void lasr_chem_scene_free(lasr_chem_scene *sc);
/* Number of output rows (t = 0, every dt_out, and t_end). */
int64_t lasr_chem_scene_n_rows(const lasr_chem_scene *sc);
/* 1 if series.csv carries column k (LASR_CHEM_COL_*, or LASR_CHEM_N_COLS for wall_s). */
int lasr_chem_scene_shows(const lasr_chem_scene *sc, int k);
/* Integrate with sc->cfg.  rows (n_rows × LASR_CHEM_N_COLS, may be NULL) receives the
 * series; csv (may be NULL) gets each row plus wall_s as it is computed; stats and
 * the number of rows completed are returned even on failure. */
int lasr_chem_scene_integrate(lasr_ctx *ctx, const lasr_chem_scene *sc, lasr_csv *csv,
                              lasr_progress *p, double *rows, int64_t *n_done,
                              lasr_chem_stats *st);

#endif
