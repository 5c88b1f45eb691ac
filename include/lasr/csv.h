/* csv.h — series.csv writer: a header row, then one complete row per call.
 * Rows are flushed whole, so a killed run leaves only complete rows. Numbers are
 * written with %.10g; a non-finite value is an internal error (LASR_ERR_NUMERIC).
 * And the reader of two columns of such a file (csv_read.c). */
#ifndef LASR_CSV_H
#define LASR_CSV_H

#include "lasr/context.h"

typedef struct lasr_csv lasr_csv;

/* columns: n_cols names. */
int lasr_csv_open(lasr_ctx *ctx, const char *path, int n_cols, const char *const *columns,
                  lasr_csv **out);
int lasr_csv_row(lasr_ctx *ctx, lasr_csv *c, const double *values);
int lasr_csv_close(lasr_ctx *ctx, lasr_csv **c);

/* Read the column named xcol and the first of the NULL-terminated ycols, from index
 * `first` on, that the header row names (*which: its index in ycols).  Rows where either
 * cell is not a finite number are skipped.  *x, *y (*n values) are malloc'ed; free both
 * (also on error, when they are NULL).  LASR_OK, LASR_ERR_IO (cannot open) or
 * LASR_ERR_INPUT (no header, or a column missing). */
int lasr_csv_read_xy(const char *path, const char *xcol, const char *const *ycols, int first,
                     int *which, double **x, double **y, int *n);

#endif
