/* chem_vector.c — the N_Vector operations CVODE calls on our state vectors, in place of
 * the vector type's own.  Why: Debian's SUNDIALS 6.4.1 library is built without
 * optimisation (its N_VLinearSum spills every operand to the stack), and these passes, not
 * the model, dominated the integration (BENCHMARKS.md "Chemistry").  Each operation follows
 * the definition of the SUNDIALS N_Vector API (user guide, "Description of the
 * NVECTOR operations"); element-wise operations compute every entry with the same
 * expression in the same order as the definition, so the result does not depend on how
 * the range is split among threads.  The sums (WRMS norm, dot product) use a fixed
 * slicing independent of the thread count (det_sum below).  The thread count comes from
 * the vector: 1 for a serial vector, its own for SUNDIALS' OpenMP vector, whose clone,
 * destroy and array access are kept. */
#include "chem_impl.h"

#include <math.h>
#include <nvector/nvector_serial.h>
#ifdef LASR_HAVE_NVECOPENMP
#include <nvector/nvector_openmp.h>
#endif

#define LASR_PRAGMA(x) _Pragma(#x)
#define PFOR(nt, n) LASR_PRAGMA(omp parallel for num_threads(nt) schedule(static) if ((nt) > 1 && (n) > PAR_MIN))
#define MAX_FUSED 16 /* vectors per fused call handled in one pass (CVODE uses ≤ 6) */

static int vec_threads(N_Vector x)
{
#ifdef LASR_HAVE_NVECOPENMP
    if (N_VGetVectorID(x) == SUNDIALS_NVEC_OPENMP)
        return NV_NUM_THREADS_OMP(x);
#else
    (void)x;
#endif
    return 1;
}

#define VD(v) N_VGetArrayPointer(v)

static void op_linearsum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z)
{
    const double *xd = VD(x), *yd = VD(y);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++)
        zd[i] = a * xd[i] + b * yd[i];
}

static void op_const(realtype c, N_Vector z)
{
    double *zd = VD(z);
    sunindextype n = N_VGetLength(z);
    int nt = vec_threads(z);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++)
        zd[i] = c;
}

static void op_prod(N_Vector x, N_Vector y, N_Vector z)
{
    const double *xd = VD(x), *yd = VD(y);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++)
        zd[i] = xd[i] * yd[i];
}

static void op_div(N_Vector x, N_Vector y, N_Vector z)
{
    const double *xd = VD(x), *yd = VD(y);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++)
        zd[i] = xd[i] / yd[i];
}

static void op_scale(realtype c, N_Vector x, N_Vector z)
{
    const double *xd = VD(x);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++)
        zd[i] = c * xd[i];
}

static void op_abs(N_Vector x, N_Vector z)
{
    const double *xd = VD(x);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++)
        zd[i] = fabs(xd[i]);
}

static void op_inv(N_Vector x, N_Vector z)
{
    const double *xd = VD(x);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++)
        zd[i] = 1.0 / xd[i];
}

static void op_addconst(N_Vector x, realtype b, N_Vector z)
{
    const double *xd = VD(x);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++)
        zd[i] = xd[i] + b;
}

/* z_i = 1 if |x_i| >= c, else 0 */
static void op_compare(realtype c, N_Vector x, N_Vector z)
{
    const double *xd = VD(x);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++)
        zd[i] = fabs(xd[i]) >= c ? 1.0 : 0.0;
}

/* z = 1/x; false if some x_i = 0 */
static booleantype op_invtest(N_Vector x, N_Vector z)
{
    const double *xd = VD(x);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x), bad = 0;
    (void)nt;
    LASR_PRAGMA(omp parallel for num_threads(nt) schedule(static) reduction(| : bad) if (nt > 1 && n > PAR_MIN))
    for (sunindextype i = 0; i < n; i++) {
        if (xd[i] == 0.0)
            bad = 1;
        else
            zd[i] = 1.0 / xd[i];
    }
    return bad ? SUNFALSE : SUNTRUE;
}

/* Constraint codes c_i: 2 x > 0, 1 x ≥ 0, −1 x ≤ 0, −2 x < 0, 0 none.  m_i = 1 where x_i
 * violates its constraint, else 0; true if none is violated. */
