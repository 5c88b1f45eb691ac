/* outdir.c — the output folder of a run: default out/<scenario-name>, never
 * overwrite a finished run (summary.json present) without --force. */
#include "cli.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int mkdir_p(const char *dir)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", dir);
    for (char *p = buf + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            if (mkdir(buf, 0755) != 0 && errno != EEXIST)
                return -1;
            *p = '/';
        }
    if (mkdir(buf, 0755) != 0 && errno != EEXIST)
        return -1;
    return 0;
}

int lasr_outdir_check(lasr_ctx *ctx, const lasr_cli *cli, const char *name, char *dir, size_t size)
{
    if (cli->outdir)
        snprintf(dir, size, "%s", cli->outdir);
    else
        snprintf(dir, size, "out/%s", name);
    struct stat st;
    if (stat(dir, &st) == 0) {
        if (!S_ISDIR(st.st_mode))
            return lasr_error(ctx, LASR_ERR_INPUT, "-o %s: exists and is not a folder", dir);
        char summary[4200];
        snprintf(summary, sizeof summary, "%s/summary.json", dir);
        if (!cli->force && access(summary, F_OK) == 0)
            return lasr_error(ctx, LASR_ERR_INPUT,
                              "-o %s: the folder holds a finished run (summary.json); use --force to "
                              "overwrite it or choose another folder",
                              dir);
    }
    return LASR_OK;
}

int lasr_outdir_prepare(lasr_ctx *ctx, const lasr_cli *cli, const char *name, char *dir, size_t size)
{
    int rc = lasr_outdir_check(ctx, cli, name, dir, size);
    if (rc != LASR_OK)
        return rc;
    if (mkdir_p(dir) != 0)
        return lasr_error(ctx, LASR_ERR_IO, "-o %s: cannot create the output folder: %s", dir, strerror(errno));
    if (access(dir, W_OK) != 0)
        return lasr_error(ctx, LASR_ERR_IO, "-o %s: the output folder is not writable", dir);
    /* A forced re-run first removes the old completion marker, so that a failure
     * midway never leaves the old summary beside new partial outputs. */
    char summary[4200];
    snprintf(summary, sizeof summary, "%s/summary.json", dir);
    unlink(summary);
    return LASR_OK;
}
