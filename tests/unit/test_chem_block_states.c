/* test_chem_block_states.c — the chemistry integrator with a kinetics model of three
 * states per aggregate (the Gauss–Jordan path of the block solver), a model whose
 * right-hand side asks for a retry, and the refusal of more states than the block solver
 * takes.
 *
 * Test model: a stiff linear decay chain (Bateman), y1' = −λ1 y1, y2' = λ1 y1 − λ2 y2,
 * y3' = λ2 y2 − λ3 y3, y(0) = (1, 0, 0), λ = k_i (1, 300, 1000) per day, whose solution is
 *   y1 = e^{−λ1 t},  y2 = λ1 (e^{−λ1 t} − e^{−λ2 t})/(λ2 − λ1),
 *   y3 = λ1 λ2 Σ_m e^{−λm t} / Π_{j≠m} (λj − λm).
 * The per-aggregate rate scale k_i multiplies the whole right-hand side, so different
 * aggregates follow the same curve at different speeds.  The chain is stiff (λ3/λ1 =
 * 1000), so BDF's Newton iteration converges in about one iteration per step only with the
 * exact inverse of the 3 × 3 blocks of I − γJ: an approximate one shows as more steps
 * than CVODE takes with KLU on the same matrix, which the test bounds. */
#include "lasr/chem.h"
#include "testlib.h"

#include <math.h>
#include <string.h>

enum { L1 = 1, L2 = 300, L3 = 1000 }; /* decay constants of the chain, times k_i, 1/day */

typedef struct {
    int n_state;     /* 3, or more for the refusal */
    int fail_at;     /* the rhs call that returns "retry" (> 0), 0 = never */
    int *calls;      /* rhs calls so far (the model is pure apart from this counter) */
} chain_params;

static int n_state(const void *par) { return ((const chain_params *)par)->n_state; }

static void prepare(const void *par, int64_t n, const double *D, double *aux)
{
    (void)par;
    for (int64_t i = 0; i < n; i++)
        aux[i] = D[i] / 10.0; /* rate scale k_i */
}

static void initial(const void *par, int64_t n, const double *aux, double *y)
{
    (void)aux;
    int b = n_state(par);
    for (int64_t i = 0; i < n; i++)
        for (int k = 0; k < b; k++)
            y[b * i + k] = k == 0 ? 1.0 : 0.0;
}

static void abstol(const void *par, double atol, int64_t n, const double *aux, double *atolv)
{
    (void)aux;
    for (int64_t i = 0; i < n * n_state(par); i++)
        atolv[i] = atol;
}

static int rhs(const void *par, const lasr_asr_env *env, int64_t n, const double *aux, const double *y,
               double *ydot)
{
    (void)env;
    const chain_params *p = par;
    if (p->fail_at && ++*p->calls == p->fail_at)
        return 1;
    for (int64_t i = 0; i < n; i++) {
        const double *yi = y + 3 * i;
        double *d = ydot + 3 * i, k = aux[i];
        d[0] = -k * L1 * yi[0];
        d[1] = k * (L1 * yi[0] - L2 * yi[1]);
        d[2] = k * (L2 * yi[1] - L3 * yi[2]);
    }
    return 0;
}

static int jac(const void *par, const lasr_asr_env *env, int64_t n, const double *aux, const double *y,
               double *blk)
{
    (void)par, (void)env, (void)y;
    static const double A[9] = {-L1, 0, 0, L1, -L2, 0, 0, L2, -L3};
    for (int64_t i = 0; i < n; i++)
        for (int r = 0; r < 9; r++)
            blk[9 * i + r] = aux[i] * A[r];
    return 0;
}

static void observe(const void *par, const lasr_asr_env *env, int64_t n, const double *D, const double *aux,
                    const double *y, double *alpha, double *M_kg, double *dD_mm, double *gel_kg)
{
    (void)par, (void)env, (void)D, (void)aux;
    for (int64_t i = 0; i < n; i++) {
        if (alpha)
            alpha[i] = y[3 * i + 2];
        if (M_kg)
            M_kg[i] = 0.0;
        if (dD_mm)
            dD_mm[i] = 0.0;
        if (gel_kg)
            gel_kg[i] = 0.0;
    }
}

