/* keys_mech.c — scenario keys of the material, the loading, the supports and the
 * mechanics solvers (Newton driver and sparse linear solver). */
#include "lasr/models.h"
#include "lasr/scenario.h"
#include "lasr/schema.h"
#include <string.h>

const lasr_key_def lasr_keys_mech[] = {
    {"material.law", LASR_T_STRING, "auto", 0, 0, 0, "", NULL,
     "facet law by name from the models registry (lasr describe lists them): auto = elastic "
     "for physics.mechanics: elastic, cusatis2011 for ldpm"},
    {"material.E0_MPa", LASR_T_DOUBLE, "43748", 0, 1e6, LASR_KEY_MIN_EXCLUSIVE, "MPa", NULL,
     "facet normal modulus E0 (Cusatis 2011 Part II default)"},
    {"material.alpha", LASR_T_DOUBLE, "0.25", 0, 1, 0, "-", NULL,
     "facet shear-normal coupling alpha (shear modulus = alpha E0)"},
    {"loading.axial_stress_MPa", LASR_T_DOUBLE, "0", 0, 200, 0, "MPa", NULL,
     "sustained compressive stress along z (0 = free)"},
    {"loading.imposed_eigenstrain", LASR_T_DOUBLE, "0", -0.1, 0.1, 0, "-", NULL,
     "uniform normal eigenstrain on every facet, for verification scenes (0 = off)"},
    {"loading.axial_strain", LASR_T_DOUBLE, "0", -0.05, 0.05, 0, "-", NULL,
     "imposed displacement of the top platen relative to the bottom one over the height "
     "(negative = compression; needs boundary.platens sliding or fixed; 0 = off)"},
    {"boundary.platens", LASR_T_ENUM, "none", 0, 0, 0, "", "none|sliding|fixed",
     "supports of the z end faces: none (free body, only the 6 rigid-body modes removed), "
     "sliding (frictionless: only u_z prescribed on the face nodes) or fixed (glued: u_x = u_y = 0, "
     "theta = 0 as well)"},
    {"solver.newton_method", LASR_T_ENUM, "bfgs", 0, 0, 0, "", "modified|full|bfgs",
     "modified: a kept factorization (the elastic stiffness, or the law's tangent with "
     "solver.newton_refactor_every); full: the facet-law tangent refactorized every iteration; "
     "bfgs: that factorization improved by limited-memory BFGS updates within each "
     "equilibrium (fastest through ASR cracking, BENCHMARKS.md)"},
    {"solver.newton_line_search", LASR_T_INT, "4", 0, 50, 0, "-", NULL,
     "extra residual evaluations of the line search on G(s) = dq.R(q + s dq) per iteration (0 = off)"},
    {"solver.newton_ls_tol", LASR_T_DOUBLE, "0.5", 1e-3, 0.999, 0, "-", NULL,
     "line search accepts the step length s when |G(s)| <= newton_ls_tol |G(0)|"},
    {"solver.newton_refactor_every", LASR_T_INT, "20", 0, 100000, 0, "-", NULL,
     "modified/bfgs: factorize the facet-law tangent (secant) at the start of each equilibrium "
     "(unless the previous one converged in one iteration) and every k iterations "
     "(0 = the elastic stiffness, factorized once)"},
    {"solver.newton_regularization", LASR_T_DOUBLE, "0", 0, 1, 0, "-", NULL,
     "fraction of the elastic facet moduli added to the facet-law tangent when it is factorized"},
    {"solver.newton_bfgs_memory", LASR_T_INT, "30", 1, 1000, 0, "-", NULL,
     "bfgs: correction pairs kept (limited memory)"},
    {"solver.newton_max_iter", LASR_T_INT, "200", 1, 100000, 0, "-", NULL,
     "static path: Newton iterations (linear solves) per equilibrium"},
    {"solver.newton_stall_iterations", LASR_T_INT, "60", 0, 100000, 0, "-", NULL,
     "coupled runs: an equilibrium whose residual has not halved within this many iterations "
     "is given up and its eigenstrain increment cut, as after newton_max_iter (not at the "
     "smallest sub-increment, coupling.max_substeps, nor with the viscous stress; mechanical "
     "test scenes: always; 0 = never)"},
    {"solver.newton_rtol", LASR_T_DOUBLE, "1e-8", 1e-15, 1e-1, 0, "-", NULL,
     "static path: Newton residual tolerance relative to the force scale (loads or reactions)"},
    {"solver.viscous_time_days", LASR_T_DOUBLE, "1e-3", 0, 1, 0, "d", NULL,
     "static path (solver.equilibrium: static) of coupled runs with the cracking law: when an "
     "equilibrium fails at the smallest eigenstrain "
     "sub-increment (coupling.max_substeps), it is solved with a Kelvin-Voigt viscous facet stress "
     "eta E (mechanical strain rate), eta this time (raised 4x per failed try, at most 64x): "
     "a snap-through of cracking facets then follows a rate-dependent path instead of ending "
     "the run (0 = off: exit 3); counted in summary.json stats.viscous_equilibria"},
    {"solver.viscous_retry", LASR_T_ENUM, "floor", 0, 0, 0, "", "floor|first",
     "static path: when the viscous stress of solver.viscous_time_days is tried: floor (only when the "
     "static equilibrium fails at the smallest sub-increment) or first (at the first failed "
     "static attempt of a step, before the increment is cut: faster through heavy cracking, "
     "more states viscous; summary.json stats.viscous_equilibria, stats.max_viscous_force_ratio)"},
    {"solver.equilibrium", LASR_T_ENUM, "auto", 0, 0, 0, "", "auto|static|dynamic_relaxation|stiffness_relaxation",
     "how an equilibrium is found: static (Newton, solver.newton_*), or as the rest state of damped "
     "pseudo-dynamics in a pseudo-time (solver.dynamic_*): dynamic_relaxation with lumped fictitious "
     "masses (no linear solve), stiffness_relaxation with the elastic stiffness as mass matrix (one "
     "solve with its kept factorization per pseudo step); the pseudo-time is not physical time; "
     "auto = stiffness_relaxation with the cracking law (physics.mechanics: ldpm, measured fastest, "
     "BENCHMARKS.md), static with the elastic law (one Newton iteration)"},
    {"solver.dynamic_ramp_periods", LASR_T_DOUBLE, "1", 0, 1000, 0, "-", NULL,
     "pseudo-dynamic paths: the increment of the eigenstrains and prescribed displacements of an "
     "equilibrium is ramped smoothly over this many periods of the slowest pseudo-dynamic mode (0 = at once)"},
    {"solver.dynamic_max_steps", LASR_T_INT, "20000", 1, 100000000, 0, "-", NULL,
     "pseudo-dynamic paths: pseudo steps (facet-law batches) per equilibrium before it is given up "
     "and its increment cut"},
    {"solver.dynamic_rtol", LASR_T_DOUBLE, "1e-5", 1e-14, 1e-1, 0, "-", NULL,
     "pseudo-dynamic paths: converged when the static residual and the momentum of the last pseudo "
     "step are both below this fraction of the force scale"},
    {"solver.dynamic_history", LASR_T_ENUM, "path", 0, 0, 0, "", "path|committed",
     "pseudo-dynamic paths: path = the facet law steps along the pseudo-time path (cracking by a "
     "transient counts, as in a dynamic test); committed = every pseudo step starts from the last "
     "committed history (the static incremental problem)"},
    {"solver.quasi_static_tol", LASR_T_DOUBLE, "1e-4", 1e-14, 1, 0, "-", NULL,
     "pseudo-dynamic paths: a run whose accepted states exceed this kinetic/strain energy ratio or "
     "static residual (relative to the force scale) says so in summary.json (stats.quasi_static "
     "false and the message) and on stderr"},
    {"solver.linear", LASR_T_ENUM, "auto", 0, 0, 0, "", "klu|cholmod|auto",
     "sparse direct solver of the mechanics"},
    {NULL, 0, NULL, 0, 0, 0, NULL, NULL, NULL},
};

