/* sweep_collect.c — the results of a sweep, read back from its variant folders, so that
 * a serial run, `-j N`, MPI ranks and a resumed sweep all produce the same sweep.csv:
 * it depends only on the folders' summary.json / series.csv / sweep_status.json, in
 * variant order (read with io/json_read.c and io/csv_read.c).
 *
 * sweep.csv columns: index, id, the swept keys (their YAML text), status (ok, failed,
 * not_run), exit_code, final_t_days, final_reaction_degree, final_eps_axial,
 * final_eps_lateral, final_eps_vol, final_eps_free_est (copied from summary.json "final";
 * empty when the scene does not compute them), fit_of (the series.csv column fitted:
 * the first present of eps_axial, eps_free_est, reaction_degree), fit_status (ok, or why
 * not), eps_inf, tau_c, tau_l (days), fit_rel_rms (empty unless the fit is ok), message,
 * wall_s.  wall_s is last so that runs are compared by dropping one column.
 *
 * Arrhenius check: when environment.temperature_C (or _K) is swept, the variants are
 * grouped by the values of the other swept keys; within a group ln τ = ln τ0 + U/(R T)
 * is fitted by least squares against 1/T for τ_c and τ_l (fit/arrhenius.c), giving the
 * apparent activation energies U = R × slope (arrhenius.csv, and their mean/min/max in
 * summary.json).
 */
#include "couple/run_chem.h"
#include "lasr/arrhenius.h"
#include "lasr/csv.h"
#include "lasr/json_read.h"
#include "lasr/larive.h"
#include "lasr/plot.h"
#include "lasr/scenario.h"
#include "lasr/summary.h"
#include "lasr/sweep.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* ---- status files ------------------------------------------------------------- */

int lasr_sweep_variant_done(const char *vdir)
{
    char path[4300];
    snprintf(path, sizeof path, "%s/summary.json", vdir);
    lasr_json_doc d;
    if (lasr_json_read(path, &d) != 0)
        return 0;
    const lasr_json_leaf *s = lasr_json_get(&d, "status");
    int ok = s && s->is_str && strcmp(s->val, "ok") == 0;
    lasr_json_free(&d);
    return ok;
}

static void json_escape(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c == '\n')
            fputs("\\n", f);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

int lasr_sweep_write_status(lasr_ctx *ctx, const char *vdir, int exit_code, const char *message,
                            double wall_s)
{
    char path[4300], tmp[4320];
    snprintf(path, sizeof path, "%s/sweep_status.json", vdir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "w");
    if (!f)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", tmp, strerror(errno));
    fprintf(f, "{\n  \"exit_code\": %d,\n  \"message\": ", exit_code);
    json_escape(f, message ? message : "");
    fprintf(f, ",\n  \"wall_s\": %.6g\n}\n", wall_s);
    if (fclose(f) != 0 || rename(tmp, path) != 0)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write (disk full?)", path);
    return LASR_OK;
}

void lasr_sweep_clear_status(const char *vdir)
{
    char path[4300];
    snprintf(path, sizeof path, "%s/sweep_status.json", vdir);
    unlink(path);
}

/* ---- series.csv --------------------------------------------------------------- */

static const char *const fit_columns[] = {"eps_axial", "eps_free_est", "reaction_degree", NULL};

/* ---- rows --------------------------------------------------------------------- */

static const char *const final_keys[] = {"t_days", "reaction_degree", "eps_axial", "eps_lateral",
                                         "eps_vol", "eps_free_est", NULL};
#define N_FINAL 6

typedef struct row {
    char status[16];
    int exit_code, have_exit;
    char final[N_FINAL][64];
    const char *fit_of;
    int fit_status;
    lasr_larive_fit fit;
    char message[2048];
    double wall_s;
} row;

static void csv_field(FILE *f, const char *s)
{
    if (strpbrk(s, ",\"\n")) {
        fputc('"', f);
        for (; *s; s++) {
            if (*s == '"')
                fputc('"', f);
            fputc(*s == '\n' ? ' ' : *s, f);
        }
        fputc('"', f);
    } else {
        fputs(s, f);
    }
}

