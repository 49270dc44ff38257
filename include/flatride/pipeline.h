/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/pipeline.h - one catalogue item, from vehicle to pixels and data.
 *
 * build (figures.h) -> chart -> layout (chart.h, fonts of the renderer) -> display list ->
 * renderer (render.h) -> RGB image, or the display list for the vector backend (vector.h). The CLI, the report and the checksum tool all produce
 * figures through this one function, with one renderer per process.
 */
#ifndef FLATRIDE_PIPELINE_H
#define FLATRIDE_PIPELINE_H

#include <stdbool.h>

#include "flatride/figures.h"
#include "flatride/image.h"
#include "flatride/render.h"
#include "flatride/status.h"

typedef struct fr_dataset fr_dataset;
typedef struct fr_drawlist fr_drawlist; /* flatride/draw.h */

typedef struct fr_item_request {
    const fr_figure_def *def;     /* the catalogue entry */
    const fr_vehicle *vehicle;    /* the vehicle (never NULL) */
    int width_lpx, height_lpx;    /* logical size; 0 = the entry's standard size */
    double scale;                 /* 0 = 1; the image is scale x the logical size, with fonts
                                     and lines scaled alike (2 = HiDPI) */
    /* NULL, or called once with the figure's display list after layout and before drawing
     * (the checksum tool hashes it); the list is valid only during the call. */
    void (*on_drawlist)(void *ctx, const fr_drawlist *dl);
    void *on_drawlist_ctx;
    /* true: the caller had fr_item_applies return FR_OK for this vehicle, so producing does
     * not ask again (the check builds the models the item needs). */
    bool applies_checked;
    bool review; /* fr_figure_request.review */
    bool scalars_only; /* the caller reads the dataset's scalars only (a sweep's point) */
    /* NULL, or the entry's model part already run for this request by fr_item_build (on
     * any thread): fr_item_produce / fr_item_layout then use and consume it. For the
     * *_compare functions, one per vehicle (req->vehicle ignored there), taken over too. */
    struct fr_item_built *built;
    /* NULL, or how the figure's text is set for print (fr_chart_set_typeset on its chart) */
    const struct fr_chart_typeset *typeset;
} fr_item_request;

typedef struct fr_chart fr_chart; /* flatride/chart.h */

/* The model part of an item (its applies check, dataset and chart description; no renderer,
 * no fonts), run ahead of drawing, possibly on another thread than the one that draws. */
typedef struct fr_item_built {
    fr_chart *chart;     /* owned; NULL for tables or on failure */
    fr_dataset *data;    /* owned; NULL on failure */
    fr_status status;
    fr_error err;        /* when status != FR_OK (not yet prefixed with the entry's name,
                          * unless not_applicable) */
    bool not_applicable; /* the entry does not apply to the vehicle (err says why) */
    double compute_ms;
} fr_item_built;

/* Run req's model part into out (req->built is ignored). Thread-safe: models and chart
 * descriptions touch no shared state. */
void fr_item_build(const fr_item_request *req, fr_item_built *out);
/* Free what out still owns (NULL parts are skipped). */
void fr_item_built_release(fr_item_built *out);


/* Whether the entry applies to the vehicle: FR_OK, or FR_ERR_INPUT (or the status the entry's
 * check gave) with its one-line reason in err, unprefixed. The one caller of a catalogue
 * entry's applies(): a report, check or comparison asks here once per item and vehicle. */
fr_status fr_item_applies(const fr_figure_def *def, const fr_vehicle *vehicle, fr_error *err);

/* Milliseconds per stage of the last fr_item_produce (monotonic clock). */
typedef struct fr_item_timing {
    double compute_ms;  /* the entry's build: models and chart description */
    double layout_ms;   /* fr_chart_emit */
    double render_ms;   /* fr_renderer_draw (GL, readback) */
} fr_item_timing;

/* Produce one item: *data_out always (caller destroys); for figures with a non-NULL image,
 * the picture in image (caller-owned, resized as needed), the chart's warnings passed to warn
 * (may be NULL) one line each. image NULL: data only, nothing is drawn and r may be NULL.
 * Checks that the entry applies to the vehicle first. timing may be NULL. */
fr_status fr_item_produce(fr_renderer *r, const fr_item_request *req, fr_image *image,
                          fr_dataset **data_out,
                          void (*warn)(void *ctx, const char *line), void *warn_ctx,
                          fr_item_timing *timing, fr_error *err);

/* As fr_item_produce, but a figure is laid out into a display list instead of being drawn
 * (for the vector backend, vector.h): *dl_out (caller destroys) for figures, NULL for tables.
 * Text is measured with fs (a renderer's fontset, or one loaded from the same fonts). No GL
 * is needed. On failure *dl_out and *data_out are NULL. render_ms of timing stays 0. */
fr_status fr_item_layout(const fr_fontset *fs, const fr_item_request *req, fr_drawlist **dl_out,
                         fr_dataset **data_out,
                         void (*warn)(void *ctx, const char *line), void *warn_ctx,
                         fr_item_timing *timing, fr_error *err);

enum { FR_COMPARE_MAX_VEHICLES = 8 };

/* One item for n vehicles (1..FR_COMPARE_MAX_VEHICLES; req->vehicle is ignored): each
 * vehicle's data in data_out[i] (n entries; caller destroys), and for a figure with a non-NULL
 * image one picture: the vehicles' charts overlaid (fr_chart_overlay: a colour per vehicle,
 * legend entries named by names[i]) when they share their axes, otherwise stacked as small
 * multiples (fr_chart_stack, taller than one figure). *overlaid (may be NULL) says which.
 * The caller puts the vehicles in one unit system first (vehicle.units), so that the axes
 * agree. */
fr_status fr_item_produce_compare(fr_renderer *r, const fr_item_request *req,
                                  const fr_vehicle *const *vehicles, const char *const *names,
                                  size_t n, fr_image *image, fr_dataset **data_out,
                                  bool *overlaid, void (*warn)(void *ctx, const char *line),
                                  void *warn_ctx, fr_error *err);

/* As fr_item_produce_compare, but a figure is laid out into *dl_out (caller destroys; NULL
 * for tables or dl_out NULL) with fs instead of being drawn, for any backend (output.h). */
fr_status fr_item_layout_compare(const fr_fontset *fs, const fr_item_request *req,
                                 const fr_vehicle *const *vehicles, const char *const *names,
                                 size_t n, fr_drawlist **dl_out, fr_dataset **data_out,
                                 bool *overlaid, void (*warn)(void *ctx, const char *line),
                                 void *warn_ctx, fr_error *err);

#endif
