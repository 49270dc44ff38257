/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/compare_report.h - a design-review comparison of a base and a candidate vehicle:
 * the inputs that differ, every scalar of every item both vehicles have with both values and
 * the change (absolute, and % where both are positive magnitudes), the verdicts side by side, and the figures with
 * the two vehicles overlaid (or stacked), written as OUTPUT_DIR/index.html and one PNG per
 * figure from the template "compare". An item that cannot be made for the pair (it does not
 * apply, or its model fails for one of them) is left out with its reason, as in a report.
 */
#ifndef FLATRIDE_COMPARE_REPORT_H
#define FLATRIDE_COMPARE_REPORT_H

#include <stdbool.h>

#include "flatride/report.h"
#include "flatride/status.h"

typedef struct fr_vehicle fr_vehicle;

typedef struct fr_compare_report_options {
    const fr_vehicle *base, *candidate; /* required, in one unit system (vehicle.units) */
    const char *base_name, *candidate_name; /* legend and table headings */
    const char *templates_dir;          /* NULL = fr_data_dir()/templates */
    const char *output_dir;             /* NULL = "out/compare" */
    const char *date;                   /* "YYYY-MM-DD"; NULL = SOURCE_DATE_EPOCH or today */
    bool quiet;                         /* no messages on stderr */
    /* NULL, or called on the calling thread with the items (figures and tables) built so far and their total
     * (the caller decides where and whether it shows: flatride's rule is a terminal, or
     * --progress, never --quiet). */
    void (*progress)(void *ctx, size_t done, size_t total);
    void *progress_ctx;
    /* As in fr_report_options: figure files (PNG or SVG), the profile (the base vehicle
     * decides AUTO: course for a built-in), and the sections kept and left out (params is
     * the table of inputs that changed); an unknown section id is FR_ERR_USAGE before
     * anything is written. */
    fr_report_figures figures;
    fr_report_profile profile;
    const char *sections, *skip_sections;
    /* false (the default): like with like, the candidate is evaluated at the base's study
     * conditions (every [study] key: speed, roads, bump, speed lists, model) and the page says
     * so; true: each vehicle at its own, and every figure's caption names both. */
    bool own_conditions;
    /* As in fr_report_options: threads encoding and writing the figures (1..8; 0: two). The
     * bytes written are the same for every number. */
    size_t n_jobs;
} fr_compare_report_options;

fr_status fr_compare_report_build(const fr_compare_report_options *opts, fr_error *err);

#endif
