/* study_coupled.c — `lasr study` of a coupled scene: error of the expansion curve against
 * run time (interface.md, "Error against run time").
 *
 * The levels (study_plan.c): the reference (every ladder at its reference value), the
 * default (the scene as given), single-parameter ladders over the coupling increment, the
 * CVODE tolerance, on a pseudo-dynamic path the pseudo-dynamic tolerance, and optionally
 * d_min, each held with the other ladders' parameters at their references; the combined
 * ladder (all of them refined together); on a pseudo-dynamic path the static row (the
 * reference settings with solver.equilibrium: static).  The error of a row is
 * ‖ε − ε_ref‖₂ / ‖ε_ref‖₂ of eps_vol over the output times it shares with the reference
 * (study_error.c).  A d_min level also changes the random mesostructure, so its error
 * mixes discretisation and sampling.
 * Every level runs in DIR/level_NN/ (NN = level) with series.csv and summary.json (no
 * fields).  A level other than the reference that fails in the numerics (exit code 3, e.g.
 * the static path through heavy cracking) does not stop the study: its row has status
 * `failed` and the error over the output times it reached (t_days the last of them; NaN
 * when it reached none past t = 0).  A failed reference, or any input, I/O, memory or
 * interrupt failure, stops the study with that status.
 * study.csv: `level, parameter, value, error, wall_s, status, t_days, cpu_s` — the first five
 * are the interface.md contract; status ok|failed; t_days the last output time compared;
 * cpu_s the CPU seconds of the level's run (all threads: its cost on a shared machine).
 * summary.json: study.levels (rows), study.failed_levels, study.error_of (eps_vol),
 * study.reference_wall_s / _cpu_s, study.default_error, study.default_wall_s / _cpu_s,
 * study.default_status and, with the static row, study.static_error, study.static_t_days,
 * study.static_status, study.static_wall_s / _cpu_s.
 * study.gp / study.png: study_plot.c.
 */
#include "study_coupled.h"

#include "lasr/run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#define SERIES_CAP 100000

/* CPU seconds of the process (every thread): the cost of a level on a shared machine,
 * where the wall time also counts the other jobs. */
static double cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Run the scene with the level's overrides into dir and write its summary.json; returns
 * the run's status (or the summary write's), wall and CPU seconds in *wall, *cpu. */
static int run_level(lasr_ctx *ctx, const char *yaml, const char *name, const lasr_study_level *l,
                     const char *dir, double *wall, double *cpu)
{
    char *set[LASR_STUDY_MAX_SET];
    for (int i = 0; i < l->n_set; i++)
        set[i] = (char *)l->set[i];
    lasr_scenario *v = NULL;
    int rc = lasr_scenario_load_string(ctx, yaml, name, l->n_set, set, &v);
    if (rc)
        return rc;
    mkdir(dir, 0755);
    lasr_summary *sum = NULL;
    if (lasr_summary_create(&sum) != LASR_OK) {
        lasr_scenario_destroy(&v);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    }
    lasr_timings t = {0};
    double t0 = lasr_wtime(), c0 = cpu_seconds();
    rc = lasr_run_coupled(ctx, v, dir, sum, &t, NULL);
    *wall = lasr_wtime() - t0;
    *cpu = cpu_seconds() - c0;
    lasr_summary_str(sum, "status", rc == LASR_OK ? "ok" : "failed");
    lasr_summary_str(sum, "message", rc == LASR_OK ? "" : ctx->message[0] ? ctx->message : lasr_status_message(rc));
    lasr_summary_num(sum, "wall_s", *wall);
    lasr_summary_num(sum, "cpu_s", *cpu);
    lasr_summary_timings(sum, &t);
    char path[4400];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    int wrc = lasr_summary_write(ctx, sum, path);
    lasr_summary_destroy(&sum);
    lasr_scenario_destroy(&v);
    return rc ? rc : wrc;
}

/* A level's failure the study records and goes on from: the numerics gave up (exit code 3). */
static int recoverable(int rc) { return rc == LASR_RETRY || rc == LASR_ERR_NUMERIC; }

static void summarize(lasr_summary *sum, const lasr_study_level *l, double err, double wall,
                      double cpu, int failed, double t_end)
{
    if (l->kind == LASR_STUDY_REFERENCE) {
        lasr_summary_num(sum, "study.reference_wall_s", wall);
        lasr_summary_num(sum, "study.reference_cpu_s", cpu);
    } else if (l->kind == LASR_STUDY_DEFAULT) {
        lasr_summary_num(sum, "study.default_error", err);
        lasr_summary_num(sum, "study.default_wall_s", wall);
        lasr_summary_num(sum, "study.default_cpu_s", cpu);
        lasr_summary_str(sum, "study.default_status", failed ? "failed" : "ok");
    } else if (l->kind == LASR_STUDY_STATIC) {
        lasr_summary_num(sum, "study.static_error", err);
        lasr_summary_num(sum, "study.static_t_days", t_end);
        lasr_summary_str(sum, "study.static_status", failed ? "failed" : "ok");
        lasr_summary_num(sum, "study.static_wall_s", wall);
        lasr_summary_num(sum, "study.static_cpu_s", cpu);
    }
}