static void read_row(const char *dir, const lasr_sweep_variant *v, row *r)
{
    memset(r, 0, sizeof *r);
    r->fit_status = -1;
    r->wall_s = NAN;
    char path[4400];
    lasr_json_doc sum, st;
    snprintf(path, sizeof path, "%s/%s/summary.json", dir, v->id);
    int have_sum = lasr_json_read(path, &sum) == 0;
    snprintf(path, sizeof path, "%s/%s/sweep_status.json", dir, v->id);
    int have_st = lasr_json_read(path, &st) == 0;
    const lasr_json_leaf *l;
    if (have_st && (l = lasr_json_get(&st, "exit_code"))) {
        r->exit_code = atoi(l->val);
        r->have_exit = 1;
    }
    if (have_st && (l = lasr_json_get(&st, "wall_s")))
        r->wall_s = strtod(l->val, NULL);
    if (have_sum && (l = lasr_json_get(&sum, "status")) && l->is_str)
        snprintf(r->status, sizeof r->status, "%s", strcmp(l->val, "ok") == 0 ? "ok" : "failed");
    else if (r->have_exit)
        snprintf(r->status, sizeof r->status, "%s", r->exit_code == 0 ? "ok" : "failed");
    else
        snprintf(r->status, sizeof r->status, "not_run");
    if (!r->have_exit && strcmp(r->status, "ok") == 0) {
        r->exit_code = 0; /* finished before the status record was kept */
        r->have_exit = 1;
    }
    if (have_sum && (l = lasr_json_get(&sum, "message")) && l->val[0])
        snprintf(r->message, sizeof r->message, "%s", l->val);
    else if (have_st && (l = lasr_json_get(&st, "message")))
        snprintf(r->message, sizeof r->message, "%s", l->val);
    if (!isfinite(r->wall_s) && have_sum && (l = lasr_json_get(&sum, "wall_s")))
        r->wall_s = strtod(l->val, NULL);
    for (int k = 0; have_sum && final_keys[k]; k++) {
        char key[64];
        snprintf(key, sizeof key, "final.%s", final_keys[k]);
        if ((l = lasr_json_get(&sum, key)) && !l->is_str && strcmp(l->val, "null") != 0)
            if (snprintf(r->final[k], sizeof r->final[k], "%s", l->val) >= (int)sizeof r->final[k])
                r->final[k][0] = '\0'; /* not a number lasr writes */
    }
    lasr_json_free(&sum);
    lasr_json_free(&st);
    if (strcmp(r->status, "ok") != 0)
        return;
    /* The first column of fit_columns that the series holds and that rises (a curve
     * below the threshold of expansion falls back on the reaction degree). */
    snprintf(path, sizeof path, "%s/%s/series.csv", dir, v->id);
    for (int rank = 0; fit_columns[rank]; rank++) {
        double *t, *y;
        int n, which;
        if (lasr_csv_read_xy(path, "t_days", fit_columns, rank, &which, &t, &y, &n) != LASR_OK)
            break;
        const char *col = fit_columns[which];
        int st = lasr_larive_fit_curve(n, t, y, &r->fit);
        free(t);
        free(y);
        if (r->fit_status < 0 || st == LASR_LARIVE_OK) {
            r->fit_status = st;
            r->fit_of = col;
        }
        if (st == LASR_LARIVE_OK)
            break;
        while (fit_columns[rank + 1] && strcmp(fit_columns[rank], col) != 0)
            rank++;
    }
}

static void write_row(FILE *f, const lasr_sweep *sw, const lasr_sweep_variant *v, const row *r)
{
    fprintf(f, "%d,%s", v->index, v->id);
    for (int k = 0; k < sw->n_keys; k++) {
        fputc(',', f);
        csv_field(f, v->values[k]);
    }
    fprintf(f, ",%s,", r->status);
    if (r->have_exit)
        fprintf(f, "%d", r->exit_code);
    for (int k = 0; k < N_FINAL; k++)
        fprintf(f, ",%s", r->final[k]);
    fprintf(f, ",%s,", r->fit_of ? r->fit_of : "");
    if (r->fit_status >= 0)
        csv_field(f, lasr_larive_status_name(r->fit_status));
    if (r->fit_status == LASR_LARIVE_OK)
        fprintf(f, ",%.6g,%.6g,%.6g,%.3g", r->fit.p.eps_inf, r->fit.p.tau_c, r->fit.p.tau_l, r->fit.rel_rms);
    else
        fputs(",,,,", f);
    fputc(',', f);
    csv_field(f, r->message);
    if (isfinite(r->wall_s))
        fprintf(f, ",%.3f\n", r->wall_s);
    else
        fputs(",\n", f);
}

