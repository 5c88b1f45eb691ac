/* csv_read.c — reading two columns of a CSV file with a header row (csv.h), as lasr
 * writes series.csv: comma-separated, no quoting in numeric rows.  A cell that is not a
 * number reads as NaN, and a row is kept only when both of its cells are finite, so a
 * partly written or hand-edited file gives the rows that can be used.  Lines are read up
 * to 8191 characters. */
#include "lasr/csv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int lasr_csv_read_xy(const char *path, const char *xcol, const char *const *ycols, int first,
                     int *which, double **x, double **y, int *n)
{
    *x = *y = NULL;
    *n = 0;
    *which = -1;
    FILE *f = fopen(path, "r");
    if (!f)
        return LASR_ERR_IO;
    char line[8192];
    if (!fgets(line, sizeof line, f)) {
        fclose(f);
        return LASR_ERR_INPUT;
    }
    line[strcspn(line, "\r\n")] = '\0';
    int ct = -1, cy = -1, rank = 99, nc = 0;
    for (char *tok = strtok(line, ","); tok; tok = strtok(NULL, ","), nc++) {
        if (strcmp(tok, xcol) == 0)
            ct = nc;
        for (int k = 0; ycols[k]; k++)
            if (strcmp(tok, ycols[k]) == 0 && k >= first && k < rank) {
                rank = k;
                cy = nc;
            }
    }
    if (ct < 0 || cy < 0) {
        fclose(f);
        return LASR_ERR_INPUT;
    }
    *which = rank;
    int cap = 256;
    *x = malloc((size_t)cap * sizeof **x);
    *y = malloc((size_t)cap * sizeof **y);
    while (*x && *y && fgets(line, sizeof line, f)) {
        double vt = NAN, vy = NAN;
        char *p = line;
        for (int c = 0; c < nc && p; c++) {
            char *end;
            double v = strtod(p, &end);
            if (end == p)
                v = NAN;
            if (c == ct)
                vt = v;
            if (c == cy)
                vy = v;
            p = strchr(end, ',');
            if (p)
                p++;
        }
        if (!isfinite(vt) || !isfinite(vy))
            continue;
        if (*n == cap) {
            cap *= 2;
            double *a = realloc(*x, (size_t)cap * sizeof *a), *b = a ? realloc(*y, (size_t)cap * sizeof *b) : NULL;
            if (!a || !b) {
                if (a)
                    *x = a;
                break;
            }
            *x = a;
            *y = b;
        }
        (*x)[*n] = vt;
        (*y)[*n] = vy;
        (*n)++;
    }
    fclose(f);
    return LASR_OK;
}
