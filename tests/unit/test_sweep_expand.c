/* test_sweep_expand.c — sweep file expansion (sweep.h): grid order (first key outermost,
 * seeds innermost), list tuples with missing keys, overrides applied as --set text,
 * variant ids, and the errors with file:line:col, including the refusals of the hardened
 * YAML reader (anchors, tags, a second document, deep nesting, a folder). */
#include "lasr/sweep.h"
#include "testlib.h"

#include <stdlib.h>
#include <string.h>

static lasr_sweep *load(lasr_ctx *ctx, const char *yaml, int n_cli, char **cli)
{
    lasr_sweep *sw = NULL;
    lasr_error_clear(ctx);
    if (lasr_sweep_load_string(ctx, yaml, "dir/s.yaml", n_cli, cli, 0, &sw) != LASR_OK)
        return NULL;
    return sw;
}

static int fails_with(lasr_ctx *ctx, const char *yaml, const char *where, const char *what)
{
    lasr_sweep *sw = load(ctx, yaml, 0, NULL);
    int ok = !sw && strstr(ctx->message, where) && strstr(ctx->message, what);
    if (!ok)
        printf("  unexpected: '%s' (wanted '%s' ... '%s')\n", ctx->message, where, what);
    lasr_sweep_destroy(&sw);
    return ok;
}

