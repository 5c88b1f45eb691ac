/* larive.c — Larive's expansion curve and its fit (larive.h).
 *
 * Model, with the logistic factor s = σ(z) = 1/(1 + e^{−z}), z = (t − τ_l)/τ_c and
 * a = e^{−t/τ_c}:   ε = ε∞ (1 − a) s.
 * Derivatives in the log-parameters (x = ln ε∞, ln τ_c, ln τ_l), used as the analytic
 * Jacobian:
 *   ∂ε/∂ln ε∞ = ε
 *   ∂ε/∂ln τ_c = ε∞ [ −a (t/τ_c) s − (1 − a) s (1 − s) z ]
 *   ∂ε/∂ln τ_l = −ε∞ (1 − a) s (1 − s) τ_l/τ_c
 * σ is evaluated on the side of z that cannot overflow.  Residuals are divided by
 * max|y| so that the tolerances are relative whatever the unit of the curve.  Three
 * starts (the curve-based guess and two perturbations of ε∞, τ_c) guard against the
 * flat valley of a curve that has not yet saturated; the lowest cost wins.
 */
#include "lasr/larive.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>
#include <math.h>

static double sigmoid(double z)
{
    if (z >= 0)
        return 1.0 / (1.0 + exp(-z));
    double e = exp(z);
    return e / (1.0 + e);
}

double lasr_larive_eval(const lasr_larive *p, double t)
{
    return p->eps_inf * (1.0 - exp(-t / p->tau_c)) * sigmoid((t - p->tau_l) / p->tau_c);
}

const char *lasr_larive_status_name(int status)
{
    switch (status) {
    case LASR_LARIVE_OK: return "ok";
    case LASR_LARIVE_TOO_FEW: return "too few points";
    case LASR_LARIVE_NO_GROWTH: return "no growth";
    case LASR_LARIVE_NO_CONVERGE: return "not converged";
    }
    return "unknown";
}

/* Time where y first reaches `level` (linear interpolation), or -1. */
static double crossing(int n, const double *t, const double *y, double level)
{
    for (int i = 0; i < n; i++)
        if (y[i] >= level) {
            if (i == 0 || y[i] == y[i - 1])
                return t[i];
            return t[i - 1] + (level - y[i - 1]) * (t[i] - t[i - 1]) / (y[i] - y[i - 1]);
        }
    return -1.0;
}

int lasr_larive_guess(int n, const double *t, const double *y, lasr_larive *p0)
{
    int n_pos = 0;
    double ymax = 0.0, t_end = 0.0;
    for (int i = 0; i < n; i++) {
        if (!isfinite(t[i]) || !isfinite(y[i]))
            return LASR_LARIVE_TOO_FEW;
        if (t[i] > 0)
            n_pos++;
        if (y[i] > ymax)
            ymax = y[i];
        if (t[i] > t_end)
            t_end = t[i];
    }
    if (n_pos < 4)
        return LASR_LARIVE_TOO_FEW;
    if (!(ymax > 0))
        return LASR_LARIVE_NO_GROWTH;
    double th = crossing(n, t, y, 0.5 * ymax);
    double t27 = crossing(n, t, y, 0.2689 * ymax), t73 = crossing(n, t, y, 0.7311 * ymax);
    double tc = 0.5 * (t73 - t27);
    /* A curve that jumps (one step covers the rise) gives no spread: fall back on a
     * fraction of the duration; both times must be positive for the log-parameters. */
    if (!(tc > 1e-3 * t_end))
        tc = 0.1 * t_end;
    if (!(th > 1e-3 * t_end))
        th = 1e-3 * t_end;
    p0->eps_inf = ymax;
    p0->tau_c = tc;
    p0->tau_l = th;
    return LASR_LARIVE_OK;
}

typedef struct fit_data {
    int n;
    const double *t, *y;
    double scale; /* 1 / max|y| */
} fit_data;

static int unpack(const gsl_vector *x, double *E, double *tc, double *tl)
{
    for (int k = 0; k < 3; k++)
        if (!(fabs(gsl_vector_get(x, (size_t)k)) < 700))
            return GSL_EDOM;
    *E = exp(gsl_vector_get(x, 0));
    *tc = exp(gsl_vector_get(x, 1));
    *tl = exp(gsl_vector_get(x, 2));
    return GSL_SUCCESS;
}

