/* SPDX-License-Identifier: GPL-3.0-or-later */
/* paper.h - a figure's physical size and type as a paper wants them: --size 3.5inx2.5in,
 * --font-size 8pt, --dpi 300, --no-title, --legend outside, and the default size of an SVG
 * or PDF (6.4 in wide, as matplotlib's). One logical pixel is a CSS pixel, 1/96 in, as the
 * SVG and PDF writers take it. */
#ifndef FLATRIDE_CLI_PAPER_H
#define FLATRIDE_CLI_PAPER_H

#include <stdbool.h>

#include "args.h"
#include "flatride/chart.h"
#include "flatride/status.h"
#include "outformat.h"

enum { FR_PAPER_LPX_PER_IN = 96, FR_PAPER_PT_PER_IN = 72, FR_PAPER_DEFAULT_DPI = 300 };

/* "WxH" with a unit on each side or on the last only ("3.5inx2.5in", "9x6cm"); a usage
 * error that names the problem (no height, an unknown unit, a zero or negative side). */
fr_status fr_paper_size_in(const char *text, double *width_in, double *height_in,
                           fr_error *err);

/* The text size (pt) chosen for a figure of that width: 8 pt for one paper column (3.5 in)
 * or less, matplotlib's 10 pt from its default 6.4 in up, linearly between. */
double fr_paper_default_font_pt(double width_in);

/* What a figure command's size and type options make: the logical size (0: the entry's
 * standard), the scale of a PNG, and the typesetting (*typeset_on false: none given, the
 * standard look). std_w_lpx x std_h_lpx is the entry's standard size, whose aspect an SVG or
 * PDF without a size keeps at 6.4 in wide. Usage errors for conflicting or bad values. */
typedef struct fr_paper_look {
    int width_lpx, height_lpx;
    double scale;
    fr_chart_typeset typeset;
    bool typeset_on;
} fr_paper_look;
fr_status fr_paper_look_from_args(const fr_args *args, fr_out_format format, int std_w_lpx,
                                  int std_h_lpx, fr_paper_look *look, fr_error *err);

/* Whether any of the size and type options other than --width, --height, --scale is given
 * (the data command refuses them). The first found in *name. */
bool fr_paper_any_given(const fr_args *args, const char **name);

#endif
