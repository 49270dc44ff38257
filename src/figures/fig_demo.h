/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The `demo` figure: every feature of the chart layer on one image. */
#ifndef FLATRIDE_FIG_DEMO_H
#define FLATRIDE_FIG_DEMO_H

#include "flatride/figures.h"

const fr_figure_def *fr_demo_figure(void);

#endif
