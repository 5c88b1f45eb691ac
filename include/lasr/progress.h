/* progress.h — progress indication of long runs.
 * On a terminal (mode auto) or with mode always: one self-rewriting line on stderr
 * "[#####.....]  123.4 / 365 d  step 57  ETA 0:12".  Otherwise (or --quiet off-terminal)
 * a plain log line at most every few seconds.  --quiet suppresses everything. */
#ifndef LASR_PROGRESS_H
#define LASR_PROGRESS_H

typedef enum { LASR_PROGRESS_AUTO = 0, LASR_PROGRESS_ALWAYS, LASR_PROGRESS_NEVER } lasr_progress_mode;

typedef struct lasr_progress {
    lasr_progress_mode mode;
    int quiet;
    int bar;            /* resolved: 1 = bar, 0 = plain lines */
    double t_start, t_last_print;
    int printed;
} lasr_progress;

void lasr_progress_init(lasr_progress *p, lasr_progress_mode mode, int quiet);
/* t and t_end in simulated days, step = steps taken so far. NULL-safe. */
void lasr_progress_update(lasr_progress *p, double t_days, double t_end_days, long step);
/* End the bar line. NULL-safe. */
void lasr_progress_finish(lasr_progress *p);

#endif
