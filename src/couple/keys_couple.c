/* keys_couple.c — scenario keys of the staggered chemo-mechanical loop (asr.md §7):
 * slow-time step control, the passive restraint of the specimen, and checkpoints (issue 8:
 * synchronisation points counted in coupling steps so that a restart is bit-identical,
 * the file written at a point once enough wall time has passed; run_coupled.c), and the
 * ladders of `lasr study` of a coupled scene (study_plan.c). */
#include "lasr/schema.h"

const lasr_key_def lasr_keys_couple[] = {
    {"coupling.max_eigenstrain_increment", LASR_T_DOUBLE, "2e-5", 1e-9, 1e-2, 0, "-", NULL,
     "target largest increment of a facet eigenstrain per coupling step (step-size control)"},
    {"coupling.dt_initial_days", LASR_T_DOUBLE, "0.5", 1e-6, 1e4, 0, "day", NULL,
     "first coupling step"},
    {"coupling.dt_min_days", LASR_T_DOUBLE, "1e-3", 1e-8, 1e4, 0, "day", NULL,
     "smallest coupling step (the step grows again when the eigenstrain increments are small)"},
    {"coupling.dt_max_days", LASR_T_DOUBLE, "7", 1e-6, 1e5, 0, "day", NULL,
     "largest coupling step"},
    {"coupling.max_substeps", LASR_T_INT, "64", 1, 1e6, 0, "-", NULL,
     "an equilibrium that fails is retried with the eigenstrain increment cut into up to this many sub-increments"},
    {"loading.ring_thickness_mm", LASR_T_DOUBLE, "0", 0, 100, 0, "mm", NULL,
     "passive lateral restraint by a steel ring around a cylinder (0 = none)"},
    {"loading.ring_E_MPa", LASR_T_DOUBLE, "200000", 1, 1e7, 0, "MPa", NULL,
     "Young's modulus of the restraining ring"},
    {"loading.axial_platen", LASR_T_ENUM, "auto", 0, 0, 0, "", "auto|pressure|rigid",
     "how loading.axial_stress_MPa reaches the top face: pressure = nodal forces by tributary "
     "area; rigid = a frictionless rigid platen (one common u_z of the top face, found so that "
     "its reaction equals the stress times the face area; a single surface node cannot be "
     "pushed in when its facets crack); auto = rigid with the cracking law (ldpm), pressure "
     "with the elastic law"},
    {"checkpoint.every_steps", LASR_T_INT, "20", 0, 1e9, 0, "-", NULL,
     "every this many coupling steps the run restarts CVODE's BDF history and the Newton "
     "factorization, so that a checkpoint written there restarts bit-identically (0 = no "
     "periodic checkpoints; the final one is always written)"},
    {"checkpoint.every_minutes", LASR_T_DOUBLE, "10", 0, 1e6, 0, "min", NULL,
     "wall time between checkpoints: written at the first checkpoint.every_steps point after "
     "this much time since the last (0 = at every point); DIR/checkpoint.h5, continued by "
     "lasr run --restart DIR"},
    {"study.ladder_levels", LASR_T_INT, "3", 1, 4, 0, "-", NULL,
     "lasr study of a coupled scene: settings per ladder, coarsest first (increment 1e-4 x (1/2)^i, "
     "cvode_rtol and dynamic_rtol 1e-3 x (1/10)^i); each reference is finer than the finest setting "
     "(increment /10, cvode_rtol x 1e-4, dynamic_rtol /100)"},
    {"study.increment_ladder", LASR_T_BOOL, "true", 0, 0, 0, "", NULL,
     "lasr study of a coupled scene ladders coupling.max_eigenstrain_increment (false: the scene's "
     "value in every run, the reference included)"},
    {"study.cvode_rtol_ladder", LASR_T_BOOL, "true", 0, 0, 0, "", NULL,
     "lasr study of a coupled scene ladders solver.cvode_rtol (false: the scene's value in every run)"},
    {"study.dynamic_rtol_ladder", LASR_T_BOOL, "true", 0, 0, 0, "", NULL,
     "lasr study of a coupled scene on a pseudo-dynamic equilibrium path (solver.equilibrium after "
     "auto) ladders solver.dynamic_rtol (false: the scene's value in every run); such a study also "
     "runs the reference settings on the static path (study.csv row solver.equilibrium=static)"},
    {"study.d_min_ladder", LASR_T_BOOL, "false", 0, 0, 0, "", NULL,
     "lasr study of a coupled scene also varies d_min (2 and 1.5 times the scene's, below d_max and at "
     "most study.ladder_levels of them; new mesostructures; the reference keeps the scene's d_min)"},
    {NULL, 0, NULL, 0, 0, 0, NULL, NULL, NULL},
};
