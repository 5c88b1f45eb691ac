/* couple_output.c — result.h5 and its XDMF time series for coupled runs.
 *
 * result.h5: /mesh (lasr_h5_write_mesh without the facet detail), /steps/NNNNNN/
 * {displacement, rotation, reaction_degree, water} per particle and {eigenstrain,
 * traction, crack_opening (cracking law only)} per facet (traction columns σ_N, σ_M, σ_L),
 * /series/<column>, /provenance.
 * The file lives as result.h5.tmp until closed, so a killed run never leaves a
 * truncated result.h5 behind. */
#include "couple_output.h"

#include "lasr/run.h"
#include "lasr/xdmf.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int lasr_couple_output_open(lasr_ctx *ctx, lasr_couple_output *o, const char *dir, const lasr_mesh *m,
                            const lasr_scenario *s)
{
    memset(o, 0, sizeof *o);
    snprintf(o->dir, sizeof o->dir, "%s", dir);
    o->m = m;
    int64_t big = m->n_particles > m->n_facets ? m->n_particles : m->n_facets;
    o->buf = malloc((size_t)(3 * big + 1) * sizeof *o->buf);
    o->cap = 64;
    o->t = malloc((size_t)o->cap * sizeof *o->t);
    if (!o->buf || !o->t) {
        lasr_couple_output_abort(o);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for the output buffers");
    }
    char path[4200];
    snprintf(path, sizeof path, "%s/result.h5", dir);
    int rc = lasr_h5_create(ctx, path, &o->h5);
    if (rc == LASR_OK)
        rc = lasr_h5_write_mesh(ctx, o->h5, m, 0);
    if (rc == LASR_OK)
        rc = lasr_scene_write_provenance(ctx, o->h5, s);
    /* Per-step fields of floating-point noise compress poorly and slowly: store them raw. */
    if (rc == LASR_OK)
        lasr_h5_set_compression(o->h5, 0);
    if (rc != LASR_OK)
        lasr_couple_output_abort(o);
    return rc;
}

/* Columns [c0, c0+3) of the 6-DOF vector q as an n × 3 array in o->buf. */
static const double *dof_block(lasr_couple_output *o, const double *q, int c0)
{
    for (int64_t i = 0; i < o->m->n_particles; i++)
        for (int c = 0; c < 3; c++)
            o->buf[3 * i + c] = q[6 * i + c0 + c];
    return o->buf;
}

int lasr_couple_output_step(lasr_ctx *ctx, lasr_couple_output *o, double t_days, const double *q,
                            const double *alpha, const double *water, const double *eps0,
                            const double *sig_N, const double *sig_M, const double *sig_L,
                            const double *crack_opening)
{
    const lasr_mesh *m = o->m;
    int64_t np = m->n_particles, nf = m->n_facets;
    int64_t d_p3[2] = {np, 3}, d_p[1] = {np}, d_f3[2] = {nf, 3}, d_f[1] = {nf};
    char g[64], path[128];
    snprintf(g, sizeof g, "/steps/%06d", o->n_steps);
    int rc;
#define DSET(name) (snprintf(path, sizeof path, "%s/%s", g, name), path)
    if ((rc = lasr_h5_write_f64(ctx, o->h5, DSET("displacement"), 2, d_p3, dof_block(o, q, 0), "mm")))
        return rc;
    if ((rc = lasr_h5_write_f64(ctx, o->h5, DSET("rotation"), 2, d_p3, dof_block(o, q, 3), "rad")))
        return rc;
    if ((rc = lasr_h5_write_f64(ctx, o->h5, DSET("reaction_degree"), 1, d_p, alpha, "-")))
        return rc;
    if ((rc = lasr_h5_write_f64(ctx, o->h5, DSET("water"), 1, d_p, water, "kg")))
        return rc;
    if ((rc = lasr_h5_write_f64(ctx, o->h5, DSET("eigenstrain"), 1, d_f, eps0, "-")))
        return rc;
    for (int64_t f = 0; f < nf; f++) {
        o->buf[3 * f] = sig_N[f];
        o->buf[3 * f + 1] = sig_M[f];
        o->buf[3 * f + 2] = sig_L[f];
    }
    if ((rc = lasr_h5_write_f64(ctx, o->h5, DSET("traction"), 2, d_f3, o->buf, "MPa")))
        return rc;
    if (crack_opening && (rc = lasr_h5_write_f64(ctx, o->h5, DSET("crack_opening"), 1, d_f, crack_opening, "mm")))
        return rc;
#undef DSET
    if ((rc = lasr_h5_attr_f64(ctx, o->h5, g, "t_days", t_days)))
        return rc;
    if (o->n_steps == o->cap) {
        double *nt = realloc(o->t, (size_t)(2 * o->cap) * sizeof *nt);
        if (!nt)
            return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
        o->t = nt;
        o->cap *= 2;
    }
    o->t[o->n_steps++] = t_days;
    return LASR_OK;
}

