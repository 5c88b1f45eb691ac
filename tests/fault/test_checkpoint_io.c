/* test_checkpoint_io.c — checkpoint.h5 writer and reader (src/io/checkpoint.c).
 *
 * 1. Round trip: every field written is read back bit-identically (memcmp), including
 *    doubles that a text format would not keep (−0, a subnormal, 0.1 + 0.2, ±DBL_MAX),
 *    the 64-bit mesh hash with its top bit set, counts and strings.
 * 2. A failed write keeps the previous checkpoint: with <path>.tmp made a folder the
 *    write fails with LASR_ERR_IO and <path> still reads back as the first checkpoint.
 * 3. Bad files: a missing file is LASR_ERR_IO, a non-HDF5 file LASR_ERR_IO, an HDF5
 *    file that is not a checkpoint LASR_ERR_INPUT; no checkpoint is returned.
 * 4. The mesh hash changes when one coordinate moves by one ulp (FNV-1a over the bytes).
 */
#include "lasr/checkpoint.h"
#include "testlib.h"

#include <float.h>
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void fill(lasr_checkpoint *cp)
{
    static const double special[] = {-0.0, 4.9406564584124654e-324, 0.1 + 0.2, DBL_MAX, -DBL_MAX, 1.0 / 3.0};
    int ns = (int)(sizeof special / sizeof special[0]);
    for (int64_t i = 0; i < 6 * cp->n_particles; i++)
        cp->q[i] = i < ns ? special[i] : 1e-3 * (double)i / 7.0;
    for (int64_t i = 0; i < (int64_t)cp->n_hist * cp->n_facets; i++)
        cp->history[i] = (double)i / 3.0 - 2.0;
    for (int64_t i = 0; i < cp->n_facets; i++)
        cp->eps0[i] = 1e-5 * (double)i / 11.0;
    for (int64_t i = 0; i < cp->n_aggregates * cp->n_chem_state; i++)
        cp->chem_state[i] = 0.5 + (double)i / 13.0;
    for (int i = 0; i < cp->n_rows * cp->n_cols; i++)
        cp->rows[i] = (double)i * 0.7;
    for (int i = 0; i < cp->n_field_steps; i++)
        cp->field_t[i] = 10.0 * i + 0.1;
    static const char *names[3] = {"t_days", "eps_axial", "wall_s"};
    for (int c = 0; c < cp->n_cols; c++)
        cp->col_names[c] = strdup(names[c % 3]);
    cp->scenario_yaml = strdup("physics.mechanics: ldpm\ntime.end_days: 200\n");
    cp->scenario_name = strdup("small");
    cp->final = 1;
    cp->t_days = 123.456789;
    cp->mesh_hash = 0xF00DFACE12345678ULL;
    cp->eps_ref[0] = -1e-7;
    cp->eps_ref[1] = 2e-7;
    cp->eps_ref[2] = 3e-7;
    cp->newton_stats.calls = 11;
    cp->newton_stats.iterations = 1234567890123LL;
    cp->newton_stats.last_iterations = 7;
    cp->newton_stats.max_residual = 1e-11;
    cp->newton_stats.t_solve = 0.25;
    cp->chem_stats.nst = 404;
    cp->chem_stats.nreinit = 36;
    cp->dt_days = 0.75;
    cp->steps = 105;
    cp->substeps = 106;
    cp->k_out = 11;
    cp->n_out = 10;
}

#define SAME(a, b, n) CHECK(memcmp((a), (b), (size_t)(n) * sizeof *(a)) == 0)

