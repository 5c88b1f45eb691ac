/* test_interrupt.c — the SIGINT/SIGTERM stop request (interrupt.h, src/core/interrupt.c).
 *
 * Identities checked: after lasr_interrupt_install() a signal only records its number
 * (the process lives on); the exit code is 128 + signal (130 SIGINT, 143 SIGTERM, the
 * shell convention) and lasr_status_exit_code(LASR_INTERRUPTED) returns it; the status
 * is negative (so "stop on < 0" paths propagate it) and has its name; the message of
 * lasr_interrupt_stop names the signal and the time; in a forked child a second signal
 * within a second of the first is the same stop (the child lives on), a second signal
 * after that takes the default action (the child dies by that very signal) and leaves in
 * the registered output folder a minimal summary.json naming it and no temporary file. */
#define _POSIX_C_SOURCE 200809L
#include "testlib.h"

#include "lasr/context.h"
#include "lasr/interrupt.h"
#include "lasr/status.h"

#include <signal.h>
#include <stdio.h>
#include <time.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* Fork a child that installs the handlers, registers dir as its output folder (with a
 * stale result.h5.tmp in it), raises first, waits delay_ms, then raises second; returns
 * the wait status. */
static int child_two_signals(int first, int second, int delay_ms, const char *dir)
{
    pid_t pid = fork();
    if (pid == 0) {
        if (lasr_interrupt_install() != LASR_OK)
            _exit(10);
        char tmp[4200];
        snprintf(tmp, sizeof tmp, "%s/result.h5.tmp", dir);
        FILE *f = fopen(tmp, "w");
        if (f)
            fclose(f);
        lasr_interrupt_set_outdir(dir);
        raise(first);
        if (lasr_interrupt_requested() != first)
            _exit(11);
        struct timespec ts = {delay_ms / 1000, (long)(delay_ms % 1000) * 1000000L};
        nanosleep(&ts, NULL);
        raise(second);
        _exit(12); /* reached only if the second signal did not kill */
    }
    int st = 0;
    waitpid(pid, &st, 0);
    return st;
}

/* The minimal summary.json of a stop at once names the signal; no temporary file left. */
static void check_minimal_summary(const char *dir, const char *sig)
{
    char path[4200], text[2048] = "";
    snprintf(path, sizeof path, "%s/summary.json", dir);
    FILE *f = fopen(path, "r");
    CHECK(f != NULL);
    if (f) {
        size_t n = fread(text, 1, sizeof text - 1, f);
        text[n] = '\0';
        fclose(f);
    }
    char want[64];
    snprintf(want, sizeof want, "\"signal\": \"%s\"", sig);
    CHECK(strstr(text, "\"status\": \"interrupted\"") != NULL && strstr(text, want) != NULL);
    snprintf(path, sizeof path, "%s/result.h5.tmp", dir);
    CHECK(access(path, F_OK) != 0);
    snprintf(path, sizeof path, "%s/summary.json", dir);
    unlink(path);
}

int main(void)
{
    CHECK(LASR_INTERRUPTED < 0);
    CHECK(strcmp(lasr_status_name(LASR_INTERRUPTED), "LASR_INTERRUPTED") == 0);

    CHECK(lasr_interrupt_install() == LASR_OK);
    CHECK(lasr_interrupt_install() == LASR_OK); /* idempotent */
    CHECK(lasr_interrupt_requested() == 0);
    CHECK(lasr_interrupt_exit_code() == 130); /* no signal recorded: the SIGINT code */

    raise(SIGINT); /* handled synchronously for a raise() in a single thread */
    CHECK(lasr_interrupt_requested() == SIGINT);
    CHECK(lasr_interrupt_exit_code() == 128 + SIGINT);
    CHECK(lasr_status_exit_code(LASR_INTERRUPTED) == 130);
    CHECK(lasr_status_exit_code(LASR_ERR_IO) == 4); /* the others unchanged */

    lasr_ctx *ctx = NULL;
    CHECK(lasr_ctx_create(&ctx) == LASR_OK);
    CHECK(lasr_interrupt_stop(ctx, 12.5) == LASR_INTERRUPTED);
    CHECK(ctx->status == LASR_INTERRUPTED);
    CHECK(strstr(ctx->message, "SIGINT") != NULL);
    CHECK(strstr(ctx->message, "t = 12.5 days") != NULL);
    lasr_ctx_destroy(&ctx);

    lasr_interrupt_clear();
    CHECK(lasr_interrupt_requested() == 0);
    lasr_interrupt_raise(SIGTERM);
    CHECK(lasr_interrupt_requested() == SIGTERM);
    CHECK(lasr_status_exit_code(LASR_INTERRUPTED) == 143);
    lasr_interrupt_clear();
    lasr_interrupt_raise(SIGKILL); /* not a stop signal: ignored */
    CHECK(lasr_interrupt_requested() == 0);

    const char *dir = lasr_test_tmpdir();
    /* within the one-second window: the same stop (the child lives on to its _exit(12)) */
    int st = child_two_signals(SIGTERM, SIGTERM, 50, dir);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 12);
    st = child_two_signals(SIGINT, SIGTERM, 0, dir);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 12);
    /* after it: the second signal's default action, with the minimal summary */
    st = child_two_signals(SIGINT, SIGINT, 1100, dir);
    CHECK(WIFSIGNALED(st) && WTERMSIG(st) == SIGINT);
    check_minimal_summary(dir, "SIGINT");
    st = child_two_signals(SIGTERM, SIGINT, 1100, dir);
    CHECK(WIFSIGNALED(st) && WTERMSIG(st) == SIGINT);
    check_minimal_summary(dir, "SIGINT");
    st = child_two_signals(SIGINT, SIGTERM, 1100, dir);
    CHECK(WIFSIGNALED(st) && WTERMSIG(st) == SIGTERM);
    check_minimal_summary(dir, "SIGTERM");
    return lasr_test_finish();
}
