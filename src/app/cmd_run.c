/* cmd_run.c — `lasr run` and `lasr study`: validate, pick the runner of the scene's
 * physics, and write summary.json (status, message, version, timings) whatever the
 * outcome once the output folder exists. */
#include "cli.h"
#include "lasr/run.h"

#include <stdio.h>
#include <string.h>

/* Validate, run and write summary.json; returns a status, the message left in ctx
 * (not printed); `dir` receives the output folder. */
static int run_core(lasr_ctx *ctx, const lasr_cli *cli, int study, char *dir, size_t dir_size)
{
    double t0 = lasr_wtime();
    if (cli->restart)
        return lasr_error(ctx, LASR_ERR_NOT_IMPLEMENTED, "--restart %s: checkpoint and restart are not "
                          "implemented yet", cli->restart);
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
    lasr_summary *sum = NULL;
    if (lasr_summary_create(&sum) != LASR_OK) {
        lasr_scenario_destroy(&s);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    }
    lasr_timings t = {0};
    lasr_progress p;
    lasr_progress_init(&p, cli->progress, cli->quiet);
    lasr_summary_str(sum, "status", "ok");
    lasr_summary_str(sum, "message", "");
    lasr_summary_str(sum, "lasr_version", LASR_VERSION);
    lasr_summary_str(sum, "scenario", lasr_scn_name(s));
    rc = run(ctx, s, dir, sum, &t, &p);
    lasr_progress_finish(&p);
    if (rc != LASR_OK) {
        lasr_summary_str(sum, "status", "failed");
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
        printf("lasr %s: %s -> %s (%.2f s)\n", study ? "study" : "run", cli->input, dir, lasr_wtime() - t0);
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