static void compare(const lasr_checkpoint *a, const lasr_checkpoint *b)
{
    CHECK(b->version == LASR_CHECKPOINT_VERSION && b->final == a->final);
    CHECK(memcmp(&a->t_days, &b->t_days, sizeof a->t_days) == 0);
    CHECK(b->n_particles == a->n_particles && b->n_facets == a->n_facets && b->n_hist == a->n_hist);
    CHECK(b->n_aggregates == a->n_aggregates && b->n_chem_state == a->n_chem_state);
    CHECK(b->n_rows == a->n_rows && b->n_cols == a->n_cols && b->n_field_steps == a->n_field_steps);
    CHECK(b->mesh_hash == a->mesh_hash);
    CHECK(strcmp(b->scenario_yaml, a->scenario_yaml) == 0 && strcmp(b->scenario_name, a->scenario_name) == 0);
    SAME(b->q, a->q, 6 * a->n_particles);
    SAME(b->history, a->history, (int64_t)a->n_hist * a->n_facets);
    SAME(b->eps0, a->eps0, a->n_facets);
    SAME(b->eps_ref, a->eps_ref, 3);
    SAME(b->chem_state, a->chem_state, a->n_aggregates * a->n_chem_state);
    SAME(b->rows, a->rows, a->n_rows * a->n_cols);
    SAME(b->field_t, a->field_t, a->n_field_steps);
    for (int c = 0; c < a->n_cols; c++)
        CHECK(strcmp(b->col_names[c], a->col_names[c]) == 0);
    CHECK(b->newton_stats.calls == 11 && b->newton_stats.iterations == 1234567890123LL &&
          b->newton_stats.last_iterations == 7 && b->newton_stats.max_residual == 1e-11 &&
          b->newton_stats.t_solve == 0.25);
    CHECK(b->chem_stats.nst == 404 && b->chem_stats.nreinit == 36);
    CHECK(b->dt_days == 0.75 && b->steps == 105 && b->substeps == 106 && b->k_out == 11 && b->n_out == 10);
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    CHECK(lasr_ctx_create(&ctx) == LASR_OK);
    const char *dir = lasr_test_tmpdir();
    char path[4096], tmp[4200], other[4200];
    snprintf(path, sizeof path, "%s/checkpoint.h5", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);

    /* 1. round trip */
    lasr_checkpoint *a = NULL, *b = NULL;
    CHECK(lasr_checkpoint_alloc(ctx, 5, 9, 3, 4, 2, 6, 3, 2, &a) == LASR_OK);
    fill(a);
    CHECK(lasr_checkpoint_write(ctx, path, a) == LASR_OK);
    CHECK(lasr_checkpoint_read(ctx, path, &b) == LASR_OK);
    if (b)
        compare(a, b);
    lasr_checkpoint_destroy(&b);
    CHECK(b == NULL);

    /* 2. a failed write keeps the previous file */
    lasr_checkpoint *c = NULL;
    CHECK(lasr_checkpoint_alloc(ctx, 1, 1, 0, 1, 1, 1, 3, 1, &c) == LASR_OK);
    fill(c);
    c->t_days = 999.0;
    CHECK(mkdir(tmp, 0755) == 0);
    lasr_error_clear(ctx);
    CHECK(lasr_checkpoint_write(ctx, path, c) == LASR_ERR_IO);
    lasr_error_clear(ctx);
    CHECK(lasr_checkpoint_read(ctx, path, &b) == LASR_OK);
    if (b)
        compare(a, b);
    lasr_checkpoint_destroy(&b);
    rmdir(tmp);
    lasr_checkpoint_destroy(&c);

    /* 3. bad files */
    snprintf(other, sizeof other, "%s/missing.h5", dir);
    lasr_error_clear(ctx);
    CHECK(lasr_checkpoint_read(ctx, other, &b) == LASR_ERR_IO && b == NULL);
    snprintf(other, sizeof other, "%s/text.h5", dir);
    FILE *f = fopen(other, "w");
    CHECK(f != NULL);
    if (f) {
        fputs("not an HDF5 file\n", f);
        fclose(f);
    }
    lasr_error_clear(ctx);
    CHECK(lasr_checkpoint_read(ctx, other, &b) == LASR_ERR_IO && b == NULL);
    snprintf(other, sizeof other, "%s/plain.h5", dir);
    hid_t h = H5Fcreate(other, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    CHECK(h >= 0);
    if (h >= 0)
        H5Fclose(h);
    lasr_error_clear(ctx);
    CHECK(lasr_checkpoint_read(ctx, other, &b) == LASR_ERR_INPUT && b == NULL);

    /* 4. mesh hash sensitivity */
    lasr_mesh m;
    memset(&m, 0, sizeof m);
    double x[6] = {0, 0, 0, 1, 2, 3}, d[2] = {8, 10};
    uint8_t surf[2] = {0, 1};
    int64_t fn[2] = {0, 1};
    m.n_particles = 2;
    m.n_facets = 1;
    m.x = x;
    m.d = d;
    m.surface = surf;
    m.facet_node = fn;
    uint64_t h0 = lasr_checkpoint_mesh_hash(&m);
    CHECK(lasr_checkpoint_mesh_hash(&m) == h0);
    x[4] = nextafter(x[4], 3.0);
    CHECK(lasr_checkpoint_mesh_hash(&m) != h0);

    lasr_checkpoint_destroy(&a);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
