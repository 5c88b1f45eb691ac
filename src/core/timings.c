/* timings.c — per-stage wall-clock accumulation (timings.h). */
#include "lasr/timings.h"
#include <string.h>

void lasr_timings_add(lasr_timings *t, const char *name, double seconds)
{
    if (!t)
        return;
    for (int i = 0; i < t->n; i++)
        if (strcmp(t->name[i], name) == 0) {
            t->seconds[i] += seconds;
            return;
        }
    if (t->n < LASR_TIMINGS_MAX) {
        t->name[t->n] = name;
        t->seconds[t->n] = seconds;
        t->n++;
    }
}

double lasr_timings_get(const lasr_timings *t, const char *name)
{
    for (int i = 0; t && i < t->n; i++)
        if (strcmp(t->name[i], name) == 0)
            return t->seconds[i];
    return -1.0;
}
