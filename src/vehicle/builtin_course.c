/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Built-in vehicle "course": the quarter car of the course's worked examples. */
#include "builtin_private.h"

const fr_builtin fr_builtin_course = {
    "course",
    "the course quarter car (Wiegand slides 10-20)",
    "; The quarter car of the course's worked examples.\n"
    "; Source: Wiegand, \"Automotive vertical dynamics\", slides 10-20 (natural frequencies,\n"
    "; damping) and 66-68 (wheel imbalance).\n"
    "\n"
    "[vehicle]\n"
    "name = course\n"
    "title = Course quarter car\n"
    "notes = The quarter car of the course's worked examples (Wiegand, slides 10-20).\n"
    "units = imperial\n"
    "\n"
    "[quarter]\n"
    "; slide 10: ms = 1.907 lb-sec2/in (736.35 lb)\n"
    "sprung_mass = 1.907 lb-s^2/in\n"
    "; slide 10: mus = 0.336 lb-sec2/in (129.90 lb)\n"
    "unsprung_mass = 0.336 lb-s^2/in\n"
    "; slide 10: ks = 117.60 lb/in\n"
    "spring_rate = 117.6 lb/in\n"
    "; slide 10: kt = 2266.5 lb/in\n"
    "tire_rate = 2266.5 lb/in\n"
    "; slide 20's example damping ratio\n"
    "damping_ratio = 0.3\n"
    "; the course ignores tire damping\n"
    "tire_damping = 0 lb*s/in\n"
    "\n"
    "[geometry]\n"
    "; slide 67: tires with a rolling radius of 14.09 in\n"
    "rolling_radius = 14.09 in\n"
    "\n"
    "[study]\n"
    "; slide 28's speed, used for road contact\n"
    "speed = 30 mph\n"
    "; slide 67: an imbalance of 1 lb at a radius of 12 in\n"
    "imbalance_mass = 1 lb\n"
    "imbalance_radius = 12 in\n",
};
