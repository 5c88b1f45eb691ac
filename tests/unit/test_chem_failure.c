/* test_chem_failure.c — a CVODE failure stops the chemistry with LASR_ERR_NUMERIC and a
 * message naming the flag and the time, and the series written so far stays complete and
 * readable; a mechanics scene is refused by the chemistry runner. */
#include "couple/run_chem.h"
#include "lasr/scenario.h"
#include "testlib.h"

#include <stdio.h>
#include <string.h>

static const char *yaml =
    "physics: {mechanics: none}\n"
    "specimen: {shape: prism, size_mm: [60, 60, 60]}\n"
    "mesostructure: {d_min_mm: 6, d_max_mm: 12}\n"
    "time: {end_days: 100, output_interval_days: 10}\n";

int main(void)
{
    lasr_ctx *ctx;
    lasr_ctx_create(&ctx);
    lasr_scenario *s = NULL;
    CHECK(lasr_scenario_load_string(ctx, yaml, "fail.yaml", 0, NULL, &s) == 0);
    lasr_chem_scene sc;
    CHECK(lasr_chem_scene_setup(ctx, s, NULL, &sc) == 0);
    CHECK(sc.n > 0);
    /* a step budget CVODE cannot meet from a cold start: CV_TOO_MUCH_WORK */
    sc.cfg.max_steps = 3;
    char path[4096];
    snprintf(path, sizeof path, "%s/series.csv", lasr_test_tmpdir());
    const char *cols[LASR_CHEM_N_COLS + 1] = {"a", "b", "c", "d", "e", "f", "g", "h", "i"};
    lasr_csv *csv = NULL;
    CHECK(lasr_csv_open(ctx, path, LASR_CHEM_N_COLS + 1, cols, &csv) == 0);
    int64_t done = -1;
    lasr_chem_stats st;
    int rc = lasr_chem_scene_integrate(ctx, &sc, csv, NULL, NULL, &done, &st);
    CHECK(rc == LASR_ERR_NUMERIC);
    CHECK(strstr(ctx->message, "CV_TOO_MUCH_WORK") != NULL);
    CHECK(strstr(ctx->message, "t = ") != NULL);
    CHECK(done >= 1); /* the t = 0 row was written before the failure */
    lasr_csv_close(ctx, &csv);
    FILE *f = fopen(path, "r");
    int lines = 0, fields_ok = 1;
    char line[4096];
    while (f && fgets(line, sizeof line, f)) {
        int commas = 0;
        for (char *c = line; *c; c++)
            commas += *c == ',';
        fields_ok &= commas == LASR_CHEM_N_COLS && line[strlen(line) - 1] == '\n';
        lines++;
    }
    if (f)
        fclose(f);
    CHECK(lines == 1 + done);
    CHECK(fields_ok);
    lasr_chem_scene_free(&sc);
    lasr_scenario_destroy(&s);

    /* the chemistry runner refuses a scene with mechanics */
    lasr_error_clear(ctx);
    CHECK(lasr_scenario_load_string(ctx, "physics: {mechanics: elastic}\n", "mech.yaml", 0, NULL, &s) == 0);
    lasr_summary *sum;
    lasr_summary_create(&sum);
    lasr_timings tm = {0};
    CHECK(lasr_run_chemistry(ctx, s, lasr_test_tmpdir(), sum, &tm, NULL) == LASR_ERR_INPUT);
    lasr_summary_destroy(&sum);
    lasr_scenario_destroy(&s);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
