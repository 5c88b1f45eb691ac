/* run_mech.c — mechanics runs: not built yet (being implemented; this file is replaced). */
#include "lasr/run.h"

int lasr_run_mechanics(lasr_ctx *ctx, const lasr_scenario *s, const char *outdir, lasr_summary *sum,
        lasr_timings *t, lasr_progress *p)
{
    (void)s; (void)outdir; (void)sum; (void)t; (void)p;
    return lasr_error(ctx, LASR_ERR_NOT_IMPLEMENTED, "mechanics runs are not implemented in this build yet");
}
