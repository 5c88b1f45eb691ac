/* test_progress_eta.c — the ETA of the progress line (progress.h, src/core/progress.c).
 *
 * The ETA is the remaining simulated time at the wall-time rate of the last minute or
 * so, not at the average rate since the start.  Checked on a synthetic run that
 * simulates 100 days in the first 10 s and then one day per 10 s (a coupled run slowing
 * down as cracks spread):
 *   - before two samples exist the ETA is unknown (< 0);
 *   - at a constant rate the ETA is exact: 10 days per second, 300 days left → 30 s;
 *   - after 200 s of the slow rate the ETA of the 280 days left is 2 800 s within 2 %
 *     (the window lies inside the slow phase), where the average since the start
 *     (120 days in 210 s) would say 490 s;
 *   - at the end of the run the ETA is 0. */
#include "testlib.h"

#include "lasr/progress.h"

int main(void)
{
    lasr_progress p;
    lasr_progress_init(&p, LASR_PROGRESS_NEVER, 0);
    CHECK(lasr_progress_eta(&p, 0.0, 0.0, 400.0) < 0);
    double eta = -1;
    for (int k = 1; k <= 10; k++) /* 10 days per second for 10 s, a sample every second */
        eta = lasr_progress_eta(&p, (double)k, 10.0 * k, 400.0);
    CHECK(eta >= 0);
    /* the samples are kept every 4 s: wall 0, 4, 8 → the rate is exact (0.1 s/day) */
    CHECK_CLOSE(eta, 0.1 * (400.0 - 100.0), 1e-12, 1e-12);
    for (int k = 1; k <= 200; k++) /* then 1 day per 10 s */
        eta = lasr_progress_eta(&p, 10.0 + k, 100.0 + 0.1 * k, 400.0);
    const double left = 400.0 - 120.0;
    CHECK_CLOSE(eta, 10.0 * left, 0.02, 0.0);
    CHECK(eta > 4.0 * (210.0 / 120.0) * left); /* far above the average-rate extrapolation */
    eta = lasr_progress_eta(&p, 1000.0, 400.0, 400.0);
    CHECK(eta == 0.0);
    return lasr_test_finish();
}
