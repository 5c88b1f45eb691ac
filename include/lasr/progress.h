/* progress.h — progress indication of long runs.
 * On a terminal (mode auto) or with mode always: one self-rewriting line on stderr
 * "[#####.....]  123.4 / 365 d  step 57  ETA 0:12".  Otherwise (or --quiet off-terminal)
 * a plain log line at most every few seconds.  --quiet suppresses everything.
 * ETA: the remaining simulated days at the wall-time rate measured over the last
 * minute or so (a sample of (wall, day) at most every 4 s, the oldest of
 * LASR_PROGRESS_RATE_SAMPLES kept), not the average since the start: a coupled run with the cracking
 * law slows down as cracks spread, and the recent rate follows that. */
#ifndef LASR_PROGRESS_H
#define LASR_PROGRESS_H

typedef enum { LASR_PROGRESS_AUTO = 0, LASR_PROGRESS_ALWAYS, LASR_PROGRESS_NEVER } lasr_progress_mode;

#define LASR_PROGRESS_RATE_SAMPLES 16

typedef struct lasr_progress {
    lasr_progress_mode mode;
    int quiet;
    int bar;            /* resolved: 1 = bar, 0 = plain lines */
    double t_start, t_last_print;
    int printed;
    /* ring of (wall s, simulated day) samples for the ETA's rate */
    double s_wall[LASR_PROGRESS_RATE_SAMPLES], s_day[LASR_PROGRESS_RATE_SAMPLES];
    int s_n, s_next;
} lasr_progress;

void lasr_progress_init(lasr_progress *p, lasr_progress_mode mode, int quiet);
/* t and t_end in simulated days, step = steps taken so far. NULL-safe. */
void lasr_progress_update(lasr_progress *p, double t_days, double t_end_days, long step);
/* The ETA in wall seconds at wall time `now` and simulated day t of t_end, from the
 * recent rate (banner); records the sample.  < 0 while no rate is known yet (fewer than
 * two samples).  Called by lasr_progress_update; public for its unit test. */
double lasr_progress_eta(lasr_progress *p, double now, double t, double t_end);
/* End the bar line. NULL-safe. */
void lasr_progress_finish(lasr_progress *p);

#endif
