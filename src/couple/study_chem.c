/* study_chem.c — chemistry studies: not built yet (being implemented; this file is replaced). */
#include "lasr/run.h"

int lasr_study_chemistry(lasr_ctx *ctx, const lasr_scenario *s, const char *outdir, lasr_summary *sum,
        lasr_timings *t, lasr_progress *p)
{
    (void)s; (void)outdir; (void)sum; (void)t; (void)p;
    return lasr_error(ctx, LASR_ERR_NOT_IMPLEMENTED, "chemistry studies are not implemented in this build yet");
}
