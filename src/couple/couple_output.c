/* couple_output.c — result.h5 and its XDMF time series for coupled runs: result.xdmf
 * and result_particles.xdmf (particles), result_facets.xdmf (facets).
 *
 * result.h5: /mesh (lasr_h5_write_mesh without the facet detail), /steps/NNNNNN/
 * {displacement, rotation, reaction_degree, water} per particle and {eigenstrain,
 * traction, crack_opening (cracking law only)} per facet (traction columns σ_N, σ_M, σ_L),
 * /series/<column>, /provenance; every dataset has a "units" attribute.
 *
 * Valid after a kill at any moment (issue 8).  The mesh and provenance are written first
 * (lasr_h5: temporary + rename) as result.h5; the steps then go to a live copy,
 * result.h5.tmp, written in place (lasr_h5_open_rw).  At each checkpoint the series so far
 * is written into the live file, the file is flushed (lasr_h5_flush: after it the bytes on
 * disk are a complete HDF5 file), copied to result.h5.pub, fsync'ed and renamed over
 * result.h5.  At the end
 * the live file is closed and renamed into place.  So result.h5 is always a complete
 * file: the mesh alone, the state of the last checkpoint, or the finished run.  A restart
 * copies result.h5 back to the live file and drops the steps written after its checkpoint
 * (they are recomputed).  The copy costs one read and write of the file per checkpoint;
 * checkpoints are minutes apart by default (keys_couple.c).
 * Per-step fields are stored uncompressed (floating-point noise compresses poorly and
 * slowly). */
#define _POSIX_C_SOURCE 200809L
#include "couple_output.h"

#include "lasr/h5.h"
#include "lasr/run.h"
#include "lasr/xdmf.h"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Copy file src to dst (created or truncated) and fsync it; 0 on success. */
static int copy_file(const char *src, const char *dst)
{
    int in = open(src, O_RDONLY);
    if (in < 0)
        return -1;
    int out = open(dst, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0) {
        close(in);
        return -1;
    }
    static const size_t chunk = 1 << 20;
    char *buf = malloc(chunk);
    int bad = !buf;
    while (!bad) {
        ssize_t r = read(in, buf, chunk);
        if (r < 0) {
            bad = 1;
            break;
        }
        if (r == 0)
            break;
        for (ssize_t done = 0; done < r;) {
            ssize_t w = write(out, buf + done, (size_t)(r - done));
            if (w < 0) {
                bad = 1;
                break;
            }
            done += w;
        }
    }
    free(buf);
    bad |= fsync(out) != 0;
    bad |= close(out) != 0;
    close(in);
    return bad ? -1 : 0;
}

static int alloc_buffers(lasr_ctx *ctx, lasr_couple_output *o, const char *dir, const lasr_mesh *m, int cap)
{
    memset(o, 0, sizeof *o);
    snprintf(o->dir, sizeof o->dir, "%s", dir);
    o->m = m;
    int64_t big = m->n_particles > m->n_facets ? m->n_particles : m->n_facets;
    o->buf = malloc((size_t)(3 * big + 1) * sizeof *o->buf);
    o->cap = cap < 64 ? 64 : cap;
    o->t = malloc((size_t)o->cap * sizeof *o->t);
    if (!o->buf || !o->t) {
        lasr_couple_output_abort(o);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for the output buffers");
    }
    return LASR_OK;
}

/* Copy result.h5 to the live file and open it for writing. */
static int open_live(lasr_ctx *ctx, lasr_couple_output *o)
{
    char path[4200], live[4200];
    snprintf(path, sizeof path, "%s/result.h5", o->dir);
    snprintf(live, sizeof live, "%s/result.h5.tmp", o->dir);
    if (copy_file(path, live) != 0) {
        unlink(live);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot copy to %s (disk full?)", path, live);
    }
    int rc = lasr_h5_open_rw(ctx, live, &o->live);
    if (rc) {
        unlink(live);
        return rc;
    }
    /* per-step fields are floating-point noise: stored uncompressed */
    lasr_h5_filters f = lasr_h5_default_filters();
    f.float_shuffle = f.float_deflate = 0;
    lasr_h5_set_filters(o->live, &f);
    return LASR_OK;
}

