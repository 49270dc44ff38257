/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fig_common.h"
#include "flatride/quantity.h"

#include <stdio.h>

#include "flatride/numfmt.h"

fr_chart *fr_fig_chart(const fr_figure_request *req, const char *title, fr_error *err)
{
    return fr_chart_create(&(fr_chart_config){.width_lpx = req->width_lpx,
                                              .height_lpx = req->height_lpx,
                                              .scale = req->scale,
                                              .title = title},
                           err);
}

fr_chart *fr_fig_chart_titled(const fr_figure_request *req, const fr_title *title,
                               fr_error *err)
{
    return fr_chart_create(&(fr_chart_config){.width_lpx = req->width_lpx,
                                              .height_lpx = req->height_lpx,
                                              .scale = req->scale,
                                              .title_parts = title},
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

const char *fr_fig_at_speed(const char *what, size_t k, double speed_m_per_s, char *buf,
                            size_t buf_size)
{
    char v[32];
    /* a data export's description: SI, in the speed quantity's own unit */
    snprintf(buf, buf_size, "%s; speeds entry %zu = %s %s", what, k + 1,
             fr_fmt_sig(speed_m_per_s, 4, v, sizeof v), FR_Q_speed_m_per_s.si_unit);
    return buf;
}
