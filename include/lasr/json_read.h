/* json_read.h — read back a JSON file that lasr wrote (summary.json, sweep_status.json)
 * as a flat list of leaves under their dotted paths: {"final": {"eps_axial": 1e-3}}
 * gives the leaf "final.eps_axial" with the text "1e-3".  Arrays are skipped.  Not a
 * general JSON parser: it reads what lasr writes, and refuses (never crashes on) the rest.
 */
#ifndef LASR_JSON_READ_H
#define LASR_JSON_READ_H

typedef struct lasr_json_leaf {
    char key[128];  /* dotted path */
    char val[2048]; /* strings unescaped, numbers, true/false/null as written */
    int is_str;
} lasr_json_leaf;

typedef struct lasr_json_doc {
    int n, cap;
    lasr_json_leaf *l;
} lasr_json_doc;

/* Read `path` (at most 1 MiB) into d.  LASR_OK (d->n may be 0), LASR_ERR_IO when the file
 * cannot be opened, LASR_ERR_INPUT when it is not JSON of that kind; d is empty then. */
int lasr_json_read(const char *path, lasr_json_doc *d);
/* The leaf of that dotted path, or NULL. */
const lasr_json_leaf *lasr_json_get(const lasr_json_doc *d, const char *key);
/* Free the leaves (d stays usable as an empty document). */
void lasr_json_free(lasr_json_doc *d);

#endif
