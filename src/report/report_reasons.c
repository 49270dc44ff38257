/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Why an item is left out, in the words of a review's reader: the model says "vehicle 'pickup'
 * has no body.pitch_inertia (needed for the pitch plane)", naming the key for the one who
 * writes the file; a review says "the vehicle file gives no pitch moment of inertia about the
 * c.g.", naming the quantity by the key table's meaning. The purpose is left off so that the
 * items one missing value leaves out share one line of the list.
 */
#include <stdio.h>
#include <string.h>

#include "flatride/vehicle.h"
#include "report_private.h"

/* The key table's meaning of "section.name" (or a bare name), up to its first bracket: "pitch
 * moment of inertia about the c.g.", "unsprung mass". NULL for an unknown key. */
static const char *meaning_of(const char *key, size_t key_len, char *buf, size_t n)
{
    const char *dot = memchr(key, '.', key_len);
    const char *name = dot ? dot + 1 : key;
    size_t name_len = key_len - (size_t)(name - key);
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        if (strlen(k->name) != name_len || strncmp(k->name, name, name_len) != 0)
            continue;
        if (dot && (strlen(k->section) != (size_t)(dot - key) ||
                    strncmp(k->section, key, (size_t)(dot - key)) != 0))
            continue;
        if (!k->meaning || !k->meaning[0])
            return NULL;
        const char *bracket = strstr(k->meaning, " (");
        size_t len = bracket ? (size_t)(bracket - k->meaning) : strlen(k->meaning);
        snprintf(buf, n, "%.*s", (int)len, k->meaning);
        return buf;
    }
    return NULL;
}

void rp_reader_reason(const fr_vehicle *v, const char *message, char *out, size_t n)
{
    char prefix[160];
    snprintf(prefix, sizeof prefix, "vehicle '%s' has no ", fr_vehicle_name(v));
    size_t pl = strlen(prefix);
    if (strncmp(message, prefix, pl) == 0) {
        const char *key = message + pl;
        size_t key_len = strcspn(key, " ");
        char meaning[160];
        if (meaning_of(key, key_len, meaning, sizeof meaning)) {
            snprintf(out, n, "the vehicle file gives no %s", meaning);
            return;
        }
    }
    snprintf(out, n, "%s", message);
}
