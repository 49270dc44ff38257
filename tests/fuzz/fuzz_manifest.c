/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer target: the golden manifest reader (cJSON plus validation). Any input either
 * fails with one line naming the file, or gives a manifest whose saved text reads back to
 * the same saved text (the stable layout --update relies on).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_private.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > (1u << 20))
        return 0;
    fr_error err;
    fr_error_clear(&err);
    fr_check_manifest *m = fr_check_manifest_parse((const char *)data, size, "fuzz.json", &err);
    if (!m) {
        if (strncmp(err.message, "fuzz.json", 9) != 0 || strchr(err.message, '\n')) {
            fprintf(stderr, "bad message: '%s'\n", err.message);
            abort();
        }
        return 0;
    }
    fr_strbuf a = {0}, b = {0};
    if (fr_check_manifest_format(m, &a) == FR_OK) {
        fr_check_manifest *again = fr_check_manifest_parse(a.data, a.len, "again.json", &err);
        if (!again) {
            fprintf(stderr, "saved manifest does not read back: %s\n%s\n", err.message, a.data);
            abort();
        }
        if (fr_check_manifest_format(again, &b) == FR_OK && strcmp(a.data, b.data) != 0) {
            fprintf(stderr, "manifest layout not stable:\n%s\n----\n%s\n", a.data, b.data);
            abort();
        }
        fr_check_manifest_destroy(again);
    }
    fr_strbuf_free(&a);
    fr_strbuf_free(&b);
    fr_check_manifest_destroy(m);
    return 0;
}
