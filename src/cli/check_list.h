/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * check_list.h - a user's check list for `flatride check --list FILE`: one `figure` or `data`
 * invocation per line, as in `flatride batch` ("figure gain -v cars/mycar.ini --set
 * damping_ratio=0.25 --width 800 --height 500 -o gain.pdf"), read with the commands' own
 * option table; blank lines and '#' comments are skipped. Vehicle files are
 * paths as written (relative to the current directory, as in batch) and their sha256 is
 * taken, so that a changed input is reported as such.
 */
#ifndef FLATRIDE_CLI_CHECK_LIST_H
#define FLATRIDE_CLI_CHECK_LIST_H

#include "cli.h"
#include "flatride/check.h"

typedef struct fr_cli_check_list {
    fr_check_case *cases;   /* n cases; each owns its vehicle and strings */
    fr_cli_vehicle_set **sets; /* per case: the vehicles of a line with several -v or --units
                                  (owned; the case points into it), else NULL */
    size_t n;
    char **files;              /* every vehicle file the lines read, each once */
    size_t n_files;
} fr_cli_check_list;

/* Parse path into list. Errors are "FILE:LINE: what" (usage errors for bad options, input
 * errors for bad vehicles). On failure list is empty. */
fr_status fr_cli_check_list_load(const char *path, fr_cli_check_list *list, fr_error *err);
void fr_cli_check_list_free(fr_cli_check_list *list);

#endif