int lasr_study_coupled(lasr_ctx *ctx, const lasr_scenario *s, const char *outdir, lasr_summary *sum,
                       lasr_timings *t, lasr_progress *p)
{
    lasr_study_plan *plan = malloc(sizeof *plan);
    char *yaml = lasr_scn_resolved_yaml(s);
    double *buf = malloc(4 * (size_t)SERIES_CAP * sizeof *buf);
    char path[4200];
    snprintf(path, sizeof path, "%s/study.csv", outdir);
    FILE *csv = NULL;
    int rc = LASR_OK, n_ref = 0, n_failed = 0;
    double ref_wall = 0.0;
    if (!plan || !yaml || !buf) {
        rc = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
        goto done;
    }
    double *t_ref = buf, *e_ref = buf + SERIES_CAP, *t_cur = buf + 2 * SERIES_CAP, *e_cur = buf + 3 * SERIES_CAP;
    lasr_study_plan_build(s, plan);
    csv = fopen(path, "w");
    if (!csv) {
        rc = lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %m", path);
        goto done;
    }
    fprintf(csv, "level,parameter,value,error,wall_s,status,t_days,cpu_s\n");
    double t_total = 0.0;
    for (int k = 0; k < plan->n; k++) {
        const lasr_study_level *l = &plan->lv[k];
        char dir[4096];
        snprintf(dir, sizeof dir, "%.4000s/level_%02d", outdir, k);
        if (l->kind == LASR_STUDY_LADDER)
            lasr_log(ctx, LASR_LOG_INFO, "study level %d of %d: %s = %g", k, plan->n - 1, l->param, l->value);
        else
            lasr_log(ctx, LASR_LOG_INFO, "study level %d of %d: %s", k, plan->n - 1, l->param);
        double wall = 0.0, cpu = 0.0;
        rc = run_level(ctx, yaml, lasr_scn_name(s), l, dir, &wall, &cpu);
        t_total += wall;
        int failed = rc != LASR_OK;
        if (failed && (k == 0 || !recoverable(rc))) {
            if (k == 0)
                lasr_log(ctx, LASR_LOG_INFO, "study: the reference run (%s) failed; no error can be measured", dir);
            goto done;
        }
        if (failed) {
            lasr_log(ctx, LASR_LOG_INFO, "study level %d (%s) failed: %s; its error is over the times it reached",
                     k, l->param, ctx->message[0] ? ctx->message : lasr_status_message(rc));
            lasr_error_clear(ctx);
            rc = LASR_OK;
            n_failed++;
        }
        int m = lasr_study_read_series(dir, k ? t_cur : t_ref, k ? e_cur : e_ref, SERIES_CAP);
        if (m < 0 && !failed) {
            rc = lasr_error(ctx, LASR_ERR_IO, "%s/series.csv: cannot read t_days and eps_vol", dir);
            goto done;
        }
        int n_common = 0;
        double err = 0.0;
        if (k == 0) {
            n_ref = n_common = m;
            ref_wall = wall;
        } else {
            err = m < 0 ? NAN : lasr_study_error(t_cur, e_cur, m, t_ref, e_ref, n_ref, &n_common);
        }
        double t_end = n_common > 0 ? t_ref[n_common - 1] : NAN;
        if (failed && n_common <= 1)
            err = NAN;
        fprintf(csv, "%d,%s,%.10g,%.10g,%.6g,%s,%.10g,%.6g\n", k, l->param, l->value, err, wall,
                failed ? "failed" : "ok", t_end, cpu);
        fflush(csv);
        summarize(sum, l, err, wall, cpu, failed, t_end);
        lasr_progress_update(p, (double)(k + 1), (double)plan->n, k + 1);
    }
    lasr_summary_int(sum, "study.levels", plan->n);
    lasr_summary_int(sum, "study.failed_levels", n_failed);
    lasr_summary_str(sum, "study.error_of", "eps_vol");
    lasr_timings_add(t, "study", t_total);
done:
    if (csv && fclose(csv) != 0 && rc == LASR_OK)
        rc = lasr_error(ctx, LASR_ERR_IO, "%s: cannot write (disk full?)", path);
    if (rc == LASR_OK)
        rc = lasr_study_write_plot(ctx, outdir, lasr_scn_name(s), plan, ref_wall);
    free(buf);
    free(plan);
    free(yaml);
    return rc;
}
