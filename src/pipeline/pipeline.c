/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/pipeline.h"

#include "flatride/chart.h"
#include "flatride/clock.h"
#include "flatride/dataset.h"
#include "flatride/vehicle.h"

fr_status fr_item_applies(const fr_figure_def *def, const fr_vehicle *vehicle, fr_error *err)
{
    return def->applies ? def->applies(vehicle, err) : FR_OK;
}

/* The figure request of req: the logical size and the scale go to the figure as they are;
 * its chart alone makes pixels of them (scale 2, HiDPI, doubles the image and everything in
 * it). */
static fr_figure_request figure_request(const fr_item_request *req)
{
    const fr_figure_def *def = req->def;
    fr_figure_request freq = {
        .vehicle = req->vehicle,
        .width_lpx = req->width_lpx > 0 ? req->width_lpx : def->width_lpx,
        .height_lpx = req->height_lpx > 0 ? req->height_lpx : def->height_lpx,
        .scale = req->scale > 0 ? req->scale : 1.0,
        .review = req->review,
    };
    return freq;
}

void fr_item_build(const fr_item_request *req, fr_item_built *out)
{
    const fr_figure_def *def = req->def;
    *out = (fr_item_built){0};
    fr_error *err = &out->err;
    if (!req->applies_checked && fr_item_applies(def, req->vehicle, err) != FR_OK) {
        fr_error_prefix(err, "%s: not available for vehicle '%s'", def->name,
                        fr_vehicle_name(req->vehicle));
        out->status = err->status;
        out->not_applicable = true;
        return;
    }
    fr_dataset *data = fr_dataset_create(def->name, fr_vehicle_name(req->vehicle));
    if (!data) {
        out->status = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return;
    }
    if (req->scalars_only)
        fr_dataset_set_scalars_only(data);
    fr_figure_request freq = figure_request(req);
    fr_chart *chart = NULL;
    double t0 = fr_clock_ms();
    fr_status st = def->build(&freq, &chart, data, err);
    if (st == FR_OK && fr_dataset_error(data)->status != FR_OK)
        st = fr_error_set(err, fr_dataset_error(data)->status, "%s",
                          fr_dataset_error(data)->message);
    out->compute_ms = fr_clock_ms() - t0;
    out->status = st;
    if (st != FR_OK) {
        fr_chart_destroy(chart);
        fr_dataset_destroy(data);
        return;
    }
    fr_chart_set_typeset(chart, req->typeset);
    out->chart = chart;
    out->data = data;
}

void fr_item_built_release(fr_item_built *out)
{
    fr_chart_destroy(out->chart);
    fr_dataset_destroy(out->data);
    out->chart = NULL;
    out->data = NULL;
}

/* Draws with r into image, or (dl_out non-NULL) hands the display list laid out with fs over
 * to the caller instead. */
static fr_status produce(fr_renderer *r, const fr_fontset *fs, const fr_item_request *req,
                         fr_image *image, fr_drawlist **dl_out, fr_dataset **data_out,
                         void (*warn)(void *ctx, const char *line), void *warn_ctx,
                         fr_item_timing *timing, fr_error *err)
{
    const fr_figure_def *def = req->def;
    *data_out = NULL;
    if (dl_out)
        *dl_out = NULL;
    fr_item_timing t = {0};
    fr_item_built local, *built = req->built;
    /* The checks in this order: applies, renderer, size, then the build's own errors. */
    if (built && built->not_applicable) {
        fr_status st = fr_error_set(err, built->status, "%s", built->err.message);
        fr_item_built_release(built);
        return st;
    }
    if (!built && !req->applies_checked && fr_item_applies(def, req->vehicle, err) != FR_OK) {
        fr_error_prefix(err, "%s: not available for vehicle '%s'", def->name,
                        fr_vehicle_name(req->vehicle));
        return err->status;
    }
    /* A figure without an image is a data export: built, not drawn. */
    bool draw = def->kind == FR_ITEM_FIGURE && (image || dl_out);
    fr_figure_request freq = figure_request(req);
    fr_status st = FR_OK;
    if (draw && !fs) {
        st = fr_error_set(err, FR_ERR_USAGE, "%s: drawing a figure needs a renderer", def->name);
    } else if (draw && image &&
               fr_chart_image_size(freq.width_lpx, freq.height_lpx, freq.scale, NULL, NULL,
                                   err) != FR_OK) {
        /* refused before the models run, in the chart's own terms */
        fr_error_prefix(err, "%s", def->name);
        st = err->status;
    }
    if (st != FR_OK) {
        if (built)
            fr_item_built_release(built);
        return st;
    }
    if (!built) {
        fr_item_build(req, &local);
        built = &local;
    }
    st = built->status;
    if (st != FR_OK) {
        fr_error_set(err, st, "%s", built->err.message);
        if (!built->not_applicable)
            fr_error_prefix(err, "%s", def->name);
        fr_item_built_release(built);
        return st;
    }
    fr_chart *chart = built->chart;
    fr_dataset *data = built->data;
    built->chart = NULL;
    built->data = NULL;
    t.compute_ms = built->compute_ms;
    fr_drawlist *dl = NULL;
    double t1 = fr_clock_ms();
    if (draw) {
        if (!chart) {
            st = fr_error_set(err, FR_ERR_NUMERIC, "%s: produced no chart", def->name);
        } else {
            if (warn)
                for (size_t i = 0; i < fr_chart_warning_count(chart); i++)
                    warn(warn_ctx, fr_chart_warning_at(chart, i));
            st = fr_chart_emit(chart, fs, &dl, err);
            double t2 = fr_clock_ms();
            t.layout_ms = t2 - t1;
            if (st == FR_OK && req->on_drawlist)
                req->on_drawlist(req->on_drawlist_ctx, dl);
            if (st == FR_OK && dl_out) {
                *dl_out = dl;
                dl = NULL;
            } else if (st == FR_OK) {
                st = fr_renderer_draw(r, dl, image, err);
            }
            t.render_ms = fr_clock_ms() - t2;
        }
    }
    fr_drawlist_destroy(dl);
    fr_chart_destroy(chart);
    if (st != FR_OK) {
        fr_error_prefix(err, "%s", def->name);
        fr_dataset_destroy(data);
        if (dl_out) {
            fr_drawlist_destroy(*dl_out);
            *dl_out = NULL;
        }
        return st;
    }
    if (timing)
        *timing = t;
    *data_out = data;
    return FR_OK;
}

fr_status fr_item_produce(fr_renderer *r, const fr_item_request *req, fr_image *image,
                          fr_dataset **data_out,
                          void (*warn)(void *ctx, const char *line), void *warn_ctx,
                          fr_item_timing *timing, fr_error *err)
{
    const fr_fontset *fs = r ? fr_renderer_fontset(r) : NULL;
    return produce(r, fs, req, image, NULL, data_out, warn, warn_ctx, timing, err);
}

fr_status fr_item_layout(const fr_fontset *fs, const fr_item_request *req, fr_drawlist **dl_out,
                         fr_dataset **data_out,
                         void (*warn)(void *ctx, const char *line), void *warn_ctx,
                         fr_item_timing *timing, fr_error *err)
{
    return produce(NULL, fs, req, NULL, dl_out, data_out, warn, warn_ctx, timing, err);
}
