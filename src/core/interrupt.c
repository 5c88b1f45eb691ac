/* interrupt.c — SIGINT/SIGTERM: record the request, let the loops stop cleanly.
 *
 * The handler stores the signal number in one lock-free atomic int (C11 7.17: lock-free
 * atomics may be used in signal handlers; a process signal may reach any thread, so two
 * handlers can run at once, and the exchange lets exactly one of them be the first).  This flag is
 * the single piece of mutable process-wide state in lasr, and it cannot be avoided:
 * a signal handler receives no user pointer, so it cannot reach a lasr_ctx.  Only the
 * handler writes it (and the test helpers clear/raise); everything else reads it.
 *
 * A second SIGINT or SIGTERM while a request is pending restores the default action
 * and re-raises the signal, so the process terminates at once (sigaction and raise
 * are async-signal-safe, POSIX.1-2008 signal-safety(7)).
 */
#define _POSIX_C_SOURCE 200809L
#include "lasr/interrupt.h"
#include "lasr/context.h"
#include "lasr/status.h"

#include <stdatomic.h>

#include <signal.h>
#include <string.h>

_Static_assert(ATOMIC_INT_LOCK_FREE == 2, "the stop flag must be a lock-free atomic");
static atomic_int interrupt_signal = 0;

static void on_signal(int sig)
{
    if (atomic_exchange(&interrupt_signal, sig) != 0) {
        struct sigaction dfl;
        memset(&dfl, 0, sizeof dfl);
        dfl.sa_handler = SIG_DFL;
        sigemptyset(&dfl.sa_mask);
        sigaction(sig, &dfl, NULL);
        raise(sig);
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
}

void lasr_interrupt_raise(int sig)
{
    if (sig == SIGINT || sig == SIGTERM)
        atomic_store(&interrupt_signal, sig);
}

int lasr_interrupt_stop(lasr_ctx *ctx, double t_days)
{
    int sig = atomic_load(&interrupt_signal);
    return lasr_error(ctx, LASR_INTERRUPTED,
                      "interrupted by %s at t = %g days; the outputs hold every completed step",
                      sig == SIGTERM ? "SIGTERM" : "SIGINT", t_days);
}
