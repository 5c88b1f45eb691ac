/* test_interrupt.c — the SIGINT/SIGTERM stop request (interrupt.h, src/core/interrupt.c).
 *
 * Identities checked: after lasr_interrupt_install() a signal only records its number
 * (the process lives on); the exit code is 128 + signal (130 SIGINT, 143 SIGTERM, the
 * shell convention) and lasr_status_exit_code(LASR_INTERRUPTED) returns it; the status
 * is negative (so "stop on < 0" paths propagate it) and has its name; the message of
 * lasr_interrupt_stop names the signal and the time; a second signal, in a forked
 * child, takes the default action (the child dies by that very signal). */
#define _POSIX_C_SOURCE 200809L
#include "testlib.h"

#include "lasr/context.h"
#include "lasr/interrupt.h"
#include "lasr/status.h"

#include <signal.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* Fork a child that installs the handlers and raises first then second; returns the
 * wait status. */
static int child_two_signals(int first, int second)
{
    pid_t pid = fork();
    if (pid == 0) {
        if (lasr_interrupt_install() != LASR_OK)
            _exit(10);
        raise(first);
        if (lasr_interrupt_requested() != first)
            _exit(11);
        raise(second);
        _exit(12); /* reached only if the second signal did not kill */
    }
    int st = 0;
    waitpid(pid, &st, 0);
    return st;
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

    int st = child_two_signals(SIGINT, SIGINT);
    CHECK(WIFSIGNALED(st) && WTERMSIG(st) == SIGINT);
    st = child_two_signals(SIGTERM, SIGINT);
    CHECK(WIFSIGNALED(st) && WTERMSIG(st) == SIGINT);
    st = child_two_signals(SIGINT, SIGTERM);
    CHECK(WIFSIGNALED(st) && WTERMSIG(st) == SIGTERM);
    return lasr_test_finish();
}
