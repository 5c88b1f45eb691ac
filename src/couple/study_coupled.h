/* study_coupled.h — the pieces of `lasr study` of a coupled scene (study_coupled.c): the level
 * table (study_plan.c), the error of a level against the reference (study_error.c) and the
 * plot (study_plot.c). */
#ifndef LASR_STUDY_COUPLED_H
#define LASR_STUDY_COUPLED_H

#include "lasr/context.h"
#include "lasr/scenario.h"

#define LASR_STUDY_MAX_LEVELS 40
#define LASR_STUDY_MAX_SET 8

/* What a row of study.csv is. */
typedef enum {
    LASR_STUDY_REFERENCE, /* every ladder at its reference value (level 0, error 0) */
    LASR_STUDY_DEFAULT,   /* the scene exactly as given */
    LASR_STUDY_LADDER,    /* one parameter at a ladder setting, the others at their references */
    LASR_STUDY_COMBINED,  /* the i-th setting of every ladder at once */
    LASR_STUDY_STATIC     /* the reference settings on the static equilibrium path */
} lasr_study_kind;

typedef struct lasr_study_level {
    lasr_study_kind kind;
    char param[64];   /* study.csv `parameter`: reference, default, combined, a scenario key,
                         solver.equilibrium=static */
    double value;     /* LADDER: the key's value; COMBINED: the ladder step (1 = coarsest); else 0 */
    int n_set;        /* overrides KEY=VALUE of the run (output.fields/plot off included) */
    char set[LASR_STUDY_MAX_SET][96];
} lasr_study_level;

typedef struct lasr_study_plan {
    int n;
    lasr_study_level lv[LASR_STUDY_MAX_LEVELS];
    int n_ladders;    /* single-parameter ladders in the plan */
    int pseudo;       /* the scene's equilibrium path is pseudo-dynamic (auto resolved) */
} lasr_study_plan;

/* The levels of a study of scene s in run order: reference, default, each ladder of the
 * study.* keys (coarsest first), the combined ladder (with at least two ladders), and on a
 * pseudo-dynamic path the static row. */
void lasr_study_plan_build(const lasr_scenario *s, lasr_study_plan *plan);

/* t_days and eps_vol of DIR/series.csv (rows ≤ cap); returns the number of rows, or -1. */
int lasr_study_read_series(const char *dir, double *t, double *eps, int cap);

/* Relative L2 error ‖ε − ε_ref‖₂ / ‖ε_ref‖₂ over the common output times: the leading rows
 * whose times equal the reference's (a run that stopped early has fewer).  *n_common gets
 * their number; NaN when the common rows hold no nonzero reference value although the
 * whole reference does (nothing to compare); the absolute ‖ε − ε_ref‖₂ when the whole
 * reference is zero. */
double lasr_study_error(const double *t, const double *eps, int n, const double *t_ref,
                        const double *eps_ref, int n_ref, int *n_common);

/* DIR/study.gp (and study.png with gnuplot): error against run time, one curve per ladder
 * of the plan, single points for the default and static rows, the reference's run time
 * ref_wall (s) as a vertical line. */
int lasr_study_write_plot(lasr_ctx *ctx, const char *outdir, const char *title,
                          const lasr_study_plan *plan, double ref_wall);

#endif
