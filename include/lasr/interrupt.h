/* interrupt.h — stop a run cleanly on SIGINT / SIGTERM (issue 8).
 *
 * lasr_interrupt_install() replaces the default action of SIGINT and SIGTERM by a
 * handler that only records the signal.  Long loops (the coupled and chemistry-only
 * runners, studies, sweeps) poll lasr_interrupt_requested() between steps; when it is
 * non-zero they finish the current step, write their outputs as usual with
 * summary "status": "interrupted", and return LASR_INTERRUPTED.  The process then
 * exits with 128 + signal number (130 for SIGINT, 143 for SIGTERM), as shells expect
 * (lasr_status_exit_code(LASR_INTERRUPTED) returns that code).
 *
 * Signals within one second of the first count as one (`timeout` and batch schedulers
 * send a stop to the process and to its process group).  A second signal after that,
 * while the first is being honoured, takes the default action at once (the process
 * dies), so a stuck run can always be stopped with a second Ctrl-C; it still leaves a
 * minimal summary.json and no temporary files in the registered output folder.
 *
 * Typical use in a loop:
 *     for (step...) {
 *         ... advance one step, write its outputs ...
 *         if (lasr_interrupt_requested()) { rc = lasr_interrupt_stop(ctx, t); break; }
 *     }
 * and after the loop the runner writes its fields/summary keys as at a normal end
 * (rc == LASR_INTERRUPTED is not a failure of the outputs).  The caller that writes
 * summary.json sets "status": "interrupted" (not "failed") for LASR_INTERRUPTED and
 * keeps ctx->message as "message".
 */
#ifndef LASR_INTERRUPT_H
#define LASR_INTERRUPT_H

/* Install the SIGINT/SIGTERM handlers (sigaction, SA_RESTART so that interrupted
 * reads and writes resume).  Idempotent.  Returns 0, or LASR_ERR_INTERNAL if sigaction
 * fails. */
int lasr_interrupt_install(void);

/* 0 while no signal arrived, else the signal number (SIGINT or SIGTERM).
 * Async-signal-safe; costs one load, so it may be polled every step. */
int lasr_interrupt_requested(void);

/* Process exit code of an interrupted run: 128 + the signal number, 130 if none was
 * recorded (a caller returned LASR_INTERRUPTED for another reason). */
int lasr_interrupt_exit_code(void);

struct lasr_ctx;
/* Record "interrupted by SIGINT at t = <t_days> days; outputs hold every completed
 * step" in ctx (first error wins, lasr_error) and return LASR_INTERRUPTED. */
int lasr_interrupt_stop(struct lasr_ctx *ctx, double t_days);

/* Register the output folder of the run in this process: a stop at once (a second
 * signal, more than a second after the first) then writes DIR/summary.json with status
 * "interrupted" and the signal, if there is none yet, and removes DIR's temporary output
 * files (lasr_output_tmp_names).  Call before the run starts writing. */
void lasr_interrupt_set_outdir(const char *dir);
/* Remove the temporary output files a killed run may have left in dir (a new start). */
void lasr_remove_stale_tmp(const char *dir);
/* The temporary files of lasr's outputs, NULL-terminated. */
extern const char *const lasr_output_tmp_names[];

/* Forget a recorded signal (tests).  Does not uninstall the handlers. */
void lasr_interrupt_clear(void);

/* Record a request without a signal, as if `sig` had arrived (tests; and a parent that
 * learns of a stop by other means).  sig must be SIGINT or SIGTERM, else ignored. */
void lasr_interrupt_raise(int sig);

#endif