static int f_res(const gsl_vector *x, void *user, gsl_vector *r)
{
    const fit_data *d = user;
    lasr_larive p;
    if (unpack(x, &p.eps_inf, &p.tau_c, &p.tau_l))
        return GSL_EDOM;
    for (int i = 0; i < d->n; i++) {
        double v = (lasr_larive_eval(&p, d->t[i]) - d->y[i]) * d->scale;
        if (!isfinite(v))
            return GSL_EDOM;
        gsl_vector_set(r, (size_t)i, v);
    }
    return GSL_SUCCESS;
}

static int f_jac(const gsl_vector *x, void *user, gsl_matrix *J)
{
    const fit_data *d = user;
    double E, tc, tl;
    if (unpack(x, &E, &tc, &tl))
        return GSL_EDOM;
    for (int i = 0; i < d->n; i++) {
        double t = d->t[i], a = exp(-t / tc), z = (t - tl) / tc, s = sigmoid(z);
        double e = E * (1.0 - a) * s;
        gsl_matrix_set(J, (size_t)i, 0, e * d->scale);
        gsl_matrix_set(J, (size_t)i, 1, E * (-a * (t / tc) * s - (1.0 - a) * s * (1.0 - s) * z) * d->scale);
        gsl_matrix_set(J, (size_t)i, 2, -E * (1.0 - a) * s * (1.0 - s) * (tl / tc) * d->scale);
    }
    return GSL_SUCCESS;
}

/* One trust-region solve from p0; returns the cost 0.5‖r‖² or INFINITY on failure. */
static double solve(fit_data *d, const lasr_larive *p0, lasr_larive *out, int *iters)
{
    gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
    par.trs = gsl_multifit_nlinear_trs_lm;
    gsl_multifit_nlinear_workspace *w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, (size_t)d->n, 3);
    if (!w)
        return INFINITY;
    gsl_multifit_nlinear_fdf fdf = {0};
    fdf.f = f_res;
    fdf.df = f_jac;
    fdf.n = (size_t)d->n;
    fdf.p = 3;
    fdf.params = d;
    double x0d[3] = {log(p0->eps_inf), log(p0->tau_c), log(p0->tau_l)};
    gsl_vector_view x0 = gsl_vector_view_array(x0d, 3);
    double cost = INFINITY;
    int info = 0;
    if (gsl_multifit_nlinear_init(&x0.vector, &fdf, w) == GSL_SUCCESS) {
        /* xtol 1e-12 on the log-parameters = a relative step of 1e-12; gtol as GSL advises
         * (ε_mach^{1/3}) would stop early on flat valleys, so it is tighter. */
        int st = gsl_multifit_nlinear_driver(500, 1e-12, 1e-12, 0.0, NULL, NULL, &info, w);
        gsl_vector *x = gsl_multifit_nlinear_position(w);
        gsl_vector *r = gsl_multifit_nlinear_residual(w);
        if ((st == GSL_SUCCESS || st == GSL_EMAXITER) &&
            unpack(x, &out->eps_inf, &out->tau_c, &out->tau_l) == GSL_SUCCESS) {
            double nrm = gsl_blas_dnrm2(r);
            if (isfinite(nrm))
                cost = 0.5 * nrm * nrm;
        }
        *iters = (int)gsl_multifit_nlinear_niter(w);
    }
    gsl_multifit_nlinear_free(w);
    return cost;
}

int lasr_larive_fit_curve(int n, const double *t, const double *y, lasr_larive_fit *fit)
{
    lasr_larive g;
    int st = lasr_larive_guess(n, t, y, &g);
    if (st != LASR_LARIVE_OK)
        return st;
    double ymax = 0.0;
    for (int i = 0; i < n; i++)
        if (fabs(y[i]) > ymax)
            ymax = fabs(y[i]);
    fit_data d = {n, t, y, 1.0 / ymax};
    const double fe[3] = {1.0, 2.0, 1.2}, fc[3] = {1.0, 2.0, 0.5};
    double best = INFINITY;
    for (int k = 0; k < 3; k++) {
        lasr_larive p0 = {g.eps_inf * fe[k], g.tau_c * fc[k], g.tau_l}, p;
        int it = 0;
        double c = solve(&d, &p0, &p, &it);
        if (c < best) {
            best = c;
            fit->p = p;
            fit->iterations = it;
        }
    }
    if (!isfinite(best))
        return LASR_LARIVE_NO_CONVERGE;
    fit->rel_rms = sqrt(2.0 * best / n);
    fit->rms = fit->rel_rms * ymax;
    return LASR_LARIVE_OK;
}
