/* yaml_read.h — the hardened reading of a YAML file into a libyaml document, shared by
 * scenarios and sweep files: at most LASR_YAML_MAX_BYTES, no NUL bytes, nesting at most
 * LASR_YAML_MAX_DEPTH levels, no anchors, aliases or tags, a single document.  Every
 * refusal is LASR_ERR_INPUT with "file:line:column: " and says what was wrong.
 */
#ifndef LASR_YAML_READ_H
#define LASR_YAML_READ_H

#include <stddef.h>
#include <yaml.h>

#include "lasr/context.h"

#define LASR_YAML_MAX_BYTES (4 << 20)
#define LASR_YAML_MAX_DEPTH 64

/* What the file is called in messages: "cannot open the scenario", "not supported in
 * scenarios", "only one YAML document per scenario file". */
typedef struct lasr_yaml_kind {
    const char *name;   /* "scenario" */
    const char *plural; /* "scenarios" */
    const char *file;   /* "scenario file" */
} lasr_yaml_kind;

/* Read the file whole into *text (NUL-terminated, *len bytes, caller frees); refuses a
 * missing or unreadable path (a folder), a file above the size limit and NUL bytes. */
int lasr_yaml_read_file(lasr_ctx *ctx, const char *path, const lasr_yaml_kind *kind, char **text,
                        size_t *len);
/* Parse len bytes of text into *doc (yaml_document_delete it after LASR_OK); `name`
 * stands for the file in messages ("--set KEY=VALUE" for an override). */
int lasr_yaml_parse(lasr_ctx *ctx, const char *text, size_t len, const char *name,
                    const lasr_yaml_kind *kind, yaml_document_t *doc);

#endif
