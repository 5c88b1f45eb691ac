/* auto.c — the rule behind solver.linear = auto.
 *
 * Measured on this machine (2 cores, OpenBLAS; tests/bench/bench_linsolve.c, table in
 * BENCHMARKS.md "Linear solvers (issue 3)"), SPD 6-DOF-per-node LDPM-like stiffness on
 * the Delaunay edges of random points, ≈ 95 non-zeros per row, both with METIS,
 * KLU time / CHOLMOD time:
 *     nodes     factor   refactor   solve
 *        20      0.25      0.3      ≈ 0.5    (all below 5 ms)
 *       100      1.0       0.7      ≈ 0.7    (all below 20 ms)
 *      1000     12        14        4
 *     10000     53        65       16        (KLU 299 s of single-thread CPU vs
 *                                              CHOLMOD 5.6 s wall; toolchain.md's KLU
 *                                              169 s would give 30×)
 * At 50 000 nodes KLU was not run (extrapolated from the growth 10³ → 10⁴: hours and
 * > 10 GB); CHOLMOD factors it in 439 s here under a load of 10 on 2 cores
 * (toolchain.md: 132 s on an idle machine).  KLU is a left-looking LU without BLAS-3
 * kernels and stores L and U (2× the factor of a Cholesky), so the gap grows with size.
 * Rule:
 *   - structurally symmetric pattern (the stiffness, elastic, secant or a symmetric
 *     tangent) → cholmod, at every size: KLU wins only below ≈ 100 nodes, where both
 *     take milliseconds, so a size switch would buy nothing;
 *   - structurally nonsymmetric pattern → klu (CHOLMOD factors symmetric matrices
 *     only).
 * A numerically nonsymmetric matrix on a symmetric pattern cannot be told from the
 * pattern; CHOLMOD would factor its lower triangle, and the residual check after the
 * solve (linsolve.c) reports the mismatch as LASR_ERR_NUMERIC.  Callers that assemble
 * a nonsymmetric tangent ask for klu explicitly.
 */
#include "linsolve/linsolve_impl.h"

lasr_linsolve_kind lasr_linsolve_auto_pick(int64_t n, int structurally_symmetric)
{
    (void)n;
    return structurally_symmetric ? LASR_LINSOLVE_CHOLMOD : LASR_LINSOLVE_KLU;
}
