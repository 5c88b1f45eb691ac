/* bench_law.c — throughput of the Cusatis 2011 facet-law kernel (models/facet_cusatis2011.c)
 * on one large batch of facets in mixed states (tension, compression, shear; lengths 5–15
 * mm), with and without the tangent: CPU nanoseconds per facet evaluation.  A benchmark,
 * not a test (BENCHMARKS.md); was printed by unit.test_law_kernel before.
 *
 *     <build>/bench/bench_law [N_FACETS] [REPEATS]        (default 200000 5)
 */
#include "facet_cusatis2011.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define NH LASR_CUSATIS_NHIST

static uint64_t rng = 88172645463325252ULL;
static double urand(void) /* xorshift64, uniform in [0, 1) */
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

int main(int argc, char **argv)
{
    const int64_t n = argc > 1 ? atoll(argv[1]) : 200000;
    const int reps = argc > 2 ? atoi(argv[2]) : 5;
    if (n < 1 || reps < 1) {
        fprintf(stderr, "usage: bench_law [N_FACETS >= 1] [REPEATS >= 1]\n");
        return 2;
    }
    lasr_facet_cusatis_params p;
    lasr_facet_cusatis_params_init(&p, "part2");
    double *a = malloc((size_t)n * (7 + 2 * NH + 9) * sizeof(double));
    if (!a) {
        fprintf(stderr, "bench_law: out of memory for %lld facets\n", (long long)n);
        return 4;
    }
    double *eN = a, *eM = a + n, *eL = a + 2 * n, *ell = a + 3 * n, *sN = a + 4 * n,
           *sM = a + 5 * n, *sL = a + 6 * n, *ho = a + 7 * n, *hn = ho + NH * n, *K = hn + NH * n;
    const double et = p.sigma_t / p.E0;
    for (int64_t f = 0; f < n; f++) {
        eN[f] = 3 * et * (urand() - 0.3);
        eM[f] = 2 * et * (urand() - 0.5);
        eL[f] = 2 * et * (urand() - 0.5);
        ell[f] = 5 + 10 * urand();
    }
    lasr_facet_law_cusatis2011.init_history(&p, n, ho, n);
    lasr_facet_batch b = {n, eN, eM, eL, NULL, ell, NULL, sN, sM, sL, NULL, n, ho, hn, n};
    int bad = 0;
    for (int t = 0; t < 2; t++) {
        b.tangent = t ? K : NULL;
        clock_t c0 = clock();
        for (int r = 0; r < reps; r++)
            bad |= lasr_facet_law_cusatis2011.eval(&p, &b) != 0;
        double ns = 1e9 * (double)(clock() - c0) / CLOCKS_PER_SEC / ((double)reps * (double)n);
        printf("kernel: %.1f ns per facet evaluation %s (mixed states, %lld facets, %d repeats)\n", ns,
               t ? "with tangent" : "without tangent", (long long)n, reps);
    }
    free(a);
    return bad ? 3 : 0;
}
