/* SPDX-License-Identifier: GPL-3.0-or-later */
/* progress.h - progress of long work (sweep points, batch lines) on stderr: shown when stderr
 * is a terminal (one line redrawn in place), never in pipes or CI logs unless asked with
 * --progress (then a line at each tenth); never under --quiet. And --jobs N. */
#ifndef FLATRIDE_CLI_PROGRESS_H
#define FLATRIDE_CLI_PROGRESS_H

#include <stdbool.h>
#include <stddef.h>

#include "args.h"

typedef struct fr_cli_progress {
    bool on;          /* shown at all */
    bool in_place;    /* a terminal: "\r" redraws the line */
    const char *what; /* "sweep", "batch" */
    const char *unit; /* "points", "lines" */
    int last_tenth;   /* the last tenth printed when not in place */
    bool drawn;       /* something is on the line */
} fr_cli_progress;

/* From --progress and --quiet of args (either may be absent from its table). */
void fr_cli_progress_init(fr_cli_progress *p, const fr_args *args, const char *what,
                          const char *unit);
void fr_cli_progress_update(void *progress, size_t done, size_t total);
/* Ends the line (nothing when nothing was drawn). */
void fr_cli_progress_end(fr_cli_progress *p);

/* --jobs N (1..8); default the online processors, at most 8. */
fr_status fr_cli_jobs(const fr_args *args, size_t *n_jobs, fr_error *err);

#endif
