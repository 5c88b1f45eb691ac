/* sweep.h — sweep files (`lasr sweep`): a base scenario and the variants to run from it.
 *
 * A sweep file is its own YAML document type (not a scenario); its keys are declared in
 * lasr_sweep_keys (shown by `lasr describe sweep`):
 *   base:  scenario file, relative to the sweep file's folder
 *   grid:  {KEY: [v1, v2, ...], ...}   Cartesian product, first key outermost
 *   list:  [{KEY: v, ...}, ...]         explicit tuples (give grid or list, not both)
 *   seeds: N (mesostructure.seed = 1..N for every point) or [s1, s2, ...]; innermost loop
 *   set:   {KEY: value, ...}            applied to every variant
 *   outputs: folders (default: every variant runs as `lasr run` into its own folder) or
 *          table (chemistry-only bases: variants are integrated in this process straight
 *          into sweep.csv and curves.csv, no per-variant folder, no resume: the fast
 *          path for thousands of points)
 * KEY is a dotted scenario key (nested maps are flattened as in scenarios); an unknown
 * key is an error at its file:line:col.  Values are YAML, re-emitted as flow text and
 * applied exactly as `--set KEY=VALUE`; their types and ranges are checked when the
 * variant's scenario is loaded, so one out-of-range value fails that variant only.
 *
 * Variant ids: "v" + zero-padded index (at least 3 digits) + "_KEY=VALUE" for every swept
 * key the variant gives, the value reduced to [A-Za-z0-9.+-] (every other run of
 * characters becomes one '_'), the whole id cut at LASR_SWEEP_ID_MAX − 1 characters; the
 * index alone makes it unique, e.g. v007_environment.temperature_C=60_mesostructure.seed=2.
 */
#ifndef LASR_SWEEP_H
#define LASR_SWEEP_H

#include "lasr/context.h"
#include "lasr/schema.h"

#define LASR_SWEEP_ID_MAX 200
#define LASR_SWEEP_MAX_VARIANTS 1000000

typedef struct lasr_sweep_variant {
    int index;                    /* 0-based, the row of sweep.csv */
    char id[LASR_SWEEP_ID_MAX];   /* folder name under the sweep's output folder */
    int n_set;                    /* overrides: the sweep's `set`, then the swept keys */
    char **set;                   /* "KEY=VALUE" */
    char **values;                /* n_keys value texts; "" where a list tuple omits the key */
} lasr_sweep_variant;

typedef struct lasr_sweep {
    char *path;                   /* the sweep file as given */
    char *name;                   /* its file name without folder and .yaml */
    char *base;                   /* the base scenario, resolved against the sweep's folder */
    int n_keys;                   /* swept keys (mesostructure.seed last when seeds given) */
    char **keys;
    int n_variants;
    lasr_sweep_variant *v;
    int table;                    /* outputs: table */
} lasr_sweep;

/* The keys of a sweep file, for `lasr describe` (not part of the scenario schema). */
const lasr_key_table *lasr_sweep_key_table(void);

/* Parse and expand a sweep file.  `n_cli`/`cli_set` are the command's --set options:
 * they are checked against the schema and must not name a swept key (they are applied
 * by the caller after each variant's overrides).  Checks that the base file exists. */
int lasr_sweep_load(lasr_ctx *ctx, const char *path, int n_cli, char *const *cli_set,
                    lasr_sweep **out);
/* Same from text; `name` stands for the file in messages and locates `base`.
 * check_base = 0 skips the existence check of the base scenario (unit tests). */
int lasr_sweep_load_string(lasr_ctx *ctx, const char *yaml, const char *name, int n_cli,
                           char *const *cli_set, int check_base, lasr_sweep **out);
void lasr_sweep_destroy(lasr_sweep **sw);

#endif

/* ---- running and collecting (src/sweep/sweep_collect.c) ------------------------ */

/* 1 if `vdir` holds a finished run: summary.json with "status": "ok". */
int lasr_sweep_variant_done(const char *vdir);
/* Record how a variant's run ended in vdir/sweep_status.json (exit code, message, wall
 * time); the sweep reads it back when it collects, whichever process ran the variant. */
int lasr_sweep_write_status(lasr_ctx *ctx, const char *vdir, int exit_code, const char *message,
                            double wall_s);
/* Forget an earlier attempt's record (before the variant is run again). */
void lasr_sweep_clear_status(const char *vdir);

typedef struct lasr_sweep_totals {
    int n_ok, n_failed, n_not_run;
} lasr_sweep_totals;

/* Read every variant folder under `dir` and write dir/sweep.csv (rows in variant order),
 * dir/summary.json (counts, wall time, and the Arrhenius fit when a temperature is
 * swept, also dir/arrhenius.csv), dir/sweep.gp and, when gnuplot is on PATH and `plot`,
 * dir/sweep.png.  extra_* go into summary.json as they are (run, skipped counts). */
int lasr_sweep_collect(lasr_ctx *ctx, const lasr_sweep *sw, const char *dir, double wall_s,
                       int n_run, int n_skipped, int plot, lasr_sweep_totals *tot);

/* outputs: table — run every variant of a chemistry-only sweep in this process and write
 * dir/sweep.csv (same columns; wall_s per variant), dir/curves.csv (index, t_days and
 * the fitted column of every variant), summary.json, sweep.gp/png.  A variant that is
 * not chemistry-only or fails its validation is recorded as failed (exit code 2). */
int lasr_sweep_run_table(lasr_ctx *ctx, const lasr_sweep *sw, int n_cli, char *const *cli_set,
                         const char *dir, double t0, int plot, lasr_sweep_totals *tot);