/* ---- Arrhenius ---------------------------------------------------------------- */

static int arrhenius(lasr_ctx *ctx, const lasr_sweep *sw, const char *dir, const row *rows,
                     lasr_summary *sum)
{
    int kt = -1, kelvin = 0;
    for (int k = 0; k < sw->n_keys; k++)
        if (strcmp(sw->keys[k], "environment.temperature_C") == 0 ||
            strcmp(sw->keys[k], "environment.temperature_K") == 0) {
            kt = k;
            kelvin = sw->keys[k][strlen(sw->keys[k]) - 1] == 'K';
        }
    if (kt < 0)
        return LASR_OK;
    int nv = sw->n_variants;
    int *group = malloc((size_t)nv * sizeof *group), *members = malloc((size_t)nv * sizeof *members);
    double *T = malloc((size_t)nv * sizeof *T), *tc = malloc((size_t)nv * sizeof *tc),
           *tl = malloc((size_t)nv * sizeof *tl);
    if (!group || !members || !T || !tc || !tl) {
        free(group), free(members), free(T), free(tc), free(tl);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    }
    /* Group = first variant with the same values of every other swept key. */
    for (int i = 0; i < nv; i++) {
        group[i] = i;
        for (int j = 0; j < i; j++) {
            int same = 1;
            for (int k = 0; same && k < sw->n_keys; k++)
                if (k != kt && strcmp(sw->v[i].values[k], sw->v[j].values[k]) != 0)
                    same = 0;
            if (same) {
                group[i] = group[j];
                break;
            }
        }
    }
    char path[4200];
    snprintf(path, sizeof path, "%s/arrhenius.csv", dir);
    FILE *f = fopen(path, "w");
    if (!f) {
        free(group), free(members), free(T), free(tc), free(tl);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
    }
    fprintf(f, "group,n,Ea_tau_c_kJ_mol,r2_tau_c,Ea_tau_l_kJ_mol,r2_tau_l\n");
    int n_groups = 0;
    double sc = 0, sl = 0, minc = INFINITY, maxc = -INFINITY, minl = INFINITY, maxl = -INFINITY;
    for (int g = 0; g < nv; g++) {
        if (group[g] != g)
            continue;
        int n = 0;
        for (int i = g; i < nv; i++) {
            if (group[i] != g || rows[i].fit_status != LASR_LARIVE_OK)
                continue;
            /* τ of different curves (expansion, reaction degree) are not comparable */
            if (n > 0 && rows[i].fit_of != rows[members[0]].fit_of)
                continue;
            char *end;
            double Tv = strtod(sw->v[i].values[kt], &end);
            if (end == sw->v[i].values[kt] || *end)
                continue; /* a temperature history, not a constant: no single 1/T */
            T[n] = kelvin ? Tv : Tv + 273.15;
            tc[n] = rows[i].fit.p.tau_c;
            tl[n] = rows[i].fit.p.tau_l;
            members[n++] = i;
        }
        lasr_arrhenius_fit c, l;
        if (lasr_arrhenius_fit_times(n, T, tc, &c) != LASR_ARRHENIUS_OK ||
            lasr_arrhenius_fit_times(n, T, tl, &l) != LASR_ARRHENIUS_OK)
            continue;
        double Ec = c.U_kJ_mol, El = l.U_kJ_mol;
        if (!isfinite(Ec) || !isfinite(El))
            continue;
        fprintf(f, "%s,%d,%.5g,%.5f,%.5g,%.5f\n", sw->v[g].id, n, Ec, c.r2, El, l.r2);
        n_groups++;
        sc += Ec;
        sl += El;
        minc = fmin(minc, Ec), maxc = fmax(maxc, Ec), minl = fmin(minl, El), maxl = fmax(maxl, El);
    }
    int bad = fclose(f) != 0;
    free(group), free(members), free(T), free(tc), free(tl);
    if (bad)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write (disk full?)", path);
    lasr_summary_str(sum, "arrhenius.temperature_key", sw->keys[kt]);
    lasr_summary_int(sum, "arrhenius.n_groups", n_groups);
    if (n_groups > 0) {
        lasr_summary_num(sum, "arrhenius.Ea_tau_c_kJ_mol.mean", sc / n_groups);
        lasr_summary_num(sum, "arrhenius.Ea_tau_c_kJ_mol.min", minc);
        lasr_summary_num(sum, "arrhenius.Ea_tau_c_kJ_mol.max", maxc);
        lasr_summary_num(sum, "arrhenius.Ea_tau_l_kJ_mol.mean", sl / n_groups);
        lasr_summary_num(sum, "arrhenius.Ea_tau_l_kJ_mol.min", minl);
        lasr_summary_num(sum, "arrhenius.Ea_tau_l_kJ_mol.max", maxl);
    }
    return LASR_OK;
}

