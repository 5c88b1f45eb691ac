/* progress.c — progress bar on a terminal, plain periodic log lines otherwise
 * (progress.h).  Written to stderr so that stdout stays clean for scripts. */
#include "lasr/progress.h"
#include "lasr/context.h"

#include <stdio.h>
#include <unistd.h>

#define RATE_EVERY_S 4.0 /* with 16 samples: the rate of the last minute */
#define PLAIN_INTERVAL_S 5.0
#define BAR_INTERVAL_S 0.1
#define BAR_WIDTH 30

void lasr_progress_init(lasr_progress *p, lasr_progress_mode mode, int quiet)
{
    p->mode = mode;
    p->quiet = quiet;
    p->bar = mode == LASR_PROGRESS_ALWAYS || (mode == LASR_PROGRESS_AUTO && !quiet && isatty(2));
    p->t_start = lasr_wtime();
    p->t_last_print = -1e30;
    p->printed = 0;
    p->s_n = p->s_next = 0;
}

double lasr_progress_eta(lasr_progress *p, double now, double t, double t_end)
{
    const int N = LASR_PROGRESS_RATE_SAMPLES;
    const int newest = (p->s_next + N - 1) % N;
    if (p->s_n == 0 || now - p->s_wall[newest] >= RATE_EVERY_S) {
        p->s_wall[p->s_next] = now;
        p->s_day[p->s_next] = t;
        p->s_next = (p->s_next + 1) % N;
        if (p->s_n < N)
            p->s_n++;
    }
    const int oldest = p->s_n < N ? 0 : p->s_next;
    if (p->s_n >= 2 && t > p->s_day[oldest] && now > p->s_wall[oldest])
        return (now - p->s_wall[oldest]) / (t - p->s_day[oldest]) * (t_end > t ? t_end - t : 0.0);
    return -1.0;
}

static void hms(double s, char *buf, size_t n)
{
    long t = s < 0 ? 0 : (long)(s + 0.5);
    snprintf(buf, n, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
}

void lasr_progress_update(lasr_progress *p, double t, double t_end, long step)
{
    if (!p || (p->quiet && p->mode != LASR_PROGRESS_ALWAYS) || p->mode == LASR_PROGRESS_NEVER)
        return;
    double now = lasr_wtime();
    if (now - p->t_last_print < (p->bar ? BAR_INTERVAL_S : PLAIN_INTERVAL_S) && t < t_end)
        return;
    p->t_last_print = now;
    double frac = t_end > 0 ? t / t_end : 1.0;
    if (frac > 1)
        frac = 1;
    const double elapsed = now - p->t_start;
    const double eta_s = lasr_progress_eta(p, now, t, t_end);
    char eta[32];
    if (eta_s >= 0)
        hms(eta_s, eta, sizeof eta);
    else
        snprintf(eta, sizeof eta, "--:--:--");
    if (p->bar) {
        char bar[BAR_WIDTH + 1];
        int fill = (int)(frac * BAR_WIDTH);
        for (int i = 0; i < BAR_WIDTH; i++)
            bar[i] = i < fill ? '#' : '.';
        bar[BAR_WIDTH] = '\0';
        fprintf(stderr, "\r[%s] %8.1f / %.0f d  step %ld  ETA %s ", bar, t, t_end, step, eta);
    } else {
        fprintf(stderr, "lasr: day %.1f of %.0f (%.0f%%), step %ld, elapsed %.1f s, ETA %s\n", t, t_end,
                100.0 * frac, step, elapsed, eta);
    }
    fflush(stderr);
    p->printed = 1;
}

void lasr_progress_finish(lasr_progress *p)
{
    if (p && p->bar && p->printed)
        fputc('\n', stderr);
    if (p)
        p->printed = 0;
}
