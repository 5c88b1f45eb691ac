/* keys_mechtest.c — scenario keys of the displacement-controlled mechanical test scenes
 * (physics.mechanics: ldpm, physics.chemistry: false; src/couple/run_mech_test.c): the
 * kind of test, the load stepping of the top platen, the stop criteria, and the initial
 * state read from a finished ASR run (post-expansion test, verification.md item 28). */
#include "lasr/scenario.h"
#include "lasr/schema.h"
#include <string.h>

const lasr_key_def lasr_keys_mechtest[] = {
    {"test.kind", LASR_T_ENUM, "tension", 0, 0, 0, "", "tension|compression",
     "ldpm mechanics-only scenes: the top platen (z+) pulls (tension) or pushes (compression) "
     "the specimen against the bottom platen (z-), under displacement control; boundary.platens "
     "(sliding or fixed) says how the end faces are held"},
    {"test.strain_step", LASR_T_DOUBLE, "2e-5", 0, 1e-2, LASR_KEY_MIN_EXCLUSIVE, "-", NULL,
     "nominal increment of the platen displacement per step over the specimen height "
     "(halved on a failed equilibrium, doubled back after a success)"},
    {"test.max_strain", LASR_T_DOUBLE, "0.005", 0, 0.1, LASR_KEY_MIN_EXCLUSIVE, "-", NULL,
     "stop when the platen displacement over the height reaches this magnitude"},
    {"test.stop_fraction", LASR_T_DOUBLE, "0.5", 0, 1, LASR_KEY_MAX_EXCLUSIVE, "-", NULL,
     "stop after the peak once the load magnitude has fallen below this fraction of the peak "
     "(0 = only test.max_strain stops)"},
    {"test.max_cuts", LASR_T_INT, "8", 0, 30, 0, "-", NULL,
     "halvings of the step allowed below the nominal increment before the test stops with "
     "exit code 3 (outputs so far stay valid)"},
    {"test.modulus_steps", LASR_T_INT, "2", 1, 1000, 0, "-", NULL,
     "test.E_MPa is the secant modulus (stress over strain) after this many converged steps "
     "(keep them below the peak: the initial, elastic modulus)"},
    {"test.accept_instability", LASR_T_BOOL, "true", 0, 0, 0, "", NULL,
     "an equilibrium lost at the smallest step once the incremental modulus of the last step has "
     "fallen below 0.75 test.E_MPa (a limit point, snap-back, that displacement control cannot follow) ends the test "
     "normally with test.end_reason instability; false: exit code 3"},
    {"test.retry_refactor_every", LASR_T_INT, "0", 0, 100000, 0, "-", NULL,
     "a failed equilibrium is solved again, before it counts, from the same start by a second Newton "
     "driver that factorizes the facet-law tangent (material.tangent) every this many iterations "
     "(1 = every iteration; the solver.newton_* driver's BFGS can stall where equilibria exist, e.g. the compression cube "
     "near -8.4e-4); 0 = no retry"},
    {"test.retry_max_iter", LASR_T_INT, "400", 1, 100000, 0, "-", NULL,
     "iterations per equilibrium of the retry driver (test.retry_refactor_every)"},
    {"initial_state.from_run", LASR_T_STRING, NULL, 0, 0, 0, "", NULL,
     "folder of a finished coupled ASR run on the same mesostructure (same specimen and "
     "mesostructure keys): the test starts from its DIR/checkpoint.h5 (displacements, facet-law "
     "history, and the facet eigenstrains, kept fixed during the test); relative to the "
     "scenario file or absolute"},
    {NULL, 0, NULL, 0, 0, 0, NULL, NULL, NULL},
};