/* ---- plot --------------------------------------------------------------------- */

static int numeric(const char *s)
{
    char *end;
    if (!*s)
        return 0;
    strtod(s, &end);
    return *end == '\0';
}

static int write_plot(lasr_ctx *ctx, const lasr_sweep *sw, const char *dir, const row *rows, int plot)
{
    /* x axis: the first swept key with numeric values everywhere. */
    int kx = -1, kt = -1;
    for (int k = 0; k < sw->n_keys && kx < 0; k++) {
        int all = 1;
        for (int i = 0; all && i < sw->n_variants; i++)
            all = numeric(sw->v[i].values[k]);
        if (all)
            kx = k;
    }
    for (int k = 0; k < sw->n_keys; k++)
        if (strcmp(sw->keys[k], "environment.temperature_C") == 0 && kx == k)
            kt = k;
    const char *fit_of = NULL;
    for (int i = 0; i < sw->n_variants && !fit_of; i++)
        if (rows[i].fit_status == LASR_LARIVE_OK)
            fit_of = rows[i].fit_of;
    char path[4200];
    snprintf(path, sizeof path, "%s/sweep.gp", dir);
    FILE *f = fopen(path, "w");
    if (!f)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
    fprintf(f, "# sweep.gp — drawn by lasr sweep; run `gnuplot sweep.gp` in this folder to redraw sweep.png\n");
    fprintf(f, "set terminal pngcairo size 1400,1000 noenhanced\nset output 'sweep.png'\n");
    fprintf(f, "set datafile separator ','\nset grid\nset multiplot layout 2,2 title '%s: %d variants'\n",
            sw->name, sw->n_variants);
    /* 1: curves (at most 40, evenly spread over the sweep, to keep the plot legible). */
    const int max_curves = 40;
    int step = sw->n_variants > max_curves ? (sw->n_variants + max_curves - 1) / max_curves : 1;
    fprintf(f, "set title 'fitted curves (%s%s)'\nset xlabel 't (days)'\nset ylabel '%s'\nunset key\n",
            fit_of ? fit_of : "none", step > 1 ? ", every few variants" : "", fit_of ? fit_of : "");
    int first = 1;
    if (fit_of) {
        for (int i = 0; i < sw->n_variants; i += step) {
            if (rows[i].fit_status != LASR_LARIVE_OK || rows[i].fit_of != fit_of)
                continue;
            if (sw->table)
                fprintf(f, "%s'curves.csv' using (column('index') == %d ? column('t_days') : NaN):(column('fitted')) with lines",
                        first ? "plot " : ", \\\n     ", i);
            else
                fprintf(f, "%s'%s/series.csv' using (column('t_days')):(column('%s')) every ::1 with lines",
                        first ? "plot " : ", \\\n     ", sw->v[i].id, fit_of);
            first = 0;
        }
    }
    if (first) { /* gnuplot stops at a plot without points: draw the panels empty */
        fprintf(f, "set label 1 'no curve could be fitted' at graph 0.3,0.5\n");
        for (int k = 0; k < 3; k++)
            fprintf(f, "plot [0:1][0:1] -1 notitle\n");
        fprintf(f, "unset multiplot\n");
        goto done;
    }
    fprintf(f, "\n");
    const char *xl = kx >= 0 ? sw->keys[kx] : "index";
    char xcol[600];
    snprintf(xcol, sizeof xcol, "column('%s')", kx >= 0 ? sw->keys[kx] : "index");
    fprintf(f, "set key autotitle columnhead top left\nset xlabel '%s'\n", xl);
    fprintf(f, "set title 'asymptotic expansion'\nset ylabel 'eps_inf (of %s)'\n", fit_of ? fit_of : "-");
    fprintf(f, "plot 'sweep.csv' using (%s):(column('eps_inf')) with points pt 7 title 'eps_inf'\n", xcol);
    fprintf(f, "set title 'characteristic and latency times'\nset ylabel 'days'\nset logscale y\n");
    fprintf(f, "plot 'sweep.csv' using (%s):(column('tau_c')) with points pt 7 title 'tau_c', \\\n"
               "     'sweep.csv' using (%s):(column('tau_l')) with points pt 5 title 'tau_l'\n", xcol, xcol);
    if (kt >= 0) {
        fprintf(f, "set title 'Arrhenius: ln tau against 1000/T'\nset xlabel '1000/T (1/K)'\nset ylabel 'days'\n");
        fprintf(f, "plot 'sweep.csv' using (1000/(column('%s')+273.15)):(column('tau_c')) with points pt 7 title 'tau_c', \\\n"
                   "     'sweep.csv' using (1000/(column('%s')+273.15)):(column('tau_l')) with points pt 5 title 'tau_l'\n",
                sw->keys[kt], sw->keys[kt]);
    } else {
        fprintf(f, "unset logscale y\nset title 'final values'\nset ylabel ''\n");
        fprintf(f, "plot 'sweep.csv' using (%s):(column('final_reaction_degree')) with points pt 7 title 'reaction degree', \\\n"
                   "     'sweep.csv' using (%s):(column('final_eps_axial')*100) with points pt 5 title 'eps_axial (%%)'\n",
                xcol, xcol);
    }
    fprintf(f, "unset multiplot\n");
done:
    if (fclose(f) != 0)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write (disk full?)", path);
    if (!plot || !lasr_plot_have_gnuplot())
        return LASR_OK;
    fflush(stdout);
    fflush(stderr);
    char cmd[4400];
    snprintf(cmd, sizeof cmd, "cd '%s' && gnuplot sweep.gp >/dev/null 2>&1", dir);
    if (strchr(dir, '\'') || system(cmd) != 0)
        lasr_log(ctx, LASR_LOG_INFO, "gnuplot could not draw %s/sweep.png (the script sweep.gp is kept)", dir);
    return LASR_OK;
}

