/* SPDX-License-Identifier: GPL-3.0-or-later */
/* mesa_env.c - Mesa's shader cache, set up so that Mesa has nothing to say on stderr. */
#include <limits.h>
#include <pwd.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tune.h"

/* Whether Mesa could keep its cache under dir: dir is a writable directory, or it does not
 * exist and its parent is one (Mesa makes only that one level). */
static bool usable_cache_parent(const char *dir)
{
    if (!dir || !*dir)
        return false;
    struct stat st;
    if (stat(dir, &st) == 0)
        return S_ISDIR(st.st_mode) && access(dir, W_OK | X_OK) == 0;
    char parent[PATH_MAX];
    if ((size_t)snprintf(parent, sizeof parent, "%s", dir) >= sizeof parent)
        return false;
    char *slash = strrchr(parent, '/');
    if (!slash)
        snprintf(parent, sizeof parent, ".");
    else if (slash == parent)
        parent[1] = '\0';
    else
        *slash = '\0';
    return stat(parent, &st) == 0 && S_ISDIR(st.st_mode) && access(parent, W_OK | X_OK) == 0;
}

void fr_cli_quiet_mesa_cache(void)
{
    if (getenv("MESA_SHADER_CACHE_DISABLE"))
        return; /* the user's choice */
    /* The directory Mesa 22's disk cache picks, in its order: MESA_SHADER_CACHE_DIR (or the
     * older MESA_GLSL_CACHE_DIR), XDG_CACHE_HOME even when empty, the passwd home's .cache
     * (not $HOME). */
    const char *dir = getenv("MESA_SHADER_CACHE_DIR");
    if (!dir)
        dir = getenv("MESA_GLSL_CACHE_DIR");
    if (!dir)
        dir = getenv("XDG_CACHE_HOME");
    char home_cache[PATH_MAX];
    if (!dir) {
        const struct passwd *pw = getpwuid(getuid());
        if (pw && pw->pw_dir &&
            (size_t)snprintf(home_cache, sizeof home_cache, "%s/.cache", pw->pw_dir) <
                sizeof home_cache)
            dir = home_cache;
    }
    if (!usable_cache_parent(dir))
        setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
}