static const lasr_asr_ops chain_ops = {
    .name = "chain-test", .n_aux = 1, .n_state = n_state, .prepare = prepare, .initial = initial,
    .abstol = abstol, .rhs = rhs, .jac = jac, .observe = observe,
};

/* State k of the chain at time t with rate scale kr. */
static double exact(int k, double kr, double t)
{
    const double l[3] = {kr * L1, kr * L2, kr * L3};
    if (k == 0)
        return exp(-l[0] * t);
    if (k == 1)
        return l[0] * (exp(-l[0] * t) - exp(-l[1] * t)) / (l[1] - l[0]);
    double y = 0.0;
    for (int m = 0; m < 3; m++) {
        double den = 1.0;
        for (int j = 0; j < 3; j++)
            if (j != m)
                den *= l[j] - l[m];
        y += exp(-l[m] * t) / den;
    }
    return l[0] * l[1] * y;
}

int main(void)
{
    lasr_ctx *ctx;
    lasr_ctx_create(&ctx);
    lasr_history T = {.kind = LASR_HIST_CONST, .value = 38.0}, H = {.kind = LASR_HIST_CONST, .value = 1.0};
    lasr_env *env;
    CHECK(lasr_env_create(ctx, &T, 273.15, &H, &env) == 0);
    enum { N = 4 };
    const double D[N] = {5.0, 10.0, 15.0, 20.0}; /* k = 0.5, 1, 1.5, 2 per day */
    int calls = 0;
    chain_params p = {.n_state = 3, .fail_at = 0, .calls = &calls};
    long nst[2] = {0, 0};
    for (int jacobian = 0; jacobian < 2; jacobian++) {
        lasr_chem_config cfg = {.ops = &chain_ops, .par = &p, .rtol = 1e-10, .atol = 1e-13,
                                .jacobian = jacobian ? LASR_CHEM_JAC_KLU : LASR_CHEM_JAC_BLOCK};
        lasr_chem *c;
        CHECK(lasr_chem_create(ctx, &cfg, env, N, D, &c) == 0);
        CHECK(lasr_chem_n_state(c) == 3);
        CHECK(lasr_chem_advance(ctx, c, 3.0) == 0);
        lasr_chem_stats st;
        lasr_chem_get_stats(c, &st);
        CHECK(st.ncfn == 0);
        nst[jacobian] = st.nst;
        const double *y = lasr_chem_state(c);
        /* rtol 1e-10 on states of order 1e-3–1: 1e-8 absolute is 100x the tolerance */
        for (int i = 0; i < N; i++)
            for (int k = 0; k < 3; k++)
                CHECK_CLOSE(y[3 * i + k], exact(k, D[i] / 10.0, 3.0), 0.0, 1e-8);
        lasr_chem_destroy(&c);
    }
    /* KLU factorizes the same blocks exactly: the block inverse must step like it (an
     * approximate inverse, e.g. a transposed one, takes several times the steps) */
    CHECK(nst[0] > 0 && nst[0] <= nst[1] + nst[1] / 10);

    /* a recoverable status from the right-hand side: CVODE cuts its step and goes on to the
     * same answer */
    calls = 0;
    p.fail_at = 20;
    lasr_chem_config cfg = {.ops = &chain_ops, .par = &p, .rtol = 1e-10, .atol = 1e-13,
                            .jacobian = LASR_CHEM_JAC_BLOCK};
    lasr_chem *c;
    CHECK(lasr_chem_create(ctx, &cfg, env, N, D, &c) == 0);
    CHECK(lasr_chem_advance(ctx, c, 3.0) == 0);
    CHECK(calls > p.fail_at);
    for (int i = 0; i < N; i++)
        CHECK_CLOSE(lasr_chem_state(c)[3 * i + 2], exact(2, D[i] / 10.0, 3.0), 0.0, 1e-8);
    lasr_chem_destroy(&c);

    /* more states than the block solver takes: a clear internal error, no instance */
    p.fail_at = 0;
    p.n_state = LASR_ASR_MAX_STATE + 1;
    c = NULL;
    CHECK(lasr_chem_create(ctx, &cfg, env, N, D, &c) == LASR_ERR_INTERNAL && c == NULL);
    CHECK(strstr(ctx->message, "chain-test") != NULL);

    lasr_env_destroy(&env);
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