/* Cross-key checks of the mechanics keys (the table's validate hook; the mechanics runner
 * calls it as well). */
int lasr_validate_mech(lasr_ctx *ctx, const lasr_scenario *s)
{
    const char *law = lasr_scn_str(s, "material.law");
    if (strcmp(law, "auto") != 0) {
        const lasr_facet_law_ops *ops = lasr_facet_law_find(law);
        if (!ops) {
            char names[256];
            lasr_facet_law_names(names, sizeof names);
            return lasr_scn_key_error(ctx, s, "material.law", "unknown facet law '%s' (known: auto%s)", law, names);
        }
        if (ops->n_hist > 0 && strcmp(lasr_scn_str(s, "physics.mechanics"), "elastic") == 0)
            return lasr_scn_key_error(ctx, s, "material.law",
                                      "%s keeps facet history: it needs physics.mechanics: ldpm", law);
    }
    const double strain = lasr_scn_num(s, "loading.axial_strain");
    if (strain != 0 && strcmp(lasr_scn_str(s, "boundary.platens"), "none") == 0)
        return lasr_scn_key_error(ctx, s, "loading.axial_strain",
                                  "an imposed axial strain needs platens (boundary.platens: sliding or fixed)");
    if (strain != 0 && lasr_scn_num(s, "loading.axial_stress_MPa") != 0)
        return lasr_scn_key_error(ctx, s, "loading.axial_stress_MPa",
                                  "give either loading.axial_strain or loading.axial_stress_MPa, not both");
    return LASR_OK;
}