static booleantype op_constrmask(N_Vector c, N_Vector x, N_Vector m)
{
    const double *cd = VD(c), *xd = VD(x);
    double *md = VD(m);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x), bad = 0;
    (void)nt;
    LASR_PRAGMA(omp parallel for num_threads(nt) schedule(static) reduction(| : bad) if (nt > 1 && n > PAR_MIN))
    for (sunindextype i = 0; i < n; i++) {
        double p = xd[i] * cd[i], ac = fabs(cd[i]);
        int fail = (ac > 1.5 && p <= 0.0) || (ac > 0.5 && p < 0.0);
        md[i] = fail ? 1.0 : 0.0;
        bad |= fail;
    }
    return bad ? SUNFALSE : SUNTRUE;
}

/* min over denom_i ≠ 0 of num_i/denom_i (BIG_REAL if none) */
static realtype op_minquotient(N_Vector num, N_Vector denom)
{
    const double *nd = VD(num), *dd = VD(denom);
    sunindextype n = N_VGetLength(num);
    int nt = vec_threads(num);
    double q = BIG_REAL;
    (void)nt;
    LASR_PRAGMA(omp parallel for num_threads(nt) schedule(static) reduction(min : q) if (nt > 1 && n > PAR_MIN))
    for (sunindextype i = 0; i < n; i++)
        if (dd[i] != 0.0 && nd[i] / dd[i] < q)
            q = nd[i] / dd[i];
    return q;
}

static realtype op_min(N_Vector x)
{
    const double *xd = VD(x);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    double m = n > 0 ? xd[0] : BIG_REAL;
    (void)nt;
    LASR_PRAGMA(omp parallel for num_threads(nt) schedule(static) reduction(min : m) if (nt > 1 && n > PAR_MIN))
    for (sunindextype i = 0; i < n; i++)
        m = xd[i] < m ? xd[i] : m;
    return m;
}

static realtype op_maxnorm(N_Vector x)
{
    const double *xd = VD(x);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    double m = 0.0;
    (void)nt;
    LASR_PRAGMA(omp parallel for num_threads(nt) schedule(static) reduction(max : m) if (nt > 1 && n > PAR_MIN))
    for (sunindextype i = 0; i < n; i++)
        m = fabs(xd[i]) > m ? fabs(xd[i]) : m;
    return m;
}

/* Σ_i x_i w_i (w = NULL: Σ x_i², wsq = 1: Σ (x_i w_i)²) in an order that depends on
 * neither the thread count nor the vector type: NORM_CHUNKS fixed slices, each summed
 * with four interleaved accumulators (i mod 4), the slices then added in order.  The four
 * accumulators also break the dependency chain of a single running sum (latency bound). */
#define NORM_CHUNKS 64
static double det_sum(const double *x, const double *w, sunindextype n, int wsq, int nt)
{
    double part[NORM_CHUNKS];
    (void)nt;
    LASR_PRAGMA(omp parallel for num_threads(nt) schedule(static) if (nt > 1 && n > PAR_MIN))
    for (int k = 0; k < NORM_CHUNKS; k++) {
        sunindextype i = (sunindextype)((int64_t)n * k / NORM_CHUNKS);
        sunindextype e = (sunindextype)((int64_t)n * (k + 1) / NORM_CHUNKS);
        double a[4] = {0.0, 0.0, 0.0, 0.0};
        if (wsq) {
            for (; i + 4 <= e; i += 4)
                for (int j = 0; j < 4; j++) {
                    double v = x[i + j] * w[i + j];
                    a[j] += v * v;
                }
            for (; i < e; i++)
                a[0] += (x[i] * w[i]) * (x[i] * w[i]);
        } else {
            for (; i + 4 <= e; i += 4)
                for (int j = 0; j < 4; j++)
                    a[j] += x[i + j] * w[i + j];
            for (; i < e; i++)
                a[0] += x[i] * w[i];
        }
        part[k] = (a[0] + a[1]) + (a[2] + a[3]);
    }
    double sum = 0.0;
    for (int k = 0; k < NORM_CHUNKS; k++)
        sum += part[k];
    return sum;
}

static realtype op_wrmsnorm(N_Vector x, N_Vector w)
{
    sunindextype n = N_VGetLength(x);
    return sqrt(det_sum(VD(x), VD(w), n, 1, vec_threads(x)) / (double)n);
}

static realtype op_dotprod(N_Vector x, N_Vector y)
{
    return det_sum(VD(x), VD(y), N_VGetLength(x), 0, vec_threads(x));
}

/* Weighted max norm max_i |x_i w_i|, installed in place of the WRMS norm when
 * cfg.norm_max is set.  The RMS over all states divides one aggregate's error by √(n b):
 * with 1e4 aggregates a single one may be 100 times off its tolerance and pass (measured:
 * a 12 mm aggregate at 90 °C overshot its equilibrium water by 1.4e-4 at rtol 1e-6).  The
 * aggregates are independent, so each one is held to its own tolerance. */
