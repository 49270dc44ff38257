/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One catalogue item for several vehicles: their charts overlaid, or stacked when the figure
 * has no common axes (line art, or axes that differ between the vehicles). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/pipeline.h"
#include "flatride/title.h"
#include "flatride/vehicle.h"

/* The figure's title for the vehicles compared, composed from the first chart's fields with
 * the names in the vehicle's place: "Quarter-car transmissibility: A (zeta = 0.3)" is drawn
 * as "Quarter-car transmissibility: A vs B"; stacked (list_names false), the names are the
 * panels' and the title names none. A chart given only a plain title keeps it as its text.
 * When the charts' own titles differ (each vehicle at its own study conditions: "... at
 * 50 km/h", "... at 107 km/h"), the title keeps what they share and names each vehicle's
 * rest: "Road contact vs unsprung weight at 50 km/h (A), 107 km/h (B)". */
static void compare_title(const fr_chart *const *charts, const char *const *names, size_t n,
                          bool list_names, char *out, size_t out_size)
{
    char own[FR_COMPARE_MAX_VEHICLES][512];
    bool differ = false;
    for (size_t i = 0; i < n && i < FR_COMPARE_MAX_VEHICLES; i++) {
        const fr_title *parts = fr_chart_title_parts(charts[i]);
        fr_title plain = {.text = fr_chart_title(charts[i])};
        fr_title_compose(parts ? parts : &plain, &(fr_title_options){.course_ref = true},
                         own[i], sizeof own[i]);
        if (parts) /* its own vehicle's name is not part of what the charts share */
            fr_title_compose(&(fr_title){.text = parts->text, .ref = parts->ref,
                                         .ref_form = parts->ref_form, .after = parts->after,
                                         .then = parts->then},
                             &(fr_title_options){.course_ref = true}, own[i], sizeof own[i]);
        differ = differ || (i > 0 && strcmp(own[i], own[0]) != 0);
    }
    if (!differ) {
        const fr_title *parts = fr_chart_title_parts(charts[0]);
        fr_title plain = {.text = fr_chart_title(charts[0])};
        fr_title_compose(parts ? parts : &plain,
                         &(fr_title_options){.course_ref = true, .vehicle = list_names,
                                             .vehicles = names, .n_vehicles = n},
                         out, out_size);
        return;
    }
    /* the longest common start, back to a word's end */
    size_t common = strlen(own[0]);
    for (size_t i = 1; i < n; i++) {
        size_t k = 0;
        while (k < common && own[i][k] == own[0][k])
            k++;
        common = k;
    }
    while (common > 0 && own[0][common - 1] != ' ')
        common--;
    size_t len = (size_t)snprintf(out, out_size, "%.*s", (int)common, own[0]);
    for (size_t i = 0; i < n && len < out_size; i++)
        len += (size_t)snprintf(out + len, out_size - len, "%s%s (%s)", i ? ", " : "",
                                own[i] + common, names[i]);
}

