/* models.h — the models registry (models/registry.c): every ASR kinetics model and every
 * facet law lasr knows, by name.  Scenes pick them with asr.model and material.law; the
 * scenario schema takes each model's key table from here, and `lasr describe` lists them. */
#ifndef LASR_MODELS_H
#define LASR_MODELS_H

#include <stddef.h>

#include "lasr/asr_model.h"
#include "lasr/facet_law.h"

/* NULL-terminated lists, in the order `lasr describe` shows them. */
const lasr_asr_ops *const *lasr_asr_models(void);
const lasr_facet_law_ops *const *lasr_facet_laws(void);
/* The names, each after a space (" alnaggar2013 larive2000"), for messages; truncated to
 * fit buf. */
void lasr_asr_model_names(char *buf, size_t size);
void lasr_facet_law_names(char *buf, size_t size);
/* By name; NULL if no model has it. */
const lasr_asr_ops *lasr_asr_model_find(const char *name);
const lasr_facet_law_ops *lasr_facet_law_find(const char *name);

#endif
