/* asr_larive2000.c — first-order ASR kinetics (Larive 1998, LCPC OA 28; Ulm, Coussy, Li &
 * Larive 2000, J. Eng. Mech. 126:233–242), a continuum baseline behind the kinetics ops
 * table (include/lasr/asr_model.h).
 *
 * One state per aggregate, the reaction extent ξ ∈ [0, 1], the same for every size:
 *   τ_c(T) dξ/dt = (1 − ξ) (ξ + a) / (1 + a),   a = exp(−τ_l(T)/τ_c(T)),   ξ(0) = 0,
 *   τ_c(T) = τ_c0 exp(U_C (1/T − 1/T0)),   τ_l(T) = τ_l0 exp(U_L (1/T − 1/T0)),
 * whose solution at constant T is Larive's curve
 *   ξ(t) = (1 − e^{−t/τ_c}) / (1 + e^{−(t − τ_l)/τ_c})
 * (check: with u = e^{−t/τ_c}, ξ = a(1 − u)/(a + u), both sides equal a(1 + a)u/(τ_c(a + u)²)).
 * Jacobian: ∂ξ̇/∂ξ = (1 − a − 2ξ)/(τ_c (1 + a)).
 * Free expansion ε = ε∞ ξ.  For the lattice each aggregate grows with the continuum,
 * ΔD = ε∞ ξ D, and a facet takes the free strain of the continuum at its ends,
 * ε_N⁰ = max(ΔD_i/D_i, ΔD_j/D_j): ξ is the same for every aggregate, and the max also gives
 * a facet between an aggregate and a boundary node (which carries no state, ΔD = 0) the
 * continuum's strain.  Facets between two boundary nodes (the surface skin) do not swell,
 * as with every kinetics model, so the lattice's free expansion is K ε∞ ξ(t) with a
 * constant K ≤ 1 set by the mesh.
 * The model is written for saturated, sealed specimens with a given mix: neither the
 * relative humidity nor asr.alkali_kg_m3 enters (ε∞, τ_c and τ_l are fitted per mix);
 * it computes no imbibed water and no gel mass.
 * Defaults: U_C = 5 400 K and U_L = 9 400 K (Ulm et al. 2000, from Larive's tests); ε∞,
 * τ_c0 and τ_l0 at 38 °C of the order of Larive's reactive-aggregate fits (to be set from
 * the user's own data, e.g. by a Larive fit of a measured curve).
 */
#include "asr_larive2000.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const lasr_key_def lasr_keys_asr_larive2000[] = {
    {"asr.larive_eps_inf", LASR_T_DOUBLE, "0.002", 0, 0.1, 0, "-", NULL,
     "larive2000: asymptotic free linear expansion eps_inf"},
    {"asr.larive_tau_c_days", LASR_T_DOUBLE, "40", 0, 1e6, LASR_KEY_MIN_EXCLUSIVE, "day", NULL,
     "larive2000: characteristic time tau_c at the reference temperature"},
    {"asr.larive_tau_l_days", LASR_T_DOUBLE, "120", 0, 1e6, 0, "day", NULL,
     "larive2000: latency time tau_l at the reference temperature"},
    {"asr.larive_reference_temperature_K", LASR_T_DOUBLE, "311.15", 200, 500, 0, "K", NULL,
     "larive2000: reference temperature T0 of tau_c and tau_l (311.15 K = 38 degC)"},
    {"asr.larive_U_C_K", LASR_T_DOUBLE, "5400", 0, 1e5, 0, "K", NULL,
     "larive2000: activation temperature of tau_c (Ulm et al. 2000: 5400 +- 500 K)"},
    {"asr.larive_U_L_K", LASR_T_DOUBLE, "9400", 0, 1e5, 0, "K", NULL,
     "larive2000: activation temperature of tau_l (Ulm et al. 2000: 9400 +- 500 K)"},
    {NULL, 0, NULL, 0, 0, 0, NULL, NULL, NULL},
};

double lasr_asr_larive_tau_c(const lasr_asr_larive_params *p, double T_K)
{
    return p->tau_c0 * exp(p->U_C * (1.0 / T_K - 1.0 / p->T0_K));
}

double lasr_asr_larive_tau_l(const lasr_asr_larive_params *p, double T_K)
{
    return p->tau_l0 * exp(p->U_L * (1.0 / T_K - 1.0 / p->T0_K));
}

double lasr_asr_larive_extent(const lasr_asr_larive_params *p, double T_K, double t_days)
{
    double tc = lasr_asr_larive_tau_c(p, T_K), tl = lasr_asr_larive_tau_l(p, T_K);
    return -expm1(-t_days / tc) / (1.0 + exp(-(t_days - tl) / tc));
}

/* ---- ops table ------------------------------------------------------------------- */

