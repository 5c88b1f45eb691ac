/* auto.c — the rule behind solver.linear = auto.
 *
 * The measurements behind it (tests/bench/bench_linsolve.c, KLU against CHOLMOD on the
 * same SPD LDPM-like stiffness from 20 to 50 000 nodes) are in BENCHMARKS.md "Linear
 * solvers (issue 3)": CHOLMOD's supernodal BLAS-3 Cholesky wins from about 100 nodes up
 * and the gap grows with size, since KLU is a left-looking LU without BLAS-3 kernels that
 * stores both L and U.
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
