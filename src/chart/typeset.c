/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A chart set for print: text size given in physical terms, titles left to the caption,
 * legends placed as asked (fr_chart_set_typeset). */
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