int lasr_couple_output_open(lasr_ctx *ctx, lasr_couple_output *o, const char *dir, const lasr_mesh *m,
                            const lasr_scenario *s)
{
    int rc = alloc_buffers(ctx, o, dir, m, 64);
    if (rc)
        return rc;
    char path[4200];
    snprintf(path, sizeof path, "%s/result.h5", dir);
    lasr_h5 *h5 = NULL;
    rc = lasr_h5_create(ctx, path, &h5);
    if (rc == LASR_OK)
        rc = lasr_h5_write_mesh(ctx, h5, m, 0);
    if (rc == LASR_OK)
        rc = lasr_scene_write_provenance(ctx, h5, s);
    if (rc == LASR_OK)
        rc = lasr_h5_close(ctx, &h5);
    else
        lasr_h5_abort(&h5);
    if (rc == LASR_OK)
        rc = open_live(ctx, o);
    if (rc != LASR_OK)
        lasr_couple_output_abort(o);
    return rc;
}

int lasr_couple_output_resume(lasr_ctx *ctx, lasr_couple_output *o, const char *dir, const lasr_mesh *m,
                              int n_steps, const double *t_days)
{
    int rc = alloc_buffers(ctx, o, dir, m, n_steps + 1);
    if (rc == LASR_OK)
        rc = open_live(ctx, o);
    if (rc != LASR_OK) {
        lasr_couple_output_abort(o);
        return rc;
    }
    char g[64];
    for (int i = 0; i < n_steps; i++) {
        snprintf(g, sizeof g, "/steps/%06d", i);
        if (!lasr_h5_exists(o->live, g)) {
            lasr_couple_output_abort(o);
            return lasr_error(ctx, LASR_ERR_INPUT,
                              "%s/result.h5 holds %d field steps, the checkpoint needs %d: it is not the "
                              "result file of this run",
                              dir, i, n_steps);
        }
        o->t[i] = t_days[i];
    }
    o->n_steps = n_steps;
    for (int i = n_steps;; i++) {
        snprintf(g, sizeof g, "/steps/%06d", i);
        if (!lasr_h5_exists(o->live, g))
            break;
        if ((rc = lasr_h5_remove(ctx, o->live, g)))
            break;
    }
    if (rc == LASR_OK)
        rc = lasr_h5_remove(ctx, o->live, "/series");
    if (rc)
        lasr_couple_output_abort(o);
    return rc;
}

