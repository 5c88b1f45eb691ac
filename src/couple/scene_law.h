/* scene_law.h — the facet law of a scene with its parameters, built from the scenario
 * (src/couple/scene_law.c): material.law by name from the models registry, `auto` =
 * elastic for physics.mechanics: elastic and cusatis2011 for ldpm. */
#ifndef LASR_SCENE_LAW_H
#define LASR_SCENE_LAW_H

#include "lasr/facet_law.h"
#include "lasr/scenario.h"

typedef struct lasr_scene_law {
    int inelastic;       /* 1 for a law with history (it cracks: crack openings exist) */
    lasr_facet_law law;  /* ops and its parameters (owned: lasr_scene_law_free) */
} lasr_scene_law;

/* The law the scenario names (material.law, physics.mechanics), its parameters from the
 * scenario and checked.  Inconsistent parameters are LASR_ERR_INPUT naming the key. */
int lasr_scene_law_init(lasr_ctx *ctx, const lasr_scenario *s, lasr_scene_law *l);
void lasr_scene_law_free(lasr_scene_law *l);
/* The registry entry material.law selects (auto resolved), or NULL if the name is unknown. */
const lasr_facet_law_ops *lasr_scene_law_ops(const lasr_scenario *s);

#endif
