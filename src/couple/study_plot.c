/* study_plot.c — study.gp of a coupled study (study_coupled.h): the error of each row of
 * study.csv against its run time on log-log axes.  One curve (lines and points, in ladder
 * order) per parameter that has ladder rows in the plan, one for the combined ladder when
 * the plan has it, and single labelled points for the default row and the static row; a
 * ladder without rows gets no curve and no legend entry.  The reference (error 0) is a
 * dashed vertical line at its run time; rows without an error (NaN) fall off the log axis.
 * study.png is drawn when gnuplot is on PATH.
 */
#include "study_coupled.h"

#include "lasr/plot.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The plan's curve parameters: distinct `param` of LADDER and COMBINED rows, in order. */
static int curves(const lasr_study_plan *plan, const char *out[LASR_STUDY_MAX_LEVELS])
{
    int n = 0;
    for (int k = 0; k < plan->n; k++) {
        const lasr_study_level *l = &plan->lv[k];
        if (l->kind != LASR_STUDY_LADDER && l->kind != LASR_STUDY_COMBINED)
            continue;
        int seen = 0;
        for (int j = 0; j < n; j++)
            seen |= strcmp(out[j], l->param) == 0;
        if (!seen)
            out[n++] = l->param;
    }
    return n;
}

static void point(FILE *f, const char *param, const char *title, int pt, const char *sep)
{
    fprintf(f, "%s'study.csv' using (strcol('parameter') eq '%s' ? column('wall_s') : NaN):"
               "(column('error') > 0 ? column('error') : NaN) with points pt %d ps 2 title '%s'",
            sep, param, pt, title);
}

int lasr_study_write_plot(lasr_ctx *ctx, const char *outdir, const char *title, const lasr_study_plan *plan,
                          double ref_wall)
{
    char gp[4200];
    snprintf(gp, sizeof gp, "%s/study.gp", outdir);
    FILE *f = fopen(gp, "w");
    if (!f)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %m", gp);
    fprintf(f, "# study.gp — error of the expansion curve against run time; `gnuplot study.gp`\n"
               "set terminal pngcairo size 900,600 noenhanced\nset output 'study.png'\n"
               "set datafile separator ','\nset datafile missing 'nan'\nset logscale xy\nset format y '%%.0e'\nset grid\n"
               "set key top right\nset title 'lasr study: %s'\nset xlabel 'run time (s)'\n"
               "set ylabel 'relative L2 error of eps_vol against the reference'\n", title);
    if (ref_wall > 0.0)
        fprintf(f, "set arrow from %.6g, graph 0 to %.6g, graph 1 nohead dashtype 2\n"
                   "set label 'reference' at %.6g, graph 0.03 offset 0.5,0\n", ref_wall, ref_wall, ref_wall);
    fprintf(f, "plot ");
    const char *par[LASR_STUDY_MAX_LEVELS];
    int n = curves(plan, par);
    const char *sep = "";
    for (int i = 0; i < n; i++, sep = ", \\\n     ")
        fprintf(f, "%s'study.csv' using (strcol('parameter') eq '%s' ? column('wall_s') : NaN):"
                   "(column('error') > 0 ? column('error') : NaN) with linespoints title '%s'",
                sep, par[i], strcmp(par[i], "combined") ? par[i] : "combined (all parameters together)");
    point(f, "default", "default settings", 5, sep);
    sep = ", \\\n     ";
    for (int k = 0; k < plan->n; k++)
        if (plan->lv[k].kind == LASR_STUDY_STATIC)
            point(f, plan->lv[k].param, "static path (reference settings)", 9, sep);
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