static int op_params_from(void *par, const lasr_param_reader *r)
{
    lasr_asr_larive_params *p = par;
    static const struct {
        const char *key;
        size_t off;
    } fields[] = {
        {"asr.larive_eps_inf", offsetof(lasr_asr_larive_params, eps_inf)},
        {"asr.larive_tau_c_days", offsetof(lasr_asr_larive_params, tau_c0)},
        {"asr.larive_tau_l_days", offsetof(lasr_asr_larive_params, tau_l0)},
        {"asr.larive_reference_temperature_K", offsetof(lasr_asr_larive_params, T0_K)},
        {"asr.larive_U_C_K", offsetof(lasr_asr_larive_params, U_C)},
        {"asr.larive_U_L_K", offsetof(lasr_asr_larive_params, U_L)},
    };
    int mapped = 0;
    for (const lasr_key_def *k = lasr_keys_asr_larive2000; k->key; k++) {
        size_t i = 0;
        while (i < sizeof fields / sizeof fields[0] && strcmp(fields[i].key, k->key) != 0)
            i++;
        if (i == sizeof fields / sizeof fields[0])
            return -1;
        *(double *)((char *)p + fields[i].off) = r->num(r->src, k->key);
        mapped++;
    }
    return mapped == (int)(sizeof fields / sizeof fields[0]) ? 0 : -1;
}

static int op_check(const void *par, const char **key, char *msg, size_t len)
{
    (void)par, (void)key, (void)msg, (void)len;
    return 0; /* every parameter is independent; the key bounds hold them */
}

static int op_n_state(const void *par)
{
    (void)par;
    return 1;
}

static void op_prepare(const void *par, int64_t n, const double *D, double *aux)
{
    (void)par, (void)n, (void)D, (void)aux;
}

static void op_initial(const void *par, int64_t n, const double *aux, double *y)
{
    (void)par, (void)aux;
    for (int64_t i = 0; i < n; i++)
        y[i] = 0.0;
}

static void op_abstol(const void *par, double atol, int64_t n, const double *aux, double *atolv)
{
    (void)par, (void)aux;
    for (int64_t i = 0; i < n; i++)
        atolv[i] = atol;
}

/* 1/τ_c and a = e^{−τ_l/τ_c} at the environment's temperature. */
static void rates(const lasr_asr_larive_params *p, const lasr_asr_env *env, double *inv_tc, double *a)
{
    double tc = lasr_asr_larive_tau_c(p, env->T_K);
    *inv_tc = 1.0 / tc;
    *a = exp(-lasr_asr_larive_tau_l(p, env->T_K) / tc);
}

static int op_rhs(const void *par, const lasr_asr_env *env, int64_t n, const double *aux,
                  const double *y, double *ydot)
{
    (void)aux;
    double k, a;
    rates(par, env, &k, &a);
    double c = k / (1.0 + a);
    for (int64_t i = 0; i < n; i++) {
        if (!isfinite(y[i]))
            return 1;
        ydot[i] = c * (1.0 - y[i]) * (y[i] + a);
    }
    return 0;
}

static int op_jac(const void *par, const lasr_asr_env *env, int64_t n, const double *aux,
                  const double *y, double *blk)
{
    (void)aux;
    double k, a;
    rates(par, env, &k, &a);
    double c = k / (1.0 + a);
    for (int64_t i = 0; i < n; i++)
        blk[i] = c * (1.0 - a - 2.0 * y[i]);
    return 0;
}

static void op_observe(const void *par, const lasr_asr_env *env, int64_t n, const double *D,
                       const double *aux, const double *y, double *alpha, double *M_kg,
                       double *dD_mm, double *gel_kg)
{
    const lasr_asr_larive_params *p = par;
    (void)env, (void)aux;
    for (int64_t i = 0; i < n; i++) {
        double xi = fmin(fmax(y[i], 0.0), 1.0);
        if (alpha)
            alpha[i] = xi;
        if (M_kg)
            M_kg[i] = 0.0;
        if (dD_mm)
            dD_mm[i] = p->eps_inf * xi * D[i];
        if (gel_kg)
            gel_kg[i] = 0.0;
    }
}

static double op_facet_eigenstrain(const void *par, double D_i, double dD_i, double D_j, double dD_j,
                                   double ell)
{
    (void)par, (void)ell;
    double ei = D_i > 0.0 ? dD_i / D_i : 0.0, ej = D_j > 0.0 ? dD_j / D_j : 0.0;
    return ei > ej ? ei : ej;
}

const lasr_asr_ops lasr_asr_larive2000_ops = {
    .name = "larive2000",
    .doc = "first-order kinetics, Larive's curve with Arrhenius tau_c and tau_l (Ulm et al. 2000); "
           "a continuum baseline for saturated specimens",
    .keys = lasr_keys_asr_larive2000,
    .params_size = sizeof(lasr_asr_larive_params),
    .params_from = op_params_from,
    .check = op_check,
    .n_aux = 0,
    .n_state = op_n_state,
    .prepare = op_prepare,
    .initial = op_initial,
    .abstol = op_abstol,
    .rhs = op_rhs,
    .jac = op_jac,
    .observables = 0,
    .observe = op_observe,
    .facet_eigenstrain = op_facet_eigenstrain,
};
