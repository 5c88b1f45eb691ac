/* arrhenius.c — least-squares Arrhenius line through (1/T, ln τ) (arrhenius.h).
 *
 * With x = 1/T and y = ln τ, means x̄, ȳ and centred sums
 *   Sxx = Σ (x − x̄)²,  Sxy = Σ (x − x̄)(y − ȳ),  Syy = Σ (y − ȳ)²,
 * the slope is Sxy/Sxx = U/R, the intercept ȳ − slope·x̄ = ln τ0 and
 * r² = Sxy² / (Sxx Syy).  Two passes over the data (means, then centred sums) instead of
 * the one-pass sums, which cancel badly: 1/T varies by a few per cent over a sweep. */
#include "lasr/arrhenius.h"

#include <math.h>

int lasr_arrhenius_fit_times(int n, const double *T_K, const double *tau, lasr_arrhenius_fit *fit)
{
    if (n < 2)
        return LASR_ARRHENIUS_TOO_FEW;
    double mx = 0, my = 0;
    for (int i = 0; i < n; i++) {
        mx += 1.0 / T_K[i];
        my += log(tau[i]);
    }
    mx /= n;
    my /= n;
    double sxx = 0, sxy = 0, syy = 0;
    for (int i = 0; i < n; i++) {
        double dx = 1.0 / T_K[i] - mx, dy = log(tau[i]) - my;
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    if (!(sxx > 0))
        return LASR_ARRHENIUS_ONE_TEMP;
    double slope = sxy / sxx;
    fit->n = n;
    fit->U_kJ_mol = LASR_GAS_R * slope * 1e-3;
    fit->ln_tau0 = my - slope * mx;
    fit->r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 1.0;
    return LASR_ARRHENIUS_OK;
}
