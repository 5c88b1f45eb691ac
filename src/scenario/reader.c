/* reader.c — a scenario as the value source of a model's params_from (lasr_param_reader,
 * schema.h): numbers, texts and "given or not" by key, in the key's unit. */
#include "lasr/scenario.h"

static double reader_num(const void *src, const char *key)
{
    const lasr_key_def *k = lasr_schema_find(key);
    if (k && k->type == LASR_T_INT)
        return (double)lasr_scn_int(src, key);
    return lasr_scn_num(src, key);
}

static const char *reader_text(const void *src, const char *key)
{
    const lasr_key_def *k = lasr_schema_find(key);
    if (k && k->type == LASR_T_BOOL)
        return lasr_scn_bool(src, key) ? "true" : "false";
    return lasr_scn_str(src, key);
}

static int reader_is_set(const void *src, const char *key) { return lasr_scn_is_set(src, key); }

lasr_param_reader lasr_scn_reader(const lasr_scenario *s)
{
    return (lasr_param_reader){.src = s, .num = reader_num, .text = reader_text, .is_set = reader_is_set};
}
