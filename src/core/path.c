/* path.c — path helpers (path.h). */
#include "lasr/path.h"

#include <stdlib.h>
#include <string.h>

char *lasr_path_stem(const char *path)
{
    const char *b = strrchr(path, '/');
    char *n = strdup(b ? b + 1 : path);
    if (!n)
        return NULL;
    size_t l = strlen(n);
    if (l > 5 && strcmp(n + l - 5, ".yaml") == 0)
        n[l - 5] = '\0';
    else if (l > 4 && strcmp(n + l - 4, ".yml") == 0)
        n[l - 4] = '\0';
    return n;
}
