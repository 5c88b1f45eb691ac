/* fuzz_scenario.c — libFuzzer target for scenario parsing and validation.
 *
 * The input bytes are a scenario text.  They are loaded with lasr_scenario_load_string
 * (the path `lasr check` and every command take after reading the file) once without
 * overrides and once with one of a few `--set` variants, so that overrides meet
 * arbitrary files.  Every load must either succeed (then, for the plain load, the
 * resolved YAML is rendered, as `lasr mesh` does for provenance, and must load again)
 * or fail with a message: a failure without a message, or a message spread over
 * several lines, aborts.
 * Crashes, leaks and undefined behaviour are reported by ASan/UBSan/libFuzzer.
 */
#include "lasr/context.h"
#include "lasr/scenario.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void require(int ok, const char *what, const char *msg)
{
    if (!ok) {
        fprintf(stderr, "fuzz_scenario: %s (message: '%s')\n", what, msg ? msg : "");
        abort();
    }
}

static void load_once(const char *text, int n_set, char *const *set, int round_trip)
{
    lasr_ctx *ctx;
    if (lasr_ctx_create(&ctx) != LASR_OK)
        abort();
    lasr_scenario *s = NULL;
    int rc = lasr_scenario_load_string(ctx, text, "fuzz.yaml", n_set, set, &s);
    if (rc == LASR_OK && !round_trip) {
        require(s != NULL, "success without a scenario", ctx->message);
        lasr_scenario_destroy(&s);
    } else if (rc == LASR_OK) {
        require(s != NULL, "success without a scenario", ctx->message);
        char *resolved = lasr_scn_resolved_yaml(s);
        require(resolved != NULL, "resolved YAML not rendered", NULL);
        /* The resolved scenario is what result files store: it must load as it is. */
        lasr_scenario *again = NULL;
        lasr_error_clear(ctx);
        int rc2 = lasr_scenario_load_string(ctx, resolved, "resolved.yaml", 0, NULL, &again);
        require(rc2 == LASR_OK, "the resolved scenario does not load again", ctx->message);
        lasr_scenario_destroy(&again);
        free(resolved);
        lasr_scenario_destroy(&s);
    } else {
        require(s == NULL, "failure left a scenario", ctx->message);
        require(rc < 0, "failure with a non-negative status", ctx->message);
        require(ctx->message[0] != '\0', "failure without a message", NULL);
        require(strchr(ctx->message, '\n') == NULL, "error message spans several lines", ctx->message);
    }
    lasr_ctx_destroy(&ctx);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* The file reader stops at NUL bytes (reports them); the string API takes C text. */
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';

    /* The plain load (with the resolved round trip), then one --set variant picked by
     * the input length: every variant meets every kind of file, at a third of the cost
     * of running them all on each input. */
    static char *const set_shape[] = {"specimen.shape=cylinder", "specimen.diameter_mm=60"};
    static char *const set_size[] = {"specimen.size_mm=[40, 40, 160]", "mesostructure.d_min_mm=2"};
    static char *const set_hist[] = {"environment.temperature_C=[[0, 20], [30, 38]]"};
    static char *const set_bad[] = {"mesostructure.seed=-1"};
    load_once(text, 0, NULL, 1);
    switch (size % 4) {
    case 0:
        load_once(text, 2, set_shape, 0);
        break;
    case 1:
        load_once(text, 2, set_size, 0);
        break;
    case 2:
        load_once(text, 1, set_hist, 0);
        break;
    default:
        load_once(text, 1, set_bad, 0);
        break;
    }
    free(text);
    return 0;
}