int main(void)
{
    lasr_ctx *ctx;
    CHECK(lasr_ctx_create(&ctx) == LASR_OK);

    /* Grid 3 x 2 x seeds 2 = 12 variants, in nested-loop order. */
    lasr_sweep *sw = load(ctx,
                          "base: b.yaml\n"
                          "grid:\n"
                          "  environment.temperature_C: [23, 38, 60]\n"
                          "  asr: {alkali_kg_m3: [3, 5.5]}\n"
                          "seeds: 2\n"
                          "set: {time.end_days: 100, specimen: {size_mm: [40, 40, 40]}}\n",
                          0, NULL);
    CHECK(sw != NULL);
    if (sw) {
        CHECK(strcmp(sw->base, "dir/b.yaml") == 0); /* relative to the sweep file's folder */
        CHECK(sw->n_variants == 12);
        CHECK(sw->n_keys == 3);
        CHECK(strcmp(sw->keys[0], "environment.temperature_C") == 0);
        CHECK(strcmp(sw->keys[1], "asr.alkali_kg_m3") == 0);
        CHECK(strcmp(sw->keys[2], "mesostructure.seed") == 0);
        /* index i = ((iT * 2) + iA) * 2 + iseed */
        const char *T[3] = {"23", "38", "60"}, *A[2] = {"3", "5.5"}, *S[2] = {"1", "2"};
        int order_ok = 1;
        for (int i = 0; i < 12; i++) {
            lasr_sweep_variant *v = &sw->v[i];
            order_ok &= v->index == i && strcmp(v->values[0], T[i / 4]) == 0 &&
                        strcmp(v->values[1], A[(i / 2) % 2]) == 0 && strcmp(v->values[2], S[i % 2]) == 0;
        }
        CHECK(order_ok);
        lasr_sweep_variant *v = &sw->v[7]; /* T 38, alkali 5.5, seed 2 */
        CHECK(strcmp(v->id, "v007_environment.temperature_C=38_asr.alkali_kg_m3=5.5_mesostructure.seed=2") == 0);
        CHECK(v->n_set == 5);
        CHECK(v->n_set == 5 && strcmp(v->set[0], "time.end_days=100") == 0);
        CHECK(v->n_set == 5 && strcmp(v->set[1], "specimen.size_mm=[40, 40, 40]") == 0);
        CHECK(v->n_set == 5 && strcmp(v->set[2], "environment.temperature_C=38") == 0);
        CHECK(v->n_set == 5 && strcmp(v->set[4], "mesostructure.seed=2") == 0);
        lasr_sweep_destroy(&sw);
        CHECK(sw == NULL);
    }

    /* List: union of keys in first-appearance order, a missing key stays at the base
     * value (no override, empty cell); values that are lists and quoted strings
     * round-trip as YAML flow text; the id keeps [A-Za-z0-9.+-] only. */
    sw = load(ctx,
              "base: /abs/b.yaml\n"
              "list:\n"
              "  - {environment.temperature_C: [[0, 20], [30, 38]]}\n"
              "  - {environment.temperature_C: 60, loading.axial_stress_MPa: 5}\n"
              "  - {loading: {axial_stress_MPa: -2.5e1}, solver.linear: \"klu\"}\n"
              "seeds: [7, 3]\n",
              0, NULL);
    CHECK(sw != NULL);
    if (sw) {
        CHECK(strcmp(sw->base, "/abs/b.yaml") == 0);
        CHECK(sw->n_variants == 6 && sw->n_keys == 4);
        CHECK(strcmp(sw->keys[1], "loading.axial_stress_MPa") == 0);
        CHECK(strcmp(sw->keys[2], "solver.linear") == 0);
        CHECK(strcmp(sw->v[0].values[0], "[[0, 20], [30, 38]]") == 0);
        CHECK(strcmp(sw->v[0].values[1], "") == 0);
        CHECK(strcmp(sw->v[0].values[3], "7") == 0 && strcmp(sw->v[1].values[3], "3") == 0);
        CHECK(sw->v[0].n_set == 2 && strcmp(sw->v[0].set[0], "environment.temperature_C=[[0, 20], [30, 38]]") == 0);
        CHECK(strcmp(sw->v[0].id, "v000_environment.temperature_C=0_20_30_38_mesostructure.seed=7") == 0);
        CHECK(strcmp(sw->v[5].set[1], "solver.linear=\"klu\"") == 0);
        CHECK(strcmp(sw->v[5].id, "v005_loading.axial_stress_MPa=-2.5e1_solver.linear=klu_mesostructure.seed=3") == 0);
        lasr_sweep_destroy(&sw);
    }

    /* Seeds only: one point; the index width grows past 1000 variants. */
    sw = load(ctx, "base: b.yaml\nseeds: 1200\n", 0, NULL);
    CHECK(sw && sw->n_variants == 1200 && strcmp(sw->v[1199].id, "v1199_mesostructure.seed=1200") == 0);
    CHECK(sw && strcmp(sw->v[5].id, "v0005_mesostructure.seed=6") == 0);
    lasr_sweep_destroy(&sw);

    /* --set of the command: known keys only, never a swept key. */
    char *cli_ok[] = {"time.end_days=50"}, *cli_swept[] = {"asr.alkali_kg_m3=4"}, *cli_bad[] = {"asr.alkali=4"};
    const char *g = "base: b.yaml\ngrid: {asr.alkali_kg_m3: [3, 4]}\n";
    sw = load(ctx, g, 1, cli_ok);
    CHECK(sw != NULL);
    lasr_sweep_destroy(&sw);
    sw = load(ctx, g, 1, cli_swept);
    CHECK(!sw && strstr(ctx->message, "is swept"));
    sw = load(ctx, g, 1, cli_bad);
    CHECK(!sw && strstr(ctx->message, "unknown key 'asr.alkali'"));

    /* Errors name file:line:col. */
    CHECK(fails_with(ctx, "base: b.yaml\ngrid:\n  environment.temperatur_C: [1, 2]\n", "dir/s.yaml:3:3",
                     "unknown scenario key 'environment.temperatur_C'"));
    CHECK(fails_with(ctx, "base: b.yaml\ngrid: {asr.alkali_kg_m3: 4}\n", "dir/s.yaml:2:26", "non-empty list"));
    CHECK(fails_with(ctx, "base: b.yaml\nseed: 3\n", "dir/s.yaml:2:1", "unknown sweep key 'seed'"));
    CHECK(fails_with(ctx, "grid: {asr.alkali_kg_m3: [4]}\n", "dir/s.yaml", "base: missing"));
    CHECK(fails_with(ctx, "base: b.yaml\ngrid: {asr.alkali_kg_m3: [4]}\nlist: [{asr.alkali_kg_m3: 3}]\n",
                     "dir/s.yaml:3:1", "not both"));
    CHECK(fails_with(ctx, "base: b.yaml\ngrid: {mesostructure.seed: [4, 5]}\nseeds: 2\n", "dir/s.yaml",
                     "give the seeds once"));
    CHECK(fails_with(ctx, "base: b.yaml\ngrid: {asr.alkali_kg_m3: [4]}\nset: {asr.alkali_kg_m3: 3}\n",
                     "dir/s.yaml:3:1", "also swept"));
    CHECK(fails_with(ctx, "base: b.yaml\nseeds: 0\n", "dir/s.yaml:2:8", "seeds"));
    CHECK(fails_with(ctx, "base: b.yaml\ngrid: [1, 2\n", "dir/s.yaml:", "YAML syntax error"));
    /* The hardened YAML reader of scenarios reads sweep files too (yaml_read.h). */
    CHECK(fails_with(ctx, "base: &b b.yaml\n", "dir/s.yaml:1:7", "YAML anchors (&b) are not supported in sweep files"));
    CHECK(fails_with(ctx, "base: b.yaml\ngrid: {asr.alkali_kg_m3: !!seq [4]}\n", "dir/s.yaml:2:26",
                     "YAML tags (tag:yaml.org,2002:seq) are not supported"));
    CHECK(fails_with(ctx, "base: b.yaml\n---\nbase: c.yaml\n", "dir/s.yaml:2:1",
                     "only one YAML document per sweep file"));
    char deep[200] = "base: b.yaml\nset: ";
    for (int i = 0; i < 70; i++)
        strcat(deep, "[");
    CHECK(fails_with(ctx, deep, "dir/s.yaml:2:", "nesting deeper than 64 levels"));
    lasr_error_clear(ctx);
    CHECK(lasr_sweep_load(ctx, lasr_test_source_path("scenarios"), 0, NULL, &sw) == LASR_ERR_INPUT && !sw &&
          strstr(ctx->message, "cannot read the sweep file (is it a folder?)"));
    lasr_error_clear(ctx);
    CHECK(lasr_sweep_load(ctx, "no/such/sweep.yaml", 0, NULL, &sw) == LASR_ERR_INPUT && !sw &&
          strstr(ctx->message, "no/such/sweep.yaml: cannot open the sweep file"));
    /* The base must exist when checked (lasr_sweep_load does). */
    lasr_error_clear(ctx);
    CHECK(lasr_sweep_load_string(ctx, "base: no_such_scene.yaml\n", "dir/s.yaml", 0, NULL, 1, &sw) == LASR_ERR_INPUT &&
          strstr(ctx->message, "dir/s.yaml:1:7: base: cannot open the base scenario dir/no_such_scene.yaml"));

    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
