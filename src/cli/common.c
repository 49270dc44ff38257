/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "flatride/strbuf.h"
#include "flatride/vehicle.h"

int fr_cli_fail(const fr_error *err)
{
    fprintf(stderr, "flatride: %s\n", err->message[0] ? err->message : fr_status_text(err->status));
    return err->status == FR_ERR_USAGE ? FR_EXIT_USAGE : FR_EXIT_FAILURE;
}

static int is_regular_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

fr_vehicle *fr_cli_vehicle(const char *spec, const char *fallback, const char *const *sets,
                           int n_sets, fr_error *err)
{
    const char *name = spec ? spec : (fallback ? fallback : "course");
    fr_vehicle *v = NULL;
    /* A path-looking word or an existing file is a vehicle file; otherwise a built-in. */
    if (strchr(name, '/') || strstr(name, ".ini") || is_regular_file(name)) {
        v = fr_vehicle_load_file(name, err);
    } else if (fr_builtin_find(name)) {
        v = fr_vehicle_load_builtin(name, err);
    } else {
        char names[512] = "";
        for (size_t i = 0; i < fr_builtin_count(); i++) {
            if (i)
                strncat(names, ", ", sizeof names - strlen(names) - 1);
            strncat(names, fr_builtin_at(i)->name, sizeof names - strlen(names) - 1);
        }
        fr_error_set(err, FR_ERR_USAGE,
                     "-v %s: no such built-in vehicle or file (built-ins: %s)", name, names);
        return NULL;
    }
    if (!v)
        return NULL;
    for (int i = 0; i < n_sets; i++) {
        if (fr_vehicle_set(v, sets[i], err) != FR_OK) {
            fr_vehicle_destroy(v);
            return NULL;
        }
    }
    /* values outside the plausible range load and compute, with a warning each */
    fr_strbuf warn = {0};
    if (fr_vehicle_warnings(v, &warn) > 0)
        for (const char *p = fr_strbuf_cstr(&warn); *p;) {
            const char *nl = strchr(p, '\n');
            fprintf(stderr, "flatride: %.*s\n", (int)(nl - p), p);
            p = nl + 1;
        }
    fr_strbuf_free(&warn);
    return v;
}
