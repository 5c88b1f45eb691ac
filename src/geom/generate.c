/* generate.c — the mesostructure pipeline (ldpm.md §1–3):
 * sieve → placement → boundary nodes → Delaunay → tessellation, each stage timed.
 *
 * Determinism: one mt19937 generator per purpose (sieve, placement, boundary jitter),
 * each seeded with a 32-bit value derived from cfg->seed by SplitMix64 (Steele, Lea &
 * Flood 2014) with a distinct stream constant, so the streams do not overlap in an
 * obvious way and the same seed gives the same bytes.  GSL's mt19937 uses only 32 bits
 * of its seed, hence the folding of the 64-bit hash.
 * Specimen volume is exact: prism abc, cylinder πR²h.  For the cylinder the tessellated
 * volume is that of the polygonal hull of the boundary nodes, slightly smaller.
 */
#include "lasr/geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { STREAM_SIEVE = 1, STREAM_PLACEMENT = 2, STREAM_BOUNDARY = 3 };

static unsigned long derive_seed(uint64_t seed, uint64_t stream)
{
    uint64_t z = seed + stream * 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (unsigned long)((z ^ (z >> 32)) & 0xffffffffull);
}

static gsl_rng *make_rng(uint64_t seed, uint64_t stream)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    if (r)
        gsl_rng_set(r, derive_seed(seed, stream));
    return r;
}

double lasr_specimen_volume(const lasr_specimen *s)
{
    switch (s->shape) {
    case LASR_SHAPE_PRISM:
        return s->size[0] * s->size[1] * s->size[2];
    case LASR_SHAPE_CYLINDER:
        return M_PI * 0.25 * s->diameter * s->diameter * s->height;
    default:
        return -1.0; /* external: only the mesh knows (sum of tet volumes) */
    }
}

static int check_config(lasr_ctx *ctx, const lasr_geom_config *c)
{
    const lasr_specimen *s = &c->specimen;
    const lasr_mix *x = &c->mix;
    if (s->shape == LASR_SHAPE_PRISM) {
        if (!(s->size[0] > 0 && s->size[1] > 0 && s->size[2] > 0))
            return lasr_error(ctx, LASR_ERR_INPUT, "prism edges must be > 0 (got %g x %g x %g mm)",
                              s->size[0], s->size[1], s->size[2]);
    } else if (s->shape == LASR_SHAPE_CYLINDER) {
        if (!(s->diameter > 0 && s->height > 0))
            return lasr_error(ctx, LASR_ERR_INPUT,
                              "cylinder diameter and height must be > 0 (got %g, %g mm)",
                              s->diameter, s->height);
    } else {
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "mesh generation supports prism and cylinder specimens only");
    }
    if (!(x->d_min > 0 && x->d_max > x->d_min))
        return lasr_error(ctx, LASR_ERR_INPUT, "need 0 < d_min < d_max (got %g, %g mm)", x->d_min,
                          x->d_max);
    if (!(x->fuller_n > 0 && x->fuller_n < 3))
        return lasr_error(ctx, LASR_ERR_INPUT, "Fuller exponent must be in (0, 3) (got %g)",
                          x->fuller_n);
    if (!(x->rho_cement > 0 && x->rho_water > 0 && x->cement_kg_m3 >= 0 && x->water_cement >= 0
          && x->air_fraction >= 0 && x->air_fraction < 1))
        return lasr_error(ctx, LASR_ERR_INPUT, "mix design has a negative or zero density/content");
    if (!(c->gap_kappa >= 0))
        return lasr_error(ctx, LASR_ERR_INPUT, "gap kappa must be >= 0 (got %g)", c->gap_kappa);
    if (!(c->surface_clearance >= 0))
        return lasr_error(ctx, LASR_ERR_INPUT, "surface clearance must be >= 0 (got %g d0)",
                          c->surface_clearance);
    if (!(c->boundary_spacing >= 1.0 && c->boundary_spacing <= 2.0))
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "boundary node spacing must be in [1, 2] d0 (got %g)", c->boundary_spacing);
    return LASR_OK;
}

