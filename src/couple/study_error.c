/* study_error.c — the error of a study level against the reference (study_coupled.h):
 *   e = ‖ε − ε_ref‖₂ / ‖ε_ref‖₂ = sqrt(Σ_k (ε_k − ε_ref,k)² / Σ_k ε_ref,k²),
 * ε = eps_vol of series.csv, k over the common output times: the leading rows whose t_days
 * equal the reference's (|Δt| ≤ 1e-9 (1 + |t|)).  Every level has the same output times
 * (time.* is never varied), so only a run that stopped early has fewer; its error is then
 * the error up to the last time it reached.
 */
#include "study_coupled.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int lasr_study_read_series(const char *dir, double *t, double *eps, int cap)
{
    char path[4400], line[8192];
    snprintf(path, sizeof path, "%s/series.csv", dir);
    FILE *f = fopen(path, "r");
    if (!f || !fgets(line, sizeof line, f)) {
        if (f)
            fclose(f);
        return -1;
    }
    int ce = -1, ct = -1, k = 0;
    for (char *tok = strtok(line, ",\r\n"); tok; tok = strtok(NULL, ",\r\n"), k++) {
        if (strcmp(tok, "eps_vol") == 0)
            ce = k;
        if (strcmp(tok, "t_days") == 0)
            ct = k;
    }
    int n = 0;
    while (ce >= 0 && ct >= 0 && n < cap && fgets(line, sizeof line, f)) {
        int got = 0;
        k = 0;
        for (char *tok = strtok(line, ",\r\n"); tok; tok = strtok(NULL, ",\r\n"), k++) {
            if (k == ce)
                eps[n] = strtod(tok, NULL), got |= 1;
            if (k == ct)
                t[n] = strtod(tok, NULL), got |= 2;
        }
        if (got != 3)
            break;
        n++;
    }
    fclose(f);
    return ce >= 0 && ct >= 0 ? n : -1;
}

double lasr_study_error(const double *t, const double *eps, int n, const double *t_ref,
                        const double *eps_ref, int n_ref, int *n_common)
{
    int m = 0;
    while (m < n && m < n_ref && fabs(t[m] - t_ref[m]) <= 1e-9 * (1.0 + fabs(t_ref[m])))
        m++;
    double num = 0.0, den = 0.0, den_all = 0.0;
    for (int k = 0; k < n_ref; k++)
        den_all += eps_ref[k] * eps_ref[k];
    for (int k = 0; k < m; k++) {
        num += (eps[k] - eps_ref[k]) * (eps[k] - eps_ref[k]);
        den += eps_ref[k] * eps_ref[k];
    }
    *n_common = m;
    if (den > 0.0)
        return sqrt(num / den);
    return den_all > 0.0 ? NAN : sqrt(num);
}
