/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride --version / list / vehicle: what the program knows, printed on stdout. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "flatride/render.h"
#include "flatride/units.h"
#include "flatride/vector.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"

/* version prints on stdout only: --quiet is accepted and changes nothing. */
const fr_option fr_cli_version_options[] = {
    {"quiet", 'q', false, false, "no messages on stderr but errors (version prints none other)",
     FR_IO_NONE},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
const size_t fr_cli_version_n_options =
    sizeof fr_cli_version_options / sizeof fr_cli_version_options[0];

int fr_cmd_version(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    if (fr_args_parse(&a, fr_cli_version_options, fr_cli_version_n_options, argc, argv, &err) !=
        FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        puts("usage: flatride --version\nThe version and the renderer fingerprint (Mesa, "
             "FreeType, font hashes) and\nof the SVG/PDF writer (cairo).");
        fr_args_print_options(stdout, fr_cli_version_options, fr_cli_version_n_options);
        return FR_EXIT_OK;
    }
    if (a.n_positional != 0) {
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

/* list prints nothing on stderr but errors: --quiet is accepted (one command line for every
 * command in a script) and changes nothing. */
const fr_option fr_cli_list_options[] = {
    {"quiet", 'q', false, false, "no messages on stderr but errors (list prints none other)",
     FR_IO_NONE},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
const size_t fr_cli_list_n_options = sizeof fr_cli_list_options / sizeof fr_cli_list_options[0];

int fr_cmd_list(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    if (fr_args_parse(&a, fr_cli_list_options, fr_cli_list_n_options, argc, argv, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        puts("usage: flatride list [--quiet]\nEvery figure and table (with its default vehicle) "
             "and every built-in vehicle.");
        fr_args_print_options(stdout, fr_cli_list_options, fr_cli_list_n_options);
        return FR_EXIT_OK;
    }
    if (a.n_positional != 0) {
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

/* flatride vehicle ... lives in cmd_vehicle.c. */
