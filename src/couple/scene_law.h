/* scene_law.h — the facet law of a scene (physics.mechanics: elastic or ldpm) with its
 * parameters, built from the scenario (src/couple/scene_law.c). */
#ifndef LASR_SCENE_LAW_H
#define LASR_SCENE_LAW_H

#include "facet_cusatis2011.h"
#include "facet_elastic.h"
#include "lasr/facet_law.h"
#include "lasr/scenario.h"

typedef struct lasr_scene_law {
    int inelastic;                   /* 1 for the Cusatis 2011 law */
    lasr_facet_elastic_params elastic;
    lasr_facet_cusatis_params cusatis;
    lasr_facet_law law;              /* points into this struct: do not copy it */
} lasr_scene_law;

/* Elastic: material.E0_MPa and material.alpha.  ldpm: material.parameter_set gives every
 * parameter; any material.* key given in the scenario (E0 and alpha included) overrides it.
 * Inconsistent parameters are LASR_ERR_INPUT naming the scenario. */
int lasr_scene_law_init(lasr_ctx *ctx, const lasr_scenario *s, lasr_scene_law *l);

#endif
