/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One catalogue item for several vehicles: their charts overlaid, or stacked when the figure
 * has no common axes (line art, or axes that differ between the vehicles). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/pipeline.h"
#include "flatride/vehicle.h"

/* The figure's title without the first vehicle's name, then the vehicles compared:
 * "Quarter-car transmissibility: A (zeta = 0.3)" -> "Quarter-car transmissibility: A vs B". */
static void compare_title(const char *title, const char *vehicle_title,
                          const char *const *names, size_t n, bool list_names, char *out,
                          size_t out_size)
{
    char rest[512];
    const char *at = vehicle_title[0] ? strstr(title, vehicle_title) : NULL;
    size_t vl = strlen(vehicle_title);
    if (at == title && strncmp(title + vl, ": ", 2) == 0)
        snprintf(rest, sizeof rest, "%s", title + vl + 2);     /* "A: what" */
    else if (at && at - title >= 2 && strncmp(at - 2, ": ", 2) == 0)
        snprintf(rest, sizeof rest, "%.*s", (int)(at - title - 2), title); /* "what: A ..." */
    else
        snprintf(rest, sizeof rest, "%s", title);
    size_t used = (size_t)snprintf(out, out_size, "%s", rest);
    for (size_t i = 0; list_names && i < n && used < out_size; i++)
        used += (size_t)snprintf(out + used, out_size - used, "%s%s", i ? " vs " : ": ",
                                 names[i]);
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
        if (!req->applies_checked && fr_item_applies(def, v, err) != FR_OK) {
            fr_error_prefix(err, "%s: not available for vehicle '%s'", def->name,
                            fr_vehicle_name(v));
            st = err->status;
            break;
        }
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
        compare_title(fr_chart_title(charts[0]), fr_vehicle_title(vehicles[0]), names, n,
                      overlay, title, sizeof title);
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
