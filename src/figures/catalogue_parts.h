/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The parts of the catalogue, one per area of src/figures/ (see catalogue.c). */
#ifndef FLATRIDE_CATALOGUE_PARTS_H
#define FLATRIDE_CATALOGUE_PARTS_H

#include <stddef.h>

#include "flatride/figures.h"

/* A catalogue summary with the course reference it cites, as fields (flatride/title.h):
 * FIG("gain-unsprung", FR_SUMMARY_REF("road gain for several unsprung masses", "slide 53"), ...) */
#define FR_SUMMARY_REF(text_, ref_) text_, .ref = ref_
#define FR_SUMMARY_LEAD_REF(text_, ref_) text_, .ref = ref_, .ref_form = FR_REF_LEAD

const fr_figure_def *fr_figures_part_quarter(size_t *count);  /* fig_quarter.h */
const fr_figure_def *fr_figures_part_pitch(size_t *count);    /* fig_pitch.h */
const fr_figure_def *fr_figures_part_basic(size_t *count);    /* bench-gain */
const fr_figure_def *fr_figures_part_demo(size_t *count);     /* demo */

#endif
