/* test_scenario.c — the scenario loader: defaults, nested and dotted keys, --set,
 * every error class with its file:line:column, histories, and the resolved YAML
 * round trip (loading the resolved text gives the same values). */
#include "lasr/scenario.h"
#include "testlib.h"

#include <stdlib.h>
#include <string.h>

static lasr_ctx *ctx;

/* Load text; returns status, leaves the message in ctx. */
static int load(const char *yaml, int n_set, char **set, lasr_scenario **s)
{
    lasr_error_clear(ctx);
    return lasr_scenario_load_string(ctx, yaml, "t.yaml", n_set, set, s);
}

static int fails_with(const char *yaml, const char *needle)
{
    lasr_scenario *s = NULL;
    int rc = load(yaml, 0, NULL, &s);
    int ok = rc == LASR_ERR_INPUT && s == NULL && strstr(ctx->message, needle) != NULL;
    if (!ok)
        fprintf(stderr, "  yaml <<%s>> gave rc %d message '%s', expected '%s'\n", yaml, rc, ctx->message, needle);
    return ok;
}

int main(void)
{
    lasr_ctx_create(&ctx);
    lasr_scenario *s = NULL;

    /* Defaults come from the schema table. */
    CHECK(load("specimen: {shape: prism}\n", 0, NULL, &s) == LASR_OK);
    CHECK_CLOSE(lasr_scn_num(s, "mesostructure.fuller_exponent"), 0.5, 0, 0);
    CHECK(!lasr_scn_is_set(s, "mesostructure.fuller_exponent"));
    CHECK(lasr_scn_is_set(s, "specimen.shape"));
    CHECK(strcmp(lasr_scn_origin(s, "specimen.shape"), "t.yaml:1:19") == 0);
    lasr_scenario_destroy(&s);
    CHECK(s == NULL);

    /* Nested and dotted keys are the same key; --set overrides the file. */
    char *set1[] = {"mesostructure.seed=42", "specimen.size_mm=[60, 70, 80]"};
    CHECK(load("mesostructure.seed: 7\nspecimen:\n  size_mm: [50, 50, 50]\n", 2, set1, &s) == LASR_OK);
    CHECK(lasr_scn_int(s, "mesostructure.seed") == 42);
    double v[3];
    lasr_scn_vec3(s, "specimen.size_mm", v);
    CHECK(v[0] == 60 && v[1] == 70 && v[2] == 80);
    CHECK(strcmp(lasr_scn_origin(s, "mesostructure.seed"), "--set mesostructure.seed=42") == 0);
    lasr_scenario_destroy(&s);

    /* Error classes, each with file:line:column and the key. */
    CHECK(fails_with("specimen:\n  shpe: prism\n", "t.yaml:2:3: unknown key 'specimen.shpe' (did you mean 'specimen.shape'?)"));
    CHECK(fails_with("specimen:\n  shape: cube\n", "t.yaml:2:10: specimen.shape: expected one of prism|cylinder"));
    CHECK(fails_with("mesostructure:\n  d_min_mm: abc\n", "t.yaml:2:13: mesostructure.d_min_mm: expected a number"));
    CHECK(fails_with("mesostructure:\n  d_min_mm: \"4\"\n", "expected a number in mm, got a quoted string"));
    CHECK(fails_with("mesostructure:\n  d_min_mm: -1\n", "t.yaml:2:13: mesostructure.d_min_mm: value -1 must be greater than 0 mm"));
    CHECK(fails_with("mesostructure:\n  d_min_mm: .nan\n", "expected a number"));
    CHECK(fails_with("mesostructure:\n  d_min_mm: 1e999\n", "expected a number"));
    CHECK(fails_with("mesostructure:\n  seed: 1.5\n", "expected a whole number"));
    CHECK(fails_with("mesostructure:\n  d_min_mm: 14\n  d_max_mm: 12\n", "t.yaml:2:13: mesostructure.d_min_mm: d_min_mm = 14 exceeds d_max_mm = 12"));
    CHECK(fails_with("specimen:\n  size_mm: [10, 100, 100]\n", "t.yaml:2:12: specimen.size_mm: the specimen (smallest dimension 10 mm) must be larger than"));
    CHECK(fails_with("specimen:\n  shape: prism\n  shape: cylinder\n", "t.yaml:3:3: duplicated key 'specimen.shape' (first given at t.yaml:2:10)"));
    CHECK(fails_with("specimen: 3\n", "t.yaml:1:1: 'specimen' is a section and needs a map of keys"));
    CHECK(fails_with("", "the scenario is empty"));
    CHECK(fails_with("- a\n- b\n", "must be a map of keys, not a list"));
    CHECK(fails_with("specimen: [1, 2\n", "YAML syntax error"));
    CHECK(fails_with("a: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]\n",
                     "nesting deeper than 64 levels"));
    CHECK(fails_with("a: 1\n---\nb: 2\n", "only one YAML document"));
    CHECK(fails_with("physics:\n  mechanics: elastic\n  chemistry: maybe\n", "t.yaml:3:14: physics.chemistry: expected true or false"));
    CHECK(fails_with("mesostructure:\n  cement_kg_m3: 1400\n  water_cement_ratio: 0.6\n", "the mix leaves no room for aggregate"));
    char *bad_set[] = {"mesostructure.d_min_mm=-3"};
    CHECK(load("specimen: {shape: prism}\n", 1, bad_set, &s) == LASR_ERR_INPUT && s == NULL);
    CHECK(strstr(ctx->message, "--set mesostructure.d_min_mm=-3: mesostructure.d_min_mm: value -3 must be greater than 0") != NULL);
    char *bad_set2[] = {"nokey=1"};
    CHECK(load("specimen: {shape: prism}\n", 1, bad_set2, &s) == LASR_ERR_INPUT);
    CHECK(strstr(ctx->message, "--set nokey=1: unknown key 'nokey'") != NULL);
    char *bad_set3[] = {"specimen.shape"};
    CHECK(load("specimen: {shape: prism}\n", 1, bad_set3, &s) == LASR_ERR_INPUT);
    CHECK(strstr(ctx->message, "expected KEY=VALUE") != NULL);

    /* Histories: constant, table (piecewise linear, held outside), sinusoid. */
    CHECK(load("environment:\n  temperature_C: [[0, 20], [30, 38], [60, 20]]\n"
               "  relative_humidity: {mean: 0.8, amplitude: 0.1, period_days: 365}\n",
               0, NULL, &s) == LASR_OK);
    const lasr_history *T = lasr_scn_history(s, "environment.temperature_C");
    CHECK(T->kind == LASR_HIST_TABLE && lasr_history_n_breaks(T) == 3);
    CHECK_CLOSE(lasr_history_eval(T, 15.0), 29.0, 1e-15, 0);  /* midpoint of 20 → 38 */
    CHECK_CLOSE(lasr_history_eval(T, 45.0), 29.0, 1e-15, 0);
    CHECK_CLOSE(lasr_history_eval(T, 100.0), 20.0, 0, 0);     /* held after the last point */
    CHECK_CLOSE(lasr_history_slope(T, 10.0), 18.0 / 30.0, 1e-15, 0);
    const lasr_history *H = lasr_scn_history(s, "environment.relative_humidity");
    CHECK_CLOSE(lasr_history_eval(H, 365.0 / 4.0), 0.9, 1e-15, 0); /* sin(π/2) = 1 */
    double lo, hi;
    lasr_history_range(H, &lo, &hi);
    CHECK_CLOSE(lo, 0.7, 1e-15, 0);
    CHECK_CLOSE(hi, 0.9, 1e-15, 0);

    /* Round trip: the resolved YAML loads to the same values. */
    char *yaml = lasr_scn_resolved_yaml(s);
    lasr_scenario *s2 = NULL;
    CHECK(yaml && load(yaml, 0, NULL, &s2) == LASR_OK);
    if (s2) {
        const lasr_history *T2 = lasr_scn_history(s2, "environment.temperature_C");
        CHECK(T2->n == 3 && T2->v[1] == 38.0 && T2->t[2] == 60.0);
        CHECK(lasr_scn_num(s2, "mesostructure.d_max_mm") == lasr_scn_num(s, "mesostructure.d_max_mm"));
        CHECK(strcmp(lasr_scn_str(s2, "specimen.shape"), lasr_scn_str(s, "specimen.shape")) == 0);
    }
    free(yaml);
    lasr_scenario_destroy(&s2);
    lasr_scenario_destroy(&s);
    CHECK(fails_with("environment:\n  temperature_C: [[0, 20], [0, 38]]\n", "times must increase strictly"));
    CHECK(fails_with("environment:\n  relative_humidity: {mean: 0.95, amplitude: 0.1}\n", "highest value 1.05 must be at most 1"));
    CHECK(fails_with("environment:\n  temperature_C: {mean: 20, colour: 3}\n", "unknown sinusoid key 'colour'"));

    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
