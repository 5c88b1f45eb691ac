/* environment.c — temperature and humidity seen by the chemistry (asr.md §6, §8).
 *
 * T(t) and h(t) come from scenario histories (constant, piecewise-linear table, or
 * sinusoid; evaluation in src/scenario/history.c).  Temperatures are given in °C or in K;
 * the offset turns them into K, the unit used inside.  Table breakpoints of both
 * histories are merged into one sorted list without duplicates: at those times the
 * right-hand side has a kink, and the integrator stops there exactly.
 */
#include "lasr/chem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct lasr_env {
    lasr_history T, h;
    double T_offset_K;
    int n_breaks;
    double *breaks; /* sorted, unique */
    double *arrays; /* owned copies of the table arrays of T and h */
};

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static size_t table_len(const lasr_history *h) { return h->kind == LASR_HIST_TABLE ? (size_t)h->n : 0; }

int lasr_env_create(lasr_ctx *ctx, const lasr_history *T, double T_offset_K,
                    const lasr_history *h, lasr_env **out)
{
    *out = NULL;
    lasr_env *e = calloc(1, sizeof *e);
    if (!e)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory creating the environment");
    e->T = *T;
    e->h = *h;
    e->T_offset_K = T_offset_K;
    size_t nT = table_len(T), nh = table_len(h), n = nT + nh;
    if (n > 0) {
        e->arrays = malloc(2 * n * sizeof(double));
        e->breaks = malloc(n * sizeof(double));
        if (!e->arrays || !e->breaks) {
            lasr_env_destroy(&e);
            return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory creating the environment");
        }
        double *p = e->arrays;
        if (nT) {
            memcpy(p, T->t, nT * sizeof(double));
            memcpy(p + nT, T->v, nT * sizeof(double));
            e->T.t = p;
            e->T.v = p + nT;
            p += 2 * nT;
        }
        if (nh) {
            memcpy(p, h->t, nh * sizeof(double));
            memcpy(p + nh, h->v, nh * sizeof(double));
            e->h.t = p;
            e->h.v = p + nh;
        }
        for (size_t i = 0; i < nT; i++)
            e->breaks[i] = T->t[i];
        for (size_t i = 0; i < nh; i++)
            e->breaks[nT + i] = h->t[i];
        qsort(e->breaks, n, sizeof(double), cmp_double);
        size_t m = 0;
        for (size_t i = 0; i < n; i++)
            if (m == 0 || e->breaks[i] > e->breaks[m - 1])
                e->breaks[m++] = e->breaks[i];
        e->n_breaks = (int)m;
    }
    *out = e;
    return LASR_OK;
}

void lasr_env_destroy(lasr_env **env)
{
    if (!env || !*env)
        return;
    free((*env)->breaks);
    free((*env)->arrays);
    free(*env);
    *env = NULL;
}

void lasr_env_at(const lasr_env *env, double t_days, lasr_asr_env *out)
{
    out->T_K = lasr_history_eval(&env->T, t_days) + env->T_offset_K;
    out->h = lasr_history_eval(&env->h, t_days);
}

double lasr_env_next_break(const lasr_env *env, double t_days)
{
    /* Binary search for the first breakpoint > t. */
    int lo = 0, hi = env->n_breaks;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (env->breaks[mid] <= t_days)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < env->n_breaks ? env->breaks[lo] : INFINITY;
}
