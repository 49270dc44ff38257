/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * One `check --update` at a time per manifest directory. The manifest itself is replaced by
 * rename, so a lock on its inode would not exclude a run that opens the new file; the
 * directory holding it stays. The lock is an exclusive flock, dropped by the kernel when
 * the process ends however it ends, so a killed run never blocks the next one.
 */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>
#include <sys/file.h>
#include <unistd.h>

#include "check_private.h"

fr_status fr_check_lock_manifest(const char *manifest_path, int *fd_out, fr_error *err)
{
    *fd_out = -1;
    /* The directory the manifest is written in: a symlinked manifest is written through its
     * link (fr_atomic_open), so two runs that name it by the link and by its target lock the
     * same directory. */
    char real[PATH_MAX];
    const char *written = realpath(manifest_path, real) ? real : manifest_path;
    char dir[4096];
    int n = snprintf(dir, sizeof dir, "%s", written);
    if (n < 0 || (size_t)n >= sizeof dir)
        return fr_error_set(err, FR_ERR_LIMIT, "%.200s...: path too long", manifest_path);
    char *slash = strrchr(dir, '/');
    if (!slash)
        snprintf(dir, sizeof dir, ".");
    else if (slash == dir)
        dir[1] = '\0';
    else
        *slash = '\0';
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return fr_error_set(err, errno == ENOENT ? FR_ERR_NOT_FOUND : FR_ERR_IO,
                            "%s: cannot open its directory: %s", manifest_path, strerror(errno));
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        int e = errno;
        close(fd);
        if (e == EWOULDBLOCK)
            return fr_error_set(err, FR_ERR_IO,
                                "%s: another 'flatride check --update' is writing a manifest in "
                                "%s; run again when it has finished",
                                manifest_path, dir);
        return fr_error_set(err, FR_ERR_IO, "%s: cannot lock its directory: %s", manifest_path,
                            strerror(e));
    }
    *fd_out = fd;
    return FR_OK;
}
