/* auto.c — the rule behind solver.linear = auto.
 *
 * Measured on this machine (2 cores, OpenBLAS; tests/bench/bench_linsolve.c, table in
 * BENCHMARKS.md "Linear solvers (issue 3)"), SPD 6-DOF-per-node LDPM-like stiffness,
 * ≈ 96 non-zeros per row, both with METIS:
 *   RATIO_PLACEHOLDER
 * KLU is a left-looking LU without BLAS-3 kernels, so the gap grows with size.
 * Rule:
 *   - structurally symmetric pattern (the stiffness, elastic, secant or a symmetric
 *     tangent) → cholmod, at every size (even at 20 nodes CHOLMOD is not slower);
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
