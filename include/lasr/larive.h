/* larive.h — Larive's expansion curve and its least-squares fit.
 *
 *   ε(t) = ε∞ (1 − e^{−t/τ_c}) / (1 + e^{−(t − τ_l)/τ_c})
 *
 * (Larive 1998, LCPC; Ulm et al. 2000, J. Eng. Mech. 126): ε∞ the asymptotic expansion,
 * τ_c the characteristic time, τ_l the latency time (days).  The fit is GSL's nonlinear
 * least squares (gsl_multifit_nlinear, trust region with Levenberg–Marquardt steps) in
 * the log-parameters (ln ε∞, ln τ_c, ln τ_l), which keeps all three positive.
 */
#ifndef LASR_LARIVE_H
#define LASR_LARIVE_H

typedef struct lasr_larive {
    double eps_inf, tau_c, tau_l;
} lasr_larive;

typedef enum {
    LASR_LARIVE_OK = 0,
    LASR_LARIVE_TOO_FEW,      /* fewer than 4 points with t > 0 */
    LASR_LARIVE_NO_GROWTH,    /* the curve never rises above zero */
    LASR_LARIVE_NO_CONVERGE,  /* the solver failed or left non-finite parameters */
} lasr_larive_status;

typedef struct lasr_larive_fit {
    lasr_larive p;
    double rms;     /* root-mean-square residual */
    double rel_rms; /* rms / max |y| */
    int iterations;
} lasr_larive_fit;

/* ε(t) of the curve. */
double lasr_larive_eval(const lasr_larive *p, double t);
/* The start point of the fit, from the curve itself: ε∞ = max y, τ_l = time at half the
 * maximum, τ_c = half the time from 27 % to 73 % of the maximum (the logistic factor
 * goes from σ(−1) to σ(1) in 2 τ_c).  Returns a lasr_larive_status. */
int lasr_larive_guess(int n, const double *t, const double *y, lasr_larive *p0);
/* Fit the n points (t_i, y_i); returns a lasr_larive_status, `fit` filled on OK only. */
int lasr_larive_fit_curve(int n, const double *t, const double *y, lasr_larive_fit *fit);
/* One-line reason of a status ("ok", "too few points", ...). */
const char *lasr_larive_status_name(int status);

#endif
