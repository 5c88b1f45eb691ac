/* cmd_sweep.c — `lasr sweep SWEEP.yaml -o DIR [-j N] [--set ...]`: run every variant of
 * a sweep file (sweep.h) into DIR/<variant-id>/ through the same path as `lasr run`
 * (lasr_app_run_one), then collect DIR/sweep.csv, DIR/summary.json and DIR/sweep.png.
 *
 * Execution, all three producing the same sweep.csv (it is built from the folders):
 *  - serial (-j 1, the default): variants run one after the other inside this process
 *    (no process start per variant: the fast path for thousands of chemistry points);
 *  - -j N: a fork()ed child per variant, at most N at once, the next variant starting
 *    as soon as one ends (a crash or abort in a variant kills only its child);
 *  - under mpirun (built with MPI, OMPI_COMM_WORLD_SIZE/PMI_SIZE > 1): dynamic
 *    assignment — every rank asks rank 0 for the next index when it is free.  Rank 0 works
 *    too; a helper thread of rank 0 answers the requests (MPI_THREAD_SERIALIZED: only
 *    that thread calls MPI while variants run).  DIR must be a folder that every rank
 *    sees (one machine, or a shared filesystem); -j is ignored under MPI.
 * MPI is initialised only here, and only when launched by mpirun, so that no other
 * command touches it.
 * Resume: a variant whose folder holds summary.json with status ok is skipped; any other
 * (failed, unfinished, never started) is run again.
 * outputs: table (chemistry-only sweeps) skips all of the above: rank 0 integrates every
 * variant in-process into sweep.csv/curves.csv (lasr_sweep_run_table); -j and other
 * ranks are not used.
 * Exit code: 2 for a bad sweep file, base scenario or options (nothing written); 4 if
 * the results cannot be written; otherwise 0 when every variant is ok, else 3.
 * SIGINT/SIGTERM (interrupt.h): no further variant starts, the running ones stop after
 * their current step (-j N: each child is in its own process group, so a terminal's
 * Ctrl-C reaches only this process, which forwards the signal once to every child),
 * the results so far are collected, and the exit code is 128 + signal; `lasr sweep`
 * again resumes (an interrupted variant is not ok, so it runs again).
 */
#include "cli.h"
#include "lasr/interrupt.h"
#include "lasr/scenario.h"
#include "lasr/sweep.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#ifdef LASR_HAVE_MPI
#include <mpi.h>
#include <pthread.h>
#include <stdatomic.h>
#include <time.h>
#endif

typedef struct sweep_run {
    const lasr_sweep *sw;
    const lasr_cli *cli;
    const char *dir;
    char *todo;      /* 1 = the variant must run (not already ok) */
} sweep_run;

static int vdir_of(const sweep_run *r, int i, char *buf, size_t size)
{
    int n = snprintf(buf, size, "%s/%s", r->dir, r->sw->v[i].id);
    return n > 0 && (size_t)n < size ? 0 : -1;
}

/* Run variant i in this process; returns its exit code. */
static int run_variant(const sweep_run *r, int i)
{
    const lasr_sweep_variant *v = &r->sw->v[i];
    char vdir[4200];
    if (vdir_of(r, i, vdir, sizeof vdir))
        return 2;
    lasr_ctx *ctx;
    if (lasr_ctx_create(&ctx) != LASR_OK)
        return 3;
    ctx->log_level = LASR_LOG_QUIET;
    /* The folder exists even for a variant refused at validation, to hold its record. */
    if (mkdir(vdir, 0755) != 0 && errno != EEXIST) {
        fprintf(stderr, "lasr: sweep: %s: cannot create the folder: %s\n", vdir, strerror(errno));
        lasr_ctx_destroy(&ctx);
        return 4;
    }
    lasr_sweep_clear_status(vdir);
    int n = v->n_set + r->cli->n_set;
    char **set = malloc((size_t)(n + 1) * sizeof *set);
    if (!set) {
        lasr_ctx_destroy(&ctx);
        return 3;
    }
    for (int k = 0; k < v->n_set; k++)
        set[k] = v->set[k];
    for (int k = 0; k < r->cli->n_set; k++)
        set[v->n_set + k] = r->cli->set[k];
    double t0 = lasr_wtime();
    int code = lasr_app_run_one(ctx, r->sw->base, n, set, vdir, 1);
    double wall = lasr_wtime() - t0;
    free(set);
    const char *msg = code ? (ctx->message[0] ? ctx->message : "failed") : "";
    if (code)
        fprintf(stderr, "lasr: sweep: %s: error (exit code %d): %s\n", v->id, code, msg);
    lasr_ctx *ctx2;
    if (lasr_ctx_create(&ctx2) == LASR_OK) {
        if (lasr_sweep_write_status(ctx2, vdir, code, msg, wall) != LASR_OK)
            fprintf(stderr, "lasr: sweep: %s\n", ctx2->message);
        lasr_ctx_destroy(&ctx2);
    }
    lasr_ctx_destroy(&ctx);
    return code;
}