/* Drawn into image with r, or (dl_out not NULL) laid out into *dl_out with fs. */
static fr_status produce_compare(fr_renderer *r, const fr_fontset *fs, const fr_item_request *req,
                                 const fr_vehicle *const *vehicles, const char *const *names,
                                 size_t n, fr_image *image, fr_drawlist **dl_out,
                                 fr_dataset **data_out, bool *overlaid,
                                 void (*warn)(void *ctx, const char *line), void *warn_ctx,
                                 fr_error *err)
{
    const fr_figure_def *def = req->def;
    for (size_t i = 0; i < n; i++)
        data_out[i] = NULL;
    if (n == 0 || n > FR_COMPARE_MAX_VEHICLES)
        return fr_error_set(err, FR_ERR_USAGE, "compare 1..%d vehicles, not %zu",
                            FR_COMPARE_MAX_VEHICLES, n);
    bool draw = def->kind == FR_ITEM_FIGURE && (image || dl_out);
    if (draw && !fs)
        return fr_error_set(err, FR_ERR_USAGE, "%s: drawing a figure needs a renderer",
                            def->name);
    double scale = req->scale > 0 ? req->scale : 1.0;
    int width_lpx = req->width_lpx > 0 ? req->width_lpx : def->width_lpx;
    int height_lpx = req->height_lpx > 0 ? req->height_lpx : def->height_lpx;
    fr_chart *charts[FR_COMPARE_MAX_VEHICLES] = {0};
    fr_status st = FR_OK;
    for (size_t i = 0; i < n && st == FR_OK; i++) {
        const fr_vehicle *v = vehicles[i];
        if (req->built) { /* run ahead by fr_item_build, one per vehicle: taken over */
            fr_item_built *b = &req->built[i];
            data_out[i] = b->data;
            charts[i] = b->chart;
            b->data = NULL;
            b->chart = NULL;
            st = b->status;
            if (st != FR_OK)
                *err = b->err;
        } else if (!req->applies_checked && fr_item_applies(def, v, err) != FR_OK) {
            fr_error_prefix(err, "%s: not available for vehicle '%s'", def->name,
                            fr_vehicle_name(v));
            st = err->status;
            break;
        } else {
            data_out[i] = fr_dataset_create(def->name, fr_vehicle_name(v));
            if (!data_out[i]) {
                st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
                break;
            }
            fr_figure_request freq = {.vehicle = v, .width_lpx = width_lpx,
                                      .height_lpx = height_lpx, .scale = scale,
                                      .review = req->review};
            st = def->build(&freq, &charts[i], data_out[i], err);
            if (st == FR_OK && fr_dataset_error(data_out[i])->status != FR_OK)
                st = fr_error_set(err, fr_dataset_error(data_out[i])->status, "%s",
                                  fr_dataset_error(data_out[i])->message);
        }
        if (st == FR_OK && draw && !charts[i])
            st = fr_error_set(err, FR_ERR_NUMERIC, "%s: produced no chart", def->name);
        if (st != FR_OK)
            fr_error_prefix(err, "%s (%s)", def->name, names[i]);
    }
    fr_chart *c = NULL;
    fr_drawlist *dl = NULL;
    if (st == FR_OK && draw) {
        bool overlay = fr_chart_can_overlay((const fr_chart *const *)charts, n);
        if (overlaid)
            *overlaid = overlay;
        char title[1024];
        compare_title((const fr_chart *const *)charts, names, n, overlay, title, sizeof title);
        if (overlay) {
            c = fr_chart_overlay((const fr_chart *const *)charts, names, n, title, err);
        } else {
            /* each vehicle's panels at 60% of the figure's height after the first */
            long h = height_lpx + (long)(n - 1) * height_lpx * 3 / 5;
            long h_max = (long)(FR_IMAGE_MAX_SIDE_PX / scale); /* the image's limit */
            if (h > h_max)
                h = h_max;
            c = fr_chart_stack((const fr_chart *const *)charts, names, n, width_lpx, (int)h,
                               title, err);
        }
        if (!c)
            st = err->status;
        fr_chart_set_typeset(c, req->typeset);
        if (st == FR_OK && warn)
            for (size_t i = 0; i < n; i++)
                for (size_t w = 0; w < fr_chart_warning_count(charts[i]); w++)
                    warn(warn_ctx, fr_chart_warning_at(charts[i], w));
        if (st == FR_OK)
            st = fr_chart_emit(c, fs, &dl, err);
        if (st == FR_OK && req->on_drawlist) /* as fr_item_produce: before drawing */
            req->on_drawlist(req->on_drawlist_ctx, dl);
        if (st == FR_OK && dl_out) {
            *dl_out = dl;
            dl = NULL;
        } else if (st == FR_OK) {
            st = fr_renderer_draw(r, dl, image, err);
        }
        if (st != FR_OK)
            fr_error_prefix(err, "%s", def->name);
    }
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    for (size_t i = 0; i < n; i++)
        fr_chart_destroy(charts[i]);
    if (st != FR_OK)
        for (size_t i = 0; i < n; i++) {
            fr_dataset_destroy(data_out[i]);
            data_out[i] = NULL;
        }
    return st;
}

fr_status fr_item_produce_compare(fr_renderer *r, const fr_item_request *req,
                                  const fr_vehicle *const *vehicles, const char *const *names,
                                  size_t n, fr_image *image, fr_dataset **data_out,
                                  bool *overlaid, void (*warn)(void *ctx, const char *line),
                                  void *warn_ctx, fr_error *err)
{
    return produce_compare(r, r ? fr_renderer_fontset(r) : NULL, req, vehicles, names, n, image,
                           NULL, data_out, overlaid, warn, warn_ctx, err);
}

fr_status fr_item_layout_compare(const fr_fontset *fs, const fr_item_request *req,
                                 const fr_vehicle *const *vehicles, const char *const *names,
                                 size_t n, fr_drawlist **dl_out, fr_dataset **data_out,
                                 bool *overlaid, void (*warn)(void *ctx, const char *line),
                                 void *warn_ctx, fr_error *err)
{
    if (dl_out)
        *dl_out = NULL;
    return produce_compare(NULL, fs, req, vehicles, names, n, NULL, dl_out, data_out, overlaid,
                           warn, warn_ctx, err);
}
