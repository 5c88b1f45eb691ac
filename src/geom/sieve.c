/* sieve.c — mix design and Fuller-curve size sampling (ldpm.md §1).
 *
 *   v_a  = 1 − c/ρ_c − w/ρ_w − v_air,          w = (w/c)·c
 *   v_a0 = [1 − (d0/da)^nF] v_a                 (simulated fraction of sizes in [d0, da])
 *   number CDF with q = 3 − nF:  P(d) = [1 − (d0/d)^q] / [1 − (d0/da)^q]
 *   inverse:  d(P) = d0 [1 − P (1 − (d0/da)^q)]^(−1/q)
 *   ⟨d³⟩ = q d0^q / [1 − (d0/da)^q] · (da^nF − d0^nF)/nF
 * Source: Cusatis, Pelessone & Mencarelli (2011) Part I, §2.
 */
#include "lasr/geom.h"

#include <math.h>
#include <stdlib.h>

double lasr_mix_aggregate_fraction(const lasr_mix *mix)
{
    double c = mix->cement_kg_m3, w = mix->water_cement * c;
    return 1.0 - c / mix->rho_cement - w / mix->rho_water - mix->air_fraction;
}

double lasr_mix_simulated_fraction(const lasr_mix *mix)
{
    return (1.0 - pow(mix->d_min / mix->d_max, mix->fuller_n)) * lasr_mix_aggregate_fraction(mix);
}

double lasr_sieve_mean_cube(const lasr_mix *mix)
{
    double d0 = mix->d_min, da = mix->d_max, nF = mix->fuller_n, q = 3.0 - nF;
    return q * pow(d0, q) / (1.0 - pow(d0 / da, q)) * (pow(da, nF) - pow(d0, nF)) / nF;
}

double lasr_sieve_diameter(const lasr_mix *mix, double P)
{
    double d0 = mix->d_min, da = mix->d_max, q = 3.0 - mix->fuller_n;
    return d0 * pow(1.0 - P * (1.0 - pow(d0 / da, q)), -1.0 / q);
}

double lasr_sieve_cdf(const lasr_mix *mix, double d)
{
    double d0 = mix->d_min, da = mix->d_max, q = 3.0 - mix->fuller_n;
    if (d <= d0)
        return 0.0;
    if (d >= da)
        return 1.0;
    return (1.0 - pow(d0 / d, q)) / (1.0 - pow(d0 / da, q));
}

static int descending(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x < y) - (x > y);
}

int lasr_sieve_sample(lasr_ctx *ctx, const lasr_mix *mix, double volume_mm3, gsl_rng *rng,
                      double **d_out, int64_t *n_out)
{
    double target = lasr_mix_simulated_fraction(mix) * volume_mm3;
    if (!(target > 0.0))
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "mix design leaves no aggregate volume to simulate (v_a0 = %g)",
                          lasr_mix_simulated_fraction(mix));
    /* Expected count plus a margin; grown geometrically if the draw runs long. */
    double expect = target / (M_PI / 6.0 * lasr_sieve_mean_cube(mix));
    if (expect > 5e8)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "about %.3g aggregates would be needed; raise d_min or shrink the specimen",
                          expect);
    size_t cap = (size_t)(1.1 * expect) + 16, n = 0;
    double *d = malloc(cap * sizeof *d), vol = 0.0;
    if (!d)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory sampling %zu aggregate sizes", cap);
    while (vol < target) {
        double di = lasr_sieve_diameter(mix, gsl_rng_uniform_pos(rng));
        double vi = M_PI / 6.0 * di * di * di;
        /* Keep the last particle only if it brings the volume closer to the target. */
        if (vol + vi > target && (vol + vi - target) > (target - vol))
            break;
        if (n == cap) {
            cap *= 2;
            double *nd = realloc(d, cap * sizeof *d);
            if (!nd) {
                free(d);
                return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory sampling aggregate sizes");
            }
            d = nd;
        }
        d[n++] = di;
        vol += vi;
    }
    qsort(d, n, sizeof *d, descending);
    *d_out = d;
    *n_out = (int64_t)n;
    return LASR_OK;
}
