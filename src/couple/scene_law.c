/* scene_law.c — the facet law of a scene from its scenario (scene_law.h).  The rule for the
 * Cusatis law follows models/facet_cusatis2011.h: the named set first, then every key the
 * scenario gives explicitly (lasr_scn_is_set), so a default in a key table never silently
 * replaces a value of the chosen set. */
#include "scene_law.h"

#include <string.h>

int lasr_scene_law_init(lasr_ctx *ctx, const lasr_scenario *s, lasr_scene_law *l)
{
    memset(l, 0, sizeof *l);
    if (strcmp(lasr_scn_str(s, "physics.mechanics"), "ldpm") != 0) {
        l->elastic.E0 = lasr_scn_num(s, "material.E0_MPa");
        l->elastic.alpha = lasr_scn_num(s, "material.alpha");
        l->law.ops = &lasr_facet_law_elastic;
        l->law.params = &l->elastic;
        return LASR_OK;
    }
    l->inelastic = 1;
    lasr_facet_cusatis_params *p = &l->cusatis;
    if (lasr_facet_cusatis_params_init(p, lasr_scn_str(s, "material.parameter_set")) != 0)
        return lasr_scn_key_error(ctx, s, "material.parameter_set", "unknown parameter set");
    static const char *const shared[] = {"material.E0_MPa", "material.alpha"};
    for (int k = 0; k < 2; k++)
        if (lasr_scn_is_set(s, shared[k]))
            lasr_facet_cusatis_set_num(p, shared[k], lasr_scn_num(s, shared[k]));
    for (const lasr_key_def *k = lasr_keys_facet_cusatis2011; k->key; k++) {
        if (!lasr_scn_is_set(s, k->key) || strcmp(k->key, "material.parameter_set") == 0)
            continue;
        int bad = k->type == LASR_T_DOUBLE ? lasr_facet_cusatis_set_num(p, k->key, lasr_scn_num(s, k->key))
                                           : lasr_facet_cusatis_set_choice(p, k->key, lasr_scn_str(s, k->key));
        if (bad)
            return lasr_error(ctx, LASR_ERR_INTERNAL, "facet law: key %s not mapped", k->key);
    }
    char msg[512];
    if (lasr_facet_cusatis_params_check(p, msg, sizeof msg) != 0)
        return lasr_scn_key_error(ctx, s, "material.parameter_set", "inconsistent facet-law parameters: %s", msg);
    l->law.ops = &lasr_facet_law_cusatis2011;
    l->law.params = p;
    return LASR_OK;
}
