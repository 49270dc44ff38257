/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer target: the vehicle INI parser and the unit parser behind it. The input is a
 * vehicle file. Whatever it holds, parsing must fail cleanly with one line, or give a vehicle
 * whose model records can be asked for and whose written INI parses again to the same INI
 * (the round trip `flatride vehicle show` promises).
 * Build: cmake -DCMAKE_C_COMPILER=clang -DFLATRIDE_FUZZ=ON; run via tests/fuzz/run_fuzz.sh.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/strbuf.h"
#include "flatride/vehicle.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_message(const fr_error *err)
{
    /* One line, never empty: the CLI prints it as is. */
    if (err->message[0] == '\0' || strchr(err->message, '\n'))
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_parse((const char *)data, size, "fuzz.ini", &err);
    if (!v) {
        check_message(&err);
        return 0;
    }
    fr_quarter_car qc;
    fr_pitch_plane pp;
    fr_full_car fc;
    fr_study study;
    fr_geometry geo;
    fr_error_clear(&err);
    if (fr_vehicle_quarter_car(v, &qc, &err) != FR_OK)
        check_message(&err);
    fr_error_clear(&err);
    if (fr_vehicle_pitch_plane(v, &pp, &err) != FR_OK)
        check_message(&err);
    fr_error_clear(&err);
    if (fr_vehicle_full_car(v, &fc, &err) != FR_OK)
        check_message(&err);
    fr_vehicle_study(v, &study);
    fr_vehicle_geometry(v, &geo);

    fr_strbuf ini = {0};
    fr_error_clear(&err);
    if (fr_vehicle_write_ini(v, &ini, &err) == FR_OK && !ini.failed) {
        fr_error_clear(&err);
        fr_vehicle *again = fr_vehicle_parse(ini.data, ini.len, "fuzz-roundtrip.ini", &err);
        if (!again) {
            fprintf(stderr, "written INI does not parse again: %s\n%s\n", err.message,
                    fr_strbuf_cstr(&ini));
            abort();
        }
        fr_strbuf ini2 = {0};
        if (fr_vehicle_write_ini(again, &ini2, NULL) == FR_OK &&
            strcmp(fr_strbuf_cstr(&ini), fr_strbuf_cstr(&ini2)) != 0) {
            fprintf(stderr, "INI round trip changed:\n%s\n----\n%s\n", fr_strbuf_cstr(&ini),
                    fr_strbuf_cstr(&ini2));
            abort();
        }
        fr_strbuf_free(&ini2);
        fr_vehicle_destroy(again);
    }
    fr_strbuf_free(&ini);
    fr_vehicle_destroy(v);
    return 0;
}
