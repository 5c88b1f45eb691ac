/* arrhenius.h — apparent activation energy from characteristic times at several
 * temperatures.
 *
 *   τ(T) = τ0 exp(U / (R T))   ⇔   ln τ = ln τ0 + (U/R) · (1/T)
 *
 * The straight line of ln τ against 1/T is fitted by ordinary least squares; its slope
 * times the gas constant R is the activation energy U, its intercept ln τ0.  Used on the
 * τ_c and τ_l of Larive fits (larive.h) across the temperatures of a sweep.
 */
#ifndef LASR_ARRHENIUS_H
#define LASR_ARRHENIUS_H

#define LASR_GAS_R 8.314462618 /* J/(mol K), CODATA 2018 */

typedef enum {
    LASR_ARRHENIUS_OK = 0,
    LASR_ARRHENIUS_TOO_FEW,    /* fewer than 2 points */
    LASR_ARRHENIUS_ONE_TEMP,   /* every point at the same temperature: no slope */
} lasr_arrhenius_status;

typedef struct lasr_arrhenius_fit {
    int n;             /* points fitted */
    double U_kJ_mol;   /* activation energy R · slope, kJ/mol */
    double ln_tau0;    /* intercept, ln of the time unit of tau */
    double r2;         /* coefficient of determination of the line (1 when ln τ is constant) */
} lasr_arrhenius_fit;

/* Fit n points (T_K[i] > 0 in kelvin, tau[i] > 0); returns a lasr_arrhenius_status,
 * `fit` filled on OK only.  Allocates nothing. */
int lasr_arrhenius_fit_times(int n, const double *T_K, const double *tau, lasr_arrhenius_fit *fit);

#endif
