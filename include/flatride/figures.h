/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/figures.h - the catalogue: every figure and table flatride can produce.
 *
 * An entry turns a vehicle into a chart description (flatride/chart.h) and its data export
 * (flatride/dataset.h). Entries are const data; each area of src/figures/ contributes an
 * array through a function listed in src/figures/catalogue.c.
 */
#ifndef FLATRIDE_FIGURES_H
#define FLATRIDE_FIGURES_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/status.h"
#include "flatride/title.h"

typedef struct fr_vehicle fr_vehicle; /* flatride/vehicle.h */
typedef struct fr_chart fr_chart;     /* flatride/chart.h */
typedef struct fr_dataset fr_dataset; /* flatride/dataset.h */

typedef enum fr_item_kind { FR_ITEM_FIGURE, FR_ITEM_TABLE } fr_item_kind;

typedef struct fr_figure_request {
    const fr_vehicle *vehicle;   /* never NULL */
    int width_lpx, height_lpx;   /* logical size (the entry's standard size by default); the
                                    chart makes the image scale x this */
    double scale;                /* 1 = standard; 2 = HiDPI (sizes and fonts doubled) */
    bool review;                 /* a design review: leave out curves drawn only to show the
                                    course's own (wrong) numbers; the data keeps them */
} fr_figure_request;

/* Where a report shows a catalogue item: the report's plan is derived from these. */
typedef struct fr_report_place {
    const char *section; /* a section id of fr_report_section_ids ("trans"); NULL: "other"
                          * (Further figures) */
    int order;           /* position among the section's items, ascending; ties keep
                          * catalogue order */
} fr_report_place;

typedef struct fr_figure_def {
    const char *name;            /* "gain", "elevation", "frequencies", ... */
    fr_item_kind kind;
    /* One line for `flatride list` and the report's captions: its words and, as a field of
     * its own, the course reference it cites (a review composes it without). */
    fr_title summary;
    const char *list_note;       /* said after the summary only by `flatride list` ("; its
                                  * data holds ..."); NULL = none */
    int width_lpx, height_lpx;   /* standard logical size (figures) */
    const char *default_vehicle; /* built-in vehicle the course uses for this item */
    /* FR_OK when the vehicle has what this item needs; otherwise FR_ERR_INPUT and a one-line
     * reason in err ("needs pitch inertia"). NULL = applies to every vehicle. */
    fr_status (*applies)(const fr_vehicle *vehicle, fr_error *err);
    /* Build the chart (figures; *chart_out left NULL for tables) and fill data (never NULL,
     * created by the caller with the item's and vehicle's names). Caller owns *chart_out. */
    fr_status (*build)(const fr_figure_request *req, fr_chart **chart_out, fr_dataset *data,
                       fr_error *err);
    fr_report_place report;      /* its section of the report */
    bool not_in_report;          /* benchmark and showcase entries: never in a report */
} fr_figure_def;

/* The summary as the reader is shown it: with its course reference or (a review) without. */
size_t fr_figure_summary(const fr_figure_def *def, bool course_ref, char *out, size_t out_size);

size_t fr_catalogue_count(void);
const fr_figure_def *fr_catalogue_at(size_t i);
const fr_figure_def *fr_catalogue_find(const char *name); /* NULL if unknown */
/* The entry whose name is nearest a misspelt one (figures only, or figures and tables), for
 * "did you mean"; NULL when nothing is close (flatride/spell.h). */
const fr_figure_def *fr_catalogue_nearest(const char *name, bool figures_only);

#endif
