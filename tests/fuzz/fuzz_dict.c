/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Prints the libFuzzer dictionary of the fuzz targets on stdout, from the program's own tables:
 * every vehicle key (bare, with its section, its alias), every unit spelling, every catalogue
 * item, built-in vehicle and unit system, the choices of choice keys, and the tokens of the
 * grammars the targets read (sweep ranges, check-list and batch lines, shard outputs).
 * Built with the fuzz targets, so the dictionary is always that of the code being fuzzed.
 */
#include <stdio.h>
#include <string.h>

#include "flatride/figures.h"
#include "flatride/units.h"
#include "flatride/vehicle.h"

/* One entry, escaped as libFuzzer reads it: printable ASCII as is, '"' and '\\' and every
 * other byte as \xHH. Empty words are left out. */
static void entry(const char *kind, size_t *n, const char *word, size_t len)
{
    if (len == 0)
        return;
    printf("%s_%zu=\"", kind, (*n)++);
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)word[i];
        if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\')
            putchar(c);
        else
            printf("\\x%02x", c);
    }
    puts("\"");
}

static void word(const char *kind, size_t *n, const char *w)
{
    if (w)
        entry(kind, n, w, strlen(w));
}

/* Each of the '|'-separated words of list. */
static void words(const char *kind, size_t *n, const char *list)
{
    for (const char *p = list; p && *p;) {
        const char *bar = strchr(p, '|');
        size_t len = bar ? (size_t)(bar - p) : strlen(p);
        entry(kind, n, p, len);
        p = bar ? bar + 1 : p + len;
    }
}

int main(void)
{
    size_t n = 0;
    char buf[256];
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        word("key", &n, k->name);
        snprintf(buf, sizeof buf, "%s.%s", k->section, k->name);
        word("key", &n, buf);
        snprintf(buf, sizeof buf, "[%s]", k->section);
        word("section", &n, buf);
        word("key", &n, k->alias);
        if (k->type == FR_KEY_CHOICE)
            words("choice", &n, k->choices);
    }
    for (size_t i = 0; i < fr_unit_count(); i++) {
        word("unit", &n, fr_unit_at(i)->name);
        words("unit", &n, fr_unit_at(i)->aliases);
    }
    for (size_t i = 0; i < fr_catalogue_count(); i++)
        word("item", &n, fr_catalogue_at(i)->name);
    for (size_t i = 0; i < fr_builtin_count(); i++)
        word("vehicle", &n, fr_builtin_at(i)->name);
    word("system", &n, fr_unit_system_name(FR_UNITS_SI));
    word("system", &n, fr_unit_system_name(FR_UNITS_IMPERIAL));
    /* sweep axes: KEY=FROM..TO[unit][:N|/STEP] or KEY=A,B,C[unit] */
    words("sweep", &n, "=|..|:|/|,|:21|e-3|1e308");
    /* check-list and batch lines */
    words("line", &n, "figure |data |-v |--vehicle |--set |--width |--height |--scale |"
                      "-o |--output |--format |--units |# |\"|'|\r\n|\xef\xbb\xbf");
    /* shard outputs: the CSV header and the JSON lines (fuzz_sweep_merge separates shards
     * with a line "%%") */
    words("shard", &n, "point,|,note|{\"sweep\": |\"n_points\": |\"points\": [|"
                       "{\"point\": |\"x\": [|\"metrics\": [|\"note\": |null|]}|},|\n%%\n");
    return 0;
}
