/* summary.h — summary.json: one JSON object built from dotted keys.
 *
 * lasr_summary_num(s, "stats.nst", 42) nests as {"stats": {"nst": 42}}.  Keys keep
 * their insertion order; setting a key twice replaces its value.  Non-finite numbers
 * are written as null (JSON has no NaN) — callers should not produce them.
 * lasr_summary_write() writes to a temporary file and renames it into place, so the
 * file is either absent or complete.
 */
#ifndef LASR_SUMMARY_H
#define LASR_SUMMARY_H

#include <stdint.h>
#include "lasr/context.h"
#include "lasr/timings.h"

typedef struct lasr_summary lasr_summary;

int lasr_summary_create(lasr_summary **out);
void lasr_summary_destroy(lasr_summary **s);
void lasr_summary_num(lasr_summary *s, const char *key, double v);
void lasr_summary_int(lasr_summary *s, const char *key, int64_t v);
void lasr_summary_str(lasr_summary *s, const char *key, const char *v);
void lasr_summary_bool(lasr_summary *s, const char *key, int v);
/* Adds "timings.<stage>" for every stage in t. */
void lasr_summary_timings(lasr_summary *s, const lasr_timings *t);
int lasr_summary_write(lasr_ctx *ctx, const lasr_summary *s, const char *path);

#endif
