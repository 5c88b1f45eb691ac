/* scenario_impl.h — private layout of lasr_scenario, shared by the loader, the value
 * parser and the accessors of src/scenario/. */
#ifndef LASR_SCENARIO_IMPL_H
#define LASR_SCENARIO_IMPL_H

#include <yaml.h>
#include "lasr/scenario.h"

#define LASR_ORIGIN_MAX 512

typedef struct lasr_value {
    const lasr_key_def *def;
    int set;                      /* given in the file or by --set */
    int has_value;                /* set, or a default exists */
    char origin[LASR_ORIGIN_MAX]; /* "file:line:col", "--set k=v" or "default" */
    double num;
    int64_t i;
    int b;
    char *str;                    /* ENUM and STRING */
    double vec[3];
    lasr_history hist;
} lasr_value;

struct lasr_scenario {
    char *path;   /* as given */
    char *name;   /* file name without directory and .yaml */
    int n;        /* number of keys in the schema */
    lasr_value *v;
};

/* Parse the YAML node `node` of `doc` as a value of `def` into `out`.  `where`
 * prefixes error messages ("file:line:col" of the node, or the --set argument).
 * Returns LASR_OK or LASR_ERR_INPUT (message set in ctx). */
int lasr_value_parse(lasr_ctx *ctx, const lasr_key_def *def, yaml_document_t *doc,
                     yaml_node_t *node, const char *file, int use_marks, const char *where,
                     lasr_value *out);
/* Release what a value owns (string, history arrays) and zero those fields. */
void lasr_value_clear(lasr_value *v);
/* A text from the input made fit for a one-line message: control characters become
 * '?', and it is cut (with "...") to fit `size`.  Returns buf. */
const char *lasr_value_show(const char *text, char *buf, size_t size);
/* Render a value as YAML flow text into buf. */
void lasr_value_format(const lasr_value *v, char *buf, size_t size);

#endif
