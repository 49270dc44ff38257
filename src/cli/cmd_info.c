/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride --version / list / vehicle: what the program knows, printed on stdout. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "flatride/render.h"
#include "flatride/units.h"
#include "flatride/vector.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"

int fr_cmd_version(int argc, char **argv)
{
    fr_error err = {0};
    if (fr_cli_wants_help(argc, argv)) {
        puts("usage: flatride --version\nThe version and the renderer fingerprint (Mesa, "
             "FreeType, font hashes) and\nof the SVG/PDF writer (cairo).");
        return FR_EXIT_OK;
    }
    if (argc != 0) {
        fr_error_set(&err, FR_ERR_USAGE, "--version takes no arguments");
        return fr_cli_fail(&err);
    }
    printf("flatride %s\n", FLATRIDE_VERSION);
    /* The fingerprint names everything that changes output bytes, so it needs the renderer. */
    fr_renderer *r = fr_renderer_create(NULL, &err);
    if (!r)
        return fr_cli_fail(&err);
    printf("renderer: %s\n", fr_renderer_fingerprint(r));
    fr_renderer_destroy(r);
    char vector[64];
    fr_vector_fingerprint(vector, sizeof vector);
    printf("vector: %s (SVG, PDF)\n", vector);
    return FR_EXIT_OK;
}

int fr_cmd_list(int argc, char **argv)
{
    if (fr_cli_wants_help(argc, argv)) {
        puts("usage: flatride list\nEvery figure and table (with its default vehicle) and "
             "every built-in vehicle.");
        return FR_EXIT_OK;
    }
    if (argc != 0) {
        fr_error err = {0};
        fr_error_set(&err, FR_ERR_USAGE, "list takes no arguments");
        return fr_cli_fail(&err);
    }
    static const struct {
        fr_item_kind kind;
        const char *heading;
    } groups[] = {{FR_ITEM_FIGURE, "figures"}, {FR_ITEM_TABLE, "tables"}};
    for (size_t g = 0; g < 2; g++) {
        printf("%s%s:\n", g ? "\n" : "", groups[g].heading);
        for (size_t i = 0; i < fr_catalogue_count(); i++) {
            const fr_figure_def *d = fr_catalogue_at(i);
            char summary[512];
            fr_figure_summary(d, true, summary, sizeof summary);
            if (d->kind == groups[g].kind)
                printf("  %-18s %s%s (default vehicle: %s)\n", d->name, summary,
                       d->list_note ? d->list_note : "",
                       d->default_vehicle ? d->default_vehicle : "course");
        }
    }
    printf("\nvehicles:\n");
    for (size_t i = 0; i < fr_builtin_count(); i++)
        printf("  %-18s %s\n", fr_builtin_at(i)->name, fr_builtin_at(i)->summary);
    return FR_EXIT_OK;
}

static const char *key_type_text(const fr_vehicle_key_info *k, char *buf, size_t n)
{
    switch (k->type) {
    case FR_KEY_NUMBER:
        snprintf(buf, n, "%s", fr_unit_kind_name(k->kind));
        break;
    case FR_KEY_LIST:
        snprintf(buf, n, "list of %s", fr_unit_kind_name(k->kind));
        break;
    case FR_KEY_TEXT:
        snprintf(buf, n, "text");
        break;
    case FR_KEY_CHOICE:
        snprintf(buf, n, "%s", k->choices ? k->choices : "choice");
        break;
    case FR_KEY_INTEGER:
        snprintf(buf, n, "integer");
        break;
    }
    return buf;
}

int fr_cmd_vehicle(int argc, char **argv)
{
    fr_error err = {0};
    if (fr_cli_wants_help(argc, argv)) {
        puts("usage: flatride vehicle list | show NAME | keys\n"
             "  list       the built-in vehicles\n"
             "  show NAME  a vehicle as an editable INI file\n"
             "  keys       every key: unit kind, default, meaning");
        return FR_EXIT_OK;
    }
    const char *sub = argc > 0 ? argv[0] : "";
    if (!strcmp(sub, "list") && argc == 1) {
        for (size_t i = 0; i < fr_builtin_count(); i++)
            printf("%-12s %s\n", fr_builtin_at(i)->name, fr_builtin_at(i)->summary);
        return FR_EXIT_OK;
    }
    if (!strcmp(sub, "show") && argc == 2) {
        const fr_builtin *b = fr_builtin_find(argv[1]);
        if (!b) {
            fr_error_set(&err, FR_ERR_USAGE, "vehicle show: no built-in vehicle '%s' (see flatride vehicle list)", argv[1]);
            return fr_cli_fail(&err);
        }
        fputs(b->text, stdout);
        return FR_EXIT_OK;
    }
    if (!strcmp(sub, "keys") && argc == 1) {
        const char *section = "";
        for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
            const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
            if (strcmp(section, k->section) != 0) {
                printf("%s[%s]\n", i ? "\n" : "", k->section);
                section = k->section;
            }
            char type[96];
            char range[128] = "";
            if (isfinite(k->range.hard_min) || isfinite(k->range.hard_max)) {
                const char *su = fr_unit_kind_si(k->kind);
                snprintf(range, sizeof range,
                         "; plausible %g to %g%s%s (warning outside), accepted %g to %g%s%s",
                         k->range.soft_min, k->range.soft_max, su[0] ? " " : "", su,
                         k->range.hard_min, k->range.hard_max, su[0] ? " " : "", su);
            }
            printf("  %-24s %-22s default %-12s %s%s%s%s\n", k->name,
                   key_type_text(k, type, sizeof type),
                   k->default_text && *k->default_text ? k->default_text : "-", k->meaning,
                   k->alias ? "; also " : "", k->alias ? k->alias : "", range);
        }
        return FR_EXIT_OK;
    }
    fr_error_set(&err, FR_ERR_USAGE, "usage: flatride vehicle list | show NAME | keys");
    return fr_cli_fail(&err);
}
