/* registry.c — the list of every key table: the whole scenario schema.
 * A module that declares keys adds its table here (one line). */
#include "lasr/scenario.h"
#include <string.h>

extern const lasr_key_def lasr_keys_run[];
extern const lasr_key_def lasr_keys_specimen[];
extern const lasr_key_def lasr_keys_mesostructure[];
extern const lasr_key_def lasr_keys_chem[];
extern const lasr_key_def lasr_keys_mech[];
extern const lasr_key_def lasr_keys_asr_alnaggar2013[];
extern const lasr_key_def lasr_keys_couple[];
extern const lasr_key_def lasr_keys_facet_cusatis2011[];
extern const lasr_key_def lasr_keys_mechtest[];
int lasr_validate_chem(lasr_ctx *ctx, const lasr_scenario *s);
int lasr_validate_geometry(lasr_ctx *ctx, const lasr_scenario *s);
int lasr_validate_mech(lasr_ctx *ctx, const lasr_scenario *s);

static const lasr_key_table tables[] = {
    {"run", lasr_keys_run, NULL},
    {"specimen", lasr_keys_specimen, NULL},
    {"mesostructure", lasr_keys_mesostructure, lasr_validate_geometry},
    {"environment, alkali and chemistry solver", lasr_keys_chem, NULL},
    {"material, loading and mechanics solver", lasr_keys_mech, lasr_validate_mech},
    {"asr model alnaggar2013", lasr_keys_asr_alnaggar2013, lasr_validate_chem},
    {"chemo-mechanical coupling", lasr_keys_couple, NULL},
    {"facet law cusatis2011", lasr_keys_facet_cusatis2011, NULL},
    {"mechanical test scenes", lasr_keys_mechtest, NULL},
    {NULL, NULL, NULL},
};

const lasr_key_table *lasr_schema_tables(void) { return tables; }

const lasr_key_def *lasr_schema_find(const char *key)
{
    for (const lasr_key_table *t = tables; t->name; t++)
        for (const lasr_key_def *k = t->keys; k->key; k++)
            if (strcmp(k->key, key) == 0)
                return k;
    return NULL;
}
