/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/unit_constants.h - the exact factors from the course's units to SI, and standard
 * gravity. Plain constants for every layer: the models quote the course's numbers (a 2 in bump,
 * 5-6 in of static deflection, a 1 lb imbalance) and the vehicle parser and the presentation
 * layer convert with the same factors, so none of them has to include another layer's header
 * for them.
 */
#ifndef FLATRIDE_UNIT_CONSTANTS_H
#define FLATRIDE_UNIT_CONSTANTS_H

#define FR_G_M_PER_S2 9.80665   /* standard gravity, exact */
#define FR_LB_KG 0.45359237     /* avoirdupois pound, exact */
#define FR_IN_M 0.0254          /* inch, exact */
#define FR_FT_M 0.3048          /* foot, exact */
#define FR_LBF_N (FR_LB_KG * FR_G_M_PER_S2) /* pound-force, 4.4482216152605 N exactly */
#define FR_MPH_M_PER_S 0.44704  /* mile per hour, exact */
#define FR_TWO_PI 6.283185307179586 /* rad per cycle: 2 pi, the double nearest it (= 2.0 * M_PI) */

#endif
