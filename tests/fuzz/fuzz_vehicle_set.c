/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer target: `--set key=value` (fr_vehicle_set on a built-in vehicle) and the
 * quantity parser (fr_quantity_parse for every unit kind). The input is one assignment,
 * or several separated by newlines, applied in order. A failed --set must leave the vehicle
 * unchanged (its written INI is the same as before) and give one line starting "--set: ".
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/strbuf.h"
#include "flatride/units.h"
#include "flatride/vehicle.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char *ini_of(const fr_vehicle *v)
{
    fr_strbuf sb = {0};
    if (fr_vehicle_write_ini(v, &sb, NULL) != FR_OK) {
        fr_strbuf_free(&sb);
        return NULL;
    }
    return fr_strbuf_take(&sb);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 4096)
        return 0;
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';

    /* The quantity parser on the whole input, for every kind. */
    for (int k = 0; k < FR_KIND_COUNT_; k++) {
        double si = 0;
        const fr_unit *unit = NULL;
        fr_error err;
        fr_error_clear(&err);
        if (fr_quantity_parse(text, (fr_unit_kind)k, &si, &unit, &err) != FR_OK &&
            (err.message[0] == '\0' || strchr(err.message, '\n')))
            abort();
    }

    /* The first byte picks the built-in vehicle; the rest are assignments, one a line. */
    size_t n_builtin = fr_builtin_count();
    if (n_builtin == 0 || size == 0) {
        free(text);
        return 0;
    }
    const fr_builtin *b = fr_builtin_at((unsigned char)text[0] % n_builtin);
    fr_vehicle *v = fr_vehicle_load_builtin(b->name, NULL);
    if (!v)
        abort(); /* built-ins always load */
    char *save = NULL;
    for (char *line = strtok_r(text + 1, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        char *before = ini_of(v);
        fr_error err;
        fr_error_clear(&err);
        if (fr_vehicle_set(v, line, &err) != FR_OK) {
            if (strncmp(err.message, "--set: ", 7) != 0 || strchr(err.message, '\n')) {
                fprintf(stderr, "bad --set message: '%s'\n", err.message);
                abort();
            }
            char *after = ini_of(v);
            if (before && after && strcmp(before, after) != 0) {
                fprintf(stderr, "failed --set '%s' changed the vehicle\n", line);
                abort();
            }
            free(after);
        }
        free(before);
    }
    fr_quarter_car qc;
    fr_pitch_plane pp;
    fr_vehicle_quarter_car(v, &qc, NULL);
    fr_vehicle_pitch_plane(v, &pp, NULL);
    fr_vehicle_destroy(v);
    free(text);
    return 0;
}