/* A double dataset (rank 1 or 2) of the live file with its "units". */
static int write_f64(lasr_ctx *ctx, lasr_couple_output *o, const char *path, int rank, int64_t d0, int64_t d1,
                     const double *data, const char *units)
{
    const int64_t dims[2] = {d0, d1};
    return lasr_h5_write_f64(ctx, o->live, path, rank, dims, data, units);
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
    char g[64], path[128];
    snprintf(g, sizeof g, "/steps/%06d", o->n_steps);
    int rc;
#define DSET(name) (snprintf(path, sizeof path, "%s/%s", g, name), path)
    if ((rc = write_f64(ctx, o, DSET("displacement"), 2, np, 3, dof_block(o, q, 0), "mm")))
        return rc;
    if ((rc = write_f64(ctx, o, DSET("rotation"), 2, np, 3, dof_block(o, q, 3), "rad")))
        return rc;
    if ((rc = write_f64(ctx, o, DSET("reaction_degree"), 1, np, 0, alpha, "-")))
        return rc;
    if ((rc = write_f64(ctx, o, DSET("water"), 1, np, 0, water, "kg")))
        return rc;
    if ((rc = write_f64(ctx, o, DSET("eigenstrain"), 1, nf, 0, eps0, "-")))
        return rc;
    for (int64_t f = 0; f < nf; f++) {
        o->buf[3 * f] = sig_N[f];
        o->buf[3 * f + 1] = sig_M[f];
        o->buf[3 * f + 2] = sig_L[f];
    }
    if ((rc = write_f64(ctx, o, DSET("traction"), 2, nf, 3, o->buf, "MPa")))
        return rc;
    if (crack_opening && (rc = write_f64(ctx, o, DSET("crack_opening"), 1, nf, 0, crack_opening, "mm")))
        return rc;
#undef DSET
    if ((rc = lasr_h5_attr_f64(ctx, o->live, g, "t_days", t_days)))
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

/* /series/<column> for the rows so far, replacing an earlier /series. */
static int write_series(lasr_ctx *ctx, lasr_couple_output *o, int n_rows, int n_cols, const char *const *cols,
                        const unsigned char *show, const double *rows)
{
    int rc = lasr_h5_remove(ctx, o->live, "/series");
    if (rc)
        return rc;
    double *col = malloc((size_t)(n_rows + 1) * sizeof *col);
    if (!col)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    for (int c = 0; rc == LASR_OK && c < n_cols; c++) {
        if (show && !show[c])
            continue;
        for (int r = 0; r < n_rows; r++)
            col[r] = rows[r * n_cols + c];
        char path[160];
        snprintf(path, sizeof path, "/series/%s", cols[c]);
        const char *unit = strncmp(cols[c], "t_", 2) == 0 ? "day"
                           : strcmp(cols[c], "T_C") == 0 ? "degC"
                           : strcmp(cols[c], "wall_s") == 0 ? "s"
                           : strstr(cols[c], "kg_m3") ? "kg/m3" : "-";
        rc = write_f64(ctx, o, path, 1, n_rows, 0, col, unit);
    }
    free(col);
    return rc;
}

static int write_xdmf(lasr_ctx *ctx, const lasr_couple_output *o, int with_crack)
{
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
    int rc = LASR_OK;
    /* result_particles.xdmf repeats result.xdmf under the name every run kind writes
     * (STEM_particles / STEM_facets, xdmf.h). */
    static const char *const particle_files[2] = {"result.xdmf", "result_particles.xdmf"};
    for (int k = 0; rc == LASR_OK && k < 2; k++) {
        snprintf(path, sizeof path, "%s/%s", o->dir, particle_files[k]);
        rc = lasr_xdmf_write_series(ctx, path, "result.h5", o->m, 0, 2, pstat, o->n_steps, o->t, 4, pfields);
    }
    if (rc == LASR_OK) {
        snprintf(path, sizeof path, "%s/result_facets.xdmf", o->dir);
        rc = lasr_xdmf_write_series(ctx, path, "result.h5", o->m, 1, 1, fstat, o->n_steps, o->t,
                                     with_crack ? 3 : 2, ffields);
    }
    return rc;
}

int lasr_couple_output_publish(lasr_ctx *ctx, lasr_couple_output *o, int n_rows, int n_cols,
                               const char *const *cols, const unsigned char *show, const double *rows,
                               int with_crack)
{
    int rc = write_series(ctx, o, n_rows, n_cols, cols, show, rows);
    if (rc)
        return rc;
    char live[4200], pub[4200], path[4200];
    snprintf(live, sizeof live, "%s/result.h5.tmp", o->dir);
    snprintf(pub, sizeof pub, "%s/result.h5.pub", o->dir);
    snprintf(path, sizeof path, "%s/result.h5", o->dir);
    if ((rc = lasr_h5_flush(ctx, o->live)))
        return rc;
    if (copy_file(live, pub) != 0 || rename(pub, path) != 0) {
        unlink(pub);
        return lasr_error(ctx, LASR_ERR_IO, "%s: cannot publish the results so far (disk full?)", path);
    }
    return write_xdmf(ctx, o, with_crack);
}

int lasr_couple_output_close(lasr_ctx *ctx, lasr_couple_output *o, int n_rows, int n_cols,
                             const char *const *cols, const unsigned char *show, const double *rows,
                             int with_crack)
{
    int rc = write_series(ctx, o, n_rows, n_cols, cols, show, rows);
    if (rc != LASR_OK) {
        lasr_couple_output_abort(o);
        return rc;
    }
    char live[4200], path[4200];
    snprintf(live, sizeof live, "%s/result.h5.tmp", o->dir);
    snprintf(path, sizeof path, "%s/result.h5", o->dir);
    int bad = lasr_h5_close(ctx, &o->live) != LASR_OK;
    if (!bad) {
        int fd = open(live, O_RDONLY);
        bad = fd < 0 || fsync(fd) != 0;
        if (fd >= 0)
            close(fd);
    }
    if (bad || rename(live, path) != 0) {
        unlink(live);
        rc = lasr_error(ctx, LASR_ERR_IO, "%s: cannot finish writing the HDF5 file (disk full?)", path);
    }
    if (rc == LASR_OK)
        rc = write_xdmf(ctx, o, with_crack);
    free(o->buf);
    o->buf = NULL;
    return rc;
}

void lasr_couple_output_abort(lasr_couple_output *o)
{
    if (o->live) {
        lasr_h5_abort(&o->live);
        char live[4200];
        snprintf(live, sizeof live, "%s/result.h5.tmp", o->dir);
        unlink(live);
    }
    free(o->buf);
    free(o->t);
    o->buf = o->t = NULL;
}
