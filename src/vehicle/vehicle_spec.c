/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a -v word names: a built-in vehicle or a vehicle file. Every command, the check-list
 * reader and the check run ask here, so that a word means the same vehicle everywhere (and a
 * file named by a check list is hashed whenever it is loaded as a file). */
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "flatride/spell.h"
#include "flatride/vehicle.h"

static bool is_regular_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static bool looks_like_path(const char *spec)
{
    size_t n = strlen(spec);
    return strchr(spec, '/') || (n >= 4 && strcasecmp(spec + n - 4, ".ini") == 0);
}

bool fr_vehicle_spec_is_file(const char *spec)
{
    /* A built-in name means the built-in even when a file of that name lies in the current
     * directory (a stray "jaguar" must not silently replace the course's car); "./jaguar"
     * or "jaguar.ini" (any case) name the file. Any other word is a file when one exists. */
    if (!spec || !*spec)
        return false;
    if (looks_like_path(spec))
        return true;
    return !fr_builtin_find(spec) && is_regular_file(spec);
}

static const char *builtin_name_at(const void *ctx, size_t i)
{
    (void)ctx;
    return fr_builtin_at(i)->name;
}

fr_vehicle *fr_vehicle_load_spec(const char *spec, fr_error *err)
{
    if (fr_vehicle_spec_is_file(spec))
        return fr_vehicle_load_file(spec, err);
    if (spec && fr_builtin_find(spec))
        return fr_vehicle_load_builtin(spec, err);
    char names[512] = "";
    for (size_t i = 0; i < fr_builtin_count(); i++) {
        if (i)
            strncat(names, ", ", sizeof names - strlen(names) - 1);
        strncat(names, fr_builtin_at(i)->name, sizeof names - strlen(names) - 1);
    }
    const char *near = spec ? fr_spell_nearest(spec, builtin_name_at, NULL, fr_builtin_count())
                            : NULL;
    if (near)
        fr_error_set(err, FR_ERR_USAGE,
                     "-v %.200s: no such built-in vehicle or file (did you mean '%s'?)", spec,
                     near);
    else
        fr_error_set(err, FR_ERR_USAGE,
                     "-v %.200s: no such built-in vehicle or file (built-ins: %s)",
                     spec ? spec : "", names);
    return NULL;
}
