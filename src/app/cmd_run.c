/* cmd_run.c — `lasr run` and `lasr study`: validate, pick the runner of the scene's
 * physics, and write summary.json (status ok / failed / interrupted, message, version,
 * timings) whatever the outcome once the output folder exists.
 * `lasr run [SCENARIO] --restart DIR` continues the coupled run in DIR from DIR/checkpoint.h5:
 * the scenario is the resolved one saved in the checkpoint, changed at most in solver.* and
 * checkpoint.* keys (by --set, or by a SCENARIO that must equal it in every other key: the
 * continuation must compute what the first run would have; no -o), the outputs continue in DIR,
 * and summary.json is removed first (it is rewritten at the end).  A folder whose
 * checkpoint is final and that has its summary.json holds a finished run: refused. */
#include "cli.h"
#include "lasr/interrupt.h"
#include "lasr/checkpoint.h"
#include "lasr/run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Run `s` (restart from cp if not NULL) into dir and write summary.json. */
static int execute(lasr_ctx *ctx, const lasr_cli *cli, const lasr_scenario *s, runner_fn run,
                   const lasr_checkpoint *cp, const char *dir, double t0)
{
    lasr_summary *sum = NULL;
    if (lasr_summary_create(&sum) != LASR_OK)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    lasr_timings t = {0};
    lasr_progress p;
    lasr_progress_init(&p, cli->progress, cli->quiet);
    lasr_remove_stale_tmp(dir);
    lasr_interrupt_set_outdir(dir);
    lasr_summary_str(sum, "status", "ok");
    lasr_summary_str(sum, "message", "");
    lasr_summary_str(sum, "lasr_version", LASR_VERSION);
    lasr_summary_str(sum, "scenario", lasr_scn_name(s));
    if (cp)
        lasr_summary_num(sum, "restarted_from_t_days", cp->t_days);
    int rc = cp ? lasr_run_coupled_restart(ctx, s, dir, cp, sum, &t, &p) : run(ctx, s, dir, sum, &t, &p);
    lasr_progress_finish(&p);
    if (rc != LASR_OK) {
        lasr_summary_str(sum, "status", rc == LASR_INTERRUPTED ? "interrupted" : "failed");
        lasr_summary_str(sum, "message", ctx->message[0] ? ctx->message : lasr_status_message(rc));
    }
    lasr_summary_num(sum, "wall_s", lasr_wtime() - t0);
    lasr_summary_timings(sum, &t);
    char path[4200];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    int wrc = lasr_summary_write(ctx, sum, path);
    if (rc == LASR_OK)
        rc = wrc;
    lasr_summary_destroy(&sum);
    return rc;
}

/* Keys a restart may override: the numerical method and the checkpoint cadence, which the
 * saved state does not depend on (a retry of a run that stopped with exit 3 with other
 * solver settings, or more frequent checkpoints). */
static int restart_may_set(const char *kv)
{
    return strncmp(kv, "solver.", 7) == 0 || strncmp(kv, "checkpoint.", 11) == 0;
}

/* The next line of a resolved scenario (one "key: value" per line, defaults marked
 * "# (default) ") that restart_may_set does not exempt, without the marker; NULL at the end.
 * *len gets its length, *p moves past it. */
static const char *next_fixed_line(const char **p, size_t *len)
{
    while (**p) {
        const char *l = *p, *e = strchr(l, '\n');
        size_t n = e ? (size_t)(e - l) : strlen(l);
        *p = e ? e + 1 : l + n;
        static const char mark[] = "# (default) ";
        if (strncmp(l, mark, sizeof mark - 1) == 0) {
            l += sizeof mark - 1;
            n -= sizeof mark - 1;
        }
        if (n == 0 || l[0] == '#' || restart_may_set(l))
            continue;
        *len = n;
        return l;
    }
    return NULL;
}

/* `lasr run SCENARIO.yaml [--set ...] --restart DIR` (interface.md): the scenario given must
 * be the checkpoint's in every key but solver.* and checkpoint.*. */
static int same_scene(lasr_ctx *ctx, const lasr_scenario *s, const char *saved, const char *input, const char *dir)
{
    char *mine = lasr_scn_resolved_yaml(s);
    if (!mine)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    const char *a = mine, *b = saved;
    size_t na = 0, nb = 0;
    int rc = LASR_OK;
    for (;;) {
        const char *la = next_fixed_line(&a, &na), *lb = next_fixed_line(&b, &nb);
        if (!la && !lb)
            break;
        if (!la || !lb || na != nb || strncmp(la, lb, na) != 0) {
            const char *l = la ? la : lb;
            size_t n = la ? na : nb;
            rc = lasr_error(ctx, LASR_ERR_INPUT,
                            "--restart %s: %s (with --set) is not the scene saved in the checkpoint: it differs at "
                            "'%.*s' (only solver.* and checkpoint.* keys may change on a restart)",
                            dir, input, (int)(n < 300 ? n : 300), l);
            break;
        }
    }
    free(mine);
    return rc;
}

/* `lasr run [SCENARIO.yaml] --restart DIR [--set ...]`: without a scenario file the
 * checkpoint's own, with overrides of solver.* and checkpoint.* keys only. */
