/* study_coupled.c — `lasr study` of a coupled scene: error of the expansion curve against
 * run time (interface.md, "Error against run time").
 *
 * Ladders (one parameter varied at a time, the others at the scene's values):
 *   coupling.max_eigenstrain_increment  4e-4, 1e-4, 2.5e-5           (step-size control)
 *   solver.cvode_rtol                   1e-3, 1e-4, 1e-5             (chemistry accuracy)
 *   mesostructure.d_min_mm              2 d0, 1.5 d0   if study.d_min_ladder: true
 * Reference: the scene at the finest setting of every ladder at once — increment 2.5e-6,
 * rtol 1e-9, the scene's own d_min.  The error of a level is the relative L2 error of
 * eps_vol over the common output times, ‖ε − ε_ref‖₂ / ‖ε_ref‖₂.  A d_min level also
 * changes the random mesostructure, so its error mixes discretisation and sampling.
 * Every level runs in DIR/level_NN/ with series.csv and summary.json (no fields); study.csv
 * has `level, parameter, value, error, wall_s` (level 0 = reference, error 0); study.gp
 * draws error against run time on log-log axes, study.png when gnuplot is installed.
 */
#include "lasr/run.h"

#include "lasr/plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

typedef struct level {
    const char *param;
    double value;
} level;

/* eps_vol column of DIR/series.csv; returns the number of rows (≤ cap), or -1. */
static int read_eps_vol(const char *dir, double *out, int cap)
{
    char path[4400], line[8192];
    snprintf(path, sizeof path, "%s/series.csv", dir);
    FILE *f = fopen(path, "r");
    if (!f || !fgets(line, sizeof line, f)) {
        if (f)
            fclose(f);
        return -1;
    }
    int col = -1, k = 0;
    for (char *tok = strtok(line, ",\n"); tok; tok = strtok(NULL, ",\n"), k++)
        if (strcmp(tok, "eps_vol") == 0)
            col = k;
    int n = 0;
    while (col >= 0 && n < cap && fgets(line, sizeof line, f)) {
        k = 0;
        for (char *tok = strtok(line, ",\n"); tok; tok = strtok(NULL, ",\n"), k++)
            if (k == col)
                out[n++] = strtod(tok, NULL);
    }
    fclose(f);
    return col >= 0 ? n : -1;
}

/* Run the scene with overrides into dir; returns status, wall seconds in *wall. */
static int run_level(lasr_ctx *ctx, const char *yaml, const char *name, int n_set, char **set,
                     const char *dir, double *wall)
{
    lasr_scenario *v = NULL;
    int rc = lasr_scenario_load_string(ctx, yaml, name, n_set, set, &v);
    if (rc)
        return rc;
    mkdir(dir, 0755);
    lasr_summary *sum = NULL;
    lasr_summary_create(&sum);
    lasr_timings t = {0};
    double t0 = lasr_wtime();
    rc = lasr_run_coupled(ctx, v, dir, sum, &t, NULL);
    *wall = lasr_wtime() - t0;
    lasr_summary_str(sum, "status", rc == LASR_OK ? "ok" : "failed");
    lasr_summary_num(sum, "wall_s", *wall);
    lasr_summary_timings(sum, &t);
    char path[4400];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    int wrc = lasr_summary_write(ctx, sum, path);
    lasr_summary_destroy(&sum);
    lasr_scenario_destroy(&v);
    return rc ? rc : wrc;
}

static int write_plot(lasr_ctx *ctx, const char *outdir, const char *title)
{
    char gp[4200];
    snprintf(gp, sizeof gp, "%s/study.gp", outdir);
    FILE *f = fopen(gp, "w");
    if (!f)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %m", gp);
    static const char *params[] = {"coupling.max_eigenstrain_increment", "solver.cvode_rtol",
                                   "mesostructure.d_min_mm"};
    fprintf(f, "# study.gp — error of the expansion curve against run time; `gnuplot study.gp`\n"
               "set terminal pngcairo size 900,600 noenhanced\nset output 'study.png'\n"
               "set datafile separator ','\nset logscale xy\nset grid\nset key top right\n"
               "set title 'lasr study: %s'\nset xlabel 'run time (s)'\n"
               "set ylabel 'relative L2 error of eps_vol'\nplot ", title);
    for (int i = 0; i < 3; i++)
        fprintf(f, "%s'study.csv' using (strcol('parameter') eq '%s' ? column('wall_s') : NaN):"
                   "(column('error') > 0 ? column('error') : NaN) with linespoints title '%s'",
                i ? ", \\\n     " : "", params[i], params[i]);
    fprintf(f, "\n");
    if (fclose(f) != 0)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write", gp);
    if (lasr_plot_have_gnuplot()) {
        char cmd[8600];
        snprintf(cmd, sizeof cmd, "cd '%s' && gnuplot study.gp > /dev/null 2>&1", outdir);
        if (system(cmd) != 0)
            lasr_log(ctx, LASR_LOG_INFO, "gnuplot could not draw %s/study.png", outdir);
    }
    return LASR_OK;
}

