/* outdir.c — the output folder of a run: default out/<scenario-name>, never
 * overwrite a finished run (summary.json present) without --force.
 * A folder that cannot be created or written (read-only file system, no permission,
 * a parent that is a file, a full disk) is LASR_ERR_IO (exit code 4, interface.md),
 * found before the run starts: a probe file is created, written, synced and removed,
 * since access(W_OK) says yes to root and says nothing about free space. */
#include "cli.h"

#include <errno.h>
#include <fcntl.h>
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

/* Create, write, sync and delete a small file in dir: 0, or the errno of the failure.
 * 4 KiB is one block on common file systems, so a disk with no free block fails here. */
static int probe_write(const char *dir)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/.lasr-write-probe.%ld", dir, (long)getpid());
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        return errno;
    char block[4096];
    memset(block, '\n', sizeof block);
    int err = 0;
    size_t done = 0;
    while (done < sizeof block) { /* after a short write, the next one gives the reason */
        ssize_t w = write(fd, block + done, sizeof block - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            err = w < 0 ? errno : ENOSPC;
            break;
        }
        done += (size_t)w;
    }
    if (!err && fsync(fd) != 0 && errno != EINVAL)
        err = errno;
    if (close(fd) != 0 && !err)
        err = errno;
    unlink(path);
    return err;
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
    int rc_probe = probe_write(dir);
    if (rc_probe != 0)
        return lasr_error(ctx, LASR_ERR_IO, "-o %s: the output folder is not writable: %s", dir,
                          strerror(rc_probe));
    /* A forced re-run first removes the old completion marker, so that a failure
     * midway never leaves the old summary beside new partial outputs. */
    char summary[4200];
    snprintf(summary, sizeof summary, "%s/summary.json", dir);
    unlink(summary);
    return LASR_OK;
}
