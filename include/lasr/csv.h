/* csv.h — series.csv writer: a header row, then one complete row per call.
 * Rows are flushed whole, so a killed run leaves only complete rows. Numbers are
 * written with %.10g; a non-finite value is an internal error (LASR_ERR_NUMERIC). */
#ifndef LASR_CSV_H
#define LASR_CSV_H

#include "lasr/context.h"

typedef struct lasr_csv lasr_csv;

/* columns: n_cols names. */
int lasr_csv_open(lasr_ctx *ctx, const char *path, int n_cols, const char *const *columns,
                  lasr_csv **out);
int lasr_csv_row(lasr_ctx *ctx, lasr_csv *c, const double *values);
int lasr_csv_close(lasr_ctx *ctx, lasr_csv **c);

#endif