int lasr_study_coupled(lasr_ctx *ctx, const lasr_scenario *s, const char *outdir, lasr_summary *sum,
                       lasr_timings *t, lasr_progress *p)
{
    double d0 = lasr_scn_num(s, "mesostructure.d_min_mm");
    level lv[16];
    int n = 0;
    lv[n++] = (level){"reference", 0.0};
    const double inc[] = {4e-4, 1e-4, 2.5e-5}, rtol[] = {1e-3, 1e-4, 1e-5};
    for (int i = 0; i < 3; i++)
        lv[n++] = (level){"coupling.max_eigenstrain_increment", inc[i]};
    for (int i = 0; i < 3; i++)
        lv[n++] = (level){"solver.cvode_rtol", rtol[i]};
    if (lasr_scn_bool(s, "study.d_min_ladder")) {
        double dmax = lasr_scn_num(s, "mesostructure.d_max_mm");
        for (double f = 2.0; f >= 1.5; f -= 0.5)
            if (f * d0 < dmax)
                lv[n++] = (level){"mesostructure.d_min_mm", f * d0};
    }
    char *yaml = lasr_scn_resolved_yaml(s);
    if (!yaml)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    int cap = 100000, n_ref = 0, rc = LASR_OK;
    double *ref = malloc((size_t)cap * sizeof *ref), *cur = malloc((size_t)cap * sizeof *cur);
    char path[4200];
    snprintf(path, sizeof path, "%s/study.csv", outdir);
    FILE *csv = fopen(path, "w");
    if (!ref || !cur || !csv) {
        rc = csv ? lasr_error(ctx, LASR_ERR_NOMEM, "out of memory")
                 : lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %m", path);
        goto done;
    }
    fprintf(csv, "level,parameter,value,error,wall_s\n");
    double t_total = 0.0;
    for (int k = 0; k < n; k++) {
        char s1[128], s2[128], s3[128], s4[64], s5[64], dir[4096];
        char *set[5] = {s1, s2, s3, s4, s5};
        int ns = 0;
        snprintf(s4, sizeof s4, "output.fields=false");
        snprintf(s5, sizeof s5, "output.plot=false");
        if (k == 0) {
            snprintf(s1, sizeof s1, "coupling.max_eigenstrain_increment=2.5e-6");
            snprintf(s2, sizeof s2, "solver.cvode_rtol=1e-9");
            set[2] = s4;
            set[3] = s5;
            ns = 4;
        } else {
            snprintf(s1, sizeof s1, "%s=%.17g", lv[k].param, lv[k].value);
            set[1] = s4;
            set[2] = s5;
            ns = 3;
        }
        snprintf(dir, sizeof dir, "%.4000s/level_%02d", outdir, k);
        double wall = 0.0;
        lasr_log(ctx, LASR_LOG_INFO, "study level %d of %d: %s %s", k, n - 1, lv[k].param,
                 k ? s1 : "(finest settings)");
        rc = run_level(ctx, yaml, lasr_scn_name(s), ns, set, dir, &wall);
        t_total += wall;
        if (rc)
            goto done;
        int m = read_eps_vol(dir, k == 0 ? ref : cur, cap);
        if (m < 0) {
            rc = lasr_error(ctx, LASR_ERR_IO, "%s/series.csv: cannot read eps_vol", dir);
            goto done;
        }
        double err = 0.0;
        if (k == 0) {
            n_ref = m;
        } else {
            double num = 0.0, den = 0.0;
            for (int i = 0; i < m && i < n_ref; i++) {
                num += (cur[i] - ref[i]) * (cur[i] - ref[i]);
                den += ref[i] * ref[i];
            }
            err = den > 0.0 ? sqrt(num / den) : sqrt(num);
        }
        fprintf(csv, "%d,%s,%.10g,%.10g,%.6g\n", k, lv[k].param, k ? lv[k].value : 0.0, err, wall);
        fflush(csv);
        lasr_progress_update(p, (double)(k + 1), (double)n, k + 1);
    }
    lasr_summary_int(sum, "study.levels", n);
    lasr_timings_add(t, "study", t_total);
done:
    if (csv && fclose(csv) != 0 && rc == LASR_OK)
        rc = lasr_error(ctx, LASR_ERR_IO, "%s: cannot write (disk full?)", path);
    if (rc == LASR_OK)
        rc = write_plot(ctx, outdir, lasr_scn_name(s));
    free(ref);
    free(cur);
    free(yaml);
    return rc;
}