static realtype op_wmaxnorm(N_Vector x, N_Vector w)
{
    const double *xv = VD(x), *wv = VD(w);
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    double m = 0.0;
    (void)nt;
    LASR_PRAGMA(omp parallel for num_threads(nt) schedule(static) reduction(max : m) if (nt > 1 && n > PAR_MIN))
    for (sunindextype i = 0; i < n; i++) {
        double v = fabs(xv[i] * wv[i]);
        m = v > m ? v : m;
    }
    return m;
}

/* z = Σ_j c_j X_j, summed left to right per entry (z may be X_0) */
static int op_linearcombination(int nv, realtype *c, N_Vector *X, N_Vector z)
{
    if (nv < 1 || nv > MAX_FUSED)
        return -1;
    const double *xd[MAX_FUSED];
    for (int j = 0; j < nv; j++)
        xd[j] = VD(X[j]);
    double *zd = VD(z);
    sunindextype n = N_VGetLength(z);
    int nt = vec_threads(z);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++) {
        double v = c[0] * xd[0][i];
        for (int j = 1; j < nv; j++)
            v += c[j] * xd[j][i];
        zd[i] = v;
    }
    return 0;
}

/* Z_j = a_j x + Y_j */
static int op_scaleaddmulti(int nv, realtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    if (nv < 1 || nv > MAX_FUSED)
        return -1;
    const double *yd[MAX_FUSED], *xd = VD(x);
    double *zd[MAX_FUSED];
    for (int j = 0; j < nv; j++) {
        yd[j] = VD(Y[j]);
        zd[j] = VD(Z[j]);
    }
    sunindextype n = N_VGetLength(x);
    int nt = vec_threads(x);
    (void)nt;
    PFOR(nt, n)
    for (sunindextype i = 0; i < n; i++) {
        double xi = xd[i];
        for (int j = 0; j < nv; j++)
            zd[j][i] = a[j] * xi + yd[j][i];
    }
    return 0;
}

/* Z_j = c_j X_j */
static int op_scalevectorarray(int nv, realtype *c, N_Vector *X, N_Vector *Z)
{
    for (int j = 0; j < nv; j++)
        op_scale(c[j], X[j], Z[j]);
    return 0;
}

/* Z_j = a X_j + b Y_j */
static int op_linearsumvectorarray(int nv, realtype a, N_Vector *X, realtype b, N_Vector *Y,
                                   N_Vector *Z)
{
    for (int j = 0; j < nv; j++)
        op_linearsum(a, X[j], b, Y[j], Z[j]);
    return 0;
}

static int op_constvectorarray(int nv, realtype c, N_Vector *Z)
{
    for (int j = 0; j < nv; j++)
        op_const(c, Z[j]);
    return 0;
}

/* Install our operations on v (before CVODE clones it).  Operations CVODE does not call
 * with a direct linear solver and no sensitivities (masked norms, L1 and L2 norms, the
 * vector-array forms of the norms and of the fused operations) are cleared where optional
 * (the generic layer then loops over the single-vector operations above) and left to
 * the vector type otherwise. */
void lasr_chem_vec_install(N_Vector v, int norm_max)
{
    N_Vector_Ops o = v->ops;
    o->nvlinearsum = op_linearsum;
    o->nvconst = op_const;
    o->nvprod = op_prod;
    o->nvdiv = op_div;
    o->nvscale = op_scale;
    o->nvabs = op_abs;
    o->nvinv = op_inv;
    o->nvaddconst = op_addconst;
    o->nvdotprod = op_dotprod;
    o->nvmaxnorm = op_maxnorm;
    o->nvwrmsnorm = norm_max ? op_wmaxnorm : op_wrmsnorm;
    o->nvmin = op_min;
    o->nvcompare = op_compare;
    o->nvinvtest = op_invtest;
    o->nvconstrmask = op_constrmask;
    o->nvminquotient = op_minquotient;
    o->nvlinearcombination = op_linearcombination;
    o->nvscaleaddmulti = op_scaleaddmulti;
    o->nvdotprodmulti = NULL;
    o->nvlinearsumvectorarray = op_linearsumvectorarray;
    o->nvscalevectorarray = op_scalevectorarray;
    o->nvconstvectorarray = op_constvectorarray;
    o->nvwrmsnormvectorarray = NULL;
    o->nvwrmsnormmaskvectorarray = NULL;
    o->nvscaleaddmultivectorarray = NULL;
    o->nvlinearcombinationvectorarray = NULL;
}
