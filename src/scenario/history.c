/* history.c — evaluation of environment histories (schema.h, lasr_history):
 * constant; piecewise linear through (t_k, v_k), held constant outside [t_0, t_n−1];
 * seasonal sinusoid v(t) = mean + amplitude·sin(2π (t − phase)/period). */
#include "lasr/schema.h"
#include <math.h>

static int segment(const lasr_history *h, double t)
{
    /* Binary search for k with t_k <= t < t_{k+1}. */
    int lo = 0, hi = h->n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (h->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

double lasr_history_eval(const lasr_history *h, double t)
{
    switch (h->kind) {
    case LASR_HIST_CONST:
        return h->value;
    case LASR_HIST_SINE:
        return h->mean + h->amplitude * sin(2.0 * M_PI * (t - h->phase_days) / h->period_days);
    case LASR_HIST_TABLE:
        if (h->n == 1 || t <= h->t[0])
            return h->v[0];
        if (t >= h->t[h->n - 1])
            return h->v[h->n - 1];
        {
            int k = segment(h, t);
            double w = (t - h->t[k]) / (h->t[k + 1] - h->t[k]);
            return (1.0 - w) * h->v[k] + w * h->v[k + 1];
        }
    }
    return NAN;
}

double lasr_history_slope(const lasr_history *h, double t)
{
    switch (h->kind) {
    case LASR_HIST_CONST:
        return 0.0;
    case LASR_HIST_SINE:
        return h->amplitude * 2.0 * M_PI / h->period_days *
               cos(2.0 * M_PI * (t - h->phase_days) / h->period_days);
    case LASR_HIST_TABLE:
        if (h->n == 1 || t < h->t[0] || t >= h->t[h->n - 1])
            return 0.0;
        {
            int k = segment(h, t);
            return (h->v[k + 1] - h->v[k]) / (h->t[k + 1] - h->t[k]);
        }
    }
    return NAN;
}

int lasr_history_n_breaks(const lasr_history *h) { return h->kind == LASR_HIST_TABLE ? h->n : 0; }

double lasr_history_break(const lasr_history *h, int i) { return h->t[i]; }

void lasr_history_range(const lasr_history *h, double *vmin, double *vmax)
{
    switch (h->kind) {
    case LASR_HIST_CONST:
        *vmin = *vmax = h->value;
        return;
    case LASR_HIST_SINE:
        *vmin = h->mean - fabs(h->amplitude);
        *vmax = h->mean + fabs(h->amplitude);
        return;
    case LASR_HIST_TABLE:
        *vmin = *vmax = h->v[0];
        for (int i = 1; i < h->n; i++) {
            *vmin = fmin(*vmin, h->v[i]);
            *vmax = fmax(*vmax, h->v[i]);
        }
        return;
    }
}
