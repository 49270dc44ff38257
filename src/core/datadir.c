/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/datadir.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "flatride_config.h"

static int is_dir(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

static fr_status take(char *buf, size_t n, const char *dir, fr_error *err)
{
    if ((size_t)snprintf(buf, n, "%s", dir) >= n)
        return fr_error_set(err, FR_ERR_LIMIT, "data directory path too long: %s", dir);
    return FR_OK;
}

fr_status fr_data_dir(char *buf, size_t n, fr_error *err)
{
    const char *env = getenv("FLATRIDE_DATA_DIR");
    if (env && *env) {
        if (!is_dir(env))
            return fr_error_set(err, FR_ERR_NOT_FOUND,
                                "FLATRIDE_DATA_DIR=%s: not a directory", env);
        return take(buf, n, env, err);
    }
    char exe[PATH_MAX];
    ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (len > 0) {
        exe[len] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            char cand[PATH_MAX + 64];
            snprintf(cand, sizeof cand, "%s/%s", exe, FLATRIDE_DATA_RELATIVE);
            char real[PATH_MAX];
            if (is_dir(cand) && realpath(cand, real))
                return take(buf, n, real, err);
        }
    }
    if (is_dir(FLATRIDE_STAGE_DATA_DIR))
        return take(buf, n, FLATRIDE_STAGE_DATA_DIR, err);
    return fr_error_set(err, FR_ERR_NOT_FOUND,
                        "cannot find flatride's data directory (fonts, templates); "
                        "set FLATRIDE_DATA_DIR");
}

fr_status fr_data_subdir(const char *given, const char *name, char *buf, size_t n, fr_error *err)
{
    if (given)
        return take(buf, n, given, err);
    char dir[PATH_MAX];
    if (fr_data_dir(dir, sizeof dir, err) != FR_OK)
        return err->status;
    if ((size_t)snprintf(buf, n, "%s/%s", dir, name) >= n)
        return fr_error_set(err, FR_ERR_LIMIT, "data directory path too long: %s/%s", dir, name);
    return FR_OK;
}
