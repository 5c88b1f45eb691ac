/* study_chem.c — `lasr study` of a chemistry-only scene: error against run time.
 *
 * The scene (same aggregates, same environment) is integrated at a ladder of CVODE
 * relative tolerances 1e-3 … 1e-8 (the absolute tolerance follows as
 * solver.cvode_atol_ratio × rtol) and once at the reference rtol 1e-11.  The error of a
 * level is the relative L2 error over the output times of the expansion estimate
 * eps_free_est against the reference, or of the reaction degree when the reference
 * expansion is identically zero (e.g. alkali at or below the threshold).  No closed form
 * exists for the whole scene (the imbibition is driven by α(s(t)) of every size), so
 * the tight-tolerance run is the reference; the closed forms are checked in
 * tests/verify/test_chem_*.c.  Writes study.csv (level, parameter, value, error, wall_s;
 * level 0 is the reference, error 0), study.gp and, when gnuplot is on PATH, study.png.
 */
#include "run_chem.h"

#include "lasr/plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double ladder[] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
#define N_LADDER ((int)(sizeof ladder / sizeof ladder[0]))
#define RTOL_REF 1e-11

static double rel_l2(const double *rows, const double *ref, int64_t n, int col)
{
    double num = 0.0, den = 0.0;
    for (int64_t k = 0; k < n; k++) {
        double d = rows[k * LASR_CHEM_N_COLS + col] - ref[k * LASR_CHEM_N_COLS + col];
        num += d * d;
        den += ref[k * LASR_CHEM_N_COLS + col] * ref[k * LASR_CHEM_N_COLS + col];
    }
    return den > 0.0 ? sqrt(num / den) : sqrt(num);
}

static int write_plot(lasr_ctx *ctx, const char *outdir)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/study.gp", outdir);
    FILE *f = fopen(path, "w");
    if (!f)
        return lasr_error(ctx, LASR_ERR_IO, "cannot write %s", path);
    fprintf(f, "# Error against run time of the chemistry (lasr study); run: gnuplot study.gp\n"
               "set terminal pngcairo size 800,600\n"
               "set output 'study.png'\n"
               "set datafile separator ','\n"
               "set logscale xy\n"
               "set xlabel 'wall time (s)'\n"
               "set ylabel 'relative L2 error against rtol = 1e-11'\n"
               "set grid\n"
               "set key off\n"
               "plot 'study.csv' every ::2 using 5:4 with linespoints pt 7, \\\n"
               "     '' every ::2 using 5:4:(sprintf('%%.0e', $3)) with labels offset 0,1\n");
    if (fclose(f) != 0)
        return lasr_error(ctx, LASR_ERR_IO, "cannot write %s", path);
    if (lasr_plot_have_gnuplot()) {
        char cmd[4200];
        snprintf(cmd, sizeof cmd, "cd '%s' && gnuplot study.gp 2>/dev/null", outdir);
        if (system(cmd) != 0)
            lasr_log(ctx, LASR_LOG_INFO, "gnuplot failed; study.gp is there to retry");
    }
    return LASR_OK;
}

int lasr_study_chemistry(lasr_ctx *ctx, const lasr_scenario *s, const char *outdir,
                         lasr_summary *sum, lasr_timings *t, lasr_progress *p)
{
    lasr_chem_scene sc;
    int rc = lasr_chem_scene_setup(ctx, s, t, &sc);
    if (rc)
        return rc;
    lasr_summary_int(sum, "n_aggregates", sc.n);
    int64_t n_rows = lasr_chem_scene_n_rows(&sc), n_done = 0;
    size_t sz = (size_t)(n_rows * LASR_CHEM_N_COLS) * sizeof(double);
    double *ref = malloc(sz), *rows = malloc(sz);
    FILE *f = NULL;
    char path[4096];
    if (!ref || !rows) {
        rc = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for the study series");
        goto done;
    }
    double t0 = lasr_wtime();
    lasr_chem_stats st;
    double atol_ratio = sc.cfg.atol / sc.cfg.rtol;
    sc.cfg.rtol = RTOL_REF;
    sc.cfg.atol = RTOL_REF * atol_ratio;
    double w0 = lasr_wtime();
    rc = lasr_chem_scene_integrate(ctx, &sc, NULL, p, ref, &n_done, &st);
    double wall_ref = lasr_wtime() - w0;
    if (rc)
        goto done;
    double ref_eps = 0.0;
    for (int64_t k = 0; k < n_rows; k++)
        ref_eps = fmax(ref_eps, fabs(ref[k * LASR_CHEM_N_COLS + LASR_CHEM_COL_EPS]));
    int col = ref_eps > 0.0 ? LASR_CHEM_COL_EPS : LASR_CHEM_COL_ALPHA;

    snprintf(path, sizeof path, "%s/study.csv", outdir);
    f = fopen(path, "w");
    if (!f) {
        rc = lasr_error(ctx, LASR_ERR_IO, "cannot write %s", path);
        goto done;
    }
    fprintf(f, "level,parameter,value,error,wall_s\n");
    fprintf(f, "0,solver.cvode_rtol,%.3g,0,%.6g\n", RTOL_REF, wall_ref);
    fflush(f);
    for (int l = 0; l < N_LADDER; l++) {
        sc.cfg.rtol = ladder[l];
        sc.cfg.atol = ladder[l] * atol_ratio;
        w0 = lasr_wtime();
        rc = lasr_chem_scene_integrate(ctx, &sc, NULL, p, rows, &n_done, &st);
        double wall = lasr_wtime() - w0;
        if (rc)
            goto done;
        double err = rel_l2(rows, ref, n_rows, col);
        fprintf(f, "%d,solver.cvode_rtol,%.3g,%.6g,%.6g\n", l + 1, ladder[l], err, wall);
        fflush(f);
        char key[64];
        snprintf(key, sizeof key, "study.error_rtol_%.0e", ladder[l]);
        lasr_summary_num(sum, key, err);
    }
    lasr_timings_add(t, "chemistry", lasr_wtime() - t0);
    lasr_summary_str(sum, "study.parameter", "solver.cvode_rtol");
    lasr_summary_str(sum, "study.error_of", col == LASR_CHEM_COL_EPS ? "eps_free_est" : "reaction_degree");
    lasr_summary_num(sum, "final.t_days", ref[(n_rows - 1) * LASR_CHEM_N_COLS + LASR_CHEM_COL_T]);
    lasr_summary_num(sum, "final.reaction_degree",
                     ref[(n_rows - 1) * LASR_CHEM_N_COLS + LASR_CHEM_COL_ALPHA]);
    if (fclose(f) != 0) {
        f = NULL;
        rc = lasr_error(ctx, LASR_ERR_IO, "cannot write %s", path);
        goto done;
    }
    f = NULL;
    rc = write_plot(ctx, outdir);
done:
    if (f)
        fclose(f);
    free(ref);
    free(rows);
    lasr_chem_scene_free(&sc);
    return rc;
}