int lasr_couple_output_close(lasr_ctx *ctx, lasr_couple_output *o, int n_rows, int n_cols,
                             const char *const *cols, const double *rows, int with_crack)
{
    int rc = LASR_OK;
    double *col = malloc((size_t)(n_rows + 1) * sizeof *col);
    if (!col)
        rc = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    for (int c = 0; rc == LASR_OK && c < n_cols; c++) {
        if (!with_crack && strcmp(cols[c], "cracked_facet_fraction") == 0)
            continue;
        for (int r = 0; r < n_rows; r++)
            col[r] = rows[r * n_cols + c];
        char path[160];
        snprintf(path, sizeof path, "/series/%s", cols[c]);
        int64_t n = n_rows;
        const char *unit = strncmp(cols[c], "t_", 2) == 0 ? "day"
                           : strcmp(cols[c], "T_C") == 0 ? "degC"
                           : strcmp(cols[c], "wall_s") == 0 ? "s"
                           : strstr(cols[c], "kg_m3") ? "kg/m3" : "-";
        rc = lasr_h5_write_f64(ctx, o->h5, path, 1, &n, col, unit);
    }
    free(col);
    if (rc != LASR_OK) {
        lasr_couple_output_abort(o);
        return rc;
    }
    rc = lasr_h5_close(ctx, &o->h5);
    static const lasr_xdmf_field pstat[] = {
        {"diameter", 0, 1, "/mesh/particles/diameter"},
        {"boundary", 0, 1, "/mesh/particles/boundary"},
    };
    static const lasr_xdmf_field pfields[] = {
        {"displacement", 0, 3, "/steps/%06d/displacement"},
        {"rotation", 0, 3, "/steps/%06d/rotation"},
        {"reaction_degree", 0, 1, "/steps/%06d/reaction_degree"},
        {"water", 0, 1, "/steps/%06d/water"},
    };
    static const lasr_xdmf_field fstat[] = {{"area", 1, 1, "/mesh/facets/area"}};
    static const lasr_xdmf_field ffields[] = {
        {"eigenstrain", 1, 1, "/steps/%06d/eigenstrain"},
        {"traction", 1, 3, "/steps/%06d/traction"},
        {"crack_opening", 1, 1, "/steps/%06d/crack_opening"},
    };
    char path[4200];
    if (rc == LASR_OK) {
        snprintf(path, sizeof path, "%s/result.xdmf", o->dir);
        rc = lasr_xdmf_write_series(ctx, path, "result.h5", o->m, 0, 2, pstat, o->n_steps, o->t, 4, pfields);
    }
    if (rc == LASR_OK) {
        snprintf(path, sizeof path, "%s/result_facets.xdmf", o->dir);
        rc = lasr_xdmf_write_series(ctx, path, "result.h5", o->m, 1, 1, fstat, o->n_steps, o->t,
                                     with_crack ? 3 : 2, ffields);
    }
    free(o->buf);
    free(o->t);
    o->buf = o->t = NULL;
    return rc;
}

void lasr_couple_output_abort(lasr_couple_output *o)
{
    lasr_h5_abort(&o->h5);
    free(o->buf);
    free(o->t);
    o->buf = o->t = NULL;
}