/* ---- collect ------------------------------------------------------------------ */

typedef int (*row_fn)(lasr_ctx *ctx, const lasr_sweep *sw, int i, const char *dir, row *r, void *user);

static int collect_folder_row(lasr_ctx *ctx, const lasr_sweep *sw, int i, const char *dir, row *r, void *user)
{
    (void)ctx, (void)user;
    read_row(dir, &sw->v[i], r);
    return LASR_OK;
}

static int write_all(lasr_ctx *ctx, const lasr_sweep *sw, const char *dir, double t0, int n_run,
                     int n_skipped, int plot, lasr_sweep_totals *tot, row_fn get_row, void *user);

int lasr_sweep_collect(lasr_ctx *ctx, const lasr_sweep *sw, const char *dir, double t0,
                       int n_run, int n_skipped, int plot, lasr_sweep_totals *tot)
{
    return write_all(ctx, sw, dir, t0, n_run, n_skipped, plot, tot, collect_folder_row, NULL);
}

static int write_all(lasr_ctx *ctx, const lasr_sweep *sw, const char *dir, double t0, int n_run,
                     int n_skipped, int plot, lasr_sweep_totals *tot, row_fn get_row, void *user)
{
    memset(tot, 0, sizeof *tot);
    row *rows = calloc((size_t)sw->n_variants + 1, sizeof *rows);
    if (!rows)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for %d rows", sw->n_variants);
    char path[4200], tmp[4220];
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "w");
    if (!f) {
        free(rows);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", tmp, strerror(errno));
    }
    fprintf(f, "index,id");
    for (int k = 0; k < sw->n_keys; k++) {
        fputc(',', f);
        csv_field(f, sw->keys[k]);
    }
    fprintf(f, ",status,exit_code");
    for (int k = 0; final_keys[k]; k++)
        fprintf(f, ",final_%s", final_keys[k]);
    fprintf(f, ",fit_of,fit_status,eps_inf,tau_c,tau_l,fit_rel_rms,message,wall_s\n");
    for (int i = 0; i < sw->n_variants; i++) {
        if (get_row(ctx, sw, i, dir, &rows[i], user) != LASR_OK) {
            fclose(f);
            free(rows);
            return ctx->status;
        }
        write_row(f, sw, &sw->v[i], &rows[i]);
        if (strcmp(rows[i].status, "ok") == 0)
            tot->n_ok++;
        else if (strcmp(rows[i].status, "failed") == 0)
            tot->n_failed++;
        else
            tot->n_not_run++;
    }
    int rc = LASR_OK;
    if (fclose(f) != 0 || rename(tmp, path) != 0)
        rc = lasr_error(ctx, LASR_ERR_IO, "%s: cannot write (disk full?)", path);
    lasr_summary *sum = NULL;
    if (rc == LASR_OK && lasr_summary_create(&sum) != LASR_OK)
        rc = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    if (rc == LASR_OK) {
        lasr_summary_str(sum, "status", tot->n_failed || tot->n_not_run ? "failed" : "ok");
        lasr_summary_str(sum, "message", tot->n_failed || tot->n_not_run ? "some variants failed (see sweep.csv)" : "");
        lasr_summary_str(sum, "lasr_version", LASR_VERSION);
        lasr_summary_str(sum, "sweep", sw->name);
        lasr_summary_str(sum, "base", sw->base);
        lasr_summary_int(sum, "n_variants", sw->n_variants);
        lasr_summary_int(sum, "n_ok", tot->n_ok);
        lasr_summary_int(sum, "n_failed", tot->n_failed);
        lasr_summary_int(sum, "n_not_run", tot->n_not_run);
        lasr_summary_int(sum, "n_run", n_run);
        lasr_summary_int(sum, "n_skipped", n_skipped);
        rc = arrhenius(ctx, sw, dir, rows, sum);
        lasr_summary_str(sum, "outputs", sw->table ? "table" : "folders");
        lasr_summary_num(sum, "wall_s", lasr_wtime() - t0);
        snprintf(path, sizeof path, "%s/summary.json", dir);
        if (rc == LASR_OK)
            rc = lasr_summary_write(ctx, sum, path);
        lasr_summary_destroy(&sum);
    }
    if (rc == LASR_OK)
        rc = write_plot(ctx, sw, dir, rows, plot);
    free(rows);
    return rc;
}

