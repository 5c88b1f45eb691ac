/* scene_law.c — the facet law of a scene from its scenario (scene_law.h): the ops table by
 * name from the models registry, the parameters by the law's own params_from and check
 * (models/README.md gives each law's rule, e.g. the named set of cusatis2011 first, then
 * every key the scenario gives explicitly). */
#include "scene_law.h"

#include "lasr/models.h"

#include <stdlib.h>
#include <string.h>

const lasr_facet_law_ops *lasr_scene_law_ops(const lasr_scenario *s)
{
    const char *name = lasr_scn_str(s, "material.law");
    if (strcmp(name, "auto") == 0)
        name = strcmp(lasr_scn_str(s, "physics.mechanics"), "ldpm") == 0 ? "cusatis2011" : "elastic";
    return lasr_facet_law_find(name);
}

int lasr_scene_law_init(lasr_ctx *ctx, const lasr_scenario *s, lasr_scene_law *l)
{
    memset(l, 0, sizeof *l);
    const lasr_facet_law_ops *ops = lasr_scene_law_ops(s);
    if (!ops)
        return lasr_scn_key_error(ctx, s, "material.law", "unknown facet law '%s' (lasr describe lists them)",
                                  lasr_scn_str(s, "material.law"));
    void *par = calloc(1, ops->params_size ? ops->params_size : 1);
    if (!par)
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory for the facet-law parameters");
    l->law.ops = ops;
    l->law.params = par;
    l->inelastic = ops->n_hist > 0;
    lasr_param_reader r = lasr_scn_reader(s);
    const char *key = "material.law";
    int rc = ops->params_from(par, &r, &key);
    if (rc < 0) {
        lasr_scene_law_free(l);
        return lasr_error(ctx, LASR_ERR_INTERNAL, "facet law %s: a key is not mapped", ops->name);
    }
    if (rc > 0) {
        lasr_scene_law_free(l);
        return lasr_scn_key_error(ctx, s, key, "facet law %s cannot take '%s'", ops->name, lasr_scn_str(s, key));
    }
    char msg[512] = "";
    if (ops->check(par, &key, msg, sizeof msg) != 0) {
        lasr_scene_law_free(l);
        return lasr_scn_key_error(ctx, s, key, "inconsistent facet-law parameters: %s", msg);
    }
    return LASR_OK;
}

void lasr_scene_law_free(lasr_scene_law *l)
{
    free((void *)l->law.params);
    l->law.params = NULL;
    l->law.ops = NULL;
}
