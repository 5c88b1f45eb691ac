/* main.c — the lasr command line (interface.md): subcommand dispatch and options.
 * run, study and sweep install the SIGINT/SIGTERM handlers (interrupt.h): the first
 * signal stops the run after its current step with valid outputs and exit code
 * 128 + signal; a second one kills at once.
 * HDF5's exit-time cleanup is switched off (H5dont_atexit, before any other HDF5 call):
 * every file is closed explicitly, and after a file whose close failed (full disk) the
 * HDF5 1.10 cleanup crashes on it at exit, turning exit code 4 into a SIGSEGV. */
#include "cli.h"
#include "lasr/interrupt.h"

#include <hdf5.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "lasr " LASR_VERSION " - alkali-silica reaction in concrete on the Lattice Discrete Particle Model\n"
    "\n"
    "usage:\n"
    "  lasr run      SCENARIO.yaml [-o DIR] [--set KEY=VALUE]... [--force] [--quiet]\n"
    "                              [--progress auto|always|never]\n"
    "  lasr run      [SCENARIO.yaml] --restart DIR [--set KEY=V]... [--quiet]\n"
    "                                                   continue a coupled run from DIR/checkpoint.h5\n"
    "  lasr check    SCENARIO.yaml [--set KEY=VALUE]...   validate only, writes nothing\n"
    "  lasr mesh     SCENARIO.yaml -o DIR [--set ...]     mesostructure only: mesh.h5, mesh.xdmf\n"
    "  lasr study    SCENARIO.yaml -o DIR [--set ...]     error against run time\n"
    "  lasr sweep    SWEEP.yaml -o DIR [-j N] [--set ...]  many variants; under mpirun, ranks share them\n"
    "  lasr describe [SECTION|MODEL]                      every key: default, bounds, unit, doc\n"
    "  lasr --help | --version\n"
    "\n"
    "options:\n"
    "  -o DIR           output folder (default out/<scenario-name>)\n"
    "  --set KEY=VALUE  override a scenario key (dotted path, YAML value)\n"
    "  --force          overwrite a folder that holds a finished run\n"
    "  --quiet          no progress output, errors only\n"
    "  --progress MODE  progress bar: auto (on a terminal), always, never\n"
    "  -j N             sweep: run N variants at once (local processes)\n"
    "\n"
    "exit codes: 0 success, 2 bad input or usage (nothing written), 3 the numerics could not\n"
    "continue (outputs so far stay valid), 4 input/output failure (unwritable folder, full\n"
    "disk), 130/143 stopped by SIGINT/SIGTERM after the current step (outputs valid,\n"
    "summary status \"interrupted\"; a second signal stops at once).\n";

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "lasr: error: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(see lasr --help)\n");
    return 2;
}

int lasr_cli_fail(lasr_ctx *ctx, int rc)
{
    /* A stop on request is not an error of the run: say what happened, not "error". */
    if (rc == LASR_INTERRUPTED)
        fprintf(stderr, "lasr: %s\n", ctx->message[0] ? ctx->message : lasr_status_message(rc));
    else if (ctx->message[0])
        fprintf(stderr, "lasr: error: %s\n", ctx->message);
    else
        fprintf(stderr, "lasr: error: %s\n", lasr_status_message(rc));
    return lasr_status_exit_code(rc);
}