static int restart(lasr_ctx *ctx, const lasr_cli *cli, char *dir, size_t dir_size, double t0)
{
    if (cli->outdir)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "--restart %s continues the run in that folder: give no -o", cli->restart);
    for (int i = 0; i < cli->n_set && !cli->input; i++)
        if (!restart_may_set(cli->set[i]))
            return lasr_error(ctx, LASR_ERR_INPUT,
                              "--restart %s: --set %s: only solver.* and checkpoint.* keys may change on a "
                              "restart (they change how the run is computed, not what it computes)",
                              cli->restart, cli->set[i]);
    snprintf(dir, dir_size, "%s", cli->restart);
    char path[4200];
    snprintf(path, sizeof path, "%s/checkpoint.h5", dir);
    if (access(path, F_OK) != 0)
        return lasr_error(ctx, LASR_ERR_INPUT, "--restart %s: no checkpoint.h5 there (not a coupled run's "
                          "folder, or the run was killed before its first checkpoint)", dir);
    lasr_checkpoint *cp = NULL;
    int rc = lasr_checkpoint_read(ctx, path, &cp);
    if (rc != LASR_OK)
        return rc;
    snprintf(path, sizeof path, "%s/summary.json", dir);
    if (cp->final && access(path, F_OK) == 0) {
        lasr_checkpoint_destroy(&cp);
        return lasr_error(ctx, LASR_ERR_INPUT, "--restart %s: the run there is finished (final checkpoint and "
                          "summary.json)", dir);
    }
    lasr_scenario *s = NULL;
    if (cli->input) {
        rc = lasr_scenario_load(ctx, cli->input, cli->n_set, cli->set, &s);
        if (rc == LASR_OK)
            rc = same_scene(ctx, s, cp->scenario_yaml, cli->input, dir);
    } else {
        rc = lasr_scenario_load_string(ctx, cp->scenario_yaml, cp->scenario_name, cli->n_set, cli->set, &s);
    }
    runner_fn run = rc == LASR_OK ? lasr_app_pick_runner(ctx, s, 0) : NULL;
    if (rc == LASR_OK && run != lasr_run_coupled)
        rc = ctx->status ? ctx->status
                         : lasr_error(ctx, LASR_ERR_INPUT, "--restart %s: the checkpoint's scene is not a coupled "
                                      "run", dir);
    if (rc == LASR_OK && access(dir, W_OK) != 0)
        rc = lasr_error(ctx, LASR_ERR_IO, "--restart %s: the folder is not writable", dir);
    if (rc == LASR_OK) {
        /* the old summary (an interrupted or failed run) no longer describes the folder */
        unlink(path);
        rc = execute(ctx, cli, s, run, cp, dir, t0);
    }
    lasr_scenario_destroy(&s);
    lasr_checkpoint_destroy(&cp);
    return rc;
}

/* Validate, run and write summary.json; returns a status, the message left in ctx
 * (not printed); `dir` receives the output folder. */
static int run_core(lasr_ctx *ctx, const lasr_cli *cli, int study, char *dir, size_t dir_size)
{
    double t0 = lasr_wtime();
    if (cli->restart)
        return restart(ctx, cli, dir, dir_size, t0);
    lasr_scenario *s = NULL;
    int rc = lasr_scenario_load(ctx, cli->input, cli->n_set, cli->set, &s);
    if (rc != LASR_OK)
        return rc;
    runner_fn run = lasr_app_pick_runner(ctx, s, study);
    if (!run || lasr_outdir_prepare(ctx, cli, lasr_scn_name(s), dir, dir_size) != LASR_OK) {
        rc = ctx->status ? ctx->status : LASR_ERR_INPUT;
        lasr_scenario_destroy(&s);
        return rc;
    }
    rc = execute(ctx, cli, s, run, NULL, dir, t0);
    lasr_scenario_destroy(&s);
    return rc;
}

static int run_or_study(lasr_ctx *ctx, const lasr_cli *cli, int study)
{
    double t0 = lasr_wtime();
    char dir[4096];
    int rc = run_core(ctx, cli, study, dir, sizeof dir);
    if (rc != LASR_OK)
        return lasr_cli_fail(ctx, rc);
    if (!cli->quiet)
        printf("lasr %s: %s -> %s (%.2f s)\n", study ? "study" : "run", cli->restart ? "restart" : cli->input, dir,
               lasr_wtime() - t0);
    return 0;
}

int lasr_app_run_one(lasr_ctx *ctx, const char *scenario_path, int n_set, char *const *set,
                     const char *outdir, int quiet)
{
    lasr_cli cli;
    memset(&cli, 0, sizeof cli);
    cli.command = "run";
    cli.input = scenario_path;
    cli.outdir = outdir;
    cli.force = 1;
    cli.quiet = quiet;
    cli.progress = LASR_PROGRESS_NEVER;
    if (n_set > LASR_MAX_SET)
        return lasr_status_exit_code(lasr_error(ctx, LASR_ERR_INPUT, "too many overrides (%d, at most %d)",
                                                n_set, LASR_MAX_SET));
    cli.n_set = n_set;
    for (int i = 0; i < n_set; i++)
        cli.set[i] = set[i];
    char dir[4096];
    return lasr_status_exit_code(run_core(ctx, &cli, 0, dir, sizeof dir));
}

int lasr_cmd_run(lasr_ctx *ctx, const lasr_cli *cli) { return run_or_study(ctx, cli, 0); }
int lasr_cmd_study(lasr_ctx *ctx, const lasr_cli *cli) { return run_or_study(ctx, cli, 1); }