static void run_serial(const sweep_run *r)
{
    for (int i = 0; i < r->sw->n_variants && !lasr_interrupt_requested(); i++)
        if (r->todo[i])
            run_variant(r, i);
}

/* A child per variant, at most `jobs` alive. */
static int run_forked(const sweep_run *r, int jobs)
{
    int n = r->sw->n_variants, next = 0, alive = 0, forwarded = 0;
    pid_t *pids = calloc((size_t)jobs, sizeof *pids);
    int *which = calloc((size_t)jobs, sizeof *which);
    if (!pids || !which) {
        free(pids), free(which);
        return -1;
    }
    for (;;) {
        while (alive < jobs && !lasr_interrupt_requested()) {
            while (next < n && !r->todo[next])
                next++;
            if (next >= n)
                break;
            fflush(stdout);
            fflush(stderr);
            pid_t pid = fork();
            if (pid < 0) {
                if (alive == 0) { /* cannot fork at all: carry on in this process */
                    run_variant(r, next++);
                    continue;
                }
                break;
            }
            if (pid == 0) {
                setpgid(0, 0);
                _exit(run_variant(r, next));
            }
            setpgid(pid, pid); /* also here: the child may not have run yet */
            int slot = 0;
            while (pids[slot])
                slot++;
            pids[slot] = pid;
            which[slot] = next++;
            alive++;
        }
        if (alive == 0)
            break;
        int st;
        /* Polled, not a blocking wait(): SA_RESTART would resume wait() after a signal,
         * and the stop request must reach the children while they run. */
        pid_t pid = waitpid(-1, &st, WNOHANG);
        if (pid == 0) {
            if (lasr_interrupt_requested() && !forwarded) {
                for (int s = 0; s < jobs; s++)
                    if (pids[s])
                        kill(pids[s], lasr_interrupt_requested());
                forwarded = 1;
            }
            usleep(20000);
            continue;
        }
        if (pid < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        for (int s = 0; s < jobs; s++) {
            if (pids[s] != pid)
                continue;
            pids[s] = 0;
            alive--;
            if (WIFSIGNALED(st)) {
                /* The child could not record its end: do it for it. */
                char vdir[4200], msg[128];
                snprintf(msg, sizeof msg, "the variant's process was killed by signal %d (%s)", WTERMSIG(st),
                         strsignal(WTERMSIG(st)));
                fprintf(stderr, "lasr: sweep: %s: %s\n", r->sw->v[which[s]].id, msg);
                lasr_ctx *ctx;
                if (vdir_of(r, which[s], vdir, sizeof vdir) == 0 && lasr_ctx_create(&ctx) == LASR_OK) {
                    lasr_sweep_write_status(ctx, vdir, 128 + WTERMSIG(st), msg, 0.0);
                    lasr_ctx_destroy(&ctx);
                }
            }
        }
    }
    free(pids);
    free(which);
    return 0;
}

/* ---- MPI ------------------------------------------------------------------------ */

/* Size of the MPI job this process was launched in by mpirun, or 0. */
static int launched_size(void)
{
    const char *e = getenv("OMPI_COMM_WORLD_SIZE");
    if (!e)
        e = getenv("PMI_SIZE");
    return e ? atoi(e) : 0;
}

#ifdef LASR_HAVE_MPI
enum { TAG_REQUEST = 71, TAG_INDEX = 72 };

typedef struct mpi_share {
    const sweep_run *r;
    atomic_int next;   /* next variant index to hand out */
    int size;
} mpi_share;

static int take_next(mpi_share *m)
{
    for (;;) {
        int i = atomic_fetch_add(&m->next, 1);
        if (i >= m->r->sw->n_variants)
            return -1;
        if (m->r->todo[i])
            return i;
    }
}

/* Rank 0's helper thread: answer every request with the next index (−1 when none is
 * left) until every other rank has been told to stop.  It polls with MPI_Test and a
 * short sleep rather than a blocking receive, which would spin a core away from the
 * variants. */
static void *serve(void *arg)
{
    mpi_share *m = arg;
    int stopped = 0;
    while (stopped < m->size - 1) {
        int dummy, done = 0;
        MPI_Request req;
        MPI_Status st;
        MPI_Irecv(&dummy, 1, MPI_INT, MPI_ANY_SOURCE, TAG_REQUEST, MPI_COMM_WORLD, &req);
        while (!done) {
            MPI_Test(&req, &done, &st);
            if (!done)
                nanosleep(&(struct timespec){0, 200000}, NULL);
        }
        int idx = take_next(m);
        MPI_Send(&idx, 1, MPI_INT, st.MPI_SOURCE, TAG_INDEX, MPI_COMM_WORLD);
        if (idx < 0)
            stopped++;
    }
    return NULL;
}

static void run_mpi(const sweep_run *r, int rank, int size, int threaded)
{
    if (rank == 0) {
        mpi_share m = {.r = r, .size = size};
        atomic_init(&m.next, 0);
        pthread_t th;
        int have_thread = threaded && pthread_create(&th, NULL, serve, &m) == 0;
        if (!have_thread) {
            serve(&m); /* rank 0 only hands out indices */
            return;
        }
        int i;
        while ((i = take_next(&m)) >= 0)
            run_variant(r, i);
        pthread_join(th, NULL);
        return;
    }
    for (;;) {
        int dummy = 0, idx;
        MPI_Send(&dummy, 1, MPI_INT, 0, TAG_REQUEST, MPI_COMM_WORLD);
        MPI_Recv(&idx, 1, MPI_INT, 0, TAG_INDEX, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (idx < 0)
            break;
        run_variant(r, idx);
    }
}
#endif

/* ---- the command ---------------------------------------------------------------- */

static int mkdir_p(const char *dir)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", dir);
    for (char *p = buf + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            if (mkdir(buf, 0755) != 0 && errno != EEXIST)
                return -1;
            *p = '/';
        }
    return mkdir(buf, 0755) != 0 && errno != EEXIST ? -1 : 0;
}

/* Everything up to the output folder: parse, check the base with the common overrides. */
static int prepare(lasr_ctx *ctx, const lasr_cli *cli, lasr_sweep **sw, char *dir, size_t size)
{
    int rc = lasr_sweep_load(ctx, cli->input, cli->n_set, cli->set, sw);
    if (rc != LASR_OK)
        return rc;
    /* The base with the sweep's `set` and --set must load: a mistake there would fail
     * every variant, so it is reported before anything is written. */
    const lasr_sweep_variant *v0 = &(*sw)->v[0];
    int n_common = 0;
    while (n_common < v0->n_set) {
        int swept = 0;
        for (int k = 0; k < (*sw)->n_keys && !swept; k++) {
            size_t l = strlen((*sw)->keys[k]);
            swept = strncmp(v0->set[n_common], (*sw)->keys[k], l) == 0 && v0->set[n_common][l] == '=';
        }
        if (swept)
            break;
        n_common++;
    }
    int n = n_common + cli->n_set;
    char **set = malloc((size_t)(n + 1) * sizeof *set);
    if (!set)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    for (int k = 0; k < n_common; k++)
        set[k] = v0->set[k];
    for (int k = 0; k < cli->n_set; k++)
        set[n_common + k] = cli->set[k];
    lasr_scenario *s = NULL;
    rc = lasr_scenario_load(ctx, (*sw)->base, n, set, &s);
    free(set);
    lasr_scenario_destroy(&s);
    if (rc != LASR_OK)
        return rc;
    if (cli->outdir)
        snprintf(dir, size, "%s", cli->outdir);
    else
        snprintf(dir, size, "out/%s", (*sw)->name);
    return LASR_OK;
}

/* Exit code of a finished sweep (0 all ok, 3 some variant failed) with its one-line report;
 * a status error is printed and mapped as for any command. */
static int report(lasr_ctx *ctx, const lasr_cli *cli, const char *dir, double t0, int rc,
                  const lasr_sweep_totals *tot)
{
    if (rc != LASR_OK)
        return lasr_cli_fail(ctx, rc);
    int code = tot->n_failed || tot->n_not_run ? 3 : 0;
    if (!cli->quiet || code)
        printf("lasr sweep: %s -> %s: %d ok, %d failed%s (%.2f s)\n", cli->input, dir, tot->n_ok,
               tot->n_failed + tot->n_not_run, code ? " (see sweep.csv)" : "", lasr_wtime() - t0);
    return code;
}

/* Under MPI every rank leaves with rank 0's exit code. */
static void finish_ranks(int size, int *code)
{
#ifdef LASR_HAVE_MPI
    if (size > 1) {
        MPI_Bcast(code, 1, MPI_INT, 0, MPI_COMM_WORLD);
        MPI_Finalize();
    }
#else
    (void)size;
    (void)code;
#endif
}

int lasr_cmd_sweep(lasr_ctx *ctx, const lasr_cli *cli)
{
    double t0 = lasr_wtime();
    int size = launched_size(), rank = 0, threaded = 0;
    if (size > 1) {
#ifdef LASR_HAVE_MPI
        int provided = 0;
        MPI_Init_thread(NULL, NULL, MPI_THREAD_SERIALIZED, &provided);
        threaded = provided >= MPI_THREAD_SERIALIZED;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
#else
        lasr_error(ctx, LASR_ERR_INPUT, "launched by mpirun with %d processes, but this lasr was built "
                   "without MPI; run it without mpirun (use -j N) or rebuild with MPI", size);
        return lasr_cli_fail(ctx, LASR_ERR_INPUT);
#endif
    }
    lasr_sweep *sw = NULL;
    char dir[4096];
    int rc = prepare(ctx, cli, &sw, dir, sizeof dir);
    if (rc == LASR_OK && rank == 0 && mkdir_p(dir) != 0)
        rc = lasr_error(ctx, LASR_ERR_IO, "-o %s: cannot create the output folder: %s", dir, strerror(errno));
#ifdef LASR_HAVE_MPI
    if (size > 1) { /* every rank must agree before any of them runs a variant */
        int bad = rc != LASR_OK, any;
        MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        if (any && rc == LASR_OK)
            rc = lasr_error(ctx, LASR_ERR_IO, "another rank could not start the sweep");
    }
#endif
    if (rc != LASR_OK) {
        lasr_sweep_destroy(&sw);
        int code = rank == 0 ? lasr_cli_fail(ctx, rc) : lasr_status_exit_code(rc);
#ifdef LASR_HAVE_MPI
        if (size > 1)
            MPI_Finalize();
#endif
        return code;
    }
    if (sw->table) { /* the in-process fast path: one process, no folders (sweep.h) */
        int code = 0;
        if (rank == 0) {
            if (!cli->quiet)
                printf("lasr sweep: %s: %d variants, outputs: table (in this process)\n", cli->input, sw->n_variants);
            lasr_sweep_totals tot;
            rc = lasr_sweep_run_table(ctx, sw, cli->n_set, cli->set, dir, t0, 1, &tot);
            code = report(ctx, cli, dir, t0, rc, &tot);
        }
        finish_ranks(size, &code);
        lasr_sweep_destroy(&sw);
        return code;
    }
    sweep_run r = {sw, cli, dir, calloc((size_t)sw->n_variants, 1)};
    int n_todo = 0;
    for (int i = 0; r.todo && i < sw->n_variants; i++) {
        char vdir[4200];
        r.todo[i] = vdir_of(&r, i, vdir, sizeof vdir) == 0 && !lasr_sweep_variant_done(vdir);
        n_todo += r.todo[i];
    }
    if (!r.todo) {
        lasr_sweep_destroy(&sw);
        return lasr_cli_fail(ctx, lasr_error(ctx, LASR_ERR_NOMEM, "out of memory"));
    }
    int jobs = cli->jobs > 0 ? cli->jobs : 1;
    if (rank == 0 && !cli->quiet)
        printf("lasr sweep: %s: %d variants, %d to run (%d already done), %s\n", cli->input, sw->n_variants,
               n_todo, sw->n_variants - n_todo,
               size > 1 ? "MPI ranks" : jobs > 1 ? "local processes" : "in this process");
    fflush(stdout);
#ifdef LASR_HAVE_MPI
    if (size > 1) {
        run_mpi(&r, rank, size, threaded);
        MPI_Barrier(MPI_COMM_WORLD);
    } else
#endif
    if (jobs > 1)
        run_forked(&r, jobs);
    else
        run_serial(&r);
    int code = 0;
    if (rank == 0) {
        lasr_sweep_totals tot;
        rc = lasr_sweep_collect(ctx, sw, dir, lasr_wtime() - t0, n_todo, sw->n_variants - n_todo, 1, &tot);
        code = report(ctx, cli, dir, t0, rc, &tot);
        if (lasr_interrupt_requested() && (code == 0 || code == 3)) {
            fprintf(stderr, "lasr: sweep interrupted by %s; run the same command again to resume\n",
                    lasr_interrupt_requested() == SIGTERM ? "SIGTERM" : "SIGINT");
            code = lasr_interrupt_exit_code();
        }
    }
    finish_ranks(size, &code);
    free(r.todo);
    lasr_sweep_destroy(&sw);
    return code;
}