static int parse_options(int argc, char **argv, lasr_cli *cli)
{
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
            if (++i >= argc)
                return usage_error("%s needs a folder", a);
            cli->outdir = argv[i];
        } else if (strncmp(a, "-o", 2) == 0 && a[2]) {
            cli->outdir = a + 2;
        } else if (strcmp(a, "--set") == 0 || strncmp(a, "--set=", 6) == 0) {
            const char *v = a[5] == '=' ? a + 6 : (++i < argc ? argv[i] : NULL);
            if (!v)
                return usage_error("%s needs KEY=VALUE", "--set");
            if (cli->n_set == LASR_MAX_SET)
                return usage_error("too many --set options (at most 256)%s", "");
            cli->set[cli->n_set++] = (char *)v;
        } else if (strcmp(a, "-j") == 0 || (strncmp(a, "-j", 2) == 0 && a[2])) {
            const char *v = a[2] ? a + 2 : (++i < argc ? argv[i] : NULL);
            char *end;
            long n = v ? strtol(v, &end, 10) : 0;
            if (!v || *end || n < 1 || n > 1024)
                return usage_error("-j needs a number of processes 1..1024%s", "");
            cli->jobs = (int)n;
        } else if (strcmp(a, "--force") == 0) {
            cli->force = 1;
        } else if (strcmp(a, "--quiet") == 0 || strcmp(a, "-q") == 0) {
            cli->quiet = 1;
        } else if (strcmp(a, "--progress") == 0 || strncmp(a, "--progress=", 11) == 0) {
            const char *v = a[10] == '=' ? a + 11 : (++i < argc ? argv[i] : NULL);
            if (!v)
                return usage_error("%s needs auto, always or never", "--progress");
            if (strcmp(v, "auto") == 0)
                cli->progress = LASR_PROGRESS_AUTO;
            else if (strcmp(v, "always") == 0)
                cli->progress = LASR_PROGRESS_ALWAYS;
            else if (strcmp(v, "never") == 0)
                cli->progress = LASR_PROGRESS_NEVER;
            else
                return usage_error("--progress %s: expected auto, always or never", v);
        } else if (strcmp(a, "--restart") == 0) {
            if (++i >= argc)
                return usage_error("%s needs a folder", a);
            cli->restart = argv[i];
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option '%s'", a);
        } else if (!cli->input) {
            cli->input = a;
        } else {
            return usage_error("unexpected argument '%s'", a);
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    H5dont_atexit();
    lasr_app_blas_threads();
    if (argc < 2)
        return usage_error("no command given%s", "");
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        fputs(usage, stdout);
        return 0;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("lasr %s\n", LASR_VERSION);
        return 0;
    }
    static const struct {
        const char *name;
        int (*fn)(lasr_ctx *, const lasr_cli *);
        int needs_input;
        int stoppable; /* long-running: SIGINT/SIGTERM stop it cleanly */
    } commands[] = {
        {"run", lasr_cmd_run, 1, 1},        {"check", lasr_cmd_check, 1, 0},
        {"mesh", lasr_cmd_mesh, 1, 0},      {"study", lasr_cmd_study, 1, 1},
        {"sweep", lasr_cmd_sweep, 1, 1},
        {"describe", lasr_cmd_describe, 0, 0},
    };
    lasr_cli cli;
    memset(&cli, 0, sizeof cli);
    cli.command = argv[1];
    int rc = parse_options(argc, argv, &cli);
    if (rc)
        return rc;
    for (size_t k = 0; k < sizeof commands / sizeof commands[0]; k++) {
        if (strcmp(argv[1], commands[k].name) != 0)
            continue;
        /* `lasr run --restart DIR` takes its scenario from the checkpoint */
        if (commands[k].needs_input && !cli.input && !(cli.restart && strcmp(argv[1], "run") == 0))
            return usage_error("lasr %s needs a scenario file", argv[1]);
        lasr_ctx *ctx;
        if (lasr_ctx_create(&ctx) != LASR_OK) {
            fprintf(stderr, "lasr: error: out of memory\n");
            return 3;
        }
        if (cli.quiet)
            ctx->log_level = LASR_LOG_QUIET;
        if (commands[k].stoppable && lasr_interrupt_install() != LASR_OK)
            fprintf(stderr, "lasr: warning: cannot install the SIGINT/SIGTERM handlers; "
                            "a signal will stop the run at once\n");
        rc = commands[k].fn(ctx, &cli);
        lasr_ctx_destroy(&ctx);
        return rc;
    }
    return usage_error("unknown command '%s'", argv[1]);
}
