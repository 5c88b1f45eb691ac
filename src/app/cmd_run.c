/* cmd_run.c — `lasr run` and `lasr study`: validate, pick the runner of the scene's
 * physics, and write summary.json (status, message, version, timings) whatever the
 * outcome once the output folder exists. */
#include "cli.h"
#include "lasr/run.h"

#include <stdio.h>
#include <string.h>

typedef int (*runner_fn)(lasr_ctx *, const lasr_scenario *, const char *, lasr_summary *,
                         lasr_timings *, lasr_progress *);

/* The runner of a scene, or NULL with the reason in ctx. */
static runner_fn pick_runner(lasr_ctx *ctx, const lasr_scenario *s, int study)
{
    const char *mech = lasr_scn_str(s, "physics.mechanics");
    int chem = lasr_scn_bool(s, "physics.chemistry");
    if (strcmp(mech, "ldpm") == 0 && !chem) {
        lasr_scn_key_error(ctx, s, "physics.mechanics",
                           "mechanics-only scenes with the full LDPM facet law (displacement-"
                           "controlled tension/compression tests) are not implemented yet; use "
                           "elastic, or ldpm with physics.chemistry: true");
        return NULL;
    }
    if (strcmp(mech, "none") == 0) {
        if (!chem) {
            lasr_scn_key_error(ctx, s, "physics.chemistry",
                               "with physics.mechanics: none there is nothing to compute");
            return NULL;
        }
        return study ? lasr_study_chemistry : lasr_run_chemistry;
    }
    if (study && !chem) {
        lasr_scn_key_error(ctx, s, "physics.chemistry",
                           "lasr study measures the error of ASR curves: it needs the chemistry");
        return NULL;
    }
    if (chem) {
        if (lasr_scn_num(s, "loading.ring_thickness_mm") > 0.0 &&
            strcmp(lasr_scn_str(s, "specimen.shape"), "cylinder") != 0) {
            lasr_scn_key_error(ctx, s, "loading.ring_thickness_mm",
                               "a restraining ring needs specimen.shape: cylinder");
            return NULL;
        }
        return study ? lasr_study_coupled : lasr_run_coupled;
    }
    return lasr_run_mechanics;
}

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
    runner_fn run = pick_runner(ctx, s, study);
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
