/* study_plan.c — the level table of `lasr study` of a coupled scene (study_coupled.h).
 *
 * Ladders, n = study.ladder_levels settings each, coarsest first, v_i = c · r^i
 * (i = 0 … n−1), and a reference value finer than the finest setting by a fixed factor f:
 *   coupling.max_eigenstrain_increment  c 1e-4, r 1/2,  ref = v_{n−1}/10    study.increment_ladder
 *   solver.cvode_rtol                   c 1e-3, r 1/10, ref = v_{n−1}·1e-4  study.cvode_rtol_ladder
 *   solver.dynamic_rtol                 c 1e-3, r 1/10, ref = v_{n−1}/100   study.dynamic_rtol_ladder,
 *                                       only on a pseudo-dynamic path (solver.equilibrium
 *                                       after the auto rule, lasr_scene_newton_opts)
 *   mesostructure.d_min_mm              2 d0, 1.5 d0 (those < d_max, at most n),
 *                                       ref = d0, the scene's own            study.d_min_ladder
 * (n = 3: increments 1e-4, 5e-5, 2.5e-5 against 2.5e-6; rtol 1e-3 … 1e-5 against 1e-9;
 * dynamic_rtol 1e-3 … 1e-5 against 1e-7.)  The increment ladder starts at 1e-4 because a
 * coarser target is not what sets the step: coupling.dt_max_days and the output times cap
 * it there, and two settings that take the same steps are one level.  A ladder that is off
 * leaves its parameter at the scene's value in every run, the reference included.
 * Rows, in run order (level = row index):
 *   reference  every ladder at its reference value;
 *   default    the scene exactly as given (what a user's run costs and how far it is off);
 *   ladders    one parameter at v_i, every other ladder's parameter at its reference, so
 *              that no other parameter's error floor hides the convergence of this one;
 *   combined   step i = every ladder at its v_i at once (a ladder with fewer settings at its
 *              reference), i = 1 … max n (only with two ladders or more: with one it is
 *              that ladder);
 *   static     on a pseudo-dynamic path: the reference settings with solver.equilibrium:
 *              static (the pseudo-dynamic rest state against the static solution).
 * Every run also gets output.fields=false and output.plot=false.
 */
#include "study_coupled.h"

#include "lasr/mech.h"
#include "lasr/run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct ladder {
    const char *key;
    int n;
    double v[4], ref;
} ladder;

/* One override KEY=VALUE; the value printed is the one the run parses. */
static double add_set(lasr_study_level *l, const char *key, double v)
{
    char num[40];
    snprintf(num, sizeof num, "%.12g", v);
    snprintf(l->set[l->n_set++], sizeof l->set[0], "%s=%s", key, num);
    return strtod(num, NULL);
}

static void add_str(lasr_study_level *l, const char *kv)
{
    snprintf(l->set[l->n_set++], sizeof l->set[0], "%s", kv);
}

static lasr_study_level *new_level(lasr_study_plan *p, lasr_study_kind kind, const char *param)
{
    lasr_study_level *l = &p->lv[p->n++];
    memset(l, 0, sizeof *l);
    l->kind = kind;
    snprintf(l->param, sizeof l->param, "%s", param);
    add_str(l, "output.fields=false");
    add_str(l, "output.plot=false");
    return l;
}

/* Geometric ladder v_i = c r^i, reference f · v_{n−1}. */
static void geometric(ladder *a, const char *key, int n, double c, double r, double f)
{
    a->key = key;
    a->n = n;
    for (int i = 0; i < n; i++)
        a->v[i] = i ? a->v[i - 1] * r : c;
    a->ref = a->v[n - 1] * f;
}

void lasr_study_plan_build(const lasr_scenario *s, lasr_study_plan *plan)
{
    memset(plan, 0, sizeof *plan);
    lasr_newton_opts o;
    lasr_scene_newton_opts(s, &o);
    plan->pseudo = o.equilibrium != LASR_EQ_STATIC;
    int n = (int)lasr_scn_int(s, "study.ladder_levels");
    n = n < 1 ? 1 : n > 4 ? 4 : n;
    ladder lad[4];
    int na = 0;
    if (lasr_scn_bool(s, "study.increment_ladder"))
        geometric(&lad[na++], "coupling.max_eigenstrain_increment", n, 1e-4, 0.5, 0.1);
    if (lasr_scn_bool(s, "study.cvode_rtol_ladder"))
        geometric(&lad[na++], "solver.cvode_rtol", n, 1e-3, 0.1, 1e-4);
    if (plan->pseudo && lasr_scn_bool(s, "study.dynamic_rtol_ladder"))
        geometric(&lad[na++], "solver.dynamic_rtol", n, 1e-3, 0.1, 1e-2);
    if (lasr_scn_bool(s, "study.d_min_ladder")) {
        double d0 = lasr_scn_num(s, "mesostructure.d_min_mm"), dmax = lasr_scn_num(s, "mesostructure.d_max_mm");
        static const double fac[] = {2.0, 1.5};
        ladder *a = &lad[na];
        a->key = "mesostructure.d_min_mm";
        a->n = 0;
        a->ref = d0;
        for (int i = 0; i < 2 && i < n; i++)
            if (fac[i] * d0 < dmax)
                a->v[a->n++] = fac[i] * d0;
        na += a->n > 0;
    }
    plan->n_ladders = na;

    lasr_study_level *l = new_level(plan, LASR_STUDY_REFERENCE, "reference");
    for (int a = 0; a < na; a++)
        add_set(l, lad[a].key, lad[a].ref);
    new_level(plan, LASR_STUDY_DEFAULT, "default");
    int n_max = 0;
    for (int a = 0; a < na; a++) {
        n_max = lad[a].n > n_max ? lad[a].n : n_max;
        for (int i = 0; i < lad[a].n; i++) {
            l = new_level(plan, LASR_STUDY_LADDER, lad[a].key);
            for (int b = 0; b < na; b++)
                if (b == a)
                    l->value = add_set(l, lad[b].key, lad[b].v[i]);
                else
                    add_set(l, lad[b].key, lad[b].ref);
        }
    }
    for (int i = 0; na >= 2 && i < n_max; i++) {
        l = new_level(plan, LASR_STUDY_COMBINED, "combined");
        l->value = i + 1;
        for (int b = 0; b < na; b++)
            add_set(l, lad[b].key, i < lad[b].n ? lad[b].v[i] : lad[b].ref);
    }
    if (plan->pseudo) {
        l = new_level(plan, LASR_STUDY_STATIC, "solver.equilibrium=static");
        for (int b = 0; b < na; b++)
            add_set(l, lad[b].key, lad[b].ref);
        add_str(l, "solver.equilibrium=static");
    }
}
