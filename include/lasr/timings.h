/* timings.h — per-stage wall-clock seconds reported in summary.json "timings".
 * A stage that did not run is never added, so its absence shows what was left out. */
#ifndef LASR_TIMINGS_H
#define LASR_TIMINGS_H

#define LASR_TIMINGS_MAX 32

typedef struct lasr_timings {
    int n;
    const char *name[LASR_TIMINGS_MAX]; /* static strings: "sieve", "placement", ... */
    double seconds[LASR_TIMINGS_MAX];
} lasr_timings;

/* Add `seconds` to stage `name` (created on first use). */
void lasr_timings_add(lasr_timings *t, const char *name, double seconds);
/* Seconds recorded for `name`, or -1 if the stage never ran. */
double lasr_timings_get(const lasr_timings *t, const char *name);

#endif
