/* registry.c — the models registry (include/lasr/models.h).  A new kinetics model or
 * facet law is its file in models/ and one line here. */
#include "lasr/models.h"

#include <stdio.h>
#include <string.h>

#include "asr_alnaggar2013.h"
#include "asr_larive2000.h"
#include "facet_cusatis2011.h"
#include "facet_elastic.h"

static const lasr_asr_ops *const asr_models[] = {
    &lasr_asr_alnaggar2013_ops,
    &lasr_asr_larive2000_ops,
    NULL,
};

static const lasr_facet_law_ops *const facet_laws[] = {
    &lasr_facet_law_elastic,
    &lasr_facet_law_cusatis2011,
    NULL,
};

const lasr_asr_ops *const *lasr_asr_models(void) { return asr_models; }
const lasr_facet_law_ops *const *lasr_facet_laws(void) { return facet_laws; }

static void append_name(char *buf, size_t size, const char *name)
{
    size_t used = strlen(buf);
    snprintf(buf + used, size - used, " %s", name);
}

void lasr_asr_model_names(char *buf, size_t size)
{
    buf[0] = '\0';
    for (const lasr_asr_ops *const *m = asr_models; *m; m++)
        append_name(buf, size, (*m)->name);
}

void lasr_facet_law_names(char *buf, size_t size)
{
    buf[0] = '\0';
    for (const lasr_facet_law_ops *const *l = facet_laws; *l; l++)
        append_name(buf, size, (*l)->name);
}

const lasr_asr_ops *lasr_asr_model_find(const char *name)
{
    for (const lasr_asr_ops *const *m = asr_models; *m; m++)
        if (strcmp((*m)->name, name) == 0)
            return *m;
    return NULL;
}

const lasr_facet_law_ops *lasr_facet_law_find(const char *name)
{
    for (const lasr_facet_law_ops *const *l = facet_laws; *l; l++)
        if (strcmp((*l)->name, name) == 0)
            return *l;
    return NULL;
}
