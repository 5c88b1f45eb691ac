/* asr_larive2000.h — first-order ASR kinetics of Larive (1998) with the Arrhenius
 * characteristic and latency times of Ulm, Coussy, Li & Larive (2000): parameters, the ops
 * table and the closed forms (asr_larive2000.c). */
#ifndef LASR_ASR_LARIVE2000_H
#define LASR_ASR_LARIVE2000_H

#include "lasr/asr_model.h"
#include "lasr/schema.h"

typedef struct lasr_asr_larive_params {
    double eps_inf; /* asymptotic free linear expansion ε∞ (-) */
    double tau_c0;  /* characteristic time τ_c at T0, days */
    double tau_l0;  /* latency time τ_l at T0, days */
    double T0_K;    /* reference temperature, K */
    double U_C;     /* activation temperature of τ_c, K */
    double U_L;     /* activation temperature of τ_l, K */
} lasr_asr_larive_params;

extern const lasr_asr_ops lasr_asr_larive2000_ops;
extern const lasr_key_def lasr_keys_asr_larive2000[];

/* τ_c(T) = τ_c0 exp(U_C (1/T − 1/T0)) and τ_l(T) likewise with U_L, days. */
double lasr_asr_larive_tau_c(const lasr_asr_larive_params *p, double T_K);
double lasr_asr_larive_tau_l(const lasr_asr_larive_params *p, double T_K);
/* Reaction extent at constant T from ξ(0) = 0: (1 − e^{−t/τ_c}) / (1 + e^{−(t − τ_l)/τ_c}). */
double lasr_asr_larive_extent(const lasr_asr_larive_params *p, double T_K, double t_days);

#endif
