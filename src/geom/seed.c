/* seed.c — the one seeding rule of lasr's random generators (geom.h).
 *
 * Each purpose (sieve, placement, boundary jitter) has its own mt19937 generator, seeded
 * with a 32-bit value derived from the scenario's mesostructure.seed by SplitMix64
 * (Steele, Lea & Flood 2014) with a distinct stream constant:
 *   z = seed + stream · 0x9E3779B97F4A7C15, then the SplitMix64 finaliser of z,
 * folded to 32 bits (GSL's mt19937 uses only 32 bits of its seed).  The streams do not
 * overlap in an obvious way, and a scene that draws only the sieve (chemistry only)
 * draws the same aggregates as the mesh of the same seed. */
#include "lasr/geom.h"

unsigned long lasr_seed_derive(uint64_t seed, lasr_rng_stream stream)
{
    uint64_t z = seed + (uint64_t)stream * 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (unsigned long)((z ^ (z >> 32)) & 0xffffffffull);
}

gsl_rng *lasr_rng_create(uint64_t seed, lasr_rng_stream stream)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    if (r)
        gsl_rng_set(r, lasr_seed_derive(seed, stream));
    return r;
}