/* ---- outputs: table --------------------------------------------------------------- */

typedef struct table_run {
    int n_cli;
    char *const *cli;
    FILE *curves;
} table_run;

static void fmt_num(char *buf, size_t size, double v)
{
    if (isfinite(v))
        snprintf(buf, size, "%.10g", v);
    else
        buf[0] = '\0';
}

/* One variant: load its scenario, integrate the chemistry in memory, fill the row. */
static int table_row(lasr_ctx *ctx, const lasr_sweep *sw, int i, const char *dir, row *r, void *user)
{
    (void)dir;
    table_run *tr = user;
    const lasr_sweep_variant *v = &sw->v[i];
    memset(r, 0, sizeof *r);
    r->fit_status = -1;
    r->have_exit = 1;
    double t0 = lasr_wtime();
    lasr_ctx *vc;
    if (lasr_ctx_create(&vc) != LASR_OK)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    int n = v->n_set + tr->n_cli;
    char **set = malloc((size_t)(n + 1) * sizeof *set);
    if (!set) {
        lasr_ctx_destroy(&vc);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    }
    for (int k = 0; k < v->n_set; k++)
        set[k] = v->set[k];
    for (int k = 0; k < tr->n_cli; k++)
        set[v->n_set + k] = tr->cli[k];
    lasr_scenario *s = NULL;
    int rc = lasr_scenario_load(vc, sw->base, n, set, &s);
    free(set);
    if (rc == LASR_OK && (strcmp(lasr_scn_str(s, "physics.mechanics"), "none") != 0 ||
                          !lasr_scn_bool(s, "physics.chemistry")))
        rc = lasr_error(vc, LASR_ERR_INPUT, "outputs: table runs chemistry-only scenes (physics.mechanics: "
                        "none); use outputs: folders for this base");
    lasr_chem_scene sc;
    int have_sc = 0;
    lasr_timings tim = {0};
    if (rc == LASR_OK)
        have_sc = (rc = lasr_chem_scene_setup(vc, s, &tim, &sc)) == LASR_OK;
    int64_t n_rows = have_sc ? lasr_chem_scene_n_rows(&sc) : 0, n_done = 0;
    double *rows = have_sc ? malloc((size_t)(n_rows * LASR_CHEM_N_COLS) * sizeof *rows) : NULL;
    if (have_sc && !rows)
        rc = lasr_error(vc, LASR_ERR_NOMEM, "out of memory for the series");
    lasr_chem_stats st;
    if (rc == LASR_OK)
        rc = lasr_chem_scene_integrate(vc, &sc, NULL, NULL, rows, &n_done, &st);
    r->exit_code = lasr_status_exit_code(rc);
    snprintf(r->status, sizeof r->status, "%s", rc == LASR_OK ? "ok" : "failed");
    if (rc != LASR_OK) {
        snprintf(r->message, sizeof r->message, "%s", vc->message[0] ? vc->message : lasr_status_message(rc));
        fprintf(stderr, "lasr: sweep: %s: error (exit code %d): %s\n", v->id, r->exit_code, r->message);
    }
    if (n_done > 0) {
        const double *last = rows + (n_done - 1) * LASR_CHEM_N_COLS;
        fmt_num(r->final[0], sizeof r->final[0], last[LASR_CHEM_COL_T]);
        fmt_num(r->final[1], sizeof r->final[1], last[LASR_CHEM_COL_ALPHA]);
        fmt_num(r->final[5], sizeof r->final[5], last[LASR_CHEM_COL_EPS]);
    }
    if (rc == LASR_OK) {
        /* The expansion estimate, or the reaction degree when it does not rise (as for
         * folders, where these are the series.csv columns eps_free_est, reaction_degree). */
        double *t = malloc((size_t)n_done * sizeof *t), *y = malloc((size_t)n_done * sizeof *y);
        static const int cols[2] = {LASR_CHEM_COL_EPS, LASR_CHEM_COL_ALPHA};
        for (int c = 0; t && y && c < 2; c++) {
            for (int64_t k = 0; k < n_done; k++) {
                t[k] = rows[k * LASR_CHEM_N_COLS + LASR_CHEM_COL_T];
                y[k] = rows[k * LASR_CHEM_N_COLS + cols[c]];
            }
            int fs = lasr_larive_fit_curve((int)n_done, t, y, &r->fit);
            if (r->fit_status < 0 || fs == LASR_LARIVE_OK) {
                r->fit_status = fs;
                r->fit_of = fit_columns[c + 1];
            }
            if (fs == LASR_LARIVE_OK) {
                for (int64_t k = 0; k < n_done; k++)
                    fprintf(tr->curves, "%d,%.10g,%.10g\n", i, t[k], y[k]);
                fflush(tr->curves); /* complete when gnuplot reads it at the end */
                break;
            }
        }
        free(t);
        free(y);
    }
    free(rows);
    if (have_sc)
        lasr_chem_scene_free(&sc);
    lasr_scenario_destroy(&s);
    lasr_ctx_destroy(&vc);
    r->wall_s = lasr_wtime() - t0;
    return LASR_OK;
}

int lasr_sweep_run_table(lasr_ctx *ctx, const lasr_sweep *sw, int n_cli, char *const *cli_set,
                         const char *dir, double t0, int plot, lasr_sweep_totals *tot)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/curves.csv", dir);
    table_run tr = {n_cli, cli_set, fopen(path, "w")};
    if (!tr.curves)
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
    /* One file for every curve: the fitted column of each variant (see fit_of). */
    fprintf(tr.curves, "index,t_days,fitted\n");
    int rc = write_all(ctx, sw, dir, t0, sw->n_variants, 0, plot, tot, table_row, &tr);
    if (fclose(tr.curves) != 0 && rc == LASR_OK)
        rc = lasr_error(ctx, LASR_ERR_IO, "%s: cannot write (disk full?)", path);
    return rc;
}
