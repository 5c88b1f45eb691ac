/* keys_chem.c — scenario keys of the environment, the alkali content and CVODE. */
#include "lasr/schema.h"

const lasr_key_def lasr_keys_chem[] = {
    {"environment.temperature_C", LASR_T_HISTORY, "38", -50, 150, 0, "degC", NULL,
     "temperature: a constant, a table [[t_days, T], ...] or {mean, amplitude, period_days, phase_days}"},
    {"environment.relative_humidity", LASR_T_HISTORY, "1", 0, 1, 0, "-", NULL,
     "relative humidity 0-1: a constant, a table [[t_days, h], ...] or a sinusoid map"},
    {"asr.alkali_kg_m3", LASR_T_DOUBLE, "5.25", 0, 100, 0, "kg/m3", NULL,
     "alkali content, Na2O-equivalent per m3 of concrete"},
    {"solver.cvode_rtol", LASR_T_DOUBLE, "1e-6", 1e-14, 1e-1, 0, "-", NULL,
     "CVODE relative tolerance"},
    {NULL, 0, NULL, 0, 0, 0, NULL, NULL, NULL},
};
