/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A chart set for print: text size given in physical terms, titles left to the caption,
 * legends placed as asked (fr_chart_set_typeset). */
#include <math.h>
#include <stdlib.h>

#include "chart_internal.h"

void fr_chart_set_typeset(fr_chart *chart, const fr_chart_typeset *ts)
{
    if (!chart || !ts)
        return;
    chart->cfg.typeset = *ts;
    if (ts->no_title) {
        free((char *)chart->cfg.title);
        chart->cfg.title = NULL;
        if (chart->n_panels == 1) {
            free((char *)chart->panels[0]->spec.title);
            chart->panels[0]->spec.title = NULL;
        }
    }
    if (ts->legend == FR_LEGEND_MODE_NONE)
        for (size_t i = 0; i < chart->n_panels; i++)
            chart->panels[i]->spec.legend = FR_LEGEND_NONE;
}

double fr_chart_default_font_pt(double width_in)
{
    const double column_in = 3.5, column_pt = 8, wide_in = 6.4, wide_pt = 10;
    if (width_in <= column_in)
        return column_pt;
    if (width_in >= wide_in)
        return wide_pt;
    return column_pt + (width_in - column_in) * (wide_pt - column_pt) / (wide_in - column_in);
}

float fr_chart_display_font_lpx(const fr_chart_display *d)
{
    const double print_min_pt = 10; /* matplotlib's default text on paper */
    double width_in = d->width_lpx / FR_CHART_LPX_PER_IN;
    double lpx = fr_chart_default_font_pt(width_in) * FR_CHART_LPX_PER_IN / FR_CHART_PT_PER_IN;
    double zoom = d->screen_zoom > 0 ? d->screen_zoom : 1;
    double screen_min = d->min_screen_px > 0 ? d->min_screen_px : FR_CHART_READ_MIN_PX;
    lpx = fmax(lpx, screen_min / zoom);
    if (d->print_width_in > 0) {
        /* on paper the figure's width_lpx become print_width_in */
        double lpx_per_in = d->width_lpx / d->print_width_in;
        lpx = fmax(lpx, print_min_pt / FR_CHART_PT_PER_IN * lpx_per_in);
    }
    /* a tenth of a px finer than that changes nothing a reader sees; rounded up so that
     * the sizes are the same on every machine */
    return (float)(ceil(lpx * 10 - 1e-9) / 10);
}
