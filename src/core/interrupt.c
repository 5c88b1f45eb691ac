/* interrupt.c — SIGINT/SIGTERM: record the request, let the loops stop cleanly.
 *
 * The handler stores the signal number in one lock-free atomic int (C11 7.17: lock-free
 * atomics may be used in signal handlers; a process signal may reach any thread, so two
 * handlers can run at once, and a compare-exchange on the arrival time lets exactly one of
 * them be the first).  This flag, its arrival time and the registered output folder are
 * the only process-wide state in lasr, and they cannot be avoided: a signal handler
 * receives no user pointer, so it cannot reach a lasr_ctx.
 *
 * Signals within STOP_WINDOW_NS of the first count as one: `timeout` and batch schedulers
 * signal both the process and its process group, so one stop arrives as two SIGTERMs
 * microseconds apart (GNU timeout: kill(child) then kill(0) unless --foreground), which
 * must not take the immediate-exit path.  A later SIGINT or SIGTERM while a request is
 * pending is a second stop: the handler writes a minimal summary.json into the registered
 * output folder (unless one is there), removes that folder's temporary output files, and
 * restores the default action and re-raises, so the process terminates at once.  Only
 * async-signal-safe calls are used there (clock_gettime, open, write, close, rename,
 * unlink, access, sigaction, raise: POSIX.1-2008 signal-safety(7)); the paths and the
 * summary text are prepared when the folder is registered.
 */
#define _POSIX_C_SOURCE 200809L
#include "lasr/interrupt.h"
#include "lasr/context.h"
#include "lasr/status.h"

#include <stdatomic.h>

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifndef LASR_VERSION
#define LASR_VERSION "unknown"
#endif

_Static_assert(ATOMIC_INT_LOCK_FREE == 2, "the stop flag must be a lock-free atomic");
_Static_assert(ATOMIC_LLONG_LOCK_FREE == 2, "the arrival time must be a lock-free atomic");
static atomic_int interrupt_signal = 0;
static atomic_llong first_ns = 0; /* arrival of the pending request (CLOCK_MONOTONIC), 0: none */
#define STOP_WINDOW_NS 1000000000LL

/* Temporary files of lasr's outputs (written as <name>.tmp and renamed, or result.h5.pub
 * while result.h5 is republished): a stop at once and a new start remove them. */
const char *const lasr_output_tmp_names[] = {
    "summary.json.tmp", "result.h5.tmp", "result.h5.pub", "checkpoint.h5.tmp", "result.xdmf.tmp",
    "result_facets.xdmf.tmp", "result_particles.xdmf.tmp", "series.gp.tmp", "mesh.h5.tmp",
    "mesh.xdmf.tmp", "mesh_particles.xdmf.tmp", "mesh_facets.xdmf.tmp", "study.gp.tmp",
    "sweep.csv.tmp", "arrhenius.csv.tmp", NULL};
#define N_TMP (sizeof lasr_output_tmp_names / sizeof lasr_output_tmp_names[0] - 1)
#define PATH_MAX_LEN 4200

/* The registered output folder, prepared for the handler. */
static char tmp_paths[N_TMP][PATH_MAX_LEN];
static char summary_path[PATH_MAX_LEN], summary_tmp[PATH_MAX_LEN];
static char summary_text[2][512]; /* [0] SIGINT, [1] SIGTERM */
static size_t summary_len[2];
static atomic_int outdir_set = 0;

static long long now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

/* The immediate exit: minimal summary.json (if none), no temporary files. */
static void stop_at_once(int sig)
{
    if (atomic_load(&outdir_set)) {
        const int k = sig == SIGTERM;
        if (access(summary_path, F_OK) != 0) {
            int fd = open(summary_tmp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd >= 0) {
                ssize_t w = write(fd, summary_text[k], summary_len[k]);
                close(fd);
                if (w == (ssize_t)summary_len[k])
                    rename(summary_tmp, summary_path);
            }
        }
        for (size_t i = 0; i < N_TMP; i++)
            unlink(tmp_paths[i]);
    }
    struct sigaction dfl;
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, NULL);
    raise(sig);
}

static void on_signal(int sig)
{
    const long long t = now_ns();
    long long expected = 0;
    if (atomic_compare_exchange_strong(&first_ns, &expected, t)) {
        atomic_store(&interrupt_signal, sig);
        return;
    }
    if (t - expected < STOP_WINDOW_NS)
        return; /* the same stop, delivered twice (process and process group) */
    stop_at_once(sig);
}

void lasr_interrupt_set_outdir(const char *dir)
{
    atomic_store(&outdir_set, 0);
    for (size_t i = 0; i < N_TMP; i++)
        snprintf(tmp_paths[i], sizeof tmp_paths[i], "%s/%s", dir, lasr_output_tmp_names[i]);
    snprintf(summary_path, sizeof summary_path, "%s/summary.json", dir);
    snprintf(summary_tmp, sizeof summary_tmp, "%s/summary.json.tmp", dir);
    for (int k = 0; k < 2; k++) {
        const char *name = k ? "SIGTERM" : "SIGINT";
        int n = snprintf(summary_text[k], sizeof summary_text[k],
                         "{\n  \"status\": \"interrupted\",\n  \"message\": \"stopped at once by a second %s; "
                         "series.csv holds the rows written, result.h5 the steps of the last checkpoint (if any)\",\n"
                         "  \"signal\": \"%s\",\n  \"lasr_version\": \"%s\"\n}\n",
                         name, name, LASR_VERSION);
        summary_len[k] = n > 0 && (size_t)n < sizeof summary_text[k] ? (size_t)n : 0;
    }
    atomic_store(&outdir_set, 1);
}

void lasr_remove_stale_tmp(const char *dir)
{
    char path[PATH_MAX_LEN];
    for (int i = 0; lasr_output_tmp_names[i]; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, lasr_output_tmp_names[i]);
        unlink(path);
    }
}

int lasr_interrupt_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    /* Block the other stop signal while the handler runs so the "second signal"
     * test in on_signal sees a consistent flag. */
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    sa.sa_flags = SA_RESTART;
    if (sigaction(SIGINT, &sa, NULL) != 0 || sigaction(SIGTERM, &sa, NULL) != 0)
        return LASR_ERR_INTERNAL;
    return LASR_OK;
}

int lasr_interrupt_requested(void)
{
    return atomic_load(&interrupt_signal);
}

int lasr_interrupt_exit_code(void)
{
    int sig = atomic_load(&interrupt_signal);
    return 128 + (sig ? sig : SIGINT);
}

void lasr_interrupt_clear(void)
{
    atomic_store(&interrupt_signal, 0);
    atomic_store(&first_ns, 0);
}

void lasr_interrupt_raise(int sig)
{
    if (sig == SIGINT || sig == SIGTERM) {
        atomic_store(&first_ns, now_ns());
        atomic_store(&interrupt_signal, sig);
    }
}

int lasr_interrupt_stop(lasr_ctx *ctx, double t_days)
{
    int sig = atomic_load(&interrupt_signal);
    return lasr_error(ctx, LASR_INTERRUPTED,
                      "interrupted by %s at t = %g days; the outputs hold every completed step",
                      sig == SIGTERM ? "SIGTERM" : "SIGINT", t_days);
}
