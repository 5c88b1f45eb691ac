/* cli.h — parsed command line shared by the subcommands of the lasr executable. */
#ifndef LASR_APP_CLI_H
#define LASR_APP_CLI_H

#include "lasr/context.h"
#include "lasr/progress.h"

#define LASR_MAX_SET 256

typedef struct lasr_cli {
    const char *command;   /* "run", "check", ... */
    const char *input;     /* SCENARIO.yaml (or MODEL for describe) */
    const char *outdir;    /* -o DIR, NULL if not given */
    const char *restart;   /* --restart DIR */
    int n_set;
    char *set[LASR_MAX_SET];
    int force, quiet;
    int jobs;              /* -j N (sweep), 0 if not given */
    lasr_progress_mode progress;
} lasr_cli;

/* Each returns a process exit code (0, 2, 3 or 4) and prints its own errors. */
int lasr_cmd_check(lasr_ctx *ctx, const lasr_cli *cli);
int lasr_cmd_mesh(lasr_ctx *ctx, const lasr_cli *cli);
int lasr_cmd_describe(lasr_ctx *ctx, const lasr_cli *cli);
int lasr_cmd_run(lasr_ctx *ctx, const lasr_cli *cli);
int lasr_cmd_study(lasr_ctx *ctx, const lasr_cli *cli);
int lasr_cmd_sweep(lasr_ctx *ctx, const lasr_cli *cli);

/* `lasr run SCENARIO --set ... -o OUTDIR --force` without printing: validates, runs the
 * scene's runner into outdir (overwriting an earlier run there), writes summary.json
 * and returns the exit code (0, 2, 3, 4); an error's message stays in ctx->message.
 * Used by `lasr sweep` for every variant (cmd_run.c). */
int lasr_app_run_one(lasr_ctx *ctx, const char *scenario_path, int n_set, char *const *set,
                     const char *outdir, int quiet);

/* The runner of a scene (src/app/pick_runner.c): run or study, or NULL with the reason
 * (naming the key) in ctx. */
struct lasr_scenario;
struct lasr_summary;
struct lasr_timings;
typedef int (*runner_fn)(lasr_ctx *, const struct lasr_scenario *, const char *,
                         struct lasr_summary *, struct lasr_timings *, lasr_progress *);
runner_fn lasr_app_pick_runner(lasr_ctx *ctx, const struct lasr_scenario *s, int study);

/* One BLAS thread for CHOLMOD unless OPENBLAS_NUM_THREADS or OMP_NUM_THREADS is set
 * (src/app/blas_threads.c). */
void lasr_app_blas_threads(void);

/* Print ctx->message once on stderr as "lasr: error: ..." and return the exit code of rc. */
int lasr_cli_fail(lasr_ctx *ctx, int rc);

/* Output folder: cli->outdir or out/<scenario-name>.  Refuses (LASR_ERR_INPUT) a folder
 * that holds a finished run (summary.json) unless --force; creates it (mkdir -p).
 * Call only after all input is validated, so that bad input writes nothing. */
int lasr_outdir_prepare(lasr_ctx *ctx, const lasr_cli *cli, const char *scenario_name, char *dir,
                        size_t size);
/* Check, without creating anything, that the output folder may be used. */
int lasr_outdir_check(lasr_ctx *ctx, const lasr_cli *cli, const char *scenario_name, char *dir,
                      size_t size);

#endif
