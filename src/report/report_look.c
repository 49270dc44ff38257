/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The size a report draws its figures at: the size the page shows them at (the column of
 * the report, the chart area of a slide), at twice the resolution for HiDPI screens and
 * print, with the text set for that size as a paper figure's is (fr_chart_display). */
#include <math.h>

#include "report_private.h"
#include "flatride/figures.h"
#include "flatride/pipeline.h"

/* The report's column: 52rem less 1.5rem padding each side at 16 px (style-report); on A4
 * with 15 mm margins (its print rules) it is 180 mm wide. */
static const fr_chart_display report_column = {
    .width_lpx = 784, .screen_zoom = 1, .print_width_in = 180 / 25.4};
/* A slide's chart (style-slides): 1280 px less 0.5 in margins, the 2.55 in column of bullets
 * and its 0.25 in gap; a 1280 x 720 slide fills a 1920 x 1080 screen at 1.5, where chart text
 * should be at least 18 px; printed, a slide is its own page (13.333 in), px for px. */
static const fr_chart_display slide_chart = {
    .width_lpx = 912, .screen_zoom = 1920.0 / 1280.0, .print_width_in = 912 / 96.0,
    .min_screen_px = 18};

void rp_figure_look_for(bool slides, bool vector, rp_figure_look *look)
{
    const fr_chart_display *d = slides ? &slide_chart : &report_column;
    *look = (rp_figure_look){
        .width_lpx = (int)d->width_lpx,
        /* pixels for a 2x screen (and 192 dpi on paper); a vector figure has none */
        .scale = vector ? 1 : 2,
        .typeset = {.font_lpx = fr_chart_display_font_lpx(d)},
    };
}

void rp_figure_look_apply(const rp_figure_look *look, const fr_figure_def *def,
                          fr_item_request *req)
{
    if (!look || look->width_lpx <= 0 || def->kind != FR_ITEM_FIGURE || def->width_lpx <= 0)
        return;
    req->width_lpx = look->width_lpx;
    /* the entry's own proportions */
    req->height_lpx = (int)lround((double)look->width_lpx * def->height_lpx / def->width_lpx);
    req->scale = look->scale;
    req->typeset = &look->typeset;
}
