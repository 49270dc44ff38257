/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fig_common.h"

#include <math.h>

fr_chart *fr_fig_chart(const fr_figure_request *req, const char *title, fr_error *err)
{
    return fr_chart_create(&(fr_chart_config){.width_lpx = req->width_lpx,
                                              .height_lpx = req->height_lpx,
                                              .scale = req->scale,
                                              .title = title},
                           err);
}

fr_status fr_fig_finish_table(fr_dataset *data, fr_error *err)
{
    const fr_error *e = fr_dataset_error(data);
    if (e->status != FR_OK)
        return fr_error_set(err, e->status, "%s", e->message);
    return FR_OK;
}

fr_status fr_fig_finish(fr_chart *c, fr_dataset *data, fr_chart **chart_out, fr_error *err)
{
    fr_status st = fr_chart_status(c, err);
    if (st == FR_OK)
        st = fr_fig_finish_table(data, err);
    if (st != FR_OK) {
        fr_chart_destroy(c);
        return st;
    }
    *chart_out = c;
    return FR_OK;
}

bool fr_fig_compact(const fr_figure_request *req)
{
    /* Text relative to the image, against the standard size, on the logical size (scale 2
     * doubles image and text alike): 1 at 1600x1000, 2 at 400x300. */
    double ratio = fmin(req->width_lpx / 1600.0, req->height_lpx / 1000.0);
    double k = ratio >= 1 ? 1 : fmax(sqrt(ratio), 0.5);
    return k / ratio > 1.1;
}
