/* test_chem_swelling.c — verification items 20 and 21: the diameter increase of seed
 * Eq. 6 and the facet eigenstrain rule ε_N⁰ = ⟨ΔD_1/2 + ΔD_2/2 − δ_c⟩₊/ℓ. */
#include "asr_alnaggar2013.h"
#include "testlib.h"

#include <math.h>

/* water mass (kg) whose volume is x times that of a sphere of diameter D (mm) */
static double water_for(double D, double x)
{
    return x * M_PI / 6.0 * D * D * D * LASR_ASR_RHO_W_KG_MM3;
}

int main(void)
{
    /* Item 20: V_w = V doubles the volume: ΔD = (2^(1/3) − 1) D, to rounding (1e-14). */
    for (double D = 0.5; D <= 32.0; D *= 2.0)
        CHECK_CLOSE(lasr_asr_dD(D, water_for(D, 1.0)), (cbrt(2.0) - 1.0) * D, 1e-14, 0.0);
    /* small volumes: ΔD = D[(1 + x)^(1/3) − 1] = D x/3 (1 − x/3 + ...), so the relative
     * difference to D x/3 is x/3 — checked to 0.34 x — and it keeps its digits down to
     * x = 1e-15 (no cancellation in the cube root) */
    for (double x = 1e-15; x < 1e-2; x *= 10.0) {
        double D = 8.0, dD = lasr_asr_dD(D, water_for(D, x));
        CHECK_CLOSE(dD, D * x / 3.0, 0.34 * x + 1e-15, 0.0);
    }
    CHECK(lasr_asr_dD(8.0, 0.0) == 0.0);
    /* the seed's form 2(3M/(4πρ_w) + D³/8)^(1/3) − D agrees (moderate x: no cancellation) */
    {
        double D = 12.0, M = water_for(D, 0.05);
        double seed = 2.0 * cbrt(3.0 * M / (4.0 * M_PI * LASR_ASR_RHO_W_KG_MM3) + D * D * D / 8.0) - D;
        CHECK_CLOSE(lasr_asr_dD(D, M), seed, 1e-12, 0.0);
    }

    /* Item 21: zero while ΔD_1/2 + ΔD_2/2 < δ_c; never negative; (ΔD_1 + ΔD_2)/(2ℓ) when
     * δ_c = 0, exactly (one addition, one halving, one division). */
    CHECK(lasr_asr_facet_eigenstrain(0.01, 0.02, 0.016, 10.0) == 0.0);
    CHECK(lasr_asr_facet_eigenstrain(0.01, 0.02, 0.015, 10.0) == 0.0);
    CHECK_CLOSE(lasr_asr_facet_eigenstrain(0.01, 0.03, 0.015, 10.0), 0.005 / 10.0, 1e-12, 0.0);
    int never_negative = 1, exact = 1;
    unsigned long long seed = 12345;
    for (int k = 0; k < 100000; k++) {
        /* a small LCG gives reproducible arguments over wide ranges */
        double u[4];
        for (int j = 0; j < 4; j++) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            u[j] = (double)(seed >> 11) / 9007199254740992.0;
        }
        double d1 = 0.1 * u[0], d2 = 0.1 * u[1], dc = 0.1 * u[2], ell = 1.0 + 20.0 * u[3];
        never_negative &= lasr_asr_facet_eigenstrain(d1, d2, dc, ell) >= 0.0;
        exact &= lasr_asr_facet_eigenstrain(d1, d2, 0.0, ell) == (0.5 * d1 + 0.5 * d2) / ell;
        double e0 = (d1 + d2) / (2.0 * ell);
        exact &= fabs(lasr_asr_facet_eigenstrain(d1, d2, 0.0, ell) - e0) <= 2.3e-16 * e0;
        if (0.5 * d1 + 0.5 * d2 < dc)
            never_negative &= lasr_asr_facet_eigenstrain(d1, d2, dc, ell) == 0.0;
    }
    CHECK(never_negative);
    CHECK(exact);
    return lasr_test_finish();
}
