/* keys_mech.c — scenario keys of the material, the loading and the linear solver. */
#include "lasr/schema.h"

const lasr_key_def lasr_keys_mech[] = {
    {"material.E0_MPa", LASR_T_DOUBLE, "43748", 0, 1e6, LASR_KEY_MIN_EXCLUSIVE, "MPa", NULL,
     "facet normal modulus E0 (Cusatis 2011 Part II default)"},
    {"material.alpha", LASR_T_DOUBLE, "0.25", 0, 1, 0, "-", NULL,
     "facet shear-normal coupling alpha (shear modulus = alpha E0)"},
    {"loading.axial_stress_MPa", LASR_T_DOUBLE, "0", 0, 200, 0, "MPa", NULL,
     "sustained compressive stress along z (0 = free)"},
    {"loading.imposed_eigenstrain", LASR_T_DOUBLE, "0", -0.1, 0.1, 0, "-", NULL,
     "uniform normal eigenstrain on every facet, for verification scenes (0 = off)"},
    {"solver.linear", LASR_T_ENUM, "auto", 0, 0, 0, "", "klu|cholmod|auto",
     "sparse direct solver of the mechanics"},
    {NULL, 0, NULL, 0, 0, 0, NULL, NULL, NULL},
};
