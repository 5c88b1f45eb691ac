/* cmd_mesh.c — `lasr mesh`: the mesostructure only.  Writes DIR/mesh.h5 (particles,
 * tets, facets, cells, resolved scenario; the facet detail with output.mesh_detail: full),
 * DIR/mesh.xdmf (ParaView: particles with diameter, facets with area), its one-grid
 * siblings mesh_particles.xdmf and mesh_facets.xdmf (meshio) and DIR/summary.json.
 * The mesh is generated before the folder is created, so bad input writes nothing. */
#include "cli.h"
#include "lasr/geom.h"
#include "lasr/h5.h"
#include "lasr/run.h"
#include "lasr/summary.h"
#include "lasr/xdmf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double aggregate_volume(const lasr_mesh *m)
{
    double v = 0.0;
    for (int64_t i = 0; i < m->n_particles; i++)
        if (!m->surface[i])
            v += M_PI / 6.0 * m->d[i] * m->d[i] * m->d[i];
    return v;
}

static double cells_volume(const lasr_mesh *m)
{
    double v = 0.0;
    for (int64_t i = 0; i < m->n_particles; i++)
        v += m->cell_volume[i];
    return v;
}

/* Write mesh.h5 + mesh.xdmf (and its one-grid siblings). */
static int write_mesh_files(lasr_ctx *ctx, const lasr_scenario *s, const lasr_mesh *m, const char *dir)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/mesh.h5", dir);
    lasr_h5 *h5;
    int rc = lasr_h5_create(ctx, path, &h5);
    if (rc != LASR_OK)
        return rc;
    int full = strcmp(lasr_scn_str(s, "output.mesh_detail"), "full") == 0;
    rc = lasr_h5_write_mesh(ctx, h5, m, full);
    if (rc == LASR_OK)
        rc = lasr_scene_write_provenance(ctx, h5, s);
    if (rc != LASR_OK) {
        lasr_h5_abort(&h5);
        return rc;
    }
    rc = lasr_h5_close(ctx, &h5);
    if (rc != LASR_OK)
        return rc;
    static const lasr_xdmf_field fields[] = {
        {"diameter", 0, 1, "/mesh/particles/diameter"},
        {"boundary", 0, 1, "/mesh/particles/boundary"},
        {"cell_volume", 0, 1, "/mesh/particles/cell_volume"},
        {"area", 1, 1, "/mesh/facets/area"},
        {"length", 1, 1, "/mesh/facets/length"}, /* these two with the full detail only */
        {"normal", 1, 3, "/mesh/facets/n"},
    };
    snprintf(path, sizeof path, "%s/mesh.xdmf", dir);
    return lasr_xdmf_write(ctx, path, "mesh.h5", m, (int)(sizeof fields / sizeof fields[0]), fields, 0,
                           NULL, 0, NULL);
}

int lasr_cmd_mesh(lasr_ctx *ctx, const lasr_cli *cli)
{
    double t0 = lasr_wtime();
    lasr_scenario *s = NULL;
    lasr_mesh *m = NULL;
    lasr_summary *sum = NULL;
    lasr_timings t = {0};
    char dir[4096];
    int rc = lasr_scenario_load(ctx, cli->input, cli->n_set, cli->set, &s);
    if (rc == LASR_OK)
        rc = lasr_outdir_check(ctx, cli, lasr_scn_name(s), dir, sizeof dir);
    if (rc == LASR_OK)
        rc = lasr_scene_mesh(ctx, s, &t, &m);
    if (rc == LASR_OK)
        rc = lasr_outdir_prepare(ctx, cli, lasr_scn_name(s), dir, sizeof dir);
    if (rc == LASR_OK) {
        double t1 = lasr_wtime();
        rc = write_mesh_files(ctx, s, m, dir);
        lasr_timings_add(&t, "output", lasr_wtime() - t1);
    }
    if (rc == LASR_OK)
        rc = lasr_summary_create(&sum) == LASR_OK ? LASR_OK : lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    if (rc == LASR_OK) {
        lasr_mix mix;
        lasr_geom_config cfg;
        lasr_scene_geom_config(s, &cfg);
        mix = cfg.mix;
        double vs = m->volume_specimen;
        lasr_summary_str(sum, "status", "ok");
        lasr_summary_str(sum, "lasr_version", LASR_VERSION);
        lasr_summary_str(sum, "scenario", lasr_scn_name(s));
        lasr_summary_int(sum, "n_particles", m->n_particles);
        lasr_summary_int(sum, "n_aggregates", m->n_aggregates);
        lasr_summary_int(sum, "n_tets", m->n_tets);
        lasr_summary_int(sum, "n_facets", m->n_facets);
        lasr_summary_num(sum, "volume_specimen_mm3", vs);
        lasr_summary_num(sum, "volume_cells_mm3", cells_volume(m));
        lasr_summary_num(sum, "aggregate_fraction_target", lasr_mix_simulated_fraction(&mix));
        lasr_summary_num(sum, "aggregate_fraction_achieved", aggregate_volume(m) / vs);
        lasr_summary_num(sum, "wall_s", lasr_wtime() - t0);
        lasr_summary_timings(sum, &t);
        char path[4200];
        snprintf(path, sizeof path, "%s/summary.json", dir);
        rc = lasr_summary_write(ctx, sum, path);
    }
    if (rc == LASR_OK && !cli->quiet)
        printf("lasr mesh: %lld particles (%lld aggregates), %lld tets, %lld facets -> %s (%.2f s)\n",
               (long long)m->n_particles, (long long)m->n_aggregates, (long long)m->n_tets,
               (long long)m->n_facets, dir, lasr_wtime() - t0);
    lasr_summary_destroy(&sum);
    lasr_mesh_destroy(&m);
    lasr_scenario_destroy(&s);
    return rc == LASR_OK ? 0 : lasr_cli_fail(ctx, rc);
}
