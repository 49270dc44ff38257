/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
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
    return v;
}

fr_status fr_cli_shard(const char *text, unsigned *k, unsigned *n, fr_error *err)
{
    unsigned long kk = 0, nn = 0;
    char tail = 0;
    if (!text || sscanf(text, "%lu/%lu%c", &kk, &nn, &tail) != 2 || text[0] == '-' ||
        !strchr(text, '/') || strchr(text, '/')[1] == '-' || nn == 0 || nn > 1000000 ||
        kk < 1 || kk > nn)
        return fr_error_set(err, FR_ERR_USAGE,
                            "--shard: '%s' is not K/N with 1 <= K <= N <= 1000000", text ? text : "");
    *k = (unsigned)kk;
    *n = (unsigned)nn;
    return FR_OK;
}
