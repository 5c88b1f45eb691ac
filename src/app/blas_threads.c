/* blas_threads.c — one BLAS thread unless the user asks for more.
 *
 * CHOLMOD's supernodal factorization calls BLAS; OpenBLAS starts one thread per core and
 * its idle threads spin.  Measured on the 2-core machine (BENCHMARKS.md, "BLAS threads"):
 * the same wall time with one thread, and half the CPU (the default scene: 4.1 user +
 * 2.2 sys s against 3.1 + 0.5 s; a small ldpm run: 11.5 against 6.0 CPU s), which a sweep
 * running variants side by side (-j) gets back as throughput.  The setter is looked up at
 * run time, so that any BLAS (reference BLAS, BLIS, MKL via the Debian alternatives)
 * works, and OPENBLAS_NUM_THREADS / OMP_NUM_THREADS, when set, keep their meaning.
 */
#define _GNU_SOURCE
#include "cli.h"

#include <dlfcn.h>
#include <stdlib.h>

void lasr_app_blas_threads(void)
{
    if (getenv("OPENBLAS_NUM_THREADS") || getenv("OMP_NUM_THREADS"))
        return;
    void (*set)(int) = (void (*)(int))dlsym(RTLD_DEFAULT, "openblas_set_num_threads");
    if (set)
        set(1);
}
