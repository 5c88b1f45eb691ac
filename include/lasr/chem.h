/* chem.h — the chemistry module: environment histories and the CVODE integrator of
 * the per-aggregate ASR state (asr.md §2–3, §8).
 *
 * The environment turns the scenario's temperature and humidity histories into
 * (T in K, h) at any time, and lists the breakpoints of table histories, where the
 * right-hand side has a kink: the integrator stops exactly there (CVodeSetStopTime) and
 * restarts its BDF history.  The integrator holds one CVODE instance over all
 * aggregates (BDF + Newton, analytic block-diagonal Jacobian, constraints y ≥ 0, vector
 * absolute tolerance from the model) and returns the state at every requested output time,
 * by an exact stop or (cfg.output_interp) by interpolation.
 * Chemistry knows nothing of mechanics: the coupling reads ΔD through lasr_chem_observe.
 */
#ifndef LASR_CHEM_H
#define LASR_CHEM_H

#include <stdint.h>
#include "lasr/asr_model.h"
#include "lasr/context.h"
#include "lasr/schema.h"

/* ---- environment ----------------------------------------------------------------- */

typedef struct lasr_env lasr_env;

/* T: temperature history in °C (T_offset_K = 273.15) or in K (T_offset_K = 0);
 * h: relative humidity history.  The histories are copied (table arrays included). */
int lasr_env_create(lasr_ctx *ctx, const lasr_history *T, double T_offset_K,
                    const lasr_history *h, lasr_env **out);
void lasr_env_destroy(lasr_env **env);
void lasr_env_at(const lasr_env *env, double t_days, lasr_asr_env *out);
/* The first breakpoint strictly after t (days), or INFINITY. */
double lasr_env_next_break(const lasr_env *env, double t_days);

/* ---- the scene's kinetics model (src/chem/keys_chem.c) ------------------------------ */

/* The parameters of `model` from the scenario's keys, checked (a failed check is
 * LASR_ERR_INPUT naming the key).  *out (malloc'd, the caller frees) may be NULL to check
 * only.  The model itself is lasr_asr_model_find(lasr_scn_str(s, "asr.model")). */
int lasr_asr_scene_params(lasr_ctx *ctx, const struct lasr_scenario *s, const lasr_asr_ops *model,
                          void **out);

/* ---- integrator ------------------------------------------------------------------ */

typedef enum {
    LASR_CHEM_JAC_BLOCK = 0, /* exact b×b block inverse in a custom SUNLinearSolver */
    LASR_CHEM_JAC_KLU = 1    /* SUNSparseMatrix (CSC, fixed pattern) + SUNLinSol_KLU (AMD) */
} lasr_chem_jacobian;

typedef struct lasr_chem_config {
    const lasr_asr_ops *ops;
    const void *par;          /* the model's parameters (borrowed) */
    double rtol;              /* CVODE relative tolerance */
    double atol;              /* absolute tolerance on the normalised states */
    double max_step_days;     /* CVodeSetMaxStep; <= 0: no limit */
    lasr_chem_jacobian jacobian;
    int norm_max;             /* 1: weighted max norm (every aggregate to its tolerance);
                                 0: CVODE's WRMS norm over all states */
    int64_t max_steps;        /* CVodeSetMaxNumSteps per output interval; <= 0: 100000 */
    int output_interp;        /* 1: output times by interpolation (CVODE steps past them and
                                 interpolates its Nordsieck history; breakpoints still stop
                                 exactly); 0: CVODE stops exactly at every output time */
    int threads;              /* threads of the vector, RHS and block kernels; <= 1: serial.
                                 Results are bitwise the same for every thread count. */
} lasr_chem_config;

typedef struct lasr_chem_stats {
    long nst, nfe, nni, ncfn, netf, nsetups, njev, nreinit;
} lasr_chem_stats;

typedef struct lasr_chem lasr_chem;

/* n aggregates of diameters D (mm, copied).  env is borrowed. */
int lasr_chem_create(lasr_ctx *ctx, const lasr_chem_config *cfg, const lasr_env *env, int64_t n,
                     const double *D, lasr_chem **out);
void lasr_chem_destroy(lasr_chem **c);
/* Advance to t_out (days, > current time), stopping at breakpoints on the way; on return
 * the state is the solution at t_out (exact stop, or CVODE's interpolant when
 * cfg.output_interp is set: CVODE's own step may then lie past t_out).
 * A CVODE failure returns LASR_ERR_NUMERIC with the flag name and the time; the state
 * then holds the last successful time. */
int lasr_chem_advance(lasr_ctx *ctx, lasr_chem *c, double t_out);
double lasr_chem_time(const lasr_chem *c);
int64_t lasr_chem_n(const lasr_chem *c);
int lasr_chem_n_state(const lasr_chem *c);
/* The state array (n × n_state, aggregate after aggregate). */
const double *lasr_chem_state(const lasr_chem *c);
/* Per-aggregate reaction degree, imbibed water (kg) and ΔD (mm) at the current time;
 * any output may be NULL. */
void lasr_chem_observe(const lasr_chem *c, double *alpha, double *M_kg, double *dD_mm);
/* The same plus the gel mass (kg); outputs the model does not compute are 0. */
void lasr_chem_observe_all(const lasr_chem *c, double *alpha, double *M_kg, double *dD_mm,
                           double *gel_kg);
/* Statistics accumulated over all restarts. */
void lasr_chem_get_stats(const lasr_chem *c, lasr_chem_stats *st);
/* Restart BDF (order 1, CVodeReInit) from the current state and time.  Used at
 * environment kinks and at checkpoints: a run that restarts at the same times from a
 * saved state then takes exactly the same steps as one that never stopped. */
int lasr_chem_reinit(lasr_ctx *ctx, lasr_chem *c);
/* Replace time (days), state (n × n_state) and accumulated statistics, then ReInit:
 * continuing a run from a checkpoint.  Non-finite values are LASR_ERR_INPUT. */
int lasr_chem_set_state(lasr_ctx *ctx, lasr_chem *c, double t_days, const double *state,
                        const lasr_chem_stats *st);

#endif
