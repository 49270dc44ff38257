/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "progress.h"

#include <stdio.h>
#include <unistd.h>

enum { MAX_JOBS = 8 };

void fr_cli_progress_init(fr_cli_progress *p, const fr_args *args, const char *what,
                          const char *unit)
{
    bool tty = isatty(STDERR_FILENO);
    *p = (fr_cli_progress){.what = what, .unit = unit, .last_tenth = -1};
    p->on = !fr_args_has(args, "quiet") && (tty || fr_args_has(args, "progress"));
    p->in_place = tty;
}

void fr_cli_progress_update(void *progress, size_t done, size_t total)
{
    fr_cli_progress *p = progress;
    if (!p->on)
        return;
    /* Nothing to do is done: a selection with no item still says it finished. */
    int percent = total ? (int)(done * 100 / total) : 100;
    int tenth = total ? (int)(done * 10 / total) : 10;
    if (p->in_place) {
        fprintf(stderr, "\r%s: %zu/%zu %s (%d%%)", p->what, done, total, p->unit, percent);
        p->drawn = true;
    } else if (tenth != p->last_tenth) {
        fprintf(stderr, "%s: %zu/%zu %s (%d%%)\n", p->what, done, total, p->unit, percent);
        p->last_tenth = tenth;
    }
    fflush(stderr);
}

void fr_cli_progress_end(fr_cli_progress *p)
{
    if (p->on && p->in_place && p->drawn)
        fputc('\n', stderr);
    p->drawn = false;
}

fr_status fr_cli_jobs(const fr_args *args, size_t *n_jobs, fr_error *err)
{
    const char *v = fr_args_value(args, "jobs");
    if (v) {
        long n;
        if (fr_args_int("jobs", v, 1, MAX_JOBS, &n, err) != FR_OK)
            return err->status;
        *n_jobs = (size_t)n;
        return FR_OK;
    }
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    *n_jobs = cores < 1 ? 1 : cores > MAX_JOBS ? MAX_JOBS : (size_t)cores;
    return FR_OK;
}