int lasr_mesh_generate(lasr_ctx *ctx, const lasr_geom_config *cfg, lasr_timings *tm,
                       lasr_mesh **out)
{
    int status = check_config(ctx, cfg);
    if (status)
        return status;
    const lasr_specimen *s = &cfg->specimen;
    double d0 = cfg->mix.d_min, vspec = lasr_specimen_volume(s);
    gsl_rng *rs = make_rng(cfg->seed, STREAM_SIEVE), *rp = make_rng(cfg->seed, STREAM_PLACEMENT),
            *rb = make_rng(cfg->seed, STREAM_BOUNDARY);
    double *d = NULL, *xa = NULL, *xb = NULL;
    uint8_t *sb = NULL;
    int64_t na = 0, nb = 0;
    lasr_mesh *m = NULL;
    if (!rs || !rp || !rb) {
        status = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for random generators");
        goto done;
    }

    double t0 = lasr_wtime();
    if ((status = lasr_sieve_sample(ctx, &cfg->mix, vspec, rs, &d, &na)))
        goto done;
    double t1 = lasr_wtime();
    lasr_timings_add(tm, "sieve", t1 - t0);

    xa = malloc((size_t)(3 * na + 3) * sizeof *xa);
    if (!xa) {
        status = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for %lld aggregates", (long long)na);
        goto done;
    }
    if ((status = lasr_place_aggregates(ctx, cfg, na, d, rp, xa)))
        goto done;
    double t2 = lasr_wtime();
    lasr_timings_add(tm, "placement", t2 - t1);

    if ((status = lasr_boundary_nodes(ctx, s, cfg->boundary_spacing * d0, rb, &nb, &xb, &sb)))
        goto done;
    if (lasr_mesh_alloc_particles(&m, na + nb)) {
        status = lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for %lld particles",
                            (long long)(na + nb));
        goto done;
    }
    m->specimen = *s;
    m->d0 = d0;
    m->n_aggregates = na;
    m->volume_specimen = vspec;
    memcpy(m->x, xa, (size_t)(3 * na) * sizeof *xa);
    memcpy(m->d, d, (size_t)na * sizeof *d);
    memcpy(m->x + 3 * na, xb, (size_t)(3 * nb) * sizeof *xb);
    memcpy(m->surface + na, sb, (size_t)nb);
    for (int64_t i = na; i < na + nb; i++)
        m->d[i] = 1.1 * d0;
    double t3 = lasr_wtime();
    lasr_timings_add(tm, "boundary", t3 - t2);

    if ((status = lasr_delaunay(ctx, m->n_particles, m->x, &m->n_tets, &m->tet)))
        goto done;
    double t4 = lasr_wtime();
    lasr_timings_add(tm, "delaunay", t4 - t3);

    if ((status = lasr_tessellate(ctx, m)))
        goto done;
    for (int64_t i = 0; i < m->n_particles; i++)
        if (!(m->cell_volume[i] > 0.0)) {
            status = lasr_error(ctx, LASR_ERR_NUMERIC,
                                "tessellation: particle %lld has cell volume %g mm^3",
                                (long long)i, m->cell_volume[i]);
            goto done;
        }
    lasr_timings_add(tm, "tessellation", lasr_wtime() - t4);

    double va = 0.0;
    for (int64_t i = 0; i < na; i++)
        va += M_PI / 6.0 * d[i] * d[i] * d[i];
    lasr_log(ctx, LASR_LOG_INFO,
             "mesh: %lld aggregates (%.4g-%.4g mm), volume fraction %.4f (target v_a0 = %.4f), "
             "%lld boundary nodes, %lld tets, %lld facets",
             (long long)na, na ? d[na - 1] : 0.0, na ? d[0] : 0.0, va / vspec,
             lasr_mix_simulated_fraction(&cfg->mix), (long long)nb, (long long)m->n_tets,
             (long long)m->n_facets);
    *out = m;
    m = NULL;

done:
    lasr_mesh_destroy(&m);
    free(d);
    free(xa);
    free(xb);
    free(sb);
    gsl_rng_free(rs);
    gsl_rng_free(rp);
    gsl_rng_free(rb);
    return status;
}
